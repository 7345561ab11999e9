"""The nodes as separate processes started from their entry scripts; bags from the recorder."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from nodes_helpers import policy_checkpoint, policy_node
from rclpy.parameter import Parameter
from sesn_bringup.exit_status import TEARDOWN_EXPIRED, stopped_cleanly
from sesn_bringup.node_main import TEARDOWN_DEADLINE_S
from sesn_bringup.recorder_node import RecorderNode
from sesn_bringup.up import POLICY_ODOM_SUBSCRIPTIONS, Child, Stack
from sesn_sim.session import SimSession

from sesn.metrics import aggregate
from sesn.outcome import Outcome
from sesn.ros_bag import bag_summary, metrics_from_bag, path_length_from_odom, recorded_episodes
from sesn_msgs.msg import EpisodeOutcome
from sesn_msgs.srv import ResetEpisode

pytestmark = pytest.mark.slow


def child_pids(pid: int) -> set[int]:
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.add(int(entry.name))
    return found


def alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    stat = Path(f"/proc/{pid}/stat").read_text()
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def test_two_processes_and_a_bag_agree_with_episode_messages(ros_graph, tmp_path):
    checkpoint = policy_checkpoint(tmp_path)
    stack = Stack(log_dir=tmp_path / "logs", echo=False)
    stack.start("sim", {"scenario": "empty", "seed": 3, "wait_for_goal": True})
    stack.start("policy", {"checkpoint": str(checkpoint), "use_sim_time": True})
    bag = tmp_path / "bag"
    recorder = ros_graph.add(RecorderNode(context=ros_graph.context, parameter_overrides=[
        Parameter("out", value=str(bag))]))
    probe = ros_graph.node("probe")
    live: list[EpisodeOutcome] = []
    probe.create_subscription(EpisodeOutcome, "/episode", live.append, 100)
    reset = probe.create_client(ResetEpisode, "/reset_episode")
    try:
        # the recorder must hear the sim before the first episode starts (a holding sim
        # re-sends /odom and /clock every kick_period)
        assert ros_graph.spin_until(lambda: reset.service_is_ready()
                                    and probe.count_publishers("/cmd_vel") == 1
                                    and recorder.writer.counts["/odom"] > 0
                                    and recorder.writer.counts["/clock"] > 0, timeout=60)
        for k, goal in enumerate([(4.0, 2.0), (5.0, 2.5), (3.5, 1.8)]):
            request = ResetEpisode.Request(seed=10 + k, use_goal=True)
            request.goal.x, request.goal.y = goal
            future = reset.call_async(request)
            assert ros_graph.spin_until(future.done) and future.result().success
            assert ros_graph.spin_until(lambda k=k: len(live) == k + 1, timeout=30)
        assert not stack.died()
        assert ros_graph.spin_until(lambda: recorder.writer.counts["/episode"] == 3)
        # /episode and the final /odom travel on different topics: /episode may be taken
        # first, so let the last episode's final poses arrive before the recorder closes
        ros_graph.spin_until(lambda: False, timeout=0.5)
    finally:
        codes = stack.stop()
        recorder.close()
    assert codes == {"policy": 0, "sim": 0}
    assert all(not alive(c.proc.pid) for c in stack.children)

    summary = bag_summary(bag)
    assert summary["storage"] == "mcap" and (bag / "metadata.yaml").is_file()
    assert summary["topics"]["/episode"]["type"] == "sesn_msgs/msg/EpisodeOutcome"
    assert summary["topics"]["/episode"]["count"] == 3
    episodes = recorded_episodes(bag)
    assert [e.episode for e in episodes] == [m.episode for m in live]
    for e, m in zip(episodes, live, strict=True):
        assert (e.metrics.steps, e.metrics.path_length, e.metrics.seed) == (
            m.steps, m.path_length, m.seed)
        np.testing.assert_array_equal(e.metrics.vector_return, m.vector_return)
        # the /odom track in the bag re-measures the path length the sim reported
        assert path_length_from_odom(e.trajectory) == pytest.approx(m.path_length, rel=1e-6)
    from_bag = metrics_from_bag(bag)
    from_live = aggregate([SimSessionMetrics(m) for m in live])
    for key in ("sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std"):
        assert from_bag[key] == pytest.approx(from_live[key], nan_ok=True)
    assert from_bag["n"] == 3


class SimSessionMetrics:
    """The EpisodeMetrics view of an /episode message received live (for aggregate)."""

    def __init__(self, msg: EpisodeOutcome) -> None:
        self.outcome = Outcome.from_status(msg.status).value
        self.time, self.path_length = msg.time, msg.path_length
        self.avg_curvature = msg.average_curvature


def test_sesn_up_record_waits_for_every_odom_subscription_of_the_policy_node(ros_graph, tmp_path):
    """`sesn up --record` lets the sim step once /odom has the policy node's subscriptions and
    the recorder's; counted short, the sim stepped before the recorder had subscribed."""
    policy = ros_graph.add(policy_node(ros_graph.context, checkpoint=policy_checkpoint(tmp_path)))
    made = [s for s in policy.subscriptions if s.topic_name == "/odom"]
    assert len(made) == POLICY_ODOM_SUBSCRIPTIONS


