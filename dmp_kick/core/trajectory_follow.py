"""A joint trajectory made safe to execute, and sampled at any time (no ROS).

:func:`prepare_trajectory` turns the waypoints of a ``trajectory_msgs/JointTrajectory`` into a
:class:`FollowTrajectory` or raises :class:`TrajectoryRefused`. The rules:

Refused (nothing of the trajectory may be executed):

* no joint names, a name listed twice, a name that is not a NAO joint, or no points;
* a point whose positions (or velocities, when given) do not match the names in length;
* velocities given at some points but not at others (the interpolation would change kind);
* a position, velocity or time that is not finite;
* a negative first ``time_from_start``, or times that do not strictly increase;
* the two HipYawPitch joints (one motor, ``COUPLED_JOINTS``) both listed with different values;
* a given velocity beyond the joint's velocity limit, or an interpolated motion that is faster
  than the limit anywhere (so that a servo could only follow it by lagging): this includes the
  motion from the current command to the first point.

Clamped (executed, and reported by :attr:`FollowTrajectory.clamps`):

* a position beyond a joint limit is moved to that limit, and its velocity, when given, set to 0
  (the joint rests at its stop). The velocity check applies to the clamped trajectory, the one
  executed. Every sample is clamped to the limits as well, because a cubic between two points can
  overshoot them.

Interpolation (as ROS 2's joint_trajectory_controller, minus the quintic): with velocities, each
segment is the cubic Hermite polynomial through both points' positions and velocities; without,
positions are interpolated linearly. Accelerations and efforts are ignored. When the first point
lies after time 0, the trajectory starts with a segment from the current command (at rest) to it;
a first point at time 0 is reached in one jump, which must respect the velocity limits over
``jump_period``. Past the last point the last positions hold.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from dmp_kick.model.nao_table import COUPLED_JOINTS, JOINTS

Array = NDArray[np.float64]

# A limit holds up to this relative excess: IK output that sits on a limit up to rounding passes.
LIMIT_TOLERANCE = 1e-9
# The coupled hip joints must agree this closely (rad), as NaoWorld requires of its targets.
COUPLING_TOLERANCE = 1e-6


@dataclass(frozen=True)
class JointBounds:
    """Position limits (rad; LHand/RHand: open ratio) and velocity limit (rad/s) of one joint."""

    lower: float
    upper: float
    velocity: float


def nao_bounds() -> dict[str, JointBounds]:
    """The bounds of all 26 NAO joints from the model table."""
    return {j.name: JointBounds(j.lower, j.upper, j.velocity) for j in JOINTS}


class TrajectoryRefused(ValueError):
    """The trajectory breaks a rule of the module docstring; the message names it."""


@dataclass(frozen=True)
class Clamp:
    """Positions of one joint moved onto a limit: at how many points, and the largest move."""

    joint: str
    points: int
    excess: float  # rad

    def describe(self) -> str:
        return f"{self.joint} {self.excess:.4f} rad beyond its limit at {self.points} point(s)"


@dataclass(frozen=True)
class FollowTrajectory:
    """A validated trajectory: knots from time 0 (the start) and their positions/velocities."""

    joint_names: tuple[str, ...]
    times: Array  # (N,) s, strictly increasing, times[0] == 0
    positions: Array  # (N, J)
    velocities: Array | None  # (N, J), or None for linear interpolation
    lower: Array  # (J,)
    upper: Array  # (J,)
    clamps: tuple[Clamp, ...]

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def sample(self, t: float) -> Array:
        """Positions (J,) at ``t`` s after the start; before 0 the first, past the end the last."""
        times = self.times
        if t <= 0.0:
            return np.clip(self.positions[0], self.lower, self.upper)
        if t >= times[-1]:
            return np.clip(self.positions[-1], self.lower, self.upper)
        i = int(np.searchsorted(times, t, side="right")) - 1
        h = times[i + 1] - times[i]
        s = (t - times[i]) / h
        p0, p1 = self.positions[i], self.positions[i + 1]
        if self.velocities is None:
            value = p0 + s * (p1 - p0)
        else:
            v0, v1 = self.velocities[i], self.velocities[i + 1]
            s2, s3 = s * s, s * s * s
            value = (
                (2.0 * s3 - 3.0 * s2 + 1.0) * p0
                + (s3 - 2.0 * s2 + s) * h * v0
                + (-2.0 * s3 + 3.0 * s2) * p1
                + (s3 - s2) * h * v1
            )
        return np.clip(value, self.lower, self.upper)


def prepare_trajectory(
    joint_names: Sequence[str],
    times: Sequence[float],
    positions: Sequence[Sequence[float]],
    velocities: Sequence[Sequence[float]],
    start: Mapping[str, float],
    bounds: Mapping[str, JointBounds],
    jump_period: float,
) -> FollowTrajectory:
    """Validate, clamp and complete waypoints (see the module docstring).

    ``velocities`` has one row per point, each empty or as long as ``joint_names``; ``start``
    is the current command of at least the listed joints (and their coupled partners).
    """
    names = _checked_names(joint_names, bounds)
    if not positions:
        raise TrajectoryRefused("the trajectory has no points")
    if len(times) != len(positions) or len(velocities) != len(positions):
        raise TrajectoryRefused("times, positions and velocities differ in number of points")
    for k, row in enumerate(positions):
        if len(row) != len(names):
            raise TrajectoryRefused(
                f"point {k} has {len(row)} positions for {len(names)} joint names"
            )
    given = [len(row) > 0 for row in velocities]
    if any(given) and not all(given):
        raise TrajectoryRefused("velocities are given at some points but not at others")
    for k, row in enumerate(velocities):
        if len(row) and len(row) != len(names):
            raise TrajectoryRefused(
                f"point {k} has {len(row)} velocities for {len(names)} joint names"
            )
    t = np.asarray(times, dtype=float)
    p = np.asarray(positions, dtype=float).reshape(len(positions), len(names))
    v = np.asarray(velocities, dtype=float).reshape(p.shape) if all(given) else None
    _check_finite(names, t, p, v)
    if t[0] < 0.0:
        raise TrajectoryRefused(f"the first point is at a negative time {t[0]} s")
    if np.any(np.diff(t) <= 0.0):
        k = int(np.flatnonzero(np.diff(t) <= 0.0)[0])
        raise TrajectoryRefused(
            f"time_from_start must strictly increase: point {k + 1} at {t[k + 1]} s"
            f" follows point {k} at {t[k]} s"
        )
    names, p, v = _with_coupled_partners(names, p, v)
    lower = np.array([bounds[n].lower for n in names])
    upper = np.array([bounds[n].upper for n in names])
    speed_limit = np.array([bounds[n].velocity for n in names])
    if v is not None:
        _check_given_velocities(names, v, speed_limit)
    p, v, clamps = _clamped(names, p, v, lower, upper)
    if missing := [n for n in names if n not in start]:
        raise TrajectoryRefused(f"no current command for {missing}")
    origin = np.array([float(start[n]) for n in names])
    if t[0] > 0.0:
        # The motion from the current command, at rest, to the first point is part of the plan.
        t = np.concatenate([[0.0], t])
        p = np.vstack([origin, p])
        if v is not None:
            v = np.vstack([np.zeros(len(names)), v])
    else:
        jump = np.abs(p[0] - origin) / jump_period
        _check_speed(names, jump, speed_limit, "the jump from the current command to point 0")
    _check_segment_speeds(names, t, p, v, speed_limit)
    return FollowTrajectory(names, t, p, v, lower, upper, clamps)


def _checked_names(
    joint_names: Sequence[str], bounds: Mapping[str, JointBounds]
) -> tuple[str, ...]:
    names = tuple(joint_names)
    if not names:
        raise TrajectoryRefused("the trajectory names no joints")
    if unknown := [n for n in names if n not in bounds]:
        raise TrajectoryRefused(f"unknown joint names {unknown}")
    if duplicates := sorted({n for n in names if names.count(n) > 1}):
        raise TrajectoryRefused(f"joints listed twice: {duplicates}")
    return names


def _check_finite(names: tuple[str, ...], t: Array, p: Array, v: Array | None) -> None:
    if not np.all(np.isfinite(t)):
        k = int(np.flatnonzero(~np.isfinite(t))[0])
        raise TrajectoryRefused(f"time_from_start of point {k} is not finite")
    for label, values in (("position", p), ("velocity", v)):
        if values is not None and not np.all(np.isfinite(values)):
            k, j = (int(i[0]) for i in np.nonzero(~np.isfinite(values)))
            raise TrajectoryRefused(
                f"{label} of {names[j]} at point {k} is not finite ({values[k, j]})"
            )


def _with_coupled_partners(
    names: tuple[str, ...], p: Array, v: Array | None
) -> tuple[tuple[str, ...], Array, Array | None]:
    """Both joints of each coupled pair, equal (one motor drives them)."""
    index = {n: i for i, n in enumerate(names)}
    for follower, leader in COUPLED_JOINTS.items():
        if follower in index and leader in index:
            gap = np.abs(p[:, index[follower]] - p[:, index[leader]])
            if np.max(gap) > COUPLING_TOLERANCE:
                k = int(np.argmax(gap))
                raise TrajectoryRefused(
                    f"{follower} and {leader} share one motor but differ by {gap[k]:.6f} rad"
                    f" at point {k}"
                )
        elif follower in index or leader in index:
            present = index.get(leader, index.get(follower))
            missing = follower if leader in index else leader
            names = (*names, missing)
            p = np.column_stack([p, p[:, present]])
            if v is not None:
                v = np.column_stack([v, v[:, present]])
    return names, p, v


def _check_given_velocities(names: tuple[str, ...], v: Array, limit: Array) -> None:
    excess = np.abs(v) - limit * (1.0 + LIMIT_TOLERANCE)
    if np.any(excess > 0.0):
        k, j = np.unravel_index(int(np.argmax(excess)), excess.shape)
        raise TrajectoryRefused(
            f"velocity of {names[j]} at point {k} is {v[k, j]:.3f} rad/s, beyond its limit"
            f" {limit[j]:.3f} rad/s"
        )


def _clamped(
    names: tuple[str, ...], p: Array, v: Array | None, lower: Array, upper: Array
) -> tuple[Array, Array | None, tuple[Clamp, ...]]:
    below = p < lower - LIMIT_TOLERANCE * np.maximum(np.abs(lower), 1.0)
    above = p > upper + LIMIT_TOLERANCE * np.maximum(np.abs(upper), 1.0)
    outside = below | above
    clamps = []
    for j in np.flatnonzero(np.any(outside, axis=0)):
        excess = np.maximum(lower[j] - p[:, j], p[:, j] - upper[j])
        clamps.append(Clamp(names[j], int(np.sum(outside[:, j])), float(np.max(excess))))
    clamped = np.clip(p, lower, upper)
    if v is not None:
        v = np.where(outside, 0.0, v)
    return clamped, v, tuple(clamps)


def _check_speed(names: tuple[str, ...], speed: Array, limit: Array, where: str) -> None:
    excess = speed - limit * (1.0 + LIMIT_TOLERANCE)
    if np.any(excess > 0.0):
        j = int(np.argmax(excess))
        raise TrajectoryRefused(
            f"{where} moves {names[j]} at {speed[j]:.3f} rad/s, beyond its velocity limit"
            f" {limit[j]:.3f} rad/s"
        )


def _check_segment_speeds(
    names: tuple[str, ...], t: Array, p: Array, v: Array | None, limit: Array
) -> None:
    for i in range(len(t) - 1):
        h = t[i + 1] - t[i]
        _check_speed(
            names,
            _segment_peak_speed(h, p[i], p[i + 1], None if v is None else (v[i], v[i + 1])),
            limit,
            f"the segment from {t[i]:.3f} s to {t[i + 1]:.3f} s",
        )


def _segment_peak_speed(
    h: float, p0: Array, p1: Array, velocities: tuple[Array, Array] | None
) -> Array:
    """Largest |dq/dt| (J,) over one segment: exact for the linear and the cubic case."""
    if velocities is None:
        return np.abs(p1 - p0) / h
    v0, v1 = velocities
    # dq/ds of the Hermite cubic is the quadratic a s² + b s + c on s ∈ [0, 1]; its extreme lies
    # at an end or at the vertex -b / 2a.
    a = 6.0 * (p0 - p1) + 3.0 * h * (v0 + v1)
    b = 6.0 * (p1 - p0) - h * (4.0 * v0 + 2.0 * v1)
    c = h * v0
    peak = np.maximum(np.abs(v0), np.abs(v1)) * h
    with np.errstate(divide="ignore", invalid="ignore"):
        vertex = np.where(np.abs(a) > 0.0, -b / (2.0 * a), -1.0)
    inside = (vertex > 0.0) & (vertex < 1.0)
    at_vertex = np.abs(a * vertex**2 + b * vertex + c)
    return np.where(inside, np.maximum(peak, at_vertex), peak) / h
