"""In-process planning: ``KickPlanner.plan`` over random balls for every kick type, the first
plan of a fresh planner, IK per sample, ZMP QP vs kick length, COM model.

Everything runs in this process on one thread (BLAS limited to one thread by the caller), with
the planner object built once, as the planner node builds it.
"""

from __future__ import annotations

import contextlib
import cProfile
import itertools
import json
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bench.processes import BenchError
from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import Timing, format_stats, profile_rows, repeat
from dmp_kick.core import plan as plan_module
from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.centroidal import CentroidalModel
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.demonstration import PELVIS_REST
from dmp_kick.core.distance import DistanceModel
from dmp_kick.core.ik import KickIK, _rotation_y, _rotation_z
from dmp_kick.core.kick_geometry import BallRefused, kick_target, strike_geometry
from dmp_kick.core.pelvis import (
    PelvisPlan,
    PelvisPlanRefused,
    _build_qp,
    _pdas,
    _solve_qp,
    plan_pelvis,
)
from dmp_kick.core.plan import (
    KickPlanner,
    PlanOptions,
    _pelvis_pattern,
    correct_pelvis_for_com,
    demonstrated_strike_velocity,
    kick_zmp_bounds,
    plan_foot,
)
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.rotations import quaternion_to_matrix
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.kick_data import load_kick_data
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.nodes.collection import collection_paused
from dmp_kick.resources import default_primitive_file, demonstration_bag

Array = NDArray[np.float64]

DMP_KICK = str(Path(sys.executable).with_name("dmp-kick"))
KICK_SECONDS = 1.5
MEDIAN_TARGET = 0.005  # s
P99_TARGET = 0.010  # s
FIRST_TARGET = 0.010  # s
QP_LENGTHS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)  # s
#: Seed of the random balls (and targets) of the planning table.
SEED = 20261217
#: Random balls per kick type.
BALLS = 300
#: Draws tried per request kept before the drawing gives up (a map that serves almost nothing).
DRAWS_PER_REQUEST = 200
#: The old benchmark's 9 fixed right-kick balls (base_footprint, m), kept for the QP, IK and COM
#: tables and labelled as such.
BALL_GRID = tuple(
    (x, y, 0.05) for x, y in itertools.product((0.17, 0.18, 0.19), (-0.06, -0.05, -0.045))
)


@dataclass(frozen=True)
class Kick:
    """A kick type the planner serves: its primitive, calibration and workspace map (as the
    planner node loads them: ``kick_data``), and whether its requests carry a target."""

    label: str
    primitive: KickPrimitive
    calibration: DistanceModel | None
    workspace_map: WorkspaceMap | None
    targeted: bool

    def planner(self, warm_up: bool = True) -> KickPlanner:
        return KickPlanner(
            self.primitive,
            PlanOptions(),
            calibration=self.calibration,
            workspace_map=self.workspace_map,
            warm_up=warm_up,
        )


def shipped_kicks() -> list[Kick]:
    """The shipped power kick as the planner node loads it: without a target (straight,
    ``default_distance``) and, where its calibration holds, with a target."""
    power = load_primitive(default_primitive_file())
    data = load_kick_data(power)
    kicks = [Kick("power (shipped), no target", power, data.calibration, data.workspace_map, False)]
    if data.calibration is not None:
        kicks.append(
            Kick(
                "power (shipped), random target",
                power,
                data.calibration,
                data.workspace_map,
                True,
            )
        )
    return kicks


def kick_types(workdir: Path) -> list[Kick]:
    """The shipped kicks (:func:`shipped_kicks`); the instep and quick primitives learned from
    the shipped demonstrations (``dmp-kick learn``), with the calibration and map only if they
    hold."""
    kicks = shipped_kicks()
    for style in ("instep", "quick"):
        out = workdir / f"{style}.yaml"
        subprocess.run(
            [DMP_KICK, "learn", str(demonstration_bag(style)), "--out", str(out)],
            check=True,
            capture_output=True,
        )
        primitive = load_primitive(out)
        learned = load_kick_data(primitive)
        kicks.append(
            Kick(
                f"{style} (learned)",
                primitive,
                learned.calibration,
                learned.workspace_map,
                False,
            )
        )
    return kicks


