"""One planning call: a ball position in, a balanced kick (trajectories and joints) out.

``plan_kick`` chains the paper's steps: the foot DMP is driven to the ball contact point
(section 2.1), the pelvis follows the ZMP constraint of the cart-table model (section 2.2, method
``qp``, ``paper`` or ``none``), and inverse kinematics gives the joints (section 2.3).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.ik import IKReport, KickIK
from dmp_kick.core.kick_geometry import (
    BallRefused,
    Workspace,
    kick_target,
    mirror_if_left,
)
from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS
from dmp_kick.core.pelvis import InfeasiblePelvisPlan, plan_pelvis
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.support import zmp_bounds
from dmp_kick.model.nao_table import joint, sole_hull

Array = NDArray[np.float64]


class KickUnreachable(BallRefused):
    """The ball is in the workspace box but the planned kick breaks a joint limit or reach."""


@dataclass(frozen=True)
class PlanOptions:
    """Everything ``plan_kick`` can be told; the defaults are the planner node's defaults."""

    method: str = "qp"
    kick_foot: str = "auto"
    dt: float = 0.01  # s, NAO's motion cycle
    time_scale: float = 1.0  # DMP temporal scaling: > 1 kicks slower than demonstrated
    zmp_margin: float = 0.015  # m kept between the model ZMP and the support polygon edge
    lift_height: float = 0.002  # m above which the kicking foot counts as lifted
    #: Kicking-foot point E relative to the ball centre at contact (toe front meets the ball).
    #: The sole 25 mm below the ball centre (15 mm before): the kicking leg is less folded at
    #: contact, so its AnklePitch stays within the limit for the near balls (10 of 50 balls on
    #: a 5x5 grid of the Workspace box, both feet, were unreachable), and the foot face leaves the
    #: rolling ball sooner instead of braking it (least MuJoCo ball travel there 0.34 -> 0.61 m).
    contact_offset: tuple[float, float, float] = (-0.150, 0.0, -0.025)
    com_correction: bool = True
    com_correction_iterations: int = 3
    verify_ik: bool = True
    workspace: Workspace = field(default_factory=Workspace)

    def __post_init__(self) -> None:
        if self.method not in PELVIS_METHODS:
            raise ValueError(f"method must be one of {PELVIS_METHODS}, got {self.method!r}")
        if not self.dt > 0.0:
            raise ValueError(f"dt must be positive, got {self.dt}")
        if not 0.25 <= self.time_scale <= 4.0:
            raise ValueError(f"time_scale must be within 0.25 .. 4, got {self.time_scale}")
        if self.zmp_margin < 0.0:
            raise ValueError(f"zmp_margin must be non-negative, got {self.zmp_margin}")
        if self.com_correction_iterations < 0:
            raise ValueError("com_correction_iterations must be non-negative")


@dataclass
class KickPlan:
    """A planned kick. Positions in the executing support frame S (m), times from kick start."""

    kick_side: str
    method: str
    ball: Array  # (3,) ball centre, base_footprint
    contact_point: Array  # (3,) foot point E at contact, S
    contact_index: int
    times: Array  # (T,)
    foot: Array  # (T,3) E
    foot_velocity: Array
    foot_acceleration: Array
    pelvis: Array  # (T,3) P
    pelvis_velocity: Array
    pelvis_acceleration: Array
    pelvis_pattern: Array  # (T,3) the demonstrated pelvis (pelvis DMP)
    zmp: Array  # (T,2) model ZMP (eq. 5)
    zmp_lower: Array  # (T,2) eq. 6 bounds
    zmp_upper: Array
    joint_names: tuple[str, ...]
    joint_positions: Array  # (T,J) rad
    joint_velocities: Array  # (T,J) rad/s
    ik_report: IKReport
    com_model: ComModel
    planning_time: float = 0.0  # s

    @property
    def zmp_violation(self) -> float:
        """Largest excursion of the model ZMP beyond its bounds (m); 0 when inside."""
        return float(
            max(
                np.max(self.zmp_lower - self.zmp, initial=0.0),
                np.max(self.zmp - self.zmp_upper, initial=0.0),
            )
        )


