"""Run a planned kick on the MuJoCo NAO and measure it (no ROS; the nodes do the same over DDS).

The world frame is ``base_footprint``: the robot is put into the plan's first posture with both
soles flat on the floor at y = ±0.05 m, the ball at the planned ball position, and the joint
trajectory is streamed at the control rate with the balance feedback of
:mod:`dmp_kick.core.balance` (fed the measured joint angles, the plan's single-support
schedule and the support ankle's torque feed-forward, derived from the joints as the bridges'
:class:`~dmp_kick.core.kick_control.KickController` derives them). The run continues until the
ball has stopped (or ``roll_time``). Once the ball is out of the robot's reach and rolling away
(``HAND_OFF_DISTANCE`` from the torso, after the kick and ``after_time``), the rest of its roll
is simulated in a scene of the floor and the ball alone (``NaoWorld.roll_ball_alone``: the same
contact and timestep), which costs microseconds a step instead of the whole scene's
millisecond; test_kick_sim compares it with the whole scene's roll.

The CoP margin is measured against the support sole where it actually is (the swing yaws the
support foot by up to ~1.6 deg and slides it by ~1 mm), and a single-support sample in which the
support foot carries no load counts as outside: the robot is then off the ground.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field
from functools import cache

import mujoco
import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.balance import BalanceFeedback, BalanceGains, support_schedule
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.kick_geometry import support_to_footprint
from dmp_kick.core.plan import KickPlan, PlanOptions
from dmp_kick.core.support import signed_distance
from dmp_kick.model.mjcf import BALL_PARK_POSITION, ROOT_JOINT
from dmp_kick.model.nao_table import (
    COUPLED_JOINTS,
    HIP_OFFSET_Y,
    joint_names,
    sole_frame,
    sole_hull,
)
from dmp_kick.sim.world import NaoWorld

Array = NDArray[np.float64]

#: Success thresholds of the evaluation (issue "Evaluation"), also used by ``make kick``.
MIN_BALL_TRAVEL = 0.30  # m
MAX_SOLE_TILT = np.radians(1.0)
MIN_COP_MARGIN = 0.005  # m inside the support polygon edge
MIN_COP_SHARE = 0.99  # of single-support samples
MAX_FOOT_BALL_ERROR = 0.015  # m, closest approach of the kicking sole to its contact point
#: Largest |measured − requested| ball direction of a kick that meets its direction (rad):
#: issue 13's target, held by the direction section and the workspace map.
MAX_DIRECTION_ERROR = np.radians(5.0)
BALL_STOPPED_SPEED = 0.01  # m/s
#: Horizontal distance (m) from the torso beyond which a ball rolling away is out of the robot's
#: reach, fallen or not (the NAO is 0.57 m tall).
HAND_OFF_DISTANCE = 0.6
#: A servo's |torque| / limit from which it counts as saturated (MuJoCo clips at 1 exactly).
SATURATED_LOAD = 0.999

DEFAULT_GAINS = BalanceGains()


def stand_in_posture(world: NaoWorld, joints: Mapping[str, float], support_side: str) -> None:
    """Place the robot with ``joints``, torso upright, the support sole flat at y = ±0.05."""
    model, data = world.model, world.data
    mujoco.mj_resetData(model, data)
    for name, value in joints.items():
        data.qpos[model.joint(name).qposadr[0]] = value
    world.set_targets({k: v for k, v in joints.items() if k not in COUPLED_JOINTS})
    world.hold_targets_in_history()
    root = model.joint(ROOT_JOINT).qposadr[0]
    data.qpos[root : root + 3] = 0.0
    data.qpos[root + 3 : root + 7] = (1.0, 0.0, 0.0, 0.0)
    mujoco.mj_kinematics(model, data)
    sole = data.site_xpos[model.site(sole_frame(support_side)).id].copy()
    wanted = np.array([0.0, HIP_OFFSET_Y if support_side == "left" else -HIP_OFFSET_Y, 0.0])
    data.qpos[root : root + 3] = wanted - sole
    world.place_ball(BALL_PARK_POSITION)


@dataclass
class KickRecord:
    """Per control period: time, support CoP (world), kicking foot in contact, torso up-z,
    support sole tilt, kicking sole position, ball position, the servos at their torque limit;
    optionally the support sole's planar pose (x, y, yaw; world), which the CoP margin is then
    measured in."""

    times: list[float] = field(default_factory=list)
    cop: list[Array | None] = field(default_factory=list)
    kick_foot_down: list[bool] = field(default_factory=list)
    torso_up: list[float] = field(default_factory=list)
    sole_tilt: list[float] = field(default_factory=list)
    kick_sole: list[Array] = field(default_factory=list)
    ball: list[Array] = field(default_factory=list)
    support_sole: list[Array] = field(default_factory=list)
    saturated: list[frozenset[str]] = field(default_factory=list)
    kick_end_index: int = 0
    #: Where the ball came to rest (world x, y) when its roll was simulated without the robot;
    #: None: the last ``ball`` sample is where it stopped.
    ball_rest: Array | None = None


@dataclass(frozen=True)
class KickOutcome:
    """What a kick did, with the evaluation's success rule applied to the measured numbers."""

    fell: bool
    foot_ball_error: float  # m, closest approach of the kicking sole to its planned contact point
    ball_travel: float  # m
    ball_direction: float  # rad, atan2 of the ball displacement
    min_cop_margin: float  # m, single support (negative: CoP on/over the edge)
    cop_share_inside: float  # share of single-support samples with margin ≥ MIN_COP_MARGIN
    max_sole_tilt: float  # rad, support sole
    single_support_samples: int
    #: Share of the kick's control periods in which ``saturated_servo``, the servo longest at
    #: its torque limit, was there (it then gives its limit, not the torque the command asks).
    servo_saturation: float
    saturated_servo: str

    @property
    def success(self) -> bool:
        return (
            not self.fell
            and self.foot_ball_error <= MAX_FOOT_BALL_ERROR
            and self.ball_travel >= MIN_BALL_TRAVEL
            and self.max_sole_tilt < MAX_SOLE_TILT
            and self.cop_share_inside >= MIN_COP_SHARE
        )

    def as_dict(self) -> dict[str, float | bool | int]:
        return {**asdict(self), "success": self.success}


