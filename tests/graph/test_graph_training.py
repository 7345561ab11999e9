"""A short training run over the graph: the learner fed by the sim node, goals from curriculum."""

from __future__ import annotations

import csv

import pytest
from nodes_helpers import sim_node
from sesn_curriculum.curriculum_node import CurriculumNode
from sesn_policy.graph_training import GraphTrainer

from sesn.agents import load_policy
from sesn.training.config import TrainConfig

pytestmark = pytest.mark.slow


def test_short_training_run_over_the_graph(ros_graph, tmp_path):
    from rclpy.parameter import Parameter

    out = tmp_path / "run"
    sim = ros_graph.add(sim_node(ros_graph.context, scenario="empty", seed=4, markers_every=0))
    ros_graph.add(CurriculumNode(context=ros_graph.context, parameter_overrides=[
        Parameter("scenario", value="empty"),
        Parameter("checkpoint", value=str(out / "checkpoint.pt"))]))
    cfg = TrainConfig()
    cfg.env.scenario, cfg.env.num_envs = "empty", 1
    run = cfg.run
    run.total_env_steps, run.random_steps, run.learning_starts = 400, 100, 100
    run.batch_size, run.buffer_capacity, run.log_every_steps = 32, 10_000, 100
    run.save_buffer, run.checkpoint_minutes = False, 60.0
    trainer = GraphTrainer(cfg, "sesn", 0, out, ros_graph.node("trainer"), ros_graph.executor,
                           progress=False)
    summary = trainer.train()

    assert summary["env_steps"] == 400 and summary["updates"] > 0
    assert sim.steps_total == 400  # every env step was a world step of the sim node
    assert len(trainer.buffer) == 400
    with open(out / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == summary["episodes"] >= 1
    goals = {(r["goal_x"], r["goal_y"]) for r in rows}
    assert goals  # the curriculum node's first goal on "empty"
    # the rewards recomputed from the messages add up to the return the sim reported
    first = rows[0]
    steps = int(first["steps"])
    recomputed = trainer.buffer.reward[:steps].sum(axis=0)
    reported = [float(first[k]) for k in ("ret_s", "ret_e", "ret_m")]
    assert recomputed == pytest.approx(reported, abs=0.05)
    assert load_policy(out / "final.pt").method == "sesn"
    assert (out / "policy.pt").is_file()


def test_sesn_train_backend_ros_runs_the_nodes_as_processes(tmp_path):
    """`sesn train --backend ros`: sim and curriculum nodes started from their entry scripts."""
    import subprocess
    import sys

    import yaml

    from sesn.training.config import config_to_dict

    cfg = TrainConfig()
    cfg.env.scenario = "empty"
    run = cfg.run
    run.total_env_steps, run.random_steps, run.learning_starts = 300, 100, 100
    run.batch_size, run.buffer_capacity, run.log_every_steps = 32, 10_000, 100
    run.save_buffer, run.checkpoint_minutes = False, 60.0
    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(config_to_dict(cfg)))
    out = tmp_path / "run"

    proc = subprocess.run(
        [sys.executable, "-m", "sesn.cli", "train", "--backend", "ros", "--config", str(config),
         "--seed", "3", "--out", str(out), "--no-progress"],
        capture_output=True, text=True, timeout=240)

    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    # sim and curriculum stopped cleanly; if not, their logs say where they were (a CI run
    # once saw the sim ignore SIGINT and SIGTERM, killed after 13 s: not reproduced since)
    logs = "".join(f"\n--- {p.name}:\n{p.read_text()[-2000:]}"
                   for p in sorted((out / "node_logs").glob("*.log")))
    assert "nodes exited with" not in proc.stdout, proc.stdout[-2000:] + logs
    assert load_policy(out / "final.pt").method == "sesn"
    with open(out / "progress.csv") as f:
        assert int(float(list(csv.DictReader(f))[-1]["env_steps"])) == 300
