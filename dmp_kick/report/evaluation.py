"""``dmp-kick eval``: the paper's figures and a measured evaluation, written from its own runs.

What runs (the generated ``EVALUATION.md`` states the same for the reader):

* Figures 2-4 of the paper for three balls (a)-(c) with method ``qp``, plus the planned ZMP
  against the measured CoP of kick (a), and Fig. 2 once more for the best per-sample reading
  of eq. 8-9 (``paper-*``, :mod:`dmp_kick.core.pelvis_readings`).
* A grid over the documented reachable workspace (:class:`~dmp_kick.core.kick_geometry.
  Workspace`, right box and its mirror for the left foot), every ball planned with every pelvis
  method (:data:`METHODS`, the planner's list) and kicked in MuJoCo (``execute_plan`` +
  ``kick_outcome``). A ball the planner refuses (``ValueError``: ``BallRefused``,
  ``KickUnreachable``, ``InfeasiblePelvisPlan``) is a failure with the planner's reason.
* Robustness of ``qp`` on the same grid: errors in the PLANNER's model only (kicking-leg mass
  ±10 %, COM height ±10 %) and a 20 ms actuator delay in the simulator.
* Robustness against the robot it will meet (:mod:`dmp_kick.report.robustness`, issue 14): a
  few hundred kicks of randomised robots (``EVAL_STUDY``; ``--randomize N``, ``--seed S``),
  the 20 ms delay alone, a moved ball and pushes, on the process pool or a Ray cluster
  (``--ray``); its kicks stream to ``robustness_eval.jsonl``, its failures (whole, for
  ``dmp-kick rerun``) to ``robustness_failures.jsonl``. The full study is
  ``dmp-kick eval --study`` (docs/robustness/ROBUSTNESS.md).
* Both shipped demonstrations (primitives learned from their bags): does the demonstrated pelvis,
  replayed as is (``none``), keep the model ZMP in its bounds, and where it does not, do the
  generated plans?

Kicks run in a ``spawn`` process pool (each worker builds its own NaoWorld and KickIK; spawn
rather than fork so no parent thread or GL state is inherited), with a progress bar on stderr
when it is a terminal (:mod:`dmp_kick.progress`). Raw results go to ``evaluation.json`` next to
the markdown.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import multiprocessing
import os
import platform
import subprocess
import sys
import time
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, TextIO

import mujoco
import numpy as np
import pinocchio as pin
from numpy.typing import NDArray
from tqdm import tqdm

from dmp_kick.bag.demonstration import read_demonstration_bag
from dmp_kick.core.cart_table import ComFitReport, ComModel, fit_com_model
from dmp_kick.core.com_calibration import calibrated_com_model, sample_postures
from dmp_kick.core.distance import DistanceModel, load_calibration
from dmp_kick.core.ik import KickIK, turn_into_support_frame
from dmp_kick.core.kick_geometry import Workspace, choose_kick_side, foot_overlap
from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS
from dmp_kick.core.pelvis_readings import READINGS
from dmp_kick.core.plan import KickPlan, KickPlanner, PlanOptions, plan_kick
from dmp_kick.core.primitive import KickPrimitive, learn_primitive
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.kick_data import load_kick_data
from dmp_kick.model import center_of_mass, load_pinocchio_model
from dmp_kick.model.nao_table import BALL_RADIUS, leg_joints
from dmp_kick.model.servo import SimParameters
from dmp_kick.progress import progress_bar
from dmp_kick.report import figures, snapshots
from dmp_kick.report.robustness import EVAL_STUDY, listed_failures, run_study, summarize
from dmp_kick.report.robustness import render_markdown as render_markdown_robustness
from dmp_kick.resources import (
    SOURCE_ROOT,
    default_calibration_file,
    default_primitive_file,
    demonstration_bag,
)
from dmp_kick.sim import kick_run
from dmp_kick.sim.kick_run import MAX_DIRECTION_ERROR, execute_plan, kick_outcome
from dmp_kick.sim.workspace import kick_places, whole_cells
from dmp_kick.sim.world import NaoWorld

Array = NDArray[np.float64]

#: The methods evaluated by default: every pelvis method of the planner, in its order.
METHODS: tuple[str, ...] = PELVIS_METHODS
DEMONSTRATION_STYLES = ("instep", "quick")
#: The paper's three kicks (a)-(c): the default ball, a far-outside right ball, a left ball.
FIGURE_BALLS: tuple[tuple[float, float], ...] = ((0.170, -0.050), (0.185, -0.030), (0.165, 0.060))
FIGURE_LABELS = ("a", "b", "c")
#: Balls per foot drawn over the measured workspace (data/workspace): the grid of the method,
#: robustness and power sections over the places a straight default kick is served from, the
#: direction section's over the places served in any direction.
REGION_BALLS_PER_FOOT = 25
#: Seeds of those draws (the report prints them).
GRID_SEED = 20261217
DIRECTION_SEED = 20261218
#: The direction section: ball directions (degrees, base_footprint) × rest distances (m) ×
#: methods.
DIRECTION_DEGREES = (-45, -20, 0, 20, 45)
DIRECTION_DISTANCES = (1.0, 2.0)
DIRECTION_METHODS = ("qp", "none")
#: Model ZMP farther than this outside its bounds counts as outside (m); the QP meets the bounds
#: to ~1e-14 m, so 1 µm only separates real excursions from rounding.
ZMP_OUTSIDE_TOLERANCE = 1e-6
DEFAULT_WORKERS = 2
#: Sim seconds allowed for the ball to stop after the kick: a 5 m kick rolls about 6 s.
ROLL_TIME = 12.0
#: The power section's requested distances besides the grid's default one (m); the largest
#: each ball supports is added per ball.
POWER_DISTANCES = (0.5, 1.0)
#: A kick's distance counts as met within this share of the requested one, or this many m.
DISTANCE_TOLERANCE = (0.15, 0.15)


@dataclass(frozen=True)
class Condition:
    """One evaluation setting: planner-model errors and simulator parameters."""

    name: str
    description: str
    com_height_scale: float = 1.0  # planner's ComModel.l × this
    leg_mass_scale: float = 1.0  # planner's kicking-leg link masses × this (model refitted)
    actuator_delay: float = 0.0  # s, simulator servo latency

    @property
    def sim_parameters(self) -> SimParameters:
        return SimParameters(actuator_delay=self.actuator_delay)


NOMINAL = Condition("nominal", "planner model as calibrated, simulator as built")
ROBUSTNESS: tuple[Condition, ...] = (
    Condition(
        "leg mass -10%",
        "planner's kicking-leg link masses × 0.9 (eq. 4 refitted, COM correction)",
        leg_mass_scale=0.9,
    ),
    Condition(
        "leg mass +10%",
        "planner's kicking-leg link masses × 1.1 (eq. 4 refitted, COM correction)",
        leg_mass_scale=1.1,
    ),
    Condition("COM height -10%", "planner's pendulum length l × 0.9", com_height_scale=0.9),
    Condition("COM height +10%", "planner's pendulum length l × 1.1", com_height_scale=1.1),
    Condition(
        "delay 20 ms", "simulator servo delay 20 ms (MuJoCo actuator delay)", actuator_delay=0.02
    ),
)


def workspace_grid(workspace: Workspace, per_axis: int) -> list[tuple[float, float]]:
    """``per_axis`` × ``per_axis`` balls over the right-kick box, then their left mirrors."""
    xs = np.linspace(workspace.x_min, workspace.x_max, per_axis)
    ys = np.linspace(workspace.y_min, workspace.y_max, per_axis)
    right = [(float(x), float(y)) for x in xs for y in ys]
    return right + [(x, -y) for x, y in right]


def region_balls(
    places: Array, cell: tuple[float, float], per_foot: int, seed: int
) -> list[tuple[float, float]]:
    """``per_foot`` balls per foot spread over ``places`` (cell centres, m, right-kick frame,
    :func:`foot_balls`); the left foot's are drawn apart and mirrored. Right-foot balls
    first."""
    if len(places) == 0:
        raise ValueError("the workspace map serves no ball: nothing to evaluate")
    rng = np.random.default_rng(seed)
    return [*foot_balls(places, cell, per_foot, rng), *foot_balls(places, cell, per_foot, rng, -1)]


def foot_balls(
    places: Array,
    cell: tuple[float, float],
    per_foot: int,
    rng: np.random.Generator,
    mirror: float = 1.0,
) -> list[tuple[float, float]]:
    """``per_foot`` balls of one foot over ``places`` (cell centres, m, right-kick frame; none
    if there are none): farthest-point picks, so they span the region, each moved by a uniform
    random offset within its ``cell`` (dx, dy), so they are unseen by the map; ``mirror`` -1:
    a left foot's, y mirrored. An offset that puts the ball into a resting foot (a cell at the
    toe: kick_geometry.foot_overlap) moves it ahead, 0.5 mm at a time, until it lies clear: no
    ball can lie there."""
    if len(places) == 0:
        return []
    chosen = [int(rng.integers(len(places)))]
    nearest = np.linalg.norm(places - places[chosen[0]], axis=1)
    while len(chosen) < per_foot:
        index = int(np.argmax(nearest + rng.uniform(0.0, 1e-9, len(places))))
        chosen.append(index)
        nearest = np.minimum(nearest, np.linalg.norm(places - places[index], axis=1))
    offsets = rng.uniform(-0.49, 0.49, (per_foot, 2)) * np.array(cell)
    balls = []
    for (x, y), (dx, dy) in zip(places[chosen], offsets, strict=True):
        ball_x, ball_y = round(float(x + dx), 4), round(float(y + dy), 4)
        while foot_overlap(np.array([ball_x, ball_y]), "right") is not None:
            ball_x = round(ball_x + 0.0005, 4)
        balls.append((ball_x, round(mirror * ball_y, 4)))
    return balls


class LegMassErrorIK(KickIK):
    """A right-kick :class:`KickIK` that believes the kicking leg's links weigh ``scale`` times
    their true mass: its whole-body COM (``com_in_support_frame``, which ``plan_kick``'s COM
    correction uses) comes from a pinocchio model with those masses scaled. Joint solutions are
    the true ones (kinematics do not depend on mass)."""

    def __init__(self, scale: float) -> None:
        super().__init__("right")
        self.leg_mass_scale = scale
        self._believed = load_pinocchio_model()
        for name in leg_joints("right"):
            joint = self._believed.getJointId(name)
            inertia = self._believed.inertias[joint]
            self._believed.inertias[joint] = pin.Inertia(
                inertia.mass * scale, inertia.lever.copy(), inertia.inertia * scale
            )
        self._believed_data = self._believed.createData()

    def com_in_support_frame(self, joint_positions: Array, pelvis: Array) -> Array:
        com = np.array(
            [
                center_of_mass(self._believed, self._believed_data, self.to_configuration(row))
                for row in joint_positions
            ]
        )
        # As KickIK's: the torso erect, HIP_OFFSET_Z above the pelvis point, turned by its yaw.
        return turn_into_support_frame(com, self.torso_yaws(joint_positions), pelvis)


def planner_ik(leg_mass_scale: float) -> KickIK:
    return KickIK("right") if leg_mass_scale == 1.0 else LegMassErrorIK(leg_mass_scale)


def leg_mass_model(scale: float) -> ComModel:
    """The eq. 4 model fitted as :func:`calibrated_com_model` does, on the same postures, but
    with the COMs of :class:`LegMassErrorIK` (kicking-leg link masses × ``scale``).

    A uniform scaling of ALL masses would change no COM and so no coefficient (the robot's mass
    cancels from eq. 3-5); the planner-relevant mass error is one of the distribution, here the
    swinging leg's share (its links from the hip to the foot). A left kick is planned mirrored
    as a right one, so this is its kicking leg too.
    """
    pelvis, foot, rotation, _ = sample_postures()
    ik = LegMassErrorIK(scale)
    positions = ik.solve(pelvis, foot, rotation, verify=False).positions
    return fit_com_model(pelvis, foot, ik.com_in_support_frame(positions, pelvis))[0]


def planner_model(condition: Condition, nominal: ComModel) -> ComModel:
    model = nominal if condition.leg_mass_scale == 1.0 else leg_mass_model(condition.leg_mass_scale)
    if condition.com_height_scale != 1.0:
        model = dataclasses.replace(model, l=model.l * condition.com_height_scale)
    return model


@dataclass(frozen=True)
class KickTask:
    ball: tuple[float, float]
    method: str
    condition: Condition
    com_model: ComModel
    #: Rest distance asked for (m); None: the planner's default distance.
    distance: float | None = None
    #: Direction asked for (rad, base_footprint).
    direction: float = 0.0
    #: The kicking foot: ``auto`` (the ball's side), or the foot whose region the ball was
    #: drawn from (a ball in front of the support foot is the other foot's by ``auto``).
    kick_foot: str = "auto"


def _plain(value: Any) -> Any:
    """JSON-safe Python value: numpy scalars unwrapped, non-finite floats as None."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _short_reason(error: Exception) -> str:
    """The planner's message without the repeated ball, first clause only, with its class."""
    text = str(error)
    if text.startswith("kick to ball") and "]: " in text:
        text = text.split("]: ", 1)[1]
    return f"{type(error).__name__}: {text.split(';')[0]}"


