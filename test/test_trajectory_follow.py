"""Trajectory validation, clamping and sampling (dmp_kick.core.trajectory_follow)."""

import math
import re

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from dmp_kick.core.trajectory_follow import (
    JointBounds,
    TrajectoryRefused,
    nao_bounds,
    prepare_trajectory,
)
from dmp_kick.model.nao_table import STAND_INIT, joint

BOUNDS = nao_bounds()
PERIOD = 0.01


def prepare(names, times, positions, velocities=None, start=None):
    velocities = velocities if velocities is not None else [[] for _ in positions]
    return prepare_trajectory(
        names, times, positions, velocities, start or STAND_INIT, BOUNDS, PERIOD
    )


def test_hermite_sampling_matches_scipy_and_starts_from_the_current_command():
    times = [0.5, 1.0, 1.5]
    positions = [[0.1, -0.2], [0.3, 0.0], [0.2, 0.1]]
    velocities = [[0.0, 0.2], [0.5, 0.3], [0.0, 0.0]]
    start = {**STAND_INIT, "HeadYaw": 0.05, "HeadPitch": -0.1}
    trajectory = prepare(["HeadYaw", "HeadPitch"], times, positions, velocities, start)
    assert trajectory.duration == 1.5
    assert trajectory.clamps == ()
    # The segment from the current command (at rest) to the first point is prepended.
    knots = [0.0, *times]
    values = np.vstack([[0.05, -0.1], positions])
    slopes = np.vstack([[0.0, 0.0], velocities])
    reference = CubicHermiteSpline(knots, values, slopes)
    for t in np.linspace(0.0, 1.5, 151):
        np.testing.assert_allclose(trajectory.sample(t), reference(t), atol=1e-12, rtol=0)
    np.testing.assert_array_equal(trajectory.sample(-1.0), [0.05, -0.1])
    np.testing.assert_array_equal(trajectory.sample(9.0), positions[-1])


def test_without_velocities_the_interpolation_is_linear():
    trajectory = prepare(["HeadYaw"], [0.0, 1.0], [[0.0], [0.3]], start={"HeadYaw": 0.0})
    assert trajectory.velocities is None
    assert trajectory.sample(0.25)[0] == pytest.approx(0.075, abs=1e-15)


def test_one_hip_yaw_pitch_brings_its_coupled_partner():
    trajectory = prepare(["RHipYawPitch"], [0.0, 1.0], [[0.0], [-0.2]])
    assert trajectory.joint_names == ("RHipYawPitch", "LHipYawPitch")
    np.testing.assert_array_equal(trajectory.sample(1.0), [-0.2, -0.2])


