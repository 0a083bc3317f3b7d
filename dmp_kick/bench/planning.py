"""In-process planning: ``plan_kick`` per method, IK per sample, ZMP QP vs kick length, COM model.

Everything runs in this process on one thread (BLAS limited to one thread by the caller), with
the COM model and the IK solver built once, as the planner node builds them.
"""

from __future__ import annotations

import contextlib
import cProfile
import itertools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import Timing, format_stats, profile_rows, repeat
from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.demonstration import PELVIS_REST
from dmp_kick.core.ik import KickIK, _rotation_y, _rotation_z
from dmp_kick.core.kick_geometry import BallRefused, kick_target
from dmp_kick.core.pelvis import METHODS, PelvisPlan, _build_qp, _pdas, _solve_qp, plan_pelvis
from dmp_kick.core.plan import (
    KickPlan,
    PlanOptions,
    _foot_trajectory,
    _pelvis_pattern,
    correct_pelvis_for_com,
    plan_kick,
)
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.support import zmp_bounds
from dmp_kick.model.nao_table import sole_hull
from dmp_kick.nodes.collection import collection_paused
from dmp_kick.resources import default_primitive_file

Array = NDArray[np.float64]

KICK_SECONDS = 1.5
MEDIAN_TARGET = 0.005  # s
P99_TARGET = 0.010  # s
QP_LENGTHS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0)  # s
#: Right-kick balls (base_footprint, m) that the qp and none methods plan for both kick
#: lengths (much of the workspace box's outer y side is refused as out of reach); the timing
#: cycles over them.
BALL_GRID = tuple(
    (x, y, 0.05) for x, y in itertools.product((0.17, 0.18, 0.19), (-0.06, -0.05, -0.045))
)


@dataclass
class Planning:
    primitive: KickPrimitive
    model: ComModel
    ik: KickIK

    @classmethod
    def load(cls) -> Planning:
        return cls(load_primitive(default_primitive_file()), calibrated_com_model()[0], KickIK())

    def options(self, method: str, seconds: float | None) -> PlanOptions:
        """Default options but the method, and the time scale for ``seconds`` (None: shipped)."""
        scale = 1.0 if seconds is None else seconds / self.primitive.duration
        return PlanOptions(method=method, time_scale=scale)

    def plan(self, ball: tuple[float, float, float], options: PlanOptions) -> KickPlan:
        return plan_kick(self.primitive, np.array(ball), options, self.model, self.ik)

    def seconds(self, seconds: float | None) -> str:
        if seconds is None:
            return f"{self.primitive.duration:g} s (shipped)"
        return f"{seconds:g} s"


@dataclass(frozen=True)
class PelvisProblem:
    """What ``plan_kick`` hands ``plan_pelvis``: foot DMP, pelvis pattern, eq. 6 bounds."""

    dt: float
    foot: Array
    foot_acceleration: Array
    pattern: Array
    lower: Array
    upper: Array
    model: ComModel

    @classmethod
    def build(
        cls, planning: Planning, ball: tuple[float, float, float], seconds: float
    ) -> PelvisProblem:
        """``plan_kick``'s steps before the pelvis plan, repeated here so that the QP, IK and COM
        can be timed on kicks that ``plan_kick`` refuses at its end (a joint too fast)."""
        # The time scale goes to the DMPs directly: PlanOptions keeps it ≥ 0.25, and a 0.5 s
        # kick of a primitive longer than 2 s is below that.
        options = PlanOptions(method="qp")
        target = kick_target(np.array(ball), options.kick_foot, options.workspace)
        contact = target.ball_in_support + np.array(options.contact_offset)
        foot, _, foot_acceleration, _ = _foot_trajectory(
            planning.primitive, contact, options.dt, seconds / planning.primitive.duration
        )
        lower, upper = zmp_bounds(
            foot[:, 2],
            np.array(sole_hull("left")),
            np.array(sole_hull("right")),
            foot[:, :2],
            options.zmp_margin,
            lift_height=options.lift_height,
        )
        pattern = _pelvis_pattern(planning.primitive, len(foot), options.dt)
        return cls(options.dt, foot, foot_acceleration, pattern, lower, upper, planning.model)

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
    """A few words for a ``plan_kick`` refusal message."""
    if "rad/s" in reason:
        return "a joint too fast"
    if "ZMP bounds" in reason:
        return "infeasible ZMP"
    return "out of reach or beyond joint limits"


