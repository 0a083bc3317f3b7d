"""Running a node process: construction errors, spinning that survives rclpy's conversion glitch,
and a clean stop on SIGINT/SIGTERM."""

from __future__ import annotations

import faulthandler
import signal
import threading
from collections.abc import Callable, Sequence

import rclpy
from rclpy.context import Context
from rclpy.executors import Executor, ExternalShutdownException, SingleThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation
from rclpy.impl.rcutils_logger import RcutilsLogger
from rclpy.node import Node

# rclpy's error of a failed rcl call (not exported under a public name).
RCLError = rclpy_implementation.RCLError

# What pybind11 says when the PyPI rclpy wheels fail to convert a taken message under load.
CONVERSION_GLITCH = "Unable to convert call argument"


def spin_resilient(node: Node) -> None:
    """``rclpy.spin(node)``, except that a message rclpy fails to convert is dropped and logged.

    Under load the PyPI rclpy wheels occasionally fail inside ``take_message`` with pybind11's
    "Unable to convert call argument '0' to Python object". One lost message must not take a
    node (the simulator, the planner of a running kick) down with it: the error is logged and
    spinning goes on. Any other exception, KeyboardInterrupt and ExternalShutdownException end
    it as usual.
    """
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        spin_until_stopped(executor, node.context, node.get_logger())
    finally:
        executor.remove_node(node)


def spin_until_stopped(
    executor: Executor,
    context: Context,
    logger: RcutilsLogger,
    stop: threading.Event | None = None,
) -> None:
    """Spin ``executor`` until ``context`` shuts down or ``stop`` is set, dropping and logging
    a message rclpy fails to convert (see :func:`spin_resilient`)."""
    while context.ok() and not (stop is not None and stop.is_set()):
        try:
            executor.spin_once(timeout_sec=0.1)
        except RuntimeError as error:
            if not context.ok():
                return
            if CONVERSION_GLITCH not in str(error):
                raise
            logger.error(f"dropped a message rclpy could not convert: {error}")


def run_node(
    name: str,
    make_node: Callable[[], Node],
    startup_errors: tuple[type[Exception], ...],
    args: Sequence[str] | None = None,
) -> int:
    """The ``main`` of every dmp_kick node process; returns the process exit code.

    A node that cannot be built (bad parameter, unreadable file: one of ``startup_errors``) logs
    the reason as fatal and exits 1. Otherwise it spins until SIGINT/SIGTERM, then exits 0.
    """
    # A crash in native code (rcl, DDS, MuJoCo, pinocchio) leaves the Python stack of every
    # thread in the node's log instead of a bare exit code.
    faulthandler.enable()
    # `kill -USR1 <pid>` writes the Python stack of every thread to the log: for a node that hangs.
    faulthandler.register(signal.SIGUSR1, all_threads=True)
    rclpy.init(args=list(args) if args is not None else None)
    try:
        node = make_node()
    except startup_errors as error:
        rclpy.logging.get_logger(name).fatal(str(error))
        rclpy.try_shutdown()
        return 1
    try:
        spin_resilient(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        # rclpy's SIGINT/SIGTERM handlers shut the context down, which ends spinning here.
        pass
    except (RCLError, RuntimeError):
        # A callback publishing while the signal handler shuts the context down fails with
        # "context is invalid", and a message taken in that instant fails to convert
        # (RuntimeError from pybind11): rclpy guards neither race; both are a clean stop.
        if rclpy.ok():
            raise
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
