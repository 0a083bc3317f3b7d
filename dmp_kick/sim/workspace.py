"""``dmp-kick workspace``: the workspace map (core/workspace_map.py) measured in the MuJoCo world.

Every cell of the grid (ball place × ball direction, right-kick frame; the left foot is its
mirror image, as the robot is) is planned with the default options at the slowest calibrated
contact speed, struck along the aim the calibration's direction law gives; a refusal is the
cell's code. Every planned cell on a grid twice as coarse is then simulated at
:data:`SIMULATED_SPEED` (the joint trajectory with the balance feedback, as ``execute_plan``
runs it, the ball rolling for a second after the kick): a kick that falls, misses its contact
point (the success rule's foot–ball error) or sends the ball more than 5° off its direction is
the cell's code, else it is served; the other planned cells take the outcome of their nearest
simulated neighbours (the worst, if several are as near).

The simulated kick is held to standing, meeting the ball and its direction; its CoP margin is
the evaluation's business (docs/EVALUATION.md reports it for every kick of the direction
section).
"""

from __future__ import annotations

import math
import multiprocessing
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from dmp_kick.core.distance import CalibrationError, DistanceModel, strike_signature
from dmp_kick.core.kick_geometry import BallRefused, Workspace
from dmp_kick.core.pelvis import PelvisPlanRefused
from dmp_kick.core.plan import KickPlan, KickPlanner, KickUnreachable, PlanOptions
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.workspace_map import SERVED, WorkspaceMap
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.kick_run import MAX_FOOT_BALL_ERROR, execute_plan, kick_outcome
from dmp_kick.sim.world import NaoWorld

#: The grid (m, rad; right-kick frame): from the resting toe's clearance (x 0.15) to beyond the
#: knee's reach, from far outward to in front of the support foot.
MAP_XS = tuple(round(0.15 + 0.01 * i, 3) for i in range(10))
MAP_YS = tuple(round(-0.12 + 0.01 * i, 3) for i in range(19))
MAP_DIRECTIONS = tuple(math.radians(d) for d in (-45, -30, -20, -10, 0, 10, 20, 30, 45))
#: Contact speed (m/s) of the simulated kicks: about 1.5 m straight ahead.
SIMULATED_SPEED = 0.8
#: Largest |measured − requested| ball direction of a served kick (rad): issue 13's target.
MAX_DIRECTION_ERROR = math.radians(5.0)
#: Every how many grid cells (in x and in y) a planned cell is simulated.
SIMULATED_EVERY = 2
#: The planner is asked about the legs only; the map is the workspace.
_UNBOUNDED = Workspace(-1.0, 1.0, -1.0, 1.0)


@dataclass(frozen=True)
class CellRun:
    """One simulated cell: its indices, what the kick did, and the code it earned."""

    direction_index: int
    x_index: int
    y_index: int
    code: str
    fell: bool
    foot_ball_error: float  # m
    direction_error: float  # rad, measured − requested
    ball_travel: float  # m
    min_cop_margin: float  # m
    cop_share_inside: float


def _planner(primitive: KickPrimitive, calibration: DistanceModel) -> KickPlanner:
    options = PlanOptions(kick_foot="right", workspace=_UNBOUNDED, max_direction=math.pi / 2)
    return KickPlanner(primitive, options, calibration=calibration)


def _plan_cell(
    planner: KickPlanner, place: tuple[float, float], direction: float, speed: float
) -> KickPlan | str:
    """The cell's plan, or the code of its refusal."""
    assert planner.calibration is not None
    try:
        aim = planner.calibration.aim_for(direction, speed)
    except CalibrationError:
        return "d"
    try:
        return planner.plan(np.array([*place, BALL_RADIUS]), contact_speed=speed, aim=aim)
    except KickUnreachable as error:
        if isinstance(error.__cause__, PelvisPlanRefused):
            return "p"
        if "support foot" in str(error):
            return "s"
        return "v" if "rad/s limit" in str(error) else "l"
    except BallRefused as error:
        return "s" if "support foot" in str(error) else "l"


def _plan_row(task: tuple[dict, dict, int, int]) -> list[str]:
    """Codes of one x row at one direction (a worker's unit)."""
    primitive_data, calibration_data, direction_index, x_index = task
    planner = _planner(
        KickPrimitive.from_dict(primitive_data), DistanceModel.from_dict(calibration_data)
    )
    slowest = planner.calibration.min_speed
    row = []
    for y in MAP_YS:
        result = _plan_cell(planner, (MAP_XS[x_index], y), MAP_DIRECTIONS[direction_index], slowest)
        row.append(SERVED if isinstance(result, KickPlan) else result)
    return row