def _method_row(
    planning: Planning, method: str, seconds: float | None, repeats: int, paused: bool
) -> tuple[Timing, int, int, str]:
    """Timing over the ball grid, the planned and refused counts and one refusal reason; with
    ``paused``, each plan runs with the garbage collector paused, as the planner node runs it."""
    options = planning.options(method, seconds)
    balls = itertools.cycle(BALL_GRID)
    outcome = {"planned": 0, "refused": 0}
    reason = ""

    def call() -> None:
        nonlocal reason
        try:
            with collection_paused() if paused else contextlib.nullcontext():
                planning.plan(next(balls), options)
            outcome["planned"] += 1
        except BallRefused as error:  # KickUnreachable: a diverged or unreachable plan
            outcome["refused"] += 1
            reason = str(error)

    timing = repeat(call, repeats, warmup=0)
    return timing, outcome["planned"], outcome["refused"], reason


def _profile(planning: Planning, options: PlanOptions, calls: int) -> list[list[str]]:
    """cProfile of ``calls`` plans of one ball: the functions with the most own time, per plan."""
    ball = BALL_GRID[4]
    profiler = cProfile.Profile()
    profiler.enable()
    for _ in range(calls):
        # A refusal comes at the end, after all the work the profile is about.
        with contextlib.suppress(BallRefused):
            planning.plan(ball, options)
    profiler.disable()
    return profile_rows(profiler, calls, 12)


