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
