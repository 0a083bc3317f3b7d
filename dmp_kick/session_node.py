"""The node that drives one ``dmp-kick kick`` session: it talks to the node processes over DDS.

:mod:`dmp_kick.kick_session` starts the processes and calls :func:`drive_kick`; this module does
not import it back: what it needs of the session and its options is the two protocols below.
"""

from __future__ import annotations

import os
import re
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from std_msgs.msg import String
from std_srvs.srv import Trigger

from dmp_kick.core.distance import load_calibration
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import primitive_from_yaml
from dmp_kick.nodes.conversions import ns_to_time
from dmp_kick.nodes.qos import LATCHED, RELIABLE_10, RELIABLE_LATEST
from dmp_kick.nodes.spin import CONVERSION_GLITCH
from dmp_kick.resources import demonstration_bag


class SessionError(RuntimeError):
    """The pipeline did not get through a step; the message says which and why."""


class NodeStarter(Protocol):
    """Starts node processes and tells when one has died (``kick_session.Session``)."""

    def start(self, name: str, *parameters: str, node_name: str | None = None) -> object: ...

    def check_alive(self) -> None: ...

    def raise_if_signalled(self) -> None: ...


class KickRequest(Protocol):
    """What the session asks for (``kick_session.SessionOptions``)."""

    ball: tuple[float, float]
    target: tuple[float, float] | None
    method: str
    kick_foot: str
    demonstration: str
    step_timeout: float
    roll_time: float
    calibration_file: str

    @property
    def bridge_node(self) -> str: ...


#: Sim time from the reset to the ball pose's stamp: the robot and the placed ball settle.
BALL_AFTER_RESET_NS = 500_000_000
#: Readers of the replayed demonstration that must get all of it: the learner and the recorder.
DEMONSTRATION_READERS = 2


def reset_time_ns(message: str) -> int:
    """The sim time of a reset, from the sim's /sim/reset answer ("kick stance at 12.340 s")."""
    found = re.search(r"at (\d+(?:\.\d+)?) s", message)
    if found is None:
        raise ValueError(f"cannot read the reset time from the sim's answer {message!r}")
    return round(float(found.group(1)) * 1e9)


class SessionNode(Node):
    """Listens to the statuses, the primitive and the ball; sends the ball and the reset."""

    def __init__(self, bridge_status: str = "/sim_bridge/status") -> None:
        super().__init__(
            "kick_session", parameter_overrides=[Parameter("use_sim_time", value=True)]
        )
        self.primitive_yaml: str | None = None
        self.status: dict[str, dict[str, str]] = {}
        self.ball_speed = np.inf
        self.create_subscription(String, "/learner/primitive", self._on_primitive, LATCHED)
        for topic in ("/planner/status", bridge_status, "/learner/status", "/ik/status"):
            self.create_subscription(
                DiagnosticStatus,
                topic,
                lambda m, t=topic: self._on_status(t, m),
                LATCHED if topic != bridge_status else RELIABLE_10,
            )
        self.create_subscription(PoseStamped, "/sim/ball_pose", self._on_ball, RELIABLE_10)
        self.ball_pub = self.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.target_pub = self.create_publisher(PointStamped, "/kick/target", RELIABLE_LATEST)
        self.place_pub = self.create_publisher(PointStamped, "/sim/place_ball", RELIABLE_10)
        self.reset_client = self.create_client(Trigger, "/sim/reset")
        self._last_ball: tuple[int, np.ndarray] | None = None

    def _on_primitive(self, msg: String) -> None:
        self.primitive_yaml = msg.data

    def _on_status(self, topic: str, msg: DiagnosticStatus) -> None:
        self.status[topic] = {kv.key: kv.value for kv in msg.values} | {
            "_message": msg.message,
            "_level": str(int.from_bytes(msg.level, "little")),
        }

    def _on_ball(self, msg: PoseStamped) -> None:
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        position = np.array([msg.pose.position.x, msg.pose.position.y])
        if self._last_ball is not None and stamp > self._last_ball[0]:
            self.ball_speed = float(
                np.linalg.norm(position - self._last_ball[1])
                / ((stamp - self._last_ball[0]) * 1e-9)
            )
        self._last_ball = (stamp, position)

    def now_ns(self) -> int:
        return self.get_clock().now().nanoseconds


def _wait(
    executor: SingleThreadedExecutor,
    session: NodeStarter,
    condition: Callable[[], bool],
    timeout: float,
    what: str,
) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        try:
            executor.spin_once(timeout_sec=0.05)
        except RuntimeError as error:
            if CONVERSION_GLITCH not in str(error):
                raise
            # A lost message, or a signal's stop raised inside rclpy's conversion of one.
            session.raise_if_signalled()
        session.check_alive()
        if time.monotonic() > deadline:
            raise SessionError(f"timed out after {timeout:.0f} s waiting for {what}")


