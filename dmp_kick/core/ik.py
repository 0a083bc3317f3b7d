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

from dmp_kick.core.compiled import kernel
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
#: A joint angle at most this far (rad, 0.1°) beyond its limit is set onto the limit rather
#: than refused: the servo stops there anyway, and the kicking sole moves by < 0.05 mm (the
#: pinocchio check measures the angles so set). A closed-form solution ends that close to a
#: limit at the edge of the workspace (an eval ball's RAnkleRoll under 1 mrad past its 0.398 rad).
LIMIT_TOLERANCE = 0.002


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
    return _legs_pose(
        np.ascontiguousarray(hip_to_ankle, dtype=float),
        np.ascontiguousarray(sole_rotation, dtype=float),
        side_sign(side),
        hip_axis_tilt(side),
        THIGH_LENGTH,
        TIBIA_LENGTH,
    )


@kernel
def _legs_pose(
    hip_to_ankle: Array, rotation: Array, sign: float, tilt: float, thigh: float, tibia: float
) -> tuple[Array, Array]:
    """``solve_leg_pose``, sample by sample, with the leg's side sign and axis tilt and the
    thigh and tibia lengths given."""
    count = len(hip_to_ankle)
    angles = np.empty((count, 6))
    out_of_reach = np.empty(count)
    for row in range(count):
        out_of_reach[row] = _leg_pose(
            hip_to_ankle[row], rotation[row], sign, tilt, thigh, tibia, angles[row]
        )
    return angles, out_of_reach


@kernel
def _leg_pose(
    p: Array,
    rotation: Array,
    sign: float,
    tilt: float,
    thigh: float,
    tibia: float,
    angles: Array,
) -> float:
    """One sample of ``solve_leg_pose``: the six angles into ``angles``; the distance beyond
    reach returned."""
    r = rotation
    # The hip seen from the ankle, in sole axes (−Rᵀp): only the knee and the two ankle joints
    # move it.
    hx = -(r[0, 0] * p[0] + r[1, 0] * p[1] + r[2, 0] * p[2])
    hy = -(r[0, 1] * p[0] + r[1, 1] * p[1] + r[2, 1] * p[2])
    hz = -(r[0, 2] * p[0] + r[1, 2] * p[1] + r[2, 2] * p[2])
    reach = math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2])
    longest = thigh + tibia
    shortest = abs(thigh - tibia)
    out_of_reach = max(reach - longest, 0.0) + max(shortest - reach, 0.0)
    cos_knee = (reach * reach - thigh * thigh - tibia * tibia) / (2.0 * thigh * tibia)
    knee = math.acos(min(max(cos_knee, -1.0), 1.0))
    # hip = R_x(−roll) R_y(−pitch) (−L1 sin k, 0, L2 + L1 cos k): roll, then pitch in that plane.
    ankle_roll = math.atan2(hy, hz)
    ankle_pitch = math.atan2(-thigh * math.sin(knee), tibia + thigh * math.cos(knee)) - math.atan2(
        hx, math.hypot(hy, hz)
    )
    # What the three hip joints must turn: R_x(−φ) R R_x(−roll) R_y(−(knee + pitch)), which is
    # R_z(−σ·HipYawPitch) R_x(HipRoll − φ) R_y(HipPitch), a z-x-y Euler sequence.
    ct, st = math.cos(-tilt), math.sin(-tilt)
    # Rows of R_x(−φ) R.
    m0 = (r[0, 0], r[0, 1], r[0, 2])
    m1 = (ct * r[1, 0] - st * r[2, 0], ct * r[1, 1] - st * r[2, 1], ct * r[1, 2] - st * r[2, 2])
    m2 = (st * r[1, 0] + ct * r[2, 0], st * r[1, 1] + ct * r[2, 1], st * r[1, 2] + ct * r[2, 2])
    # R_x(a) R_y(b), a = −roll, b = −(knee + pitch): columns 0, 1 and 2.
    cx, sx = math.cos(-ankle_roll), math.sin(-ankle_roll)
    cy, sy = math.cos(-(knee + ankle_pitch)), math.sin(-(knee + ankle_pitch))
    c0 = (cy, sx * sy, -cx * sy)
    c1 = (0.0, cx, sx)
    c2 = (sy, -sx * cy, cx * cy)
    t01 = m0[0] * c1[0] + m0[1] * c1[1] + m0[2] * c1[2]
    t11 = m1[0] * c1[0] + m1[1] * c1[1] + m1[2] * c1[2]
    t21 = m2[0] * c1[0] + m2[1] * c1[1] + m2[2] * c1[2]
    t20 = m2[0] * c0[0] + m2[1] * c0[1] + m2[2] * c0[2]
    t22 = m2[0] * c2[0] + m2[1] * c2[1] + m2[2] * c2[2]
    angles[0] = -sign * math.atan2(-t01, t11)
    angles[1] = math.atan2(t21, math.hypot(t01, t11)) + tilt
    angles[2] = math.atan2(-t20, t22)
    angles[3] = knee
    angles[4] = ankle_pitch
    angles[5] = ankle_roll
    return out_of_reach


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
    return _phasors(
        np.ascontiguousarray(ankle_from_pelvis, dtype=float),
        np.ascontiguousarray(sole_rotation, dtype=float),
        side_sign(side) * HIP_OFFSET_Y,
        hip_axis_tilt(side),
    ).T.copy()


