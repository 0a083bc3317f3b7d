"""Servo torque saturation of straight kicks over the straight workspace, in MuJoCo.

``straight`` (the default): 12 balls (x 0.15, 0.17, 0.19 m, |y| 0.03, 0.065 m in
``base_footprint``, either foot) x the rest distances 1 m, 2 m and the largest the plan serves
from the ball (:func:`~dmp_kick.report.evaluation.largest_distance`); ``longest``: the largest
distance alone from 6 balls near x 0.15, |y| 0.06, where the fastest kicks (about 1.45-1.5 m/s)
start. Each kick is planned with the shipped primitive, distance calibration and workspace map
(``qp``), run by :func:`~dmp_kick.sim.kick_run.execute_plan` and judged by
:func:`~dmp_kick.sim.kick_run.kick_outcome`; balance gains can be overridden, to compare
settings (docs/MODEL.md quotes runs)::

    python -m dmp_kick.report.saturation_sweep --out saturation.json \\
        [--balls longest] [--gain ankle_torque_ff=1.0] [--processes 2]
    python -m dmp_kick.report.saturation_sweep --trace 0.17 -0.05 2.0 LAnklePitch [--gain ...]

It prints one line per kick (success, the share of the kick a servo spent at its torque limit
and which, the share in which one was there through a whole control period, the CoP share, the
distance reached, and the largest share of a servo's effort the plan itself asks in single
support, by inverse dynamics: core/joint_torque.py), then a summary and the control periods at
the limit by servo role (support or kicking leg), before the planned contact and from it on.
The JSON holds the rows. ``--trace`` follows one servo through
one kick instead, period by period (:func:`trace`).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import multiprocessing
from collections import Counter
from collections.abc import Sequence
from functools import cache

import mujoco
import numpy as np

from dmp_kick.core.balance import BalanceGains, support_schedule, torso_pitch_roll
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.ik import KickIK
from dmp_kick.core.joint_torque import SupportDynamics, effort_share
from dmp_kick.core.plan import KickPlan, KickPlanner, PlanOptions
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.kick_data import load_kick_data
from dmp_kick.model.nao_table import BALL_RADIUS, COUPLED_JOINTS, joint, joint_names
from dmp_kick.report.evaluation import largest_distance
from dmp_kick.resources import default_primitive_file
from dmp_kick.sim.kick_run import SATURATED_LOAD, execute_plan, kick_outcome
from dmp_kick.sim.world import NaoWorld

BALL_SETS = {
    "straight": tuple(
        (x, side * y) for x in (0.15, 0.17, 0.19) for y in (0.03, 0.065) for side in (-1, 1)
    ),
    "longest": tuple(
        (x, side * y) for x, y in ((0.15, 0.05), (0.155, 0.06), (0.16, 0.055)) for side in (-1, 1)
    ),
}
#: m, the distances asked besides the largest, per ball set.
DISTANCES = {"straight": (1.0, 2.0), "longest": ()}
#: s: the ball's roll after the kick; with the hand-off to the ball alone it reaches its rest.
ROLL_TIME = 12.0


class _SubstepLoads(NaoWorld):
    """The scene, counting per control period the physics steps (``SimParameters.timestep``)
    each servo spends at its torque limit: ``KickRecord.saturated`` looks at the first one,
    right after the period's new target, a step of up to q̇ · 10 ms beyond the last."""

    def __init__(self) -> None:
        super().__init__()
        self.substeps_at_limit: list[np.ndarray] = []
        self._limit = SATURATED_LOAD * self.model.actuator_forcerange[:, 1]

    def step(self, periods: int = 1) -> None:
        for _ in range(periods):
            count = np.zeros(self.model.nu, dtype=int)
            for _ in range(self.physics_steps_per_period):
                mujoco.mj_step(self.model, self.data)
                count += np.abs(self.data.actuator_force) >= self._limit
            self.substeps_at_limit.append(count)
        self._stale = True


