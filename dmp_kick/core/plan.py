"""Planning: a ball position (and where it should come to rest) in, a balanced kick out.

``KickPlanner`` chains the paper's steps: the foot DMP is driven to the ball contact point
(section 2.1) with the contact velocity the requested distance needs and the sole turned to the
requested direction, the pelvis follows the ZMP constraint of the cart-table model (section 2.2,
one of :data:`dmp_kick.core.pelvis.METHODS`), and inverse kinematics gives the joints (section 2.3).
It is built once (the COM model, the IK and its pinocchio models, the support geometry) and
plans a ball per call, as pink's and mink's ``Configuration`` hold their model; ``plan_kick``
is a one-call convenience that builds one.

A request is a ball and, optionally, a target: the point where the ball should come to rest
(``base_footprint``). Its direction from the ball sets the sole's yaw and the foot's velocity
direction at contact (``kick_geometry.strike_geometry``); its distance sets the contact speed
through the distance calibration (``distance.DistanceModel``). Without a target the kick is
straight ahead, ``PlanOptions.default_distance`` long. Without a calibration the foot meets the
ball at the demonstrated contact speed and a target is refused.
"""

from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field
from functools import cache
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.centroidal import CentroidalModel
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.distance import CalibrationError, DistanceModel
from dmp_kick.core.dmp import ContactGoal
from dmp_kick.core.ik import IKReport, KickIK
from dmp_kick.core.kick_geometry import (
    BallRefused,
    KickTarget,
    StrikeGeometry,
    Workspace,
    choose_kick_side,
    kick_target,
    least_sole_clearance,
    mirror_if_left,
    strike_geometry,
    support_to_footprint,
)
from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS
from dmp_kick.core.pelvis import PelvisPlanRefused, plan_pelvis
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.rotations import about_z, cross, mirror, multiply, quaternion_to_matrix, yaw
from dmp_kick.core.support import zmp_bounds
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.model.nao_table import BALL_RADIUS, joint, sole_hull, total_mass
from dmp_kick.model.servo import GRAVITY
from dmp_kick.model.shapes import FOOT_SHELL_HEIGHT

Array = NDArray[np.float64]

#: Follow-through directions (rad, S of a right kick: < 0 away from the support foot) tried in
#: turn after an inward strike whose own follow-through would sweep the sole into the support
#: foot. Straight ahead alone left 37 of the evaluation's 45° inward requests 0.1-3 mm into it
#: (30-40 ms after contact); with 0.2 and 0.4 rad outward tried after it, none of them (its
#: direction section: 7 of 450 requests still graze the support foot, at the strike itself).
INWARD_FOLLOW_THROUGHS = (0.0, -0.2, -0.4)


class KickUnreachable(BallRefused):
    """The ball is in the workspace box but the planned kick breaks a joint limit or reach."""


class TargetRefused(BallRefused):
    """A target the kick cannot serve (distance or direction); the message names the limit."""


class JointSpeedExceeded(KickUnreachable):
    """The planned kick drives a joint faster than its motor allows: ``excess`` says which."""

    def __init__(self, message: str, excess: VelocityExcess) -> None:
        super().__init__(message)
        self.excess = excess


