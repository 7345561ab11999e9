"""The paper's own numbers (Table 2 and Table 3), printed beside ours in the report.

They come from the paper's Gazebo worlds, not this repository's simulator, hence PAPER_LABEL.
"""

from __future__ import annotations

from dataclasses import dataclass

PAPER_LABEL = "paper (Gazebo, their worlds)"


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's tables: AC, AP, AT as (mean, std) as printed; SR, CR, TR in %."""

    ac: tuple[float, float]
    ap: tuple[float, float]
    at: tuple[float, float]
    sr: int
    cr: int
    tr: int


PAPER_TABLE2: dict[str, dict[str, PaperRow]] = {
    "simple": {
        "ddpg": PaperRow((0.61, 0.21), (41.86, 1.24), (47.90, 1.81), 69, 31, 0),
        "td3": PaperRow((0.60, 0.16), (43.47, 1.52), (47.59, 1.55), 82, 18, 0),
        "sesn-no-acl": PaperRow((0.56, 0.07), (43.18, 0.53), (63.39, 1.54), 93, 7, 0),
        "sesn": PaperRow((0.67, 0.11), (43.18, 1.36), (50.36, 2.09), 96, 4, 0),
    },
    "difficult": {
        "ddpg": PaperRow((0.90, 0.35), (42.68, 0.90), (55.20, 1.57), 33, 49, 18),
        "td3": PaperRow((0.66, 0.30), (44.25, 1.50), (55.66, 2.43), 44, 56, 0),
        "sesn-no-acl": PaperRow((1.50, 0.41), (43.98, 0.73), (67.30, 2.92), 52, 48, 0),
        "sesn": PaperRow((0.58, 0.05), (43.34, 0.52), (55.04, 1.78), 93, 7, 0),
    },
}
"""The paper's Table 2 (facts from the paper): scenario -> method -> row, w = [0.55, 0.35, 0.1]."""

PAPER_TABLE3: dict[str, dict[str, dict[tuple[float, float, float], PaperRow]]] = {
    "difficult": {
        "sesn": {
            (0.45, 0.45, 0.10): PaperRow((0.57, 0.05), (43.34, 0.80), (54.11, 1.13), 85, 15, 0),
            (0.50, 0.40, 0.10): PaperRow((0.60, 0.13), (43.32, 0.80), (54.39, 1.66), 87, 13, 0),
            (0.55, 0.35, 0.10): PaperRow((0.58, 0.05), (43.34, 0.52), (55.04, 1.78), 93, 7, 0),
        },
    },
}
"""The paper's Table 3 (fact from the paper): SESN on the difficult map at three preferences."""
