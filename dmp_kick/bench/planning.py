"""In-process planning: ``plan_kick`` per method, IK per sample, ZMP QP vs kick length, COM model.

Everything runs in this process on one thread (BLAS limited to one thread by the caller), with
the COM model and the IK solver built once, as the planner node builds them.
"""

from __future__ import annotations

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
from dmp_kick.core.ik import KickIK
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.pelvis import METHODS, _build_qp, _solve_qp, plan_pelvis
from dmp_kick.core.plan import KickPlan, PlanOptions, correct_pelvis_for_com, plan_kick
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.primitive_io import load_primitive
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

    def options(self, method: str, seconds: float | None, **kwargs: object) -> PlanOptions:
        scale = 1.0 if seconds is None else seconds / self.primitive.duration
        return PlanOptions(method=method, time_scale=scale, **kwargs)

    def plan(self, ball: tuple[float, float, float], options: PlanOptions) -> KickPlan:
        return plan_kick(self.primitive, np.array(ball), options, self.model, self.ik)


def _method_row(
    planning: Planning, method: str, seconds: float | None, repeats: int
) -> tuple[Timing, int, int, str]:
    """Timing over the ball grid, the planned and refused counts and one refusal reason."""
    options = planning.options(method, seconds)
    balls = itertools.cycle(BALL_GRID)
    outcome = {"planned": 0, "refused": 0}
    reason = ""

    def call() -> None:
        nonlocal reason
        try:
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
        planning.plan(ball, options)
    profiler.disable()
    return profile_rows(profiler, calls, 12)