@dataclass(frozen=True)
class PlanOptions:
    """Everything ``plan_kick`` can be told; the defaults are the planner node's defaults."""

    method: str = "qp"
    kick_foot: str = "auto"
    dt: float = 0.01  # s, NAO's motion cycle
    time_scale: float = 1.0  # DMP temporal scaling: > 1 kicks slower than demonstrated
    zmp_margin: float = 0.015  # m kept between the model ZMP and the support polygon edge
    lift_height: float = 0.002  # m above which the kicking foot counts as lifted
    #: Height (m) above the sole of the point of the foot's front that meets the ball, at the
    #: ball's centre height so the ball is pushed level. 25 mm (15 mm before): the kicking leg
    #: is less folded at contact, so its AnklePitch stays within the limit for the near balls,
    #: and the foot face leaves the rolling ball sooner instead of braking it.
    strike_height: float = 0.025
    #: Rest distance (m) of a kick requested without a target: straight ahead.
    default_distance: float = 2.0
    #: Largest |direction| (rad) from straight ahead that a target may ask for.
    max_direction: float = math.radians(45.0)
    #: Share of the strike direction the foot's swing turns by; the rest is the sole's yaw
    #: and the outline edge that meets the ball (kick_geometry.strike_geometry). 0.3, not 1:
    #: at 1.1 m/s, balls aimed -30..+30° missed their contact points by 4.6-7.8 mm against
    #: 7.2-9.7 mm with the whole turn in the swing, whose -30° kick the knee's speed refused
    #: (one simulated ball per direction, both shares).
    swing_share: float = 0.3
    #: Smallest horizontal gap (m) between the kicking and the support sole's outlines while
    #: the kicking sole is lower than the foot shell's top (kick_geometry.sole_clearance); 0:
    #: the shells may not overlap as planned. Simulated at 0.7-0.9 m/s, the kicks planned to
    #: overlap by 4.9 and 7.1 mm (a ball 2 cm from the midline; a 55° inward strike from in front
    #: of the support foot) struck the support foot, those planned 0.1 and 4.3 mm from it did
    #: not (the kicking sole kept within 4.5 mm of its plan inward).
    sole_clearance: float = 0.0
    #: Share of the support ankle's pitch and roll effort the single-support ZMP may ask for:
    #: beyond it the ankle servo saturates and the robot tips about its sole's edge. The power
    #: kick's plan put the ZMP 64 mm ahead of the ankle, which needs 3.3 of the AnklePitch's
    #: 3.02 N m, and the robot fell forward; the rest is left to the balance feedback.
    ankle_torque_share: float = 0.7
    #: Replans of the pelvis with the eq. 6 bounds moved by the difference between the plan's
    #: multibody ZMP (pinocchio's centroidal momentum) and its eq. 5 ZMP; 0 is the paper's
    #: cart-table plan alone (core/centroidal.py says why a power swing needs it).
    momentum_correction_iterations: int = 1
    #: Time (s) over which the ZMP bounds blend between the single-support box and the
    #: double-support polygon before a lift-off and after a touch-down: a foot planned down
    #: carries no load until it has pressed into the floor (the power kick's robot stood on its
    #: support sole alone for 0.05-0.1 s after the planned touch-down, its CoP at the sole's
    #: edge where the double-support plan had put the ZMP). It is the blend after the
    #: touch-down that keeps the CoP on the sole (the foot carried nothing for 0.1-0.15 s after
    #: it), and it must end with the kick, 0.25 s after the touch-down, for the weight to be
    #: back: 0.35 s leaves the pelvis 6 mm from rest at the end (0.4 s: 10.5 mm), and with the
    #: support ankle's torque fed forward every served kick of the power-kick sweep succeeds
    #: (docs/MODEL.md: 0.2 s and 0.3 s lose kicks to the CoP share).
    support_transition: float = 0.35
    #: Margin (m) the ZMP keeps from the support polygons from the touch-down on, beyond
    #: ``zmp_margin``. The landing foot is late on a slower robot (servos 20 ms late: 6
    #: periods after its planned touch-down, against 0-1 on time), while the plan uses the
    #: blend's single-support box to its edge to bring the weight back within the kick; the
    #: support sole's CoP then overshot the plan by up to 15 mm, 4-5 mm from the edge, and 27
    #: of the 2000 randomised robots of the study of 6b63f7c missed the CoP share. With 10 mm
    #: more, 13 of the 13 listed of them kept it, 6-28 mm from the edge (5 mm: 10; 10 mm on
    #: the single-support box alone: 13, 4.5-7 mm from it), their strike unchanged; the
    #: pelvis ends 9 mm from its demonstrated rest sideways instead of 6. The study's 2000
    #: robots again (balls off the toe, the same map): CoP-share misses 29 -> 2, success
    #: 1947 -> 1976, no kick newly failing.
    landing_margin: float = 0.01
    #: Share of the requested distance a kick may fall short by when the joints cannot swing
    #: the strike as fast as the distance asks: it is then struck at the fastest contact speed
    #: they allow (``KickPlan.speed_limited_by``); 0: refused. 5 %: a third of the ±15 % a kick
    #: is judged by, which leaves the rest to the calibration's scatter. The farthest grid
    #: balls of ``make eval`` (x 0.195 m) needed the kicking knee 0.1-2 % beyond its 6.96 rad/s
    #: for a 2 m kick with the ``paper-nearest`` pelvis, which trails the demonstration there.
    joint_speed_slack: float = 0.05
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
        if self.support_transition < 0.0:
            raise ValueError(f"support_transition must be >= 0, got {self.support_transition}")
        if self.landing_margin < 0.0:
            raise ValueError(f"landing_margin must be >= 0, got {self.landing_margin}")
        if self.momentum_correction_iterations < 0:
            raise ValueError("momentum_correction_iterations must be non-negative")
        if not 0.0 <= self.strike_height < 0.035:
            raise ValueError(f"strike_height must be within the shell, got {self.strike_height}")
        if not self.default_distance > 0.0:
            raise ValueError(f"default_distance must be positive, got {self.default_distance}")
        if not 0.0 <= self.max_direction <= math.pi / 2:
            raise ValueError(f"max_direction must be within 0 .. pi/2, got {self.max_direction}")
        if not 0.0 <= self.joint_speed_slack < 0.5:
            raise ValueError(
                f"joint_speed_slack must be within 0 .. 0.5, got {self.joint_speed_slack}"
            )
        if not 0.0 < self.ankle_torque_share <= 1.0:
            raise ValueError(
                f"ankle_torque_share must be within (0, 1], got {self.ankle_torque_share}"
            )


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
    foot_orientation: Array  # (T,4) kicking sole, unit quaternions w x y z in S
    foot_angular_velocity: Array  # (T,3) rad/s, S
    pelvis: Array  # (T,3) P
    pelvis_velocity: Array
    pelvis_acceleration: Array
    pelvis_pattern: Array  # (T,3) the demonstrated pelvis (pelvis DMP)
    zmp: Array  # (T,2) model ZMP (eq. 5)
    #: (T,2) multibody minus eq. 5 ZMP of the plan before the last pelvis plan, which kept
    #: zmp + zmp_correction inside the bounds (zeros: no momentum correction)
    zmp_correction: Array
    zmp_lower: Array  # (T,2) eq. 6 bounds
    zmp_upper: Array
    joint_names: tuple[str, ...]
    joint_positions: Array  # (T,J) rad
    joint_velocities: Array  # (T,J) rad/s
    ik_report: IKReport
    com_model: ComModel
    #: Planned velocity (m/s, S) of the shell's strike point at contact; its horizontal part
    #: is the contact speed, along the swing (``PlanOptions.swing_share`` of the aim).
    contact_velocity: Array = field(default_factory=lambda: np.zeros(3))
    #: The direction the ball is planned to leave along (rad, base_footprint: 0 straight
    #: ahead, > 0 to the left): the target's, or the calibration's direction law for the aim.
    direction: float = 0.0
    #: The strike direction (rad, base_footprint): the struck edge's outward normal.
    aim: float = 0.0
    #: Where the plan predicts the ball to rest (base_footprint, m); NaN without a calibration.
    predicted_rest: Array = field(default_factory=lambda: np.full(2, np.nan))
    #: The requested rest point (base_footprint), None if the kick was asked without a target.
    target: Array | None = None
    planning_time: float = 0.0  # s
    #: (T,3) the eq. 5 pelvis plan before the COM correction moved it (None: not recorded)
    model_pelvis: Array | None = None
    #: The direction (rad, S of a right kick) the foot follows through along after contact
    #: (``plan_foot``): the strike's swing, or straight ahead or turned away from the support
    #: foot (``INWARD_FOLLOW_THROUGHS``) where that would sweep the sole into it.
    follow_through: float = 0.0
    #: Whether the ball was met off the edge's middle, towards the sole's inner side
    #: (``strike_geometry``), because the middle would have grazed the support foot.
    inward_strike: bool = False
    #: The joint whose speed limit had the strike slowed below the speed the requested
    #: distance asks (``PlanOptions.joint_speed_slack``; ``predicted_rest`` is the slower
    #: kick's), or None.
    speed_limited_by: str | None = None

    @property
    def contact_speed(self) -> float:
        """Horizontal speed (m/s) of the strike point at contact: what the distance needs."""
        return float(np.hypot(*self.contact_velocity[:2]))

    @property
    def zmp_violation(self) -> float:
        """Largest excursion of the planned ZMP (eq. 5 with its momentum correction) beyond its
        bounds (m); 0 when inside."""
        planned = self.zmp + self.zmp_correction
        return float(
            max(
                np.max(self.zmp_lower - planned, initial=0.0),
                np.max(planned - self.zmp_upper, initial=0.0),
            )
        )