@kernel
def _phasors(ankle_from_pelvis: Array, rotation: Array, hip: float, tilt: float) -> NDArray:
    """``hip_yaw_pitch_phasor`` as rows (T,3), the hip's lateral offset σ y_hip given."""
    cos_tilt, sin_tilt = math.cos(tilt), math.sin(tilt)
    out = np.empty((len(ankle_from_pelvis), 3), dtype=np.complex128)
    for row in range(len(ankle_from_pelvis)):
        d, r = ankle_from_pelvis[row], rotation[row]
        # The ψ-free part of h: −Rᵀd, components y and z.
        a_y = -(r[0, 1] * d[0] + r[1, 1] * d[1] + r[2, 1] * d[2])
        a_z = -(r[0, 2] * d[0] + r[1, 2] * d[1] + r[2, 2] * d[2])
        r01, r02, r11, r12 = r[0, 1], r[0, 2], r[1, 1], r[1, 2]
        r21, r22 = r[2, 1], r[2, 2]
        out[row, 0] = complex(sin_tilt * (a_z * r21 - a_y * r22), hip * (r11 * r02 - r12 * r01))
        out[row, 1] = complex(
            cos_tilt * (a_z * r11 - a_y * r12) + hip * sin_tilt * (r12 * r21 - r11 * r22),
            a_y * r02 - a_z * r01,
        )
        out[row, 2] = complex(
            -cos_tilt * (a_z * r01 - a_y * r02) - hip * sin_tilt * (r02 * r21 - r01 * r22),
            a_y * r12 - a_z * r11,
        )
    return out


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
    return _torso_yaw(kick.T.copy(), support.T.copy())