def _simulate_cell(task: tuple[dict, dict, SimParameters, int, int, int]) -> CellRun:
    primitive_data, calibration_data, params, d, i, j = task
    planner = _planner(
        KickPrimitive.from_dict(primitive_data), DistanceModel.from_dict(calibration_data)
    )
    direction = MAP_DIRECTIONS[d]
    plan = _plan_cell(planner, (MAP_XS[i], MAP_YS[j]), direction, SIMULATED_SPEED)
    if not isinstance(plan, KickPlan):  # the faster kick is refused: simulate the slowest
        plan = _plan_cell(planner, (MAP_XS[i], MAP_YS[j]), direction, planner.calibration.min_speed)
    assert isinstance(plan, KickPlan)
    outcome = kick_outcome(execute_plan(NaoWorld(params), plan, roll_time=1.0), plan)
    error = math.remainder(outcome.ball_direction - direction, 2 * math.pi)
    if outcome.fell:
        code = "f"
    elif outcome.foot_ball_error > MAX_FOOT_BALL_ERROR:
        code = "m"
    elif abs(error) > MAX_DIRECTION_ERROR:
        code = "a"
    else:
        code = SERVED
    return CellRun(
        d,
        i,
        j,
        code,
        outcome.fell,
        outcome.foot_ball_error,
        error,
        outcome.ball_travel,
        outcome.min_cop_margin,
        outcome.cop_share_inside,
    )


def _run_all(
    function: Callable, tasks: Sequence, workers: int, progress: Callable[[], None] | None
) -> list:
    results = []
    if workers <= 1:
        for result in map(function, tasks):
            results.append(result)
            if progress is not None:
                progress()
        return results
    with multiprocessing.get_context("spawn").Pool(workers) as pool:
        for result in pool.imap(function, tasks):
            results.append(result)
            if progress is not None:
                progress()
    return results


def _inherit(planned: list[list[str]], runs: Sequence[CellRun], d: int) -> list[str]:
    """One direction's rows: every planned cell takes the worst code of its nearest simulated
    cells (a failure outranks a success), refusals stay."""
    simulated = [(run.x_index, run.y_index, run.code) for run in runs if run.direction_index == d]
    rows = []
    for i, row in enumerate(planned):
        codes = []
        for j, code in enumerate(row):
            if code != SERVED or not simulated:
                codes.append(code)
                continue
            distances = [(i - a) ** 2 + (j - b) ** 2 for a, b, _ in simulated]
            nearest = min(distances)
            near = [c for (_, _, c), s in zip(simulated, distances, strict=True) if s == nearest]
            failures = [c for c in near if c != SERVED]
            codes.append(failures[0] if failures else SERVED)
        rows.append("".join(codes))
    return rows


def map_workspace(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    params: SimParameters = DEFAULT_SIM_PARAMETERS,
    workers: int = 1,
    progress: Callable[[str, int, int], None] | None = None,
) -> tuple[WorkspaceMap, list[CellRun]]:
    """Plan every cell, simulate the coarse grid's planned cells, and build the map."""
    primitive_data, calibration_data = primitive.to_dict(), calibration.to_dict()
    plan_tasks = [
        (primitive_data, calibration_data, d, i)
        for d in range(len(MAP_DIRECTIONS))
        for i in range(len(MAP_XS))
    ]
    done = [0]

    def tick(stage: str, total: int) -> Callable[[], None] | None:
        if progress is None:
            return None
        done[0] = 0

        def step() -> None:
            done[0] += 1
            progress(stage, done[0], total)

        return step

    rows = _run_all(_plan_row, plan_tasks, workers, tick("plan", len(plan_tasks)))
    planned = [rows[d * len(MAP_XS) : (d + 1) * len(MAP_XS)] for d in range(len(MAP_DIRECTIONS))]
    sim_tasks = [
        (primitive_data, calibration_data, params, d, i, j)
        for d in range(len(MAP_DIRECTIONS))
        for i in range(0, len(MAP_XS), SIMULATED_EVERY)
        for j in range(0, len(MAP_YS), SIMULATED_EVERY)
        if planned[d][i][j] == SERVED
    ]
    runs = _run_all(_simulate_cell, sim_tasks, workers, tick("simulate", len(sim_tasks)))
    codes = tuple(tuple(_inherit(planned[d], runs, d)) for d in range(len(MAP_DIRECTIONS)))
    workspace = WorkspaceMap(
        xs=MAP_XS,
        ys=MAP_YS,
        directions=MAP_DIRECTIONS,
        codes=codes,
        strike=strike_signature(primitive),
        direction_law=calibration.direction_coefficients,
    )
    return workspace, runs