@dataclass(frozen=True)
class FootPlan:
    """The kicking sole over the kick (S): position, velocity, acceleration (T,3), orientation
    (T,4) and angular velocity (T,3); ``contact`` is the index of the contact sample and
    ``strike_velocity`` the planned velocity of the strike point there."""

    position: Array
    velocity: Array
    acceleration: Array
    orientation: Array
    angular_velocity: Array
    contact: int
    strike_velocity: Array
    settings: StrikeSettings | None = None


class StrikeSettings(NamedTuple):
    """The position DMPs of a planned foot, in the kick frame: what an online re-plan steps on
    from (core/replan.py). ``frame``'s rows are the kick frame's axes in S."""

    frame: Array
    start: Array
    goal: ContactGoal
    scale: Array
    duration: float
    retract_duration: float
    retract_scale: Array
    #: The retraction's frame (rows: its axes in S): the kick frame, or straight ahead after an
    #: inward strike (``plan_foot``).
    retract_frame: Array


def plan_foot(
    primitive: KickPrimitive,
    ball_in_support: Array,
    strike: StrikeGeometry,
    contact_speed: float,
    dt: float,
    time_scale: float,
    follow_through: float | None = None,
) -> FootPlan:
    """The strike driven to meet the ball as ``strike`` says at ``contact_speed``, then the
    retraction from the strike's end state back to rest (right kick, S), followed through
    along ``follow_through`` (rad, S; None: along the strike's swing).

    Both DMPs of the foot run in the kick's frame: S turned about the vertical by the ball's
    direction (turning a DMP's inputs and outputs by a rotation about z is exact for the
    position DMP, whose dimensions share their constants, and turns the forcing term of the
    orientation DMP, ``quaternion_dmp.py``), so the demonstrated forward swing becomes a swing
    along the ball's direction n and the sole pitches about its own lateral axis. The forcing
    terms are scaled by the speed ratio (B-Human's η, ``dmp.py``) along n and up, and about the
    pitch axis: a softer kick winds up less, back and up, turns its sole less quickly, and
    follows through less (unscaled, the retraction learnt from the power swing sped a 1 m/s
    contact up to 1.35 m/s after the ball).

    The orientation DMP is driven to the demonstrated contact orientation turned to the
    strike's yaw; its angular velocity at contact ω is then known, so the sole point E is given
    the velocity that makes the strike point p move as asked, v_E = v_p − ω × (R p). v_p is
    ``contact_speed`` along n horizontally and, vertically, the demonstrated strike point's
    vertical speed scaled by the same ratio, so that every kick keeps the demonstrated swing's
    shape (the power swing rises through the ball by 6°; flattened, its knee needed 8.9 of its
    6.96 rad/s). The strike meets E's contact position and velocity exactly
    (``DMP.goal_for_contact``).
    """
    strike_steps = max(round(time_scale * primitive.contact_time / dt), 2)
    strike_duration = strike_steps * dt
    retract_steps = max(round(time_scale * primitive.foot_retract.duration / dt), 2)
    retract_duration = retract_steps * dt
    height = float(strike.strike_point[2])
    straight = demonstrated_strike_velocity(primitive, strike_geometry(0.0, height))
    ratio = contact_speed / float(np.hypot(*straight[:2]))
    # Rows of ``frame`` are the kick frame's axes in S: x along n, y to its left, z up.
    turn = about_z(strike.swing_direction)
    frame = quaternion_to_matrix(turn).T
    into_frame = turn * np.array([1.0, -1.0, -1.0, -1.0])  # the conjugate turn

    # Orientation, in the kick frame.
    to_strike_yaw = about_z(strike.foot_yaw - float(yaw(primitive.contact_orientation)))
    contact_orientation = multiply(
        into_frame, multiply(to_strike_yaw, primitive.contact_orientation)
    )
    turning_scale = np.array([1.0, ratio, 1.0])
    orientation_goal = primitive.foot_strike_orientation.goal_for_endpoint(
        contact_orientation,
        dt=dt,
        start=into_frame,
        duration=strike_duration,
        forcing_scale=turning_scale,
    )
    turning = primitive.foot_strike_orientation.rollout(
        dt=dt,
        start=into_frame,
        goal=orientation_goal,
        duration=strike_duration,
        forcing_scale=turning_scale,
    )
    untwist = primitive.foot_retract_orientation.rollout(
        dt=dt,
        start=turning.quaternion[-1],
        goal=into_frame,
        duration=retract_duration,
        initial_angular_velocity=turning.angular_velocity[-1],
        forcing_scale=turning_scale,
    )
    orientation = multiply(turn, np.vstack([turning.quaternion, untwist.quaternion[1:]]))
    angular_velocity = np.vstack([turning.angular_velocity, untwist.angular_velocity[1:]]) @ frame

    # Position: the contact and E's velocity there in S, then the DMPs in the kick frame.
    lever = quaternion_to_matrix(orientation[strike_steps]) @ strike.strike_point
    contact = ball_in_support - BALL_RADIUS * strike.unit - lever
    strike_velocity = contact_speed * strike.swing_unit + np.array([0.0, 0.0, ratio * straight[2]])
    velocity = strike_velocity - cross(angular_velocity[strike_steps], lever)
    start = np.array(FOOT_REST)
    scale = np.array([ratio, 1.0, ratio])
    strike_dmp = primitive.foot_strike
    # The demonstration scaled about its start until the window, where the goal moves to meet
    # the contact (dmp.py): the foot rests, lifts and winds up as demonstrated, scaled.
    scaled_goal = frame @ start + scale * (strike_dmp.goal - strike_dmp.start)
    meet = strike_dmp.goal_for_contact(
        frame @ contact,
        frame @ velocity,
        dt=dt,
        start=frame @ start,
        duration=strike_duration,
        forcing_scale=scale,
        goal=scaled_goal,
    )
    swing = strike_dmp.rollout(
        dt=dt,
        start=frame @ start,
        goal=meet.goal,
        goal_velocity=meet.goal_velocity,
        goal_shift=meet.goal_shift,
        duration=strike_duration,
        forcing_scale=scale,
    )
    # Not scaled up: the follow-through's rise and the landing keep their demonstrated
    # heights and times (scaled, the foot hovered 1-5 mm above the floor after its planned
    # touch-down, unloaded, while the plan already counted on it).
    retract_scale = scale * np.array([1.0, 1.0, 0.0]) + np.array([0.0, 0.0, 1.0])
    follow = strike.swing_direction if follow_through is None else follow_through
    retract_frame = quaternion_to_matrix(about_z(follow)).T
    into_retract = retract_frame @ frame.T
    back = primitive.foot_retract.rollout(
        dt=dt,
        start=into_retract @ swing.position[-1],
        goal=retract_frame @ start,
        duration=retract_duration,
        initial_velocity=into_retract @ swing.velocity[-1],
        forcing_scale=retract_scale,
    )
    position = np.vstack([swing.position @ frame, back.position[1:] @ retract_frame])
    # Once back at rest the foot is on the floor: never plan it below the floor.
    position[:, 2] = np.maximum(position[:, 2], 0.0)
    return FootPlan(
        position=position,
        velocity=np.vstack([swing.velocity @ frame, back.velocity[1:] @ retract_frame]),
        acceleration=np.vstack([swing.acceleration @ frame, back.acceleration[1:] @ retract_frame]),
        orientation=orientation,
        angular_velocity=angular_velocity,
        contact=strike_steps,
        strike_velocity=strike_velocity,
        settings=StrikeSettings(
            frame,
            frame @ start,
            meet,
            scale,
            strike_duration,
            retract_duration,
            retract_scale,
            retract_frame,
        ),
    )


