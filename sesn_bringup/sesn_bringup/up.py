"""``sesn up``: start the sim, policy and curriculum nodes (and a recorder) as separate processes.

    sesn up --scenario difficult --preference 0.2,0.7,0.1 --record out/run1
    pref 0.7,0.2,0.1          <- typed while it runs: publishes /preference (latched)
    goal 12,20                <- publishes /goal_pose

This is the launch file that ROS 2 wheels cannot give us: each node runs from its installed
entry script (``<prefix>/lib/<package>/<node>``, what ``ros2 run <package> <node>`` runs) with
its installed params YAML (``<prefix>/share/<package>/config/<node>.yaml``) and ``-p``
overrides; the output of each is prefixed with its name. Ctrl-C (or SIGTERM) is forwarded as
SIGINT to every node, publishers first and the recorder last, so the bag is closed; a node that
does not stop in time gets SIGUSR1 (its threads' stacks go to its log: where it hung), SIGTERM,
then SIGKILL. Children also get SIGTERM if this process dies
(PR_SET_PDEATHSIG), so no orphan is left behind. Exit status: 0 after a clean Ctrl-C (a node that
ended itself by its teardown deadline, after its exit work, counts as stopped: see node_main),
1 when a node died on its own or had to be killed.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import importlib
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from sesn_bringup.exit_status import TEARDOWN_EXPIRED, stopped_cleanly

NODES: dict[str, tuple[str, str]] = {
    "sim": ("sesn_sim", "sim_node"),
    "policy": ("sesn_policy", "policy_node"),
    "curriculum": ("sesn_curriculum", "curriculum_node"),
    "recorder": ("sesn_bringup", "recorder_node"),
}
"""Short name -> (ROS package, executable)."""
STOP_ORDER = ("policy", "curriculum", "sim", "recorder")
"""Publishers first, the recorder last (it must see everything and close the bag)."""
RECORDER_DRAIN_S = 1.0
"""Seconds the recorder keeps spinning after the publishers stopped: the last messages (an
/episode published just before Ctrl-C) may still be on their way through DDS."""


def prefixes() -> list[Path]:
    """Install prefixes to search: AMENT_PREFIX_PATH, then this interpreter's prefix (the venv)."""
    found = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    if Path(sys.prefix) not in found:
        found.append(Path(sys.prefix))
    return found


def entry_script(package: str, executable: str) -> Path:
    """The installed entry script of a node, as ``ros2 run`` finds it."""
    for prefix in prefixes():
        path = prefix / "lib" / package / executable
        if path.is_file() and os.access(path, os.X_OK):
            return path
    raise FileNotFoundError(f"no executable {package}/{executable} under lib/ of "
                            f"{[str(p) for p in prefixes()]}: run `make setup`")


def params_file(package: str, executable: str) -> Path | None:
    for prefix in prefixes():
        path = prefix / "share" / package / "config" / f"{executable}.yaml"
        if path.is_file():
            return path
    return None


