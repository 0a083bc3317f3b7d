"""The viz node in-process: real rclpy, real DDS, its URDF and markers asserted by value."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Path as PathMsg
from rclpy.node import Node
from ros_helpers import ros_context, spinning, wait_for
from std_msgs.msg import Float64MultiArray, String
from visualization_msgs.msg import Marker, MarkerArray

from dmp_kick.core.plan import plan_kick
from dmp_kick.core.plan_view import PlanView
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.model.urdf import build_urdf
from dmp_kick.nodes.cdr import encode_path
from dmp_kick.nodes.conversions import ns_to_time, time_to_ns
from dmp_kick.nodes.qos import LATCHED, RELIABLE_10
from dmp_kick.nodes.viz import Viz
from dmp_kick.resources import default_primitive_file

START_NS = 40_000_000_000  # the plan's start, s of sim time: later than any other test's
PERIOD_NS = 10_000_000
PER_PERIOD = ("support_polygon", "zmp_bounds", "planned_zmp", "measured_cop", "ball")


class Probe:
    """Publishes a plan and sim states as the planner and the sim do; keeps what viz sends."""

    def __init__(self, node) -> None:
        self.description: list[str] = []
        self.markers: dict[str, list[Marker]] = {}
        node.create_subscription(
            String, "/robot_description", lambda m: self.description.append(m.data), LATCHED
        )
        for name in ("foot_path", "pelvis_path", "zmp_path", *PER_PERIOD):
            store = self.markers.setdefault(name, [])
            qos = RELIABLE_10 if name in PER_PERIOD else LATCHED
            node.create_subscription(
                MarkerArray,
                f"/viz/{name}",
                lambda m, store=store: store.extend(
                    x for x in m.markers if time_to_ns(x.header.stamp) >= START_NS - 10**9
                ),
                qos,
            )
        self.paths = {
            kind: node.create_publisher(PathMsg, f"/planner/{kind}", LATCHED)
            for kind in ("foot_path", "pelvis_path", "zmp")
        }
        self.bounds = node.create_publisher(Float64MultiArray, "/planner/zmp_bounds", LATCHED)
        self.ball = node.create_publisher(PoseStamped, "/sim/ball_pose", RELIABLE_10)
        self.cop = node.create_publisher(PointStamped, "/sim/zmp", RELIABLE_10)

    def send_state(self, stamp: int, with_cop: bool = True) -> None:
        if with_cop:
            cop = PointStamped()
            cop.header.frame_id, cop.header.stamp = "base_footprint", ns_to_time(stamp)
            cop.point.x, cop.point.y = 0.01, 0.04
            self.cop.publish(cop)
        ball = PoseStamped()
        ball.header.frame_id, ball.header.stamp = "base_footprint", ns_to_time(stamp)
        ball.pose.position.x, ball.pose.position.y, ball.pose.position.z = 0.2, -0.05, 0.05
        ball.pose.orientation.w = 1.0
        self.ball.publish(ball)


@pytest.fixture(scope="module")
def plan():
    return plan_kick(load_primitive(default_primitive_file()), np.array([0.165, -0.05, 0.05]))


def test_viz_draws_the_urdf_the_plan_and_the_balance(plan) -> None:
    stamps = START_NS + np.round(plan.times * 1e9).astype(np.int64)
    bounds = np.column_stack(
        [plan.zmp_lower[:, 0], plan.zmp_upper[:, 0], plan.zmp_lower[:, 1], plan.zmp_upper[:, 1]]
    )
    view = PlanView.from_support_frame("right", stamps, plan.foot, plan.pelvis, plan.zmp, bounds)
    zmp = np.column_stack([plan.zmp, np.zeros(len(plan.zmp))])
    with ros_context() as context:
        viz = Viz(context=context)
        helper = Node("viz_probe", context=context)
        probe = Probe(helper)
        with spinning(context, viz, helper):
            wait_for(lambda: probe.description, 10, "/robot_description")
            assert probe.description[0] == build_urdf()
            assert pin.buildModelFromXML(probe.description[0]).nq == 26
            for kind, points in (("foot_path", plan.foot), ("pelvis_path", plan.pelvis)):
                probe.paths[kind].publish(encode_path("l_sole", START_NS, stamps, points))
            probe.paths["zmp"].publish(encode_path("l_sole", START_NS, stamps, zmp))
            probe.bounds.publish(Float64MultiArray(data=bounds.ravel().tolist()))
            wait_for(lambda: viz.plan is not None, 10, "the plan")
            wait_for(lambda: probe.markers["zmp_path"], 10, "/viz/zmp_path")
            # Sim states every 10 ms from 80 ms before the kick; the CoP stops after 300 ms.
            for period in range(40):
                stamp = START_NS - 80_000_000 + period * PERIOD_NS
                probe.send_state(stamp, with_cop=period < 30)
                wait_for(
                    lambda stamp=stamp: viz._next_ns is not None and viz._next_ns > stamp,
                    10,
                    f"the state at {stamp}",
                )
            wait_for(lambda: len(probe.markers["ball"]) == 10, 10, "ten /viz/ball updates")
            wait_for(lambda: len(probe.markers["support_polygon"]) == 10, 10, "ten polygons")
    foot_line = probe.markers["foot_path"][0]
    assert foot_line.type == Marker.LINE_STRIP and foot_line.header.frame_id == "base_footprint"
    np.testing.assert_allclose([(p.x, p.y, p.z) for p in foot_line.points], view.foot, atol=1e-12)
    ball_stamps = [time_to_ns(m.header.stamp) for m in probe.markers["ball"]]
    assert ball_stamps == [START_NS - 80_000_000 + k * 40_000_000 for k in range(10)]
    for marker in probe.markers["planned_zmp"]:
        index = view.index(time_to_ns(marker.header.stamp))
        assert (marker.pose.position.x, marker.pose.position.y) == tuple(view.zmp[index])
    for marker in probe.markers["support_polygon"]:
        index = view.index(time_to_ns(marker.header.stamp))
        points = np.array([(p.x, p.y) for p in marker.points])
        np.testing.assert_allclose(points[:-1], view.support_polygon(index), atol=1e-12)
        np.testing.assert_array_equal(points[0], points[-1])
    cop = probe.markers["measured_cop"]
    drawn = [m for m in cop if m.action == Marker.ADD]
    assert [(m.pose.position.x, m.pose.position.y) for m in drawn] == [(0.01, 0.04)] * 8
    # No CoP since 300 ms: the marker is deleted rather than left where it was.
    assert [m.action for m in cop[8:]] == [Marker.DELETE] * 2
