"""``dmp-kick calibrate``: the distance and direction model fitted from simulated kicks
(core/distance.py).

Every kick of the fit is planned by :class:`~dmp_kick.core.plan.KickPlanner` at a set contact
speed and strike direction (aim) and run in the MuJoCo world
(:func:`~dmp_kick.sim.kick_run.execute_plan`, the joint trajectory with the balance feedback,
until the ball rests), over a few balls of both feet and speeds from slow to the fastest the
joints allow: straight kicks from the middle and corners of the straight workspace, and kicks
aimed inwards and outwards from balls where the legs serve those directions. A kick that falls,
misses its contact point (the success rule's foot–ball error) or is refused by the planner is
left out and reported; the others' rest distances and directions are fitted. The straight
kicks are then kicked again along the aim the fitted direction law strikes a straight request
with, and the laws fitted again to those and the aimed kicks (:func:`calibrate` says why).
"""

from __future__ import annotations

import contextlib
import math
import multiprocessing
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from dmp_kick.core.distance import (
    CalibrationKick,
    DistanceModel,
    FloorParameters,
    fit_distance_model,
)
from dmp_kick.core.kick_geometry import BallRefused, Workspace
from dmp_kick.core.plan import KickPlanner, KickUnreachable, PlanOptions, TargetRefused
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.kick_run import MAX_FOOT_BALL_ERROR, execute_plan, kick_outcome
from dmp_kick.sim.world import NaoWorld


@dataclass(frozen=True)
class CalibrationCase:
    """A ball (base_footprint, m) kicked by ``foot`` along ``aim`` (rad, base_footprint) at
    each speed."""

    ball: tuple[float, float]
    foot: str
    aim: float
    speeds: tuple[float, ...]
    #: Also kick at the fastest contact speed the joints allow from this ball (below the
    #: fastest of ``speeds``): where the planner's largest distance from it lies.
    fastest: bool = False

    def right_kick(self, angle: float) -> float:
        """``angle`` (rad, base_footprint) in the frame of a right kick: a left kick's is
        mirrored."""
        return -angle if self.foot == "left" else angle

    @property
    def right_kick_ball(self) -> tuple[float, float]:
        """``ball`` as a right kick sees it: a left kick's y mirrored."""
        return (self.ball[0], -self.ball[1] if self.foot == "left" else self.ball[1])


#: Planned contact speeds of the straight kicks (m/s); the fastest the joints refuse are left
#: out. 0.3 m/s rolls the ball about 0.3 m: a 0.5 m kick lies inside the calibration from every
#: ball. The fastest, 1.4 m/s, is the planner's: up to 1.5 m/s, 6 of the 46 largest kicks of
#: the evaluation (of commit fa5dd6e, at 1.5 m/s from balls x 0.149-0.157 m) kept the CoP 5 mm
#: inside the support sole in only 97-98 % of single support (the support foot rocking onto
#: its toe after the strike); each of them kicked at 1.4 m/s kept it (4.4-5.1 m).
STRAIGHT_SPEEDS = (0.3, 0.4, 0.6, 0.8, 1.0, 1.2, 1.3, 1.4)
#: Speeds of the aimed kicks: a turned swing reaches the joints' speed limits sooner.
AIMED_SPEEDS = (0.5, 0.7, 0.9, 1.1, 1.3)
#: Straight kicks from over the straight workspace, both feet: the ball's place along the foot
#: changes the distance by a quarter (0.15 against 0.18 m ahead at 0.6-1.2 m/s). The corners of
#: the region the map serves straight (x 0.15-0.19 m, |y| 0.03-0.07 m) are among them, and its
#: inner edge, whose fastest kicks level off: the place terms are fitted over all of it, not
#: extrapolated.
_STRAIGHT_BALLS = (
    (0.15, -0.03),
    (0.19, -0.03),
    (0.15, -0.07),
    (0.19, -0.07),
    (0.155, 0.03),
    (0.19, 0.07),
    (0.17, -0.03),
    (0.165, 0.03),
    (0.17, -0.05),
    (0.165, -0.035),
    (0.18, -0.06),
    (0.155, -0.06),
    (0.155, -0.045),
    (0.19, -0.05),
    (0.185, -0.04),
    (0.17, 0.05),
    (0.175, 0.04),
    (0.16, 0.055),
    (0.185, 0.045),
)
#: (ball, foot, aim in degrees) of the aimed kicks: outward from balls further out, inward from
#: balls in front of the support foot, where the legs serve those directions; three mirrored on
#: the left foot.
_AIMED_BALLS = (
    ((0.15, -0.12), "right", -55.0),
    ((0.15, -0.12), "right", -50.0),
    ((0.17, -0.10), "right", -40.0),
    ((0.17, -0.10), "right", -30.0),
    ((0.17, -0.08), "right", -20.0),
    ((0.17, -0.035), "right", 20.0),
    ((0.16, 0.02), "right", 40.0),
    ((0.16, 0.01), "right", 55.0),
    ((0.17, 0.10), "left", 40.0),
    ((0.17, 0.08), "left", 20.0),
    ((0.16, -0.02), "left", -40.0),
)
CALIBRATION_CASES = tuple(
    CalibrationCase(ball, "right" if ball[1] < 0.0 else "left", 0.0, STRAIGHT_SPEEDS, True)
    for ball in _STRAIGHT_BALLS
) + tuple(
    CalibrationCase(ball, foot, math.radians(aim), AIMED_SPEEDS) for ball, foot, aim in _AIMED_BALLS
)
#: The aimed kicks' balls lie beyond the straight kick's workspace: the planner is asked only
#: whether the legs can kick them.
CALIBRATION_WORKSPACE = Workspace(0.12, 0.24, -0.12, 0.12)
#: Rolling time allowed for a kick (s): a 5 m kick rolls for about 6 s on the default floor.
ROLL_TIME = 12.0
#: The fastest speed a case's joints allow is bisected to this (m/s).
FASTEST_SPEED_RESOLUTION = 0.01


