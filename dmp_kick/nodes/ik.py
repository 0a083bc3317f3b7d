"""``ik`` node: the planner's foot and pelvis paths in, a NAO joint trajectory out.

The two paths of one plan share their header stamp and their frame (the support sole,
``l_sole`` or ``r_sole``, which also says which foot kicks). The foot path's poses are the
kicking sole's position and orientation (the identity quaternion: flat and unturned); the pelvis
path's are the pelvis point (its orientation is the IK's to choose: the erect torso turns about
z as the shared HipYawPitch needs). When both have arrived, the legs are solved with
:class:`dmp_kick.core.ik.KickIK` (paper section 2.3) and the 26-joint trajectory is published; a
plan that is not reachable is reported and nothing is published. See msg_docs/ik.md.
"""

from __future__ import annotations

import sys
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Path as PathMsg
from rclpy.node import Node
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.ik import KickIK
from dmp_kick.core.rotations import about_z, quaternion_to_matrix
from dmp_kick.nodes.cdr import CdrError, PathArrays, decode_path, encode_joint_trajectory
from dmp_kick.nodes.collection import collection_paused
from dmp_kick.nodes.conversions import (
    QUATERNION_TOLERANCE,
    SUPPORT_FRAMES,
    quaternions_to_rotations,
    status_message,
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
        ParameterSpec(
            "max_fk_rotation_error",
            1e-6,
            "Largest kicking-sole rotation error or torso tilt/yaw error the pinocchio check"
            " accepts, rad.",
            range=(1e-9, 0.1),
        ),
    ),
)

#: rad: the turned sole of the warm-up solve.
WARM_UP_YAW = 0.1

KICK_SIDE_OF_FRAME = {
    frame: ("right" if side == "left" else "left") for side, frame in SUPPORT_FRAMES.items()
}