@kernel
def _torso_yaw(kick: NDArray, support: NDArray) -> Array:
    """``_solve_torso_yaw`` from the two legs' phasor rows (T,3): every sample iterates until
    all agree to ``TORSO_YAW_TOLERANCE``, as one vectorised Newton would."""
    count = len(kick)
    model_slope = -2.0 * math.sqrt(2.0)
    yaw = np.zeros(count)
    mismatch = np.empty(count)
    turn = np.empty((count, 2))
    z = np.empty((count, 2), dtype=np.complex128)
    for _ in range(TORSO_YAW_ITERATIONS):
        worst = 0.0
        for n in range(count):
            cos_yaw, sin_yaw = math.cos(yaw[n]), math.sin(yaw[n])
            z_kick = kick[n, 0] + kick[n, 1] * cos_yaw + kick[n, 2] * sin_yaw
            z_support = support[n, 0] + support[n, 1] * cos_yaw + support[n, 2] * sin_yaw
            both = z_kick * z_support
            mismatch[n] = math.atan2(both.imag, both.real)
            worst = max(worst, abs(mismatch[n]))
            turn[n, 0], turn[n, 1] = cos_yaw, sin_yaw
            z[n, 0], z[n, 1] = z_kick, z_support
        if worst <= TORSO_YAW_TOLERANCE:
            break
        for n in range(count):
            cos_yaw, sin_yaw = turn[n, 0], turn[n, 1]
            # d arg z / dψ = Im(z′/z), z′ = a₂ cos ψ − a₁ sin ψ.
            slope = (
                (kick[n, 2] * cos_yaw - kick[n, 1] * sin_yaw) / z[n, 0]
                + (support[n, 2] * cos_yaw - support[n, 1] * sin_yaw) / z[n, 1]
            ).imag
            # A slope of the wrong sign (far beyond the joint ranges) steps with the model's.
            if not slope < 0.0:
                slope = model_slope
            yaw[n] -= min(max(mismatch[n] / slope, -_TORSO_YAW_STEP), _TORSO_YAW_STEP)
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
        self._leg_index = {
            side: np.array([self._index[name] for name in leg_joint_names(side)]) for side in SIDES
        }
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
        self._tree = _KinematicTree.of(self._model, self._sole_frame, self._index)
        # Each tree joint's leg (0 kicking, 1 support) and place in ``leg_joint_names``.
        self._tree_legs = np.array(
            [
                [leg, list(self._leg_index[side]).index(column)]
                for column in self._tree.columns
                for leg, side in enumerate((self.kick_side, self.support_side))
                if column in self._leg_index[side]
            ]
        )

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
        onto_limit = (positions >= self._lower - LIMIT_TOLERANCE) & (
            positions <= self._upper + LIMIT_TOLERANCE
        )
        positions = np.where(onto_limit, np.clip(positions, self._lower, self._upper), positions)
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

    def com(
        self, pelvis: ArrayLike, foot: ArrayLike, foot_rotation: ArrayLike | None = None
    ) -> Array:
        """Whole-body COM (T,3) in S of the posture ``solve`` gives for these targets:
        ``com_in_support_frame(joint_angles(...), pelvis)``, for a posed sole in one compiled
        pass (the COM correction's loop evaluates it three times per round)."""
        pelvis, foot, foot_rotation = _targets(pelvis, foot, foot_rotation)
        overridden = type(self).com_in_support_frame is not KickIK.com_in_support_frame
        if foot_rotation is None or overridden:
            # A subclass's own COM (the evaluation's believes other masses) is the one asked for.
            return self.com_in_support_frame(self._angles(pelvis, foot, foot_rotation)[0], pelvis)
        tree = self._tree
        return _pose_com(
            np.ascontiguousarray(pelvis),
            np.ascontiguousarray(foot),
            np.ascontiguousarray(foot_rotation),
            (side_sign(self.kick_side), hip_axis_tilt(self.kick_side)),
            (side_sign(self.support_side), hip_axis_tilt(self.support_side)),
            (FOOT_HEIGHT, HIP_OFFSET_Y, THIGH_LENGTH, TIBIA_LENGTH),
            self._tree_legs,
            (tree.parents, tree.kinds, tree.axes, tree.placements, tree.inertias),
            tree.sole[self.support_side],
            (self._moving_mass, self._root_mass, HIP_OFFSET_Z),
            self._root_lever,
        )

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
        kick, support = side_sign(self.kick_side), side_sign(self.support_side)
        kick_angles, support_angles, out_of_reach, torso_yaw = _pose_legs(
            np.ascontiguousarray(pelvis),
            np.ascontiguousarray(foot),
            np.ascontiguousarray(foot_rotation),
            (kick, hip_axis_tilt(self.kick_side)),
            (support, hip_axis_tilt(self.support_side)),
            (FOOT_HEIGHT, HIP_OFFSET_Y, THIGH_LENGTH, TIBIA_LENGTH),
        )
        positions = np.tile(self._posture, (len(pelvis), 1))
        positions[:, self._leg_index[self.kick_side]] = kick_angles
        positions[:, self._leg_index[self.support_side]] = support_angles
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
        """Whole-body COM (T,3) in S of the pinocchio model, the torso erect above ``pelvis``.

        The leg model's kinematic tree and inertias, read from pinocchio once, are evaluated
        compiled (``_tree_com``; pinocchio's own ``centerOfMass`` per sample cost ~4 µs, most of
        it the Python call): pinocchio's COM to 1e-16 m (test_ik.py). The torso's yaw about z is
        the one the support leg's forward kinematics gives (the support sole's placement); where
        HipYawPitch is exactly 0 it is exactly 0, as a roll-pitch-pitch-pitch-roll leg with a
        flat sole cannot turn the torso. The rows must be solutions of this solver: the support
        sole flat, the upper body in StandInit.
        """
        upper = joint_positions[:, self._upper_columns]
        if not np.array_equal(
            upper, np.broadcast_to(self._posture[self._upper_columns], upper.shape)
        ):
            raise ValueError("com_in_support_frame needs the arms and head in StandInit")
        turned = joint_positions[:, self._index[leg_joint_names(self.support_side)[0]]] != 0.0
        moving, torso_yaw = _tree_com(
            np.ascontiguousarray(joint_positions[:, self._tree.columns]),
            turned,
            self._tree.parents,
            self._tree.kinds,
            self._tree.axes,
            self._tree.placements,
            self._tree.inertias,
            self._tree.sole[self.support_side],
        )
        # dmp_kick.model.center_of_mass per sample, with its constant root terms hoisted out.
        com = (moving + self._root_mass * self._root_lever) / (self._moving_mass + self._root_mass)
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
        rest (poses in the support sole frame, errors, rotation angles) runs compiled
        (``_fk_check``), which is what makes checking every sample affordable in the planning
        budget.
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
        rotation = np.broadcast_to(np.eye(3), (len(kick), 3, 3))
        return _fk_check(
            support,
            kick,
            np.ascontiguousarray(pelvis),
            np.ascontiguousarray(foot),
            np.ascontiguousarray(rotation if foot_rotation is None else foot_rotation),
            np.ascontiguousarray(torso_yaw, dtype=float),
            HIP_OFFSET_Z,
        )