@cache
def _planner() -> KickPlanner:
    primitive = load_primitive(default_primitive_file())
    data = load_kick_data(primitive)
    return KickPlanner(primitive, calibration=data.calibration, workspace_map=data.workspace_map)


@cache
def _dynamics() -> SupportDynamics:
    return SupportDynamics()


def largest(ball: tuple[float, float]) -> float | None:
    """The longest straight kick (m) the evaluation's rule serves from ``ball``."""
    planner = _planner()
    assert planner.calibration is not None
    model, _ = calibrated_com_model()
    return largest_distance(
        planner.primitive,
        planner.calibration,
        planner.workspace_map,
        ball,
        model,
        KickIK("right"),
    )


def plan_effort_share(plan: KickPlan) -> dict[str, float]:
    """Each servo's largest |torque| / effort that ``plan`` asks in single support, by
    inverse dynamics with the support sole fixed (core/joint_torque.py): the plan's own need,
    before any feedback, with the arms where the plan holds them."""
    columns = [plan.joint_names.index(n) for n in joint_names()]
    dt = float(plan.times[1] - plan.times[0])
    support = "left" if plan.kick_side == "right" else "right"
    torques = _dynamics().torques(plan.joint_positions[:, columns], dt, support)
    single = support_schedule(plan.foot[:, 2], dt, PlanOptions().lift_height) >= 1.0
    shares = effort_share(torques.joints)[single].max(axis=0)
    return {name: float(share) for name, share in zip(joint_names(), shares, strict=True)}


def run_kick(ball: tuple[float, float], distance: float, gains: BalanceGains) -> dict[str, object]:
    """One kick's row: the task, then the outcome's numbers and success, or the refusal."""
    row: dict[str, object] = {"ball": list(ball), "distance": distance}
    try:
        plan = _planner().plan(np.array([*ball, BALL_RADIUS]), target=(ball[0] + distance, ball[1]))
    except ValueError as error:
        return row | {"refused": str(error)}
    world = _SubstepLoads()
    record = execute_plan(world, plan, gains, roll_time=ROLL_TIME)
    outcome = kick_outcome(record, plan).as_dict()
    # Control periods at the torque limit per servo, before and from the planned contact on.
    periods: dict[str, list[int]] = {}
    for k, names in enumerate(record.saturated[: record.kick_end_index]):
        for name in names:
            periods.setdefault(name, [0, 0])[int(k >= plan.contact_index)] += 1
    # The kick's periods are the last ones the loop stepped (the settling came before them).
    counts = np.array(world.substeps_at_limit[-len(record.times) :][: record.kick_end_index])
    whole = np.sum(counts == world.physics_steps_per_period, axis=0)
    actuators = [world.model.actuator(i).name for i in range(world.model.nu)]
    held = {name: int(n) for name, n in zip(actuators, whole, strict=True) if n}
    return row | {
        "kick_side": plan.kick_side,
        "contact_speed": plan.contact_speed,
        "kick_periods": record.kick_end_index,
        "saturated_periods": periods,
        #: periods in which the servo was at its limit for every physics step, not only after
        #: the new target
        "held_periods": held,
        "held_saturation": max(held.values(), default=0) / record.kick_end_index,
        "plan_effort_share": plan_effort_share(plan),
        **{name: np.asarray(value).item() for name, value in outcome.items()},
    }