def _ignore_sigint() -> None:  # runs in the child before exec, as `cmd &` in a script does
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.parametrize("inherited", ["default", "ignored"])
def test_sesn_up_forwards_ctrl_c_and_leaves_no_orphans(tmp_path, inherited):
    """Also when started with SIGINT ignored (a background command of a shell without job
    control): the stack must still stop on SIGINT."""
    checkpoint = policy_checkpoint(tmp_path)
    bag = tmp_path / "upbag"
    env = dict(os.environ)
    proc = subprocess.Popen(
        [sys.executable, "-m", "sesn.cli", "up", "--scenario", "empty", "--no-curriculum",
         "--checkpoint", str(checkpoint), "--real-time-factor", "5", "--record", str(bag)],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
        preexec_fn=_ignore_sigint if inherited == "ignored" else None)
    lines: list[str] = []
    deadline = time.monotonic() + 90
    assert proc.stdout is not None
    driven = False
    while time.monotonic() < deadline and not driven:
        line = proc.stdout.readline()
        lines.append(line)
        driven = re.search(r"episode 0 (success|collision|timeout)", line) is not None
    children = child_pids(proc.pid)
    if not driven:
        proc.kill()
    assert driven, "no whole episode within 90 s:\n" + "".join(lines)
    assert len(children) == 3, "".join(lines)
    proc.send_signal(signal.SIGINT)
    try:
        # Stack.stop bounds the stop at ~27 s (one shared deadline per stage); the rest is
        # reading the bag back
        rest, _ = proc.communicate(timeout=45)
    except subprocess.TimeoutExpired:
        proc.kill()
        rest, _ = proc.communicate()
        pytest.fail("sesn up had not exited 45 s after SIGINT:\n" + "".join(lines) + rest)
    output = "".join(lines) + rest
    assert proc.returncode == 0, output
    assert "stopped: policy 0, sim 0, recorder 0" in output
    assert not any(alive(pid) for pid in children)
    # the bag holds the first episode from its start (the sim waited for the recorder): its
    # /odom track has a pose per step and re-measures the path length the sim reported (how
    # many steps an episode lasts depends on the policy and on rate-mode timing)
    first = recorded_episodes(bag)[0]
    assert first.episode == 0
    assert len(first.trajectory) >= first.metrics.steps >= 1
    assert path_length_from_odom(first.trajectory) == pytest.approx(first.metrics.path_length,
                                                                    rel=1e-6)
    assert bag_summary(bag)["topics"]["/odom"]["count"] >= len(first.trajectory)
    assert metrics_from_bag(bag)["n"] >= 1


HUNG_NODE = """
import signal, time
from rclpy.node import Node
from sesn_bringup.node_main import run_node

class Hung(Node):
    def __init__(self):
        super().__init__("hung_node")
        self.create_timer(0.05, self.stuck_in_a_callback)

    def stuck_in_a_callback(self):
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        print("stuck", flush=True)
        while True:
            time.sleep(0.1)

run_node("hung_node", Hung)
"""