def largest_distance(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    workspace: WorkspaceMap | None,
    ball: tuple[float, float],
    model: ComModel,
    ik: KickIK,
    steps: int = 7,
) -> float | None:
    """The longest straight kick (m) the qp plan serves from ``ball``, asked as a target
    straight ahead as every power kick is: the calibration's longest in that direction, or the
    longest the joints allow (bisection on the distance, ``steps`` plans); None if not even the
    shortest calibrated kick is planned."""
    # Without the joint-speed slack: the longest kick struck at the speed its distance asks,
    # not one the planner would slow (and roll up to the slack short).
    planner = KickPlanner(
        primitive,
        PlanOptions(joint_speed_slack=0.0),
        calibration=calibration,
        workspace_map=workspace,
        com_model=model,
        ik=ik,
        warm_up=False,
    )
    position = np.array([*ball, BALL_RADIUS])

    def plans(distance: float) -> bool:
        try:
            planner.plan(position, target=(ball[0] + distance, ball[1]))
        except ValueError:
            return False
        return True

    place = planner.request(position).place
    # Straight ahead is direction 0 in the right-kick frame of either foot.
    low = calibration.min_distance(place, calibration.aim_for(0.0, calibration.min_speed))
    high = calibration.max_distance(place, calibration.aim_for(0.0, calibration.max_speed))
    if not plans(low):
        return None
    if plans(high):
        return high
    for _ in range(steps):
        middle = 0.5 * (low + high)
        if plans(middle):
            low = middle
        else:
            high = middle
    return low


def distance_met(requested: float, error: float) -> bool:
    """Within ``DISTANCE_TOLERANCE`` of the requested distance: the share or the metres, the
    larger."""
    share, metres = DISTANCE_TOLERANCE
    return abs(error) <= max(share * requested, metres)


def pelvis_deviation(plan: KickPlan) -> tuple[float, float]:
    """RMS and max (m) of |pelvis − demonstrated pelvis pattern| in x, y over the kick."""
    distance = np.linalg.norm(plan.pelvis[:, :2] - plan.pelvis_pattern[:, :2], axis=1)
    return float(np.sqrt(np.mean(distance**2))), float(np.max(distance))


def evaluate_kick(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    task: KickTask,
    world: NaoWorld,
    ik: KickIK,
    workspace: WorkspaceMap | None = None,
) -> dict[str, Any]:
    """Plan and kick one ball; the JSON row (see ``EVALUATION.md`` for the fields)."""
    ball = np.array([task.ball[0], task.ball[1], BALL_RADIUS])
    row: dict[str, Any] = {
        "condition": task.condition.name,
        "method": task.method,
        "kick_side": choose_kick_side(task.ball[1], task.kick_foot),
        "ball_x": task.ball[0],
        "ball_y": task.ball[1],
        "planned": False,
        "reason": "",
        "planning_time": None,
        "zmp_violation": None,
        "pelvis_deviation_rms": None,
        "pelvis_deviation_max": None,
        "outcome": None,
        "success": False,
    }
    options = PlanOptions(method=task.method, kick_foot=task.kick_foot)
    distance = options.default_distance if task.distance is None else task.distance
    target = ball[:2] + distance * np.array([math.cos(task.direction), math.sin(task.direction)])
    row["requested_distance"] = distance
    row["requested_direction"] = task.direction
    started = time.perf_counter()
    try:
        plan = plan_kick(
            primitive,
            ball,
            options,
            task.com_model,
            ik,
            target=target,
            calibration=calibration,
            workspace_map=workspace,
        )
    except ValueError as error:
        row["reason"] = _short_reason(error)
        row["planning_time"] = time.perf_counter() - started
        return row
    rms, worst = pelvis_deviation(plan)
    outcome = kick_outcome(execute_plan(world, plan, roll_time=ROLL_TIME), plan)
    measured = {k: _plain(v) for k, v in dataclasses.asdict(outcome).items()}
    row |= {
        "planned": True,
        "planning_time": plan.planning_time,
        "zmp_violation": plan.zmp_violation,
        "pelvis_deviation_rms": rms,
        "pelvis_deviation_max": worst,
        "contact_speed": plan.contact_speed,
        "distance_error": outcome.ball_travel - distance,
        "kick_side": plan.kick_side,
        "direction_error": math.remainder(outcome.ball_direction - task.direction, math.tau),
        "outcome": measured,
        "success": bool(outcome.success),
    }
    return row


# --- worker pool --------------------------------------------------------------------------

_worker: dict[str, Any] = {}


def _init_worker(
    primitive: dict[str, Any], calibration: dict[str, Any], workspace: dict[str, Any]
) -> None:
    _worker["primitive"] = KickPrimitive.from_dict(primitive)
    _worker["calibration"] = DistanceModel.from_dict(calibration)
    _worker["workspace"] = WorkspaceMap.from_dict(workspace)
    _worker["iks"] = {}
    _worker["worlds"] = {}


def _run_task(indexed: tuple[int, KickTask]) -> tuple[int, dict[str, Any]]:
    """One task in a worker; worlds and IK solvers are built once per setting and reused."""
    index, task = indexed
    condition = task.condition
    worlds: dict[float, NaoWorld] = _worker["worlds"]
    if condition.actuator_delay not in worlds:
        worlds[condition.actuator_delay] = NaoWorld(condition.sim_parameters)
    iks: dict[float, KickIK] = _worker["iks"]
    if condition.leg_mass_scale not in iks:
        iks[condition.leg_mass_scale] = planner_ik(condition.leg_mass_scale)
    world, ik = worlds[condition.actuator_delay], iks[condition.leg_mass_scale]
    return index, evaluate_kick(
        _worker["primitive"], _worker["calibration"], task, world, ik, _worker["workspace"]
    )


def run_tasks(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    workspace: WorkspaceMap,
    tasks: Sequence[KickTask],
    workers: int,
    progress: tqdm,
) -> list[dict[str, Any]]:
    """All tasks' rows, in task order; ``workers`` ≤ 1 runs in this process. ``progress``
    advances by one per task done."""
    results: list[dict[str, Any] | None] = [None] * len(tasks)
    indexed = list(enumerate(tasks))
    setup = (primitive.to_dict(), calibration.to_dict(), workspace.to_dict())
    if workers <= 1:
        _init_worker(*setup)
        rows: Iterable[tuple[int, dict[str, Any]]] = map(_run_task, indexed)
        for index, row in rows:
            results[index] = row
            progress.update(1)
    else:
        context = multiprocessing.get_context("spawn")
        with context.Pool(workers, _init_worker, setup) as pool:
            for index, row in pool.imap_unordered(_run_task, indexed):
                results[index] = row
                progress.update(1)
    return [row for row in results if row is not None]