def floor_of(params: SimParameters) -> FloorParameters:
    """The floor and impact parameters a distance model holds for."""
    return FloorParameters(
        rolling_deceleration=params.ball_rolling_deceleration,
        floor_friction=params.floor_friction,
        ball_restitution=params.ball_restitution,
        ball_contact_time=params.ball_contact_time,
    )


@dataclass(frozen=True)
class CalibrationRun:
    """One kick of the fit: what was asked and, if it was kicked, what it did."""

    case: CalibrationCase
    contact_speed: float
    distance: float | None  # rest distance, m; None when left out
    direction: float | None  # the ball's direction, rad, right-kick frame; None when left out
    left_out: str | None  # why it was left out

    @property
    def ball(self) -> tuple[float, float]:
        return self.case.ball


def _planner(primitive: KickPrimitive, case: CalibrationCase) -> KickPlanner:
    options = PlanOptions(
        kick_foot=case.foot, workspace=CALIBRATION_WORKSPACE, max_direction=math.radians(70.0)
    )
    return KickPlanner(primitive, options)


def _plans(planner: KickPlanner, case: CalibrationCase, contact_speed: float) -> bool:
    try:
        planner.plan(np.array([*case.ball, BALL_RADIUS]), contact_speed=contact_speed, aim=case.aim)
    except (BallRefused, TargetRefused, KickUnreachable):
        return False
    return True


def case_speeds(primitive: KickPrimitive, case: CalibrationCase) -> tuple[float, ...]:
    """The contact speeds ``case`` is kicked at: its ``speeds`` and, for a ``fastest`` case
    whose fastest listed speed the joints refuse, the fastest they allow (bisected between the
    fastest listed speed planned and the slowest refused). The planner's largest distance from
    a ball is kicked there; without it the fit extrapolated the last 0.15 m/s, and the longest
    kicks from balls near the support foot fell 17 % short."""
    if not case.fastest:
        return case.speeds
    planner = _planner(primitive, case)
    planned = [v for v in case.speeds if _plans(planner, case, v)]
    if not planned or planned[-1] == case.speeds[-1]:
        return case.speeds
    low = planned[-1]
    high = min(v for v in case.speeds if v > low)
    while high - low > FASTEST_SPEED_RESOLUTION:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if _plans(planner, case, middle) else (low, middle)
    # Rounded down onto the resolution's grid (its last bits off, so that it prints as such).
    fastest = round(math.floor(low / FASTEST_SPEED_RESOLUTION) * FASTEST_SPEED_RESOLUTION, 9)
    return case.speeds if fastest <= planned[-1] else (*case.speeds, fastest)