@kernel
def _pose_legs(
    pelvis: Array,
    foot: Array,
    foot_rotation: Array,
    kick: tuple[float, float],
    support: tuple[float, float],
    lengths: tuple[float, float, float, float],
) -> tuple[Array, Array, Array, Array]:
    """``KickIK._pose_angles`` compiled: the kicking and support legs' angles (T,6) each, the
    distance beyond reach (T,) and the torso yaw (T,). ``kick`` and ``support`` are each leg's
    side sign and axis tilt; ``lengths`` FootHeight, HipOffsetY, thigh and tibia."""
    (kick_sign, kick_tilt), (support_sign, support_tilt) = kick, support
    foot_height, hip_offset_y, thigh, tibia = lengths
    count = len(pelvis)
    # The ankles from P in S: the ankle sits FootHeight above the sole origin along its normal.
    kick_ankle = np.empty((count, 3))
    support_ankle = np.empty((count, 3))
    for n in range(count):
        for i in range(3):
            kick_ankle[n, i] = foot[n, i] + foot_height * foot_rotation[n, i, 2] - pelvis[n, i]
        support_ankle[n, 0] = 0.0 - pelvis[n, 0]
        support_ankle[n, 1] = 0.0 - pelvis[n, 1]
        support_ankle[n, 2] = foot_height - pelvis[n, 2]
    flat = np.zeros((count, 3, 3))
    for n in range(count):
        flat[n, 0, 0] = flat[n, 1, 1] = flat[n, 2, 2] = 1.0
    torso_yaw = _torso_yaw(
        _phasors(kick_ankle, foot_rotation, kick_sign * hip_offset_y, kick_tilt),
        _phasors(support_ankle, flat, support_sign * hip_offset_y, support_tilt),
    )
    kick_angles = np.empty((count, 6))
    support_angles = np.empty((count, 6))
    out_of_reach = np.empty(count)
    hip_to_ankle = np.empty(3)
    in_torso = np.empty((3, 3))
    for n in range(count):
        # In torso axes from the hip: the torso turned by ψ carries the hip offset with it.
        # R_z(−ψ) has the rows (c, −s, 0), (s, c, 0), (0, 0, 1).
        c, s = math.cos(-torso_yaw[n]), math.sin(-torso_yaw[n])
        beyond = 0.0
        for leg in range(2):
            sign, tilt, ankle, angles = (
                (kick_sign, kick_tilt, kick_ankle, kick_angles)
                if leg == 0
                else (support_sign, support_tilt, support_ankle, support_angles)
            )
            hip_to_ankle[0] = c * ankle[n, 0] - s * ankle[n, 1]
            hip_to_ankle[1] = s * ankle[n, 0] + c * ankle[n, 1] - sign * hip_offset_y
            hip_to_ankle[2] = ankle[n, 2]
            for j in range(3):
                if leg == 0:
                    rotation = foot_rotation[n]
                    column = (rotation[0, j], rotation[1, j], rotation[2, j])
                else:  # the support sole's rotation is the identity
                    column = (
                        1.0 if j == 0 else 0.0,
                        1.0 if j == 1 else 0.0,
                        1.0 if j == 2 else 0.0,
                    )
                in_torso[0, j] = c * column[0] - s * column[1]
                in_torso[1, j] = s * column[0] + c * column[1]
                in_torso[2, j] = column[2]
            beyond = max(
                beyond, _leg_pose(hip_to_ankle, in_torso, sign, tilt, thigh, tibia, angles[n])
            )
        out_of_reach[n] = beyond
        # One motor: both legs get the mean of their (converged, equal to ~1e-13) angles.
        shared = 0.5 * kick_angles[n, 0] + 0.5 * support_angles[n, 0]
        kick_angles[n, 0] = support_angles[n, 0] = shared
    return kick_angles, support_angles, out_of_reach, torso_yaw