# --- demonstrations ------------------------------------------------------------------------


def _plan_or_reason(
    primitive: KickPrimitive,
    ball: tuple[float, float],
    method: str,
    model: ComModel,
    ik: KickIK,
    calibration: DistanceModel | None = None,
) -> KickPlan | str:
    """The default kick of ``ball`` (without a calibration, as for the instep and quick
    primitives, at the demonstrated contact speed)."""
    try:
        return plan_kick(
            primitive,
            np.array([ball[0], ball[1], BALL_RADIUS]),
            PlanOptions(method=method),
            model,
            ik,
            calibration=calibration,
        )
    except ValueError as error:
        return _short_reason(error)


def demonstration_check(
    style: str,
    balls: Sequence[tuple[float, float]],
    model: ComModel,
    ik: KickIK,
    methods: Sequence[str] = METHODS,
) -> dict[str, Any]:
    """Model-ZMP check of one demonstration over ``balls`` (planning only, no simulation) with
    ``none`` and ``methods``."""
    primitive = learn_primitive([read_demonstration_bag(demonstration_bag(style))])
    generated = [m for m in methods if m != "none"]
    rows = []
    for ball in balls:
        row: dict[str, Any] = {"ball_x": ball[0], "ball_y": ball[1]}
        for method in ("none", *generated):
            plan = _plan_or_reason(primitive, ball, method, model, ik)
            planned = not isinstance(plan, str)
            row[method] = {
                "planned": planned,
                "reason": "" if planned else plan,
                "zmp_violation": plan.zmp_violation if planned else None,
            }
        rows.append(row)

    def outside(entry: dict[str, Any]) -> bool:
        return entry["planned"] and entry["zmp_violation"] > ZMP_OUTSIDE_TOLERANCE

    def inside(entry: dict[str, Any]) -> bool:
        return entry["planned"] and entry["zmp_violation"] <= ZMP_OUTSIDE_TOLERANCE

    demo_outside = [r for r in rows if outside(r["none"])]
    summary = {
        "balls": len(rows),
        "none_planned": sum(r["none"]["planned"] for r in rows),
        "demo_outside": len(demo_outside),
        "demo_inside": sum(inside(r["none"]) for r in rows),
        "demo_max_violation": max(
            (r["none"]["zmp_violation"] for r in rows if r["none"]["planned"]), default=None
        ),
    }
    for method in generated:
        summary[f"{method}_inside_where_demo_outside"] = sum(
            inside(r[method]) for r in demo_outside
        )
        summary[f"{method}_refused_where_demo_outside"] = sum(
            not r[method]["planned"] for r in demo_outside
        )
    return {"style": style, "summary": summary, "balls": rows}


# --- figures -------------------------------------------------------------------------------


def _figure_outputs(
    primitive: KickPrimitive,
    calibration: DistanceModel,
    model: ComModel,
    kicks: Sequence[dict[str, Any]],
    image_dir: Path,
) -> dict[str, Any]:
    """Fig. 2, 3 (one strip per kick), 4, the ZMP/CoP plot of kick (a) and the workspace map of
    the nominal ``qp`` ``kicks``; measured outcomes and eq. 8 band statistics of (a)-(c). Fig. 2
    once more for the best per-sample reading of eq. 8-9 among ``kicks`` (planned only)."""
    ik = KickIK("right")
    plans = [
        plan_kick(
            primitive,
            np.array([x, y, BALL_RADIUS]),
            PlanOptions(method="qp"),
            model,
            ik,
            calibration=calibration,
        )
        for x, y in FIGURE_BALLS
    ]
    files = {
        "fig2": figures.plot_fig2(plans, primitive, image_dir / "fig2.png", FIGURE_LABELS),
        "fig4": figures.plot_fig4(plans, image_dir / "fig4.png", FIGURE_LABELS),
    }
    qp_rows = [r for r in kicks if r["method"] == "qp"]
    reading = best_reading(kicks)
    files["workspace"] = figures.plot_workspace_map(
        np.array([[r["ball_x"], r["ball_y"]] for r in qp_rows]),
        [r["success"] for r in qp_rows],
        np.array(
            [
                np.nan
                if r["outcome"] is None or r["outcome"]["min_cop_margin"] is None
                else r["outcome"]["min_cop_margin"]
                for r in qp_rows
            ]
        ),
        [not r["planned"] for r in qp_rows],
        image_dir / "workspace_qp.png",
        "qp, nominal",
    )
    kicks = []
    for label, plan in zip(FIGURE_LABELS, plans, strict=True):
        times = snapshots.snapshot_times(plan)
        frames, record, mj_model = snapshots.kick_snapshots(plan, times)
        files[f"fig3_{label}"] = snapshots.render_snapshots(
            frames,
            mj_model,
            image_dir / f"fig3_{label}.png",
            labels=[f"t = {t:.2f} s" for t in times],
        )
        if label == FIGURE_LABELS[0]:
            files["zmp_cop"] = figures.plot_zmp(plan, record, image_dir / "zmp_cop_a.png")
        outcome = kick_outcome(record, plan)
        lower, upper = figures.eq8_pelvis_bounds(plan)
        demo_lower, demo_upper = figures.eq8_pelvis_bounds(plan, plan.pelvis_pattern)
        kicks.append(
            {
                "label": label,
                "ball": plan.ball[:2].tolist(),
                "kick_side": plan.kick_side,
                "snapshot_times": times,
                "outcome": {k: _plain(v) for k, v in dataclasses.asdict(outcome).items()},
                "success": bool(outcome.success),
                "zmp_violation": plan.zmp_violation,
                "demo_zmp_violation": float(
                    np.max(
                        np.maximum(
                            figures.pattern_zmp(plan) - plan.zmp_upper,
                            plan.zmp_lower - figures.pattern_zmp(plan),
                        ),
                        initial=0.0,
                    )
                ),
                "eq8_band_mean": float(np.mean(upper - lower)),
                "eq8_excursion_generated": _excursion(plan.pelvis[:, :2], lower, upper),
                "eq8_excursion_demonstrated": _excursion(
                    plan.pelvis_pattern[:, :2], demo_lower, demo_upper
                ),
            }
        )
    reading_kicks = []
    if reading is not None:
        planned = []
        for label, ball in zip(FIGURE_LABELS, FIGURE_BALLS, strict=True):
            plan = _plan_or_reason(primitive, ball, reading, model, ik, calibration)
            entry: dict[str, Any] = {"label": label, "ball": list(ball), "reason": ""}
            if isinstance(plan, str):
                entry["reason"] = plan
            else:
                planned.append((label, plan))
                lower, upper = figures.eq8_pelvis_bounds(plan)
                entry |= {
                    "eq8_band_mean": float(np.mean(upper - lower)),
                    "eq8_excursion_generated": _excursion(plan.pelvis[:, :2], lower, upper),
                    "zmp_violation": plan.zmp_violation,
                    "pelvis_deviation_max": pelvis_deviation(plan)[1],
                }
            reading_kicks.append(entry)
        if planned:
            files["fig2_reading"] = figures.plot_fig2(
                [plan for _, plan in planned],
                primitive,
                image_dir / "fig2_reading.png",
                [label for label, _ in planned],
            )
    return {
        "files": {k: str(v.relative_to(image_dir.parent)) for k, v in files.items()},
        "kicks": kicks,
        "reading": {"method": reading, "kicks": reading_kicks},
    }


def best_reading(rows: Sequence[dict[str, Any]]) -> str | None:
    """The per-sample reading of eq. 8-9 among ``rows`` (grid kicks) with the most successes,
    then the most planned kicks, then the least median pelvis deviation; None without one."""
    ran = [m for m in READINGS if any(r["method"] == m for r in rows)]

    def score(method: str) -> tuple[int, int, float]:
        mine = [r for r in rows if r["method"] == method]
        deviations = [r["pelvis_deviation_rms"] for r in mine if r["planned"]]
        return (
            sum(r["success"] for r in mine),
            sum(r["planned"] for r in mine),
            -float(np.median(deviations)) if deviations else -math.inf,
        )

    return max(ran, key=score, default=None)


def _excursion(values: Array, lower: Array, upper: Array) -> float:
    """Largest distance (m) of ``values`` outside [lower, upper], 0 when inside."""
    return float(max(np.max(lower - values, initial=0.0), np.max(values - upper, initial=0.0)))


# --- summaries -----------------------------------------------------------------------------


def success_rates(rows: Sequence[dict[str, Any]], key: str) -> dict[str, dict[str, int]]:
    """Per value of ``key`` (method or condition): kicks, successes, refused, fell."""
    rates: dict[str, dict[str, int]] = {}
    for row in rows:
        entry = rates.setdefault(row[key], {"kicks": 0, "success": 0, "refused": 0, "fell": 0})
        entry["kicks"] += 1
        entry["success"] += int(row["success"])
        entry["refused"] += int(not row["planned"])
        entry["fell"] += int(row["planned"] and bool(row["outcome"]["fell"]))
    return rates


def criterion_misses(rows: Iterable[dict[str, Any]]) -> tuple[int, int, int]:
    """Of the kicked rows: how many miss the ball-travel, the sole-tilt and the CoP-share part
    of the success rule (a kick can miss several). For the reader only; the success flags are
    ``KickOutcome.success`` itself."""
    th = _thresholds()
    outcomes = [r["outcome"] for r in rows if r["planned"]]
    return (
        sum(o["ball_travel"] < th["min_ball_travel"] for o in outcomes),
        sum(o["max_sole_tilt"] >= th["max_sole_tilt"] for o in outcomes),
        sum(o["cop_share_inside"] < th["min_cop_share"] for o in outcomes),
    )