def _foot_trajectory(
    primitive: KickPrimitive, contact: Array, dt: float, time_scale: float
) -> tuple[Array, Array, Array, int]:
    """Strike driven exactly through ``contact`` at its end, then the retraction from there."""
    strike_steps = max(round(time_scale * primitive.contact_time / dt), 2)
    strike_duration = strike_steps * dt
    start = np.array(FOOT_REST)
    goal = primitive.foot_strike.goal_for_endpoint(
        contact, dt=dt, start=start, duration=strike_duration
    )
    strike = primitive.foot_strike.rollout(dt=dt, start=start, goal=goal, duration=strike_duration)
    retract_steps = max(round(time_scale * primitive.foot_retract.duration / dt), 2)
    retract = primitive.foot_retract.rollout(
        dt=dt,
        start=strike.position[-1],
        goal=np.array(FOOT_REST),
        duration=retract_steps * dt,
        initial_velocity=strike.velocity[-1],
    )
    position = np.vstack([strike.position, retract.position[1:]])
    velocity = np.vstack([strike.velocity, retract.velocity[1:]])
    acceleration = np.vstack([strike.acceleration, retract.acceleration[1:]])
    # Once back at rest the foot is on the floor: never plan it below the floor.
    position[:, 2] = np.maximum(position[:, 2], 0.0)
    return position, velocity, acceleration, strike_steps


def _pelvis_pattern(primitive: KickPrimitive, samples: int, dt: float) -> Array:
    rest = np.array(PELVIS_REST)
    pattern = primitive.pelvis.rollout(dt=dt, start=rest, goal=rest, duration=(samples - 1) * dt)
    return pattern.position[:samples]


def correct_pelvis_for_com(
    ik: KickIK,
    pelvis: Array,
    foot: Array,
    com_model: ComModel,
    iterations: int,
    foot_rotation: Array | None = None,
) -> Array:
    """Shift the pelvis so pinocchio's whole-body COM equals the eq. 4 COM of the plan.

    The ZMP plan is exact for the eq. 4 COM; the real COM differs by the model's residual. As in
    B-Human's kick, the legs are re-solved with the pelvis moved by that residual (divided by the
    pelvis gain k1/k3), a few fixed-point iterations. ``foot_rotation`` (T,3,3): the kicking
    sole's rotation in S (None: flat), as :meth:`KickIK.solve` takes it.
    """
    target = com_model.com(pelvis[:, :2], foot[:, :2])
    corrected = pelvis.copy()
    gains = np.array([com_model.k1, com_model.k3])
    for _ in range(iterations):
        positions = ik.joint_angles(corrected, foot, foot_rotation)
        actual = ik.com_in_support_frame(positions, corrected)[:, :2]
        corrected[:, :2] -= (actual - target) / gains
    return corrected


