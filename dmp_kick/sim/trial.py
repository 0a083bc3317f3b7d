"""One kick of the robustness study, described whole, so it can be written out and rerun alone.

A :class:`KickTrial` is the ball where it really lies, the pelvis method, the simulated robot
(:class:`~dmp_kick.sim.randomize.RobotSample`, with the planner's ball error), and optionally a
push on the torso (:class:`Push`) or a ball that moves after the plan (:class:`BallMove`).
:func:`run_trial` plans it with the planner's nominal model and runs it in a
:class:`~dmp_kick.sim.randomize.RandomizedWorld` (``execute_plan`` + ``kick_outcome``, the
evaluation's success rule); MuJoCo is deterministic, so the same trial gives the same row.

The run stops 2 s after the kick (``execute_plan``'s ``after_time``): the success rule needs
the ball to have travelled 0.3 m, which a default 2 m kick does within 0.4 s, not the ball's
rest point. A moved ball's travel is counted from where it lay before the move (≤ 3 cm of the
≥ 0.3 m asked for).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from dmp_kick.core.plan import KickPlan, KickPlanner
from dmp_kick.core.replan import Replanner, ReplanRefused
from dmp_kick.model.nao_table import BALL_RADIUS, ROOT_LINK
from dmp_kick.sim.kick_run import execute_plan, kick_outcome
from dmp_kick.sim.randomize import NOMINAL, RandomizedWorld, RobotSample

#: Push directions in the support foot's frame: front, back, and the two sides, "outward"
#: away from the kicking leg (over the support sole's outer edge), "inward" towards it.
PUSH_DIRECTIONS = ("front", "back", "outward", "inward")
#: A push lasts one control period (10 ms): its force is the impulse over that time.
PUSH_DURATION = 0.01


@dataclass(frozen=True)
class Push:
    """An impulse (N s) on the torso at a share ``instant`` in [0, 1) of single support."""

    direction: str
    impulse: float
    instant: float

    def __post_init__(self) -> None:
        if self.direction not in PUSH_DIRECTIONS:
            raise ValueError(f"push direction must be one of {PUSH_DIRECTIONS}")
        if not (0.0 <= self.instant < 1.0 and self.impulse >= 0.0):
            raise ValueError("push instant must be in [0, 1) and its impulse ≥ 0")

    def force(self, kick_side: str) -> np.ndarray:
        """The push's force (N, world = base_footprint) over its ``PUSH_DURATION``."""
        outward = 1.0 if kick_side == "right" else -1.0  # +y is away from a right kick
        unit = {
            "front": (1.0, 0.0),
            "back": (-1.0, 0.0),
            "outward": (0.0, outward),
            "inward": (0.0, -outward),
        }[self.direction]
        return np.array([*unit, 0.0]) * self.impulse / PUSH_DURATION


@dataclass(frozen=True)
class BallMove:
    """The ball moves by ``offset`` (m) at ``instant`` (s after the kick's start); the planner
    hears of it then and its new plan reaches the robot ``latency`` s later."""

    offset: tuple[float, float]
    instant: float
    latency: float = 0.05


@dataclass(frozen=True)
class KickTrial:
    ball: tuple[float, float]  # where the ball lies, base_footprint (m)
    method: str
    robot: RobotSample = NOMINAL
    push: Push | None = None
    move: BallMove | None = None
    extra: Mapping[str, Any] = field(default_factory=dict)  # the study's labels, not run

    def to_dict(self) -> dict[str, Any]:
        return {
            "ball": list(self.ball),
            "method": self.method,
            "robot": self.robot.to_dict(),
            "push": None if self.push is None else asdict(self.push),
            "move": None
            if self.move is None
            else asdict(self.move) | {"offset": list(self.move.offset)},
            "extra": dict(self.extra),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> KickTrial:
        move = data.get("move")
        return cls(
            ball=tuple(data["ball"]),
            method=data["method"],
            robot=RobotSample.from_dict(data.get("robot", {})),
            push=None if data.get("push") is None else Push(**data["push"]),
            move=None
            if move is None
            else BallMove(**(dict(move) | {"offset": tuple(move["offset"])})),
            extra=dict(data.get("extra", {})),
        )


def single_support(plan: KickPlan, lift_height: float) -> np.ndarray:
    """Indices of the plan's samples with the kicking foot lifted."""
    return np.flatnonzero(plan.foot[:, 2] > lift_height)


def run_trial(
    trial: KickTrial, world: RandomizedWorld, planner: KickPlanner, replanner: Replanner
) -> dict[str, Any]:
    """Plan and kick ``trial``; the row: planned, reason, outcome (``KickOutcome.as_dict``),
    success, and for a moved ball what the re-plan did."""
    if planner.options.method != trial.method:
        raise ValueError(f"planner plans {planner.options.method}, the trial asks {trial.method}")
    world.apply(trial.robot)
    told = np.array([*np.add(trial.ball, trial.robot.ball_noise), BALL_RADIUS])
    row: dict[str, Any] = {"planned": False, "reason": "", "outcome": None, "success": False}
    started = time.perf_counter()
    try:
        plan = planner.plan(told)
    except ValueError as error:
        row["reason"] = f"{type(error).__name__}: {error}"
        return row
    row["planning_time"] = time.perf_counter() - started
    dt = float(plan.times[1] - plan.times[0])
    torso = world.model.body(ROOT_LINK).id
    state: dict[str, Any] = {"plan": plan}
    push_at = -1
    if trial.push is not None:
        lifted = single_support(plan, planner.options.lift_height)
        push_at = int(lifted[int(trial.push.instant * len(lifted))])
        force = trial.push.force(plan.kick_side)
    move_at = -1 if trial.move is None else round(trial.move.instant / dt)
    switch_at = -1

    def on_period(k: int) -> KickPlan | None:
        nonlocal switch_at
        if push_at >= 0:
            steps = round(PUSH_DURATION / dt)
            world.data.xfrc_applied[torso, :3] = force if push_at <= k < push_at + steps else 0.0
        if k == move_at and trial.move is not None:
            moved = np.add(trial.ball, trial.move.offset)
            world.place_ball(world.ball_resting(moved))
            switch = move_at + round(trial.move.latency / dt)
            heard = np.array([*(moved + trial.robot.ball_noise), BALL_RADIUS])
            try:
                state["replanned"] = replanner.replan(state["plan"], heard, switch)
                switch_at = switch
                row["replan"] = "switched"
            except ReplanRefused as error:
                row["replan"] = f"refused: {error}"
        if k == switch_at:
            state["plan"] = state.pop("replanned")
            return state["plan"]
        return None

    true_ball = world.ball_resting(np.asarray(trial.ball, dtype=float))
    record = execute_plan(world, plan, roll_time=0.0, ball=true_ball, on_period=on_period)
    world.data.xfrc_applied[:] = 0.0
    outcome = kick_outcome(record, state["plan"])
    measured = {k: _finite_or_none(v) for k, v in outcome.as_dict().items()}
    row |= {"planned": True, "outcome": measured, "success": bool(outcome.success)}
    return row


def _finite_or_none(value: float | bool | int) -> float | bool | int | None:
    """Plain Python numbers (JSON has no infinity: a CoP margin without single support is
    written as None)."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value