def _git_commit() -> str:
    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], cwd=SOURCE_ROOT, capture_output=True, text=True, check=True
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return commit + (" (with uncommitted changes to tracked files)" if dirty else "")


def _cpu_name() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_info() -> dict[str, Any]:
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {
        "cpu": _cpu_name(),
        "logical_cores": os.cpu_count(),
        "usable_cores": usable,
        "platform": platform.platform(),
        "python": platform.python_version(),
        "mujoco": mujoco.__version__,
        # The machine may be shared: the load says how much of it the run really had.
        "load_average_1min": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
    }


@dataclass
class Evaluation:
    """Everything ``run_evaluation`` measured; ``to_json`` is ``evaluation.json``."""

    meta: dict[str, Any]
    com_model: ComModel
    com_fit: ComFitReport
    balls: list[tuple[float, float]]
    kicks: list[dict[str, Any]]
    robustness: list[dict[str, Any]]
    power: list[dict[str, Any]]
    demonstrations: list[dict[str, Any]]
    figures: dict[str, Any]
    directions: list[dict[str, Any]] = field(default_factory=list)
    method_rates: dict[str, dict[str, int]] = field(init=False)
    condition_rates: dict[str, dict[str, int]] = field(init=False)

    def __post_init__(self) -> None:
        self.method_rates = success_rates(self.kicks, "method")
        nominal_qp = [row for row in self.kicks if row["method"] == "qp"]
        self.condition_rates = success_rates(nominal_qp + self.robustness, "condition")

    def to_json(self) -> dict[str, Any]:
        return {
            "meta": self.meta,
            "com_model": dataclasses.asdict(self.com_model),
            "com_fit": dataclasses.asdict(self.com_fit),
            "success_thresholds": _thresholds(),
            "balls": self.balls,
            "method_rates": self.method_rates,
            "condition_rates": self.condition_rates,
            "kicks": self.kicks,
            "robustness": self.robustness,
            "power": self.power,
            "demonstrations": self.demonstrations,
            "figures": self.figures,
            "directions": self.directions,
        }


def _thresholds() -> dict[str, float]:
    return {
        "min_ball_travel": kick_run.MIN_BALL_TRAVEL,
        "max_sole_tilt": float(kick_run.MAX_SOLE_TILT),
        "min_cop_margin": kick_run.MIN_COP_MARGIN,
        "min_cop_share": kick_run.MIN_COP_SHARE,
    }


def run_evaluation(
    out_dir: Path,
    quick: bool = False,
    workers: int = DEFAULT_WORKERS,
    command: str = "dmp-kick eval",
    stream: TextIO = sys.stderr,
    methods: Sequence[str] = METHODS,
    randomize: int | None = None,
    seed: int = 1,
    address: str | None = None,
) -> Evaluation:
    """Run the evaluation and write ``EVALUATION.md``, ``evaluation.json`` and ``img/`` into
    ``out_dir``. ``quick``: the three figure balls instead of the workspace grid (for CI).
    ``methods``: the grid's pelvis methods; ``qp`` always runs (the figures and the robustness
    section are about it). ``randomize``, ``seed``: the robustness section's randomised kicks
    (default ``EVAL_STUDY``'s) and the seed of its samples; ``address``: a Ray cluster to run
    them on (robustness.py), None: the process pool of ``workers``."""
    unknown = sorted(set(methods) - set(METHODS))
    if unknown:
        raise ValueError(f"unknown method(s) {unknown}; choose from {', '.join(METHODS)}")
    grid_methods = [m for m in METHODS if m in methods or m == "qp"]
    started = time.perf_counter()
    machine = machine_info()  # before the run, so the load average is the competing load
    commit = _git_commit()  # before the run writes its own (tracked) outputs
    out_dir = Path(out_dir)
    image_dir = out_dir / "img"
    image_dir.mkdir(parents=True, exist_ok=True)
    primitive = load_primitive(default_primitive_file())
    calibration = load_calibration(default_calibration_file())
    if (stale := calibration.holds_for(primitive)) is not None:
        raise ValueError(
            f"the shipped distance calibration does not hold ({stale}): run "
            "dmp-kick calibrate first"
        )
    workspace = load_kick_data(primitive).required_map()
    nominal_model, fit = calibrated_com_model()
    cell = (workspace.xs[1] - workspace.xs[0], workspace.ys[1] - workspace.ys[0])
    per_foot = 2 if quick else REGION_BALLS_PER_FOOT
    right_kick = KickPlanner(
        primitive,
        PlanOptions(kick_foot="right"),
        calibration=calibration,
        workspace_map=workspace,
        com_model=nominal_model,
    )
    straight_places = whole_cells(workspace, right_kick, kick_places(workspace, right_kick))
    balls = (
        list(FIGURE_BALLS) if quick else region_balls(straight_places, cell, per_foot, GRID_SEED)
    )
    # Per direction d (base_footprint) and distance, the places each foot serves: the right
    # foot's towards d, the left foot's (right-kick frame, its mirror image) towards -d.
    groups = [
        (degrees, distance)
        for degrees in {*DIRECTION_DEGREES, *(-d for d in DIRECTION_DEGREES)}
        for distance in DIRECTION_DISTANCES
    ]
    # Reported beside the whole cells: those whose centre alone plans the kick (a ball elsewhere
    # in them may be refused).
    centre_places = {g: kick_places(workspace, right_kick, g[0], (g[1],)) for g in groups}
    direction_places = {
        g: whole_cells(workspace, right_kick, centre_places[g], g[0], (g[1],)) for g in groups
    }
    direction_balls: dict[tuple[int, float], dict[str, list[tuple[float, float]]]] = {}
    for index, (degrees, distance) in enumerate(
        itertools.product(DIRECTION_DEGREES, DIRECTION_DISTANCES)
    ):
        rng = np.random.default_rng(DIRECTION_SEED + index)
        direction_balls[degrees, distance] = {
            "right": foot_balls(direction_places[degrees, distance], cell, per_foot, rng),
            "left": foot_balls(direction_places[-degrees, distance], cell, per_foot, rng, -1),
        }

    models = {c.name: planner_model(c, nominal_model) for c in (NOMINAL, *ROBUSTNESS)}
    nominal = models[NOMINAL.name]
    largest = {
        b: largest_distance(primitive, calibration, workspace, b, nominal, KickIK("right"))
        for b in balls
    }
    tasks = [KickTask(b, m, NOMINAL, nominal) for b in balls for m in grid_methods]
    tasks += [KickTask(b, "qp", c, models[c.name]) for c in ROBUSTNESS for b in balls]
    power_tasks = [
        KickTask(b, m, NOMINAL, nominal, d)
        for b in balls
        for d in (*POWER_DISTANCES, largest[b])
        if d is not None
        for m in grid_methods
    ]
    direction_tasks = [
        KickTask(b, m, NOMINAL, nominal, distance, math.radians(degrees), foot)
        for (degrees, distance), feet in direction_balls.items()
        for foot, served in feet.items()
        for b in served
        for m in DIRECTION_METHODS
    ]
    everything = [*tasks, *power_tasks, *direction_tasks]
    with progress_bar(len(everything), "kicks", "kick", stream) as bar:
        rows = run_tasks(primitive, calibration, workspace, everything, workers, bar)
    kicks = [r for r in rows[: len(tasks)] if r["condition"] == NOMINAL.name]
    robustness = [r for r in rows[: len(tasks)] if r["condition"] != NOMINAL.name]
    power = rows[len(tasks) : len(tasks) + len(power_tasks)] + kicks
    directions = rows[len(tasks) + len(power_tasks) :]
    for row in power:
        row["largest"] = row["requested_distance"] == largest[(row["ball_x"], row["ball_y"])]

    stream.write("demonstrations and figures ...\n")
    ik = KickIK("right")
    # The instep and quick primitives have no calibration or map: the box they were made for.
    box_balls = list(FIGURE_BALLS) if quick else workspace_grid(Workspace(), 5)
    demonstrations = [
        demonstration_check(style, box_balls, nominal_model, ik, grid_methods)
        for style in DEMONSTRATION_STYLES
    ]
    figure_data = _figure_outputs(primitive, calibration, nominal_model, kicks, image_dir)
    figure_data["files"]["workspace_codes"] = str(
        figures.plot_workspace_codes(workspace, image_dir / "workspace_codes.png").relative_to(
            out_dir
        )
    )

    meta = {
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "commit": commit,
        "machine": machine,
        "command": command,
        "quick": quick,
        "methods": grid_methods,
        "workers": workers,
        "runtime_s": time.perf_counter() - started,
        "conditions": [dataclasses.asdict(c) for c in (NOMINAL, *ROBUSTNESS)],
        "planner_models": {name: dataclasses.asdict(m) for name, m in models.items()},
    }
    meta["calibration"] = calibration.to_dict() | {"kicks": len(calibration.kicks)}
    meta["largest_distances"] = [[*b, d] for b, d in largest.items()]
    meta["workspace"] = {
        "seeds": {"grid": GRID_SEED, "direction": DIRECTION_SEED},
        "served_area_cm2": workspace.to_dict()["served_area_cm2"],
        "served_anywhere_cm2": 1e4 * workspace.served_anywhere_area(),
        "straight_default_places": len(straight_places),
        "direction_balls": {
            f"{d:+d} {distance:g}": feet for (d, distance), feet in direction_balls.items()
        },
        # Per foot: the right foot's places towards d, the left foot's mirror those towards -d.
        "direction_places_cm2": {
            f"{d:+d} {distance:g}": {
                foot: 1e4 * workspace.cell_area * len(direction_places[sign * d, distance])
                for foot, sign in (("right", 1), ("left", -1))
            }
            for d, distance in direction_balls
        },
        "direction_centre_places_cm2": {
            f"{d:+d} {distance:g}": {
                foot: 1e4 * workspace.cell_area * len(centre_places[sign * d, distance])
                for foot, sign in (("right", 1), ("left", -1))
            }
            for d, distance in direction_balls
        },
    }
    evaluation = Evaluation(
        meta,
        nominal_model,
        fit,
        balls,
        kicks,
        robustness,
        power,
        demonstrations,
        figure_data,
        directions,
    )
    (out_dir / "evaluation.json").write_text(
        json.dumps(evaluation.to_json(), indent=1, default=_plain, allow_nan=False) + "\n",
        encoding="utf-8",
    )
    config = dataclasses.replace(
        EVAL_STUDY,
        seed=seed,
        randomized=EVAL_STUDY.randomized if randomize is None else randomize,
    )
    if quick:
        config = QUICK_STUDY
    study = run_study(
        config,
        out_dir / ROBUSTNESS_STREAM,
        workers=workers,
        address=address,
        progress_stream=stream,
    )
    evaluation.meta["robustness"] = study.meta
    evaluation.meta["runtime_s"] = time.perf_counter() - started  # the robustness kicks too
    summary = summarize(study)
    data = evaluation.to_json() | {"robustness_study": {"config": config.to_dict(), **summary}}
    (out_dir / "evaluation.json").write_text(
        json.dumps(data, indent=1, default=_plain, allow_nan=False) + "\n", encoding="utf-8"
    )
    with (out_dir / ROBUSTNESS_FAILURES).open("w", encoding="utf-8") as file:
        for row in listed_failures(study.rows):
            file.write(json.dumps(row, default=_plain, allow_nan=False) + "\n")
    section = render_markdown_robustness(study, summary, "##", ROBUSTNESS_FAILURES)
    (out_dir / "EVALUATION.md").write_text(
        render_markdown(evaluation) + "\n" + "\n".join(section) + "\n", encoding="utf-8"
    )
    return evaluation


