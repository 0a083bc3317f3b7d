"""Human-style kick demonstrations, synthesised from key poses (the shipped recordings).

A demonstration is what a motion-capture recording retargeted to NAO would give: the kicking-foot
point E with the kicking sole's orientation and the pelvis point P (docs/CONVENTIONS.md) in the
support-sole frame S, sampled over a whole kick from rest to rest (weight shift, lift,
back-swing, swing, return, weight back).

Each trajectory is a chain of minimum-jerk (quintic) segments between key poses held at rest, the
classic model of human point-to-point reaching (Flash & Hogan 1985); the sole's yaw and pitch
are blended the same way. A style may swing the leg through the ball in joint space instead: a
kicking leg is a pendulum whose hip, knee and ankle turn together, so its foot moves on an arc
and the sole pitches with the shank, which a straight line between two poses cannot do (on the
NAO's short crouched legs a straight fast swing needs twice the joints' 6.96 rad/s). Between two
key poses of ``KickStyle.swings`` the hip pitch, knee and ankle pitch of a planar leg with the
NAO's thigh, tibia and ankle height are blended (minimum jerk) from the first pose's angles to
the second's, and the foot follows by forward kinematics; the lateral position is blended as
elsewhere. Like the paper's demonstration, the pelvis pattern is a human one: it shifts the
weight less than a NAO needs, so replayed as-is it leaves the ZMP bounds, which is what the ZMP
pelvis plan corrects.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from dmp_kick.model.nao_table import FOOT_HEIGHT, THIGH_LENGTH, TIBIA_LENGTH

Array = NDArray[np.float64]

#: Kicking-foot rest position in S for a right kick (soles 100 mm apart).
FOOT_REST = (0.0, -0.100, 0.0)
#: Pelvis rest position in S: midway between the feet, hips bent to a 0.225 m pelvis height.
PELVIS_REST = (0.0, -0.050, 0.225)


@dataclass(frozen=True)
class KeyPose:
    """A pose reached at ``time`` and held (zero velocity and acceleration there): a position in
    S (m) and, for the kicking foot, the sole's yaw and pitch (rad; sole rotation
    R_z(yaw)·R_y(pitch), pitch > 0 toe down, yaw > 0 toe turned left)."""

    time: float
    position: tuple[float, float, float]
    yaw: float = 0.0
    pitch: float = 0.0


@dataclass(frozen=True)
class KickStyle:
    """Key poses of one kick style; times in s, positions in S (m). ``swings``: the times of
    pairs of consecutive foot keys between which the leg swings in joint space (module
    docstring)."""

    name: str
    duration: float
    foot: tuple[KeyPose, ...]
    pelvis: tuple[KeyPose, ...]
    swings: tuple[tuple[float, float], ...] = ()


class KickDemonstration(NamedTuple):
    """One sampled kick demonstration, recorded or synthesised: times (T,) from its first
    sample (s), foot point E (T,3), pelvis point P (T,3) and the kicking sole's orientation
    (T,4, unit quaternions w, x, y, z; None: the sole flat and unturned throughout), all in S."""

    times: Array
    foot: Array
    pelvis: Array
    foot_orientation: Array | None = None


STYLES: dict[str, KickStyle] = {
    # A deliberate instep kick: long weight shift, high back-swing, swing through the ball.
    "instep": KickStyle(
        name="instep",
        duration=2.4,
        foot=(
            KeyPose(0.00, FOOT_REST),
            KeyPose(0.60, FOOT_REST),
            KeyPose(0.80, (-0.020, -0.100, 0.030), yaw=-0.05, pitch=0.10),
            KeyPose(1.05, (-0.055, -0.100, 0.040), yaw=-0.08, pitch=0.20),
            KeyPose(1.45, (0.100, -0.100, 0.030), yaw=0.03, pitch=-0.10),
            KeyPose(1.75, (0.010, -0.100, 0.020), pitch=-0.05),
            KeyPose(1.95, FOOT_REST),
            KeyPose(2.40, FOOT_REST),
        ),
        pelvis=(
            KeyPose(0.00, PELVIS_REST),
            KeyPose(0.10, PELVIS_REST),
            KeyPose(0.60, (0.005, -0.012, 0.215)),
            KeyPose(1.95, (0.005, -0.012, 0.215)),
            KeyPose(2.35, PELVIS_REST),
            KeyPose(2.40, PELVIS_REST),
        ),
    ),
    # A quick poke: shorter shift and back-swing, lower and faster swing.
    "quick": KickStyle(
        name="quick",
        duration=2.0,
        foot=(
            KeyPose(0.00, FOOT_REST),
            KeyPose(0.45, FOOT_REST),
            KeyPose(0.62, (-0.010, -0.095, 0.030), yaw=-0.04, pitch=0.08),
            KeyPose(0.82, (-0.045, -0.095, 0.035), yaw=-0.06, pitch=0.15),
            KeyPose(1.15, (0.090, -0.100, 0.025), yaw=0.02, pitch=-0.08),
            KeyPose(1.40, (0.010, -0.100, 0.015), pitch=-0.04),
            KeyPose(1.58, FOOT_REST),
            KeyPose(2.00, FOOT_REST),
        ),
        pelvis=(
            KeyPose(0.00, PELVIS_REST),
            KeyPose(0.05, PELVIS_REST),
            KeyPose(0.45, (0.000, -0.018, 0.220)),
            KeyPose(1.58, (0.000, -0.018, 0.220)),
            KeyPose(1.95, PELVIS_REST),
            KeyPose(2.00, PELVIS_REST),
        ),
    ),
    # A power kick in 1.47 s: a weight shift that also straightens the legs and brings the hip
    # forward (a higher hip swings a longer lever, and one 30 mm forward meets the ball under
    # it), a high back-swing with the toe down, a joint-space swing through the ball at about
    # 1.6 m/s, a follow-through with the toe up, a quick return and the weight back. The
    # swing's two poses were chosen (a planar leg model, searched) so that hip, knee and ankle
    # pitch stay below 0.92 of their 6.96 rad/s and the toe passes the ball's centre height
    # moving level; a shift of the weight in 0.32 s instead of 0.42 s made the robot fall.
    "power": KickStyle(
        name="power",
        duration=1.47,
        foot=(
            KeyPose(0.00, FOOT_REST),
            KeyPose(0.40, FOOT_REST),
            KeyPose(0.76, (-0.061, -0.100, 0.087), yaw=-0.08, pitch=0.405),
            KeyPose(0.98, (0.116, -0.100, 0.031), yaw=0.03, pitch=-0.253),
            KeyPose(1.16, (0.010, -0.100, 0.010), pitch=-0.02),
            KeyPose(1.26, FOOT_REST),
            KeyPose(1.47, FOOT_REST),
        ),
        pelvis=(
            KeyPose(0.00, PELVIS_REST),
            KeyPose(0.02, PELVIS_REST),
            KeyPose(0.44, (0.030, -0.012, 0.235)),
            KeyPose(1.22, (0.030, -0.012, 0.235)),
            KeyPose(1.44, PELVIS_REST),
            KeyPose(1.47, PELVIS_REST),
        ),
        swings=((0.40, 0.76), (0.76, 0.98), (0.98, 1.16)),
    ),
}


def minimum_jerk(keys: tuple[KeyPose, ...], times: Array) -> Array:
    """Positions (T,3) through ``keys`` with quintic rest-to-rest segments between them."""
    return _blend(keys, times, np.array([k.position for k in keys], dtype=float))


def _blend(keys: tuple[KeyPose, ...], times: Array, values: Array) -> Array:
    """``values`` (one row per key) blended with quintic rest-to-rest segments."""
    key_times = np.array([k.time for k in keys])
    if np.any(np.diff(key_times) <= 0.0):
        raise ValueError("key pose times must increase strictly")
    segment = np.clip(np.searchsorted(key_times, times, side="right") - 1, 0, len(keys) - 2)
    start, end = key_times[segment], key_times[segment + 1]
    u = np.clip((times - start) / (end - start), 0.0, 1.0)[:, None]
    blend = u**3 * (10.0 - 15.0 * u + 6.0 * u**2)
    return values[segment] + blend * (values[segment + 1] - values[segment])


def sole_quaternion(yaw: Array, pitch: Array) -> Array:
    """Unit quaternions (T,4: w, x, y, z) of the sole rotations R_z(yaw)·R_y(pitch)."""
    cy, sy = np.cos(0.5 * yaw), np.sin(0.5 * yaw)
    cp, sp = np.cos(0.5 * pitch), np.sin(0.5 * pitch)
    return np.column_stack([cy * cp, -sy * sp, cy * sp, sy * cp])


def _leg_angles(hip: Array, sole: Array, pitch: Array) -> Array:
    """Planar (x, z) hip pitch, knee and ankle pitch (…,3) of a sole point at ``pitch``."""
    ankle_x = sole[..., 0] + FOOT_HEIGHT * np.sin(pitch) - hip[..., 0]
    ankle_z = sole[..., 1] + FOOT_HEIGHT * np.cos(pitch) - hip[..., 1]
    reach = np.hypot(ankle_x, ankle_z)
    cos_knee = (reach**2 - THIGH_LENGTH**2 - TIBIA_LENGTH**2) / (2 * THIGH_LENGTH * TIBIA_LENGTH)
    if np.any(np.abs(cos_knee) > 1.0):
        raise ValueError("a swing key pose is out of the leg's reach")
    knee = np.arccos(cos_knee)
    hip_pitch = np.arctan2(-ankle_x, -ankle_z) - np.arctan2(
        TIBIA_LENGTH * np.sin(knee), THIGH_LENGTH + TIBIA_LENGTH * np.cos(knee)
    )
    return np.stack([hip_pitch, knee, pitch - hip_pitch - knee], axis=-1)


def _leg_sole(hip: Array, angles: Array) -> tuple[Array, Array]:
    """Forward kinematics of ``_leg_angles``: sole point (…,2: x, z) and pitch (…)."""
    thigh, shank = angles[..., 0], angles[..., 0] + angles[..., 1]
    pitch = shank + angles[..., 2]
    x = hip[..., 0] - THIGH_LENGTH * np.sin(thigh) - TIBIA_LENGTH * np.sin(shank)
    z = hip[..., 1] - THIGH_LENGTH * np.cos(thigh) - TIBIA_LENGTH * np.cos(shank)
    sole = np.stack([x - FOOT_HEIGHT * np.sin(pitch), z - FOOT_HEIGHT * np.cos(pitch)], axis=-1)
    return sole, pitch


def _swing_in_joint_space(
    kick: KickStyle,
    span: tuple[float, float],
    times: Array,
    foot: Array,
    pitch: Array,
    pelvis: Array,
) -> None:
    """Replace the samples between the keys at ``span`` by the joint-space swing (in place)."""
    start, end = span
    keys = {k.time: k for k in kick.foot}
    if start not in keys or end not in keys:
        raise ValueError(f"style {kick.name!r}: swing times {span} must be foot key times")
    inside = (times >= start) & (times <= end)
    # The hip of the kicking (right) leg in the sagittal plane; the pelvis holds during a swing.
    hip = pelvis[inside][:, [0, 2]]
    poses = [keys[start], keys[end]]
    ends = np.array([[k.position[0], k.position[2]] for k in poses])
    angles = _leg_angles(hip[[0, -1]], ends, np.array([k.pitch for k in poses]))
    u = (times[inside] - start) / (end - start)
    blend = (u**3 * (10.0 - 15.0 * u + 6.0 * u**2))[:, None]
    sole, pitch[inside] = _leg_sole(hip, angles[0] + blend * (angles[1] - angles[0]))
    foot[inside, 0], foot[inside, 2] = sole[:, 0], sole[:, 1]


def make_demonstration(style: str = "instep", rate_hz: float = 200.0) -> KickDemonstration:
    """Sample a kick style at ``rate_hz`` (the shipped bags use 200 Hz)."""
    if style not in STYLES:
        raise ValueError(f"unknown kick style {style!r}; known: {', '.join(STYLES)}")
    if not rate_hz > 0.0:
        raise ValueError(f"rate_hz must be positive, got {rate_hz}")
    kick = STYLES[style]
    count = round(kick.duration * rate_hz) + 1
    times = np.linspace(0.0, kick.duration, count)
    foot = minimum_jerk(kick.foot, times)
    yaw, pitch = _blend(kick.foot, times, np.array([[k.yaw, k.pitch] for k in kick.foot])).T
    pelvis = minimum_jerk(kick.pelvis, times)
    for span in kick.swings:
        _swing_in_joint_space(kick, span, times, foot, pitch, pelvis)
    return KickDemonstration(times, foot, pelvis, sole_quaternion(yaw, pitch))