def ros_value(value: Any) -> str:
    """A parameter value as `-p name:=value` text (YAML)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(ros_value(v) for v in value) + "]"
    if isinstance(value, str):
        return f"'{value}'" if value == "" or value[0] in "[{" else value
    return repr(value)


def node_command(name: str, params: dict[str, Any]) -> list[str]:
    package, executable = NODES[name]
    cmd = [str(entry_script(package, executable)), "--ros-args"]
    base = params_file(package, executable)
    if base is not None:
        cmd += ["--params-file", str(base)]
    for key, value in params.items():
        cmd += ["-p", f"{key}:={ros_value(value)}"]
    return cmd


def _die_with_parent() -> None:  # runs in the child between fork and exec
    with contextlib.suppress(OSError):
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


@dataclass
class Child:
    name: str
    cmd: list[str]
    proc: subprocess.Popen
    log: IO[str] | None = None
    stopping: bool = False
    thread: threading.Thread | None = None
    ready_text: str | None = None
    """A line containing this text marks the node as ready (see Stack.wait_ready)."""
    ready: threading.Event = field(default_factory=threading.Event)
    params: dict[str, Any] = field(default_factory=dict)
    env: dict[str, str] | None = None


@dataclass
class Stack:
    """Node processes started from their entry scripts, with prefixed output."""

    log_dir: Path | None = None
    echo: bool = True
    children: list[Child] = field(default_factory=list)
    _print_lock: threading.Lock = field(default_factory=threading.Lock)

    def start(self, name: str, params: dict[str, Any], env: dict[str, str] | None = None,
              ready_text: str | None = None) -> Child:
        cmd = node_command(name, params)
        child_env = dict(os.environ if env is None else env)
        child_env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
        child_env["PYTHONUNBUFFERED"] = "1"
        child_env["RCUTILS_LOGGING_BUFFERED_STREAM"] = "1"
        child_env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                bufsize=1, env=child_env, start_new_session=True,
                                preexec_fn=_die_with_parent)
        log = None
        if self.log_dir is not None:
            self.log_dir.mkdir(parents=True, exist_ok=True)
            # appended: a node restarted after a fault keeps its earlier log
            log = open(self.log_dir / f"{name}.log", "a")  # noqa: SIM115 (closed in stop)
        child = Child(name, cmd, proc, log, ready_text=ready_text, params=dict(params), env=env)
        child.thread = threading.Thread(target=self._pump, args=(child,), daemon=True)
        child.thread.start()
        self.children.append(child)
        return child

    def _pump(self, child: Child) -> None:
        assert child.proc.stdout is not None
        width = max(len(n) for n in NODES)
        for line in child.proc.stdout:
            if child.ready_text is not None and child.ready_text in line:
                child.ready.set()
            if child.log is not None:
                child.log.write(line)
            if self.echo:
                with self._print_lock:
                    sys.stdout.write(f"[{child.name:<{width}}] {line}")
                    sys.stdout.flush()

    def wait_ready(self, child: Child, timeout: float = 30.0) -> bool:
        """Wait until ``child`` printed its ready text; False if it died or timed out."""
        deadline = time.monotonic() + timeout
        while not child.ready.wait(0.1):
            if child.proc.poll() is not None or time.monotonic() > deadline:
                return False
        return True

    def current(self, name: str) -> Child:
        """The latest child started under ``name``."""
        for child in reversed(self.children):
            if child.name == name:
                return child
        raise KeyError(f"no node '{name}' was started")

    def kill(self, name: str, sig: int = signal.SIGKILL, timeout: float = 10.0) -> int:
        """Send ``sig`` to the node (a fault, not a stop: no escalation); its exit status."""
        child = self.current(name)
        child.stopping = True
        child.proc.send_signal(sig)
        return child.proc.wait(timeout)

    def restart(self, name: str, ready_text: str | None = None) -> Child:
        """Start ``name`` again with the parameters and environment it was started with."""
        old = self.current(name)
        if old.proc.poll() is None:
            raise RuntimeError(f"{name} is still running (pid {old.proc.pid})")
        return self.start(name, old.params, env=old.env, ready_text=ready_text)

    def died(self) -> list[Child]:
        """Children that exited without being asked to."""
        return [c for c in self.children if c.proc.poll() is not None and not c.stopping]

    def wait_any(self, poll: float = 0.2) -> list[Child]:
        """Block until a child exits on its own (returns those)."""
        while True:
            dead = self.died()
            if dead:
                return dead
            time.sleep(poll)

    def stop(self, timeout: float = 10.0) -> dict[str, int]:
        """SIGINT the publishers together, then the recorder; escalate to SIGTERM/SIGKILL.

        Returns name -> return code. The publishers share one deadline (not one each), so a
        loaded machine where every node is slow to shut down still stops within about
        2 x timeout + RECORDER_DRAIN_S + 6 s."""
        for child in self.children:
            child.stopping = True
        publishers = [c for c in self.children if c.name != "recorder"]
        recorders = [c for c in self.children if c.name == "recorder"]
        self._interrupt(publishers, timeout)
        if publishers and any(c.proc.poll() is None for c in recorders):
            time.sleep(RECORDER_DRAIN_S)
        self._interrupt(recorders, timeout)
        order = sorted(self.children, key=lambda c: STOP_ORDER.index(c.name)
                       if c.name in STOP_ORDER else -1)
        codes = {child.name: child.proc.returncode for child in order}
        for name, code in codes.items():
            if code == TEARDOWN_EXPIRED:
                self._say(f"{name} had done its exit work, then its middleware teardown hung: "
                          "it ended itself by its deadline (stacks in its log)")
        for child in self.children:
            if child.thread is not None:
                child.thread.join(2.0)
            if child.log is not None:
                child.log.close()
        return codes

    def _interrupt(self, children: Sequence[Child], timeout: float) -> None:
        """SIGINT these children at once and wait for all of them until one deadline; those
        still running then get SIGUSR1 (a stack dump, see node_main), SIGTERM, and 3 s later
        SIGKILL."""
        running = [c for c in children if c.proc.poll() is None]
        for child in running:
            child.proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + timeout
        for child in running:
            try:
                child.proc.wait(max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                self._say(f"{child.name} did not stop {timeout:g} s after SIGINT: SIGTERM "
                          "(its stacks are in its log)")
                child.proc.send_signal(signal.SIGUSR1)  # run_node: dump every thread's stack
                time.sleep(0.5)  # let the dump reach the pipe before SIGTERM
                child.proc.terminate()
        for child in running:
            if child.proc.poll() is None:
                try:
                    child.proc.wait(3.0)
                except subprocess.TimeoutExpired:
                    self._say(f"{child.name} did not stop after SIGTERM: SIGKILL")
                    child.proc.kill()
                    child.proc.wait()

    def _say(self, text: str) -> None:
        with self._print_lock:
            print(f"sesn: {text}", flush=True)


class Operator:
    """Publishes /preference (latched) and /goal_pose from this process: the stand-in for
    `ros2 topic pub`, driven by lines on stdin ("pref S,E,M", "goal X,Y")."""

    def __init__(self) -> None:
        import rclpy
        from geometry_msgs.msg import PoseStamped
        from rclpy.context import Context
        from rclpy.signals import SignalHandlerOptions

        from sesn_bringup.qos import LATCHED, STREAM

        msgs = importlib.import_module("sesn_msgs.msg")
        self.context = Context()
        rclpy.init(context=self.context, signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node("sesn_operator", context=self.context)
        self.Preference, self.PoseStamped = msgs.Preference, PoseStamped
        self.pref_pub = self.node.create_publisher(msgs.Preference, "/preference", LATCHED)
        self.goal_pub = self.node.create_publisher(PoseStamped, "/goal_pose", STREAM)

    def preference(self, w: Sequence[float]) -> None:
        self.pref_pub.publish(self.Preference(safety=float(w[0]), efficiency=float(w[1]),
                                              smoothness=float(w[2])))

    def goal(self, x: float, y: float) -> None:
        msg = self.PoseStamped()
        msg.header.frame_id = "map"
        msg.pose.position.x, msg.pose.position.y = x, y
        msg.pose.orientation.w = 1.0
        self.goal_pub.publish(msg)

    def command(self, line: str) -> str:
        """Execute one console line; returns what happened."""
        words = line.replace(",", " ").split()
        if not words:
            return ""
        try:
            if words[0] in ("pref", "preference") and len(words) == 4:
                w = parse_preference(",".join(words[1:]))
                self.preference(w)
                return f"published /preference {w}"
            if words[0] == "goal" and len(words) == 3:
                x, y = float(words[1]), float(words[2])
                self.goal(x, y)
                return f"published /goal_pose ({x}, {y})"
        except ValueError as exc:
            return f"not published: {exc}"
        return "commands: 'pref S,E,M' (publish /preference), 'goal X,Y' (publish /goal_pose)"

    def console(self, say: Any) -> None:
        """Read commands from stdin until EOF (run in a daemon thread)."""
        for line in sys.stdin:
            answer = self.command(line)
            if answer:
                say(answer)

    def close(self) -> None:
        self.node.destroy_node()
        self.context.try_shutdown()


def parse_preference(text: str) -> list[float]:
    from sesn.preferences import validate_preference

    try:
        values = [float(x) for x in text.split(",")]
    except ValueError as exc:
        raise ValueError(f"preference '{text}' is not three comma-separated numbers") from exc
    return [float(x) for x in validate_preference(values)]


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", default="difficult",
                        help="shipped scenario name or YAML path (default: difficult)")
    parser.add_argument("--preference", default=None, metavar="S,E,M",
                        help="initial preference w (until /preference says otherwise)")
    parser.add_argument("--record", default=None, metavar="BAG",
                        help="also record the default topics to this new bag directory")
    parser.add_argument("--checkpoint", default="", help="policy checkpoint (default: shipped)")
    parser.add_argument("--mode", choices=("rate", "lockstep"), default="rate",
                        help="sim timing: rate (wall clock, default) or lockstep")
    parser.add_argument("--real-time-factor", type=float, default=1.0,
                        help="rate mode: run the world this many times faster than real time")
    parser.add_argument("--seed", type=int, default=0, help="seed of the sim's episodes")
    parser.add_argument("--wait-for-goal", action="store_true",
                        help="hold each episode until a goal arrives on /goal_pose")
    parser.add_argument("--no-curriculum", action="store_true",
                        help="do not start the curriculum node")


POLICY_ODOM_SUBSCRIPTIONS = 2
"""/odom subscriptions of the policy node: its controller's and its /navigate_to_goal server's.
Counting the node as one let the sim step before the recorder had subscribed, and the bag then
lacked the first poses of episode 0 (CI, stops 38-39)."""


def sensor_range(checkpoint: str) -> float:
    """The simulated LiDAR's range: the policy's (``checkpoint``, "" = the shipped default), so
    the sim gives it the scans it was trained on; the paper's 3.5 m when the file does not load
    (the policy node then reports the file and stands still)."""
    from sesn.agents import DEFAULT_WEIGHTS, CheckpointError
    from sesn.agents.policy import trained_lidar_range
    from sesn.world.lidar import LIDAR_RANGE

    try:
        return trained_lidar_range(checkpoint or DEFAULT_WEIGHTS)
    except (CheckpointError, OSError):
        return LIDAR_RANGE


def stack_params(args: argparse.Namespace) -> dict[str, dict[str, Any]]:
    sim: dict[str, Any] = {"scenario": args.scenario, "mode": args.mode,
                           "real_time_factor": float(args.real_time_factor), "seed": args.seed,
                           "wait_for_goal": bool(args.wait_for_goal),
                           "lidar_range": sensor_range(args.checkpoint),
                           # with a recorder: no step before it and the policy hear /odom, so
                           # the bag has the first episode from its start
                           "wait_for_subscribers":
                               POLICY_ODOM_SUBSCRIPTIONS + 1 if args.record else 0}
    policy: dict[str, Any] = {"checkpoint": args.checkpoint, "use_sim_time": True,
                              "scenario": args.scenario}
    if args.preference:
        w = parse_preference(args.preference)
        sim["preference"] = w
        policy["preference"] = w
    return {"sim": sim, "policy": policy}


def run(args: argparse.Namespace) -> int:
    try:
        params = stack_params(args)
        if args.record and Path(args.record).exists():
            raise ValueError(f"--record {args.record}: already exists")
        for name in ("sim", "policy", "recorder"):
            entry_script(*NODES[name])
    except (ValueError, FileNotFoundError) as exc:
        print(f"sesn up: {exc}", file=sys.stderr)
        return 2
    stack = Stack()
    interrupted = threading.Event()

    def on_stop_signal(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, on_stop_signal)
    # SIGINT explicitly too: a shell without job control starts background commands with
    # SIGINT ignored, Python keeps an inherited SIG_IGN, and Ctrl-C would then stop nothing
    previous_int = signal.signal(signal.SIGINT, on_stop_signal)
    dead: Sequence[Child] = []
    operator = None
    try:
        if args.record:
            # the recorder subscribes before the sim starts, so the bag misses nothing
            recorder = stack.start("recorder", {"out": str(Path(args.record).resolve())},
                                   ready_text="recording ")
            if not stack.wait_ready(recorder):
                stack._say("the recorder did not come up: the other nodes are not started")
                dead = [recorder]
        if not dead:
            stack.start("sim", params["sim"])
            stack.start("policy", params["policy"])
            if not args.no_curriculum:
                try:
                    entry_script(*NODES["curriculum"])
                    stack.start("curriculum", {"scenario": args.scenario,
                                               "checkpoint": args.checkpoint})
                except FileNotFoundError as exc:
                    stack._say(f"curriculum node not started: {exc}")
            operator = Operator()
            if args.preference:
                operator.preference(parse_preference(args.preference))
            threading.Thread(target=operator.console, args=(stack._say,), daemon=True).start()
            stack._say("nodes started; type 'pref S,E,M' or 'goal X,Y' + Enter to publish, "
                       "Ctrl-C stops them")
            dead = stack.wait_any()
            for child in dead:
                stack._say(f"{child.name} exited with status {child.proc.returncode}")
    except KeyboardInterrupt:
        interrupted.set()
    finally:
        signal.signal(signal.SIGTERM, previous)
        signal.signal(signal.SIGINT, previous_int)
        if operator is not None:
            operator.close()
        codes = stack.stop()
    stack._say("stopped: " + ", ".join(f"{n} {c}" for n, c in codes.items()))
    if args.record:
        from sesn.ros_bag import BagError, bag_summary

        try:
            summary = bag_summary(args.record)
            stack._say(f"bag {args.record}: {summary['messages']} messages")
        except BagError as exc:
            stack._say(str(exc))
            return 1
    bad = [n for n, c in codes.items() if not stopped_cleanly(c)]
    return 1 if dead or bad else 0