#: The robustness section's kick stream and its failures, next to EVALUATION.md.
ROBUSTNESS_STREAM = "robustness_eval.jsonl"
ROBUSTNESS_FAILURES = "robustness_failures.jsonl"
#: ``--quick``: a handful of robustness kicks, enough to show every part of the section.
QUICK_STUDY = dataclasses.replace(
    EVAL_STUDY, randomized=2, delay=1, moved=1, push_trials=1, push_steps=0
)


def study_meta(command: str) -> dict[str, Any]:
    """Date, commit, machine and command of a robustness study, for its report."""
    machine = machine_info()
    return {
        "date": datetime.now(UTC).isoformat(timespec="seconds"),
        "commit": _git_commit(),
        "machine": f"{machine['cpu']}, {machine['usable_cores']} usable of "
        f"{machine['logical_cores']} logical cores, {machine['platform']}, MuJoCo "
        f"{machine['mujoco']}; 1-min load average at the start "
        f"{_number(machine['load_average_1min'], 1.0, 1)}",
        "command": command,
    }


# --- markdown ------------------------------------------------------------------------------

#: Headings of the per-method rates and of the per-kick table; tests find the tables under them.
RATE_TABLE_HEADING = "### Success per method (nominal)"
KICK_TABLE_HEADING = "### Every kick (nominal)"


def _number(value: float | None, scale: float = 1.0, digits: int = 1) -> str:
    if value is None or not math.isfinite(value):
        return "–"
    return f"{value * scale:.{digits}f}"


def _rate(entry: dict[str, int]) -> str:
    if entry["kicks"] == 0:
        return "0/0"
    share = 100.0 * entry["success"] / entry["kicks"]
    return f"{entry['success']}/{entry['kicks']} ({share:.0f} %)"


def _table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return lines


def _kick_cells(row: dict[str, Any]) -> list[str]:
    cells = [row["kick_side"], f"{row['ball_x']:.4f}", f"{row['ball_y']:.4f}", row["method"]]
    outcome = row["outcome"]
    if outcome is None:
        return [*cells, "refused: " + row["reason"], *["–"] * 11, "no"]
    return [
        *cells,
        "kicked",
        "yes" if outcome["fell"] else "no",
        _number(outcome["foot_ball_error"], 1000.0),
        _number(outcome["ball_travel"], 1.0, 2),
        _number(outcome["ball_direction"], 180.0 / math.pi),
        _number(outcome["min_cop_margin"], 1000.0),
        _number(outcome["cop_share_inside"], 100.0, 0),
        _number(outcome["max_sole_tilt"], 180.0 / math.pi),
        f"{_number(row['pelvis_deviation_rms'], 1000.0)} / "
        f"{_number(row['pelvis_deviation_max'], 1000.0)}",
        _number(row["zmp_violation"], 1000.0, 2),
        _number(row["planning_time"], 1000.0, 0),
        str(outcome["single_support_samples"]),
        "yes" if row["success"] else "no",
    ]


def _median(values: Iterable[float | None], scale: float = 1.0, digits: int = 1) -> str:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    return _number(float(np.median(finite)) if finite else None, scale, digits)


