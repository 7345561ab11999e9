"""Average the actor weights of several snapshots of one run into one policy file.

    python -m sesn.training.average RUN/snapshots/policy_000800000.pt \
        RUN/snapshots/policy_000900000.pt RUN/snapshots/policy_001000000.pt --out avg.pt

The family runs' validation SR swings 10-15 points from one 100k snapshot to the next
(docs/learning.md, What was tried 15 and 19). Averaging the weights of late snapshots of one
run (weight averaging, as in Nikishin et al. 2018 and stochastic weight averaging) is the
cheapest way to damp that: no retraining, and the result is an ordinary policy file that
``sesn evaluate``, the validation selection and the nodes load. Snapshots 100k env steps apart
come from one optimisation path, so their weights lie in one basin and their mean is a network
of the same kind; whether it drives better is measured, not assumed.

Only files of one run's kind can be averaged: the same method, observation length, network
configuration, normalisation and actor tensors (names and shapes). Anything else is refused
with one line naming the file and what differs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import torch

from sesn.agents.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from sesn.agents.policy import actor_state

MATCHING_KEYS = ("method", "obs_dim", "agent_config", "normalisation")
"""Header fields that must be equal in every averaged file."""


def _actor(path: Path, data: dict[str, Any]) -> dict[str, torch.Tensor]:
    state = actor_state(path, data)
    for name, tensor in state.items():
        if not (isinstance(tensor, torch.Tensor) and tensor.is_floating_point()):
            raise CheckpointError(f"{path}: actor entry {name!r} is not a float tensor")
    return state


def average_policies(paths: list[Path]) -> dict[str, Any]:
    """The payload of a policy file whose actor is the element-wise mean of ``paths``' actors
    (header fields from the first file; ``trainer_summary.averaged_from`` names the sources)."""
    if len(paths) < 2:
        raise ValueError(f"averaging needs at least 2 policy files, got {len(paths)}")
    first_path = Path(paths[0])
    first = load_checkpoint(first_path)
    reference = _actor(first_path, first)
    total = {name: t.detach().to(torch.float64).clone() for name, t in reference.items()}
    for path in map(Path, paths[1:]):
        data = load_checkpoint(path)
        for key in MATCHING_KEYS:
            if data.get(key) != first.get(key):
                raise CheckpointError(f"{path}: {key} differs from {first_path}'s "
                                      f"({data.get(key)!r} against {first.get(key)!r})")
        state = _actor(path, data)
        if set(state) != set(reference):
            odd = sorted(set(state) ^ set(reference))
            raise CheckpointError(f"{path}: actor tensors differ from {first_path}'s: {odd}")
        for name, tensor in state.items():
            if tensor.shape != reference[name].shape:
                raise CheckpointError(f"{path}: actor entry {name!r} has shape "
                                      f"{tuple(tensor.shape)}, {first_path} has "
                                      f"{tuple(reference[name].shape)}")
            total[name] += tensor.detach().to(torch.float64)
    mean = {name: (t / len(paths)).to(reference[name].dtype) for name, t in total.items()}
    summary = dict(first.get("trainer_summary") or {})
    summary["averaged_from"] = [str(p) for p in paths]
    return {**{k: first[k] for k in MATCHING_KEYS},
            "git_commit": first.get("git_commit", ""),
            "agent": {"actor": mean}, "trainer_summary": summary}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("policies", nargs="+", type=Path, help="policy or checkpoint files")
    ap.add_argument("--out", type=Path, required=True, help="the averaged policy file")
    args = ap.parse_args(argv)
    try:
        if args.out.resolve() in {p.resolve() for p in args.policies}:
            raise ValueError(f"--out {args.out} is one of the files to average")
        payload = average_policies(args.policies)
    except (ValueError, CheckpointError) as exc:
        print(f"sesn average: {exc}", file=sys.stderr)
        return 2
    save_checkpoint(args.out, payload)
    print(f"wrote {args.out}: the mean of {len(args.policies)} actors")
    return 0


if __name__ == "__main__":
    sys.exit(main())