def served_requests(
    count: int, planner: KickPlanner, rng: np.random.Generator, targeted: bool
) -> list[tuple[Array, Array | None]]:
    """``count`` requests the planner accepts (``KickPlanner.request``: the ball, the foot,
    the target's distance and direction), drawn uniformly over what it serves: balls over the
    workspace map's grid (the workspace box without a map) on either side, each with, if
    ``targeted``, a direction uniform over the map's directions and a distance uniform over
    the calibration's range from that ball; draws it refuses are drawn again."""
    workspace, box = planner.workspace_map, planner.options.workspace
    if workspace is not None:
        x_range, y_range = (workspace.xs[0], workspace.xs[-1]), (workspace.ys[0], workspace.ys[-1])
        directions = (workspace.directions[0], workspace.directions[-1])
    else:
        x_range, y_range = (box.x_min, box.x_max), (box.y_min, box.y_max)
        max_direction = planner.options.max_direction
        directions = (-max_direction, max_direction)
    calibration = planner.calibration
    requests: list[tuple[Array, Array | None]] = []
    for _ in range(DRAWS_PER_REQUEST * count):
        if len(requests) == count:
            return requests
        sign = rng.choice([-1.0, 1.0])
        x, y = rng.uniform(*x_range), rng.uniform(*y_range)
        ball = np.array([x, sign * y, BALL_RADIUS])
        target = None
        if targeted and calibration is not None:
            direction = rng.uniform(*directions)  # right-kick frame: positive inwards
            place = (float(x), float(y))
            near, far = calibration.min_distance(place), calibration.max_distance(place)
            distance = rng.uniform(near, far)
            target = ball[:2] + distance * np.array([np.cos(direction), sign * np.sin(direction)])
        try:
            planner.request(ball, target)
        except BallRefused:
            continue
        requests.append((ball, target))
    raise BenchError(
        f"only {len(requests)} of {count} requests served in {DRAWS_PER_REQUEST * count} draws"
    )


@dataclass
class Planning:
    primitive: KickPrimitive
    model: ComModel
    ik: KickIK

    @classmethod
    def load(cls) -> Planning:
        return cls(load_primitive(default_primitive_file()), calibrated_com_model()[0], KickIK())


@dataclass(frozen=True)
class PelvisProblem:
    """What ``KickPlanner`` hands ``plan_pelvis``: foot DMP, pelvis pattern, eq. 6 bounds."""

    dt: float
    foot: Array
    foot_acceleration: Array
    foot_rotation: Array
    pattern: Array
    lower: Array
    upper: Array
    model: ComModel

    @classmethod
    def build(
        cls, planning: Planning, ball: tuple[float, float, float], seconds: float
    ) -> PelvisProblem:
        """``KickPlanner._plan``'s steps before the pelvis plan (a straight kick at the
        demonstrated contact speed), repeated here so that the QP, IK and COM can be timed on
        kicks that the planner refuses at its end (a joint too fast)."""
        # The time scale goes to the DMPs directly: PlanOptions keeps it ≥ 0.25, and a 0.5 s
        # kick of a primitive longer than 2 s is below that.
        options = PlanOptions(method="qp")
        target = kick_target(np.array(ball), options.kick_foot, options.workspace)
        strike = strike_geometry(0.0, options.strike_height)
        speed = float(np.hypot(*demonstrated_strike_velocity(planning.primitive, strike)[:2]))
        foot_plan = plan_foot(
            planning.primitive,
            target.ball_in_support,
            strike,
            speed,
            options.dt,
            seconds / planning.primitive.duration,
        )
        foot = foot_plan.position
        lower, upper = kick_zmp_bounds(foot, options)
        pattern = _pelvis_pattern(planning.primitive, len(foot), options.dt)
        return cls(
            options.dt,
            foot,
            foot_plan.acceleration,
            quaternion_to_matrix(foot_plan.orientation),
            pattern,
            lower,
            upper,
            planning.model,
        )

    @property
    def samples(self) -> int:
        return len(self.foot)

    def inputs(self) -> tuple[float, Array, Array, Array, ComModel, Array, Array]:
        return (
            self.dt,
            self.foot,
            self.foot_acceleration,
            self.pattern,
            self.model,
            self.lower,
            self.upper,
        )

    def plan_pelvis(self) -> PelvisPlan:
        return plan_pelvis(
            *self.inputs(), start_position=np.array(PELVIS_REST), start_velocity=np.zeros(3)
        )