def trace(
    ball: tuple[float, float], distance: float, servo: str, gains: BalanceGains
) -> list[dict[str, float]]:
    """One kick's ``servo``, per control period of the kick: what it was asked, at the end of
    the period with the period's command (N m: kp (target - q) - kv q̇, before the limit) and
    what the plan needs of it (its RNEA torque, :func:`plan_effort_share`'s); its target's
    offset from the planned angle (rad), split into the support ankle's torque feed-forward
    and the rest (the balance feedback); the tracking error target - q (rad); the single-support
    weight and the torso's pitch (rad)."""
    planner = _planner()
    plan = planner.plan(np.array([*ball, BALL_RADIUS]), target=(ball[0] + distance, ball[1]))
    names = joint_names()
    dt = float(plan.times[1] - plan.times[0])
    support = "left" if plan.kick_side == "right" else "right"
    joints = plan.joint_positions[:, [plan.joint_names.index(n) for n in names]]
    weights = support_schedule(plan.foot[:, 2], dt, PlanOptions().lift_height)
    axis = {"Pitch": 0, "Roll": 1}.get(servo[len("LAnkle") :])
    offsets = LegKinematics().ankle_feedforward(joints, dt, support, weights, gains.ankle_torque_ff)
    support_ankle = servo[0] == support[0].upper() and servo[1:6] == "Ankle"
    need = _dynamics().torques(joints, dt, support).joints[:, names.index(servo)]
    planned = joints[:, names.index(servo)]
    world = NaoWorld()
    actuator = world.model.actuator(COUPLED_JOINTS.get(servo, servo)).id
    kp = float(world.model.actuator_gainprm[actuator, 0])
    kv = -float(world.model.actuator_biasprm[actuator, 2])
    rows: list[dict[str, float]] = []

    def measure(k: int) -> None:
        if not 1 <= k <= len(plan.times):
            return
        period = k - 1  # its command has been held for the period just simulated
        q = world.joint_positions([servo])[servo]
        rate = world.joint_velocities([servo])[servo]
        target = world.targets()[servo]
        feedforward = float(offsets[period, axis]) if support_ankle and axis is not None else 0.0
        rows.append(
            {
                "time": period * dt,
                "weight": float(weights[period]),
                "demanded": kp * (target - q) - kv * rate,
                "planned_torque": float(need[period]),
                "feedforward": feedforward,
                "feedback": target - float(planned[period]) - feedforward,
                "error": target - q,
                "torso_pitch": torso_pitch_roll(world.torso_pose().rotation)[0],
            }
        )

    execute_plan(world, plan, gains, roll_time=0.0, after_time=0.02, on_period=measure)
    return rows


def _print_trace(rows: Sequence[dict[str, float]], servo: str) -> None:
    limit = joint(servo).effort
    print(
        f"{servo} (effort {limit:.2f} N m): t (s), weight, demanded and planned torque (N m),"
        " target offset: feed-forward, feedback (mrad), target - q (mrad), torso pitch (mrad)"
    )
    for row in rows:
        mark = " at the limit" if abs(row["demanded"]) >= SATURATED_LOAD * limit else ""
        print(
            f"{row['time']:.2f}  {row['weight']:.2f}  {row['demanded']:6.2f}"
            f"  {row['planned_torque']:6.2f}  {1e3 * row['feedforward']:6.1f}"
            f"  {1e3 * row['feedback']:6.1f}  {1e3 * row['error']:6.1f}"
            f"  {1e3 * row['torso_pitch']:6.1f}{mark}"
        )


def _largest(ball: tuple[float, float]) -> float | None:
    return largest(ball)


def _run(task: tuple[tuple[float, float], float, BalanceGains]) -> dict[str, object]:
    return run_kick(*task)


def summary(rows: Sequence[dict]) -> dict[str, float]:
    served = [row for row in rows if "refused" not in row]
    saturation = [row["servo_saturation"] for row in served]
    return {
        "kicks": len(rows),
        "served": len(served),
        "success": sum(bool(row["success"]) for row in served),
        "saturated_kicks": sum(share > 0.0 for share in saturation),
        "saturation_median": float(np.median(saturation)) if served else np.nan,
        "saturation_max": float(max(saturation, default=np.nan)),
        "held_median": float(np.median([row["held_saturation"] for row in served]))
        if served
        else np.nan,
        "held_max": float(max((row["held_saturation"] for row in served), default=np.nan)),
        "cop_share_min": float(min((row["cop_share_inside"] for row in served), default=np.nan)),
    }


