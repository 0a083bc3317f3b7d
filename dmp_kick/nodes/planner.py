"""``planner`` node: a ball pose (and where it should rest) in, the plan of a balanced kick out.

A thin adapter over :class:`dmp_kick.core.plan.KickPlanner`, built once per primitive and
parameter set and warmed by one plan; see msg_docs/planner.md for the interface and the rules
(what is refused, what happens to a ball while a kick runs, how a target is used).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Path as PathMsg
from rclpy.node import Node
from std_msgs.msg import Float64, Float64MultiArray, MultiArrayDimension, String

from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.ik import KickIK
from dmp_kick.core.kick_geometry import KICK_FOOT_CHOICES, BallRefused, Workspace
from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS
from dmp_kick.core.plan import KickPlan, KickPlanner, PlanOptions
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.primitive_io import load_primitive, primitive_from_yaml
from dmp_kick.core.replan import DEFAULT_MAX_SHIFT, DEFAULT_MIN_LEAD, Replanner, ReplanRefused
from dmp_kick.kick_data import load_kick_data
from dmp_kick.nodes.bridge_common import CONTROL_PERIOD_TOPIC
from dmp_kick.nodes.cdr import encode_path
from dmp_kick.nodes.collection import collection_paused
from dmp_kick.nodes.conversions import (
    SUPPORT_FRAMES,
    pose_problem,
    status_message,
    time_to_ns,
)
from dmp_kick.nodes.parameters import (
    ParameterError,
    ParameterSpec,
    ParameterTable,
    Rule,
    Validator,
)
from dmp_kick.nodes.qos import LATCHED, RELIABLE_LATEST
from dmp_kick.nodes.spin import run_node
from dmp_kick.resources import default_primitive_file

#: Where the ball should come to rest (geometry_msgs/PointStamped, base_footprint).
TARGET_TOPIC = "/kick/target"
#: The ball of the warm-up plan: the middle of the workspace of a right kick.
WARM_UP_BALL = np.array([0.17, -0.05, 0.05])

# The core's defaults are the node's defaults: one source of truth.
_DEFAULTS = PlanOptions()

PARAMETERS = ParameterTable(
    node="planner",
    specs=(
        ParameterSpec(
            "primitive_file",
            "",
            "Kick primitive YAML loaded at start-up; empty: the one learned from the shipped"
            " demonstration. A primitive on /learner/primitive replaces it.",
            read_only=True,
        ),
        ParameterSpec(
            "method",
            _DEFAULTS.method,
            "Pelvis method (paper section 2.2): qp, the horizon QP; paper, eq. 8-9 as printed"
            " (diverges); paper-start, paper-backward, paper-nearest, per-sample readings of"
            " eq. 8-9 that stay bounded (core/pelvis_readings.py); none, the demonstrated pelvis.",
            choices=PELVIS_METHODS,
        ),
        ParameterSpec(
            "kick_foot",
            _DEFAULTS.kick_foot,
            "Kicking foot; auto kicks with the foot on the ball's side.",
            choices=KICK_FOOT_CHOICES,
        ),
        ParameterSpec(
            "frame_id",
            "base_footprint",
            "The frame ball poses must be given in.",
            validator=Validator(bool, "a frame name, not empty"),
        ),
        ParameterSpec(
            "dt",
            _DEFAULTS.dt,
            "Plan sample period, s, until the executing bridge announces its control period on"
            " /kick/control_period (then that period).",
            range=(0.002, 0.05),
        ),
        ParameterSpec(
            "time_scale",
            _DEFAULTS.time_scale,
            "DMP temporal scaling of the kick: > 1 kicks slower than demonstrated.",
            range=(0.25, 4.0),
        ),
        ParameterSpec(
            "zmp_margin",
            _DEFAULTS.zmp_margin,
            "Distance kept between the model ZMP and the sole edge, m.",
            range=(0.0, 0.04),
        ),
        ParameterSpec(
            "workspace_x_min",
            _DEFAULTS.workspace.x_min,
            "Ball x, lower bound, m, where no workspace map holds.",
            range=(0.0, 0.5),
        ),
        ParameterSpec(
            "workspace_x_max",
            _DEFAULTS.workspace.x_max,
            "Ball x, upper bound, m, where no workspace map holds.",
            range=(0.0, 0.5),
        ),
        ParameterSpec(
            "workspace_y_min",
            _DEFAULTS.workspace.y_min,
            "Ball y (right kick), lower bound, m, where no workspace map holds.",
            range=(-0.3, 0.0),
        ),
        ParameterSpec(
            "workspace_y_max",
            _DEFAULTS.workspace.y_max,
            "Ball y (right kick), upper bound, m, where no workspace map holds.",
            range=(-0.3, 0.0),
        ),
        ParameterSpec(
            "strike_height",
            _DEFAULTS.strike_height,
            "Height above the sole of the point of the foot's front that meets the ball, m.",
            range=(0.0, 0.034),
        ),
        ParameterSpec(
            "default_distance",
            _DEFAULTS.default_distance,
            "Rest distance of a kick asked for without a (fresh) target: straight ahead, m.",
            range=(0.05, 20.0),
        ),
        ParameterSpec(
            "max_direction",
            _DEFAULTS.max_direction,
            "Largest angle from straight ahead that a target may ask for, rad.",
            range=(0.0, 1.5707963267948966),
        ),
        ParameterSpec(
            "joint_speed_slack",
            _DEFAULTS.joint_speed_slack,
            "Share of the requested distance a kick may fall short by when the joints cannot"
            " swing it as fast as the distance asks: it is then struck as fast as they allow;"
            " 0: such a kick is refused.",
            range=(0.0, 0.49),
        ),
        ParameterSpec(
            "target_timeout",
            2.0,
            "A /kick/target older than this (by its stamp) is ignored: the ball is then kicked"
            " straight, default_distance far, s.",
            range=(0.0, 3600.0),
        ),
        ParameterSpec(
            "calibration_file",
            "",
            "Distance calibration YAML (dmp-kick calibrate); empty: the shipped one. One that"
            " does not hold for the primitive is reported and targets are refused.",
            read_only=True,
        ),
        ParameterSpec(
            "workspace_file",
            "",
            "Workspace map YAML (dmp-kick workspace): where a ball is kicked in which"
            " direction; empty: the shipped one. One that does not hold for the primitive and"
            " calibration is reported and the workspace_* box bounds the balls instead.",
            read_only=True,
        ),
        ParameterSpec(
            "max_ball_age",
            1.0,
            "A ball pose older (or further in the future) than this is stale, s.",
            range=(0.01, 60.0),
        ),
        ParameterSpec(
            "start_delay",
            0.5,
            "The kick starts this long after the ball pose's stamp (the plan's header stamp), s;"
            " time to plan, solve and deliver it.",
            range=(0.0, 5.0),
        ),
        ParameterSpec(
            "busy_margin",
            1.0,
            "After a plan, new balls are refused for the kick's duration plus this, s.",
            range=(0.0, 30.0),
        ),
        ParameterSpec(
            "replan_delay",
            0.05,
            "A ball that moves during a kick is re-planned to switch this long after its pose's"
            " stamp, s: time to plan, solve and deliver the new rest of the kick.",
            range=(0.01, 1.0),
        ),
        ParameterSpec(
            "replan_min_lead",
            DEFAULT_MIN_LEAD,
            "Shortest time between the re-plan's switch and the planned contact, s; a later"
            " change is refused and the running kick goes on.",
            range=(0.0, 1.0),
        ),
        ParameterSpec(
            "replan_min_shift",
            0.005,
            "A ball pose during a kick this close (m) to the planned ball changes nothing.",
            range=(0.0, 0.1),
        ),
        ParameterSpec(
            "replan_max_shift",
            DEFAULT_MAX_SHIFT,
            "A ball that moved farther than this (m) during a kick is refused, not re-planned.",
            range=(0.001, 0.2),
        ),
        ParameterSpec(
            "com_correction",
            _DEFAULTS.com_correction,
            "Re-solve the pelvis so the whole-body COM follows the planned COM.",
        ),
    ),
    rules=(
        Rule(
            ("workspace_x_min", "workspace_x_max"), lambda lo, hi: lo < hi, "x_min must be < x_max"
        ),
        Rule(
            ("workspace_y_min", "workspace_y_max"), lambda lo, hi: lo < hi, "y_min must be < y_max"
        ),
    ),
)


class Planner(Node):
    def __init__(self, **node_options: Any) -> None:
        super().__init__("planner", **node_options)
        self.params = PARAMETERS.declare(self)
        self.primitive: KickPrimitive | None = None
        self.planner: KickPlanner | None = None
        self._busy_until_ns = 0
        # The running kick (its plan and start stamp) while a moved ball can still re-plan it.
        self._running: tuple[KickPlan, int] | None = None
        # The latest /kick/target and why it cannot be used (None: it can).
        self._target: PointStamped | None = None
        self._target_problem: str | None = None
        # Built once: the COM fit and the pinocchio models would otherwise cost the first kick.
        self.com_model = calibrated_com_model()[0]
        self.ik = KickIK("right")
        file = self.params.get("primitive_file", str)
        self.foot_pub = self.create_publisher(PathMsg, "/planner/foot_path", LATCHED)
        self.pelvis_pub = self.create_publisher(PathMsg, "/planner/pelvis_path", LATCHED)
        self.zmp_pub = self.create_publisher(PathMsg, "/planner/zmp", LATCHED)
        self.bounds_pub = self.create_publisher(Float64MultiArray, "/planner/zmp_bounds", LATCHED)
        self.status_pub = self.create_publisher(DiagnosticStatus, "/planner/status", LATCHED)
        self.create_subscription(String, "/learner/primitive", self.on_primitive, LATCHED)
        self.create_subscription(PoseStamped, "/ball_pose", self.on_ball, RELIABLE_LATEST)
        self.create_subscription(PointStamped, TARGET_TOPIC, self.on_target, RELIABLE_LATEST)
        # The executing bridge's control period (10 ms sim_bridge, 12 ms LoLA) is the plan's dt.
        self.bridge_period: float | None = None
        self.create_subscription(Float64, CONTROL_PERIOD_TOPIC, self.on_control_period, LATCHED)
        self.params.on_change(lambda _: self._rebuild())
        try:
            self._use(load_primitive(Path(file) if file else default_primitive_file()))
            self.get_logger().info(f"loaded primitive {file or default_primitive_file()}")
        except ValueError as error:
            # Like a bad bag of the learner or player, a bad file is reported, not fatal: the
            # node waits for /learner/primitive and refuses balls until one arrives.
            self.report(
                DiagnosticStatus.ERROR,
                f"primitive_file refused: {error}; no primitive yet",
                state="refused",
            )

    def options(self) -> PlanOptions:
        p = self.params
        return PlanOptions(
            method=p.get("method", str),
            kick_foot=p.get("kick_foot", str),
            dt=self.bridge_period or p.get("dt", float),
            zmp_margin=p.get("zmp_margin", float),
            strike_height=p.get("strike_height", float),
            default_distance=p.get("default_distance", float),
            max_direction=p.get("max_direction", float),
            joint_speed_slack=p.get("joint_speed_slack", float),
            com_correction=p.get("com_correction", bool),
            time_scale=p.get("time_scale", float),
            workspace=Workspace(
                p.get("workspace_x_min", float),
                p.get("workspace_x_max", float),
                p.get("workspace_y_min", float),
                p.get("workspace_y_max", float),
            ),
        )

    def _use(self, primitive: KickPrimitive) -> None:
        """Plan with ``primitive`` from now on, and plan once for nothing (a warm start)."""
        self.primitive = primitive
        self._rebuild()

    def _rebuild(self) -> None:
        """A planner for the primitive and the current parameters, warmed by one plan: the
        first plan of a process builds numpy's, scipy's and pinocchio's caches, which would
        otherwise fall on the first ball."""
        if self.primitive is None:
            return
        files = (self.params.get(name, str) for name in ("calibration_file", "workspace_file"))
        data = load_kick_data(self.primitive, *(Path(f) if f else None for f in files))
        for problem in data.problems:
            self.get_logger().warning(problem)
        self.planner = KickPlanner(
            self.primitive,
            self.options(),
            calibration=data.calibration,
            workspace_map=data.workspace_map,
            com_model=self.com_model,
            ik=self.ik,
            warm_up=False,  # warmed here, a refusal logged
        )
        with collection_paused():
            try:
                self.planner.plan(WARM_UP_BALL)
            except BallRefused as error:
                self.get_logger().info(f"warm-up plan refused ({error}); not warmed")

    def report(self, level: bytes, message: str, **values: object) -> None:
        # rclpy ties a severity to the calling line, so each severity gets its own call.
        if level == DiagnosticStatus.OK:
            self.get_logger().info(message)
        else:
            self.get_logger().warning(message)
        self.status_pub.publish(status_message("planner", level, message, values))

    def on_control_period(self, msg: Float64) -> None:
        low, high = PARAMETERS["dt"].range
        if not low <= msg.data <= high:
            self.get_logger().error(
                f"ignored {CONTROL_PERIOD_TOPIC} = {msg.data} s: outside [{low}, {high}] s"
            )
            return
        self.bridge_period = msg.data
        self.get_logger().info(f"planning at the bridge's control period, {msg.data} s")
        self._rebuild()

    def on_primitive(self, msg: String) -> None:
        try:
            primitive = primitive_from_yaml(msg.data, "/learner/primitive")
        except ValueError as error:
            self.report(
                DiagnosticStatus.ERROR, f"primitive refused, keeping the previous one: {error}"
            )
            return
        self._use(primitive)
        self.report(
            DiagnosticStatus.OK, "primitive received from /learner/primitive", state="ready"
        )

    def on_target(self, msg: PointStamped) -> None:
        """Keep the latest target; one that cannot be used is reported now and refuses the
        balls planned while it is the latest."""
        self._target = msg
        p = msg.point
        point = (p.x, p.y, p.z)
        self._target_problem = None
        if msg.header.frame_id != self.params.get("frame_id", str):
            self._target_problem = (
                f"target frame '{msg.header.frame_id}' is not '{self.params.get('frame_id', str)}'"
            )
        elif not all(math.isfinite(v) for v in point):
            self._target_problem = f"target is not finite: {point}"
        if self._target_problem is not None:
            self.report(
                DiagnosticStatus.WARN,
                f"target refused: {self._target_problem}",
                state="refused",
                target_stamp_ns=time_to_ns(msg.header.stamp),
            )

    def current_target(self, now_ns: int) -> tuple[np.ndarray | None, str | None]:
        """The target to plan with (None: none fresh) or why the latest cannot be used."""
        msg = self._target
        if msg is None:
            return None, None
        age = (now_ns - time_to_ns(msg.header.stamp)) * 1e-9
        if age > self.params.get("target_timeout", float):
            return None, None
        if self._target_problem is not None:
            return None, f"target refused: {self._target_problem}"
        return np.array([msg.point.x, msg.point.y]), None

    def refusal(self, msg: PoseStamped, now_ns: int) -> str | None:
        """Why this ball pose is not kicked, or None."""
        if (problem := self.refusal_of_pose(msg, now_ns)) is not None:
            return problem
        if now_ns < self._busy_until_ns:
            return f"a kick is running for another {(self._busy_until_ns - now_ns) * 1e-9:.2f} s"
        return None

    def refusal_of_pose(self, msg: PoseStamped, now_ns: int) -> str | None:
        """Why this ball pose cannot be used at all (planner, frame, values, age), or None."""
        if self.planner is None:
            return "no primitive loaded or received yet"
        if msg.header.frame_id != self.params.get("frame_id", str):
            return (
                f"ball pose frame '{msg.header.frame_id}' is not "
                f"'{self.params.get('frame_id', str)}'"
            )
        if (problem := pose_problem(msg)) is not None:
            return f"ball pose {problem}"
        age = (now_ns - time_to_ns(msg.header.stamp)) * 1e-9
        if abs(age) > (limit := self.params.get("max_ball_age", float)):
            if age > 0:
                return f"ball pose stamp is {age:.3f} s old (stale; limit {limit} s)"
            return f"ball pose stamp is {-age:.3f} s in the future (limit {limit} s)"
        return None

    def moved_ball(self, msg: PoseStamped, now_ns: int) -> bool:
        """Re-plan the running kick for a ball pose that moved (True: the pose is answered)."""
        if self._running is None or now_ns >= self._busy_until_ns or self.planner is None:
            return False
        plan, start_ns = self._running
        ball = np.array([msg.pose.position.x, msg.pose.position.y, msg.pose.position.z])
        shift = float(np.hypot(*(ball[:2] - plan.ball[:2])))
        if shift < self.params.get("replan_min_shift", float):
            return False
        ball_stamp_ns = time_to_ns(msg.header.stamp)
        switch_ns = ball_stamp_ns + round(self.params.get("replan_delay", float) * 1e9)
        dt = float(plan.times[1] - plan.times[0])
        switch = max(1, math.ceil((switch_ns - start_ns) * 1e-9 / dt - 1e-9))
        replanner = Replanner(
            self.planner,
            self.params.get("replan_min_lead", float),
            self.params.get("replan_max_shift", float),
        )
        with collection_paused():
            try:
                replanned = replanner.replan(plan, ball, switch)
            except ReplanRefused as error:
                self.report(
                    DiagnosticStatus.WARN,
                    f"re-plan refused: {error}; the running kick goes on",
                    state="refused",
                    ball_stamp_ns=ball_stamp_ns,
                )
                return True
            self.publish_plan(replanned, start_ns, first=switch)
        self._running = (replanned, start_ns)
        self.report(
            DiagnosticStatus.OK,
            f"re-planned the running {plan.kick_side} kick for the ball moved "
            f"{1000 * shift:.1f} mm to ({ball[0]:.3f}, {ball[1]:.3f}): switch at "
            f"{switch * dt:.3f} s, {1000 * (plan.contact_index - switch) * dt:.0f} ms before "
            "the contact",
            state="replanned",
            ball_stamp_ns=ball_stamp_ns,
            stamp_ns=start_ns,
            switch_time=f"{switch * dt:.3f}",
            shift=f"{shift:.4f}",
        )
        return True

    def on_ball(self, msg: PoseStamped) -> None:
        now_ns = self.get_clock().now().nanoseconds
        # Every answer names the pose it is about, so that a sender can pair them up.
        ball_stamp_ns = time_to_ns(msg.header.stamp)
        if self.refusal_of_pose(msg, now_ns) is None and self.moved_ball(msg, now_ns):
            return
        target, problem = self.current_target(now_ns)
        if (reason := self.refusal(msg, now_ns) or problem) is not None:
            self.report(
                DiagnosticStatus.WARN,
                f"ball refused: {reason}",
                state="refused",
                ball_stamp_ns=ball_stamp_ns,
            )
            return
        assert self.planner is not None
        ball = np.array([msg.pose.position.x, msg.pose.position.y, msg.pose.position.z])
        # From the ball pose to the published plan no garbage collection may start.
        with collection_paused():
            try:
                plan = self.planner.plan(ball, target)
            except (BallRefused, ValueError) as error:
                self.report(
                    DiagnosticStatus.WARN,
                    f"ball refused: {error}",
                    state="refused",
                    ball_stamp_ns=ball_stamp_ns,
                )
                return
            # The kick starts a fixed delay after the ball was seen, not when planning ended:
            # the same ball stamp gives the same kick start, so lock-step runs are reproducible.
            start_ns = ball_stamp_ns + round(self.params.get("start_delay", float) * 1e9)
            self.publish_plan(plan, start_ns)
        self._running = (plan, start_ns)
        self._busy_until_ns = start_ns + round((plan.times[-1] + self.params["busy_margin"]) * 1e9)
        rest = plan.predicted_rest
        self.report(
            DiagnosticStatus.OK,
            f"planned a {plan.kick_side} kick ({plan.method}) to ball "
            f"({ball[0]:.3f}, {ball[1]:.3f}) at {plan.contact_speed:.2f} m/s in "
            f"{1000 * plan.planning_time:.1f} ms"
            + (
                ""
                if plan.speed_limited_by is None
                else f" (slowed to {plan.speed_limited_by}'s speed limit)"
            ),
            state="planned",
            kick_side=plan.kick_side,
            method=plan.method,
            planning_time=f"{plan.planning_time:.6f}",
            duration=f"{plan.times[-1]:.3f}",
            stamp_ns=start_ns,
            ball_stamp_ns=ball_stamp_ns,
            contact_speed=f"{plan.contact_speed:.4f}",
            direction=f"{plan.direction:.5f}",
            aim=f"{plan.aim:.5f}",
            predicted_rest_x=f"{rest[0]:.4f}",
            predicted_rest_y=f"{rest[1]:.4f}",
            speed_limited_by=plan.speed_limited_by or "none",
            target="none" if target is None else f"{target[0]:.4f},{target[1]:.4f}",
        )

    def publish_plan(self, plan: KickPlan, start_ns: int, first: int = 0) -> None:
        """The plan's paths from sample ``first`` on (a re-plan: the rest of a running kick,
        with the running kick's start stamp, so the bridge continues it)."""
        support = "left" if plan.kick_side == "right" else "right"
        frame = SUPPORT_FRAMES[support]
        stamps = start_ns + np.round(plan.times * 1e9).astype(np.int64)
        # Serialised by numpy (see cdr.py): rclpy message objects would cost most of the
        # ball → trajectory latency.
        # ROS quaternions are x y z w; the plan's are w x y z.
        orientation = np.roll(plan.foot_orientation, -1, axis=1)
        rest = slice(first, None)
        self.foot_pub.publish(
            encode_path(frame, start_ns, stamps[rest], plan.foot[rest], orientation[rest])
        )
        self.pelvis_pub.publish(encode_path(frame, start_ns, stamps[rest], plan.pelvis[rest]))
        # The ZMP the plan predicts: eq. 5 with the momentum correction (core/centroidal.py).
        planned = plan.zmp + plan.zmp_correction
        zmp = np.column_stack([planned, np.zeros(len(planned))])
        self.zmp_pub.publish(encode_path(frame, start_ns, stamps, zmp))
        bounds = np.column_stack(
            [plan.zmp_lower[:, 0], plan.zmp_upper[:, 0], plan.zmp_lower[:, 1], plan.zmp_upper[:, 1]]
        )
        layout = Float64MultiArray()
        layout.layout.dim = [
            MultiArrayDimension(label="sample", size=len(bounds), stride=bounds.size),
            MultiArrayDimension(label="x_min,x_max,y_min,y_max", size=4, stride=4),
        ]
        layout.data = bounds.ravel().tolist()
        self.bounds_pub.publish(layout)


def main(args: list[str] | None = None) -> int:
    return run_node("planner", Planner, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
