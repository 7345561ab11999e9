"""The preference issue's standing: read from the committed reports and checked against the
raw numbers, changed reports that move a target, bad specs, the learning.md block, and --make
with real commands."""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from sesn.training import preference_standing as ps
from sesn.training.preference_report import DRIVERS, EDGES

ROOT = Path(__file__).resolve().parents[2]
SPEC = ROOT / "docs" / "preference" / "standing.yaml"


def _monotone_edges(report: dict[str, Any]) -> int:
    """Edges whose every driven metric never steps against its weight, counted from the raw
    rows (not through the report's checks)."""
    count = 0
    for edge, rows in report["edges"].items():
        a, b = EDGES[edge]
        ok = True
        for metric, (obj, sign) in DRIVERS.items():
            if obj not in (a, b):
                continue
            direction = sign if obj == b else -sign
            values = np.array([r[metric] for r in rows])
            ok &= bool(np.all(direction * np.diff(values) >= 0.0))
        count += ok
    return count


def _copy_evidence(tmp: Path) -> Path:
    """The spec's reports copied under ``tmp``, and a spec that points at the copies."""
    spec = yaml.safe_load(SPEC.read_text())
    for row in spec["files"]:
        for key in ("report", "equal_total", "equal_each", "edge_spread"):
            src = ROOT / row[key]
            dst = tmp / row[key]
            if src.exists() and not dst.exists():
                shutil.copytree(src, dst)
            row[key] = str(dst)  # a comparison not made yet stays missing there too
    spec["train"], spec["reports"] = [], []
    path = tmp / "standing.yaml"
    path.write_text(yaml.safe_dump(spec))
    return path


def test_the_committed_standing_matches_the_raw_reports() -> None:
    result = ps.standing(ps.load_spec(SPEC))
    spec = yaml.safe_load(SPEC.read_text())
    assert [f["label"] for f in result["files"]] == [row["label"] for row in spec["files"]]
    for row, got in zip(spec["files"], result["files"], strict=True):
        report = json.loads((ROOT / row["report"] / "results.json").read_text())[row["label"]]
        assert got["edges_monotone"] == _monotone_edges(report)
        # the report stored its own checks when it was made: the same verdicts
        stored = report["checks"]
        for maps, cs in stored["styles"].items():
            assert got["styles"][maps]["held"] == sum(c["holds"] for c in cs)
        assert got["grid"]["holds"] == stored["grid_sr_band"]["holds"]
        base = report["grid"]["default"]["sr"]
        assert got["grid"]["in_band"] == sum(abs(r["sr"] - base) <= 0.05 + 1e-9
                                             for r in report["grid"]["rows"])
        assert got["item3_holds"] == (got["edges_monotone"] == 3 and got["grid"]["holds"]
                                      and all(c["holds"] for cs in stored["styles"].values()
                                              for c in cs))
        made = ROOT / row["equal_total"] / "results.json"
        if not made.exists():  # not measured: item 4 cannot hold
            assert got["equal_total"] is None and got["item4_holds"] is None
            assert got["code"]["equal_total"] == got["file"]["equal_total"] == "not measured"
            continue
        sets = json.loads(made.read_text())["sets"]
        hv = [v["hypervolume"] for v in sets.values()]
        assert got["equal_total"]["hypervolume_ratio"] == pytest.approx(hv[0] / hv[1])
        assert got["item4_holds"] == (hv[0] >= hv[1])
    assert result["all_hold"] == all(f["item3_holds"] and f["item4_holds"] is True
                                     for f in result["files"])


