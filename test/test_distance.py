"""The distance and direction model: the fit recovers the laws it is given, inverts them, and
refuses what it cannot serve; the shipped calibration holds for the shipped kick."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from dmp_kick.core.distance import (
    REFERENCE_BALL,
    CalibrationError,
    CalibrationKick,
    DistanceModel,
    FloorParameters,
    fit_distance_model,
    load_calibration,
    save_calibration,
)
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS
from dmp_kick.resources import default_calibration_file, default_primitive_file
from dmp_kick.sim.calibration import (
    CALIBRATION_CASES,
    FASTEST_SPEED_RESOLUTION,
    STRAIGHT_SPEEDS,
    CalibrationCase,
    _planner,
    _plans,
    case_speeds,
    floor_of,
    straight_as_planned,
)

PRIMITIVE = load_primitive(default_primitive_file())
FLOOR = FloorParameters(0.3, 0.8, 0.55, 0.01)
ROLLING = (0.05, 0.9, -0.12, -1.5, 2.0, -0.4, 0.1, 0.05, -0.08, 0.6, -0.9, -0.5, 0.7)  # c0..c12
TURNING = (-0.02, 0.8, 0.1, -0.03)  # g0, g1, g3, g4


def synthetic_kicks(rng: np.random.Generator, count: int = 40) -> list[CalibrationKick]:
    """Kicks that follow ROLLING and TURNING exactly, over random speeds, balls and aims."""
    c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12 = ROLLING
    g0, g1, g3, g4 = TURNING
    kicks = []
    for _ in range(count):
        v = rng.uniform(0.4, 1.5)
        ball = (rng.uniform(0.14, 0.2), rng.uniform(-0.1, 0.03))
        a = rng.uniform(-0.7, 0.8)
        rolling = (
            c0
            + c1 * v
            + c2 * v**2
            + c3 * (ball[0] - REFERENCE_BALL[0])
            + c4 * (ball[1] - REFERENCE_BALL[1])
            + a * a * (c5 + c6 * v)
            + a * (c7 + c8 * v)
            + v * (c9 * (ball[0] - REFERENCE_BALL[0]) + c10 * (ball[1] - REFERENCE_BALL[1]))
            + v * v * (c11 * (ball[0] - REFERENCE_BALL[0]) + c12 * (ball[1] - REFERENCE_BALL[1]))
        )
        distance = rolling**2 / (2 * FLOOR.rolling_deceleration)
        kicks.append(CalibrationKick(v, distance, ball, a, g0 + g1 * a + g3 * a**3 + g4 * v))
    return kicks


def test_the_fit_recovers_the_rolling_and_direction_laws_and_inverts_them() -> None:
    kicks = synthetic_kicks(np.random.default_rng(7))
    model = fit_distance_model(kicks, FLOOR, PRIMITIVE)
    np.testing.assert_allclose(model.coefficients, ROLLING, atol=1e-9)
    np.testing.assert_allclose(model.direction_coefficients, TURNING, atol=1e-9)
    assert np.max(np.abs(model.residuals())) < 1e-9
    assert np.max(np.abs(model.direction_residuals())) < 1e-9
    assert model.glancing == ()
    # The strike asked for a kick's distance and direction is that kick's aim and speed (a
    # kick inside the calibration: at its edge the other law's rounding may put it outside).
    inside = [
        k
        for k in kicks
        if model.min_speed < k.contact_speed < model.max_speed
        and model.aims[0] < k.aim < model.aims[1]
    ]
    for kick in inside[:10]:
        aim, speed = model.strike_for(kick.distance, kick.direction, kick.ball)
        assert aim == pytest.approx(kick.aim, abs=1e-9)
        assert speed == pytest.approx(kick.contact_speed, abs=1e-9)


def test_a_glancing_kick_is_left_out_of_both_fits() -> None:
    """One kick whose ball left 12° off the law of the others: the laws are those of the
    others, and the kick is listed."""
    kicks = synthetic_kicks(np.random.default_rng(9))
    odd = kicks[4]
    kicks[4] = CalibrationKick(
        odd.contact_speed, 0.5 * odd.distance, odd.ball, odd.aim, odd.direction + 0.21
    )
    model = fit_distance_model(kicks, FLOOR, PRIMITIVE)
    assert model.glancing == (kicks[4],)
    assert len(model.kicks) == len(kicks) - 1
    np.testing.assert_allclose(model.coefficients, ROLLING, atol=1e-9)
    np.testing.assert_allclose(model.direction_coefficients, TURNING, atol=1e-9)


def test_directions_and_distances_beyond_the_calibration_are_refused_by_their_limit() -> None:
    model = fit_distance_model(synthetic_kicks(np.random.default_rng(3)), FLOOR, PRIMITIVE)
    low, high = model.directions(1.0)
    with pytest.raises(CalibrationError, match=r"direction \+\d+\.\d° is outside the calibrated"):
        model.aim_for(high + math.radians(1.0), 1.0)
    with pytest.raises(CalibrationError, match="is outside the calibrated"):
        model.aim_for(low - math.radians(1.0), 1.0)
    reach = model.max_distance(REFERENCE_BALL)
    with pytest.raises(CalibrationError, match=r"distance .* m is outside the calibrated"):
        model.contact_speed(reach + 0.1, REFERENCE_BALL)


def test_a_ball_whose_law_peaks_inside_the_calibration_is_served_up_to_its_peak() -> None:
    """From a ball where v_roll peaks at 1.2 m/s (the leg's delivered speed levelling off)
    the longest kick is the peak's, and no distance asks for more speed than the peak."""
    model = fit_distance_model(synthetic_kicks(np.random.default_rng(3)), FLOOR, PRIMITIVE)
    # v_roll = 0.1 + 1.2·v − 0.5·v² at the reference ball: its peak lies at 1.2 m/s.
    peaked = dataclasses.replace(
        model, coefficients=(0.1, 1.2, -0.5, *model.coefficients[3:9], 0.0, 0.0, 0.0, 0.0)
    )
    assert peaked.fastest_speed(REFERENCE_BALL) == pytest.approx(1.2, abs=1e-12)
    reach = peaked.max_distance(REFERENCE_BALL)
    assert reach == pytest.approx((0.1 + 1.2 * 1.2 - 0.5 * 1.44) ** 2 / 0.6, abs=1e-12)
    assert peaked.rest_distance(peaked.max_speed, REFERENCE_BALL) < reach
    assert peaked.contact_speed(reach, REFERENCE_BALL) == pytest.approx(1.2, abs=1e-6)
    half = peaked.contact_speed(0.5 * reach, REFERENCE_BALL)
    assert peaked.rest_distance(half, REFERENCE_BALL) == pytest.approx(0.5 * reach, abs=1e-9)
    with pytest.raises(CalibrationError, match=r"outside the calibrated"):
        peaked.contact_speed(reach + 0.01, REFERENCE_BALL)
    # The law of the fit rises over all of it: its longest kick is the fastest's.
    assert model.fastest_speed(REFERENCE_BALL) == model.max_speed


def test_a_direction_law_that_folds_back_is_refused() -> None:
    """A law whose direction falls as the aim rises has no inverse: the planner could not
    choose an aim from it."""
    model = fit_distance_model(synthetic_kicks(np.random.default_rng(5)), FLOOR, PRIMITIVE)
    with pytest.raises(CalibrationError, match="does not rise over the calibrated aims"):
        DistanceModel(
            coefficients=model.coefficients,
            direction_coefficients=(0.0, -0.5, 0.0, 0.0),
            aims=model.aims,
            min_speed=model.min_speed,
            max_speed=model.max_speed,
            floor=FLOOR,
            strike=model.strike,
        )


def test_a_calibration_file_round_trips_and_an_old_format_is_refused(tmp_path) -> None:
    model = fit_distance_model(synthetic_kicks(np.random.default_rng(11)), FLOOR, PRIMITIVE)
    path = save_calibration(model, tmp_path / "calibration.yaml")
    again = load_calibration(path)
    assert again.coefficients == model.coefficients
    assert again.direction_coefficients == model.direction_coefficients
    assert again.aims == model.aims
    assert again.kicks == model.kicks
    assert again.glancing == model.glancing
    old = path.read_text().replace("format_version: 3", "format_version: 2")
    path.write_text(old)
    with pytest.raises(CalibrationError, match="format_version 2 is not supported"):
        load_calibration(path)


def test_the_shipped_calibration_holds_for_the_shipped_kick_and_floor() -> None:
    """The planner's default: fitted with this primitive on this floor, to 0.25 m RMS in
    distance and 5° in every direction, over directions both ways."""
    model = load_calibration(default_calibration_file())
    assert model.holds_for(PRIMITIVE, floor_of(DEFAULT_SIM_PARAMETERS)) is None
    assert np.sqrt(np.mean(model.residuals() ** 2)) < 0.25
    assert np.degrees(np.max(np.abs(model.direction_residuals()))) < 5.0
    low, high = np.degrees(model.directions(1.0))
    assert low < -30.0 and high > 40.0


def test_a_straight_case_is_also_kicked_at_the_fastest_speed_its_joints_allow() -> None:
    """From (0.15, -0.03) the hip refuses 1.35 m/s: the case adds the fastest speed the
    planner plans there, within 0.01 m/s below the refused one; a case whose every speed
    plans, or an aimed one, keeps its speeds."""
    inner = next(c for c in CALIBRATION_CASES if c.ball == (0.15, -0.03))
    speeds = case_speeds(PRIMITIVE, inner)
    assert speeds[: len(STRAIGHT_SPEEDS)] == STRAIGHT_SPEEDS and len(speeds) == 9
    planner = _planner(PRIMITIVE, inner)
    fastest = speeds[-1]
    refused = min(v for v in STRAIGHT_SPEEDS if v > fastest)
    assert _plans(planner, inner, fastest) and not _plans(planner, inner, refused)
    assert not _plans(planner, inner, fastest + 2 * FASTEST_SPEED_RESOLUTION)
    middle = next(c for c in CALIBRATION_CASES if c.ball == (0.17, -0.05))
    assert case_speeds(PRIMITIVE, middle) == STRAIGHT_SPEEDS
    aimed = next(c for c in CALIBRATION_CASES if c.aim != 0.0)
    assert case_speeds(PRIMITIVE, aimed) == aimed.speeds


def test_the_second_pass_strikes_the_straight_cases_as_the_planner_strikes_straight() -> None:
    """A straight request is struck along the direction law's aim for 0°, inwards by 1-2.4° at
    1-1.4 m/s: the second pass kicks the straight cases so (a left kick mirrored) and leaves
    the aimed cases as they were kicked."""
    model = load_calibration(default_calibration_file())
    right = CalibrationCase((0.17, -0.05), "right", 0.0, (1.0, 1.4))
    left = CalibrationCase((0.17, 0.05), "left", 0.0, (1.0, 1.4))
    aimed = CalibrationCase((0.17, -0.1), "right", math.radians(-30.0), (1.0,))
    tasks = [(right, 1.0), (right, 1.4), (left, 1.4), (aimed, 1.0)]
    again = straight_as_planned(model, tasks)
    assert [(case.ball, speed) for case, speed in again] == [
        ((0.17, -0.05), 1.0),
        ((0.17, -0.05), 1.4),
        ((0.17, 0.05), 1.4),
    ]
    aims = [case.aim for case, _ in again]
    assert aims[0] == pytest.approx(model.aim_for(0.0, 1.0), abs=1e-12)
    assert aims[1] == pytest.approx(model.aim_for(0.0, 1.4), abs=1e-12)
    assert aims[2] == pytest.approx(-aims[1], abs=1e-12)
    assert 0.5 < math.degrees(aims[1]) < 4.0 and aims[0] < aims[1]
    # The shipped calibration was fitted so: its straight kicks (aimed kicks are 20° and more
    # off) were struck within 0.3° of the aim its own direction law gives a straight request.
    straight = [kick for kick in model.kicks if abs(kick.aim) < math.radians(10.0)]
    assert len(straight) > 100
    assert max(
        abs(kick.aim - model.aim_for(0.0, kick.contact_speed)) for kick in straight
    ) < math.radians(0.3)
