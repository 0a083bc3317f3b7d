"""Message ↔ numpy conversions shared by the nodes (no node logic here)."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import numpy as np
from builtin_interfaces.msg import Duration, Time
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from numpy.typing import NDArray

Array = NDArray[np.float64]

SUPPORT_FRAMES = {"left": "l_sole", "right": "r_sole"}
#: |q| may differ from 1 by this much before a quaternion counts as unnormalised.
QUATERNION_TOLERANCE = 1e-3


def time_to_ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def ns_to_time(ns: int) -> Time:
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def seconds_to_duration(seconds: float) -> Duration:
    ns = round(seconds * 1e9)
    return Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def duration_to_seconds(duration: Duration) -> float:
    return duration.sec + duration.nanosec * 1e-9


def pose_problem(msg: PoseStamped) -> str | None:
    """Why a pose cannot be used (non-finite position, bad quaternion), or None."""
    p, q = msg.pose.position, msg.pose.orientation
    position = (p.x, p.y, p.z)
    if not all(math.isfinite(v) for v in position):
        return f"position is not finite: {position}"
    quaternion = (q.x, q.y, q.z, q.w)
    if not all(math.isfinite(v) for v in quaternion):
        return f"orientation is not finite: {quaternion}"
    norm = math.sqrt(sum(v * v for v in quaternion))
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        return f"orientation quaternion is not normalised (|q| = {norm:.6g})"
    return None


def quaternions_to_rotations(quaternions: Array) -> Array:
    """Rotation matrices (T,3,3) of unit quaternions (T,4) in ROS order x y z w.

    The identity quaternion gives the identity matrix exactly (every term is a product with 0).
    """
    x, y, z, w = np.asarray(quaternions, dtype=float).T
    return np.stack(
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
        axis=-1,
    ).reshape(-1, 3, 3)


def status_message(
    name: str,
    level: bytes,
    message: str,
    values: Mapping[str, object] | Iterable[tuple[str, object]] = (),
) -> DiagnosticStatus:
    items = values.items() if isinstance(values, Mapping) else values
    return DiagnosticStatus(
        level=level,
        name=name,
        message=message,
        values=[KeyValue(key=str(k), value=str(v)) for k, v in items],
    )