def test_a_report_that_changes_moves_its_target(tmp_path: Path) -> None:
    spec_path = _copy_evidence(tmp_path)
    spec = ps.load_spec(spec_path)
    before = ps.standing(spec)["files"][0]
    assert before["item4_holds"]
    # the fixed-w set of the shipped file's equal-steps comparison given a larger hypervolume
    ovm = Path(spec["files"][0]["equal_total"]) / "results.json"
    data = json.loads(ovm.read_text())
    fixed = next(k for k in data["sets"] if k.startswith("fixed"))
    data["sets"][fixed]["hypervolume"] *= 2.0
    ovm.write_text(json.dumps(data))
    # and the AC along the efficiency-smoothness edge made to fall at every step
    rep_path = Path(spec["files"][0]["report"]) / "results.json"
    rep = json.loads(rep_path.read_text())
    for k, row in enumerate(rep["shipped"]["edges"]["efficiency-smoothness"]):
        row["ac"] = 0.2 - 0.01 * k
    rep_path.write_text(json.dumps(rep))
    after = ps.standing(spec)["files"][0]
    assert not after["item4_holds"]
    assert after["equal_total"]["hypervolume_ratio"] == pytest.approx(
        before["equal_total"]["hypervolume_ratio"] / 2.0)
    assert after["edges_monotone"] == before["edges_monotone"] + 1
    assert "efficiency-smoothness" not in after["edges_failing"]
    assert "shipped: item 3 and 4" in ps.render_table(ps.standing(spec))
    # the shipped file is in the repository: its report is of it, until the report says
    # another file, or other filter code, made it
    assert after["file"]["report"] == "same" and after["code"]["report"] in ("current", "other")
    rep["shipped"]["sha256"] = "0" * 64
    rep["shipped"]["shield_code"] = "1" * 64
    rep_path.write_text(json.dumps(rep))
    changed = ps.standing(spec)["files"][0]
    assert (changed["file"]["report"], changed["code"]["report"]) == ("changed", "other")
    assert "**changed**" in ps.render_table(ps.standing(spec))
    # the committed one-vs-many results predate the recorded digests
    assert (changed["file"]["equal_total"], changed["code"]["equal_total"]) == (
        "unrecorded", "unrecorded")


def test_bad_specs_and_results_are_one_line_and_write_nothing(tmp_path: Path, capsys) -> None:
    out = tmp_path / "out"
    bad = tmp_path / "bad.yaml"
    bad.write_text("files: []\n")
    assert ps.main(["--spec", str(bad), "--out", str(out)]) == 2
    assert "non-empty list 'files'" in capsys.readouterr().err
    bad.write_text("files:\n  - {label: x, report: nowhere, equal_total: a, equal_each: b}\n")
    assert ps.main(["--spec", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nowhere/results.json: no readable results" in err
    bad.write_text("files:\n  - {label: x}\n")
    assert ps.main(["--spec", str(bad), "--out", str(out)]) == 2
    assert "files[0] lacks report" in capsys.readouterr().err
    with pytest.raises(ps.StandingError, match="not a command this runs"):
        ps.command_argv("rm -rf /tmp/x")
    with pytest.raises(ps.StandingError, match="not a command this runs"):
        ps.command_argv("python -m os")
    assert not out.exists()
    # a comparison of another policy than the report's file is refused
    spec_path = _copy_evidence(tmp_path / "ev")
    spec = yaml.safe_load(spec_path.read_text())
    spec["files"][0]["equal_total"] = spec["files"][1]["equal_total"]
    spec_path.write_text(yaml.safe_dump(spec))
    assert ps.main(["--spec", str(spec_path), "--out", str(out)]) == 2
    assert "compares /work/runs/seeds26/box-s0" in capsys.readouterr().err
    assert not out.exists()


def test_the_block_in_a_markdown_file_is_replaced_and_the_rest_kept(tmp_path: Path,
                                                                     capsys) -> None:
    spec_path = _copy_evidence(tmp_path)
    doc = tmp_path / "learning.md"
    doc.write_text("# notes\n\nno block here\n")
    out = tmp_path / "out"
    assert ps.main(["--spec", str(spec_path), "--out", str(out), "--into", str(doc)]) == 2
    assert "needs exactly one" in capsys.readouterr().err
    assert doc.read_text() == "# notes\n\nno block here\n" and not out.exists()
    doc.write_text(f"# notes\n\nbefore\n{ps.BEGIN}\nold table\n{ps.END}\nafter\n")
    assert ps.main(["--spec", str(spec_path), "--out", str(out), "--into", str(doc)]) == 0
    text = doc.read_text()
    assert text.startswith("# notes\n\nbefore\n") and text.endswith(f"{ps.END}\nafter\n")
    assert "old table" not in text and "| edges monotone in every metric (strict) | 1 / 3" in text
    assert json.loads((out / "results.json").read_text())["all_hold"] is False
    # made again: the same file
    assert ps.main(["--spec", str(spec_path), "--out", str(out), "--into", str(doc)]) == 0
    assert doc.read_text() == text


def test_make_runs_real_commands_skips_made_files_and_names_a_failure(tmp_path: Path) -> None:
    spec_path = _copy_evidence(tmp_path)
    spec = yaml.safe_load(spec_path.read_text())
    # the edge spread of item 51, made again from its stored parts by a real command
    spread = tmp_path / "edge-spread"
    shutil.copytree(ROOT / "docs/preference/edge-spread", spread)
    readme = spread / "README.md"
    readme.unlink()
    made = tmp_path / "made.pt"
    made.write_bytes(b"")
    # a train job whose file exists is skipped: had it run, its bad config would fail
    spec["train"] = [{"makes": str(made), "command": "sesn train --config no-such-config"}]
    spec["reports"] = [
        "python -m sesn.training.edge_spread src/sesn/weights/sesn_default.pt "
        "/work/runs/seeds26/box-s0/snapshots/policy_001000000.pt "
        "/work/runs/seeds26/box-s2/snapshots/policy_001000000.pt "
        f"--labels shipped,seed0-1m,seed2-1m --out {spread} --maps 20 --episodes 20 "
        "--waypoints on --stored"]
    ps.make(spec, jobs=1)
    assert readme.read_text() == (ROOT / "docs/preference/edge-spread/README.md").read_text()
    # a report command that fails is named; with reports=False (--make train) none runs
    spec["reports"] = [f"python -m sesn.training.edge_spread x.pt --out {spread} --maps 1"]
    with pytest.raises(ps.StandingError, match="report failed .exit 2.: .*--maps 1"):
        ps.make(spec, jobs=1)
    ps.make(spec, jobs=1, reports=False)
    made.unlink()
    with pytest.raises(ps.StandingError, match="training failed .* no-such-config"):
        ps.make(spec, jobs=1, reports=False)


def _commands_naming(text: str) -> list[int]:
    """PIDs of the processes whose command line holds ``text`` (Linux /proc)."""
    pids = []
    for proc in Path("/proc").iterdir():
        try:
            if proc.name.isdigit() and text in (proc / "cmdline").read_bytes().decode(
                    errors="replace"):
                pids.append(int(proc.name))
        except OSError:
            continue
    return pids


def test_a_stopped_make_stops_the_training_it_started(tmp_path: Path) -> None:
    import signal
    import subprocess
    import sys
    import time

    run = tmp_path / "long-run"
    spec = {"files": [{"label": "x", "report": "r", "equal_total": "a", "equal_each": "b"}],
            "train": [{"makes": str(run / "snapshots" / "policy_100000000.pt"),
                       "command": f"sesn train --config fast --out {run} --no-progress "
                                  "--total-env-steps 100000000"}]}
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump(spec))
    parent = subprocess.Popen([sys.executable, "-m", "sesn.training.preference_standing",
                               "--spec", str(path), "--make", "train"])
    try:
        deadline = time.monotonic() + 120
        while not (run / "run.json").exists():  # the run has started
            assert parent.poll() is None and time.monotonic() < deadline
            time.sleep(0.5)
        assert _commands_naming(str(run))
        parent.send_signal(signal.SIGTERM)
        assert parent.wait(timeout=60) == 128 + signal.SIGTERM
        assert _commands_naming(str(run)) == []  # its training run stopped with it
    finally:
        if parent.poll() is None:
            parent.kill()
        for pid in _commands_naming(str(run)):
            os.kill(pid, signal.SIGKILL)