def test_a_node_that_ignores_sigint_leaves_its_stacks_in_its_log():
    """A node hung in a callback: the stack's stop escalates, and the node's output (its log)
    says where it was (run_node's SIGUSR1 dump), so a hang in CI can be read afterwards."""
    proc = subprocess.Popen([sys.executable, "-c", HUNG_NODE], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "stuck"
    stack = Stack(echo=False)
    stack.children.append(Child("hung", ["hung"], proc))
    codes = stack.stop(timeout=1.0)
    output = proc.stdout.read()
    assert codes["hung"] in (-signal.SIGTERM, -signal.SIGKILL), output
    assert "most recent call first" in output and "stuck_in_a_callback" in output, output


STUCK_IN_TEARDOWN = """
import ctypes
from rclpy.node import Node
from sesn_bringup.node_main import run_node

class StuckInTeardown(Node):
    def __init__(self):
        super().__init__("stuck_in_teardown")
        self.create_timer(0.05, self.ready)

    def ready(self):
        print("spinning", flush=True)

    def destroy_node(self):
        # what a hang inside the middleware looks like: stuck in C with the GIL held
        # (PyDLL does not release it), so no Python code can run in this process any more
        ctypes.PyDLL(None).sleep(60)

run_node("stuck_in_teardown", StuckInTeardown,
         on_exit=lambda node: print("exit work done", flush=True))
"""


def test_a_node_stuck_in_teardown_ends_itself_after_its_exit_work():
    """Fast DDS can hang in destroy_node; run_node's teardown deadline then writes the stacks
    and ends the process (SIGALRM from C), and the bring-up counts it as stopped."""
    proc = subprocess.Popen([sys.executable, "-c", STUCK_IN_TEARDOWN], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "spinning"
    stack = Stack(echo=False)
    stack.children.append(Child("stuck", ["stuck"], proc))
    t0 = time.monotonic()
    codes = stack.stop(timeout=TEARDOWN_DEADLINE_S + 20.0)
    took = time.monotonic() - t0
    output = proc.stdout.read()
    assert codes["stuck"] == TEARDOWN_EXPIRED, output
    assert stopped_cleanly(codes["stuck"]) and not stopped_cleanly(-signal.SIGKILL)
    assert took < TEARDOWN_DEADLINE_S + 10.0, (took, output)  # its own deadline, no escalation
    assert "exit work done" in output, output
    assert "most recent call first" in output and "destroy_node" in output, output


def test_sigusr1_dumps_a_running_node_s_stacks_and_it_goes_on(tmp_path):
    stack = Stack(log_dir=tmp_path / "logs", echo=False)
    sim = stack.start("sim", {"scenario": "empty", "seed": 3, "wait_for_goal": True},
                      ready_text="waiting for a goal")
    log = tmp_path / "logs" / "sim.log"
    try:
        assert stack.wait_ready(sim, timeout=60)
        sim.proc.send_signal(signal.SIGUSR1)
        deadline = time.monotonic() + 10
        while "most recent call first" not in log.read_text() and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)
        assert sim.proc.poll() is None
    finally:
        codes = stack.stop()
    assert "most recent call first" in log.read_text()
    assert codes == {"sim": 0}


def test_session_rejects_a_bad_reset_without_changing_state():
    session = SimSession("empty", seed=0)
    session.reset()
    before = (session.episode, session.seed, session.goal, session.pose)
    for kwargs in ({"goal": (50.0, 1.0)}, {"start": (5.0, 5.0, float("nan"))},
                   {"scenario": "no_such_map"}):
        with pytest.raises(Exception):  # noqa: B017 (ValueError or ScenarioError)
            session.reset(**kwargs)
    assert (session.episode, session.seed, session.goal, session.pose) == before


def test_demo_writes_bag_metrics_and_picture(tmp_path):
    import json

    checkpoint = policy_checkpoint(tmp_path)
    out = tmp_path / "demo"
    proc = subprocess.run(
        [sys.executable, "-m", "sesn.cli", "demo", "--out", str(out), "--scenario", "empty",
         "--goals", "1", "--checkpoint", str(checkpoint)],
        capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["n"] == 2 and metrics["episodes"] == 2  # one goal, two preferences
    assert {"sr", "cr", "tr", "at", "ap", "ac", "at_std", "ap_std", "ac_std"} <= set(metrics)
    assert metrics["node_exit_codes"] == {"policy": 0, "sim": 0, "recorder": 0}
    assert [p["preference"] for p in metrics["by_preference"]] == [[0.1, 0.8, 0.1],
                                                                  [0.8, 0.1, 0.1]]
    # the style figures come from the bag's /episode messages (the empty room has no people)
    for row in metrics["by_preference"]:
        assert row["speed"] > 0.0 and row["clearance_obstacles"] > 0.0
        assert row["clearance_people"] is None  # no person: not measured, not 0
    episodes = metrics["per_episode"]
    assert episodes[0]["seed"] == episodes[1]["seed"]  # the same goal, the same world draw
    assert (out / "trajectories.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert metrics_from_bag(out / "bag")["n"] == 2
    assert "metrics from the bag" in proc.stdout

    # `sesn evaluate --bag` reads the same bag back: the same figures as the demo wrote
    evaluated = subprocess.run(
        [sys.executable, "-m", "sesn.cli", "evaluate", "--bag", str(out / "bag"), "--json"],
        capture_output=True, text=True, timeout=60)
    assert evaluated.returncode == 0, evaluated.stderr[-2000:]
    from_bag = json.loads(evaluated.stdout)
    for key in ("sr", "cr", "tr", "at", "ap", "ac", "n", "speed", "jerk"):
        assert from_bag[key] == pytest.approx(metrics[key], nan_ok=True), key
    table = subprocess.run(
        [sys.executable, "-m", "sesn.cli", "evaluate", "--bag", str(out / "bag")],
        capture_output=True, text=True, timeout=60)
    assert table.returncode == 0 and "| empty | all |" in table.stdout, table.stdout


@pytest.mark.parametrize(("package", "node", "param", "complaint"), [
    ("sesn_sim", "sim_node", "mode:=fast", "mode must be one of"),
    ("sesn_policy", "policy_node", "stale_timeout:=-1.0", "stale_timeout must be >= 0"),
])
def test_entry_scripts_stop_with_one_line_on_a_bad_parameter(package, node, param, complaint):
    from sesn_bringup.up import entry_script

    proc = subprocess.run([str(entry_script(package, node)), "--ros-args", "-p", param],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert complaint in proc.stderr and "Traceback" not in proc.stderr
