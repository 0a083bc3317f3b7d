"""``dmp-kick workspace``: the workspace map (core/workspace_map.py) measured in the MuJoCo world.

Every cell of the grid (ball place × ball direction, right-kick frame; the left foot is its
mirror image, as the robot is) is planned with the default options at the slowest calibrated
contact speed, struck along the aim the calibration's direction law gives; a refusal is the
cell's code. Every planned cell is then simulated from its centre and 4 mm from it along x and y
(:data:`MAP_OFFSETS`) at each rest distance of :data:`MAP_DISTANCES` (the joint trajectory
with the balance feedback, as ``execute_plan`` runs it, the ball rolling for a second after
the kick), at the aim and speed the planner asks for that distance: a kick that falls, misses
its contact point, sends the ball more than 5° off its direction, lets the CoP come nearer the
sole's edge than the evaluation's margin in any single-support sample or tilts the sole past
its limit is the cell's code, else it is served. A distance the calibration or the joints
cannot serve from a place is not simulated (the planner refuses that request itself); a cell no
mapped distance plans from is simulated from its centre at the slowest calibrated speed it was
planned at.

Why every cell, two distances and five places: mapped at 0.8 m/s on a grid twice as coarse,
the other cells inheriting their neighbours' outcome, 19 of 435 kicks of the evaluation's
direction section failed, all ±45° kicks from the outward edge: cells that had inherited a
neighbour's success missed their contact point by 14-25 mm, and the 2 m kicks from the
outermost cells left the CoP 2.2 mm from the sole's edge. Simulated from every cell's centre at
1 and 2 m, 11 of 439 failed, from two -45° cells whose centre kick had passed, with balls 1-5 mm
off the centre.
"""

from __future__ import annotations

import math
import multiprocessing
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from dmp_kick.core.distance import CalibrationError, DistanceModel, strike_signature
from dmp_kick.core.kick_geometry import BallRefused, Workspace, foot_overlap
from dmp_kick.core.pelvis import PelvisPlanRefused
from dmp_kick.core.plan import KickPlan, KickPlanner, KickUnreachable, PlanOptions
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.workspace_map import SERVED, WorkspaceMap
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.kick_run import (
    MAX_DIRECTION_ERROR,
    MAX_FOOT_BALL_ERROR,
    MAX_SOLE_TILT,
    MIN_COP_MARGIN,
    KickOutcome,
    execute_plan,
    kick_outcome,
)
from dmp_kick.sim.world import NaoWorld

#: The grid (m, rad; right-kick frame): from the resting toe's clearance (x 0.15) to beyond the
#: knee's reach, from far outward to in front of the support foot.
MAP_XS = tuple(round(0.15 + 0.01 * i, 3) for i in range(10))
MAP_YS = tuple(round(-0.12 + 0.01 * i, 3) for i in range(19))
MAP_DIRECTIONS = tuple(math.radians(d) for d in (-45, -30, -20, -10, 0, 10, 20, 30, 45))
#: Rest distances (m) simulated from every planned cell: the evaluation's direction section
#: asks 1 and 2 m, 2 m is the planner's default distance.
MAP_DISTANCES = (1.0, 2.0)
#: Ball places (m, x and y from the cell's centre) simulated per cell: a ball lies anywhere in
#: its 1 cm cell. From the centres alone, a -45° kick 2 mm nearer the support foot left 8° off
#: its direction, and 2 m kicks from 1-4 mm nearer the robot kept the CoP 2.2 mm inside the
#: sole's edge against 4.4 mm from the centre (the evaluation's direction section).
MAP_OFFSETS = ((0.0, 0.0), (-0.004, 0.0), (0.004, 0.0), (0.0, -0.004), (0.0, 0.004))
#: The planner is asked about the legs only; the map is the workspace.
_UNBOUNDED = Workspace(-1.0, 1.0, -1.0, 1.0)


