"""The passage probe (sesn.probe, ``sesn probe``): its worlds, its bookkeeping, its errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sesn.env import command_to_action
from sesn.probe import HALL, WALL_Y, passage_probe, passage_world
from sesn.world.geodesic import Reachability

WEIGHTS = Path(__file__).resolve().parents[2] / "src" / "sesn" / "weights" / "sesn_default.pt"


@pytest.mark.parametrize("width", [1.0, 1.45, 2.0])
def test_passage_world_has_one_opening_of_the_width(width: float) -> None:
    scn = passage_world(width)
    # along the wall's line, free space is exactly the opening (sampled every 1 cm)
    xs = np.arange(0.005, HALL, 0.01)
    free = np.array([scn.static_clearance(np.array([x]), np.array([WALL_Y]))[0] > 0.0
                     for x in xs])
    assert free.sum() * 0.01 == pytest.approx(width, abs=0.02)
    assert xs[free].mean() == pytest.approx(HALL / 2, abs=0.01)
    reach = Reachability(scn)
    assert reach.joined(scn.start, scn.goal)
    assert reach.path_length(scn.start, scn.goal) == pytest.approx(4.9, abs=0.2)


def test_probe_rows_follow_the_episodes() -> None:
    def straight(obs: np.ndarray) -> np.ndarray:  # full speed ahead, never turning
        return np.tile(command_to_action(1.0, 0.0), (len(obs), 1))

    rows = passage_probe(straight, widths=[1.2], offsets=[0.0, -2.0, 2.0])
    (row,) = rows
    # on the axis it drives through the opening onto the goal; beside it, into the wall
    assert row["outcomes"] == "scc"
    assert row["sr"] == pytest.approx(1 / 3) and row["cr"] == pytest.approx(2 / 3)
    assert row["episodes"] == 3 and row["timeouts"] == 0


def test_bad_requests_name_the_limit() -> None:
    with pytest.raises(ValueError, match=r"probe width 0.5 m is outside 0.8\d\.\.10 m"):
        passage_world(0.5)
    with pytest.raises(ValueError, match="probe offset -7 m is outside -5..5 m"):
        passage_probe(lambda o: o, widths=[1.2], offsets=[-7.0])


def test_probe_command(capsys: pytest.CaptureFixture[str]) -> None:
    from sesn.cli import main

    assert main(["probe", "--widths", "2", "--offsets", "0,1", "--json"]) == 0  # shipped policy
    out = json.loads(capsys.readouterr().out)
    assert out["offsets"] == [0.0, 1.0] and len(out["rows"]) == 1
    assert Path(out["checkpoint"]).resolve() == WEIGHTS
    assert len(out["rows"][0]["outcomes"]) == 2
    assert main(["probe", str(WEIGHTS), "--widths", "1,x"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["sesn probe: --widths must be comma-separated numbers, got '1,x'"]