@dataclass(frozen=True)
class _KinematicTree:
    """The leg model's joints in pinocchio's order (parents first), as arrays a kernel reads:
    parent (−1: the torso), axis kind (0, 1, 2: x, y, z; 3: unaligned) and axis, placement in
    the parent (3,4: rotation, translation), inertia (mass, lever), and per side the joint
    carrying the sole frame with the frame's placement in it."""

    columns: NDArray  # (J,) column of each joint in a (T, 26) row of angles
    parents: NDArray
    kinds: NDArray
    axes: Array
    placements: Array
    inertias: Array
    sole: dict[str, tuple[int, Array]]

    @classmethod
    def of(
        cls, model: pin.Model, sole_frames: dict[str, int], index: dict[str, int]
    ) -> _KinematicTree:
        joints = range(1, model.njoints)
        kinds, axes = [], []
        for j in joints:
            shortname = model.joints[j].shortname()
            kind = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}.get(shortname, 3)
            if kind == 3 and shortname != "JointModelRevoluteUnaligned":
                raise ValueError(f"joint {model.names[j]} is a {shortname}, not a revolute joint")
            kinds.append(kind)
            axes.append(np.eye(3)[kind] if kind < 3 else model.joints[j].extract().axis)
        placements = np.array(
            [
                np.column_stack(
                    [model.jointPlacements[j].rotation, model.jointPlacements[j].translation]
                )
                for j in joints
            ]
        )
        inertias = np.array([[model.inertias[j].mass, *model.inertias[j].lever] for j in joints])
        sole = {}
        for side, frame in sole_frames.items():
            placement = model.frames[frame].placement
            sole[side] = (int(model.frames[frame].parentJoint) - 1, np.array(placement.rotation))
        return cls(
            columns=np.array([index[model.names[j]] for j in joints]),
            parents=np.array([model.parents[j] - 1 for j in joints]),
            kinds=np.array(kinds),
            axes=np.array(axes, dtype=float),
            placements=placements,
            inertias=inertias,
            sole=sole,
        )