def _refusal_kind(reason: str) -> str:
    """A few words for a planner refusal message."""
    if "rad/s" in reason:
        return "a joint too fast"
    if "ZMP bounds" in reason:
        return "infeasible ZMP"
    if "target" in reason:
        return "target refused"
    return "out of reach or beyond joint limits"


def _kick_row(kick: Kick, repeats: int, seed: int) -> tuple[Timing, Timing, int, int, str]:
    """Timing of ``repeats`` random requests (GC paused, as the planner node plans), the same
    with the collector running, the planned and refused counts and one refusal reason."""
    planner = kick.planner()
    drawn = served_requests(repeats, planner, np.random.default_rng(seed), kick.targeted)
    outcome = {"planned": 0, "refused": 0}
    reason = ""
    timings = []
    for paused in (True, False):
        requests = iter(drawn)

        def call(paused: bool = paused, requests: Iterator = requests) -> None:
            nonlocal reason
            ball, target = next(requests)
            try:
                with collection_paused() if paused else contextlib.nullcontext():
                    planner.plan(ball, target)
                outcome["planned"] += paused
            except BallRefused as error:  # KickUnreachable: a diverged or unreachable plan
                outcome["refused"] += paused
                reason = str(error)

        timings.append(repeat(call, repeats, warmup=0))
    return timings[0], timings[1], outcome["planned"], outcome["refused"], reason


FIRST_PLAN_SCRIPT = """
import json, sys, time, numpy as np
from threadpoolctl import threadpool_limits
threadpool_limits(1)
from dmp_kick.core.plan import KickPlanner, PlanOptions
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.kick_data import load_kick_data
from dmp_kick.kick_data import load_kick_data
from dmp_kick.resources import default_primitive_file
started = time.perf_counter()
primitive = load_primitive(default_primitive_file())
data = load_kick_data(primitive)
planner = KickPlanner(
    primitive, PlanOptions(), calibration=data.calibration, workspace_map=data.workspace_map
)
built = time.perf_counter() - started
ball, target = json.loads(sys.argv[1])
started = time.perf_counter()
try:
    planner.plan(np.array(ball), None if target is None else np.array(target))
except ValueError:
    pass
print(built, time.perf_counter() - started)
"""


