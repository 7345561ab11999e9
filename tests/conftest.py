"""Shared test set-up: DDS stays on this machine, every test gets its own ROS domain,
and the ``ros_graph`` fixture gives an rclpy context with a SingleThreadedExecutor."""

from __future__ import annotations

import itertools
import os
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import pytest

if TYPE_CHECKING:
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

# Set before rclpy is imported anywhere, so no test can talk beyond localhost.
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
os.environ.pop("ROS_LOCALHOST_ONLY", None)
# Installed packages live in the venv prefix (see scripts/setup.sh).
os.environ.setdefault("AMENT_PREFIX_PATH", sys.prefix)

# Domains 1..200: start at an offset derived from the process id, so that two test runs on
# one machine (a developer's and CI's) are unlikely to share a domain at the same time.
_MAX_DOMAIN = 200
_domain_ids = itertools.count((os.getpid() * 37) % _MAX_DOMAIN)


@pytest.fixture(autouse=True)
def ros_domain_id(monkeypatch: pytest.MonkeyPatch) -> int:
    """A ROS_DOMAIN_ID of this test's own, also exported for the processes it starts."""
    domain = 1 + next(_domain_ids) % _MAX_DOMAIN
    monkeypatch.setenv("ROS_DOMAIN_ID", str(domain))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    return domain


@dataclass
class RosGraph:
    """An rclpy context and executor for one test; nodes made here are spun and destroyed."""

    context: Context
    executor: SingleThreadedExecutor
    nodes: list[Node] = field(default_factory=list)

    def add(self, node: Node) -> Node:
        """Spin ``node`` in this graph's executor and destroy it at the end of the test."""
        self.executor.add_node(node)
        self.nodes.append(node)
        return node

    def node(self, name: str) -> Node:
        from rclpy.node import Node

        return self.add(Node(name, context=self.context))

    def spin_until(self, done: Callable[[], bool], timeout: float = 10.0) -> bool:
        """Spin until ``done()`` is true or ``timeout`` seconds pass; return ``done()``."""
        deadline = time.monotonic() + timeout
        while not done() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return done()


@pytest.fixture
def ros_graph(ros_domain_id: int) -> Iterator[RosGraph]:
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor

    context = Context()
    rclpy.init(context=context, domain_id=ros_domain_id)
    executor = SingleThreadedExecutor(context=context)
    graph = RosGraph(context, executor)
    try:
        yield graph
    finally:
        for node in graph.nodes:
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        context.try_shutdown()
