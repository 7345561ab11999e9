"""Evaluation results cached as JSON files (sesn.training.result_cache)."""

from __future__ import annotations

import json
import math
from pathlib import Path

from sesn.training.result_cache import cached


def test_cache_reuses_a_result_with_the_same_key_and_recomputes_otherwise(tmp_path: Path) -> None:
    calls: list[int] = []

    def compute() -> dict:
        calls.append(1)
        return {"mean": {"sr": 0.5, "at": math.nan}, "n": len(calls)}

    cache = tmp_path / "sub" / "result.json"
    first = cached(cache, {"sha256": "abc", "episodes": 10}, compute)
    assert first == {"key": {"sha256": "abc", "episodes": 10},
                     "mean": {"sr": 0.5, "at": None}, "n": 1}  # strict JSON: NaN -> null
    json.loads(cache.read_text())  # a valid JSON file (no bare NaN)
    again = cached(cache, {"sha256": "abc", "episodes": 10}, compute)
    assert again == first and len(calls) == 1
    other = cached(cache, {"sha256": "abd", "episodes": 10}, compute)  # new bytes: recompute
    assert other["n"] == 2 and len(calls) == 2
    assert json.loads(cache.read_text())["key"]["sha256"] == "abd"