def plan_kick(
    primitive: KickPrimitive,
    ball_position: Array,
    options: PlanOptions = PlanOptions(),
    com_model: ComModel | None = None,
    ik: KickIK | None = None,
) -> KickPlan:
    """Plan a kick of the ball at ``ball_position`` (base_footprint, m).

    Raises :class:`~dmp_kick.core.kick_geometry.BallRefused` for a ball that must not be
    kicked (not finite, outside the workspace) and :class:`KickUnreachable` when the joints
    cannot follow the plan; the message says by how much.
    """
    started = time.perf_counter()
    target = kick_target(
        np.asarray(ball_position, dtype=float), options.kick_foot, options.workspace
    )
    model = com_model if com_model is not None else calibrated_com_model()[0]
    contact = target.ball_in_support + np.array(options.contact_offset)
    foot, foot_velocity, foot_acceleration, contact_index = _foot_trajectory(
        primitive, contact, options.dt, options.time_scale
    )
    samples = len(foot)
    times = np.arange(samples) * options.dt
    pattern = _pelvis_pattern(primitive, samples, options.dt)

    support = np.array(sole_hull("left"))
    lower, upper = zmp_bounds(
        foot[:, 2],
        support,
        np.array(sole_hull("right")),
        foot[:, :2],
        options.zmp_margin,
        lift_height=options.lift_height,
    )
    try:
        pelvis_plan = plan_pelvis(
            options.dt,
            foot,
            foot_acceleration,
            pattern,
            model,
            lower,
            upper,
            start_position=np.array(PELVIS_REST),
            start_velocity=np.zeros(3),
            method=options.method,
        )
    except InfeasiblePelvisPlan as error:
        raise KickUnreachable(
            f"kick to ball {np.round(ball_position, 3).tolist()}: {error}"
        ) from error
    pelvis = pelvis_plan.position
    solver = ik if ik is not None and ik.kick_side == "right" else KickIK("right")
    if options.com_correction and options.method != "none":
        pelvis = correct_pelvis_for_com(
            solver, pelvis, foot, model, options.com_correction_iterations
        )
    solution = solver.solve(pelvis, foot, verify=options.verify_ik)
    if not solution.report.reachable:
        raise KickUnreachable(
            f"kick to ball {np.round(ball_position, 3).tolist()}: {solution.report.describe()}"
        )
    joint_velocities = np.gradient(solution.positions, options.dt, axis=0)
    if (too_fast := velocity_excess(solution.joint_names, joint_velocities)) is not None:
        raise KickUnreachable(f"kick to ball {np.round(ball_position, 3).tolist()}: {too_fast}")

    side = target.kick_side
    joints = solution.positions
    names = solution.joint_names
    if side == "left":
        names, joints = mirror_joints(names, joints)
    plan = KickPlan(
        kick_side=side,
        method=options.method,
        ball=np.asarray(ball_position, dtype=float).copy(),
        contact_point=mirror_if_left(contact, side),
        contact_index=contact_index,
        times=times,
        foot=mirror_if_left(foot, side),
        foot_velocity=mirror_if_left(foot_velocity, side),
        foot_acceleration=mirror_if_left(foot_acceleration, side),
        pelvis=mirror_if_left(pelvis, side),
        pelvis_velocity=mirror_if_left(pelvis_plan.velocity, side),
        pelvis_acceleration=mirror_if_left(pelvis_plan.acceleration, side),
        pelvis_pattern=mirror_if_left(pattern, side),
        zmp=mirror_if_left(pelvis_plan.zmp, side),
        zmp_lower=lower if side == "right" else _mirror_bounds(lower, upper)[0],
        zmp_upper=upper if side == "right" else _mirror_bounds(lower, upper)[1],
        joint_names=names,
        joint_positions=joints,
        joint_velocities=np.gradient(joints, options.dt, axis=0),
        ik_report=solution.report,
        com_model=model,
    )
    plan.planning_time = time.perf_counter() - started
    return plan


def velocity_excess(names: tuple[str, ...], velocities: Array) -> str | None:
    """Which joint a trajectory drives faster than its motor allows (the table's no-load
    speed), by how much and when; None when every joint stays within its limit."""
    limits = np.array([joint(name).velocity for name in names])
    ratio = np.abs(velocities) / limits
    sample, column = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    if ratio[sample, column] <= 1.0:
        return None
    return (
        f"{names[column]} needs {abs(velocities[sample, column]):.2f} rad/s at sample {sample}, "
        f"above its {limits[column]:.2f} rad/s limit (slow the kick with time_scale)"
    )


def _mirror_bounds(lower: Array, upper: Array) -> tuple[Array, Array]:
    """y → −y swaps and negates the lateral bounds."""
    mirrored_lower = lower.copy()
    mirrored_upper = upper.copy()
    mirrored_lower[:, 1] = -upper[:, 1]
    mirrored_upper[:, 1] = -lower[:, 1]
    return mirrored_lower, mirrored_upper


#: Joints whose angle changes sign in the left–right mirror (rotations about x and z).
_SIGN_FLIPPED = (
    "HipRoll",
    "AnkleRoll",
    "ShoulderRoll",
    "ElbowYaw",
    "ElbowRoll",
    "WristYaw",
    "HeadYaw",
)


def mirror_joints(names: tuple[str, ...], positions: Array) -> tuple[tuple[str, ...], Array]:
    """Joint angles of the mirrored motion: L and R swap, roll and yaw joints change sign."""
    index = {name: i for i, name in enumerate(names)}
    mirrored = np.empty_like(positions)
    for column, name in enumerate(names):
        swapped = {"L": "R", "R": "L"}.get(name[0], "") + name[1:]
        partner = swapped if swapped in index else name
        sign = -1.0 if name.endswith(_SIGN_FLIPPED) else 1.0
        mirrored[:, column] = sign * positions[:, index[partner]]
    return names, mirrored