def _planning_section(planning: Planning, smoke: bool) -> Section:
    section = Section("planning", "Full planning in-process: ball pose → joint trajectory")
    section.add(
        "`plan_kick` (foot DMP through the contact point, ZMP pelvis, COM correction, IK with"
        " the pinocchio check of every sample) at 100 Hz, cycling over"
        f" {len(BALL_GRID)} right-kick balls, x 0.17-0.19 m, y −0.06 to −0.045 m (base_footprint)."
        f" The shipped kick lasts"
        f" {planning.primitive.duration:.3f} s; the {KICK_SECONDS} s kick uses"
        f" `PlanOptions(time_scale={KICK_SECONDS}/primitive.duration)`. `paper` (eq. 8-9 as"
        " printed) runs the inverted pendulum in its unstable direction: the pelvis diverges,"
        " and `plan_kick` refuses the plan (`KickUnreachable`) once the IK finds it out of"
        " reach, so its time is the time up to that refusal.",
        "",
    )
    rows = []
    refusals: dict[str, str] = {}
    for method, seconds in itertools.product(METHODS, (KICK_SECONDS, None)):
        long = method == "qp" and seconds == KICK_SECONDS
        repeats = 1 if smoke else (500 if long else 200)
        timing, planned, refused, reason = _method_row(planning, method, seconds, repeats)
        label = f"{KICK_SECONDS} s" if seconds else f"{planning.primitive.duration:.3f} s (shipped)"
        result = f"{planned} planned" if not refused else f"{planned} planned, {refused} refused"
        rows.append([method, label, format_stats(timing.wall), format_stats(timing.cpu), result])
        if seconds == KICK_SECONDS:
            met = timing.wall.median <= MEDIAN_TARGET and timing.wall.p99 <= P99_TARGET
            what = "planned" if not refused else ("refused" if not planned else "mixed")
            section.checks.append(
                Check(
                    f"plan_kick {method}, {KICK_SECONDS} s kick ({what})",
                    f"median {1e3 * timing.wall.median:.2f} ms, p99 {1e3 * timing.wall.p99:.2f} ms",
                    "median ≤ 5 ms, p99 ≤ 10 ms",
                    met,
                )
            )
        if refused:
            refusals.setdefault(method, reason)
    section.table(["method", "kick", "wall ms", "CPU ms", "outcome"], rows)
    for method, reason in refusals.items():
        section.add(f'`{method}` refused, as `plan_kick` words it: "{reason[:300]}"', "")

    options = planning.options("qp", KICK_SECONDS)
    section.add(
        f"Profile of `plan_kick` (qp, {KICK_SECONDS} s), cProfile over"
        f" {1 if smoke else 200} plans, per plan; cProfile's own overhead inflates every"
        " number, the ranking is what counts:",
        "",
    )
    section.table(
        ["function (own time)", "calls", "own ms", "cumulative ms"],
        _profile(planning, options, 1 if smoke else 200),
    )
    section.add(
        "What was optimised (commit 809cfe2, `dmp_kick/core/ik.py`; results unchanged: joint"
        " angles, the COM-corrected pelvis and the FK position error bit for bit, the tilt angle"
        " to rounding). The profile before it was led by `KickIK.to_configuration` (a Python"
        " loop over 26 joints per sample, ~30 000 calls per 50 plans), `_fk_errors` (per sample"
        " `framesForwardKinematics` of all 62 frames, two SE3 inverses/products, two `log3` and"
        " four norms in Python) and `center_of_mass` (re-reading the constant root inertia per"
        " sample). Now the configurations of all samples are one fancy-indexed assignment,"
        " pinocchio computes the joint placements and only the two sole frames per sample, the"
        " frame algebra, errors and rotation angles are vectorised over the samples, the root"
        " body's COM share is read once, and the joint-limit scan is one comparison over the"
        " whole (T, 26) array. Measured interleaved on this machine with the old and the new"
        " `ik.py` (200 runs each, CPU medians, load average about 8), 151-sample qp kick:",
        "",
    )
    section.table(
        ["", "before", "after"],
        [
            ["`KickIK.solve(verify=True)`", "2.91 ms", "0.66 ms"],
            ["`KickIK.com_in_support_frame`", "1.36 ms", "0.24 ms"],
            ["`correct_pelvis_for_com` (3 iterations)", "5.19 ms", "1.43 ms"],
            ["`plan_kick` qp, 1.5 s kick", "10.85 ms", "4.68 ms"],
        ],
    )
    section.add(
        "The pinocchio check still runs on every sample (forward kinematics of the whole model"
        " per sample); `correct_pelvis_for_com` in `plan.py` needed no change once the COM it"
        " calls was fast. What remains is spread over the DMP rollouts, the ZMP bounds, the QP"
        " and the three COM-correction passes (each an IK solve and a pinocchio COM per"
        " sample)."
    )
    return section