def kick_zmp_bounds(foot: Array, options: PlanOptions) -> tuple[Array, Array]:
    """The eq. 6 ZMP bounds (T,2 each, S) of a right kick's foot path (T,3) under ``options``:
    support polygons and boxes by the foot's height, the ankle's reach, the support transition,
    the landing margin."""
    return zmp_bounds(
        foot[:, 2],
        np.array(sole_hull("left")),
        np.array(sole_hull("right")),
        foot[:, :2],
        options.zmp_margin,
        lift_height=options.lift_height,
        ankle_reach=ankle_reach(options.ankle_torque_share),
        transition_samples=round(options.support_transition / options.dt),
        landing_margin=options.landing_margin,
    )


def ankle_reach(share: float) -> tuple[float, float]:
    """How far (x, y, m) from the support ankle ``share`` of its pitch and roll efforts hold the
    robot's centre of pressure: effort / (mass · g)."""
    weight = total_mass() * GRAVITY
    pitch, roll = (joint(f"LAnkle{axis}").effort for axis in ("Pitch", "Roll"))
    return share * pitch / weight, share * roll / weight


def demonstrated_strike_velocity(primitive: KickPrimitive, strike: StrikeGeometry) -> Array:
    """Velocity (m/s, S) of ``strike``'s strike point p at the demonstrated contact:
    v_E + ω × (R p) of the demonstration."""
    lever = quaternion_to_matrix(primitive.contact_orientation) @ strike.strike_point
    angular = primitive.foot_strike_orientation.final_angular_velocity
    return primitive.contact_velocity + cross(angular, lever)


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
        actual = ik.com(corrected, foot, foot_rotation)[:, :2]
        corrected[:, :2] -= (actual - target) / gains
    return corrected


