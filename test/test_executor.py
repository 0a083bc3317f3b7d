"""The node processes' executor serves what rclpy's does for them: subscriptions, timers,
parameter services and QoS events, entities added and destroyed while it spins, a callback
that raises costing no later message its turn; a node with a service client is refused."""

from __future__ import annotations

import threading

import pytest
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import QoSProfile, ReliabilityPolicy
from ros_helpers import get_remote, ros_context, set_remote, spinning, wait_for
from std_msgs.msg import Int32
from std_srvs.srv import Trigger

from dmp_kick.nodes.executor import CachedWaitSetExecutor
from dmp_kick.nodes.qos import RELIABLE_100
from dmp_kick.nodes.spin import StopRequest, spin_until_stopped


class Served(Node):
    """Takes Int32 on ``numbers``; a 20 ms timer counts; parameter ``gain`` (1.0)."""

    def __init__(self, context) -> None:
        super().__init__("served", context=context)
        self.declare_parameter("gain", 1.0)
        self.received: list[int] = []
        self.ticks = 0
        self.fail_on: set[int] = set()
        self.create_subscription(Int32, "numbers", self._on_number, RELIABLE_100)
        self.create_timer(0.02, self._tick)

    def _on_number(self, message: Int32) -> None:
        if message.data in self.fail_on:
            raise ValueError(f"told to fail on {message.data}")
        self.received.append(message.data)

    def _tick(self) -> None:
        self.ticks += 1


class Spun:
    """``node`` spun by a CachedWaitSetExecutor in a thread, as run_node spins a node."""

    def __init__(self, context, node: Node) -> None:
        self.executor = CachedWaitSetExecutor(context=context)
        self.executor.add_node(node)
        self.stop = StopRequest()
        self.escaped: list[BaseException] = []
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        try:
            spin_until_stopped(self.executor, self.executor.context, _logger(), self.stop)
        except BaseException as raised:
            self.escaped.append(raised)

    def close(self) -> None:
        self.stop.set()
        self.thread.join(timeout=10)
        assert not self.thread.is_alive(), "the spin did not return"
        self.executor.shutdown()


def _logger():
    import rclpy

    return rclpy.logging.get_logger("test_executor")


def test_subscriptions_timers_and_parameter_services_are_served():
    with ros_context() as context:
        node = Served(context)
        other = Node("other", context=context)
        publisher = other.create_publisher(Int32, "numbers", RELIABLE_100)
        client = AsyncParameterClient(other, "served")
        spun = Spun(context, node)
        try:
            with spinning(context, other):
                wait_for(lambda: publisher.get_subscription_count() == 1, 10, "the subscriber")
                for number in range(50):
                    publisher.publish(Int32(data=number))
                wait_for(lambda: len(node.received) == 50, 10, "50 messages")
                assert node.received == list(range(50))
                ticks = node.ticks
                wait_for(lambda: node.ticks >= ticks + 10, 5, "ten more timer ticks")
                assert set_remote(client, "gain", 2.5).successful
                assert node.get_parameter("gain").value == 2.5
                assert get_remote(client, "gain") == 2.5
        finally:
            spun.close()
        assert spun.escaped == []
        node.destroy_node()
        other.destroy_node()


def test_a_subscription_added_while_spinning_is_served_and_a_destroyed_one_is_not():
    with ros_context() as context:
        node = Served(context)
        other = Node("other", context=context)
        late = other.create_publisher(Int32, "late", RELIABLE_100)
        spun = Spun(context, node)
        taken: list[int] = []
        try:
            # Created from a callback of the spinning node, as the recorder subscribes to the
            # topics it discovers.
            subscription: list = []

            def subscribe_once() -> None:
                if not subscription:
                    subscription.append(
                        node.create_subscription(Int32, "late", lambda m: taken.append(m.data), 10)
                    )

            node.create_timer(0.01, subscribe_once)
            wait_for(lambda: late.get_subscription_count() == 1, 10, "the late subscriber")
            late.publish(Int32(data=7))
            wait_for(lambda: taken == [7], 10, "the message on the late subscription")
            node.destroy_subscription(subscription[0])
            wait_for(lambda: late.get_subscription_count() == 0, 10, "the subscription gone")
            late.publish(Int32(data=8))
            ticks = node.ticks
            wait_for(lambda: node.ticks >= ticks + 5, 5, "the node spinning on")
        finally:
            spun.close()
        assert taken == [7]
        assert spun.escaped == []
        node.destroy_node()
        other.destroy_node()


def test_after_a_callback_raises_the_next_message_is_taken_at_the_next_wake():
    # rclpy's EventsExecutor delivers every later message of such a subscription one message
    # late (docs/BENCHMARKS.md); here spin_once is driven by hand to see each wake.
    with ros_context() as context:
        node = Served(context)
        node.fail_on = {1}
        other = Node("other", context=context)
        publisher = other.create_publisher(Int32, "numbers", RELIABLE_100)
        executor = CachedWaitSetExecutor(context=context)
        executor.add_node(node)
        wait_for(lambda: publisher.get_subscription_count() == 1, 10, "the subscriber")
        publisher.publish(Int32(data=1))
        with pytest.raises(ValueError, match="told to fail on 1"):
            for _ in range(100):
                executor.spin_once(timeout_sec=0.1)
        for number in (2, 3, 4):
            publisher.publish(Int32(data=number))
            count = len(node.received)
            for _ in range(100):
                executor.spin_once(timeout_sec=0.1)
                if len(node.received) > count:
                    break
            assert node.received[-1] == number
        assert node.received == [2, 3, 4]
        executor.shutdown()
        node.destroy_node()
        other.destroy_node()


def test_qos_event_callbacks_run():
    incompatible: list[object] = []
    with ros_context() as context:
        node = Node("reader", context=context)
        node.create_subscription(
            Int32,
            "numbers",
            lambda _m: None,
            QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE),
            event_callbacks=SubscriptionEventCallbacks(incompatible_qos=incompatible.append),
        )
        other = Node("writer", context=context)
        other.create_publisher(
            Int32, "numbers", QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
        )
        spun = Spun(context, node)
        try:
            wait_for(lambda: incompatible, 10, "the incompatible-QoS event")
        finally:
            spun.close()
        assert incompatible[0].total_count == 1
        node.destroy_node()
        other.destroy_node()


def test_a_node_with_a_service_client_or_a_task_is_refused_by_name():
    with ros_context() as context:
        node = Node("asker", context=context, parameter_overrides=[Parameter("x", value=1)])
        node.create_client(Trigger, "/some/reset")
        executor = CachedWaitSetExecutor(context=context)
        executor.add_node(node)
        for _ in range(2):  # refused at every spin, not once
            with pytest.raises(
                TypeError, match=r"node 'asker' has a service client \(/some/reset\)"
            ):
                executor.spin_once(timeout_sec=0.0)
        with pytest.raises(TypeError, match="runs no tasks"):
            executor.create_task(lambda: None)
        executor.shutdown()
        node.destroy_node()
