"""``dmp-kick calibrate``: the distance model fitted from simulated kicks (core/distance.py).

Every kick of the fit is planned by :class:`~dmp_kick.core.plan.KickPlanner` at a set contact
speed and run in the MuJoCo world (:func:`~dmp_kick.sim.kick_run.execute_plan`, the joint
trajectory with the balance feedback, until the ball rests), over a few balls of both feet and
speeds from slow to the fastest the joints allow. A kick that falls, misses its contact point
(the success rule's foot–ball error) or is refused by the planner is left out and reported;
the others' rest distances are fitted.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from dmp_kick.core.distance import (
    CalibrationKick,
    DistanceModel,
    FloorParameters,
    fit_distance_model,
)
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.plan import KickPlanner, PlanOptions
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.kick_run import MAX_FOOT_BALL_ERROR, execute_plan, kick_outcome
from dmp_kick.sim.world import NaoWorld

#: Balls of the fit (base_footprint): the middle and two corners of the straight power kick's
#: workspace of each foot.
CALIBRATION_BALLS = ((0.17, -0.05), (0.165, -0.035), (0.18, -0.06), (0.17, 0.05), (0.175, 0.04))
#: Planned contact speeds of the fit (m/s); the fastest the joints refuse are left out.
CALIBRATION_SPEEDS = (0.4, 0.6, 0.8, 1.0, 1.2, 1.35, 1.5)
#: Rolling time allowed for a kick (s): a 5 m kick rolls for about 6 s on the default floor.
ROLL_TIME = 12.0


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

    ball: tuple[float, float]
    contact_speed: float
    distance: float | None  # rest distance, m; None when left out
    left_out: str | None  # why it was left out


def calibration_kick(
    primitive: KickPrimitive,
    params: SimParameters,
    ball: tuple[float, float],
    contact_speed: float,
) -> CalibrationRun:
    """Plan and simulate one kick of the fit."""
    planner = KickPlanner(primitive, PlanOptions())
    try:
        plan = planner.plan(np.array([*ball, BALL_RADIUS]), contact_speed=contact_speed)
    except BallRefused as error:
        return CalibrationRun(ball, contact_speed, None, f"refused: {error}")
    world = NaoWorld(params)
    outcome = kick_outcome(execute_plan(world, plan, roll_time=ROLL_TIME), plan)
    if outcome.fell:
        return CalibrationRun(ball, contact_speed, None, "fell")
    if outcome.foot_ball_error > MAX_FOOT_BALL_ERROR:
        return CalibrationRun(
            ball,
            contact_speed,
            None,
            f"missed its contact point by {1000 * outcome.foot_ball_error:.1f} mm",
        )
    return CalibrationRun(ball, contact_speed, outcome.ball_travel, None)


def _run(task: tuple[dict, SimParameters, tuple[float, float], float]) -> CalibrationRun:
    data, params, ball, speed = task
    return calibration_kick(KickPrimitive.from_dict(data), params, ball, speed)


def calibrate(
    primitive: KickPrimitive,
    params: SimParameters = DEFAULT_SIM_PARAMETERS,
    balls: Sequence[tuple[float, float]] = CALIBRATION_BALLS,
    speeds: Sequence[float] = CALIBRATION_SPEEDS,
    workers: int = 1,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[DistanceModel, list[CalibrationRun]]:
    """Simulate every ball × speed and fit the distance model to the kicks that count."""
    tasks = [(primitive.to_dict(), params, ball, speed) for ball in balls for speed in speeds]
    runs: list[CalibrationRun] = []
    if workers <= 1:
        results = map(_run, tasks)
        for done, run in enumerate(results, start=1):
            runs.append(run)
            if progress is not None:
                progress(done, len(tasks))
    else:
        with multiprocessing.get_context("spawn").Pool(workers) as pool:
            for done, run in enumerate(pool.imap(_run, tasks), start=1):
                runs.append(run)
                if progress is not None:
                    progress(done, len(tasks))
    kicks = [
        CalibrationKick(run.contact_speed, run.distance, run.ball)
        for run in runs
        if run.distance is not None
    ]
    return fit_distance_model(kicks, floor_of(params), primitive), runs
