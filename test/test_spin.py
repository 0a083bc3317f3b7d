"""Node processes: rclpy's conversion glitch costs one message, any other error stops the node,
and SIGINT/SIGTERM stop it between callbacks, never inside one."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import threading

import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from ros_helpers import ros_context, wait_for
from std_msgs.msg import Int32

from dmp_kick.nodes.qos import RELIABLE_10
from dmp_kick.nodes.spin import CONVERSION_GLITCH, spin_until_stopped


class FailingOnce(Node):
    """Takes Int32 messages; handling the first one fails with ``error``."""

    def __init__(self, context, error: RuntimeError) -> None:
        super().__init__("failing_once", context=context)
        self.error: RuntimeError | None = error
        self.received: list[int] = []
        self.create_subscription(Int32, "numbers", self._on_number, RELIABLE_10)

    def _on_number(self, message: Int32) -> None:
        if self.error is not None:
            error, self.error = self.error, None
            raise error
        self.received.append(message.data)


def _run(error: RuntimeError) -> tuple[FailingOnce, list[BaseException], bool]:
    """Publish 0, 1, 2 to a FailingOnce spun by spin_until_stopped; what it took and what
    escaped."""
    escaped: list[BaseException] = []
    with ros_context() as context:
        node = FailingOnce(context, error)
        publisher_node = Node("numbers_source", context=context)
        publisher = publisher_node.create_publisher(Int32, "numbers", RELIABLE_10)

        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)

        def spin() -> None:
            try:
                spin_until_stopped(executor, context, node.get_logger())
            except BaseException as raised:
                escaped.append(raised)

        thread = threading.Thread(target=spin, daemon=True)
        thread.start()
        wait_for(lambda: publisher.get_subscription_count() == 1, 10, "the subscriber")
        for number in range(3):
            publisher.publish(Int32(data=number))
        wait_for(lambda: len(node.received) == 2 or escaped, 10, "the messages or an error")
        still_spinning = thread.is_alive()
        context.try_shutdown()
        thread.join(timeout=10)
        assert not thread.is_alive(), "spin_until_stopped did not return after shutdown"
        executor.shutdown()
        node.destroy_node()
        publisher_node.destroy_node()
    return node, escaped, still_spinning


def test_a_conversion_glitch_drops_one_message_and_spinning_goes_on():
    glitch = RuntimeError(f"{CONVERSION_GLITCH} '0' to Python object")
    node, escaped, still_spinning = _run(glitch)
    assert escaped == []
    assert still_spinning
    assert node.received == [1, 2]


def test_any_other_runtime_error_ends_spinning_with_that_error():
    bug = RuntimeError("a bug in a callback")
    node, escaped, still_spinning = _run(bug)
    assert escaped == [bug]
    assert not still_spinning
    assert node.received == []


# A node whose one callback takes a second of Python bytecode, as a simulation step or a bag
# write would if it were slow: the place where a KeyboardInterrupt would cut it in half.
SLOW_CALLBACK_NODE = textwrap.dedent(
    """
    import sys, time
    from rclpy.node import Node
    from dmp_kick.nodes.spin import run_node

    class Slow(Node):
        def __init__(self):
            super().__init__("slow_callback")
            self.create_timer(0.01, self.work)
            self.done = False

        def work(self):
            if self.done:
                return
            print("begin", flush=True)
            end = time.monotonic() + 1.0
            while time.monotonic() < end:
                pass
            self.done = True
            print("end", flush=True)

    code = run_node("slow_callback", Slow, (), sys.argv[1:])
    print(f"exit {code}", flush=True)
    sys.exit(code)
    """
)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_lets_the_callback_in_progress_finish_then_stops_the_node(signum):
    process = subprocess.Popen(
        [sys.executable, "-c", SLOW_CALLBACK_NODE],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert process.stdout.readline() == "begin\n"
        process.send_signal(signum)
        stdout, stderr = process.communicate(timeout=20)
    finally:
        process.kill()
    assert stdout.splitlines() == ["end", "exit 0"]
    assert process.returncode == 0
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr, stderr