def render_markdown(evaluation: Evaluation) -> str:
    meta = evaluation.meta
    machine = meta["machine"]
    model = evaluation.com_model
    fit = evaluation.com_fit
    th = _thresholds()
    files = evaluation.figures["files"]
    lines = [
        "# Evaluation",
        "",
        "Written by `dmp-kick eval` (`make eval`) from its own runs; do not edit by hand.",
        "",
        f"- Date: {meta['date']}",
        f"- Commit: `{meta['commit']}`",
        f"- Machine: {machine['cpu']}, {machine['usable_cores']} usable of "
        f"{machine['logical_cores']} logical cores; {machine['platform']}; Python "
        f"{machine['python']}, MuJoCo {machine['mujoco']}; 1-min load average at the start "
        f"{_number(machine['load_average_1min'], 1.0, 1)} (other jobs shared the machine if "
        f"above the worker count)",
        f"- Command: `{meta['command']}` ({meta['workers']} worker processes)",
        f"- Runtime: {meta['runtime_s']:.0f} s wall clock"
        + (" (quick run: the three figure balls only)" if meta["quick"] else ""),
        "- Raw results: [`evaluation.json`](evaluation.json)",
        "",
        "## Setup",
        "",
        "- Primitive: `data/primitives/kick.yaml` (learned from the `instep` demonstration). "
        "Plans at 100 Hz, `PlanOptions` defaults (ZMP margin 15 mm).",
        f"- Planner COM model (eq. 4, fitted on pinocchio COMs, `calibrated_com_model`): "
        f"k0 = {model.k0:.4f} m, k1 = {model.k1:.4f}, k2 = {model.k2:.4f}, k3 = {model.k3:.4f}, "
        f"k4 = {model.k4:.4f}, k5 = {model.k5:.4f} m, l = {model.l:.4f} m. Fit residual RMS "
        f"x/y in sample {fit.rms_in_sample_x * 1000:.2f}/{fit.rms_in_sample_y * 1000:.2f} mm, "
        f"held-out kick {fit.rms_held_out_x * 1000:.2f}/{fit.rms_held_out_y * 1000:.2f} mm, "
        f"COM height spread {fit.height_std * 1000:.1f} mm ({fit.n_samples} postures).",
        f"- Success (`KickOutcome.success`, dmp_kick/sim/kick_run.py): the robot did not fall "
        f"(torso tilt < 30° within 2 s after the kick), ball travel ≥ "
        f"{th['min_ball_travel']:.2f} m, "
        f"support-sole tilt < {math.degrees(th['max_sole_tilt']):.1f}°, and ≥ "
        f"{th['min_cop_share'] * 100:.0f} % of the single-support samples have the measured CoP "
        f"≥ {th['min_cop_margin'] * 1000:.0f} mm inside the support sole.",
        "- Measured numbers are from the simulated run of the plan (`execute_plan`: the joint "
        "trajectory streamed at 100 Hz with the support-ankle feedback, until the ball stops). "
        "Foot–ball error: closest approach of the kicking sole to the planned contact point. "
        "Ball direction: atan2 of the ball displacement (0° = straight ahead). CoP margin: "
        "signed distance of the support foot's CoP to its sole outline over single-support "
        "samples (negative: on or past the edge). Pelvis deviation: |pelvis − demonstrated "
        "pelvis pattern| in x, y over the kick (planned). Model ZMP excess: how far the plan's "
        "eq. 5 ZMP leaves its eq. 6 bounds (0 = inside).",
        "- Refused: the planner raised (`BallRefused`, `KickUnreachable` for joint limits or "
        "reach, `InfeasiblePelvisPlan`); the kick counts as a failure and the reason is given.",
        "",
        "## Figures 2-4: three kicks (a)-(c), method `qp`",
        "",
        f"![Fig. 2]({files['fig2']})",
        "",
        "Fig. 2. Red: generated, blue: demonstration (foot: the primitive rolled out to the "
        "demonstration's own goal; pelvis: the demonstrated pelvis pattern; both mirrored for the "
        "left kick (c)). Rows 3-4, dotted: the eq. 8 pelvis bounds of the red trajectory, from its "
        "own two previous samples (backward differences). Rows 5-6: the model ZMP (eq. 5) of the "
        "plan (red) and of the demonstrated pelvis with the planned foot (blue, what method `none` "
        "replays) against the eq. 6 bounds (dotted). All in the support frame S.",
        "",
        "The eq. 8 band is narrow: given the pelvis's last two samples the next one has almost no "
        "freedom (|x⁺ − x⁻| / |k1(1 − l/(gΔt²))|). The paper prints the denominator as "
        "k1 − l/(gΔt²), which drops k1 from the pelvis acceleration of eq. 5/7; the figure uses "
        "the eq. 5-consistent form. The red pelvis can leave its eq. 8 band by a fraction of a "
        "millimetre for two reasons: the QP constrains the ZMP with central differences (the "
        "backward-difference ZMP one sample later, but with the foot term one sample earlier), "
        "and the executed pelvis carries plan_kick's COM correction (pelvis moved by a few mm so "
        "that pinocchio's COM equals the eq. 4 COM). The ZMP rows show the constraint that is "
        "actually enforced.",
        "",
    ]
    lines += _table(
        [
            "kick",
            "ball (m)",
            "foot",
            "eq. 8 band mean (mm)",
            "red outside its band, max (mm)",
            "blue outside its band, max (mm)",
            "plan ZMP excess (mm)",
            "demo pelvis ZMP excess (mm)",
            "simulated: success / travel (m) / min CoP margin (mm)",
        ],
        (
            [
                f"({k['label']})",
                f"({k['ball'][0]:.3f}, {k['ball'][1]:.3f})",
                k["kick_side"],
                _number(k["eq8_band_mean"], 1000.0, 2),
                _number(k["eq8_excursion_generated"], 1000.0, 2),
                _number(k["eq8_excursion_demonstrated"], 1000.0, 2),
                _number(k["zmp_violation"], 1000.0, 2),
                _number(k["demo_zmp_violation"], 1000.0, 1),
                f"{'yes' if k['success'] else 'no'} / "
                f"{_number(k['outcome']['ball_travel'], 1.0, 2)} / "
                f"{_number(k['outcome']['min_cop_margin'], 1000.0)}",
            ]
            for k in evaluation.figures["kicks"]
        ),
    )
    lines += [
        "",
        "Fig. 3. Simulation snapshots (MuJoCo, camera `kick_cam`), times from the kick start.",
        "",
    ]
    for k in evaluation.figures["kicks"]:
        lines += [
            f"({k['label']}) ball ({k['ball'][0]:.3f}, {k['ball'][1]:.3f}) m, "
            f"{k['kick_side']} foot:",
            "",
            f"![Fig. 3 ({k['label']})]({files['fig3_' + k['label']]})",
            "",
        ]
    lines += [
        f"![Fig. 4]({files['fig4']})",
        "",
        "Fig. 4. Kicking-foot paths E in `base_footprint` (x forward, y left); filled circles: "
        "the balls at their radius (to scale); solid black: support sole; grey dashed: kicking "
        "sole at rest; dotted: kicking sole at the planned contact.",
        "",
        f"![ZMP and CoP]({files['zmp_cop']})",
        "",
        "Planned model ZMP (red) with its eq. 6 bounds (dotted) against the measured support-foot "
        "CoP (green) of kick (a), in `base_footprint`.",
        "",
    ]
    lines += _reading_figure(evaluation)
    methods = meta["methods"]
    lines += [
        f"## Workspace grid: {len(evaluation.balls)} balls × {len(methods)} methods",
        "",
        f"Balls: {REGION_BALLS_PER_FOOT} per foot drawn over the measured workspace "
        "(`data/workspace/kick_workspace.yaml`, `dmp-kick workspace`: the section below) where "
        "the default kick (straight ahead, 2 m) is served and planned from the cell's centre "
        "and its corners (a ball lies anywhere in it), "
        f"{meta['workspace']['straight_default_places']} cells of 1 cm² per foot: farthest-point "
        "picks among those cells, so the balls span the region, each moved by a uniform random "
        f"offset within its cell (seed {meta['workspace']['seeds']['grid']}); the left foot's "
        "drawn apart and mirrored. All `base_footprint`."
        if not meta["quick"]
        else "Quick run: only the three figure balls.",
        "",
        RATE_TABLE_HEADING,
        "",
    ]
    lines += _table(
        [
            "method",
            "success",
            "refused by the planner",
            "model ZMP excess, max (mm)",
            "pelvis deviation, median RMS / max (mm)",
            "fell",
            "kicked but missed: travel / sole tilt / CoP share",
            "median planning time (ms)",
        ],
        (
            [
                method,
                _rate(evaluation.method_rates[method]),
                str(evaluation.method_rates[method]["refused"]),
                *_plan_quality(r for r in evaluation.kicks if r["method"] == method),
                str(evaluation.method_rates[method]["fell"]),
                " / ".join(
                    str(n)
                    for n in criterion_misses(r for r in evaluation.kicks if r["method"] == method)
                ),
                _median(
                    (
                        r["planning_time"]
                        for r in evaluation.kicks
                        if r["method"] == method and r["planned"]
                    ),
                    1000.0,
                    0,
                ),
            ]
            for method in methods
        ),
    )
    lines += [
        "",
        f"![Workspace map, qp]({files['workspace']})",
        "",
        "Method `qp`, nominal: success (left) and the minimum measured single-support CoP "
        "margin (right) per ball; × marks balls the planner refused.",
    ]
    lines += [
        "",
        KICK_TABLE_HEADING,
        "",
        "Units: mm unless stated; direction and tilt in degrees; pelvis deviation RMS / max; "
        "SS samples: single-support samples the CoP numbers are over.",
        "",
    ]
    lines += _table(
        [
            "foot",
            "ball x (m)",
            "ball y (m)",
            "method",
            "result",
            "fell",
            "foot–ball error",
            "ball travel (m)",
            "direction (°)",
            "min CoP margin",
            "CoP ≥ 5 mm inside (%)",
            "max sole tilt (°)",
            "pelvis deviation",
            "model ZMP excess",
            "planning (ms)",
            "SS samples",
            "success",
        ],
        (_kick_cells(r) for r in evaluation.kicks),
    )
    lines += _power_section(evaluation)
    lines += _direction_section(evaluation)
    lines += [
        "",
        "## Robustness (method `qp`, same balls)",
        "",
        "Model errors are in the PLANNER only; the simulated robot is unchanged. Mass: a uniform "
        "±10 % error of all masses cancels from eq. 3-5 (the COM is a mass-weighted mean), so the "
        "error tested is one of the mass distribution: the kicking leg's link masses (hip to foot) "
        "scaled by 0.9 / 1.1 in the planner's pinocchio model, which both the eq. 4 refit (same "
        "calibration postures) and plan_kick's COM correction use (`LegMassErrorIK`); with the "
        "true masses in the correction, it would cancel the coefficient error. COM height: the "
        "pendulum length l scaled by 0.9 / 1.1. Delay: the simulator's "
        "servos act 20 ms late (MuJoCo actuator delay), the plan is unchanged.",
        "",
    ]
    conditions = (NOMINAL, *ROBUSTNESS)
    planner_models = meta["planner_models"]
    lines += _table(
        [
            "condition",
            "what changes",
            "planner k2 / k4 / l",
            "success",
            "refused",
            "fell",
            "median min CoP margin (mm)",
            "median ball travel (m)",
        ],
        (
            [
                c.name,
                c.description,
                f"{planner_models[c.name]['k2']:.4f} / {planner_models[c.name]['k4']:.4f} / "
                f"{planner_models[c.name]['l']:.4f}",
                _rate(evaluation.condition_rates[c.name]),
                str(evaluation.condition_rates[c.name]["refused"]),
                str(evaluation.condition_rates[c.name]["fell"]),
                _median(
                    (
                        r["outcome"]["min_cop_margin"]
                        for r in _condition_rows(evaluation, c)
                        if r["planned"]
                    ),
                    1000.0,
                ),
                _median(
                    (
                        r["outcome"]["ball_travel"]
                        for r in _condition_rows(evaluation, c)
                        if r["planned"]
                    ),
                    1.0,
                    2,
                ),
            ]
            for c in conditions
        ),
    )
    lines += [
        "",
        "## Demonstrations: does the demonstrated pelvis keep the model ZMP in its bounds?",
        "",
        "For each shipped demonstration a primitive is learned from its bag "
        "(`read_demonstration_bag` + `learn_primitive`) and every ball of the grid is planned "
        "(no simulation) with `none` (the demonstrated pelvis replayed as is) and every other "
        "method. "
        f"Outside means the model ZMP leaves the eq. 6 bounds by more than "
        f"{ZMP_OUTSIDE_TOLERANCE * 1e6:.0f} µm. The paper's claim (demonstration outside, "
        "generated inside) is checked on the balls where the demonstration is outside.",
        "",
    ]
    lines += _table(
        [
            "demonstration",
            "balls",
            "`none` planned",
            "demo outside / inside",
            "demo max excess (mm)",
            *(f"of those outside: `{m}` inside / refused" for m in methods if m != "none"),
        ],
        (
            [
                d["style"],
                str(s["balls"]),
                str(s["none_planned"]),
                f"{s['demo_outside']} / {s['demo_inside']}",
                _number(s["demo_max_violation"], 1000.0),
                *(
                    f"{s[f'{m}_inside_where_demo_outside']} / "
                    f"{s[f'{m}_refused_where_demo_outside']}"
                    for m in methods
                    if m != "none"
                ),
            ]
            for d in evaluation.demonstrations
            for s in (d["summary"],)
        ),
    )
    paper_reasons = sorted(
        {
            r["paper"]["reason"].split(":")[0]
            for d in evaluation.demonstrations
            for r in d["balls"]
            if "paper" in r and not r["paper"]["planned"]
        }
    )
    if paper_reasons:
        lines += [
            "",
            f"`paper` refusals raise {', '.join(paper_reasons)}: the eq. 9 recursion runs the "
            "inverted pendulum forward, in its unstable direction, so the pelvis diverges within "
            "the kick and the legs cannot follow (dmp_kick/core/pelvis.py explains the growth). "
            "The `paper-*` methods are per-sample readings of the same equations that stay "
            "bounded (dmp_kick/core/pelvis_readings.py: their equations, why they are stable, "
            "and the readings tried and dropped, with their measurements).",
        ]
    return "\n".join(lines) + "\n"


