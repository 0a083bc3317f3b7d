"""Helpers for tests that run nodes in-process, with real rclpy and real DDS."""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator

import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter, parameter_value_to_python
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from dmp_kick.nodes.spin import spin_until_stopped


@contextlib.contextmanager
def ros_context() -> Iterator[Context]:
    """A context of its own, so a test's nodes never outlive it; pytest keeps its signals."""
    context = Context()
    rclpy.init(context=context, signal_handler_options=SignalHandlerOptions.NO)
    try:
        yield context
    finally:
        context.try_shutdown()


@contextlib.contextmanager
def spinning(context: Context, *nodes: Node) -> Iterator[SingleThreadedExecutor]:
    """Spin ``nodes`` on one executor in a background thread until the block ends."""
    executor = SingleThreadedExecutor(context=context)
    for node in nodes:
        executor.add_node(node)

    stop = threading.Event()
    logger = rclpy.logging.get_logger("test_spinning")

    def spin() -> None:
        # As the nodes spin: the wheels' conversion glitch costs one message, not the test's
        # whole executor.
        spin_until_stopped(executor, context, logger, stop)

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        yield executor
    finally:
        stop.set()
        # Joined first (the spin returns within its 0.1 s wait): shut down while spin_once ran,
        # the executor's guard condition was destroyed under it (InvalidHandle in the thread).
        thread.join(timeout=10)
        executor.shutdown()


def wait_for(condition: Callable[[], object], timeout: float, what: str) -> None:
    """Poll ``condition`` until it is true; fail the test naming ``what`` after ``timeout`` s."""
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.01)


LATCHED = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)


class StatusProbe:
    """The latest DiagnosticStatus on a node's ``~/status``, as (level, message, values)."""

    def __init__(self, node: Node, topic: str) -> None:
        self.level = b""
        self.message = ""
        self.values: dict[str, str] = {}
        self.history: list[tuple[bytes, str, dict[str, str]]] = []
        node.create_subscription(DiagnosticStatus, topic, self._on_status, LATCHED)

    def _on_status(self, status: DiagnosticStatus) -> None:
        self.level, self.message = status.level, status.message
        self.values = {kv.key: kv.value for kv in status.values}
        self.history.append((self.level, self.message, self.values))


def set_remote(client: AsyncParameterClient, name: str, value: object, timeout: float = 5.0):
    """Set one parameter of another node through its parameter service; the result message."""
    assert client.wait_for_services(timeout_sec=timeout), "parameter services not available"
    future = client.set_parameters([Parameter(name, value=value)])
    wait_for(future.done, timeout, f"set_parameters({name}={value!r})")
    return future.result().results[0]


def get_remote(client: AsyncParameterClient, name: str, timeout: float = 5.0) -> object:
    """Read one parameter of another node through its parameter service."""
    future = client.get_parameters([name])
    wait_for(future.done, timeout, f"get_parameters({name})")
    return parameter_value_to_python(future.result().values[0])