@kernel
def _pose_com(
    pelvis: Array,
    foot: Array,
    foot_rotation: Array,
    kick: tuple[float, float],
    support: tuple[float, float],
    lengths: tuple[float, float, float, float],
    tree_legs: NDArray,
    tree: tuple[NDArray, NDArray, Array, Array, Array],
    sole: tuple[int, Array],
    masses: tuple[float, float, float],
    root_lever: Array,
) -> Array:
    """``KickIK.com`` of a posed sole: ``_pose_legs``, then ``_tree_com`` and what
    ``com_in_support_frame`` does with it. ``masses`` are the moving bodies' and the root's
    mass and HipOffsetZ."""
    kick_angles, support_angles, _, _ = _pose_legs(
        pelvis, foot, foot_rotation, kick, support, lengths
    )
    count = len(pelvis)
    angles = np.empty((count, len(tree_legs)))
    for j in range(len(tree_legs)):
        source = kick_angles if tree_legs[j, 0] == 0 else support_angles
        angles[:, j] = source[:, tree_legs[j, 1]]
    parents, kinds, axes, placements, inertias = tree
    turned = support_angles[:, 0] != 0.0
    weighted, torso_yaw = _tree_com(
        angles, turned, parents, kinds, axes, placements, inertias, sole
    )
    moving_mass, root_mass, hip_offset_z = masses
    com = np.empty((count, 3))
    for n in range(count):
        c = (weighted[n] + root_mass * root_lever) / (moving_mass + root_mass)
        cos_yaw, sin_yaw = math.cos(torso_yaw[n]), math.sin(torso_yaw[n])
        com[n, 0] = cos_yaw * c[0] - sin_yaw * c[1] + pelvis[n, 0]
        com[n, 1] = sin_yaw * c[0] + cos_yaw * c[1] + pelvis[n, 1]
        com[n, 2] = c[2] + pelvis[n, 2] + hip_offset_z
    return com