def _planning_section(planning: Planning, smoke: bool) -> Section:
    section = Section("planning", "Full planning in-process: ball pose → joint trajectory")
    section.add(
        "`plan_kick` (foot DMP through the contact point, ZMP pelvis, COM correction, IK with"
        " the pinocchio check of every sample, joint-speed check) at 100 Hz, cycling over"
        f" {len(BALL_GRID)} right-kick balls, x 0.17-0.19 m, y −0.06 to −0.045 m"
        f" (base_footprint). The shipped kick lasts {planning.primitive.duration:g} s; the"
        f" {KICK_SECONDS} s kick uses `PlanOptions(time_scale={KICK_SECONDS}/primitive.duration)`."
        " Both are reported. A refused plan is timed up to the refusal: `plan_kick` raises"
        " `KickUnreachable` only at its end, after the IK (limits and reach) and the joint-speed"
        " check, so a refusal costs the whole planning. `paper` (eq. 8-9 as printed) runs the"
        " inverted pendulum in its unstable direction: its pelvis diverges and the IK finds it"
        " out of reach, always. The planner node plans and publishes with Python's garbage"
        " collector paused (`dmp_kick/nodes/collection.py`), and so are the timed plans, the"
        " targets' columns; the next column is the same plans with the collector running: a"
        " collection that starts inside a plan lands in the tail.",
        "",
    )
    rows = []
    refusals: dict[tuple[str, str], str] = {}
    missed: list[tuple[str, float | None]] = []
    for method, seconds in itertools.product(METHODS, (KICK_SECONDS, None)):
        long = method == "qp" and seconds == KICK_SECONDS
        repeats = 1 if smoke else (500 if long else 200)
        timing, planned, refused, reason = _method_row(planning, method, seconds, repeats, True)
        collecting = _method_row(planning, method, seconds, repeats, False)[0]
        label = planning.seconds(seconds)
        result = f"{planned} planned" if not refused else f"{planned} planned, {refused} refused"
        rows.append(
            [
                method,
                label,
                format_stats(timing.wall),
                format_stats(timing.cpu),
                format_stats(collecting.wall),
                result,
            ]
        )
        if refused:
            refusals.setdefault((method, label), reason)
        what = "planned" if not refused else f"refused: {_refusal_kind(reason)}"
        if planned and refused:
            what = f"{planned} planned, {refused} refused"
        met = timing.wall.median <= MEDIAN_TARGET and timing.wall.p99 <= P99_TARGET
        if not met:
            missed.append((method, seconds))
        section.checks.append(
            Check(
                f"plan_kick {method}, {label} kick ({what})",
                f"median {1e3 * timing.wall.median:.2f} ms, p99 {1e3 * timing.wall.p99:.2f} ms",
                "median ≤ 5 ms, p99 ≤ 10 ms",
                met,
            )
        )
    section.table(
        ["method", "kick", "wall ms", "CPU ms", "wall ms, collector running", "outcome"], rows
    )
    for (method, label), reason in refusals.items():
        section.add(f'`{method}`, {label}: "{reason[:240]}"', "")

    # The qp profile always; the profile of every other method and length that missed.
    profiled = [("qp", KICK_SECONDS)] + [
        (method, seconds) for method, seconds in missed if (method, seconds) != ("qp", KICK_SECONDS)
    ]
    for method, seconds in profiled:
        section.add(
            f"Profile of `plan_kick` ({method}, {planning.seconds(seconds)}), cProfile over"
            f" {1 if smoke else 200} plans, per plan; cProfile's own overhead inflates every"
            " number, the ranking is what counts:",
            "",
        )
        section.table(
            ["function (own time)", "calls", "own ms", "cumulative ms"],
            _profile(planning, planning.options(method, seconds), 1 if smoke else 200),
        )
    section.add(
        "What was optimised, in `dmp_kick/core/ik.py` and `correct_pelvis_for_com`"
        " (`plan.py`), with results unchanged (joint angles, the COM-corrected pelvis, the FK"
        " position error and every refusal message bit for bit, the tilt angle to rounding):",
        "",
        "1. Commit 809cfe2. The profile was led by `KickIK.to_configuration` (a Python loop over"
        " 26 joints per sample, ~30 000 calls per 50 plans), `_fk_errors` (per sample"
        " `framesForwardKinematics` of all 62 frames, two SE3 inverses and products, two `log3`"
        " and four norms in Python) and `center_of_mass` (re-reading the constant root inertia"
        " per sample). Now all samples' configurations are one fancy-indexed assignment,"
        " pinocchio computes the joint placements and just the two sole frames per sample, the"
        " frame algebra, errors and rotation angles are vectorised over the samples, the root"
        " body's COM share is read once, and the joint-limit scan is one comparison over the"
        " (T, 26) array.",
        "2. Commit e45768d (the change was taken into another session's snapshot commit). A"
        " `paper` plan diverges, and each of the four IK solves per plan listed ~350"
        " joint-limit violations one Python object at a time, which led its profile. The COM"
        " correction now takes the joint angles alone (`KickIK.joint_angles`: no limit scan, no"
        " report), and the violations are gathered with numpy and converted in bulk.",
        "3. After the table below: the COM and the FK check run on a pinocchio model with only"
        " the twelve leg joints free, arms and head fused into the torso at StandInit (the"
        " upper body stays erect), half the joints per sample; its COM is the 26-joint model's"
        " to 1e-12 m (test_ik.py), so the plans are the earlier ones to rounding.",
        "",
        "Measured with the rest of the code as it is now and the files of each step swapped"
        f" in (the {KICK_SECONDS} s kick, 151 samples; CPU medians of 200 runs, the lower of two"
        " rounds; the shared machine was at a load average of 3-5):",
        "",
    )
    section.table(
        ["", "before 809cfe2", "after 809cfe2", "after e45768d"],
        [
            ["`KickIK.solve(verify=True)`", "2.84 ms", "0.52 ms", "0.53 ms"],
            ["`KickIK.com_in_support_frame`", "1.37 ms", "0.23 ms", "0.23 ms"],
            ["`correct_pelvis_for_com` (3 iterations)", "4.76 ms", "1.11 ms", "1.06 ms"],
            ["`plan_kick` qp (to its joint-speed refusal)", "9.89 ms", "3.75 ms", "3.81 ms"],
            ["`plan_kick` paper (to its reach refusal)", "10.96 ms", "4.98 ms", "4.25 ms"],
        ],
    )
    section.add(
        "The pinocchio check still runs on every sample (forward kinematics of the leg model"
        " per sample). What remains is spread over the DMP rollouts, the ZMP bounds, the QP and"
        " the three COM-correction passes (each an IK solve and a pinocchio COM per sample)."
        " A diverged `paper` plan of the longer shipped kick also pays for its refusal"
        " message: ~900 `LimitViolation` objects and the search for the worst one"
        " (`IKReport.describe`); making that cheaper would change the report's data layout that"
        " the nodes and tests read, so it was left as it is."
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
        whole = repeat(problem.plan_pelvis, repeats)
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
    pdas = [(n, t) for (n, t), row in zip(medians, rows, strict=True) if row[2] == "PDAS"]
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
        _planning_section(planning, smoke),
        _ik_section(planning, smoke),
        _qp_section(planning, smoke),
        _com_section(planning, smoke),
    ]
