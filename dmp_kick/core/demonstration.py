"""Human-style kick demonstrations, synthesised from key poses (the shipped recordings).

A demonstration is what a motion-capture recording retargeted to NAO would give: the kicking-foot
point E and the pelvis point P (docs/CONVENTIONS.md) in the support-sole frame S, sampled over a
whole kick from rest to rest (weight shift, lift, back-swing, swing, return, weight back).

Each trajectory is a chain of minimum-jerk (quintic) segments between key poses held at rest, the
classic model of human point-to-point reaching (Flash & Hogan 1985). Like the paper's
demonstration, the pelvis pattern is a human one: it shifts the weight less than a NAO needs, so
replayed as-is it leaves the ZMP bounds, which is what the ZMP pelvis plan corrects.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: Kicking-foot rest position in S for a right kick (soles 100 mm apart).
FOOT_REST = (0.0, -0.100, 0.0)
#: Pelvis rest position in S: midway between the feet, hips bent to a 0.225 m pelvis height.
PELVIS_REST = (0.0, -0.050, 0.225)


@dataclass(frozen=True)
class KeyPose:
    """A position reached at ``time`` and held (zero velocity and acceleration there)."""

    time: float
    position: tuple[float, float, float]


@dataclass(frozen=True)
class KickStyle:
    """Key poses of one kick style; times in s, positions in S (m)."""

    name: str
    duration: float
    foot: tuple[KeyPose, ...]
    pelvis: tuple[KeyPose, ...]


@dataclass(frozen=True)
class Demonstration:
    """Sampled demonstration: times (T,), foot point E (T,3), pelvis point P (T,3), all in S."""

    style: str
    times: Array
    foot: Array
    pelvis: Array


STYLES: dict[str, KickStyle] = {
    # A deliberate instep kick: long weight shift, high back-swing, swing through the ball.
    "instep": KickStyle(
        name="instep",
        duration=2.4,
        foot=(
            KeyPose(0.00, FOOT_REST),
            KeyPose(0.60, FOOT_REST),
            KeyPose(0.80, (-0.020, -0.100, 0.030)),
            KeyPose(1.05, (-0.055, -0.100, 0.040)),
            KeyPose(1.45, (0.100, -0.100, 0.030)),
            KeyPose(1.75, (0.010, -0.100, 0.020)),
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
            KeyPose(0.62, (-0.010, -0.095, 0.030)),
            KeyPose(0.82, (-0.045, -0.095, 0.035)),
            KeyPose(1.15, (0.090, -0.100, 0.025)),
            KeyPose(1.40, (0.010, -0.100, 0.015)),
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
}


def minimum_jerk(keys: tuple[KeyPose, ...], times: Array) -> Array:
    """Positions (T,3) through ``keys`` with quintic rest-to-rest segments between them."""
    key_times = np.array([k.time for k in keys])
    key_positions = np.array([k.position for k in keys], dtype=float)
    if np.any(np.diff(key_times) <= 0.0):
        raise ValueError("key pose times must increase strictly")
    segment = np.clip(np.searchsorted(key_times, times, side="right") - 1, 0, len(keys) - 2)
    start, end = key_times[segment], key_times[segment + 1]
    u = np.clip((times - start) / (end - start), 0.0, 1.0)[:, None]
    blend = u**3 * (10.0 - 15.0 * u + 6.0 * u**2)
    return key_positions[segment] + blend * (key_positions[segment + 1] - key_positions[segment])


def make_demonstration(style: str = "instep", rate_hz: float = 200.0) -> Demonstration:
    """Sample a kick style at ``rate_hz`` (the shipped bags use 200 Hz)."""
    if style not in STYLES:
        raise ValueError(f"unknown kick style {style!r}; known: {', '.join(STYLES)}")
    if not rate_hz > 0.0:
        raise ValueError(f"rate_hz must be positive, got {rate_hz}")
    kick = STYLES[style]
    count = round(kick.duration * rate_hz) + 1
    times = np.linspace(0.0, kick.duration, count)
    return Demonstration(
        style=kick.name,
        times=times,
        foot=minimum_jerk(kick.foot, times),
        pelvis=minimum_jerk(kick.pelvis, times),
    )