def periods_by_role(rows: Sequence[dict]) -> Counter[tuple[str, str]]:
    """Control periods at the torque limit over ``rows`` by (servo role, phase): the role is
    "support" or "kicking" and the joint without its side, the phase "before" the planned
    contact or "after" it."""
    counts: Counter[tuple[str, str]] = Counter()
    for row in rows:
        kicking = row.get("kick_side", "")[:1].upper()
        for name, (before, after) in row.get("saturated_periods", {}).items():
            role = f"{'kicking' if name[0] == kicking else 'support'} {name[1:]}"
            counts[(role, "before")] += before
            counts[(role, "after")] += after
    return counts


def _peak(shares: dict[str, float], skip: str = "HipRoll") -> str:
    """The largest of ``shares`` but the hip rolls' (the feedback's arm counterbalance, not
    part of the plan, takes load off the support hip roll), with theirs after it."""
    name = max((n for n in shares if not n.endswith(skip)), key=shares.__getitem__)
    roll = max(v for n, v in shares.items() if n.endswith(skip))
    return f"{shares[name]:.2f} ({name}); HipRoll {roll:.2f}"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", help="JSON file of the rows (the sweep)")
    parser.add_argument(
        "--trace",
        nargs=4,
        metavar=("X", "Y", "DISTANCE", "SERVO"),
        help="follow one servo through one kick instead of the sweep",
    )
    parser.add_argument("--balls", choices=sorted(BALL_SETS), default="straight")
    parser.add_argument(
        "--gain", action="append", default=[], help="a BalanceGains field, name=value"
    )
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args(argv)
    overrides = {name: float(value) for name, value in (g.split("=", 1) for g in args.gain)}
    gains = dataclasses.replace(BalanceGains(), **overrides)
    if args.trace is not None:
        x, y, distance, servo = args.trace
        _print_trace(trace((float(x), float(y)), float(distance), servo, gains), servo)
        return 0
    if args.out is None:
        parser.error("--out is needed for the sweep")
    balls = BALL_SETS[args.balls]
    with multiprocessing.get_context("spawn").Pool(args.processes) as pool:
        longest = pool.map(_largest, balls)
        tasks = [
            (ball, distance, gains)
            for ball, most in zip(balls, longest, strict=True)
            for distance in (*DISTANCES[args.balls], *([] if most is None else [most]))
        ]
        rows = pool.map(_run, tasks, chunksize=1)
    with open(args.out, "w") as stream:
        json.dump({"gains": dataclasses.asdict(gains), "rows": rows}, stream, indent=1)
    print(
        "ball x, y (m)   distance  success  saturated (servo) whole period  CoP share  reached (m)"
        "  plan's peak effort share (servo)"
    )
    for row in rows:
        ball = f"{row['ball'][0]:.3f} {row['ball'][1]:+.3f}"
        if "refused" in row:
            print(f"{ball}  {row['distance']:5.2f}  refused: {row['refused'][:60]}")
            continue
        print(
            f"{ball}   {row['distance']:5.2f}  {'yes' if row['success'] else 'NO ':7s}"
            f"  {row['servo_saturation']:5.1%} ({row['saturated_servo'] or '-':13s})"
            f" {row['held_saturation']:5.1%}"
            f"  {row['cop_share_inside']:.3f}      {row['ball_travel']:.2f}"
            f"        {_peak(row['plan_effort_share'])}"
        )
    line = summary(rows)
    print(
        f"{line['success']}/{line['served']} served kicks successful ({line['kicks']} asked);"
        f" a servo saturated in {line['saturated_kicks']}, share median"
        f" {line['saturation_median']:.1%}, max {line['saturation_max']:.1%} (through a whole"
        f" period: median {line['held_median']:.1%}, max {line['held_max']:.1%});"
        f" CoP share min {line['cop_share_min']:.3f}"
    )
    periods = sum(row.get("kick_periods", 0) for row in rows)
    print(f"control periods at the torque limit, of {periods} kick periods:")
    for (role, phase), count in periods_by_role(rows).most_common():
        if count:
            print(f"  {role:20s} {phase} the planned contact: {count}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
