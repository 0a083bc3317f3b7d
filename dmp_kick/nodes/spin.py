"""Running a node process: construction errors, spinning that survives rclpy's conversion glitch,
and a clean stop on SIGINT/SIGTERM."""

from __future__ import annotations

import faulthandler
import gc
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager

import rclpy
from rclpy.context import Context
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.impl.rcutils_logger import RcutilsLogger
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from dmp_kick.nodes.executor import CachedWaitSetExecutor
from dmp_kick.nodes.parent import PARENT_PID_ENV

# What pybind11 says when the PyPI rclpy wheels fail to convert a taken message under load.
CONVERSION_GLITCH = "Unable to convert call argument"

#: Wall seconds a stopped node's teardown (executor, node, context) may take before the process
#: ends without it; ``dmp-kick kick`` waits as long before it kills a node. The rclpy part takes
#: 0.02-0.04 s, but a node's ``destroy_node`` also does its own closing first (sim and
#: lola_bridge join their threads for up to 5 s; the recorder, which closes its bag, asks for
#: longer). Once, stopped while starting, a sim_bridge stayed in rclpy's part for 9 minutes
#: (docs/RELIABILITY.md, "A node stopped while it starts").
TEARDOWN_TIMEOUT = 10.0


class StopRequest:
    """Set by the SIGINT/SIGTERM handler, read by the spin loop: a bare flag.

    The handler runs again inside itself when signals come in a burst, and they do: the kernel
    sends the parent-death signal (:mod:`dmp_kick.nodes.parent`) each time the parent thread
    that holds the node dies and the node passes to another thread of the same process, so a
    SIGKILLed driver's node gets one SIGTERM per exiting driver thread. ``threading.Event.set``
    takes a lock that the interrupted ``set`` below it holds: a node stopped that way blocked
    for good in nested handlers (3 of 13 driver SIGKILLs here, py-spy). An attribute store cannot
    block.
    """

    def __init__(self) -> None:
        self.requested = False

    def set(self) -> None:
        self.requested = True

    def is_set(self) -> bool:
        return self.requested


def spin_until_stopped(
    executor: Executor,
    context: Context,
    logger: RcutilsLogger,
    stop: threading.Event | StopRequest | None = None,
) -> None:
    """Spin ``executor`` until ``context`` shuts down or ``stop`` is set.

    Under load the PyPI rclpy wheels occasionally fail inside ``take_message`` with pybind11's
    "Unable to convert call argument '0' to Python object". One lost message must not take a
    node (the simulator, the planner of a running kick) down with it: the error is logged and
    spinning goes on. Any other exception ends it.
    """
    while context.ok() and not (stop is not None and stop.is_set()):
        try:
            executor.spin_once(timeout_sec=0.1)
        except ExternalShutdownException:
            return
        except RuntimeError as error:
            if not context.ok():
                return
            if CONVERSION_GLITCH not in str(error):
                raise
            logger.error(f"dropped a message rclpy could not convert: {error}")


def freeze_start_heap() -> None:
    """Move everything a node built at start (modules, compiled kernels, models) out of the
    cyclic collector's reach (``gc.freeze``): those objects live as long as the process, and a
    full collection that walked them (180 000 objects in the sim, numba's among them) paused a
    node for 0.1-0.2 s, longer than the sim's republish period. Collections then walk only what
    the node allocates while it runs."""
    gc.collect()
    gc.freeze()


def tear_down(executor: Executor, node: Node, timeout: float = TEARDOWN_TIMEOUT) -> None:
    """Shut ``executor`` down, destroy ``node`` and shut the context down, or end the process.

    Destroying runs in rcl, the rmw and DDS, which can block there; rclpy's bindings keep the
    GIL through a destroy, so no Python thread could even notice. faulthandler's watchdog is a
    native thread: after ``timeout`` s it writes every thread's stack to the log ("Timeout
    (0:00:10)!" and the stacks) and ends the process with exit code 1. A node told to stop
    stops either way; the exit code says whether its teardown finished.
    """
    with watchdog(timeout):
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()


@contextmanager
def watchdog(timeout: float) -> Iterator[None]:
    """End the process (exit code 1, every thread's stack in the log) if the block has not
    finished within ``timeout`` s, even while native code holds the GIL (:func:`tear_down`)."""
    faulthandler.dump_traceback_later(timeout, exit=True)
    try:
        yield
    finally:
        faulthandler.cancel_dump_traceback_later()


def run_node(
    name: str,
    make_node: Callable[[], Node],
    startup_errors: tuple[type[Exception], ...],
    args: Sequence[str] | None = None,
    teardown_timeout: float = TEARDOWN_TIMEOUT,
) -> int:
    """The ``main`` of every dmp_kick node process; returns the process exit code.

    A node that cannot be built (bad parameter, unreadable file: one of ``startup_errors``) logs
    the reason as fatal and exits 1, its context shut down within ``teardown_timeout`` s.
    Otherwise it spins until SIGINT/SIGTERM, then exits 0. A node that ``dmp-kick kick`` started
    also gets SIGTERM when the driver dies (:mod:`dmp_kick.nodes.parent`).

    SIGINT and SIGTERM only ask the spin loop to stop. rclpy's own handlers would also raise
    KeyboardInterrupt wherever the main thread happens to be: inside a callback (a simulation
    step or a bag write cut in half) or inside rclpy's executor (a half-built Task whose
    ``__del__`` then fails), and they shut the context down under callbacks still publishing.
    Here the callback in progress runs to its end, then the node is destroyed and the context
    shut down, in that order, within ``teardown_timeout`` s (:func:`tear_down`). A signal
    during ``make_node`` lets the construction finish, then the node is torn down unspun.
    """
    # A crash in native code (rcl, DDS, MuJoCo, pinocchio) leaves the Python stack of every
    # thread in the node's log instead of a bare exit code.
    faulthandler.enable()
    # `kill -USR1 <pid>` writes the Python stack of every thread to the log: for a node that hangs.
    faulthandler.register(signal.SIGUSR1, all_threads=True)
    stop = StopRequest()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stop.set())
    rclpy.init(
        args=list(args) if args is not None else None,
        signal_handler_options=SignalHandlerOptions.NO,
    )
    try:
        node = make_node()
    except startup_errors as error:
        rclpy.logging.get_logger(name).fatal(str(error))
        # The half-built node's rcl handle outlives its constructor; shutting the context down
        # under it once spun in rcl for minutes (a planner refusing a bad method, four nodes
        # starting at once): bounded as a teardown is, and such a process exits 1 either way.
        with watchdog(teardown_timeout):
            rclpy.try_shutdown()
        return 1
    executor = CachedWaitSetExecutor(context=node.context)
    executor.add_node(node)
    try:
        if stop.is_set():
            # The signal came while the node was being built (the bridges compile kernels for
            # seconds on a cold cache): it never spins.
            node.get_logger().info("stop requested while starting: not spinning")
        else:
            freeze_start_heap()
            spin_until_stopped(executor, node.context, node.get_logger(), stop)
    finally:
        tear_down(executor, node, teardown_timeout)
    if PARENT_PID_ENV in os.environ:
        # Started by a driver, which waits for it: once the node is stopped, the interpreter's
        # teardown (DDS's static destructors, the finalisation of MuJoCo, pinocchio, numpy ...)
        # has nothing left to do for anyone, and on the loaded 2-core machine here it took the
        # sim, planner and viz processes 1.0, 3.0 and 1.1 s after run_node had stopped them in
        # 0.02-0.04 s. The process ends here instead.
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)
    return 0