POWER_HEADING = "## Power: the distance asked for"


#: The power and direction tables' servo columns (``_servo_cells``).
SERVO_HEADER = (
    "median share of the kick a servo is at its torque limit (%)",
    "that servo, in most kicks",
)


def _servo_cells(kicked: list[dict[str, Any]]) -> list[str]:
    """The median share of the kick a servo is saturated, and the servo saturated longest in
    most of ``kicked``."""
    return [
        _median([r["outcome"]["servo_saturation"] for r in kicked], 100.0, 0),
        _most_common(r["outcome"]["saturated_servo"] for r in kicked),
    ]


def _most_common(values: Iterable[str]) -> str:
    """The most frequent non-empty value, "-" if none."""
    counts = Counter(v for v in values if v)
    return counts.most_common(1)[0][0] if counts else "-"


def _power_section(evaluation: Evaluation) -> list[str]:
    """Issue 12's section: every grid ball × requested distance × method, simulated."""
    rows = evaluation.power
    calibration = evaluation.meta["calibration"]
    largest = [d for *_, d in evaluation.meta["largest_distances"] if d is not None]
    methods = [m for m in METHODS if any(r["method"] == m for r in rows)]
    distances = sorted({r["requested_distance"] for r in rows if not r.get("largest")})
    share, metres = DISTANCE_TOLERANCE

    def met(row: dict[str, Any]) -> bool:
        return row["outcome"] is not None and distance_met(
            row["requested_distance"], row["distance_error"]
        )

    def summary(group: list[dict[str, Any]]) -> list[str]:
        kicked = [r for r in group if r["outcome"] is not None]
        errors = [abs(r["distance_error"]) for r in kicked]
        relative = [abs(r["distance_error"]) / r["requested_distance"] for r in kicked]
        return [
            str(len(group)),
            _rate({"success": sum(r["success"] for r in group), "kicks": len(group)}),
            str(len(group) - len(kicked)),
            str(sum(r["outcome"]["fell"] for r in kicked)),
            _rate({"success": sum(met(r) for r in group), "kicks": len(group)}),
            _median(errors, 1.0, 2),
            _number(max(relative, default=None), 100.0, 0),
            _median([r["contact_speed"] for r in kicked], 1.0, 2),
            _median([r["outcome"]["min_cop_margin"] for r in kicked], 1000.0),
            *_servo_cells(kicked),
        ]

    header = [
        "kicks",
        "success",
        "refused",
        "fell",
        f"distance within ±{100 * share:.0f} % (or ±{metres:.2f} m)",
        "median |error| (m)",
        "max |error| (% of asked)",
        "median contact speed (m/s)",
        "median min CoP margin (mm)",
        *SERVO_HEADER,
    ]
    lines = [
        "",
        POWER_HEADING,
        "",
        f"Every grid ball kicked straight ahead to rest {', '.join(f'{d:g}' for d in distances)} m "
        "away and as far as it supports (the largest distance: the calibration's longest, or the "
        "fastest contact the joints allow from that ball, found by bisection of the planned "
        "contact speed), each with every pelvis method, planned with the shipped distance "
        "calibration (`data/calibration/kick_distance.yaml`, `dmp-kick calibrate`): the planner "
        "turns the distance into a contact speed through the fitted rolling law (core/distance.py:"
        " v_roll quadratic in the contact speed v, with the ball's place and the strike's aim) "
        "and d = v_roll²/(2a), a = "
        f"{calibration['floor']['rolling_deceleration']} m/s² (coefficients "
        f"{', '.join(f'{c:.4g}' for c in calibration['coefficients'])}; "
        f"{calibration['kicks']} simulated kicks at "
        f"{calibration['min_speed']}..{calibration['max_speed']} m/s, residual RMS "
        f"{calibration['residual_rms']:.2f} m, max {calibration['residual_max']:.2f} m = "
        f"{100 * calibration['relative_residual_max']:.0f} % of its distance). Measured: the "
        "ball's rest distance in MuJoCo; its error against the distance asked for; the contact "
        "speed planned; success as in the grid; the servo longest at its torque limit (the URDF "
        "effort, the actuator's force range: there it gives its limit, not the torque asked) "
        "and the share of the kick's control periods it spends there.",
        "",
        f"Largest supported distance over the grid's balls: min {min(largest, default=0):.2f} m, "
        f"median {float(np.median(largest)) if largest else 0:.2f} m, max "
        f"{max(largest, default=0):.2f} m.",
        "",
        "### Per method",
        "",
    ]
    lines += _table(
        ["method", *header], ([m, *summary([r for r in rows if r["method"] == m])] for m in methods)
    )
    lines += ["", "### Per requested distance, method `qp`", ""]
    labelled = [
        (
            f"{d:g} m",
            [
                r
                for r in rows
                if r["method"] == "qp" and r["requested_distance"] == d and not r.get("largest")
            ],
        )
        for d in distances
    ]
    labelled.append(("largest", [r for r in rows if r["method"] == "qp" and r.get("largest")]))
    lines += _table(["distance", *header], ([label, *summary(group)] for label, group in labelled))
    by_kick: dict[tuple, dict[str, Any]] = {}
    for row in rows:
        key = (row["ball_x"], row["ball_y"], row["requested_distance"])
        by_kick.setdefault(key, {})[row["method"]] = row
    none_fell_qp_stood = sum(
        1
        for kick in by_kick.values()
        if "none" in kick
        and "qp" in kick
        and kick["none"]["outcome"] is not None
        and kick["none"]["outcome"]["fell"]
        and kick["qp"]["outcome"] is not None
        and not kick["qp"]["outcome"]["fell"]
    )
    differ = sum(
        1
        for kick in by_kick.values()
        if "none" in kick and "qp" in kick and kick["none"]["success"] != kick["qp"]["success"]
    )
    lines += [
        "",
        f"`none` against `qp`, kick by kick: `none` fell where `qp` stood in {none_fell_qp_stood} "
        f"of {len(by_kick)} kicks; their success differs in {differ}.",
        "",
        "### Every kick (power)",
        "",
    ]
    lines += _table(
        [
            "foot",
            "ball x (m)",
            "ball y (m)",
            "asked (m)",
            "method",
            "result",
            "fell",
            "rest distance (m)",
            "error (m)",
            "contact speed (m/s)",
            "min CoP margin (mm)",
            "CoP ≥ 5 mm inside (%)",
            "success",
        ],
        (
            _power_cells(r)
            for r in sorted(
                rows,
                key=lambda r: (
                    r["kick_side"],
                    r["ball_x"],
                    r["ball_y"],
                    r["requested_distance"],
                    METHODS.index(r["method"]),
                ),
            )
        ),
    )
    return lines


DIRECTION_HEADING = "## Direction: the kick sent where it is asked"
DIRECTION_METHOD_HEADING = "### Per method (direction)"


def _direction_met(row: dict[str, Any]) -> bool:
    return row["outcome"] is not None and abs(row["direction_error"]) <= MAX_DIRECTION_ERROR


def _reason_kind(reason: str) -> str:
    """A refusal without the ball it was about: the workspace map's reason, or the limit."""
    if "(workspace map" in reason:
        return reason.split("(right-kick frame): ", 1)[-1].split(" (workspace map")[0]
    if "rad/s limit" in reason:
        return f"a joint's speed limit ({reason.split(': ', 1)[-1].split(' needs')[0]})"
    return reason.split(":", 1)[0] if "outside the mapped" not in reason else "outside the map"