@dataclass(frozen=True)
class KickRequest:
    """A validated request for a right kick in S: the ball, its direction and distance, and
    the strike that serves them."""

    kick_side: str
    ball_in_support: Array  # (3,) in the right-kick support frame S
    direction: float  # rad in that frame (mirrored for a left kick)
    distance: float  # requested rest distance, m
    target: Array | None  # (2,) base_footprint, as asked
    #: The ball (base_footprint x, y, m) as a right kick sees it: the distance model's place.
    place: tuple[float, float]
    #: rad in S: the strike direction whose ball leaves along ``direction`` by the
    #: calibration's direction law (``direction`` itself without a calibration).
    aim: float
    #: m/s: the contact speed whose ball rests ``distance`` away (the demonstrated one without
    #: a calibration).
    contact_speed: float


class KickPlanner:
    """Plans kicks with one primitive; built once, then one ``plan`` call per ball (see the
    module docstring). ``calibration`` is the distance model (None: the demonstrated contact
    speed, targets refused) and ``workspace_map`` where balls are served in which directions
    (None: ``options.workspace``'s box); the caller checks that they hold for the primitive
    (``DistanceModel.holds_for``, ``WorkspaceMap.holds_for``). With ``warm_up`` it plans the
    workspace box's middle ball once while it is built."""

    def __init__(
        self,
        primitive: KickPrimitive,
        options: PlanOptions = PlanOptions(),
        *,
        calibration: DistanceModel | None = None,
        workspace_map: WorkspaceMap | None = None,
        com_model: ComModel | None = None,
        ik: KickIK | None = None,
        warm_up: bool = True,
    ) -> None:
        self.primitive = primitive
        self.options = options
        self.calibration = calibration
        self.workspace_map = workspace_map
        self.com_model = com_model if com_model is not None else calibrated_com_model()[0]
        self.ik = ik if ik is not None and ik.kick_side == "right" else KickIK("right")
        self.centroidal = CentroidalModel()
        #: The pelvis DMP's rollout by sample count: the same for every ball.
        self._patterns: dict[int, Array] = {}
        if warm_up:
            # The first plan of a process loads the compiled kernels and fills numpy's, scipy's
            # and pinocchio's caches (0.2-0.3 s here): planned now, it does not fall on a ball.
            workspace = options.workspace
            middle = (
                0.5 * (workspace.x_min + workspace.x_max),
                0.5 * (workspace.y_min + workspace.y_max),
            )
            with contextlib.suppress(BallRefused):
                self.plan(np.array([*middle, BALL_RADIUS]))

    def request(
        self,
        ball_position: ArrayLike,
        target: ArrayLike | None = None,
        *,
        contact_speed: float | None = None,
        aim: float | None = None,
    ) -> KickRequest:
        """Validate a ball (base_footprint, m) and an optional rest point for it, and choose the
        strike (aim and contact speed) that serves them; ``contact_speed`` (m/s) and ``aim``
        (rad, base_footprint) fix either by hand (:meth:`plan`).

        Raises :class:`BallRefused` for a ball that must not be kicked and
        :class:`TargetRefused` for a target the kick cannot serve, naming the limit.
        """
        options = self.options
        if contact_speed is not None and not 0.0 < contact_speed < 5.0:
            raise TargetRefused(f"contact speed {contact_speed} m/s is outside 0..5 m/s")
        if aim is not None and not abs(aim) <= options.max_direction:
            raise TargetRefused(
                f"aim {math.degrees(aim):.1f}° is beyond the "
                f"±{math.degrees(options.max_direction):.0f}° the kick serves"
            )
        ball = np.asarray(ball_position, dtype=float)
        if target is None:
            point, distance, direction, asked = None, options.default_distance, 0.0, "straight"
        else:
            point = np.asarray(target, dtype=float).reshape(-1)[:2]
            if point.shape != (2,) or not np.all(np.isfinite(point)):
                raise TargetRefused(f"target is not a finite point: {np.asarray(target).tolist()}")
            offset = point - ball[:2]
            distance = float(np.hypot(*offset))
            direction = float(np.arctan2(offset[1], offset[0]))
            asked = f"target ({point[0]:.2f}, {point[1]:.2f})"
            if abs(direction) > options.max_direction:
                raise TargetRefused(
                    f"{asked} is {math.degrees(direction):.1f}° from straight ahead of the "
                    f"ball, beyond the ±{math.degrees(options.max_direction):.0f}° the kick serves"
                )
        where = self._kick_side(ball, direction if aim is None else aim)
        side = where.kick_side
        place = (float(ball[0]), float(ball[1]) if side == "right" else -float(ball[1]))
        mirrored = -direction if side == "left" else direction
        model = self.calibration
        if model is None and point is not None:
            raise TargetRefused(
                "no distance calibration holds for this kick primitive (dmp-kick calibrate): "
                "only a ball without a target is kicked, at the demonstrated contact speed"
            )
        struck = None if aim is None else (-aim if side == "left" else aim)
        try:
            if model is None:
                straight = strike_geometry(0.0, options.strike_height)
                demonstrated = demonstrated_strike_velocity(self.primitive, straight)
                speed = (
                    float(np.hypot(*demonstrated[:2])) if contact_speed is None else contact_speed
                )
                struck = mirrored if struck is None else struck
            elif contact_speed is None and struck is None:
                struck, speed = model.strike_for(distance, mirrored, place)
            elif contact_speed is None:
                speed = model.contact_speed(distance, place, struck)
            else:
                speed = contact_speed
                struck = model.aim_for(mirrored, speed) if struck is None else struck
        except CalibrationError as error:
            what = "default_distance" if point is None else asked
            raise TargetRefused(
                f"{what}: {distance:.2f} m at {math.degrees(direction):+.1f}° from this ball: "
                f"{error}"
            ) from error
        if aim is not None:
            mirrored = struck if model is None else model.direction(struck, speed)
        return KickRequest(
            side, where.ball_in_support, mirrored, distance, point, place, struck, float(speed)
        )

    def _kick_side(self, ball: Array, direction: float) -> KickTarget:
        """The foot that kicks ``ball`` towards ``direction`` (rad, base_footprint): the one the
        options name, or with ``auto`` the foot on the ball's side, else the other foot if the
        workspace map serves the ball only from there (an inward kick of a ball between the
        feet). BallRefused names the reason of the first foot tried."""
        options, workspace = self.options, self.workspace_map
        if workspace is None:
            return kick_target(ball, options.kick_foot, options.workspace)
        first = choose_kick_side(float(ball[1]) if np.isfinite(ball[1]) else 0.0, options.kick_foot)
        sides = (
            [first]
            if options.kick_foot != "auto"
            else [first, "left" if first == "right" else "right"]
        )
        refusals = []
        for side in sides:
            try:
                where = kick_target(ball, side, None)
            except BallRefused as error:
                refusals.append(str(error))
                continue
            place = (float(ball[0]), float(ball[1]) if side == "right" else -float(ball[1]))
            why = workspace.refusal(place, direction if side == "right" else -direction)
            if why is None:
                return where
            refusals.append(f"ball at x={ball[0]:.3f} y={ball[1]:.3f} m, {side} foot: {why}")
        raise BallRefused(refusals[0])

    def plan(
        self,
        ball_position: ArrayLike,
        target: ArrayLike | None = None,
        *,
        contact_speed: float | None = None,
        aim: float | None = None,
    ) -> KickPlan:
        """Plan a kick of the ball at ``ball_position`` (base_footprint, m) that rests at
        ``target`` (base_footprint, m; None: straight ahead, ``default_distance``).

        ``contact_speed`` (m/s) replaces the speed the distance asks for and ``aim`` (rad from
        base_footprint's +x) the direction the target asks to strike along (the calibration itself
        plans so: no distance or direction law is needed for them). Raises
        :class:`~dmp_kick.core.kick_geometry.BallRefused` for a ball that must not be kicked,
        :class:`TargetRefused` for a target that cannot be served, and :class:`KickUnreachable` when
        the joints cannot follow the plan (:class:`JointSpeedExceeded` for a joint's speed, once
        a slower strike within ``joint_speed_slack`` of the distance has been tried too; never
        for a ``contact_speed`` given); the message says why.
        """
        started = time.perf_counter()
        request = self.request(ball_position, target, contact_speed=contact_speed, aim=aim)
        ball = np.asarray(ball_position, dtype=float)
        try:
            plan = self._plan(ball, request, request.contact_speed)
        except JointSpeedExceeded as too_fast:
            if contact_speed is not None:
                raise  # a speed fixed by hand is planned as asked or not at all
            plan = self._slower_plan(ball, target, aim, request, too_fast)
        plan.planning_time = time.perf_counter() - started
        return plan

    def _slower_plan(
        self,
        ball: Array,
        target: ArrayLike | None,
        aim: float | None,
        request: KickRequest,
        too_fast: JointSpeedExceeded,
    ) -> KickPlan:
        """The kick struck at the fastest contact speed the joints allow, if its predicted
        distance stays within ``joint_speed_slack`` of the request; else ``too_fast``. Joint
        speeds scale about with the contact speed (not exactly: the wind-up is scaled too), so
        the speed is lowered by the excess ratio until the plan passes, at most three times."""
        model, slack = self.calibration, self.options.joint_speed_slack
        if model is None or slack == 0.0:
            raise too_fast
        shortest = (1.0 - slack) * request.distance
        speed, excess = request.contact_speed, too_fast.excess
        for _ in range(3):
            # 0.1 % under the ratio: the sampled joint speeds are not exactly proportional.
            speed *= 0.999 * excess.limit / excess.needed
            try:
                slower = self.request(ball, target, contact_speed=speed, aim=aim)
            except TargetRefused:
                raise too_fast from None  # the direction law leaves its aims at that speed
            if model.rest_distance(speed, slower.place, slower.aim) < shortest:
                raise too_fast
            try:
                plan = self._plan(ball, slower, speed)
            except JointSpeedExceeded as again:
                excess = again.excess
                continue
            plan.speed_limited_by = too_fast.excess.joint
            return plan
        raise too_fast

    def _plan(self, ball: Array, request: KickRequest, speed: float) -> KickPlan:
        options, model, solver = self.options, self.com_model, self.ik
        where = f"kick to ball {np.round(ball, 3).tolist()}"
        # Failing with the edge's middle, the ball is met off it, towards the inner side: slow
        # kicks of balls in front of the support foot's inner edge, struck with the sole less
        # turned than fast ones, grazed it by 0.1-1.5 mm at the strike itself.
        try:
            strike, foot_plan, foot_rotation, follow_through = self._clear_foot(
                where, request, speed, inward=False
            )
        except KickUnreachable as centred:
            try:
                strike, foot_plan, foot_rotation, follow_through = self._clear_foot(
                    where, request, speed, inward=True
                )
            except KickUnreachable:
                raise centred from None  # the ball met with the edge's middle says why
        foot = foot_plan.position
        samples = len(foot)
        times = np.arange(samples) * options.dt
        if samples not in self._patterns:
            self._patterns[samples] = _pelvis_pattern(self.primitive, samples, options.dt)
        pattern = self._patterns[samples].copy()
        lower, upper = kick_zmp_bounds(foot, options)
        correction = np.zeros((samples, 2))
        rounds = 1 if options.method == "none" else 1 + options.momentum_correction_iterations
        previous = None  # the last round's pelvis plan: the QP starts from its active set
        for round_ in range(rounds):
            try:
                pelvis_plan = plan_pelvis(
                    options.dt,
                    foot,
                    foot_plan.acceleration,
                    pattern,
                    model,
                    lower - correction,
                    upper - correction,
                    start_position=np.array(PELVIS_REST),
                    start_velocity=np.zeros(3),
                    method=options.method,
                    warm_start=previous,
                )
            except PelvisPlanRefused as error:
                raise KickUnreachable(f"{where}: {error}") from error
            previous, pelvis = pelvis_plan, pelvis_plan.position
            if options.com_correction and options.method != "none":
                pelvis = correct_pelvis_for_com(
                    solver, pelvis, foot, model, options.com_correction_iterations, foot_rotation
                )
            # Only the last round's solution is the plan's: the others skip the pinocchio check.
            last = round_ + 1 == rounds
            solution = solver.solve(pelvis, foot, foot_rotation, verify=options.verify_ik and last)
            if not solution.report.reachable:
                raise KickUnreachable(f"{where}: {solution.report.describe()}")
            if round_ + 1 < rounds:
                # The multibody ZMP of this plan against its eq. 5 ZMP: the next pelvis keeps
                # eq. 5's ZMP inside the bounds moved by the difference (centroidal.py).
                multibody, _ = self.centroidal.zmp(
                    options.dt, pelvis, solution.report.torso_yaw, solution.positions
                )
                correction = multibody - pelvis_plan.zmp
        joint_velocities = np.gradient(solution.positions, options.dt, axis=0)
        if (too_fast := velocity_excess(solution.joint_names, joint_velocities)) is not None:
            raise JointSpeedExceeded(
                f"{where}: {too_fast.describe()}{self._slower(request, speed, too_fast)}", too_fast
            )

        side = request.kick_side
        names, joints = solution.joint_names, solution.positions
        if side == "left":
            names, joints = mirror_joints(names, joints)
        predicted = np.full(2, np.nan)
        if self.calibration is not None:
            distance = self.calibration.rest_distance(speed, request.place, request.aim)
            leaves = self.calibration.direction(request.aim, speed)
            rest_in_support = request.ball_in_support + distance * np.array(
                [math.cos(leaves), math.sin(leaves), 0.0]
            )
            predicted = support_to_footprint(mirror_if_left(rest_in_support, side), side)[:2]
        orientation = foot_plan.orientation if side == "right" else mirror(foot_plan.orientation)
        angular = foot_plan.angular_velocity * (
            1.0 if side == "right" else np.array([-1.0, 1.0, -1.0])
        )
        return KickPlan(
            kick_side=side,
            method=options.method,
            ball=ball.copy(),
            contact_point=mirror_if_left(foot[foot_plan.contact], side),
            contact_index=foot_plan.contact,
            times=times,
            foot=mirror_if_left(foot, side),
            foot_velocity=mirror_if_left(foot_plan.velocity, side),
            foot_acceleration=mirror_if_left(foot_plan.acceleration, side),
            foot_orientation=orientation,
            foot_angular_velocity=angular,
            pelvis=mirror_if_left(pelvis, side),
            pelvis_velocity=mirror_if_left(pelvis_plan.velocity, side),
            pelvis_acceleration=mirror_if_left(pelvis_plan.acceleration, side),
            pelvis_pattern=mirror_if_left(pattern, side),
            zmp=mirror_if_left(pelvis_plan.zmp, side),
            zmp_correction=mirror_if_left(correction, side),
            zmp_lower=lower if side == "right" else _mirror_bounds(lower, upper)[0],
            zmp_upper=upper if side == "right" else _mirror_bounds(lower, upper)[1],
            joint_names=names,
            joint_positions=joints,
            joint_velocities=np.gradient(joints, options.dt, axis=0),
            ik_report=solution.report,
            com_model=model,
            contact_velocity=mirror_if_left(foot_plan.strike_velocity, side),
            direction=request.direction if side == "right" else -request.direction,
            aim=request.aim if side == "right" else -request.aim,
            predicted_rest=predicted,
            target=None if request.target is None else request.target.copy(),
            model_pelvis=mirror_if_left(pelvis_plan.position, side),
            follow_through=follow_through,
            inward_strike=strike.inward,
        )

    def _clear_foot(
        self, where: str, request: KickRequest, speed: float, inward: bool
    ) -> tuple[StrikeGeometry, FootPlan, Array, float]:
        """The strike (``inward``: off the edge's middle), the first foot plan whose sole clears
        the support foot, its sole rotations and its follow-through; KickUnreachable (the last
        follow-through's reason) if none does.

        Followed through along an inward strike from in front of the support foot, the sole
        swept 2-25 mm into the support foot 40-70 ms after contact, below the shell's top:
        straight ahead, or turned away from it (``INWARD_FOLLOW_THROUGHS``), it may pass."""
        options = self.options
        strike = strike_geometry(
            request.aim, options.strike_height, options.swing_share, inward=inward
        )
        follow_throughs = (strike.swing_direction,)
        if strike.swing_direction > 0.0:
            follow_throughs += INWARD_FOLLOW_THROUGHS
        for follow_through in follow_throughs:
            foot_plan = plan_foot(
                *(self.primitive, request.ball_in_support, strike, speed),
                *(options.dt, options.time_scale, follow_through),
            )
            rotation = quaternion_to_matrix(foot_plan.orientation)
            refusal = self._sole_refusal(where, foot_plan.position, rotation)
            if refusal is None:
                return strike, foot_plan, rotation, follow_through
        raise KickUnreachable(refusal)

    def _sole_refusal(self, where: str, foot: Array, foot_rotation: Array) -> str | None:
        """Why the kicking sole may not pass the support sole so (closer than
        ``options.sole_clearance`` while lower than the foot shell), or None."""
        low = np.flatnonzero(foot[:, 2] < FOOT_SHELL_HEIGHT)
        if len(low) == 0:
            return None
        yaw = np.arctan2(foot_rotation[low, 1, 0], foot_rotation[low, 0, 0])
        nearest, gap = least_sole_clearance(foot[low], yaw)
        if gap >= self.options.sole_clearance:
            return None
        passes = (
            f"pass {1000 * gap:.1f} mm from" if gap >= 0.0 else f"overlap by {-1000 * gap:.1f} mm"
        )
        return (
            f"{where}: the kicking sole would {passes} the support foot at "
            f"{low[nearest] * self.options.dt:.2f} s (the shells need "
            f"{1000 * self.options.sole_clearance:.0f} mm)"
        )

    def _slower(self, request: KickRequest, speed: float, excess: VelocityExcess) -> str:
        """What a slower kick would reach, for a refusal that names a joint speed: the joint
        speeds of a swing scale about with its contact speed."""
        if self.calibration is None:
            return ""
        slower = speed * excess.limit / excess.needed
        if slower < self.calibration.min_speed:
            return ""
        reach = self.calibration.rest_distance(slower, request.place, request.aim)
        return f"; from this ball the kick reaches about {reach:.1f} m at most"