@dataclass(frozen=True)
class CellRun:
    """One simulated kick of a cell: where and how far, what it did, the code it earned."""

    direction_index: int
    x_index: int
    y_index: int
    offset: tuple[float, float]  # m, x and y of the ball from the cell's centre
    distance: float | None  # m, requested rest distance; None: the slowest calibrated kick
    contact_speed: float  # m/s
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
    planner: KickPlanner, place: tuple[float, float], speed: float, aim: float
) -> KickPlan | str:
    """The cell's plan at ``speed`` along ``aim``, or the code of its refusal."""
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
    assert planner.calibration is not None
    slowest = planner.calibration.min_speed
    try:
        aim = planner.calibration.aim_for(MAP_DIRECTIONS[direction_index], slowest)
    except CalibrationError:
        return ["d"] * len(MAP_YS)
    row = []
    for y in MAP_YS:
        result = _plan_cell(planner, (MAP_XS[x_index], y), slowest, aim)
        row.append(SERVED if isinstance(result, KickPlan) else result)
    return row


def _simulate_cell(task: tuple[dict, dict, SimParameters, int, int, int]) -> list[CellRun]:
    """The simulated kicks of one planned cell (a worker's unit): from each ball place of
    :data:`MAP_OFFSETS`, one per mapped distance the plan serves from there; none planned: the
    slowest calibrated kick from the centre, the one the map planned."""
    primitive_data, calibration_data, params, d, i, j = task
    planner = _planner(
        KickPrimitive.from_dict(primitive_data), DistanceModel.from_dict(calibration_data)
    )
    calibration = planner.calibration
    assert calibration is not None
    direction, centre = MAP_DIRECTIONS[d], (MAP_XS[i], MAP_YS[j])
    plans: list[tuple[tuple[float, float], float | None, KickPlan]] = []
    for offset in MAP_OFFSETS:
        place = (centre[0] + offset[0], centre[1] + offset[1])
        for distance in MAP_DISTANCES:
            try:
                aim, speed = calibration.strike_for(distance, direction, place)
            except CalibrationError:
                continue
            plan = _plan_cell(planner, place, speed, aim)
            if isinstance(plan, KickPlan):
                plans.append((offset, distance, plan))
    if not plans:
        slowest = calibration.min_speed
        plan = _plan_cell(planner, centre, slowest, calibration.aim_for(direction, slowest))
        assert isinstance(plan, KickPlan), "the map planned this cell at the slowest speed"
        plans.append(((0.0, 0.0), None, plan))
    runs = []
    for offset, distance, plan in plans:
        outcome = kick_outcome(execute_plan(NaoWorld(params), plan, roll_time=1.0), plan)
        error = math.remainder(outcome.ball_direction - direction, 2 * math.pi)
        runs.append(
            CellRun(
                *(d, i, j, offset, distance, float(np.linalg.norm(plan.contact_velocity[:2]))),
                kick_code(outcome, error),
                *(outcome.fell, outcome.foot_ball_error, error, outcome.ball_travel),
                *(outcome.min_cop_margin, outcome.cop_share_inside),
            )
        )
    return runs


def mapped_direction(workspace: WorkspaceMap, degrees: float) -> int:
    """The index of the map's direction ``degrees`` (base_footprint, of a right kick; the left
    foot's map is its mirror image)."""
    index = int(np.argmin(np.abs(np.degrees(workspace.directions) - degrees)))
    if not math.isclose(math.degrees(workspace.directions[index]), degrees, abs_tol=1e-9):
        raise ValueError(f"the workspace map has no direction {degrees:+g}°")
    return index


#: Share of a cell's half-size at which :func:`kick_places` tries its corners: the evaluation
#: draws its balls that far from the centre at most.
CELL_REACH = 0.98


def kick_places(
    workspace: WorkspaceMap,
    planner: KickPlanner,
    degrees: float = 0.0,
    distances: Sequence[float | None] = (None,),
) -> np.ndarray:
    """The map's cells served towards ``degrees`` (right-kick frame) from whose centre the kick
    to each of ``distances`` (m; None: the planner's ``default_distance``) is planned too, with
    ``planner`` (a right kick): a map cell serves the mapped distances whose kicks plan from
    there, and a faster kick from a far ball may need more knee speed, or swing its sole into
    the support foot's."""
    places = workspace.served_places(mapped_direction(workspace, degrees))
    return _planned(planner, places, [(0.0, 0.0)], degrees, distances, skip_feet=False)


