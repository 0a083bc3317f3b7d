"""The plan's bulk messages built the ordinary rclpy way, one Python object per sample.

What the planner and the ik node did before ``dmp_kick.nodes.cdr``: the benchmark times it
against the numpy CDR path, and the tests use it as the reference that the CDR bytes must equal.
"""

from __future__ import annotations

import numpy as np
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from numpy.typing import NDArray
from std_msgs.msg import Header
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dmp_kick.nodes.conversions import ns_to_time, seconds_to_duration, time_to_ns

Array = NDArray[np.float64]


def path_message(frame_id: str, start_ns: int, times: Array, points: Array) -> Path:
    """A Path of identity-orientation poses at ``points`` (T,3), stamped start + times."""
    path = Path(header=Header(frame_id=frame_id, stamp=ns_to_time(start_ns)))
    for t, point in zip(times, points, strict=True):
        pose = PoseStamped(
            header=Header(frame_id=frame_id, stamp=ns_to_time(start_ns + round(t * 1e9)))
        )
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = (float(v) for v in point)
        pose.pose.orientation.w = 1.0
        path.poses.append(pose)
    return path


def path_arrays(path: Path) -> tuple[Array, Array]:
    """(times from the path's header stamp in s (T,), positions (T,3)) of a Path."""
    start = time_to_ns(path.header.stamp)
    times = np.array([(time_to_ns(p.header.stamp) - start) * 1e-9 for p in path.poses])
    points = np.array(
        [[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in path.poses]
    ).reshape(-1, 3)
    return times, points


def trajectory_message(
    frame_id: str,
    stamp_ns: int,
    joint_names: list[str],
    times: Array,
    positions: Array,
    velocities: Array,
) -> JointTrajectory:
    """A JointTrajectory with positions, velocities and ``time_from_start`` per point."""
    trajectory = JointTrajectory(
        header=Header(frame_id=frame_id, stamp=ns_to_time(stamp_ns)), joint_names=joint_names
    )
    for t, q, qd in zip(times, positions, velocities, strict=True):
        trajectory.points.append(
            JointTrajectoryPoint(
                positions=q.tolist(), velocities=qd.tolist(), time_from_start=seconds_to_duration(t)
            )
        )
    return trajectory