def plan_kick(
    primitive: KickPrimitive,
    ball_position: Array,
    options: PlanOptions = PlanOptions(),
    com_model: ComModel | None = None,
    ik: KickIK | None = None,
    *,
    target: ArrayLike | None = None,
    calibration: DistanceModel | None = None,
    workspace_map: WorkspaceMap | None = None,
) -> KickPlan:
    """One plan with a planner built for it: a convenience for one-off calls (a
    :class:`KickPlanner` built once plans every further ball without rebuilding)."""
    planner = KickPlanner(
        primitive,
        options,
        calibration=calibration,
        workspace_map=workspace_map,
        com_model=com_model,
        ik=ik,
        warm_up=False,
    )
    return planner.plan(ball_position, target)


@dataclass(frozen=True)
class VelocityExcess:
    """A joint a trajectory drives faster than its motor allows (rad/s), first at ``sample``."""

    joint: str
    needed: float
    limit: float
    sample: int

    def describe(self) -> str:
        return (
            f"{self.joint} needs {self.needed:.2f} rad/s at sample {self.sample}, "
            f"above its {self.limit:.2f} rad/s limit"
        )


def velocity_excess(names: tuple[str, ...], velocities: Array) -> VelocityExcess | None:
    """The joint a trajectory drives furthest beyond its motor's no-load speed (the table's),
    or None when every joint stays within its limit."""
    limits = _velocity_limits(names)
    ratio = np.abs(velocities) / limits
    sample, column = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    if ratio[sample, column] <= 1.0:
        return None
    return VelocityExcess(
        names[column], float(abs(velocities[sample, column])), float(limits[column]), int(sample)
    )


@cache
def _velocity_limits(names: tuple[str, ...]) -> Array:
    """The motors' no-load speeds (rad/s) of ``names``, looked up once per joint list."""
    limits = np.array([joint(name).velocity for name in names])
    limits.flags.writeable = False
    return limits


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
    partners, signs = _mirror_columns(names)
    # A sign of ±1 changes no bits but the sign: the same angles as column by column.
    return names, signs * positions[:, partners]


@cache
def _mirror_columns(names: tuple[str, ...]) -> tuple[NDArray[np.intp], Array]:
    """Each column's partner in the mirror and its sign (``mirror_joints``), once per list."""
    index = {name: i for i, name in enumerate(names)}
    partners, signs = [], []
    for name in names:
        swapped = {"L": "R", "R": "L"}.get(name[0], "") + name[1:]
        partners.append(index[swapped] if swapped in index else index[name])
        signs.append(-1.0 if name.endswith(_SIGN_FLIPPED) else 1.0)
    columns, factors = np.array(partners, dtype=np.intp), np.array(signs)
    columns.flags.writeable = factors.flags.writeable = False
    return columns, factors