@kernel
def _tree_com(
    angles: Array,
    turned: NDArray,
    parents: NDArray,
    kinds: NDArray,
    axes: Array,
    placements: Array,
    inertias: Array,
    sole: tuple[int, Array],
) -> tuple[Array, Array]:
    """Σ m_i c_i (T,3) over the moving bodies in the torso frame, and the torso yaw ψ (T,) the
    support sole's placement gives where ``turned`` (0 elsewhere): forward kinematics of the
    tree for each row of joint ``angles`` (T, J)."""
    count, joints = angles.shape
    sole_joint, sole_rotation = sole
    weighted = np.zeros((count, 3))
    torso_yaw = np.zeros(count)
    rotation = np.empty((joints, 3, 3))
    position = np.empty((joints, 3))
    turn = np.empty((3, 3))
    placed = np.empty((3, 3))
    for n in range(count):
        for j in range(joints):
            parent = parents[j]
            # The placement in the parent, in the torso frame: R_p R_pl, p_p + R_p t_pl.
            for a in range(3):
                for b in range(3):
                    if parent < 0:
                        placed[a, b] = placements[j, a, b]
                    else:
                        placed[a, b] = (
                            rotation[parent, a, 0] * placements[j, 0, b]
                            + rotation[parent, a, 1] * placements[j, 1, b]
                            + rotation[parent, a, 2] * placements[j, 2, b]
                        )
                if parent < 0:
                    position[j, a] = placements[j, a, 3]
                else:
                    position[j, a] = position[parent, a] + (
                        rotation[parent, a, 0] * placements[j, 0, 3]
                        + rotation[parent, a, 1] * placements[j, 1, 3]
                        + rotation[parent, a, 2] * placements[j, 2, 3]
                    )
            # The joint's turn about its axis: about a frame axis k it mixes the other two
            # columns; about any other axis, pinocchio's toRotationMatrix.
            c, s = math.cos(angles[n, j]), math.sin(angles[n, j])
            if kinds[j] < 3:
                k = kinds[j]
                u, v = (k + 1) % 3, (k + 2) % 3
                for a in range(3):
                    rotation[j, a, k] = placed[a, k]
                    rotation[j, a, u] = placed[a, u] * c + placed[a, v] * s
                    rotation[j, a, v] = placed[a, u] * -s + placed[a, v] * c
            else:
                x, y, z = axes[j, 0], axes[j, 1], axes[j, 2]
                t = 1.0 - c
                tx, ty, tz = t * x, t * y, t * z
                turn[0, 0], turn[0, 1], turn[0, 2] = c + tx * x, tx * y - s * z, tx * z + s * y
                turn[1, 0], turn[1, 1], turn[1, 2] = tx * y + s * z, c + ty * y, ty * z - s * x
                turn[2, 0], turn[2, 1], turn[2, 2] = tx * z - s * y, ty * z + s * x, c + tz * z
                for a in range(3):
                    for b in range(3):
                        rotation[j, a, b] = (
                            placed[a, 0] * turn[0, b]
                            + placed[a, 1] * turn[1, b]
                            + placed[a, 2] * turn[2, b]
                        )
            mass = inertias[j, 0]
            for a in range(3):
                weighted[n, a] += mass * (
                    rotation[j, a, 0] * inertias[j, 1]
                    + rotation[j, a, 1] * inertias[j, 2]
                    + rotation[j, a, 2] * inertias[j, 3]
                    + position[j, a]
                )
        if turned[n]:
            # The sole in torso axes is R_z(−ψ): its first row is (cos ψ, sin ψ, 0).
            row = rotation[sole_joint, 0]
            cos_yaw = row[0] * sole_rotation[0, 0] + row[1] * sole_rotation[1, 0]
            sin_yaw = row[0] * sole_rotation[0, 1] + row[1] * sole_rotation[1, 1]
            torso_yaw[n] = math.atan2(
                sin_yaw + row[2] * sole_rotation[2, 1], cos_yaw + row[2] * sole_rotation[2, 0]
            )
    return weighted, torso_yaw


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
    identity, gram_error, least_determinant = _rotation_check(np.ascontiguousarray(rotation))
    if identity:
        return pelvis, foot, None
    # One compiled pass first; the failing sample is looked for only when it fails.
    if gram_error > ROTATION_TOLERANCE or least_determinant < 0.0:
        gram = np.ascontiguousarray(np.swapaxes(rotation, 1, 2)) @ rotation - np.eye(3)
        determinant = np.linalg.det(rotation)
        error = np.max(np.abs(gram), axis=(1, 2))
        bad = int(np.argmax((error > ROTATION_TOLERANCE) | (determinant < 0.0)))
        raise ValueError(
            f"foot_rotation is not a rotation at sample {bad} (max |RᵀR − I| = "
            f"{error[bad]:.1e}, det = {determinant[bad]:.3f})"
        )
    return pelvis, foot, rotation


