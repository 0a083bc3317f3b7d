"""Leg inverse kinematics for the kick (paper section 2.3): pelvis point and foot pose to joints.

Constraints. The support sole stands flat at the origin of the support-sole frame S, unturned
(it is on the floor); the torso is erect (roll = pitch = 0: the paper's erect upper body); the
arms and head hold StandInit; the two HipYawPitch joints share one angle (one motor on NAO).
The targets are the pelvis point P and the kicking sole's pose in S: its origin E and its
rotation (yaw and pitch are what a kick uses; roll is accepted within the joint limits).

What is left free. Unknowns: 11 leg angles (12, one shared) and the torso's pose in S (6), 17 in
all. Constraints: the support sole's pose (6), the kicking sole's pose (6), P (3), the torso's
roll and pitch (2), 17 as well. So nothing is free and something the targets do not fix must
give: the torso's yaw ψ about the vertical. A kicking sole yawed by φ needs HipYawPitch θ ≠ 0;
the shared motor turns the support hip by the same θ, and the support leg's five other joints
cannot then keep its sole unturned under an unturned torso; turning the erect torso by ψ lets
both legs meet their soles exactly. Nothing else could give: under an unturned torso the
support leg's six joints are all taken by its sole's pose, whose one solution on NAO's branch is
the feet-flat one with θ = 0, so no freedom of the kicking sole (its roll, say) could buy it a
yaw. To first order θ turns a flat sole by −σθ/√2 against the torso (σ = +1 left, −1 right: the
vertical component of the 45° axis), so the turn is shared between the hips:
θ ≈ σ_kick √2 (ψ − φ) = σ_support √2 ψ gives ψ ≈ φ/2 and |θ| ≈ |φ|/√2 (test_ik.py holds the
solver to it within 0.025 at the rest stance for |φ| ≤ 45°).

Alternatives. B-Human's ``InverseKinematic::calcLegJoints`` takes both feet in torso
coordinates, solves each leg's own HipYawPitch, blends the two by a ratio into the shared one
and then places each sole's position and normal with the five remaining joints, so a sole's
yaw about its normal is off by its share of the difference. On a support foot that error is a
turn of the whole robot about the sole, which also swings the pelvis and the kicking foot
about it in the world; the ratio only chooses which foot is wrong. Here both soles are exact in
S and the erect torso takes the turn instead; the pelvis stays at P. Holding the torso
unturned would need a turned support sole (impossible on the floor) or a kicking sole turned
less than asked (a wrong ball direction).

Solution. P is the midpoint of the two HipYawPitch origins, so under the torso turned by ψ the
hips are at P ± R_z(ψ)(0, HipOffsetY, 0). Each leg then has a closed form for any sole pose
(``solve_leg_pose``): with the HipYawPitch axis written as R_x(φ) e_z (φ = ±45°, read from the
model table) the leg is a yaw-roll-pitch hip, a pitch knee and a pitch-roll ankle; the hip seen
from the ankle gives the knee and the ankle, the remaining rotation gives the hip as a z-x-y
Euler sequence. The HipYawPitch one leg needs is −σ arg z(ψ) with z linear in (cos ψ, sin ψ)
(``hip_yaw_pitch_phasor``), so ψ solves arg(z_kick z_support) = 0, by a vectorised Newton on all
samples at once, a few steps from ψ = 0 (the mismatch is nearly linear in ψ). A flat, unturned
kicking sole (no rotation given, or the identity on every sample) keeps the feet-flat closed
form of ``solve_leg`` with HipYawPitch 0 and ψ 0, the same numbers bit for bit as before the
pose IK.

pinocchio then checks every sample by forward kinematics (kicking-sole position and rotation,
the support sole's pose as seen from the torso, the torso's roll, pitch and yaw), so a solution
is never trusted without the full model. A target out of reach or a joint beyond its limit is
reported (how far, which joint, which sample) in an :class:`IKReport`; nothing is clipped
silently.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import (
    AXIS_LEFT_HIP_YAW_PITCH,
    AXIS_RIGHT_HIP_YAW_PITCH,
    FOOT_HEIGHT,
    HIP_OFFSET_Y,
    HIP_OFFSET_Z,
    STAND_INIT,
    THIGH_LENGTH,
    TIBIA_LENGTH,
    joint_limits,
    joint_names,
    leg_joints,
)

Array = NDArray[np.float64]

SIDES = ("left", "right")


def side_sign(side: str) -> float:
    """+1 for the left leg (hip at +y), −1 for the right leg."""
    if side not in SIDES:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return 1.0 if side == "left" else -1.0


def leg_joint_names(side: str) -> tuple[str, ...]:
    prefix = "L" if side_sign(side) > 0 else "R"
    return tuple(
        prefix + joint
        for joint in ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
    )


@dataclass(frozen=True)
class LimitViolation:
    joint: str
    sample: int
    value: float
    lower: float
    upper: float

    @property
    def excess(self) -> float:
        """How far beyond the limit, rad (positive)."""
        return max(self.lower - self.value, self.value - self.upper)


@dataclass
class IKReport:
    """Reachability of a solved kick: empty lists and zero ``out_of_reach`` mean fully reachable.

    The ``fk_*`` figures are pinocchio's forward kinematics of every sample, measured in the
    support sole frame its own FK gives (so they check the support sole's pose too); they stay 0
    when the check was not asked for.
    """

    out_of_reach: Array  # (T,) m the ankle target lies beyond the leg's reach, per sample
    torso_yaw: Array  # (T,) rad the solver turned the erect torso about z in S
    hip_yaw_pitch: Array  # (T,) rad the shared HipYawPitch angle it chose
    limit_violations: list[LimitViolation] = field(default_factory=list)
    fk_position_error: float = 0.0  # max error of the pelvis point and the kicking sole, m
    fk_orientation_error: float = 0.0  # max angle between kicking-sole rotation and target, rad
    fk_torso_tilt: float = 0.0  # max torso roll/pitch: its z axis from S's vertical, rad
    fk_torso_yaw_error: float = 0.0  # max |torso yaw − the chosen torso_yaw|, rad

    @property
    def reachable(self) -> bool:
        return not self.limit_violations and float(np.max(self.out_of_reach, initial=0.0)) == 0.0

    def describe(self) -> str:
        if self.reachable:
            return "reachable"
        parts = []
        if np.any(self.out_of_reach > 0.0):
            worst = int(np.argmax(self.out_of_reach))
            parts.append(
                f"target {1000 * self.out_of_reach[worst]:.1f} mm beyond the leg's reach "
                f"at sample {worst}"
            )
        if self.limit_violations:
            worst_limit = max(self.limit_violations, key=lambda v: v.excess)
            parts.append(
                f"{len(self.limit_violations)} joint-limit violations, worst {worst_limit.joint} "
                f"= {worst_limit.value:.3f} rad at sample {worst_limit.sample} "
                f"(limits {worst_limit.lower:.3f} .. {worst_limit.upper:.3f}, "
                f"{worst_limit.excess:.3f} rad beyond)"
            )
        return "; ".join(parts)


@dataclass
class IKSolution:
    joint_names: tuple[str, ...]
    positions: Array  # (T, J) rad, columns in ``joint_names`` order
    report: IKReport


def solve_leg(hip: Array, ankle: Array, side: str) -> tuple[Array, Array]:
    """Closed-form feet-flat leg angles for hip → ankle vectors, HipYawPitch = 0.

    ``hip`` and ``ankle`` are (T,3) positions in torso-aligned axes. Returns ((T,5) angles in the
    order HipRoll, HipPitch, KneePitch, AnklePitch, AnkleRoll; (T,) distance beyond reach).
    """
    side_sign(side)
    d = ankle - hip
    # Hip roll turns the leg plane about x; inside that plane the thigh–tibia pair is planar.
    roll = np.arctan2(d[:, 1], -d[:, 2])
    height = np.hypot(d[:, 1], d[:, 2])
    reach = np.hypot(d[:, 0], height)
    longest = THIGH_LENGTH + TIBIA_LENGTH
    shortest = abs(THIGH_LENGTH - TIBIA_LENGTH)
    out_of_reach = np.maximum(reach - longest, 0.0) + np.maximum(shortest - reach, 0.0)
    cos_knee = (reach**2 - THIGH_LENGTH**2 - TIBIA_LENGTH**2) / (2.0 * THIGH_LENGTH * TIBIA_LENGTH)
    knee = np.arccos(np.clip(cos_knee, -1.0, 1.0))
    swing = np.arctan2(-d[:, 0], height)
    hip_pitch = swing - np.arctan2(
        TIBIA_LENGTH * np.sin(knee), THIGH_LENGTH + TIBIA_LENGTH * np.cos(knee)
    )
    # Feet flat with the torso upright: the ankle undoes the hip's pitch and roll.
    ankle_pitch = -(hip_pitch + knee)
    ankle_roll = -roll
    return np.column_stack([roll, hip_pitch, knee, ankle_pitch, ankle_roll]), out_of_reach


def hip_axis_tilt(side: str) -> float:
    """Angle φ with HipYawPitch = R_x(φ) R_z(−σθ) R_x(−φ), σ = ``side_sign``: the 45° pelvis axis.

    Read from the model table's axis (0, a_y, a_z) = R_x(φ)(0, 0, −σ).
    """
    sign = side_sign(side)
    axis = AXIS_LEFT_HIP_YAW_PITCH if sign > 0 else AXIS_RIGHT_HIP_YAW_PITCH
    return math.atan2(sign * axis[1], -sign * axis[2])


def solve_leg_pose(hip_to_ankle: Array, sole_rotation: Array, side: str) -> tuple[Array, Array]:
    """Closed-form 6-DOF leg angles for the ankle's position and the sole's rotation.

    ``hip_to_ankle`` (T,3) and ``sole_rotation`` (T,3,3) are in torso axes, from the leg's
    HipYawPitch origin. Returns ((T,6) angles in the order of ``leg_joint_names``; (T,) distance
    beyond reach, the knee then clipped straight or folded). The branch is NAO's: knee bent
    forward (≥ 0), hip above the ankle along the sole normal, |HipRoll − φ| < 90°.
    """
    sign = side_sign(side)
    tilt = hip_axis_tilt(side)
    p, rotation = hip_to_ankle, sole_rotation
    # The hip seen from the ankle, in sole axes: only the knee and the two ankle joints move it.
    hip = -np.einsum("nji,nj->ni", rotation, p)
    reach = np.linalg.norm(p, axis=1)
    longest = THIGH_LENGTH + TIBIA_LENGTH
    shortest = abs(THIGH_LENGTH - TIBIA_LENGTH)
    out_of_reach = np.maximum(reach - longest, 0.0) + np.maximum(shortest - reach, 0.0)
    cos_knee = (reach**2 - THIGH_LENGTH**2 - TIBIA_LENGTH**2) / (2.0 * THIGH_LENGTH * TIBIA_LENGTH)
    knee = np.arccos(np.clip(cos_knee, -1.0, 1.0))
    # hip = R_x(−roll) R_y(−pitch) (−L1 sin k, 0, L2 + L1 cos k): roll, then pitch in that plane.
    ankle_roll = np.arctan2(hip[:, 1], hip[:, 2])
    ankle_pitch = np.arctan2(
        -THIGH_LENGTH * np.sin(knee), TIBIA_LENGTH + THIGH_LENGTH * np.cos(knee)
    ) - np.arctan2(hip[:, 0], np.hypot(hip[:, 1], hip[:, 2]))
    # What the three hip joints must turn: R_x(−φ) R R_x(−roll) R_y(−(knee + pitch)), which is
    # R_z(−σ·HipYawPitch) R_x(HipRoll − φ) R_y(HipPitch), a z-x-y Euler sequence.
    hip_turn = (
        _rotation_x(np.array([-tilt])) @ rotation @ _rotation_xy(-ankle_roll, -(knee + ankle_pitch))
    )
    yaw = np.arctan2(-hip_turn[:, 0, 1], hip_turn[:, 1, 1])
    roll = np.arctan2(hip_turn[:, 2, 1], np.hypot(hip_turn[:, 0, 1], hip_turn[:, 1, 1]))
    pitch = np.arctan2(-hip_turn[:, 2, 0], hip_turn[:, 2, 2])
    angles = np.column_stack([-sign * yaw, roll + tilt, pitch, knee, ankle_pitch, ankle_roll])
    return angles, out_of_reach


#: Torso-yaw Newton iterations: they stop when every sample's two HipYawPitch angles agree to
#: this (rad), or after the last one (targets far beyond the legs' joint ranges).
TORSO_YAW_TOLERANCE = 1e-13
TORSO_YAW_ITERATIONS = 12
#: The largest step of one iteration, rad: keeps Newton inside the region where the HipYawPitch
#: mismatch is monotone in the torso yaw.
_TORSO_YAW_STEP = 0.3


def hip_yaw_pitch_phasor(ankle_from_pelvis: Array, sole_rotation: Array, side: str) -> Array:
    """Coefficients (3,T) complex of z(ψ) = a₀ + a₁ cos ψ + a₂ sin ψ, whose argument gives the
    HipYawPitch one leg needs under the torso turned by ψ: θ₀(ψ) = −σ arg z(ψ).

    ``ankle_from_pelvis`` (T,3) and ``sole_rotation`` R (T,3,3) are in S. ``solve_leg_pose``
    gives θ₀ = −σ atan2(N, D) from the hip seen from the ankle, h = −Rᵀ(d − R_z(ψ)(0, σ y_hip,
    0)) (only its y and z, which set the ankle roll), and columns y, z of the rows x, y of
    Q = R_x(−φ) R_z(−ψ) R: N = h_y Q'₀₂ − h_z Q'₀₁, D = h_z Q'₁₁ − h_y Q'₁₂. Both are linear in
    (cos ψ, sin ψ): R_z(−ψ) turns rows x and y of R, which leaves their 2×2 minors unchanged,
    so the products of two turned rows lose their ψ. The knee plays no part.
    """
    sign = side_sign(side)
    tilt = hip_axis_tilt(side)
    cos_tilt, sin_tilt = math.cos(tilt), math.sin(tilt)
    hip = sign * HIP_OFFSET_Y
    r = sole_rotation
    # The ψ-free part of h: −Rᵀd, components y and z.
    a_y = -np.einsum("ni,ni->n", r[:, :, 1], ankle_from_pelvis)
    a_z = -np.einsum("ni,ni->n", r[:, :, 2], ankle_from_pelvis)
    r01, r02, r11, r12 = r[:, 0, 1], r[:, 0, 2], r[:, 1, 1], r[:, 1, 2]
    r21, r22 = r[:, 2, 1], r[:, 2, 2]
    n = (
        hip * (r11 * r02 - r12 * r01),
        a_y * r02 - a_z * r01,
        a_y * r12 - a_z * r11,
    )
    d = (
        sin_tilt * (a_z * r21 - a_y * r22),
        cos_tilt * (a_z * r11 - a_y * r12) + hip * sin_tilt * (r12 * r21 - r11 * r22),
        -cos_tilt * (a_z * r01 - a_y * r02) - hip * sin_tilt * (r02 * r21 - r01 * r22),
    )
    return np.array([d[i] + 1j * n[i] for i in range(3)])


def _solve_torso_yaw(legs: tuple[tuple[str, Array, Array], ...]) -> Array:
    """The torso yaw ψ (T,) at which both legs need one HipYawPitch angle: vectorised Newton.

    ``legs`` holds (side, ankle − P in S, sole rotation in S) of the kicking and the support
    leg. With σ_support = −σ_kick, θ_kick = θ_support is arg(z_kick z_support) = 0 (mod 2π);
    the root taken is the one Newton reaches from the unturned torso. To first order a
    HipYawPitch θ turns a flat sole by −σθ/√2 against the torso (the axis's vertical component),
    so that argument falls by ≈ 2√2 per radian of ψ: the fallback slope.
    """
    (kick_side, kick_ankle, kick_rotation), (support_side, support_ankle, support_rotation) = legs
    kick = hip_yaw_pitch_phasor(kick_ankle, kick_rotation, kick_side)
    support = hip_yaw_pitch_phasor(support_ankle, support_rotation, support_side)
    model_slope = -2.0 * math.sqrt(2.0)
    yaw = np.zeros(len(kick_ankle))
    for _ in range(TORSO_YAW_ITERATIONS):
        cos_yaw, sin_yaw = np.cos(yaw), np.sin(yaw)
        z_kick = kick[0] + kick[1] * cos_yaw + kick[2] * sin_yaw
        z_support = support[0] + support[1] * cos_yaw + support[2] * sin_yaw
        mismatch = np.angle(z_kick * z_support)
        if float(np.max(np.abs(mismatch), initial=0.0)) <= TORSO_YAW_TOLERANCE:
            break
        # d arg z / dψ = Im(z′/z), z′ = a₂ cos ψ − a₁ sin ψ.
        slope = (
            (kick[2] * cos_yaw - kick[1] * sin_yaw) / z_kick
            + (support[2] * cos_yaw - support[1] * sin_yaw) / z_support
        ).imag
        # A slope of the wrong sign (far beyond the joint ranges) steps with the model's.
        slope = np.where(slope < 0.0, slope, model_slope)
        yaw = yaw - np.clip(mismatch / slope, -_TORSO_YAW_STEP, _TORSO_YAW_STEP)
    return yaw


class KickIK:
    """Pelvis point P and kicking-sole pose (E and rotation, in S) to all 26 NAO joint angles."""

    def __init__(self, kick_side: str = "right") -> None:
        self.kick_side = kick_side
        self.support_side = "left" if side_sign(kick_side) < 0 else "right"
        self.joint_names = joint_names()
        self._limits = joint_limits()
        self._lower = np.array([self._limits[name][0] for name in self.joint_names])
        self._upper = np.array([self._limits[name][1] for name in self.joint_names])
        self._index = {name: i for i, name in enumerate(self.joint_names)}
        self._posture = np.array([STAND_INIT.get(name, 0.0) for name in self.joint_names])
        full = load_pinocchio_model()
        full_q_index = {full.names[j]: full.joints[j].idx_q for j in range(1, full.njoints)}
        self._full_q_columns = np.array([full_q_index[name] for name in self.joint_names])
        self._full_neutral = pin.neutral(full)
        posture_q = self._full_neutral.copy()
        posture_q[self._full_q_columns] = self._posture
        # The upper body stays in StandInit (section 2.3: upper body erect), so a model with
        # only the twelve leg joints free, arms and head fused into the torso, has the same sole
        # frames and the same whole-body COM as the 26-joint one at half the joints per sample.
        legs = {name for side in SIDES for name in leg_joints(side)}
        self._upper_columns = np.array([i for i, n in enumerate(self.joint_names) if n not in legs])
        self._model = pin.buildReducedModel(
            full, [full.getJointId(n) for n in self.joint_names if n not in legs], posture_q
        )
        self._data = self._model.createData()
        q_index = {
            self._model.names[j]: self._model.joints[j].idx_q for j in range(1, self._model.njoints)
        }
        # Leg column i of a joint-angle row goes to q[self._q_columns[i]]: one fancy-indexed
        # assignment instead of a per-joint Python loop (that loop was half of the IK check).
        self._leg_columns = np.array([i for i, n in enumerate(self.joint_names) if n in legs])
        self._q_columns = np.array([q_index[self.joint_names[i]] for i in self._leg_columns])
        self._neutral = pin.neutral(self._model)
        # The fixed-base torso's inertia (with the fused arms and head) sits on the universe
        # joint, which pinocchio's COM leaves out (see dmp_kick.model.center_of_mass); its share
        # is constant, so it is read once.
        root = self._model.inertias[0]
        self._root_mass = float(root.mass)
        self._root_lever = np.array(root.lever)
        # The moving bodies' mass as center_of_mass takes it, data.mass[0] after a COM call
        # (computeTotalMass sums in another order and differs in the last bit).
        pin.centerOfMass(self._model, self._data, self._neutral)
        self._moving_mass = float(self._data.mass[0])
        self._sole_frame = {
            side: self._model.getFrameId("l_sole" if side == "left" else "r_sole") for side in SIDES
        }

    def hip_positions(self, pelvis: Array, side: str) -> Array:
        """The leg's HipYawPitch origins (T,3) in S under the unturned torso."""
        return pelvis + np.array([0.0, side_sign(side) * HIP_OFFSET_Y, 0.0])

    def solve(
        self,
        pelvis: ArrayLike,
        foot: ArrayLike,
        foot_rotation: ArrayLike | None = None,
        verify: bool = True,
    ) -> IKSolution:
        """Joint angles (T,26) for pelvis P (T,3), kicking sole E (T,3) and its rotation in S.

        ``foot_rotation`` (T,3,3) is the kicking sole's orientation in S (columns: its axes);
        None, or the identity on every sample, is the flat unturned sole of the feet-flat
        solution.
        """
        pelvis, foot, foot_rotation = _targets(pelvis, foot, foot_rotation)
        positions, out_of_reach, torso_yaw = self._angles(pelvis, foot, foot_rotation)
        report = IKReport(
            out_of_reach=out_of_reach,
            torso_yaw=torso_yaw,
            hip_yaw_pitch=positions[:, self._index[leg_joint_names(self.kick_side)[0]]].copy(),
            limit_violations=self._limit_violations(positions),
        )
        if verify:
            (
                report.fk_position_error,
                report.fk_orientation_error,
                report.fk_torso_tilt,
                report.fk_torso_yaw_error,
            ) = self._fk_errors(positions, pelvis, foot, foot_rotation, torso_yaw)
        return IKSolution(joint_names=self.joint_names, positions=positions, report=report)

    def joint_angles(
        self, pelvis: ArrayLike, foot: ArrayLike, foot_rotation: ArrayLike | None = None
    ) -> Array:
        """The joint angles of ``solve`` without its report (no limit scan, no pinocchio check).

        For loops that only need the posture, such as the COM correction: a diverged plan has
        hundreds of limit violations per solve, and listing them dominated such a loop.
        """
        return self._angles(*_targets(pelvis, foot, foot_rotation))[0]

    def _angles(
        self, pelvis: Array, foot: Array, foot_rotation: Array | None
    ) -> tuple[Array, Array, Array]:
        """Joint angles (T,26), distance beyond the legs' reach (T,) and torso yaw (T,)."""
        if foot_rotation is None:
            return (*self._flat_angles(pelvis, foot), np.zeros(len(pelvis)))
        return self._pose_angles(pelvis, foot, foot_rotation)

    def _flat_angles(self, pelvis: Array, foot: Array) -> tuple[Array, Array]:
        """Both soles flat and unturned: HipYawPitch 0, torso unturned, each leg in closed form
        as a roll-pitch-pitch-pitch-roll chain."""
        ankle_above_sole = np.array([0.0, 0.0, FOOT_HEIGHT])
        positions = np.tile(self._posture, (len(pelvis), 1))
        out_of_reach = np.zeros(len(pelvis))
        for side, sole in ((self.support_side, np.zeros_like(foot)), (self.kick_side, foot)):
            angles, beyond = solve_leg(
                self.hip_positions(pelvis, side), sole + ankle_above_sole, side
            )
            names = leg_joint_names(side)
            positions[:, self._index[names[0]]] = 0.0
            for column, name in enumerate(names[1:]):
                positions[:, self._index[name]] = angles[:, column]
            out_of_reach = np.maximum(out_of_reach, beyond)
        return positions, out_of_reach

    def _pose_angles(
        self, pelvis: Array, foot: Array, foot_rotation: Array
    ) -> tuple[Array, Array, Array]:
        """The kicking sole in any pose: the torso yaw that makes the two legs' HipYawPitch one
        angle, then each leg's 6-joint closed form under that torso."""
        count = len(pelvis)
        support_rotation = np.broadcast_to(np.eye(3), (count, 3, 3))
        # The ankle sits FootHeight above the sole origin along the sole's normal.
        legs = (
            (self.kick_side, foot + FOOT_HEIGHT * foot_rotation[:, :, 2] - pelvis, foot_rotation),
            (self.support_side, np.array([0.0, 0.0, FOOT_HEIGHT]) - pelvis, support_rotation),
        )
        torso_yaw = _solve_torso_yaw(legs)
        turn_back = _rotation_z(-torso_yaw)
        positions = np.tile(self._posture, (count, 1))
        out_of_reach = np.zeros(count)
        shared = np.zeros(count)
        for side, ankle_from_pelvis, rotation in legs:
            # In torso axes from the hip: the torso turned by ψ carries the hip offset with it.
            hip_to_ankle = np.einsum("nij,nj->ni", turn_back, ankle_from_pelvis) - np.array(
                [0.0, side_sign(side) * HIP_OFFSET_Y, 0.0]
            )
            # The support sole's rotation is the identity: no product needed for it.
            in_torso = turn_back if rotation is support_rotation else turn_back @ rotation
            angles, beyond = solve_leg_pose(hip_to_ankle, in_torso, side)
            for column, name in enumerate(leg_joint_names(side)):
                positions[:, self._index[name]] = angles[:, column]
            shared += 0.5 * angles[:, 0]
            out_of_reach = np.maximum(out_of_reach, beyond)
        # One motor: both legs get the mean of their (converged, equal to ~1e-13) angles.
        for side in SIDES:
            positions[:, self._index[leg_joint_names(side)[0]]] = shared
        return positions, out_of_reach, torso_yaw

    def _limit_violations(self, positions: Array) -> list[LimitViolation]:
        """Every (joint, sample) beyond a limit, ordered by joint column, then by sample."""
        # One comparison over the whole (T, J) array; Python only touches the violations.
        outside = (positions < self._lower) | (positions > self._upper)
        columns, samples = np.nonzero(outside.T)
        # Gathered with numpy and turned into Python numbers in bulk (tolist), not per element.
        return [
            LimitViolation(self.joint_names[column], sample, value, lower, upper)
            for column, sample, value, lower, upper in zip(
                columns.tolist(),
                samples.tolist(),
                positions[samples, columns].tolist(),
                self._lower[columns].tolist(),
                self._upper[columns].tolist(),
                strict=True,
            )
        ]

    def to_configuration(self, joint_positions: Array) -> Array:
        """Configuration of the 26-joint model (``load_pinocchio_model``) for one row of angles."""
        row = np.asarray(joint_positions, dtype=float)
        if row.shape != (len(self.joint_names),):
            raise ValueError(f"expected {len(self.joint_names)} joint angles, got {row.shape}")
        q = self._full_neutral.copy()
        q[self._full_q_columns] = row
        return q

    def _configurations(self, joint_positions: Array) -> Array:
        """Leg-model configurations (T, nq) for rows of joint angles (T, 26), all at once."""
        q = np.tile(self._neutral, (len(joint_positions), 1))
        q[:, self._q_columns] = joint_positions[:, self._leg_columns]
        return q

    def com_in_support_frame(self, joint_positions: Array, pelvis: Array) -> Array:
        """Whole-body COM (T,3) in S with pinocchio, the torso erect above ``pelvis``.

        The torso's yaw about z is the one pinocchio's FK of the support leg gives (the support
        sole's placement after the COM pass); where HipYawPitch is exactly 0 it is exactly 0, as
        a roll-pitch-pitch-pitch-roll leg with a flat sole cannot turn the torso. The rows must
        be solutions of this solver: the support sole flat, the upper body in StandInit.
        """
        upper = joint_positions[:, self._upper_columns]
        if not np.array_equal(
            upper, np.broadcast_to(self._posture[self._upper_columns], upper.shape)
        ):
            raise ValueError("com_in_support_frame needs the arms and head in StandInit")
        moving = np.empty((len(joint_positions), 3))
        torso_yaw = np.zeros(len(joint_positions))
        turned = joint_positions[:, self._index[leg_joint_names(self.support_side)[0]]] != 0.0
        support_frame = self._sole_frame[self.support_side]
        model, data = self._model, self._data
        for i, q in enumerate(self._configurations(joint_positions)):
            moving[i] = pin.centerOfMass(model, data, q, False)
            if turned[i]:
                # The sole in torso axes is R_z(−ψ): its first row is (cos ψ, sin ψ, 0).
                sole = pin.updateFramePlacement(model, data, support_frame).rotation
                torso_yaw[i] = math.atan2(sole[0, 1], sole[0, 0])
        # dmp_kick.model.center_of_mass per sample, with its constant root terms hoisted out.
        com = (self._moving_mass * moving + self._root_mass * self._root_lever) / (
            self._moving_mass + self._root_mass
        )
        return turn_into_support_frame(com, torso_yaw, pelvis)

    def torso_yaws(self, joint_positions: Array) -> Array:
        """The torso's yaw (T,) about z in S of rows of this solver's joint angles (as
        ``com_in_support_frame`` reads it from the support leg's kinematics)."""
        torso_yaw = np.zeros(len(joint_positions))
        turned = joint_positions[:, self._index[leg_joint_names(self.support_side)[0]]] != 0.0
        support_frame = self._sole_frame[self.support_side]
        model, data = self._model, self._data
        for i, q in enumerate(self._configurations(joint_positions)):
            if turned[i]:
                pin.forwardKinematics(model, data, q)
                sole = pin.updateFramePlacement(model, data, support_frame).rotation
                torso_yaw[i] = math.atan2(sole[0, 1], sole[0, 0])
        return torso_yaw

    def _fk_errors(
        self,
        positions: Array,
        pelvis: Array,
        foot: Array,
        foot_rotation: Array | None,
        torso_yaw: Array,
    ) -> tuple[float, float, float, float]:
        """Max errors of the pelvis and kicking-sole positions, of the kicking sole's rotation,
        of the torso's roll/pitch and of its yaw, from pinocchio FK in the FK's own S.

        pinocchio computes the joint placements of every sample and the two sole frames; the
        rest (poses in the support sole frame, errors, rotation angles) is vectorised over the
        samples, which is what makes checking every sample affordable in the planning budget.
        """
        support_frame = self._sole_frame[self.support_side]
        kick_frame = self._sole_frame[self.kick_side]
        # Homogeneous 4x4 placements: one copy out of pinocchio per frame, not two.
        support = np.empty((len(positions), 4, 4))
        kick = np.empty((len(positions), 4, 4))
        model, data = self._model, self._data
        for i, q in enumerate(self._configurations(positions)):
            pin.forwardKinematics(model, data, q)
            support[i] = pin.updateFramePlacement(model, data, support_frame).homogeneous
            kick[i] = pin.updateFramePlacement(model, data, kick_frame).homogeneous
        support_rotation, support_translation = support[:, :3, :3], support[:, :3, 3]
        kick_rotation, kick_translation = kick[:, :3, :3], kick[:, :3, 3]
        # Express everything in the support sole frame: torso pose = support⁻¹.
        torso_rotation = np.swapaxes(support_rotation, 1, 2)
        torso_translation = -np.einsum("nij,nj->ni", torso_rotation, support_translation)
        kick_in_s_rotation = torso_rotation @ kick_rotation
        kick_in_s_translation = torso_translation + np.einsum(
            "nij,nj->ni", torso_rotation, kick_translation
        )
        pelvis_fk = torso_translation - torso_rotation[:, :, 2] * HIP_OFFSET_Z
        position_error = max(
            float(np.max(np.linalg.norm(kick_in_s_translation - foot, axis=1), initial=0.0)),
            float(np.max(np.linalg.norm(pelvis_fk - pelvis, axis=1), initial=0.0)),
        )
        rotation_error = (
            kick_in_s_rotation
            if foot_rotation is None
            else np.swapaxes(foot_rotation, 1, 2) @ kick_in_s_rotation
        )
        orientation_error = float(np.max(_rotation_angle(rotation_error), initial=0.0))
        # The torso's z axis against S's vertical (atan2 keeps the digits of tiny angles).
        tilt = np.arctan2(
            np.hypot(torso_rotation[:, 0, 2], torso_rotation[:, 1, 2]), torso_rotation[:, 2, 2]
        )
        yaw_difference = np.arctan2(torso_rotation[:, 1, 0], torso_rotation[:, 0, 0]) - torso_yaw
        yaw_error = np.abs(np.arctan2(np.sin(yaw_difference), np.cos(yaw_difference)))
        return (
            position_error,
            orientation_error,
            float(np.max(tilt, initial=0.0)),
            float(np.max(yaw_error, initial=0.0)),
        )


#: How far a foot rotation may be from orthonormal (max |RᵀR − I| entry) before it is refused.
ROTATION_TOLERANCE = 1e-9


def turn_into_support_frame(com: Array, torso_yaw: Array, pelvis: Array) -> Array:
    """COMs (T,3) in erect-torso axes (origin at the torso) to S, the torso turned by its yaw
    about z (cos 0 = 1 and sin 0 = 0 leave an unturned row's bits as they were)."""
    cos_yaw, sin_yaw = np.cos(torso_yaw), np.sin(torso_yaw)
    turned = np.column_stack(
        [
            cos_yaw * com[:, 0] - sin_yaw * com[:, 1],
            sin_yaw * com[:, 0] + cos_yaw * com[:, 1],
            com[:, 2],
        ]
    )
    return turned + pelvis + np.array([0.0, 0.0, HIP_OFFSET_Z])


def _targets(
    pelvis: ArrayLike, foot: ArrayLike, foot_rotation: ArrayLike | None = None
) -> tuple[Array, Array, Array | None]:
    """Pelvis and foot targets as (T,3) float arrays, the foot rotation as (T,3,3) or None (the
    identity on every sample is None); ValueError for bad shapes or values."""
    pelvis = np.atleast_2d(np.asarray(pelvis, dtype=float))
    foot = np.atleast_2d(np.asarray(foot, dtype=float))
    if pelvis.shape != foot.shape or pelvis.shape[1] != 3:
        raise ValueError(f"pelvis {pelvis.shape} and foot {foot.shape} must both be (T, 3)")
    if not (np.all(np.isfinite(pelvis)) and np.all(np.isfinite(foot))):
        raise ValueError("pelvis and foot targets must be finite")
    if foot_rotation is None:
        return pelvis, foot, None
    rotation = np.asarray(foot_rotation, dtype=float)
    if rotation.ndim == 2:
        rotation = rotation[None]
    if rotation.shape != (len(foot), 3, 3):
        raise ValueError(f"foot_rotation {rotation.shape} must be (T, 3, 3), T = {len(foot)}")
    if not np.all(np.isfinite(rotation)):
        raise ValueError("foot_rotation must be finite")
    if np.array_equal(rotation, np.broadcast_to(np.eye(3), rotation.shape)):
        return pelvis, foot, None
    # One global test first (cheap); the failing sample is looked for only when it fails.
    gram = np.ascontiguousarray(np.swapaxes(rotation, 1, 2)) @ rotation - np.eye(3)
    determinant = np.linalg.det(rotation)
    if np.max(np.abs(gram)) > ROTATION_TOLERANCE or np.min(determinant) < 0.0:
        error = np.max(np.abs(gram), axis=(1, 2))
        bad = int(np.argmax((error > ROTATION_TOLERANCE) | (determinant < 0.0)))
        raise ValueError(
            f"foot_rotation is not a rotation at sample {bad} (max |RᵀR − I| = "
            f"{error[bad]:.1e}, det = {determinant[bad]:.3f})"
        )
    return pelvis, foot, rotation


def _rotation_angle(rotation: Array) -> Array:
    """Angle (T,) of rotation matrices (T,3,3), i.e. ‖log3(R)‖, accurate near 0 as log3 is.

    atan2(|sin θ|, cos θ) from the skew part and the trace; arccos of the trace alone would lose
    half the digits for the tiny angles an exact IK gives.
    """
    skew = np.stack(
        [
            rotation[:, 2, 1] - rotation[:, 1, 2],
            rotation[:, 0, 2] - rotation[:, 2, 0],
            rotation[:, 1, 0] - rotation[:, 0, 1],
        ],
        axis=1,
    )
    trace = np.trace(rotation, axis1=1, axis2=2)
    return np.arctan2(0.5 * np.linalg.norm(skew, axis=1), 0.5 * (trace - 1.0))


def _rotation_x(angle: Array) -> Array:
    """Rotations (T,3,3) about x by ``angle`` (T,)."""
    c, s = np.cos(angle), np.sin(angle)
    rotation = np.zeros((len(angle), 3, 3))
    rotation[:, 0, 0] = 1.0
    rotation[:, 1, 1] = c
    rotation[:, 1, 2] = -s
    rotation[:, 2, 1] = s
    rotation[:, 2, 2] = c
    return rotation


def _rotation_y(angle: Array) -> Array:
    """Rotations (T,3,3) about y by ``angle`` (T,)."""
    c, s = np.cos(angle), np.sin(angle)
    rotation = np.zeros((len(angle), 3, 3))
    rotation[:, 1, 1] = 1.0
    rotation[:, 0, 0] = c
    rotation[:, 0, 2] = s
    rotation[:, 2, 0] = -s
    rotation[:, 2, 2] = c
    return rotation


def _rotation_xy(about_x: Array, about_y: Array) -> Array:
    """R_x(about_x) R_y(about_y) (T,3,3), built at once (one product fewer per leg solve)."""
    cx, sx, cy, sy = np.cos(about_x), np.sin(about_x), np.cos(about_y), np.sin(about_y)
    rotation = np.empty((len(about_x), 3, 3))
    rotation[:, 0, 0] = cy
    rotation[:, 0, 1] = 0.0
    rotation[:, 0, 2] = sy
    rotation[:, 1, 0] = sx * sy
    rotation[:, 1, 1] = cx
    rotation[:, 1, 2] = -sx * cy
    rotation[:, 2, 0] = -cx * sy
    rotation[:, 2, 1] = sx
    rotation[:, 2, 2] = cx * cy
    return rotation


def _rotation_z(angle: Array) -> Array:
    """Rotations (T,3,3) about z by ``angle`` (T,)."""
    c, s = np.cos(angle), np.sin(angle)
    rotation = np.zeros((len(angle), 3, 3))
    rotation[:, 2, 2] = 1.0
    rotation[:, 0, 0] = c
    rotation[:, 0, 1] = -s
    rotation[:, 1, 0] = s
    rotation[:, 1, 1] = c
    return rotation