def _ik_section(planning: Planning, smoke: bool) -> Section:
    section = Section("ik", "IK cost per sample")
    plan = planning.plan(BALL_GRID[4], planning.options("qp", KICK_SECONDS))
    samples = len(plan.times)
    repeats = 1 if smoke else 300
    rows = []
    variants = (("closed-form legs + limit scan", False), ("with pinocchio FK check", True))
    for label, verify in variants:
        timing = repeat(
            lambda v=verify: planning.ik.solve(plan.pelvis, plan.foot, verify=v), repeats
        )
        rows.append(
            [
                f"`KickIK.solve` {label}",
                format_stats(timing.wall.scaled(1 / samples), "µs"),
                format_stats(timing.cpu.scaled(1 / samples), "µs"),
                format_stats(timing.wall),
            ]
        )
    solution = planning.ik.solve(plan.pelvis, plan.foot, verify=False)
    com = repeat(lambda: planning.ik.com_in_support_frame(solution.positions, plan.pelvis), repeats)
    rows.append(
        [
            "pinocchio whole-body COM (`com_in_support_frame`)",
            format_stats(com.wall.scaled(1 / samples), "µs"),
            format_stats(com.cpu.scaled(1 / samples), "µs"),
            format_stats(com.wall),
        ]
    )
    iterations = PlanOptions().com_correction_iterations
    correction = repeat(
        lambda: correct_pelvis_for_com(
            planning.ik, plan.pelvis, plan.foot, planning.model, iterations
        ),
        repeats,
    )
    rows.append(
        [
            f"`correct_pelvis_for_com` ({iterations} iterations)",
            format_stats(correction.wall.scaled(1 / samples), "µs"),
            format_stats(correction.cpu.scaled(1 / samples), "µs"),
            format_stats(correction.wall),
        ]
    )
    section.add(
        f"The qp plan of the {KICK_SECONDS} s kick ({samples} samples); per-sample figures are"
        " the call's time divided by the samples.",
        "",
    )
    section.table(["operation", "wall µs/sample", "CPU µs/sample", "wall ms/call"], rows)
    section.checks.append(
        Check(
            "IK per sample (with pinocchio check)",
            rows[1][1].split(" / ")[1] + " µs median",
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
        options = planning.options("qp", seconds, verify_ik=False, com_correction=False)
        plan = planning.plan(BALL_GRID[4], options)
        inputs = (
            options.dt,
            plan.foot,
            plan.foot_acceleration,
            plan.pelvis_pattern,
            planning.model,
            plan.zmp_lower,
            plan.zmp_upper,
        )
        start = (np.array(PELVIS_REST)[:2], np.zeros(2))
        whole = repeat(
            lambda i=inputs: plan_pelvis(
                *i, start_position=np.array(PELVIS_REST), start_velocity=np.zeros(3)
            ),
            repeats,
        )
        qp, _ = _build_qp(*inputs, *start, 0.05)
        solve = repeat(lambda q=qp, dt=options.dt: _solve_qp(q, dt), repeats)
        samples = len(plan.times)
        medians.append((samples, solve.wall.median))
        rows.append(
            [
                f"{seconds:g} s",
                str(samples),
                format_stats(solve.wall),
                f"{1e6 * solve.wall.median / samples:.2f}",
                format_stats(whole.wall),
            ]
        )
    section.add(
        "The qp pelvis plan of the same ball with the kick stretched by `time_scale` (100 Hz)."
        " `_solve_qp` is the solver alone (PDAS on the banded KKT system, interior point as the"
        " fallback); `plan_pelvis` adds building the QP and the reported ZMP.",
        "",
    )
    section.table(
        ["kick", "samples", "QP solve wall ms", "solve µs/sample (median)", "plan_pelvis wall ms"],
        rows,
    )
    (first_n, first_t), (last_n, last_t) = medians[0], medians[-1]
    growth = last_t / first_t
    section.add(
        f"From {first_n} to {last_n} samples ({last_n / first_n:.1f}×) the solve time grows"
        f" {growth:.1f}×: at most linear in the samples (banded factorisations, O(T) per"
        " iteration; at short kicks numpy's per-call overhead dominates)."
    )
    section.checks.append(
        Check(
            f"ZMP QP solve, {lengths[0]:g} s → {lengths[-1]:g} s kick",
            f"{1e3 * first_t:.2f} → {1e3 * last_t:.2f} ms median ({growth:.1f}× for"
            f" {last_n / first_n:.1f}× samples)",
            "show the scaling (none given); expected ≤ linear",
            growth <= 1.1 * last_n / first_n,
        )
    )
    return section


def _com_section(planning: Planning, smoke: bool) -> Section:
    section = Section("com", "COM model evaluation")
    plan = planning.plan(BALL_GRID[4], planning.options("qp", KICK_SECONDS))
    samples = len(plan.times)
    repeats = 1 if smoke else 2000
    model = planning.model
    pelvis, foot = plan.pelvis[:, :2], plan.foot[:, :2]
    pelvis_acc, foot_acc = plan.pelvis_acceleration[:, :2], plan.foot_acceleration[:, :2]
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
        "`ComModel.com` (eq. 4) and `ComModel.zmp` (eq. 5) on the qp plan's pelvis and foot;"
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