def _first_plans(kicks: list[Kick], runs: int, seed: int) -> tuple[list[float], list[float]]:
    """Build time and the first plan's time (s) of the shipped power kick's planner in ``runs``
    fresh processes (a user's process: import, load the primitive, calibration and map, build,
    plan), each for its own random served request, with and without a target in turns."""
    rng = np.random.default_rng(seed)
    requests = []
    for kick in kicks[:2]:  # the power kick without and with a target
        requests += served_requests((runs + 1) // 2, kick.planner(False), rng, kick.targeted)
    order = [requests[i // 2 + (i % 2) * ((runs + 1) // 2)] for i in range(runs)]
    builds, firsts = [], []
    for ball, target in order:
        request = json.dumps([ball.tolist(), None if target is None else target.tolist()])
        result = subprocess.run(
            [sys.executable, "-c", FIRST_PLAN_SCRIPT, request],
            check=True,
            capture_output=True,
            text=True,
        )
        built, first = (float(v) for v in result.stdout.split())
        builds.append(built)
        firsts.append(first)
    return builds, firsts


def _spread(values: list[float], factor: float) -> list[str]:
    return [f"{factor * v:.2f}" for v in (min(values), float(np.median(values)), max(values))]


def _profile(kick: Kick, calls: int, seed: int) -> list[list[str]]:
    """cProfile of ``calls`` random plans: the functions with the most own time, per plan."""
    planner = kick.planner()
    requests = served_requests(calls, planner, np.random.default_rng(seed), kick.targeted)
    profiler = cProfile.Profile()
    profiler.enable()
    for ball, target in requests:
        # A refusal comes at the end, after all the work the profile is about.
        with contextlib.suppress(BallRefused):
            planner.plan(ball, target)
    profiler.disable()
    return profile_rows(profiler, calls, 14)


#: The steps of ``KickPlanner.plan`` timed apart: (label, owner, attribute) of each callable.
STAGES = (
    ("request: ball, target, foot, strike (`KickPlanner.request`)", KickPlanner, "request"),
    ("foot and orientation DMPs (`plan_foot`)", plan_module, "plan_foot"),
    ("eq. 6 ZMP bounds (`zmp_bounds`)", plan_module, "zmp_bounds"),
    ("pelvis QP, 2 rounds (`plan_pelvis`)", plan_module, "plan_pelvis"),
    (
        "COM correction, 2 × 3 IK + COM (`correct_pelvis_for_com`)",
        plan_module,
        "correct_pelvis_for_com",
    ),
    ("IK, 2 rounds, the last with the pinocchio check (`KickIK.solve`)", KickIK, "solve"),
    ("multibody ZMP, pinocchio per sample (`CentroidalModel.zmp`)", CentroidalModel, "zmp"),
)


@contextlib.contextmanager
def _stage_clocks() -> Iterator[dict[str, float]]:
    """While the block runs, every ``STAGES`` callable adds its thread CPU time (s) to its
    label in the yielded dict (the wrappers' own cost is a call each)."""
    spent = dict.fromkeys((label for label, _, _ in STAGES), 0.0)
    originals = [(owner, name, getattr(owner, name)) for _, owner, name in STAGES]

    def timed(label: str, function: Callable) -> Callable:
        def call(*args: object, **kwargs: object) -> object:
            start = time.thread_time()
            try:
                return function(*args, **kwargs)
            finally:
                spent[label] += time.thread_time() - start

        return call

    for (label, _, _), (owner, name, function) in zip(STAGES, originals, strict=True):
        setattr(owner, name, timed(label, function))
    try:
        yield spent
    finally:
        for owner, name, function in originals:
            setattr(owner, name, function)


def _stage_rows(kick: Kick, requests: list[tuple[Array, Array | None]]) -> list[list[str]]:
    """Thread CPU ms per plan of each step over ``requests`` (GC paused), and the rest."""
    planner = kick.planner()
    with _stage_clocks() as spent:
        start = time.thread_time()
        for ball, target in requests:
            with collection_paused(), contextlib.suppress(BallRefused):
                planner.plan(ball, target)
        total = time.thread_time() - start
    count = len(requests)
    rows = [[label, f"{1e3 * value / count:.2f}"] for label, value in spent.items()]
    rest = total - sum(spent.values())
    rows.append(
        ["the rest (mirroring, joint speeds, the plan's arrays)", f"{1e3 * rest / count:.2f}"]
    )
    rows.append(["**all of `KickPlanner.plan`**", f"**{1e3 * total / count:.2f}**"])
    return rows


def _planning_section(smoke: bool) -> Section:
    section = Section("planning", "Full planning in-process: ball pose → joint trajectory")
    repeats = 3 if smoke else BALLS
    with tempfile.TemporaryDirectory() as scratch:
        kicks = kick_types(Path(scratch))
        section.add(
            "`KickPlanner.plan` (the README's library call: foot and orientation DMPs through the"
            " contact, ZMP bounds, the pelvis QP, COM correction, IK, the multibody ZMP round, the"
            " pinocchio check of every sample, the joint-speed check) at 100 Hz, the planner built"
            " once per kick type with the calibration and workspace map that hold for its"
            " primitive, as the planner node loads them (`kick_data.load_kick_data`), on"
            f" {repeats} random requests per kick type (seed {SEED}) drawn uniformly over what"
            " the planner serves (`served_requests`): balls over the workspace map's grid (the"
            " workspace box where no map holds), either side, and for a directed kick a"
            " direction uniform over the map's directions and a distance uniform over the"
            " calibrated range from that ball; a draw that `KickPlanner.request` refuses (not"
            " served there, the distance beyond that direction's reach) is drawn again, so every"
            " timed request is planned to its end. A plan refused at its end (a joint too fast)"
            " is timed up to the refusal. The planner node plans with Python's garbage collector"
            " paused (`dmp_kick/nodes/collection.py`), and so are the timed plans, the targets'"
            " columns; the next column is the same requests with the collector running.",
            "",
        )
        rows = []
        missed: list[Kick] = []
        for kick in kicks:
            timing, collecting, planned, refused, reason = _kick_row(kick, repeats, SEED)
            rows.append(
                [
                    kick.label,
                    format_stats(timing.wall),
                    format_stats(timing.cpu),
                    format_stats(collecting.wall),
                    f"{planned} planned, {refused} refused"
                    + (f" ({_refusal_kind(reason)})" if refused else ""),
                ]
            )
            met = timing.wall.median <= MEDIAN_TARGET and timing.wall.p99 <= P99_TARGET
            if not met:
                missed.append(kick)
            section.checks.append(
                Check(
                    f"KickPlanner.plan, {kick.label}, random balls (seed {SEED})",
                    f"median {1e3 * timing.wall.median:.2f} ms, p99 {1e3 * timing.wall.p99:.2f} ms",
                    "median ≤ 5 ms, p99 ≤ 10 ms",
                    met,
                )
            )
        section.table(["kick", "wall ms", "CPU ms", "wall ms, collector running", "outcome"], rows)
        runs = 2 if smoke else 10
        builds, firsts = _first_plans(kicks, runs, SEED + 1)
        section.add(
            f"**The first request.** {runs} fresh processes, each importing the package, building"
            " a `KickPlanner` for the shipped primitive with its calibration and map (it plans"
            " the workspace's middle ball once while it is built: the first plan of a process"
            " loads the compiled kernels and fills numpy's, scipy's and pinocchio's caches) and"
            " planning one random served request, without and with a target in turns:",
            "",
        )
        section.table(
            ["", "min", "median", "max"],
            [
                ["`KickPlanner(...)` s", *_spread(builds, 1.0)],
                ["first `plan` ms", *_spread(firsts, 1e3)],
            ],
        )
        section.checks.append(
            Check(
                "KickPlanner.plan, the first request of a fresh process",
                f"max {1e3 * max(firsts):.2f} ms over {runs} processes",
                "≤ 10 ms",
                max(firsts) <= FIRST_TARGET,
            )
        )
        for kick in missed[:2] or kicks[:1]:
            stage_requests = served_requests(
                3 if smoke else 100,
                kick.planner(False),
                np.random.default_rng(SEED + 3),
                kick.targeted,
            )
            section.add(
                f"Where a plan's time goes ({kick.label}): the thread CPU time of each step of"
                f" `KickPlanner.plan`, per plan over {len(stage_requests)} random served requests"
                f" (seed {SEED + 3}), the collector paused:",
                "",
            )
            section.table(["step", "CPU ms per plan"], _stage_rows(kick, stage_requests))
            section.add(
                f"Profile of `KickPlanner.plan` ({kick.label}), cProfile over"
                f" {1 if smoke else 200} random plans, per plan; cProfile's own overhead inflates"
                " every number (numba-compiled kernels count as one call each), the ranking is"
                " what counts:",
                "",
            )
            section.table(
                ["function (own time)", "calls", "own ms", "cumulative ms"],
                _profile(kick, 1 if smoke else 200, SEED + 2),
            )
    return section


def _problem_for_ik(planning: Planning) -> tuple[PelvisProblem, Array]:
    """The 1.5 s problem and its COM-corrected qp pelvis, as ``plan_kick`` computes them."""
    problem = PelvisProblem.build(planning, BALL_GRID[4], KICK_SECONDS)
    pelvis = correct_pelvis_for_com(
        planning.ik,
        problem.plan_pelvis().position,
        problem.foot,
        planning.model,
        PlanOptions().com_correction_iterations,
        problem.foot_rotation,
    )
    return problem, pelvis


def _ik_section(planning: Planning, smoke: bool) -> Section:
    section = Section("ik", "IK cost per sample")
    problem, pelvis = _problem_for_ik(planning)
    foot, samples = problem.foot, problem.samples
    repeats = 1 if smoke else 300
    rows = []

    def row(label: str, timing: Timing) -> None:
        rows.append(
            [
                label,
                format_stats(timing.wall.scaled(1 / samples), "µs"),
                format_stats(timing.cpu.scaled(1 / samples), "µs"),
                format_stats(timing.wall),
            ]
        )

    row(
        "`KickIK.joint_angles` (closed-form legs)",
        repeat(lambda: planning.ik.joint_angles(pelvis, foot), repeats),
    )
    row(
        "`KickIK.solve` without the check (+ limit scan)",
        repeat(lambda: planning.ik.solve(pelvis, foot, verify=False), repeats),
    )
    checked = repeat(lambda: planning.ik.solve(pelvis, foot, verify=True), repeats)
    row("`KickIK.solve` with the pinocchio FK check", checked)
    # The same kick with the kicking sole turned toe-out to 0.3 rad and pitched to 0.15 rad
    # mid-kick: the pose IK with its torso-yaw solve.
    bump = np.sin(np.pi * np.arange(samples) / (samples - 1))
    rotation = _rotation_z(-0.3 * bump) @ _rotation_y(0.15 * bump)
    row(
        "`KickIK.joint_angles`, sole turned and pitched (torso yaw solved)",
        repeat(lambda: planning.ik.joint_angles(pelvis, foot, rotation), repeats),
    )
    row(
        "`KickIK.solve` with the check, sole turned and pitched",
        repeat(lambda: planning.ik.solve(pelvis, foot, rotation, verify=True), repeats),
    )
    positions = planning.ik.joint_angles(pelvis, foot)
    row(
        "pinocchio whole-body COM (`com_in_support_frame`)",
        repeat(lambda: planning.ik.com_in_support_frame(positions, pelvis), repeats),
    )
    iterations = PlanOptions().com_correction_iterations
    row(
        f"`correct_pelvis_for_com` ({iterations} iterations)",
        repeat(
            lambda: correct_pelvis_for_com(planning.ik, pelvis, foot, planning.model, iterations),
            repeats,
        ),
    )
    section.add(
        f"The COM-corrected qp pelvis of the {KICK_SECONDS} s kick ({samples} samples), as"
        " `plan_kick` computes it; per-sample figures are the call's time divided by the"
        " samples.",
        "",
    )
    section.table(["operation", "wall µs/sample", "CPU µs/sample", "wall ms/call"], rows)
    section.checks.append(
        Check(
            "IK per sample (with pinocchio check)",
            f"{1e6 * checked.wall.median / samples:.2f} µs median",
            "none given (part of the planning budget)",
            None,
        )
    )
    return section


def _qp_section(planning: Planning, smoke: bool) -> Section:
    section = Section("qp", "ZMP QP solve time vs kick length")
    lengths = (QP_LENGTHS[0], QP_LENGTHS[-1]) if smoke else QP_LENGTHS
    repeats = 1 if smoke else 200
    rows = []
    medians = []
    for seconds in lengths:
        problem = PelvisProblem.build(planning, BALL_GRID[4], seconds)
        try:
            whole = repeat(problem.plan_pelvis, repeats)
        except PelvisPlanRefused as error:
            # The power swing squeezed into a short kick leaves the bounds no solution.
            rows.append([f"{seconds:g} s", str(problem.samples), f"infeasible: {error}"[:80]])
            rows[-1] += ["", "", ""]
            continue
        start = (np.array(PELVIS_REST)[:2], np.zeros(2))
        qp, _ = _build_qp(*problem.inputs(), *start, 0.05)
        solve = repeat(lambda q=qp, dt=problem.dt: _solve_qp(q, dt), repeats)
        # PDAS from the demonstration's violated set; None means the interior point had to run.
        path = (
            "PDAS" if _pdas(qp, qp.lo > 0.0, qp.hi < 0.0) is not None else "interior point + PDAS"
        )
        medians.append((problem.samples, solve.wall.median))
        rows.append(
            [
                f"{seconds:g} s",
                str(problem.samples),
                path,
                format_stats(solve.wall),
                f"{1e6 * solve.wall.median / problem.samples:.2f}",
                format_stats(whole.wall),
            ]
        )
    section.add(
        "The qp pelvis problem of one ball with the kick stretched by `time_scale` (100 Hz)."
        " `_solve_qp` is the solver alone: primal-dual active set (PDAS) on the banded KKT"
        " system, and where PDAS meets a singular active set, the interior-point method first;"
        " `plan_pelvis` adds building the QP and the reported ZMP.",
        "",
    )
    section.table(
        [
            "kick",
            "samples",
            "solver path",
            "QP solve wall ms",
            "solve µs/sample (median)",
            "plan_pelvis wall ms",
        ],
        rows,
    )
    solved = [row for row in rows if not row[2].startswith("infeasible")]
    pdas = [(n, t) for (n, t), row in zip(medians, solved, strict=True) if row[2] == "PDAS"]
    (first_n, first_t), (last_n, last_t) = (
        (pdas[0], pdas[-1]) if len(pdas) >= 2 else (medians[0], medians[-1])
    )
    growth = last_t / first_t
    section.add(
        ("Where PDAS alone solves it, from" if len(pdas) >= 2 else "From")
        + f" {first_n} to {last_n} samples"
        f" ({last_n / first_n:.1f}×) the solve time grows {growth:.1f}×: at most linear in the"
        " samples (banded factorisations, O(T) per iteration; numpy's per-call overhead weighs"
        " most at short kicks). A violent short kick can need the interior-point fallback,"
        " which costs several times more."
    )
    section.checks.append(
        Check(
            f"ZMP QP solve, {first_n} → {last_n} samples",
            f"{1e3 * first_t:.2f} → {1e3 * last_t:.2f} ms median ({growth:.1f}× for"
            f" {last_n / first_n:.1f}× samples)",
            "show the scaling (none given); expected ≤ linear",
            growth <= 1.1 * last_n / first_n,
        )
    )
    return section


def _com_section(planning: Planning, smoke: bool) -> Section:
    section = Section("com", "COM model evaluation")
    problem = PelvisProblem.build(planning, BALL_GRID[4], KICK_SECONDS)
    pelvis_plan = problem.plan_pelvis()
    samples = problem.samples
    repeats = 1 if smoke else 2000
    model = planning.model
    pelvis, foot = pelvis_plan.position[:, :2], problem.foot[:, :2]
    pelvis_acc, foot_acc = pelvis_plan.acceleration[:, :2], problem.foot_acceleration[:, :2]
    rows = []
    for label, call in (
        ("eq. 4 COM, one sample", lambda: model.com(pelvis[0], foot[0])),
        (f"eq. 4 COM, {samples} samples", lambda: model.com(pelvis, foot)),
        (
            "eq. 5 ZMP, one sample",
            lambda: model.zmp(pelvis[0], pelvis_acc[0], foot[0], foot_acc[0]),
        ),
        (f"eq. 5 ZMP, {samples} samples", lambda: model.zmp(pelvis, pelvis_acc, foot, foot_acc)),
    ):
        timing = repeat(call, repeats)
        rows.append([label, format_stats(timing.wall, "µs"), format_stats(timing.cpu, "µs")])
    section.add(
        "`ComModel.com` (eq. 4) and `ComModel.zmp` (eq. 5) on the qp pelvis and the foot of the"
        f" {KICK_SECONDS} s kick;"
        " the pinocchio whole-body COM it approximates is in the IK table.",
        "",
    )
    section.table(["evaluation", "wall µs", "CPU µs"], rows)
    section.checks.append(
        Check(
            f"COM model (eq. 4), {samples} samples",
            rows[1][1].split(" / ")[1] + " µs median",
            "none given",
            None,
        )
    )
    return section


def run(smoke: bool) -> list[Section]:
    planning = Planning.load()
    return [
        _planning_section(smoke),
        _ik_section(planning, smoke),
        _qp_section(planning, smoke),
        _com_section(planning, smoke),
    ]