def whole_cells(
    workspace: WorkspaceMap,
    planner: KickPlanner,
    places: np.ndarray,
    degrees: float = 0.0,
    distances: Sequence[float | None] = (None,),
) -> np.ndarray:
    """Of ``places`` (cell centres, :func:`kick_places` of the same request), those from whose
    four corners (:data:`CELL_REACH` of the way) the kick plans too, for balls anywhere in the
    cell; a corner inside a resting foot is skipped (no ball lies there). Of 450 requests of
    the evaluation's direction section, balls in cells whose centre plans, 18 were refused, the
    kicking knee 0.01-0.3 rad/s too fast, the sole 0-1.5 mm into the support foot's or the
    ankle roll 3-23 mrad past its limit a few mm from the centre."""
    xs, ys = workspace.xs, workspace.ys
    half = 0.5 * CELL_REACH * np.array([xs[1] - xs[0], ys[1] - ys[0]])
    corners = [(sx * half[0], sy * half[1]) for sx in (-1.0, 1.0) for sy in (-1.0, 1.0)]
    return _planned(planner, places, corners, degrees, distances, skip_feet=True)


def _planned(
    planner: KickPlanner,
    places: np.ndarray,
    offsets: Sequence[tuple[float, float]],
    degrees: float,
    distances: Sequence[float | None],
    skip_feet: bool,
) -> np.ndarray:
    """The ``places`` from every ``offset`` of which every distance's kick plans; ``skip_feet``:
    an offset ball in a resting foot is not asked."""
    direction = math.radians(degrees)
    kept = []
    for x, y in places:
        try:
            for distance in distances:
                reach = planner.options.default_distance if distance is None else distance
                aim = (reach * math.cos(direction), reach * math.sin(direction))
                for dx, dy in offsets:
                    ball = np.array([x + dx, y + dy, BALL_RADIUS])
                    if skip_feet and foot_overlap(ball[:2], "right") is not None:
                        continue
                    planner.plan(ball, (ball[0] + aim[0], ball[1] + aim[1]))
        except ValueError:
            continue
        kept.append((x, y))
    return np.array(kept).reshape(-1, 2)


def kick_code(outcome: KickOutcome, direction_error: float) -> str:
    """A simulated kick's code: served, or the first rule it broke."""
    if outcome.fell:
        return "f"
    if outcome.foot_ball_error > MAX_FOOT_BALL_ERROR:
        return "m"
    if abs(direction_error) > MAX_DIRECTION_ERROR:
        return "a"
    # Every single-support sample, not the success rule's 99 %: one sample of ~100 is its
    # slack, and 2 m kicks -45° from 1.4 mm apart in one cell kept one and two samples under it.
    # Not the travel rule: the map rolls the ball for a second, a slow kick's ball is still going.
    balanced = outcome.min_cop_margin >= MIN_COP_MARGIN and outcome.max_sole_tilt < MAX_SOLE_TILT
    return SERVED if balanced else "b"


def cell_code(runs: Sequence[CellRun]) -> str:
    """A planned cell's code from its simulated kicks: the first failure, else served."""
    failures = [run.code for run in runs if run.code != SERVED]
    return failures[0] if failures else SERVED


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


def map_workspace(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    params: SimParameters = DEFAULT_SIM_PARAMETERS,
    workers: int = 1,
    progress: Callable[[str, int, int], None] | None = None,
) -> tuple[WorkspaceMap, list[CellRun]]:
    """Plan every cell, simulate every planned one (places × distances), build the map."""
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
    cells = [
        (d, i, j)
        for d in range(len(MAP_DIRECTIONS))
        for i in range(len(MAP_XS))
        for j in range(len(MAP_YS))
        if planned[d][i][j] == SERVED
    ]
    sim_tasks = [(primitive_data, calibration_data, params, d, i, j) for d, i, j in cells]
    results = _run_all(_simulate_cell, sim_tasks, workers, tick("simulate", len(sim_tasks)))
    codes_of = {cell: cell_code(runs) for cell, runs in zip(cells, results, strict=True)}
    codes = tuple(
        tuple(
            "".join(codes_of.get((d, i, j), code) for j, code in enumerate(planned[d][i]))
            for i in range(len(MAP_XS))
        )
        for d in range(len(MAP_DIRECTIONS))
    )
    workspace = WorkspaceMap(
        xs=MAP_XS,
        ys=MAP_YS,
        directions=MAP_DIRECTIONS,
        codes=codes,
        strike=strike_signature(primitive),
        direction_law=calibration.direction_coefficients,
    )
    return workspace, [run for runs in results for run in runs]
