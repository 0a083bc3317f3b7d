"""Node processes: rclpy's conversion glitch costs one message, any other error stops the node,
SIGINT/SIGTERM stop it between callbacks, never inside one, and during its start, after its
construction; a teardown that blocks ends the process after its timeout."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.node import Node
from ros_helpers import LATCHED, ros_context, spinning, wait_for
from std_msgs.msg import Float64, Int32

from dmp_kick.nodes.bridge_common import CONTROL_PERIOD_TOPIC
from dmp_kick.nodes.executor import CachedWaitSetExecutor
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

        executor = CachedWaitSetExecutor(context=context)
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


def start_script(code: str) -> subprocess.Popen:
    """A Python process running ``code``, its output piped as text."""
    return subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_lets_the_callback_in_progress_finish_then_stops_the_node(signum):
    process = start_script(SLOW_CALLBACK_NODE)
    try:
        assert process.stdout.readline() == "begin\n"
        process.send_signal(signum)
        stdout, stderr = process.communicate(timeout=20)
    finally:
        process.kill()
    assert stdout.splitlines() == ["end", "exit 0"]
    assert process.returncode == 0
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr, stderr


# A node whose SIGTERM handler is itself interrupted by SIGTERM at every line it runs, in every
# function it calls, up to NESTED_SIGNALS times: what a burst of signals does by chance.
INTERRUPTED_HANDLER_NODE = textwrap.dedent(
    """
    import os, signal, sys
    from rclpy.node import Node
    from dmp_kick.nodes.spin import run_node

    NESTED_SIGNALS = 20
    sent, depth = 0, 0

    def interrupt(frame, event, arg):
        global sent
        if event == "line" and sent < NESTED_SIGNALS:
            sent += 1
            os.kill(os.getpid(), signal.SIGTERM)
        return interrupt

    def handler_frames(frame, event, arg):
        global depth
        if event == "return":
            depth -= 1
        return handler_frames

    def trace(frame, event, arg):
        global depth
        handler = signal.getsignal(signal.SIGTERM)
        if frame.f_code is getattr(handler, "__code__", None):
            depth += 1
            interrupt(frame, "line", None)
            return handler_frames
        return interrupt if depth else None

    class Idle(Node):
        def __init__(self):
            super().__init__("idle")
            print("built", flush=True)

    sys.settrace(trace)
    code = run_node("idle", Idle, (), sys.argv[1:])
    print(f"exit {code} after {sent} nested SIGTERMs", flush=True)
    sys.exit(code)
    """
)


def test_a_signal_handler_interrupted_by_signals_still_stops_the_node():
    """What a node of a SIGKILLed driver gets: one parent-death SIGTERM per exiting driver
    thread, so the handler runs again inside itself. One that took a lock (threading.Event)
    blocked for good there."""
    process = start_script(INTERRUPTED_HANDLER_NODE)
    try:
        assert process.stdout.readline() == "built\n"
        time.sleep(0.3)  # spinning
        process.send_signal(signal.SIGTERM)
        stdout, stderr = process.communicate(timeout=20)
    finally:
        process.kill()
    exited = re.fullmatch(r"exit 0 after (\d+) nested SIGTERMs\n", stdout)
    assert exited is not None, stdout + stderr
    assert int(exited.group(1)) >= 1, "the handler was never interrupted"
    assert process.returncode == 0


def test_sim_bridge_stopped_while_it_starts_exits_0_without_spinning(tmp_path):
    """SIGINT while the bridge compiles its feed-forward's kernels (an empty numba cache, as on
    a fresh clone): the construction finishes, the node never spins and is torn down."""
    with ros_context() as context:
        probe = Node("start_probe", context=context)
        periods: list[float] = []
        statuses: list[DiagnosticStatus] = []
        probe.create_subscription(Float64, CONTROL_PERIOD_TOPIC, periods.append, LATCHED)
        probe.create_subscription(DiagnosticStatus, "/sim_bridge/status", statuses.append, 10)
        with spinning(context, probe):
            process = subprocess.Popen(
                [str(Path(sys.executable).with_name("sim_bridge"))],
                env=os.environ | {"NUMBA_CACHE_DIR": str(tmp_path / "numba")},
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                text=True,
            )
            try:
                # The control period is published before the controller (and its kernels) is
                # built, the first status after it: in between the node is being constructed.
                wait_for(lambda: periods, 60, "the bridge's control period")
                assert statuses == [], "the bridge finished starting before the signal"
                process.send_signal(signal.SIGINT)
                signalled = time.monotonic()
                wait_for(lambda: process.poll() is not None, 90, "the bridge to exit")
                exited, exited_wall = time.monotonic(), time.time()
                _, stderr = process.communicate(timeout=10)
            finally:
                process.kill()
        probe.destroy_node()
    assert process.returncode == 0, stderr
    assert "Traceback" not in stderr, stderr
    stop_line = re.search(r"\[(\d+\.\d+)\] \[sim_bridge\]: stop requested while starting", stderr)
    assert stop_line is not None, stderr
    # From the end of the construction (the log line's own stamp) to the exit: run_node's
    # teardown and the interpreter's (0.5 s here, up to 3 s for a node on the loaded machine).
    teardown = exited_wall - float(stop_line.group(1))
    print(f"SIGINT to exit {exited - signalled:.2f} s, of which teardown {teardown:.2f} s")
    assert teardown < 5.0
    assert exited - signalled < 60.0


# A node whose destruction blocks in native code holding the GIL, as a hang in rcl or DDS under
# rclpy's bindings would; ctypes.PyDLL calls keep the GIL.
BLOCKING_TEARDOWN_NODE = textwrap.dedent(
    """
    import ctypes, sys
    from rclpy.node import Node
    from dmp_kick.nodes.spin import run_node

    class BlockingTeardown(Node):
        def __init__(self):
            super().__init__("blocking_teardown")
            print("built", flush=True)

        def destroy_node(self):
            libc = ctypes.PyDLL(None)
            while True:
                libc.sleep(60)

    sys.exit(run_node("blocking_teardown", BlockingTeardown, (), teardown_timeout=2.0))
    """
)


def test_a_teardown_that_blocks_ends_the_process_with_its_stacks():
    process = start_script(BLOCKING_TEARDOWN_NODE)
    try:
        assert process.stdout.readline() == "built\n"
        process.send_signal(signal.SIGINT)
        signalled = time.monotonic()
        _, stderr = process.communicate(timeout=20)
        elapsed = time.monotonic() - signalled
    finally:
        process.kill()
    print(f"SIGINT to exit {elapsed:.2f} s (teardown_timeout 2 s)")
    assert process.returncode == 1
    assert 2.0 <= elapsed < 7.0
    # faulthandler's dump: where the teardown was stuck.
    assert "Timeout (0:00:02)!" in stderr, stderr
    assert "in destroy_node" in stderr and "in tear_down" in stderr, stderr


# A node that refuses to start, and a context shutdown that then blocks in native code with the
# GIL held, as rcl once did under a half-built node.
BLOCKING_REFUSAL_NODE = textwrap.dedent(
    """
    import ctypes, sys
    import rclpy
    from rclpy.node import Node
    from dmp_kick.nodes.spin import run_node

    def blocking_shutdown():
        print("shutting down", flush=True)
        libc = ctypes.PyDLL(None)
        while True:
            libc.sleep(60)

    class Refused(Node):
        def __init__(self):
            super().__init__("refused")
            raise ValueError("bad start value")

    rclpy.try_shutdown = blocking_shutdown
    sys.exit(run_node("refused", Refused, (ValueError,), teardown_timeout=2.0))
    """
)


def test_a_refused_start_whose_shutdown_blocks_still_exits_1():
    process = start_script(BLOCKING_REFUSAL_NODE)
    started = time.monotonic()
    try:
        stdout, stderr = process.communicate(timeout=30)
    finally:
        process.kill()
    elapsed = time.monotonic() - started
    assert process.returncode == 1
    assert "shutting down" in stdout
    assert "bad start value" in stderr and "Timeout (0:00:02)!" in stderr, stderr
    assert elapsed < 20.0