@kernel
def _fk_check(
    support: Array,
    kick: Array,
    pelvis: Array,
    foot: Array,
    foot_rotation: Array,
    torso_yaw: Array,
    hip_offset_z: float,
) -> tuple[float, float, float, float]:
    """``KickIK._fk_errors`` from the sole placements (T,4,4) pinocchio gave in the torso
    frame: everything is expressed in the support sole frame (the torso's pose there is the
    support sole's inverse)."""
    position_error = 0.0
    orientation_error = 0.0
    tilt = 0.0
    yaw_error = 0.0
    torso = np.empty((3, 3))
    torso_at = np.empty(3)
    kick_rotation = np.empty((3, 3))
    error = np.empty((3, 3))
    for n in range(len(kick)):
        for i in range(3):
            for j in range(3):
                torso[i, j] = support[n, j, i]
        for i in range(3):
            torso_at[i] = -(
                torso[i, 0] * support[n, 0, 3]
                + torso[i, 1] * support[n, 1, 3]
                + torso[i, 2] * support[n, 2, 3]
            )
        kick_error = 0.0
        pelvis_error = 0.0
        for i in range(3):
            kick_at = torso_at[i] + (
                torso[i, 0] * kick[n, 0, 3]
                + torso[i, 1] * kick[n, 1, 3]
                + torso[i, 2] * kick[n, 2, 3]
            )
            kick_error += (kick_at - foot[n, i]) ** 2
            pelvis_at = torso_at[i] - torso[i, 2] * hip_offset_z
            pelvis_error += (pelvis_at - pelvis[n, i]) ** 2
            for j in range(3):
                kick_rotation[i, j] = (
                    torso[i, 0] * kick[n, 0, j]
                    + torso[i, 1] * kick[n, 1, j]
                    + torso[i, 2] * kick[n, 2, j]
                )
        position_error = max(position_error, math.sqrt(kick_error), math.sqrt(pelvis_error))
        # The rotation from the target to the reached sole, by its angle.
        for i in range(3):
            for j in range(3):
                error[i, j] = (
                    foot_rotation[n, 0, i] * kick_rotation[0, j]
                    + foot_rotation[n, 1, i] * kick_rotation[1, j]
                    + foot_rotation[n, 2, i] * kick_rotation[2, j]
                )
        skew = math.sqrt(
            (error[2, 1] - error[1, 2]) ** 2
            + (error[0, 2] - error[2, 0]) ** 2
            + (error[1, 0] - error[0, 1]) ** 2
        )
        trace = error[0, 0] + error[1, 1] + error[2, 2]
        orientation_error = max(orientation_error, math.atan2(0.5 * skew, 0.5 * (trace - 1.0)))
        # The torso's z axis against S's vertical (atan2 keeps the digits of tiny angles).
        tilt = max(tilt, math.atan2(math.hypot(torso[0, 2], torso[1, 2]), torso[2, 2]))
        difference = math.atan2(torso[1, 0], torso[0, 0]) - torso_yaw[n]
        yaw_error = max(yaw_error, abs(math.atan2(math.sin(difference), math.cos(difference))))
    return position_error, orientation_error, tilt, yaw_error


@kernel
def _rotation_check(rotation: Array) -> tuple[bool, float, float]:
    """Whether every matrix (T,3,3) is the identity, the largest |RᵀR − I| entry and the
    smallest determinant."""
    identity = True
    gram_error = 0.0
    least_determinant = np.inf
    for r in rotation:
        for i in range(3):
            for j in range(3):
                identity = identity and r[i, j] == (1.0 if i == j else 0.0)
                product = r[0, i] * r[0, j] + r[1, i] * r[1, j] + r[2, i] * r[2, j]
                gram_error = max(gram_error, abs(product - (1.0 if i == j else 0.0)))
        determinant = (
            r[0, 0] * (r[1, 1] * r[2, 2] - r[1, 2] * r[2, 1])
            - r[0, 1] * (r[1, 0] * r[2, 2] - r[1, 2] * r[2, 0])
            + r[0, 2] * (r[1, 0] * r[2, 1] - r[1, 1] * r[2, 0])
        )
        least_determinant = min(least_determinant, determinant)
    return identity, gram_error, least_determinant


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