@pytest.mark.parametrize(
    ("names", "times", "positions", "velocities", "reason"),
    [
        ([], [0.0], [[]], None, "names no joints"),
        (["HeadYaw", "Tail"], [0.0], [[0.0, 0.0]], None, "unknown joint names ['Tail']"),
        (["HeadYaw", "HeadYaw"], [0.0], [[0.0, 0.0]], None, "listed twice"),
        (["HeadYaw"], [], [], None, "no points"),
        (["HeadYaw"], [0.0, 1.0], [[0.0], [math.nan]], None, "HeadYaw at point 1 is not finite"),
        (["HeadYaw"], [0.0, math.inf], [[0.0], [0.1]], None, "time_from_start of point 1"),
        (["HeadYaw"], [0.0, 1.0], [[0.0], [0.1]], [[0.0], [math.nan]], "velocity of HeadYaw"),
        (["HeadYaw"], [0.0, 1.0, 1.0], [[0.0], [0.1], [0.2]], None, "strictly increase"),
        (["HeadYaw"], [0.0, 1.0, 0.5], [[0.0], [0.1], [0.2]], None, "strictly increase"),
        (["HeadYaw"], [-0.1, 1.0], [[0.0], [0.1]], None, "negative time"),
        (["HeadYaw"], [0.0], [[0.0, 0.1]], None, "2 positions for 1 joint names"),
        (["HeadYaw"], [0.0, 1.0], [[0.0], [0.1]], [[0.0], []], "some points but not at others"),
        (["HeadYaw"], [0.0, 1.0], [[0.0], [0.1]], [[8.0], [0.0]], "beyond its limit 7.460"),
        (["HeadYaw"], [0.0, 0.1], [[0.0], [1.0]], None, "at 10.000 rad/s, beyond"),
        (["HeadYaw"], [0.0], [[0.5]], None, "the jump from the current command"),
        (
            ["LHipYawPitch", "RHipYawPitch"],
            [0.0, 1.0],
            [[0.0, 0.0], [0.1, 0.0]],
            None,
            "share one motor",
        ),
    ],
    ids=[
        "empty-names",
        "unknown",
        "duplicate",
        "no-points",
        "nan-position",
        "inf-time",
        "nan-velocity",
        "equal-times",
        "decreasing-times",
        "negative-time",
        "row-length",
        "mixed-velocities",
        "velocity-limit",
        "implied-speed",
        "jump",
        "coupling",
    ],
)
def test_refused(names, times, positions, velocities, reason):
    with pytest.raises(TrajectoryRefused, match=re.escape(reason)):
        prepare(names, times, positions, velocities, start={n: 0.0 for n in BOUNDS})


def test_cubic_overshoot_between_points_counts_against_the_velocity_limit():
    # Both ends within the limit, but the cubic between them is faster than the head's 7.46 rad/s:
    # dq/dt peaks at 1.5 * 0.6 / 0.1 = 9 rad/s in the middle of a rest-to-rest segment.
    with pytest.raises(TrajectoryRefused, match=r"9\.000 rad/s"):
        prepare(["HeadYaw"], [0.0, 0.1], [[0.0], [0.6]], [[0.0], [0.0]], start={"HeadYaw": 0.0})
    slower = prepare(
        ["HeadYaw"], [0.0, 0.1], [[0.0], [0.45]], [[0.0], [0.0]], start={"HeadYaw": 0.0}
    )
    speeds = np.diff([slower.sample(t)[0] for t in np.linspace(0, 0.1, 10001)]) / 1e-5
    assert np.max(speeds) == pytest.approx(6.75, abs=1e-3)


def test_positions_beyond_limits_are_clamped_and_reported():
    upper = joint("HeadPitch").upper
    trajectory = prepare(
        ["HeadYaw", "HeadPitch"],
        [0.0, 1.0, 2.0],
        [[0.0, 0.0], [0.1, upper + 0.05], [0.0, upper + 0.02]],
        [[0.0, 0.0], [0.0, 0.3], [0.0, 0.0]],
        start={"HeadYaw": 0.0, "HeadPitch": 0.0},
    )
    (clamp,) = trajectory.clamps
    assert (clamp.joint, clamp.points) == ("HeadPitch", 2)
    assert clamp.excess == pytest.approx(0.05, abs=1e-12)
    assert clamp.describe() == "HeadPitch 0.0500 rad beyond its limit at 2 point(s)"
    samples = np.array([trajectory.sample(t) for t in np.linspace(0.0, 2.0, 401)])
    assert np.max(samples[:, 1]) <= upper
    assert trajectory.sample(1.0)[1] == upper
    # The clamped point rests at the stop: its velocity became 0.
    assert trajectory.velocities[2, 1] == 0.0


def test_a_point_on_the_limit_up_to_rounding_is_not_a_clamp():
    bounds = {"HeadYaw": JointBounds(-1.0, 1.0, 10.0)}
    trajectory = prepare_trajectory(
        ["HeadYaw"], [0.0, 1.0], [[0.0], [1.0 + 1e-12]], [[], []], {"HeadYaw": 0.0}, bounds, PERIOD
    )
    assert trajectory.clamps == ()
    assert trajectory.sample(1.0)[0] == 1.0
