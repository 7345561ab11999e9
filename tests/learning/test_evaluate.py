"""``sesn evaluate`` output (table row, --json keys, --sweep) and the task runner."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch
import yaml

from sesn.agents import TD3, NetworkConfig, TD3Config
from sesn.agents.checkpoint import save_checkpoint
from sesn.agents.networks import OBS_DIM
from sesn.cli import main
from sesn.evaluation import Task, run_tasks
from sesn.training.dataclass_io import to_dict
from sesn.world.scenario import scenario_path


@pytest.fixture
def policy_file(tmp_path):
    torch.manual_seed(0)
    agent = TD3(TD3Config(network=NetworkConfig(hidden=(16,), scan_features=4, scan_pool=4)))
    path = tmp_path / "p.pt"
    save_checkpoint(path, {"method": "sesn", "obs_dim": OBS_DIM,
                           "agent_config": to_dict(agent.cfg),
                           "normalisation": {"diff_scale": 10.0, "reward_scale": 1.0},
                           "agent": {"actor": agent.actor.state_dict()}, "git_commit": "t"})
    return path


def test_json_row_has_the_paper_metrics(policy_file, capsys):
    assert main(["evaluate", str(policy_file), "--map", "empty", "--episodes", "4",
                 "--num-envs", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std"):
        assert key in out
    assert out["sr"] + out["cr"] + out["tr"] == pytest.approx(1.0)
    assert out["n"] == 4 and out["preference"] == [0.55, 0.35, 0.1]
    assert out["scenario_file"] == str(scenario_path("empty"))


def test_table_rows_per_preference_and_bad_preference(policy_file, capsys):
    assert main(["evaluate", str(policy_file), "--map", "empty", "--episodes", "2",
                 "--preference", "0.45,0.45,0.1", "--preference", "0.2,0.2,0.6"]) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("| empty")]
    assert len(lines) == 2 and "[0.20, 0.20, 0.60]" in lines[1]
    assert main(["evaluate", str(policy_file), "--preference", "0.5,0.5,0.5"]) == 2
    assert "sum to 1" in capsys.readouterr().err
    assert main(["evaluate", str(policy_file.with_name("missing.pt"))]) == 2
    assert "missing.pt" in capsys.readouterr().err


def test_sweep_reports_multi_objective_quality(policy_file, capsys):
    assert main(["evaluate", str(policy_file), "--map", "empty", "--episodes", "2",
                 "--sweep", "0.5", "--num-envs", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["rows"]) == 6 and out["preferences"] == 6
    assert out["hypervolume"] > 0 and 1 <= out["cardinality"] <= 6
    assert len(out["ref_point"]) == 3 and all(r < 0 for r in out["ref_point"])


def test_run_tasks_gives_one_episode_per_task_in_order():
    tasks = [Task(goal=(7.0, 6.0), preference=(0.5, 0.4, 0.1)),
             Task(goal=(3.0, 3.0), preference=(0.2, 0.2, 0.6)),
             Task(goal=(5.0, 8.0), preference=(0.3, 0.3, 0.4))] * 2

    def go_straight(obs: np.ndarray) -> np.ndarray:
        return np.tile(np.array([1.0, 0.0], np.float32), (len(obs), 1))

    eps = run_tasks(go_straight, tasks, "empty", num_envs=2, seed=0)
    assert len(eps) == 6
    for task, ep in zip(tasks, eps, strict=True):
        assert tuple(ep.goal) == pytest.approx(task.goal)
        np.testing.assert_allclose(ep.preference, task.preference)


def _no_nan(name: str) -> float:
    raise ValueError(f"bare {name} in the JSON output")


def test_json_is_strict_when_no_episode_succeeds(policy_file, tmp_path, capsys):
    data = yaml.safe_load(scenario_path("empty").read_text())
    data["robot"]["step_limit"] = 1  # every episode times out: AT, AP, AC have no episodes
    path = tmp_path / "one_step.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["evaluate", str(policy_file), "--map", str(path), "--episodes", "2",
                 "--num-envs", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out, parse_constant=_no_nan)
    assert out["sr"] == 0 and out["tr"] == 1
    assert out["at"] is None and out["ap"] is None and out["at_std"] is None
    assert out["scenario_file"] == str(path)
    # nested in rows too
    assert main(["evaluate", str(policy_file), "--map", str(path), "--episodes", "1",
                 "--preference", "0.5,0.4,0.1", "--preference", "0.2,0.2,0.6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out, parse_constant=_no_nan)
    assert [r["at"] for r in out["rows"]] == [None, None]


def test_bag_json_is_strict_too(monkeypatch, capsys):
    import sesn.ros_bag as ros_bag

    fake = {"map": "difficult", "sr": np.float64(0.0), "at": float("nan"), "n": np.int64(2),
            "per_episode": [{"time": float("inf")}, {"time": np.float32(1.5)}]}
    monkeypatch.setattr(ros_bag, "bag_result", lambda path: fake)
    assert main(["evaluate", "--bag", "some/bag", "--json"]) == 0
    out = json.loads(capsys.readouterr().out, parse_constant=_no_nan)
    assert out["at"] is None and out["n"] == 2 and out["sr"] == 0.0
    assert out["per_episode"] == [{"time": None}, {"time": 1.5}]


def test_suite_rows_group_maps_by_layout_kind():
    from sesn.agents import DEFAULT_WEIGHTS, load_policy
    from sesn.evaluation import suite_rows
    from sesn.world.scenario import load_scenario
    from sesn.world.suites import SuiteMap

    room = load_scenario("empty")
    other = ((2.0, 8.0, 0.0), (8.0, 2.0))
    maps = [SuiteMap("room", room), SuiteMap("room", room, (other,)),
            SuiteMap("small room", room, ((room.start, (4.0, 3.0)),))]
    policy = load_policy(DEFAULT_WEIGHTS)
    seen = []
    res = suite_rows(policy.act, maps, 3, (0.55, 0.35, 0.1), num_envs=3, on_map=seen.append)
    assert [r["group"] for r in seen] == ["room", "room", "small room"]
    assert [g["group"] for g in res["groups"]] == ["room", "small room"]
    assert res["groups"][0]["n"] == 6 and res["groups"][1]["n"] == 3
    assert res["mean"]["n"] == 9
    for row in [*seen, *res["groups"]]:
        assert row["sr"] + row["cr"] + row["tr"] == pytest.approx(1.0)
        if row["sr"] > 0:  # paths of successes against the certified shortest path
            assert 0.8 < row["path_ratio"] < 3.0
    sr = [g["sr"] for g in res["groups"]]
    assert res["mean"]["sr"] == pytest.approx(np.mean(sr))
    assert res["mean"]["min_group_sr"] == min(sr)
    assert seen[0]["scenario_file"] == str(scenario_path("empty"))


def test_suite_cli_bad_input(policy_file, capsys):
    assert main(["evaluate", str(policy_file), "--suite", "holdout"]) == 2
    assert "suites: validation, test, paper" in capsys.readouterr().err
    assert main(["evaluate", str(policy_file), "--suite", "test", "--map", "simple"]) == 2
    assert "give no --map or --sweep" in capsys.readouterr().err
    assert main(["evaluate", str(policy_file), "--suite", "test", "--preference", "0.5,0.5,0",
                 "--preference", "0.2,0.7,0.1"]) == 2
    assert "one --preference" in capsys.readouterr().err


def test_torch_threads_option_sets_the_process_threads(policy_file, capsys):
    old = torch.get_num_threads()
    try:
        for n in (2, 1):  # from another count each time, so a no-op cannot pass
            torch.set_num_threads(3 - n)
            assert main(["evaluate", str(policy_file), "--map", "empty", "--episodes", "1",
                         "--num-envs", "1", "--torch-threads", str(n)]) == 0
            assert torch.get_num_threads() == n
        for bad in ("0", "two"):
            with pytest.raises(SystemExit) as exc:
                main(["evaluate", str(policy_file), "--torch-threads", bad])
            assert exc.value.code == 2
            assert "--torch-threads must be" in capsys.readouterr().err
    finally:
        torch.set_num_threads(old)


def test_waypoints_flag_reaches_the_rollouts_and_the_json(policy_file, capsys):
    """``--waypoints`` loads the policy with the planner and says so in the JSON; the goal of
    the empty room is in sight, so the episodes match the run without it."""
    rows = []
    for extra in ([], ["--waypoints", "on"]):
        assert main(["evaluate", str(policy_file), "--map", "empty", "--episodes", "2",
                     "--num-envs", "2", "--json", *extra]) == 0
        rows.append(json.loads(capsys.readouterr().out, parse_constant=_no_nan))
    assert rows[0]["waypoints"] is False and rows[1]["waypoints"] is True
    assert rows[1]["sr"] == rows[0]["sr"] and rows[1]["ap"] == pytest.approx(rows[0]["ap"])


def test_a_file_that_records_the_waypoint_planner_loads_with_it(policy_file):
    """``sesn.training.ship --waypoints`` writes the planner's settings into the policy file:
    auto then loads it with them, off without; a malformed entry names the field."""
    from sesn.agents import CheckpointError, load_policy
    from sesn.agents.checkpoint import load_checkpoint
    from sesn.agents.waypoints import WaypointConfig
    from sesn.training.ship import record_waypoints

    assert load_policy(policy_file).waypoints is None
    assert load_policy(policy_file, waypoints=True).waypoints == WaypointConfig()
    record_waypoints(policy_file, WaypointConfig(lookahead=4.0))
    assert load_policy(policy_file).waypoints == WaypointConfig(lookahead=4.0)
    assert load_policy(policy_file, waypoints=False).waypoints is None
    data = load_checkpoint(policy_file)
    data["waypoints"] = {"lookahead": "far"}
    save_checkpoint(policy_file, {k: v for k, v in data.items()
                                  if k not in ("format", "format_version", "sesn_version")})
    with pytest.raises(CheckpointError, match="waypoints.lookahead"):
        load_policy(policy_file)
