"""Leg inverse kinematics for the kick (paper section 2.3): pelvis and foot points to joint angles.

The support sole is fixed flat at the origin of the support-sole frame S, the torso is upright (the
paper's erect upper body: torso frame axes = S axes), and the arms and head hold their posture.
Both HipYawPitch joints share one angle (one motor on NAO) held at ``hip_yaw_pitch`` (0 by
default): with it fixed, each leg is a roll-pitch-pitch-pitch-roll chain and the feet-flat
solution is closed form, exact and vectorised over the whole kick. pinocchio then checks every
sample by forward kinematics, so a solution is never trusted without the full model.

A target out of reach or a joint beyond its limit is reported (how far, which joint, which
sample) in an :class:`IKReport`; nothing is clipped silently.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike, NDArray

from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import (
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
    """Reachability of a solved kick: empty lists and zero ``out_of_reach`` mean fully reachable."""

    out_of_reach: Array  # (T,) m the ankle target lies beyond the leg's reach, per sample
    limit_violations: list[LimitViolation] = field(default_factory=list)
    fk_position_error: float = 0.0  # max pinocchio FK error of pelvis/foot, m
    fk_torso_tilt: float = 0.0  # max torso orientation error, rad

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


class KickIK:
    """Pelvis point P and kicking-foot point E (in S) to all 26 NAO joint angles."""

    def __init__(self, kick_side: str = "right", hip_yaw_pitch: float = 0.0) -> None:
        self.kick_side = kick_side
        self.support_side = "left" if side_sign(kick_side) < 0 else "right"
        self.hip_yaw_pitch = hip_yaw_pitch
        if hip_yaw_pitch != 0.0:
            raise ValueError("the closed-form solver holds HipYawPitch at 0")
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
        return pelvis + np.array([0.0, side_sign(side) * HIP_OFFSET_Y, 0.0])

    def solve(self, pelvis: Array, foot: Array, verify: bool = True) -> IKSolution:
        """Joint angles (T,26) for pelvis P (T,3) and kicking foot E (T,3) in S."""
        pelvis, foot = _targets(pelvis, foot)
        positions, out_of_reach = self._angles(pelvis, foot)
        report = IKReport(
            out_of_reach=out_of_reach, limit_violations=self._limit_violations(positions)
        )
        if verify:
            report.fk_position_error, report.fk_torso_tilt = self._fk_errors(
                positions, pelvis, foot
            )
        return IKSolution(joint_names=self.joint_names, positions=positions, report=report)

    def joint_angles(self, pelvis: Array, foot: Array) -> Array:
        """The joint angles of ``solve`` without its report (no limit scan, no pinocchio check).

        For loops that only need the posture, such as the COM correction: a diverged plan has
        hundreds of limit violations per solve, and listing them dominated such a loop.
        """
        return self._angles(*_targets(pelvis, foot))[0]

    def _angles(self, pelvis: Array, foot: Array) -> tuple[Array, Array]:
        """Joint angles (T,26) and the distance beyond the legs' reach (T,) of valid targets."""
        ankle_above_sole = np.array([0.0, 0.0, FOOT_HEIGHT])
        positions = np.tile(self._posture, (len(pelvis), 1))
        out_of_reach = np.zeros(len(pelvis))
        for side, sole in ((self.support_side, np.zeros_like(foot)), (self.kick_side, foot)):
            angles, beyond = solve_leg(
                self.hip_positions(pelvis, side), sole + ankle_above_sole, side
            )
            names = leg_joint_names(side)
            positions[:, self._index[names[0]]] = self.hip_yaw_pitch
            for column, name in enumerate(names[1:]):
                positions[:, self._index[name]] = angles[:, column]
            out_of_reach = np.maximum(out_of_reach, beyond)
        return positions, out_of_reach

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
        """Whole-body COM (T,3) in S with pinocchio, the torso upright above ``pelvis``.

        The rows must hold the upper body in StandInit, as every solution of this solver does.
        """
        upper = joint_positions[:, self._upper_columns]
        if not np.array_equal(
            upper, np.broadcast_to(self._posture[self._upper_columns], upper.shape)
        ):
            raise ValueError("com_in_support_frame needs the arms and head in StandInit")
        moving = np.empty((len(joint_positions), 3))
        for i, q in enumerate(self._configurations(joint_positions)):
            moving[i] = pin.centerOfMass(self._model, self._data, q, False)
        # dmp_kick.model.center_of_mass per sample, with its constant root terms hoisted out.
        com = (self._moving_mass * moving + self._root_mass * self._root_lever) / (
            self._moving_mass + self._root_mass
        )
        torso_offset = np.array([0.0, 0.0, HIP_OFFSET_Z])
        return com + pelvis + torso_offset

    def _fk_errors(self, positions: Array, pelvis: Array, foot: Array) -> tuple[float, float]:
        """Max position error of the kicking sole and max torso tilt, from pinocchio FK.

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
        tilt = max(
            float(np.max(_rotation_angle(torso_rotation), initial=0.0)),
            float(np.max(_rotation_angle(kick_in_s_rotation), initial=0.0)),
        )
        return position_error, tilt


def _targets(pelvis: ArrayLike, foot: ArrayLike) -> tuple[Array, Array]:
    """Pelvis and foot targets as (T,3) float arrays; ValueError for bad shapes or values."""
    pelvis = np.atleast_2d(np.asarray(pelvis, dtype=float))
    foot = np.atleast_2d(np.asarray(foot, dtype=float))
    if pelvis.shape != foot.shape or pelvis.shape[1] != 3:
        raise ValueError(f"pelvis {pelvis.shape} and foot {foot.shape} must both be (T, 3)")
    if not (np.all(np.isfinite(pelvis)) and np.all(np.isfinite(foot))):
        raise ValueError("pelvis and foot targets must be finite")
    return pelvis, foot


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