def calibration_kick(
    primitive: KickPrimitive,
    params: SimParameters,
    case: CalibrationCase,
    contact_speed: float,
) -> CalibrationRun:
    """Plan and simulate one kick of the fit."""
    planner = _planner(primitive, case)
    try:
        plan = planner.plan(
            np.array([*case.ball, BALL_RADIUS]), contact_speed=contact_speed, aim=case.aim
        )
    except (BallRefused, TargetRefused, KickUnreachable) as error:
        return CalibrationRun(case, contact_speed, None, None, f"refused: {error}")
    world = NaoWorld(params)
    outcome = kick_outcome(execute_plan(world, plan, roll_time=ROLL_TIME), plan)
    if outcome.fell:
        return CalibrationRun(case, contact_speed, None, None, "fell")
    if outcome.foot_ball_error > MAX_FOOT_BALL_ERROR:
        return CalibrationRun(
            case,
            contact_speed,
            None,
            None,
            f"missed its contact point by {1000 * outcome.foot_ball_error:.1f} mm",
        )
    direction = case.right_kick(outcome.ball_direction)
    return CalibrationRun(case, contact_speed, outcome.ball_travel, direction, None)


def _run(task: tuple[dict, SimParameters, CalibrationCase, float]) -> CalibrationRun:
    data, params, case, speed = task
    return calibration_kick(KickPrimitive.from_dict(data), params, case, speed)


def calibration_tasks(
    primitive: KickPrimitive, cases: Sequence[CalibrationCase] = CALIBRATION_CASES
) -> list[tuple[CalibrationCase, float]]:
    """Every (case, contact speed) ``calibrate`` simulates."""
    return [(case, speed) for case in cases for speed in case_speeds(primitive, case)]


def calibrate(
    primitive: KickPrimitive,
    params: SimParameters = DEFAULT_SIM_PARAMETERS,
    cases: Sequence[CalibrationCase] = CALIBRATION_CASES,
    workers: int = 1,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[DistanceModel, list[CalibrationRun]]:
    """Simulate every case at each of its speeds, fit the laws, then kick the straight cases
    again as the planner strikes a straight request, along the aim the fitted direction law
    gives for straight ahead (``DistanceModel.aim_for(0, v)``), and fit again to those and the
    aimed kicks; returns the model and the runs of the second fit.

    Why twice: the direction law turns a straight request's strike inwards by up to 2.4° (at
    1.4 m/s), and struck so, the fastest kicks from balls near the toe rolled 5 % less than
    struck straight ((0.154, -0.031): 4.94 against 5.18 m; (0.151, -0.060): 4.42 against
    4.67 m), which the law's aim terms, fitted over aims of 20-55°, did not see: in ``make eval``
    (at 4ed8527) the largest kicks from balls less than 0.165 m ahead fell short by a median 10 %
    and up to 16 %."""
    data = primitive.to_dict()
    tasks = calibration_tasks(primitive, cases)
    total = _kick_count(tasks)
    done = 0

    def simulate(batch: Sequence[tuple[CalibrationCase, float]]) -> list[CalibrationRun]:
        nonlocal done
        runs = []
        jobs = [(data, params, case, speed) for case, speed in batch]
        for run in map(_run, jobs) if pool is None else pool.imap(_run, jobs):
            runs.append(run)
            done += 1
            if progress is not None:
                progress(done, total)
        return runs

    with contextlib.ExitStack() as stack:
        pool = (
            stack.enter_context(multiprocessing.get_context("spawn").Pool(workers))
            if workers > 1
            else None
        )
        runs = simulate(tasks)
        again = straight_as_planned(_fit(runs, params, primitive), tasks)
        runs = [run for run in runs if run.case.aim != 0.0] + simulate(again)
    return _fit(runs, params, primitive), runs


def straight_as_planned(
    model: DistanceModel, tasks: Sequence[tuple[CalibrationCase, float]]
) -> list[tuple[CalibrationCase, float]]:
    """The straight ``tasks`` struck along the aim ``model``'s direction law gives a straight
    request at their speed (mirrored for a left kick); the aimed ones are left out."""
    return [
        (replace(case, aim=case.right_kick(model.aim_for(0.0, speed))), speed)
        for case, speed in tasks
        if case.aim == 0.0
    ]


def calibration_kick_count(primitive: KickPrimitive) -> int:
    """How many kicks ``calibrate`` simulates."""
    return _kick_count(calibration_tasks(primitive))


def _kick_count(tasks: Sequence[tuple[CalibrationCase, float]]) -> int:
    """Every task, and the straight ones again."""
    return len(tasks) + sum(case.aim == 0.0 for case, _ in tasks)


def _fit(
    runs: Sequence[CalibrationRun], params: SimParameters, primitive: KickPrimitive
) -> DistanceModel:
    kicks = [
        CalibrationKick(
            run.contact_speed,
            run.distance,
            run.case.right_kick_ball,
            run.case.right_kick(run.case.aim),
            run.direction,
        )
        for run in runs
        if run.distance is not None and run.direction is not None
    ]
    return fit_distance_model(kicks, floor_of(params), primitive)