def drive_kick(
    session: NodeStarter, options: KickRequest, progress: Callable[[int, str], None]
) -> dict[str, Any]:
    """Steps 2–5 of the session; returns what the analysis needs. Signals are the caller's:
    rclpy's own SIGINT handler would shut the context down under the waits."""
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    bridge_status = f"/{options.bridge_node}/status"
    node = SessionNode(bridge_status)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    timeout = options.step_timeout
    try:
        progress(2, f"replaying the {options.demonstration} demonstration to the learner")
        _wait(
            executor,
            session,
            lambda: (
                node.count_subscribers("/demonstration/foot_pose") > 0
                and "/learner/status" in node.status
            ),
            timeout,
            "the learner",
        )
        # The replay starts only once the learner and the recorder (which records every topic)
        # are matched to the player's publishers: a reader already in the graph may still be in
        # discovery, and a reliable volatile writer does not resend what it published before
        # the match. The player's own name keeps an earlier session's lingering one apart.
        player_name = f"player_{os.getpid()}_{time.monotonic_ns()}"
        session.start(
            "player",
            f"bag_path:={demonstration_bag(options.demonstration)}",
            f"wait_for_subscribers:={DEMONSTRATION_READERS}",
            node_name=player_name,
        )
        _wait(
            executor,
            session,
            lambda: node.primitive_yaml is not None,
            timeout,
            "the learned primitive on /learner/primitive",
        )
        _wait(
            executor,
            session,
            lambda: (
                "primitive received" in node.status.get("/planner/status", {}).get("_message", "")
            ),
            timeout,
            "the planner to take the primitive",
        )

        progress(3, f"resetting the simulation and placing the ball at {options.ball}")
        _wait(
            executor, session, lambda: node.reset_client.service_is_ready(), timeout, "/sim/reset"
        )
        future = node.reset_client.call_async(Trigger.Request())
        _wait(executor, session, future.done, timeout, "the simulation reset")
        reset_ns = reset_time_ns(future.result().message)
        place = PointStamped()
        place.header.frame_id = "base_footprint"
        place.point.x, place.point.y = options.ball
        node.place_pub.publish(place)
        # The ball pose is stamped a fixed time after the reset, so the kick (which starts a
        # fixed delay after that stamp) meets the same simulated world in every run.
        ball_ns = reset_ns + BALL_AFTER_RESET_NS
        _wait(
            executor,
            session,
            lambda: node.now_ns() >= ball_ns and node.ball_speed < 0.01,
            timeout,
            "the ball to rest in the simulation",
        )

        progress(4, "publishing the ball pose; planning and kicking")
        if options.target is not None:
            _wait(
                executor,
                session,
                lambda: node.target_pub.get_subscription_count() > 0,
                timeout,
                "the planner to subscribe to /kick/target",
            )
            target = PointStamped()
            target.header.frame_id = "base_footprint"
            target.header.stamp = ns_to_time(ball_ns)
            target.point.x, target.point.y = options.target
            node.target_pub.publish(target)
        ball = PoseStamped()
        ball.header.frame_id = "base_footprint"
        ball.header.stamp = ns_to_time(ball_ns)
        ball.pose.position.x, ball.pose.position.y, ball.pose.position.z = (*options.ball, 0.05)
        ball.pose.orientation.w = 1.0
        node.ball_pub.publish(ball)
        _wait(
            executor,
            session,
            lambda: node.status.get("/planner/status", {}).get("state") in ("planned", "refused"),
            timeout,
            "the planner",
        )
        planner = node.status["/planner/status"]
        if planner["state"] == "refused":
            raise SessionError(f"the planner refused the ball: {planner['_message']}")
        _wait(
            executor,
            session,
            # About a trajectory: lola_bridge may report a safe hold before any (a stall).
            lambda: (
                node.status.get(bridge_status, {}).get("state")
                in ("done", "refused", "aborted", "safe_hold")
                and node.status[bridge_status].get("trajectory_id", "") != ""
            ),
            timeout * 3,
            "the kick to finish in the simulation",
        )
        bridge = node.status[bridge_status]
        if bridge["state"] != "done":
            raise SessionError(
                f"{options.bridge_node} {bridge['state']} the kick: {bridge['_message']}"
            )
        kick_done_ns = node.now_ns()
        progress(5, "letting the ball roll")
        _wait(
            executor,
            session,
            lambda: (
                node.ball_speed < 0.01 or node.now_ns() - kick_done_ns > options.roll_time * 1e9
            ),
            timeout * 3,
            "the ball to stop",
        )
        primitive = primitive_from_yaml(node.primitive_yaml, "/learner/primitive")
        # The plan the planner made, made again here for the analysis and the figures.
        reference = plan_kick(
            primitive,
            np.array([*options.ball, 0.05]),
            PlanOptions(method=options.method, kick_foot=options.kick_foot),
            target=options.target,
            calibration=load_calibration(Path(options.calibration_file)),
        )
        return {
            "kick_side": planner["kick_side"],
            "contact_point": reference.contact_point.tolist(),
            "start_ns": int(planner["stamp_ns"]),
            "duration": float(planner["duration"]),
            "planning_time": float(planner["planning_time"]),
            "plan": reference,
            "primitive": primitive,
        }
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
