"""Evaluation results cached as strict JSON files, keyed by what produced them."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any


def cached(cache: Path, key: dict[str, Any], compute: Callable[[], dict[str, Any]]
           ) -> dict[str, Any]:
    """``{"key": key, **compute()}``, stored as strict JSON in ``cache``; a stored result with
    the same key is returned instead of computing it again."""
    from sesn.jsonio import strict_json

    if cache.exists():
        saved = json.loads(cache.read_text())
        if saved.get("key") == key:
            return dict(saved)
    out = {"key": key, **compute()}
    cache.parent.mkdir(parents=True, exist_ok=True)
    cache.write_text(json.dumps(strict_json(out), indent=1, allow_nan=False))
    return dict(json.loads(cache.read_text()))


def file_digest(path: Path) -> str:
    """sha256 of a file's bytes (a policy file's identity in cache keys)."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def choice_tag(shield: bool | None, waypoints: bool | None = None) -> str:
    """The cache-file suffix of the ``--shield`` and ``--waypoints`` choices ('' for auto,
    the files' own setting)."""
    return "".join("" if on is None else f"-{name}-{'on' if on else 'off'}"
                   for name, on in (("shield", shield), ("waypoints", waypoints)))


def defaults_key(waypoints: bool | None, shield: bool | None = None) -> dict[str, Any]:
    """The cache-key entries of the defaults a policy may run with: the planner's settings
    and code (``waypoints`` on) and the filter's (unless ``shield`` is off: a file that
    records the filter takes the defaults of settings it does not name, such as the style),
    so that results made with other defaults or other code are not reused. Why the code: a
    fix of the filter that changed no setting (docs/learning.md, What was tried 47) left
    every cached result of the old filter valid; the price is that any edit of those two
    files, a comment included, scores again."""
    from sesn.agents import shield as shield_module
    from sesn.agents import waypoints as waypoints_module

    return ({"waypoints": waypoints_module.WaypointConfig().as_dict(),
             "waypoints_code": source_digest(waypoints_module)} if waypoints else {}) | (
        {} if shield is False else {"shield_defaults": shield_module.ShieldConfig().as_dict(),
                                    "shield_code": source_digest(shield_module)})


def source_digest(module: Any) -> str:
    """sha256 of a module's source file (what behaviour a cached result was made with)."""
    return file_digest(Path(module.__file__))
