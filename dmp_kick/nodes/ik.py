"""``ik`` node: the planner's foot and pelvis paths in, a NAO joint trajectory out.

The two paths of one plan share their header stamp and their frame (the support sole,
``l_sole`` or ``r_sole``, which also says which foot kicks). When both have arrived, the legs are
solved with :class:`dmp_kick.core.ik.KickIK` (paper section 2.3) and the 26-joint trajectory is
published; a plan that is not reachable is reported and nothing is published. See
msg_docs/ik.md.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Path as PathMsg
from rclpy.node import Node
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dmp_kick.core.ik import KickIK
from dmp_kick.nodes.conversions import (
    SUPPORT_FRAMES,
    path_arrays,
    seconds_to_duration,
    status_message,
    time_to_ns,
)
from dmp_kick.nodes.parameters import ParameterError, ParameterSpec, ParameterTable
from dmp_kick.nodes.qos import LATCHED
from dmp_kick.nodes.spin import run_node

PARAMETERS = ParameterTable(
    node="ik",
    specs=(
        ParameterSpec("verify", True, "Check every solved sample by pinocchio forward kinematics."),
        ParameterSpec(
            "max_fk_error",
            1e-4,
            "Largest foot/pelvis error the pinocchio check accepts, m.",
            range=(1e-9, 0.01),
        ),
    ),
)

KICK_SIDE_OF_FRAME = {
    frame: ("right" if side == "left" else "left") for side, frame in SUPPORT_FRAMES.items()
}


class IKNode(Node):
    def __init__(self, **node_options: Any) -> None:
        super().__init__("ik", **node_options)
        self.params = PARAMETERS.declare(self)
        self.solvers = {side: KickIK(side) for side in ("left", "right")}
        self.pending: dict[str, PathMsg] = {}
        self.trajectory_pub = self.create_publisher(
            JointTrajectory, "/kick/joint_trajectory", LATCHED
        )
        self.status_pub = self.create_publisher(DiagnosticStatus, "/ik/status", LATCHED)
        self.create_subscription(
            PathMsg, "/planner/foot_path", lambda m: self.on_path("foot", m), LATCHED
        )
        self.create_subscription(
            PathMsg, "/planner/pelvis_path", lambda m: self.on_path("pelvis", m), LATCHED
        )

    def report(self, level: bytes, message: str, **values: object) -> None:
        # rclpy ties a severity to the calling line, so each severity gets its own call.
        if level == DiagnosticStatus.OK:
            self.get_logger().info(message)
        else:
            self.get_logger().error(message)
        self.status_pub.publish(status_message("ik", level, message, values))

    def on_path(self, kind: str, msg: PathMsg) -> None:
        self.pending[kind] = msg
        foot, pelvis = self.pending.get("foot"), self.pending.get("pelvis")
        if foot is None or pelvis is None or foot.header.stamp != pelvis.header.stamp:
            return
        self.pending.clear()
        self.solve(foot, pelvis)

    def solve(self, foot_msg: PathMsg, pelvis_msg: PathMsg) -> None:
        frame = foot_msg.header.frame_id
        stamp = time_to_ns(foot_msg.header.stamp)
        if frame not in KICK_SIDE_OF_FRAME or pelvis_msg.header.frame_id != frame:
            self.report(
                DiagnosticStatus.ERROR,
                f"plan frames '{frame}'/'{pelvis_msg.header.frame_id}' are not one support sole "
                f"frame of {sorted(KICK_SIDE_OF_FRAME)}; nothing published",
                state="refused",
                stamp_ns=stamp,
            )
            return
        times, foot = path_arrays(foot_msg)
        pelvis_times, pelvis = path_arrays(pelvis_msg)
        if len(times) < 2 or not np.array_equal(times, pelvis_times) or np.any(np.diff(times) <= 0):
            self.report(
                DiagnosticStatus.ERROR,
                "foot and pelvis paths must share ≥ 2 strictly increasing stamps; "
                "nothing published",
                state="refused",
                stamp_ns=stamp,
            )
            return
        side = KICK_SIDE_OF_FRAME[frame]
        try:
            solution = self.solvers[side].solve(
                pelvis, foot, verify=self.params.get("verify", bool)
            )
        except ValueError as error:
            self.report(
                DiagnosticStatus.ERROR, f"plan refused: {error}", state="refused", stamp_ns=stamp
            )
            return
        report = solution.report
        if not report.reachable or report.fk_position_error > self.params.get(
            "max_fk_error", float
        ):
            self.report(
                DiagnosticStatus.ERROR,
                f"plan not executable: {report.describe()} "
                f"(FK error {report.fk_position_error:.2e} m);"
                " nothing published",
                state="unreachable",
                stamp_ns=stamp,
            )
            return
        velocities = np.gradient(solution.positions, times, axis=0)
        trajectory = JointTrajectory(header=foot_msg.header, joint_names=list(solution.joint_names))
        for t, q, qd in zip(times, solution.positions, velocities, strict=True):
            trajectory.points.append(
                JointTrajectoryPoint(
                    positions=q.tolist(),
                    velocities=qd.tolist(),
                    time_from_start=seconds_to_duration(t),
                )
            )
        self.trajectory_pub.publish(trajectory)
        self.report(
            DiagnosticStatus.OK,
            f"{side} kick: {len(times)} points over {times[-1]:.2f} s",
            state="published",
            kick_side=side,
            stamp_ns=stamp,
            fk_error=f"{report.fk_position_error:.3e}",
            points=len(times),
        )


def main(args: list[str] | None = None) -> int:
    return run_node("ik", IKNode, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