def execute_plan(
    world: NaoWorld,
    plan: KickPlan,
    gains: BalanceGains = DEFAULT_GAINS,
    settle_time: float = 0.3,
    after_time: float = 2.0,
    roll_time: float = 12.0,
    ball_alone: bool = True,
    *,
    ball: ArrayLike | None = None,
    on_period: Callable[[int], KickPlan | None] | None = None,
) -> KickRecord:
    """Stream ``plan`` into ``world`` and record the run (see the module docstring);
    ``ball_alone`` False keeps the whole scene until the ball stops.

    ``ball``: where the ball really lies (x, y or x, y, z; default the plan's ball), when the
    planner was told otherwise. ``on_period(k)`` is called before the command of control
    period k: it may disturb the world, and a plan it returns (of the same times, equal to
    the running one up to its switch sample) is streamed from then on.
    """
    dt = float(plan.times[1] - plan.times[0])
    if not np.isclose(dt, world.control_period, rtol=1e-6):
        raise ValueError(
            f"plan sampled every {dt} s, the world runs every {world.control_period} s"
        )
    support_side = "left" if plan.kick_side == "right" else "right"
    weights = support_schedule(plan.foot[:, 2], dt, PlanOptions().lift_height)
    offsets = _ankle_offsets(plan, weights, support_side, gains)
    first = dict(zip(plan.joint_names, plan.joint_positions[0], strict=True))
    stand_in_posture(world, first, support_side)
    world.step(round(settle_time / world.control_period))
    world.place_ball(plan.ball[:2] if ball is None else ball)
    feedback = BalanceFeedback(support_side, gains, world.control_period)
    record = KickRecord()
    steps_kick = len(plan.times)
    steps_after = round(after_time / world.control_period)
    steps_roll = round(roll_time / world.control_period)
    for k in range(steps_kick + max(steps_after, steps_roll)):
        if on_period is not None and (replanned := on_period(k)) is not None:
            plan = replanned
            weights = support_schedule(plan.foot[:, 2], dt, PlanOptions().lift_height)
            offsets = _ankle_offsets(plan, weights, support_side, gains)
        sample = min(k, steps_kick - 1)
        targets = dict(zip(plan.joint_names, plan.joint_positions[sample], strict=True))
        targets = feedback.apply(
            targets,
            world.attitude(world.torso_pose().rotation),
            joint_positions=world.joint_positions(),
            support_weight=float(weights[sample]),
            sole_rotation=world.attitude(world.sole_pose(support_side).rotation),
            ankle_offset=offsets[sample],
        )
        world.set_targets({n: v for n, v in targets.items() if n not in COUPLED_JOINTS})
        _log(world, record, plan.kick_side, support_side)
        world.step()
        if k < steps_kick + steps_after:
            continue
        velocity = world.ball_velocity()[:2]
        if np.linalg.norm(velocity) < BALL_STOPPED_SPEED:
            break
        away = world.ball_position()[:2] - world.torso_pose().position[:2]
        if ball_alone and np.linalg.norm(away) > HAND_OFF_DISTANCE and away @ velocity > 0.0:
            remaining = (steps_kick + max(steps_after, steps_roll) - k - 1) * world.control_period
            record.ball_rest = world.roll_ball_alone(remaining, BALL_STOPPED_SPEED)
            break
    record.kick_end_index = steps_kick
    return record


