"""Node processes on a ROS domain of their own, an in-process driver node, and /proc readings."""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions

from dmp_kick.kick_session import Session, SessionError, SessionOptions


class BenchError(RuntimeError):
    """A benchmark could not be run to the end; the message says which step and why."""


def bench_domain(group: int) -> int:
    """A ROS domain per benchmark group, derived from the pid so that parallel runs differ."""
    return 1 + (os.getpid() * 7919 + 17 * group) % 100


class NodeGroup:
    """Node processes started as ``dmp-kick kick`` starts them (``kick_session.Session``).

    Each node runs as ``python -m dmp_kick.nodes.<name> --ros-args --params-file
    config/<name>.yaml``, on ``domain`` with discovery limited to this machine; logs go to
    ``workdir/logs``.
    """

    def __init__(self, workdir: Path, domain: int) -> None:
        self.domain = domain
        env = dict(os.environ)
        env["ROS_DOMAIN_ID"] = str(domain)
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        workdir.mkdir(parents=True, exist_ok=True)
        self.session = Session(SessionOptions(out=workdir, progress=sys.stderr), env)

    @property
    def env(self) -> dict[str, str]:
        return self.session.env

    def start(self, name: str, *parameters: str) -> int:
        """Start node ``name`` with ``-p`` overrides; returns its pid."""
        return self.session.start(name, *parameters).process.pid

    def pid(self, name: str) -> int:
        for node in self.session.processes:
            if node.name == name:
                return node.process.pid
        raise KeyError(name)

    def names(self) -> list[str]:
        return [node.name for node in self.session.processes]

    def check_alive(self) -> None:
        try:
            self.session.check_alive()
        except SessionError as error:
            raise BenchError(str(error)) from error

    def stop(self, name: str | None = None, timeout: float = 10.0) -> None:
        self.session.stop(name, timeout)


@contextlib.contextmanager
def driver_node(
    name: str, domain: int, use_sim_time: bool = False
) -> Iterator[tuple[Node, SingleThreadedExecutor]]:
    """A node of the benchmark itself on ``domain``, in a context of its own."""
    context = Context()
    rclpy.init(context=context, domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    overrides = [Parameter("use_sim_time", value=True)] if use_sim_time else []
    node = Node(name, context=context, parameter_overrides=overrides)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        yield node, executor
    finally:
        executor.shutdown()
        node.destroy_node()
        context.try_shutdown()


def spin_until(
    executor: SingleThreadedExecutor,
    condition: Callable[[], bool],
    timeout: float,
    what: str,
    group: NodeGroup | None = None,
) -> None:
    """Spin until ``condition`` holds; BenchError after ``timeout`` s or if a node died."""
    deadline = time.monotonic() + timeout
    while not condition():
        executor.spin_once(timeout_sec=0.01)
        if group is not None:
            group.check_alive()
        if time.monotonic() > deadline:
            raise BenchError(f"timed out after {timeout:g} s waiting for {what}")


def spin_for(executor: SingleThreadedExecutor, seconds: float) -> None:
    deadline = time.monotonic() + seconds
    while (left := deadline - time.monotonic()) > 0.0:
        executor.spin_once(timeout_sec=min(left, 0.01))


def wait_for_nodes(
    node: Node,
    executor: SingleThreadedExecutor,
    names: list[str],
    group: NodeGroup,
    timeout: float = 60.0,
) -> None:
    """Until every node in ``names`` is on the graph."""
    spin_until(
        executor,
        lambda: set(names) <= set(node.get_node_names()),
        timeout,
        f"nodes {', '.join(names)} to come up",
        group,
    )


_CLOCK_TICKS = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of process ``pid`` so far, s (``/proc/<pid>/stat``)."""
    stat = Path(f"/proc/{pid}/stat").read_text()
    # The command name (field 2) may hold spaces; the fields after its closing ')' do not.
    fields = stat.rsplit(")", 1)[1].split()
    # utime and stime are fields 14 and 15 of the whole line, 12 and 13 after the name.
    return (int(fields[11]) + int(fields[12])) / _CLOCK_TICKS


def memory_kib(pid: int) -> dict[str, int]:
    """VmHWM (peak resident set) and VmRSS of process ``pid``, KiB (``/proc/<pid>/status``)."""
    values = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        key, _, rest = line.partition(":")
        if key in ("VmHWM", "VmRSS"):
            values[key] = int(rest.split()[0])
    return values
