"""Spinning that survives rclpy's message-conversion glitch."""

from __future__ import annotations

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node


def spin_resilient(node: Node) -> None:
    """``rclpy.spin(node)``, except that a message rclpy fails to convert is dropped and logged.

    Under load the PyPI rclpy wheels occasionally fail inside ``take_message`` with pybind11's
    "Unable to convert call argument '0' to Python object". One lost message must not take a
    node (the simulator, the executor of a running kick) down with it: the error is logged and
    spinning goes on. KeyboardInterrupt and ExternalShutdownException end it as usual.
    """
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        while rclpy.ok(context=node.context):
            try:
                executor.spin_once(timeout_sec=0.1)
            except RuntimeError as error:
                if not rclpy.ok(context=node.context):
                    return
                node.get_logger().error(f"dropped a message rclpy could not convert: {error}")
    finally:
        executor.remove_node(node)