class IKNode(Node):
    def __init__(self, **node_options: Any) -> None:
        super().__init__("ik", **node_options)
        self.params = PARAMETERS.declare(self)
        self.solvers = {side: KickIK(side) for side in ("left", "right")}
        # The rest stance (the right kick's, mirrored for the left), the sole flat and turned.
        warm_up_turn = quaternion_to_matrix(about_z(np.array([0.0, WARM_UP_YAW])))
        for side, solver in self.solvers.items():
            # The first solve of a process compiles (or loads from numba's cache) the IK
            # kernels, 0.3-5 s: solved now, it does not fall on the first plan, whose trajectory
            # would then reach a bridge stale. A turned sole takes the kernels a plan takes (a
            # flat one alone left the first kick of each side 17 ms instead of 1.5).
            mirror = np.array([1.0, 1.0 if side == "right" else -1.0, 1.0])
            solver.solve(
                np.array([mirror * PELVIS_REST] * 2),
                np.array([mirror * FOOT_REST] * 2),
                warm_up_turn,
                verify=self.params.get("verify", bool),
            )
        self.pending: dict[str, PathArrays] = {}
        self.trajectory_pub = self.create_publisher(
            JointTrajectory, "/kick/joint_trajectory", LATCHED
        )
        self.status_pub = self.create_publisher(DiagnosticStatus, "/ik/status", LATCHED)
        # Taken as CDR bytes and decoded by numpy (see cdr.py): a 231-pose Path costs rclpy
        # ~3 ms to deserialise into Python objects.
        for kind in ("foot", "pelvis"):
            self.create_subscription(
                PathMsg,
                f"/planner/{kind}_path",
                lambda data, kind=kind: self.on_path(kind, data),
                LATCHED,
                raw=True,
            )

    def report(self, level: bytes, message: str, **values: object) -> None:
        # rclpy ties a severity to the calling line, so each severity gets its own call.
        if level == DiagnosticStatus.OK:
            self.get_logger().info(message)
        else:
            self.get_logger().error(message)
        self.status_pub.publish(status_message("ik", level, message, values))

    def on_path(self, kind: str, data: bytes) -> None:
        try:
            path = decode_path(data)
        except CdrError as error:
            self.report(
                DiagnosticStatus.ERROR,
                f"/planner/{kind}_path is not a nav_msgs/Path: {error}; nothing published",
                state="refused",
            )
            return
        self.pending[kind] = path
        foot, pelvis = self.pending.get("foot"), self.pending.get("pelvis")
        if foot is None or pelvis is None or foot.stamp_ns != pelvis.stamp_ns:
            return
        self.pending.clear()
        # The plan in, the trajectory out: no garbage collection may start in between.
        with collection_paused():
            self.solve(foot, pelvis)

    def solve(self, foot_path: PathArrays, pelvis_path: PathArrays) -> None:
        frame = foot_path.frame_id
        stamp = foot_path.stamp_ns
        if frame not in KICK_SIDE_OF_FRAME or pelvis_path.frame_id != frame:
            self.report(
                DiagnosticStatus.ERROR,
                f"plan frames '{frame}'/'{pelvis_path.frame_id}' are not one support sole "
                f"frame of {sorted(KICK_SIDE_OF_FRAME)}; nothing published",
                state="refused",
                stamp_ns=stamp,
            )
            return
        times = (foot_path.pose_stamps_ns - stamp) * 1e-9
        pelvis_times = (pelvis_path.pose_stamps_ns - stamp) * 1e-9
        foot, pelvis = foot_path.positions, pelvis_path.positions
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
        quaternions = foot_path.orientations
        norms = np.linalg.norm(quaternions, axis=1)
        # NaN fails the comparison too: a non-finite quaternion is refused here as well.
        bad = np.nonzero(~(np.abs(norms - 1.0) <= QUATERNION_TOLERANCE))[0]
        if len(bad):
            self.report(
                DiagnosticStatus.ERROR,
                f"plan refused: foot orientation {quaternions[bad[0]].tolist()} at pose "
                f"{bad[0]} is not a unit quaternion (|q| = {norms[bad[0]]:.6g}); nothing published",
                state="refused",
                stamp_ns=stamp,
            )
            return
        rotations = quaternions_to_rotations(quaternions / norms[:, None])
        try:
            solution = self.solvers[side].solve(
                pelvis, foot, rotations, verify=self.params.get("verify", bool)
            )
        except ValueError as error:
            self.report(
                DiagnosticStatus.ERROR, f"plan refused: {error}", state="refused", stamp_ns=stamp
            )
            return
        report = solution.report
        rotation_error = max(
            report.fk_orientation_error, report.fk_torso_tilt, report.fk_torso_yaw_error
        )
        if (
            not report.reachable
            or report.fk_position_error > self.params.get("max_fk_error", float)
            or rotation_error > self.params.get("max_fk_rotation_error", float)
        ):
            self.report(
                DiagnosticStatus.ERROR,
                f"plan not executable: {report.describe()} "
                f"(FK error {report.fk_position_error:.2e} m, {rotation_error:.2e} rad);"
                " nothing published",
                state="unreachable",
                stamp_ns=stamp,
            )
            return
        velocities = np.gradient(solution.positions, times, axis=0)
        self.trajectory_pub.publish(
            encode_joint_trajectory(
                frame, stamp, solution.joint_names, times, solution.positions, velocities
            )
        )
        self.report(
            DiagnosticStatus.OK,
            f"{side} kick: {len(times)} points over {times[-1]:.2f} s",
            state="published",
            kick_side=side,
            stamp_ns=stamp,
            fk_error=f"{report.fk_position_error:.3e}",
            fk_rotation_error=f"{rotation_error:.3e}",
            max_torso_yaw=f"{np.max(np.abs(report.torso_yaw)):.4f}",
            points=len(times),
        )


def main(args: list[str] | None = None) -> int:
    return run_node("ik", IKNode, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
