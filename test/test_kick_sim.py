"""The qp kick in MuJoCo meets the acceptance criteria, and a run is reproducible without ROS.

Each kick is planned with the default options, streamed into NaoWorld by ``execute_plan`` with
the default balance feedback, and measured by ``kick_outcome``; the numbers are printed (run with
``-s``) so a failure shows by how much. Three balls: the default one and one per foot.
"""

from __future__ import annotations

from functools import cache

import mujoco
import numpy as np
import pytest

from dmp_kick.core.distance import load_calibration
from dmp_kick.core.plan import KickPlan, PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.resources import default_calibration_file, default_primitive_file
from dmp_kick.sim.kick_run import (
    MAX_FOOT_BALL_ERROR,
    MAX_SOLE_TILT,
    MIN_BALL_TRAVEL,
    MIN_COP_MARGIN,
    MIN_COP_SHARE,
    KickOutcome,
    KickRecord,
    execute_plan,
    kick_outcome,
)
from dmp_kick.sim.world import NaoWorld

PRIMITIVE = load_primitive(default_primitive_file())
CALIBRATION = load_calibration(default_calibration_file())
#: The default ball, a ball towards the outer edge of the right foot's workspace, its left mirror.
BALLS = [(0.17, -0.05), (0.18, -0.06), (0.175, 0.04)]


def _plan(ball: tuple[float, float]) -> KickPlan:
    """The default kick: straight ahead, PlanOptions.default_distance far."""
    return plan_kick(
        PRIMITIVE, np.array([*ball, 0.05]), PlanOptions(method="qp"), calibration=CALIBRATION
    )


@cache
def _run(ball: tuple[float, float]) -> tuple[KickPlan, KickRecord, KickOutcome]:
    """The default kick of ``ball`` run once for the tests that measure it."""
    plan = _plan(ball)
    record = execute_plan(NaoWorld(), plan)
    return plan, record, kick_outcome(record, plan)


@pytest.mark.parametrize("ball", BALLS)
def test_qp_kick_meets_the_acceptance_criteria(ball) -> None:
    plan, _, outcome = _run(ball)
    print(
        f"\nball {ball} ({plan.kick_side} foot): fell {outcome.fell}, "
        f"foot-ball error {outcome.foot_ball_error * 1000:.1f} mm, "
        f"travel {outcome.ball_travel:.2f} m, max sole tilt "
        f"{np.degrees(outcome.max_sole_tilt):.2f} deg, CoP >= {MIN_COP_MARGIN * 1000:.0f} mm "
        f"inside for {outcome.cop_share_inside:.1%} of {outcome.single_support_samples} "
        f"single-support samples (min margin {outcome.min_cop_margin * 1000:.1f} mm); "
        f"{outcome.saturated_servo or 'no servo'} at its torque limit for "
        f"{outcome.servo_saturation:.0%} of the kick"
    )
    assert plan.kick_side == ("right" if ball[1] < 0 else "left")
    assert not outcome.fell
    assert outcome.foot_ball_error <= MAX_FOOT_BALL_ERROR
    assert outcome.ball_travel >= MIN_BALL_TRAVEL
    assert outcome.max_sole_tilt < MAX_SOLE_TILT
    assert outcome.single_support_samples > 75  # about 0.85 s on one foot at 100 Hz
    assert outcome.cop_share_inside >= MIN_COP_SHARE
    assert outcome.success


@pytest.mark.parametrize("ball", BALLS)
def test_no_servo_is_at_its_torque_limit_before_the_strike(ball) -> None:
    """docs/MODEL.md, "Servo torque saturation": with the support ankle's torque fed forward at
    1.2 the support ankle no longer reaches its limit as the weight comes onto it (at 1.0 it
    did for 6-8 control periods of these kicks, 4.7-6.8 % of the kick in all); what is left is
    the kicking hip pitch 0.15-0.18 s after the strike, for the first physics step after each
    new target (2.7 % of the kick)."""
    plan, record, outcome = _run(ball)
    before = set().union(*record.saturated[: plan.contact_index])
    print(
        f"\nball {ball}: {outcome.saturated_servo or 'no servo'} at its torque limit for "
        f"{outcome.servo_saturation:.1%} of the kick; before the strike: {sorted(before)}"
    )
    assert not before
    assert outcome.servo_saturation < 0.035


def test_a_run_is_reproducible_without_lock_step() -> None:
    """The same plan, twice in one world and once in a fresh one: the same ball travel to 1 mm
    (MuJoCo is deterministic and execute_plan resets the whole state, feedback included)."""
    plan = _plan(BALLS[0])
    world = NaoWorld()
    travels = [kick_outcome(execute_plan(world, plan), plan).ball_travel for _ in range(2)]
    travels.append(kick_outcome(execute_plan(NaoWorld(), plan), plan).ball_travel)
    print(f"\nball travel of three runs: {[round(t, 6) for t in travels]} m")
    assert max(travels) - min(travels) < 1e-3


def test_island_discovery_off_leaves_a_kick_as_it_was() -> None:
    """The scene turns MuJoCo's island discovery off for speed (docs/BENCHMARKS.md); with it on,
    the same kick ends the same: a change of solver bookkeeping, not of physics."""
    plan = _plan(BALLS[0])
    discovering = NaoWorld()
    assert discovering.model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_ISLAND
    discovering.model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
    with_islands = kick_outcome(execute_plan(discovering, plan), plan).as_dict()
    without = kick_outcome(execute_plan(NaoWorld(), plan), plan).as_dict()
    print(f"\nwith island discovery {with_islands}\nwithout {without}")
    assert with_islands == pytest.approx(without, abs=1e-4)


def test_the_ball_rolled_alone_rests_where_the_whole_scene_rolls_it() -> None:
    """execute_plan hands the roll to the floor-and-ball scene once the ball is out of reach:
    the rest point is the whole scene's to 1 mm, and the hand-off happened."""
    plan = _plan(BALLS[0])
    alone = execute_plan(NaoWorld(), plan)
    whole = execute_plan(NaoWorld(), plan, ball_alone=False)
    assert alone.ball_rest is not None and whole.ball_rest is None
    assert len(alone.times) < len(whole.times)
    np.testing.assert_allclose(alone.ball_rest, whole.ball[-1][:2], atol=1e-3)
    assert np.linalg.norm(alone.ball_rest - whole.ball[0][:2]) > 1.0