@cache
def _leg_kinematics() -> LegKinematics:
    """One model per process: every kick of an evaluation worker uses it."""
    return LegKinematics()


def _ankle_offsets(plan: KickPlan, weights: Array, support_side: str, gains: BalanceGains) -> Array:
    """The support ankle's torque feed-forward (T,2) of ``plan``, from its joints alone."""
    columns = [plan.joint_names.index(n) for n in joint_names()]
    return _leg_kinematics().ankle_feedforward(
        plan.joint_positions[:, columns],
        float(plan.times[1] - plan.times[0]),
        support_side,
        weights,
        gains.ankle_torque_ff,
    )


def _log(world: NaoWorld, record: KickRecord, kick_side: str, support_side: str) -> None:
    cop = world.center_of_pressure(support_side)
    record.times.append(world.time)
    record.cop.append(None if cop is None else cop.point[:2].copy())
    record.kick_foot_down.append(world.foot_in_contact(kick_side))
    torso = world.torso_pose()
    record.torso_up.append(float(torso.rotation[2, 2]))
    sole = world.sole_pose(support_side)
    record.sole_tilt.append(sole.tilt)
    record.kick_sole.append(world.sole_pose(kick_side).position.copy())
    record.ball.append(world.ball_position())
    yaw = np.arctan2(sole.rotation[1, 0], sole.rotation[0, 0])
    record.support_sole.append(np.array([sole.position[0], sole.position[1], yaw]))
    loads = world.servo_loads()
    record.saturated.append(frozenset(n for n, load in loads.items() if load >= SATURATED_LOAD))


def kick_outcome(record: KickRecord, plan: KickPlan, fall_window: float = 2.0) -> KickOutcome:
    """Measured numbers and success of a recorded kick."""
    support_side = "left" if plan.kick_side == "right" else "right"
    hull = np.array(sole_hull(support_side))
    nominal = np.append(support_to_footprint(np.zeros(3), plan.kick_side)[:2], 0.0)
    dt = record.times[1] - record.times[0]
    window = min(len(record.times), record.kick_end_index + round(fall_window / dt))
    fell = bool(np.min(record.torso_up[:window]) < np.cos(np.radians(30.0)))
    kick = range(record.kick_end_index)
    single = [k for k in kick if not record.kick_foot_down[k]]
    margins = np.array([_cop_margin(record, k, hull, nominal) for k in single])
    ball_start = record.ball[0][:2]
    ball_end = record.ball[-1][:2] if record.ball_rest is None else record.ball_rest
    contact = support_to_footprint(plan.contact_point, plan.kick_side)
    reach = np.linalg.norm(np.array(record.kick_sole[: record.kick_end_index]) - contact, axis=1)
    travel = ball_end - ball_start
    periods = Counter(name for names in record.saturated[: record.kick_end_index] for name in names)
    servo, saturated_periods = max(periods.items(), key=lambda item: item[1], default=("", 0))
    return KickOutcome(
        fell=fell,
        foot_ball_error=float(np.min(reach)),
        ball_travel=float(np.linalg.norm(travel)),
        ball_direction=float(np.arctan2(travel[1], travel[0])),
        min_cop_margin=float(np.min(margins, initial=np.inf)),
        cop_share_inside=float(np.mean(margins >= MIN_COP_MARGIN)) if single else 0.0,
        max_sole_tilt=float(np.max(record.sole_tilt[: record.kick_end_index])),
        single_support_samples=len(single),
        servo_saturation=saturated_periods / max(record.kick_end_index, 1),
        saturated_servo=servo,
    )


def _cop_margin(record: KickRecord, k: int, hull: Array, nominal: Array) -> float:
    """Signed distance (m, > 0 inside) of sample ``k``'s CoP to the support sole's edge, with
    the sole where it was measured (nominal placement if the record has no sole poses); -inf
    when the support foot carries no load."""
    cop = record.cop[k]
    if cop is None:
        return -np.inf
    x, y, yaw = record.support_sole[k] if record.support_sole else nominal
    c, s = np.cos(yaw), np.sin(yaw)
    local = np.array([[c, s], [-s, c]]) @ (np.asarray(cop, dtype=float)[:2] - (x, y))
    return float(signed_distance(local[None], hull)[0])
