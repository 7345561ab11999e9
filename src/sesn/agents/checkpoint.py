"""One checkpoint format for training state and shipped policies.

A checkpoint is a ``torch.save`` of a dict of tensors and plain values, read back with
``torch.load(weights_only=True)``:

    format          "sesn-checkpoint"          format_version   FORMAT_VERSION
    sesn_version    package version            git_commit       commit of the code, or ""
    method          sesn | sesn-no-acl | td3 | ddpg
    obs_dim         observation length the networks read (388; 373 before PEOPLE, 367
                    before HISTORY)
    agent_config    the TD3Config / DDPGConfig as a dict (network sizes included)
    normalisation   {"diff_scale": z_t scale, "reward_scale": reward multiplier,
                     "lidar_range": the scans' range in metres (absent: 3.5)}
    agent           the agent's state_dict (networks, targets, optimisers, update count);
                    a policy export keeps only {"actor": ...}
    trainer         (optional) counters, RNG states, curriculum state, config of the run

Writes are atomic: the file is written to a temporary name beside it and renamed over it.
"""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path
from typing import Any

import torch

from sesn.atomic import atomic_write

FORMAT = "sesn-checkpoint"
FORMAT_VERSION = 1


class CheckpointError(ValueError):
    """A checkpoint file that cannot be used; the message names the file and the problem."""


def git_commit(repo: Path | None = None) -> str:
    """The commit of the source tree ``repo`` (default: this package's), or "" if unknown."""
    where = repo or Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=where, capture_output=True, text=True, timeout=5
        )
    except (OSError, subprocess.SubprocessError):
        return ""
    return out.stdout.strip() if out.returncode == 0 else ""


def atomic_torch_save(obj: Any, path: Path) -> None:
    """torch.save to ``path`` via a temporary file and os.replace."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_write(path, durable=True) as f:
        torch.save(obj, f)


def plain(obj: Any) -> Any:
    """numpy scalars to Python values and numpy arrays to tensors, recursively, so the file
    loads with ``weights_only=True``."""
    import numpy as np

    if isinstance(obj, dict):
        return {plain(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return type(obj)(plain(v) for v in obj)
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return torch.from_numpy(obj.copy())
    return obj


def save_checkpoint(path: Path, payload: dict[str, Any]) -> None:
    """Stamp ``payload`` with the format header and write it atomically."""
    from sesn import __version__

    data = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "sesn_version": __version__,
        "git_commit": payload.pop("git_commit", None) or git_commit(),
        **payload,
    }
    atomic_torch_save(plain(data), path)


REQUIRED_KEYS = ("method", "obs_dim", "agent_config", "normalisation", "agent")


ZIP_MAGIC = b"PK\x03\x04"
PICKLE_PROTOCOL_OPCODE = 0x80
"""First byte of a pickle of protocol 2 or later: the legacy (pre-zip) torch.save format."""


def _text_head(head: bytes) -> str | None:
    """The first line of ``head`` when it reads as text (UTF-8, printable), else None."""
    for cut in range(4):  # the sample may end inside a multi-byte character
        try:
            text = head[: len(head) - cut].decode("utf-8")
        except UnicodeDecodeError:
            continue
        if text and all(c.isprintable() or c in "\t\n\r\f\v" for c in text):
            first = text.strip().splitlines()[0] if text.strip() else text
            return first[:40] + ("..." if len(first) > 40 else "")
        return None
    return None


def sniff_checkpoint(path: Path) -> None:
    """Raise CheckpointError saying what ``path`` is when it cannot be a torch file at all.

    torch.load reports a text file as "pop from empty list" or a KeyError of a byte value; this
    looks at the bytes first so that the message names the kind of file instead.
    """
    size = path.stat().st_size
    if size == 0:
        raise CheckpointError(f"{path}: not a checkpoint: an empty file")
    with open(path, "rb") as f:
        head = f.read(256)
    if head.startswith(ZIP_MAGIC):
        if not zipfile.is_zipfile(path):
            raise CheckpointError(f"{path}: not a readable checkpoint: a truncated or damaged "
                                  f"zip file ({size} bytes)")
        with zipfile.ZipFile(path) as archive:
            names = archive.namelist()
        if not any(n == "data.pkl" or n.endswith("/data.pkl") for n in names):
            shown = ", ".join(names[:3]) + (", ..." if len(names) > 3 else "")
            raise CheckpointError(f"{path}: not a checkpoint: a zip that is not a torch "
                                  f"checkpoint (holds {shown or 'nothing'})")
        return
    if head[0] == PICKLE_PROTOCOL_OPCODE:
        return  # a legacy torch file, or a damaged one: torch.load tells
    text = _text_head(head)
    if text is not None:
        raise CheckpointError(f"{path}: not a checkpoint: a text file starting {text!r}")
    raise CheckpointError(f"{path}: not a checkpoint: binary data starting {head[:8]!r} "
                          f"(neither a torch zip nor a pickle)")


def _load_error(exc: Exception) -> str:
    """The informative line of a torch.load error (its weights-only text is a page long)."""
    text = str(exc)
    marker = "WeightsUnpickler error:"
    if marker in text:
        detail = [ln.strip() for ln in text.split(marker, 1)[1].splitlines() if ln.strip()]
        return f"a pickle the weights-only loader refuses: {detail[0] if detail else '?'}"
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    errors = [ln for ln in lines if "error" in ln.lower()]
    return (errors or lines or [type(exc).__name__])[0]


def _describe(data: Any) -> str:
    if isinstance(data, dict):
        keys = [str(k) for k in list(data)[:5]]
        return f"a torch file holding a dict of {keys}" + (" ..." if len(data) > 5 else "")
    return f"a torch file holding a {type(data).__name__}"


def load_checkpoint(path: Path) -> dict[str, Any]:
    """Read and check a checkpoint; any problem raises CheckpointError naming ``path``."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint file not found")
    sniff_checkpoint(path)
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # the unpickler of a damaged file raises anything (KeyError, ...)
        raise CheckpointError(f"{path}: not a readable sesn checkpoint ({_load_error(exc)})"
                              ) from exc
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise CheckpointError(
            f"{path}: not an sesn checkpoint (no '{FORMAT}' header): {_describe(data)}")
    version = data.get("format_version")
    if version != FORMAT_VERSION:
        raise CheckpointError(
            f"{path}: checkpoint format version {version}, this code reads {FORMAT_VERSION}"
        )
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise CheckpointError(f"{path}: an sesn checkpoint that lacks {missing}")
    return data


def load_module_state(path: Path, module: torch.nn.Module, state: Any, what: str) -> None:
    """module.load_state_dict(state) with a CheckpointError naming the file on mismatch."""
    try:
        module.load_state_dict(state)
    except (RuntimeError, KeyError, TypeError, AttributeError) as exc:
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        detail = " ".join(lines[:3])
        raise CheckpointError(f"{path}: {what} do not match the network: {detail}") from exc