def _direction_section(evaluation: Evaluation) -> list[str]:
    """Issue 13's section: the measured workspace, and balls over it × directions × distances
    × methods, simulated where the map serves them."""
    rows = evaluation.directions
    meta = evaluation.meta["workspace"]
    drawn = meta["direction_balls"].values()
    per_foot = max((len(balls) for feet in drawn for balls in feet.values()), default=0)
    files = evaluation.figures["files"]
    methods = [m for m in METHODS if any(r["method"] == m for r in rows)]
    degrees = sorted({round(math.degrees(r["requested_direction"])) for r in rows})
    distances = sorted({r["requested_distance"] for r in rows})
    share, metres = DISTANCE_TOLERANCE

    def summary(group: list[dict[str, Any]]) -> list[str]:
        kicked = [r for r in group if r["outcome"] is not None]
        errors = [abs(math.degrees(r["direction_error"])) for r in kicked]
        success = [r for r in kicked if r["success"]]
        return [
            str(len(group)),
            str(len(group) - len(kicked)),
            str(len(kicked)),
            _rate({"success": len(success), "kicks": len(kicked)}),
            str(sum(r["outcome"]["fell"] for r in kicked)),
            _rate({"success": sum(_direction_met(r) for r in success), "kicks": len(success)}),
            _median(errors, 1.0, 1),
            _number(max(errors, default=None), 1.0, 1),
            _rate(
                {
                    "success": sum(
                        distance_met(r["requested_distance"], r["distance_error"]) for r in kicked
                    ),
                    "kicks": len(kicked),
                }
            ),
            _median([r["outcome"]["foot_ball_error"] for r in kicked], 1000.0),
            _median([r["outcome"]["min_cop_margin"] for r in kicked], 1000.0),
            *_servo_cells(kicked),
        ]

    header = [
        "requests",
        "refused",
        "kicked",
        "success (of kicked)",
        "fell",
        "direction within ±5° (of successful)",
        "median |direction error| (°)",
        "max |direction error| (°)",
        f"distance within ±{100 * share:.0f} % (or ±{metres:.2f} m)",
        "median foot–ball error (mm)",
        "median min CoP margin (mm)",
        *SERVO_HEADER,
    ]
    areas = meta["served_area_cm2"]
    lines = [
        "",
        DIRECTION_HEADING,
        "",
        "### The measured workspace",
        "",
        f"![workspace map]({files['workspace_codes']})",
        "",
        "Where a ball is served in which direction, measured by `dmp-kick workspace` "
        "(`data/workspace/kick_workspace.yaml`, read by the planner: a ball or direction outside "
        "it is refused with the cell's reason). Every place of a 1 cm grid (x 0.15..0.24 m, y "
        "-0.12..+0.06 m, right-kick frame) and direction was planned at the slowest calibrated "
        "speed; every planned one was simulated from its centre and from 4 mm ahead, behind and "
        "to either side of it, kicking 1 m and 2 m (those the joints allow from there; none: the "
        "slowest kick from the centre), served if every such kick stood, met its contact point "
        "(15 mm), sent the ball within 5° of its direction, kept the CoP 5 mm inside the "
        "support sole in every single-support sample (the grid's rule allows 1 %) and the "
        "sole's tilt under 1°. The left foot's map is the mirror image. Served area per foot "
        "and direction: "
        + ", ".join(f"{d}°: {a:.0f} cm²" for d, a in areas.items())
        + f"; in any direction {meta['served_anywhere_cm2']:.0f} cm² (the old hand-set box: "
        "14 cm²).",
        "",
        "### Balls, directions and distances",
        "",
        "For each direction "
        f"{', '.join(f'{d:+d}°' for d in degrees)} (base_footprint: positive to the robot's left) "
        f"and rest distance {', '.join(f'{d:g}' for d in distances)} m, up to {per_foot} balls "
        "per foot drawn over the places the map serves in that direction and from whose cell "
        "centre and corners that kick is planned (a cell serves the distances whose kicks plan "
        "from there, and a ball lies anywhere in its cell; "
        "a faster kick from a far ball may need more knee speed, and an inward one may follow "
        "through into the support foot): farthest-point picks among those cells, each moved "
        "within its cell (a region of fewer cells than balls holds several per cell; none where "
        f"no cell serves the kick), seed {meta['seeds']['direction']} + the group's index. Those "
        "regions, per foot (right / left, cm²; in brackets the cells whose centre alone plans "
        "the kick, where a ball off the centre may be refused): "
        + "; ".join(
            f"{key.replace(' ', '° ')} m: {area['right']:.0f} [{centre['right']:.0f}] / "
            f"{area['left']:.0f} [{centre['left']:.0f}]"
            for (key, area), centre in zip(
                meta["direction_places_cm2"].items(),
                meta["direction_centre_places_cm2"].values(),
                strict=True,
            )
        )
        + f". Methods {', '.join(f'`{m}`' for m in methods)}; the target is the point that far "
        "along that direction from the ball. A request the planner does not serve is refused "
        "with its reason and not simulated; the others "
        "are kicked in MuJoCo and rolled until the ball rests. Direction error: the ball's "
        "measured direction (start to rest) minus the requested one. Success as in the grid.",
        "",
        DIRECTION_METHOD_HEADING,
        "",
    ]
    lines += _table(
        ["method", *header], ([m, *summary([r for r in rows if r["method"] == m])] for m in methods)
    )
    lines += ["", "### Per direction and distance, method `qp`", ""]
    lines += _table(
        ["direction", "distance", *header],
        (
            [
                f"{d:+d}°",
                f"{dist:g} m",
                *summary(
                    [
                        r
                        for r in rows
                        if r["method"] == "qp"
                        and round(math.degrees(r["requested_direction"])) == d
                        and r["requested_distance"] == dist
                    ]
                ),
            ]
            for d in degrees
            for dist in distances
        ),
    )
    reasons: dict[str, int] = {}
    for row in rows:
        if row["outcome"] is None and row["method"] == "qp":
            kind = _reason_kind(row["reason"])
            reasons[kind] = reasons.get(kind, 0) + 1
    lines += ["", "### Why `qp` requests were refused", ""]
    lines += _table(
        ["requests", "reason"],
        ([str(n), reason] for reason, n in sorted(reasons.items(), key=lambda item: -item[1])),
    )
    by_kick: dict[tuple, dict[str, Any]] = {}
    for row in rows:
        key = (row["ball_x"], row["ball_y"], row["requested_direction"], row["requested_distance"])
        by_kick.setdefault(key, {})[row["method"]] = row
    both = [k for k in by_kick.values() if all(m in k and k[m]["outcome"] for m in ("qp", "none"))]
    lines += [
        "",
        f"`none` against `qp` where both kicked: `none` fell where `qp` stood in "
        f"{sum(k['none']['outcome']['fell'] and not k['qp']['outcome']['fell'] for k in both)} "
        f"of {len(both)}; their success differs in "
        f"{sum(k['none']['success'] != k['qp']['success'] for k in both)}.",
        "",
        "### Every kicked request",
        "",
    ]
    lines += _table(
        [
            "foot",
            "ball x (m)",
            "ball y (m)",
            "direction",
            "distance (m)",
            "method",
            "fell",
            "direction error (°)",
            "rest distance (m)",
            "foot–ball error (mm)",
            "min CoP margin (mm)",
            "success",
        ],
        (
            [
                r["kick_side"],
                f"{r['ball_x']:.3f}",
                f"{r['ball_y']:.3f}",
                f"{math.degrees(r['requested_direction']):+.0f}°",
                f"{r['requested_distance']:g}",
                r["method"],
                "yes" if r["outcome"]["fell"] else "no",
                f"{math.degrees(r['direction_error']):+.1f}",
                f"{r['outcome']['ball_travel']:.2f}",
                _number(r["outcome"]["foot_ball_error"], 1000.0),
                _number(r["outcome"]["min_cop_margin"], 1000.0),
                "yes" if r["success"] else "no",
            ]
            for r in sorted(
                (r for r in rows if r["outcome"] is not None),
                key=lambda r: (
                    r["kick_side"],
                    r["ball_x"],
                    r["ball_y"],
                    r["requested_direction"],
                    r["requested_distance"],
                    METHODS.index(r["method"]),
                ),
            )
        ),
    )
    return lines


def _power_cells(row: dict[str, Any]) -> list[str]:
    cells = [
        row["kick_side"],
        f"{row['ball_x']:.4f}",
        f"{row['ball_y']:.4f}",
        f"{row['requested_distance']:.2f}" + (" (largest)" if row.get("largest") else ""),
        row["method"],
    ]
    outcome = row["outcome"]
    if outcome is None:
        return [*cells, "refused: " + row["reason"], *["–"] * 6, "no"]
    return [
        *cells,
        "kicked",
        "yes" if outcome["fell"] else "no",
        _number(outcome["ball_travel"], 1.0, 2),
        _number(row["distance_error"], 1.0, 2),
        _number(row["contact_speed"], 1.0, 2),
        _number(outcome["min_cop_margin"], 1000.0),
        _number(outcome["cop_share_inside"], 100.0, 0),
        "yes" if row["success"] else "no",
    ]


def _plan_quality(rows: Iterable[dict[str, Any]]) -> list[str]:
    """Of the planned rows: the largest model ZMP excess, and the median RMS / largest max
    pelvis deviation from the demonstrated pattern (mm)."""
    planned = [r for r in rows if r["planned"]]
    excess = max((r["zmp_violation"] for r in planned), default=None)
    worst = max((r["pelvis_deviation_max"] for r in planned), default=None)
    return [
        _number(excess, 1000.0, 2),
        f"{_median((r['pelvis_deviation_rms'] for r in planned), 1000.0)} / "
        f"{_number(worst, 1000.0)}",
    ]


def _reading_figure(evaluation: Evaluation) -> list[str]:
    """The Fig. 2 section of the best per-sample reading (none if no reading ran)."""
    reading = evaluation.figures["reading"]
    method = reading["method"]
    if method is None:
        return []
    lines = [
        f"## Fig. 2 with the paper's per-sample rule: `{method}`",
        "",
        f"`{method}` is the per-sample reading of eq. 8-9 with the most successful grid kicks "
        "below (dmp_kick/core/pelvis_readings.py): every pelvis sample is one point of its eq. 8 "
        "band given the plan's own two previous samples, and the free start of the recursion is "
        "chosen over the weight shift so that the pendulum's unstable mode is cancelled. Same "
        "kicks and rows as Fig. 2 above; red: this reading (with plan_kick's COM correction), "
        "blue: the demonstration, dotted: the eq. 8 bands of the red pelvis (rows 3-4) and the "
        "eq. 6 ZMP bounds (rows 5-6).",
        "",
    ]
    if "fig2_reading" in evaluation.figures["files"]:
        lines += [f"![Fig. 2, {method}]({evaluation.figures['files']['fig2_reading']})", ""]
    lines += _table(
        [
            "kick",
            "ball (m)",
            "planned",
            "eq. 8 band mean (mm)",
            "red outside its band, max (mm)",
            "plan ZMP excess (mm)",
            "pelvis deviation from the pattern, max (mm)",
        ],
        (
            [
                f"({k['label']})",
                f"({k['ball'][0]:.3f}, {k['ball'][1]:.3f})",
                "yes" if not k["reason"] else "refused: " + k["reason"],
                _number(k.get("eq8_band_mean"), 1000.0, 2),
                _number(k.get("eq8_excursion_generated"), 1000.0, 2),
                _number(k.get("zmp_violation"), 1000.0, 2),
                _number(k.get("pelvis_deviation_max"), 1000.0),
            ]
            for k in reading["kicks"]
        ),
    )
    return [*lines, ""]


def _condition_rows(evaluation: Evaluation, condition: Condition) -> list[dict[str, Any]]:
    if condition.name == NOMINAL.name:
        return [r for r in evaluation.kicks if r["method"] == "qp"]
    return [r for r in evaluation.robustness if r["condition"] == condition.name]
