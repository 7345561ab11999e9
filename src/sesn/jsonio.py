"""Strict JSON: NaN and infinities become null, numpy values plain Python ones."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def strict_json(obj: Any) -> Any:
    """``obj`` with NaN and infinities as None and numpy scalars as Python numbers."""
    if isinstance(obj, dict):
        return {str(k): strict_json(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [strict_json(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return strict_json(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj
