"""Where the preference issue stands: its targets (items 3 and 4) for every policy file, in
one table made from the reports that measure them.

    python -m sesn.training.preference_standing [--spec docs/preference/standing.yaml]
        [--out docs/preference/standing] [--into docs/learning.md] [--make [train|all]]
        [--jobs 1]

The spec (YAML) names the evidence: ``train``, the runs whose policy files the reports drive
(``makes``: the file, ``command``: the ``sesn train`` call that makes it); ``reports``, the
report commands (``python -m sesn.training.preference_report``, ``one_vs_many``,
``edge_spread``); and ``files``, one row per policy: its ``label`` in the preference report
in ``report`` (a directory with results.json), and optionally the one-vs-many directories
``equal_total`` (the fixed-w set trained with SESN's total env steps) and ``equal_each``
(each with SESN's steps), and ``edge_spread`` (the same label across 20 fresh layouts;
context, not a target).

Without ``--make`` nothing is driven: the standing is read from the results.json files, so it
can be made again where the policy files are gone. With ``--make`` (``all``) every ``train``
command whose file is missing runs first (``--jobs`` side by side; a killed run resumes from
its checkpoint), then every report command in order (each goes on from its own cache);
``--make train`` only trains, and writes no standing. Only ``sesn ...`` and ``python -m
sesn....`` commands are run, never a shell.

Per file: the style targets held on each map set of the report, the edges monotone in every
metric (the strict check) and the steps against their weight beyond ``NOISE_Z`` standard
errors, the grid's SR band, the hypervolume ratio and expected utilities at both step budgets,
and for each of its three results whether it was made with today's filter and planner code
and whether it is of the file at its path today (same sha256, a file made again since, or no
file there); a result of other code or of a file trained again is flagged, not hidden.

Writes OUT/README.md and OUT/results.json, and with ``--into`` replaces the block between
``BEGIN`` and ``END`` in that file. A bad spec, a missing results file or a missing block is
one line and exit 2, nothing written.
"""

from __future__ import annotations

import argparse
import json
import shlex
import signal
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import yaml

from sesn.training.preference_report import EDGES, SR_BAND, checks, steps_against
from sesn.training.result_cache import defaults_key, file_digest

BEGIN = "<!-- preference-standing: begin (made by python -m sesn.training.preference_standing) -->"
END = "<!-- preference-standing: end -->"
FILE_KEYS = ("label", "report")
"""Keys every ``files`` row must have (``equal_total``, ``equal_each`` and ``edge_spread``
are optional: a file without them, or whose directory holds no results.json yet, shows "not
measured" there, and item 4 cannot hold)."""
PARTS = ("report", "equal_total", "equal_each")
"""A file's results, in the order the table shows their code and file states."""
MODULES = ("sesn.training.preference_report", "sesn.training.one_vs_many",
           "sesn.training.edge_spread")
"""The report modules a ``reports`` command may run."""


class StandingError(ValueError):
    """A spec or a results file that cannot give the standing; its text is the one line."""


def load_spec(path: Path) -> dict[str, Any]:
    """The spec at ``path``, checked: ``files`` rows with their keys, commands that are strings."""
    try:
        spec = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as e:
        raise StandingError(f"{path}: cannot read the spec ({e})") from e
    if not isinstance(spec, dict) or not isinstance(spec.get("files"), list) or not spec["files"]:
        raise StandingError(f"{path}: the spec needs a non-empty list 'files'")
    for k, row in enumerate(spec["files"]):
        missing = [key for key in FILE_KEYS if not isinstance(row, dict) or key not in row]
        if missing:
            raise StandingError(f"{path}: files[{k}] lacks {', '.join(missing)}")
    for k, job in enumerate(spec.get("train") or []):
        if not isinstance(job, dict) or not {"makes", "command"} <= set(job):
            raise StandingError(f"{path}: train[{k}] needs 'makes' and 'command'")
        command_argv(job["command"])
    for command in spec.get("reports") or []:
        command_argv(command)
    return spec


def command_argv(command: Any) -> list[str]:
    """The argv of a spec command, run with this interpreter: ``sesn ...`` (the CLI) or
    ``python -m`` one of ``MODULES``; anything else is refused."""
    if not isinstance(command, str):
        raise StandingError(f"a command must be a string, got {command!r}")
    words = shlex.split(command)
    if words[:1] == ["sesn"]:
        return [sys.executable, "-c", "import sys; from sesn.cli import main; "
                "sys.exit(main(sys.argv[1:]))", *words[1:]]
    if words[:2] == ["python", "-m"] and len(words) > 2 and words[2] in MODULES:
        return [sys.executable, "-m", *words[2:]]
    raise StandingError(f"not a command this runs (sesn ..., or python -m one of "
                        f"{', '.join(MODULES)}): {command!r}")


_LIVE: set[subprocess.Popen[bytes]] = set()
"""The commands running now, so that a --make that is stopped stops them too: a training run
left going would share its run directory with the same run started again."""


def _run(argv: list[str]) -> int:
    proc = subprocess.Popen(argv)
    _LIVE.add(proc)
    try:
        return proc.wait()
    finally:
        _LIVE.discard(proc)


def _stop_commands() -> None:
    for proc in list(_LIVE):
        proc.terminate()
    for proc in list(_LIVE):
        proc.wait()


def make(spec: dict[str, Any], jobs: int, reports: bool = True) -> None:
    """Train the missing files, then (``reports``) run every report command; the first
    failure raises. Stopped (an exception, SIGINT, or SIGTERM through ``main``), it stops
    the commands it started before it returns."""
    todo = [job for job in spec.get("train") or [] if not Path(job["makes"]).is_file()]
    with ThreadPoolExecutor(max(1, jobs)) as pool:
        try:
            codes = list(pool.map(lambda job: _run(command_argv(job["command"])), todo))
            for job, code in zip(todo, codes, strict=True):
                if code != 0 or not Path(job["makes"]).is_file():
                    raise StandingError(f"training failed (exit {code}) or made no "
                                        f"{job['makes']}: {job['command']}")
            for command in (spec.get("reports") or []) if reports else []:
                code = _run(command_argv(command))
                if code != 0:
                    raise StandingError(f"report failed (exit {code}): {command}")
        except BaseException:
            _stop_commands()  # before the pool's exit waits for its threads
            raise


def _results(directory: Any) -> dict[str, Any]:
    path = Path(directory) / "results.json"
    try:
        out = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise StandingError(f"{path}: no readable results ({e})") from e
    if not isinstance(out, dict):
        raise StandingError(f"{path}: not a results object")
    return out


def comparison(directory: Any) -> dict[str, Any]:
    """A one-vs-many result: the SESN policy, the hypervolume ratio SESN / fixed w, both
    expected utilities and the fixed set's total env steps."""
    res = _results(directory)
    sets = res.get("sets", {})
    one = next((v for k, v in sets.items() if k.startswith("SESN")), None)
    many = next((v for k, v in sets.items() if k.startswith("fixed")), None)
    if one is None or many is None:
        raise StandingError(f"{directory}/results.json: no SESN and fixed-w sets")
    return {"policy": one["policies"][0], "sha256": (one.get("sha256") or [None])[0],
            "shield_code": res.get("shield_code"), "waypoints_code": res.get("waypoints_code"),
            "hypervolume_ratio": one["hypervolume"] / many["hypervolume"],
            "expected_utility": [one["expected_utility"], many["expected_utility"]],
            "fixed_steps": many["steps"], "holds": bool(one["hypervolume"] >= many["hypervolume"])}


def spread_expectation(directory: Any, label: str) -> float | None:
    """Edges expected monotone on one fresh map at the report's episodes (edge_spread's
    per-edge chance, summed); None where no spread was made yet, or the label or a chance is
    missing."""
    from sesn.training.edge_spread import edge_chance

    if not (Path(directory) / "results.json").exists():
        return None
    edges = _results(directory).get("policies", {}).get(label, {}).get("edges")
    if not edges:
        return None
    chances = [edge_chance(steps, "one_map_chance") for steps in edges.values()]
    return None if any(c is None for c in chances) else float(sum(c for c in chances
                                                                   if c is not None))


def _code_state(result: dict[str, Any], code: dict[str, str]) -> str:
    """``current`` when a result records today's filter code (and, where it ran the planner,
    today's planner code), ``other`` when it records other code, ``unrecorded``."""
    if result.get("shield_code") is None:
        return "unrecorded"
    planner_ok = (result.get("waypoints_code") is None and not result.get("planner")
                  ) or result.get("waypoints_code") == code["waypoints_code"]
    return "current" if result["shield_code"] == code["shield_code"] and planner_ok else "other"


def _file_state(policy: str, sha256: str | None) -> str:
    """Whether a result is of the policy file at its path today: ``same`` (sha256 equal),
    ``changed`` (the file was made again since), ``gone`` (no file there), ``unrecorded``."""
    path = Path(policy)
    if not path.is_file():
        return "gone"
    if sha256 is None:
        return "unrecorded"
    return "same" if file_digest(path) == sha256 else "changed"


def file_standing(row: dict[str, Any], code: dict[str, str]) -> dict[str, Any]:
    """One file's targets from its reports (see the module docstring)."""
    label = row["label"]
    report = _results(row["report"]).get(label)
    if not isinstance(report, dict):
        raise StandingError(f"{row['report']}/results.json: no report labelled {label!r}")
    held = checks(report)
    styles = {maps: [c["target"] for c in cs if not c["holds"]]
              for maps, cs in held["styles"].items()}
    edges_failing = {edge: sorted(m for m, ok in ms.items() if not ok)
                     for edge, ms in held["edges"].items()}
    beyond = sum(len(v) for edge, rows in report["edges"].items()
                 for v in steps_against(edge, rows).values())
    # a comparison the spec names but nobody has made yet (no results.json) is not measured
    found = {name: comparison(row[name]) for name in PARTS[1:]
             if row.get(name) and (Path(row[name]) / "results.json").exists()}
    for name, c in found.items():
        if c["policy"] != report["policy"]:
            raise StandingError(f"{row[name]}: compares {c['policy']}, not {label}'s "
                                f"{report['policy']}")
    total, each = found.get("equal_total"), found.get("equal_each")
    current = {"report": _code_state(report, code),
               **{name: (_code_state(found[name], code) if name in found else "not measured")
                  for name in PARTS[1:]}}
    identity = {"report": _file_state(report["policy"], report.get("sha256")),
                **{name: (_file_state(found[name]["policy"], found[name]["sha256"])
                          if name in found else "not measured") for name in PARTS[1:]}}
    base = report["grid"]["default"]["sr"]
    out = {"label": label, "policy": report["policy"],
           "styles": {maps: {"held": len(cs) - len(styles[maps]), "of": len(cs),
                             "failing": styles[maps]} for maps, cs in held["styles"].items()},
           "edges_monotone": sum(not f for f in edges_failing.values()),
           "edges_failing": {e: f for e, f in edges_failing.items() if f},
           "steps_beyond_noise": beyond,
           "grid": {"points": len(report["grid"]["rows"]),
                    "in_band": sum(abs(r["sr"] - base) <= SR_BAND + 1e-9
                                   for r in report["grid"]["rows"]),
                    "largest_gap": held["grid_sr_band"]["largest_gap"],
                    "holds": held["grid_sr_band"]["holds"]},
           "equal_total": total, "equal_each": each, "code": current, "file": identity,
           "expected_monotone_one_map": (spread_expectation(row["edge_spread"], label)
                                         if row.get("edge_spread") else None)}
    out["item3_holds"] = bool(all(not f for f in styles.values())
                              and out["edges_monotone"] == len(EDGES) and out["grid"]["holds"])
    out["item4_holds"] = None if total is None else total["holds"]
    return out


def standing(spec: dict[str, Any]) -> dict[str, Any]:
    code = defaults_key(True)
    files = [file_standing(row, code) for row in spec["files"]]
    return {"files": files, "all_hold": all(f["item3_holds"] and f["item4_holds"] is True
                                            for f in files)}


def _yes(ok: bool | None) -> str:
    return "not measured" if ok is None else "yes" if ok else "**no**"


def _ratio(c: dict[str, Any] | None) -> str:
    return "not measured" if c is None else f"{c['hypervolume_ratio']:.4f} x"


def _state(state: str) -> str:
    """A code or file state, in bold where the result is not of today's code or file."""
    return f"**{state}**" if state in ("other", "changed") else state


def render_table(result: dict[str, Any]) -> str:
    """The standing as a markdown table, one column per file, and a verdict line."""
    files = result["files"]
    rows: list[tuple[str, Callable[[dict[str, Any]], str]]] = [
        *[(f"style targets, {maps}", lambda f, m=maps: f"{f['styles'][m]['held']} / "
           f"{f['styles'][m]['of']}") for maps in files[0]["styles"]],
        ("edges monotone in every metric (strict)", lambda f: f"{f['edges_monotone']} / "
         f"{len(EDGES)}"),
        ("where not", lambda f: "; ".join(f"{e}: {', '.join(m)}" for e, m in
                                          f["edges_failing"].items()) or "-"),
        ("edge steps against their weight beyond noise", lambda f: str(f["steps_beyond_noise"])),
        ("grid points in the SR band", lambda f: f"{f['grid']['in_band']} of "
         f"{f['grid']['points']}" + ("" if f["grid"]["holds"] else
                                     f" (largest gap {f['grid']['largest_gap']:.2f})")),
        ("hypervolume / fixed w, equal total steps", lambda f: _ratio(f["equal_total"])),
        ("hypervolume / fixed w, equal steps each", lambda f: _ratio(f["equal_each"])),
        ("expected utility, SESN / fixed w (equal total)", lambda f: "not measured"
         if f["equal_total"] is None else " / ".join(
            f"{u:.1f}" for u in f["equal_total"]["expected_utility"])),
        ("edges expected monotone on one fresh map (context)", lambda f: "-" if
         f["expected_monotone_one_map"] is None else f"{f['expected_monotone_one_map']:.1f}"),
        ("filter and planner code of the report / equal total / equal each", lambda f:
         " / ".join(_state(f["code"][k]) for k in PARTS)),
        ("policy file at its path today: report / equal total / equal each", lambda f:
         " / ".join(_state(f["file"][k]) for k in PARTS)),
        ("item 3 holds / item 4 holds", lambda f: f"{_yes(f['item3_holds'])} / "
         f"{_yes(f['item4_holds'])}"),
    ]
    lines = ["| target | " + " | ".join(f["label"] for f in files) + " |",
             "|---|" + "---|" * len(files)]
    lines += [f"| {name} | " + " | ".join(fn(f) for f in files) + " |" for name, fn in rows]
    failing = [(f["label"], [item + ("" if f[f"item{item}_holds"] is False else
                                     " (not measured)")
                             for item in ("3", "4") if f[f"item{item}_holds"] is not True])
               for f in files]
    verdict = ("every target of items 3 and 4 holds for every file" if result["all_hold"]
               else "not every target holds: " + "; ".join(
                   f"{label}: item {' and '.join(items)}" for label, items in failing if items))
    return "\n".join(lines) + f"\n\nStanding: {verdict}.\n"


def render(result: dict[str, Any], spec_path: Path) -> str:
    return (f"# Where the preference issue stands\n\nMade by `python -m "
            f"sesn.training.preference_standing --spec {spec_path}` from the reports the spec "
            f"names (their results.json; `--make` runs them first). Targets: the style targets "
            f"on the difficult map and the test crowds, every point of the simplex grid within "
            f"the SR band on the difficult map, each edge monotone there in every metric its "
            f"weight drives (item 3), and a hypervolume at least the five fixed-w policies' at "
            f"equal total env steps (item 4).\n\n"
            + render_table(result))


def replace_block(text: str, table: str) -> str:
    """``text`` with the lines between ``BEGIN`` and ``END`` replaced by ``table``."""
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        raise StandingError(f"needs exactly one {BEGIN!r} line followed by one {END!r} line")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{BEGIN}\n{table}{END}{tail}"


def main(argv: list[str] | None = None) -> int:
    from sesn.jsonio import strict_json

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", type=Path, default=Path("docs/preference/standing.yaml"))
    ap.add_argument("--out", type=Path, default=Path("docs/preference/standing"))
    ap.add_argument("--into", type=Path, default=None,
                    help="a markdown file whose standing block is replaced by the table")
    ap.add_argument("--make", nargs="?", const="all", choices=("train", "all"), default=None,
                    help="train the missing files and (all, the default) run every report "
                         "command first; train: only train")
    ap.add_argument("--jobs", type=int, default=1, help="training runs side by side (--make)")
    args = ap.parse_args(argv)
    try:
        if args.jobs < 1:
            raise StandingError(f"--jobs must be at least 1, got {args.jobs}")
        spec = load_spec(args.spec)
        if args.make:
            # a SIGTERM becomes SystemExit here, so make() stops what it started
            signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
            make(spec, args.jobs, reports=args.make == "all")
            if args.make == "train":
                print("preference_standing: every run of the spec is trained")
                return 0
        result = standing(spec)
        into = None
        if args.into is not None:
            try:
                into = replace_block(args.into.read_text(), render_table(result))
            except OSError as e:
                raise StandingError(f"{args.into}: {e}") from e
    except StandingError as e:
        print(f"preference_standing: {e}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "README.md").write_text(render(result, args.spec))
    (args.out / "results.json").write_text(json.dumps(strict_json(result), indent=1,
                                                      allow_nan=False))
    if args.into is not None and into is not None:
        args.into.write_text(into)
    print(f"wrote {args.out / 'README.md'}" + (f" and the block in {args.into}"
                                               if args.into else ""))
    print(render_table(result), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
