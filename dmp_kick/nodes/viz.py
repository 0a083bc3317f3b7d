"""``viz`` node: what RViz or Foxglove needs to show a kick, live and in every recorded bag.

* ``/robot_description`` (std_msgs/String, latched): the URDF of the model (with its shapes as
  visuals), so a viewer can draw the robot; the recorder derives ``/tf`` from it in the bag.
* Markers (visualization_msgs/MarkerArray, frame ``base_footprint``), from the planner's plan
  (:class:`dmp_kick.core.plan_view.PlanView`) and the simulator's state:

  - per plan, latched: ``/viz/foot_path``, ``/viz/pelvis_path``, ``/viz/zmp_path`` (lines);
  - every ``marker_period`` of simulated time, stamped with it: ``/viz/support_polygon`` and
    ``/viz/zmp_bounds`` (closed lines) and ``/viz/planned_zmp`` (a sphere) at the plan's sample
    in force, ``/viz/measured_cop`` (a sphere at the latest ``/sim/zmp``; deleted while the robot
    does not load the floor) and ``/viz/ball`` (the ball).

The simulated time comes from the ``/sim/ball_pose`` stamps (published every control period),
as sim_bridge takes it from the state stamps. See msg_docs/viz.md.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

import numpy as np
from geometry_msgs.msg import Point, PointStamped, PoseStamped
from nav_msgs.msg import Path as PathMsg
from rclpy.node import Node
from std_msgs.msg import ColorRGBA, Float64MultiArray, String
from visualization_msgs.msg import Marker, MarkerArray

from dmp_kick.core.plan_view import COLORS, KICK_SIDE_OF_FRAME, PlanView
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.model.urdf import build_urdf
from dmp_kick.nodes.cdr import CdrError, PathArrays, decode_path
from dmp_kick.nodes.conversions import ns_to_time, time_to_ns
from dmp_kick.nodes.parameters import ParameterError, ParameterSpec, ParameterTable
from dmp_kick.nodes.qos import LATCHED, RELIABLE_10, RELIABLE_100
from dmp_kick.nodes.spin import run_node

PARAMETERS = ParameterTable(
    node="viz",
    specs=(
        ParameterSpec(
            "marker_period",
            0.04,
            "Simulated seconds between two updates of the per-period markers (0.04: 25 Hz).",
            range=(0.01, 1.0),
            read_only=True,
        ),
    ),
)

FRAME = "base_footprint"
PATH_TOPICS = {
    "foot": "/planner/foot_path",
    "pelvis": "/planner/pelvis_path",
    "zmp": "/planner/zmp",
}
LINE_WIDTH = 0.004
POINT_DIAMETER = 0.02
#: Drawn just above the floor, so the floor does not hide it.
FLOOR_CLEARANCE = 0.001
#: A CoP older than this (s) is no longer drawn: the robot stopped loading the floor.
COP_MAX_AGE = 0.015


def _marker(name: str, kind: int, stamp_ns: int, scale: Sequence[float]) -> Marker:
    marker = Marker()
    marker.header.frame_id = FRAME
    marker.header.stamp = ns_to_time(stamp_ns)
    marker.ns, marker.id, marker.type, marker.action = name, 0, kind, Marker.ADD
    marker.pose.orientation.w = 1.0
    marker.scale.x, marker.scale.y, marker.scale.z = (float(s) for s in scale)
    marker.color = ColorRGBA(**dict(zip("rgba", COLORS[name], strict=True)))
    return marker


def line_marker(name: str, stamp_ns: int, points: np.ndarray, closed: bool = False) -> Marker:
    """A LINE_STRIP through (N,2) or (N,3) ``points`` (z = the floor clearance for (N,2))."""
    marker = _marker(name, Marker.LINE_STRIP, stamp_ns, (LINE_WIDTH, 0.0, 0.0))
    xyz = np.asarray(points, dtype=float)
    if xyz.shape[1] == 2:
        xyz = np.column_stack([xyz, np.full(len(xyz), FLOOR_CLEARANCE)])
    if closed:
        xyz = np.vstack([xyz, xyz[:1]])
    marker.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in xyz]
    return marker


def sphere_marker(name: str, stamp_ns: int, center: Sequence[float], diameter: float) -> Marker:
    marker = _marker(name, Marker.SPHERE, stamp_ns, (diameter, diameter, diameter))
    marker.pose.position.x, marker.pose.position.y, marker.pose.position.z = (
        float(c) for c in center
    )
    return marker


def deleted(name: str, stamp_ns: int) -> Marker:
    marker = _marker(name, Marker.SPHERE, stamp_ns, (0.0, 0.0, 0.0))
    marker.action = Marker.DELETE
    return marker


class Viz(Node):
    def __init__(self, **node_options: Any) -> None:
        super().__init__("viz", **node_options)
        self.params = PARAMETERS.declare(self)
        self._period_ns = round(self.params.get("marker_period", float) * 1e9)
        self.create_publisher(String, "/robot_description", LATCHED).publish(
            String(data=build_urdf())
        )
        self._plan_pubs = {
            name: self.create_publisher(MarkerArray, f"/viz/{name}", LATCHED)
            for name in ("foot_path", "pelvis_path", "zmp_path")
        }
        self._now_pubs = {
            name: self.create_publisher(MarkerArray, f"/viz/{name}", RELIABLE_10)
            for name in ("support_polygon", "zmp_bounds", "planned_zmp", "measured_cop", "ball")
        }
        self._paths: dict[str, PathArrays] = {}
        self._bounds: np.ndarray | None = None
        self.plan: PlanView | None = None
        self._cop: tuple[int, np.ndarray] | None = None
        self._next_ns: int | None = None
        for kind, topic in PATH_TOPICS.items():
            self.create_subscription(
                PathMsg, topic, lambda data, kind=kind: self._on_path(kind, data), LATCHED, raw=True
            )
        self.create_subscription(Float64MultiArray, "/planner/zmp_bounds", self._on_bounds, LATCHED)
        # A second of the 100 Hz streams: a viz process the loaded machine leaves waiting for a
        # moment (the lock-step loop runs at several times real time) still gets every state.
        self.create_subscription(PointStamped, "/sim/zmp", self._on_cop, RELIABLE_100)
        self.create_subscription(PoseStamped, "/sim/ball_pose", self._on_ball, RELIABLE_100)

    def _on_path(self, kind: str, data: bytes) -> None:
        try:
            self._paths[kind] = decode_path(data)
        except CdrError as error:
            self.get_logger().error(f"{PATH_TOPICS[kind]}: {error}")
            return
        self._update_plan()

    def _on_bounds(self, msg: Float64MultiArray) -> None:
        values = np.asarray(msg.data, dtype=float)
        if values.size % 4:
            self.get_logger().error(f"/planner/zmp_bounds: {values.size} values, not rows of 4")
            return
        self._bounds = values.reshape(-1, 4)
        self._update_plan()

    def _update_plan(self) -> None:
        """A new plan once its three paths (one stamp) and bounds (one row per sample) are in."""
        paths = [self._paths.get(kind) for kind in PATH_TOPICS]
        if None in paths or self._bounds is None:
            return
        foot, pelvis, zmp = paths
        if len({p.stamp_ns for p in paths}) > 1 or len({p.frame_id for p in paths}) > 1:
            return  # the paths of a newer plan are still arriving
        if self.plan is not None and self.plan.stamps_ns[0] == foot.pose_stamps_ns[0]:
            return
        if foot.frame_id not in KICK_SIDE_OF_FRAME:
            self.get_logger().error(f"a plan in frame {foot.frame_id!r}, not a support sole")
            return
        try:
            plan = PlanView.from_support_frame(
                KICK_SIDE_OF_FRAME[foot.frame_id],
                foot.pose_stamps_ns,
                foot.positions,
                pelvis.positions,
                zmp.positions,
                self._bounds,
            )
        except ValueError:
            return  # bounds of another plan: the matching ones follow
        self.plan = plan
        for name, points in (
            ("foot_path", plan.foot),
            ("pelvis_path", plan.pelvis),
            ("zmp_path", plan.zmp),
        ):
            marker = line_marker(name, foot.stamp_ns, points)
            self._plan_pubs[name].publish(MarkerArray(markers=[marker]))

    def _on_cop(self, msg: PointStamped) -> None:
        self._cop = (time_to_ns(msg.header.stamp), np.array([msg.point.x, msg.point.y]))

    def _on_ball(self, msg: PoseStamped) -> None:
        stamp = time_to_ns(msg.header.stamp)
        # The first state at or after the period's end that arrives (a loaded machine may drop
        # one from the subscription's queue: a display needs no more).
        if self._next_ns is not None and stamp < self._next_ns:
            return
        self._next_ns = stamp + self._period_ns
        position = msg.pose.position
        self._publish(
            "ball",
            sphere_marker("ball", stamp, (position.x, position.y, position.z), 2 * BALL_RADIUS),
        )
        if self._cop is not None and stamp - self._cop[0] <= COP_MAX_AGE * 1e9:
            cop = sphere_marker(
                "measured_cop", stamp, (*self._cop[1], FLOOR_CLEARANCE), POINT_DIAMETER
            )
        else:
            cop = deleted("measured_cop", stamp)
        self._publish("measured_cop", cop)
        if self.plan is None:
            return
        index = self.plan.index(stamp)
        self._publish(
            "support_polygon",
            line_marker("support_polygon", stamp, self.plan.support_polygon(index), closed=True),
        )
        self._publish(
            "zmp_bounds", line_marker("zmp_bounds", stamp, self.plan.bounds_box(index), closed=True)
        )
        self._publish(
            "planned_zmp",
            sphere_marker(
                "planned_zmp", stamp, (*self.plan.zmp[index], FLOOR_CLEARANCE), POINT_DIAMETER
            ),
        )

    def _publish(self, name: str, marker: Marker) -> None:
        self._now_pubs[name].publish(MarkerArray(markers=[marker]))


def main(args: list[str] | None = None) -> int:
    return run_node("viz", Viz, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
