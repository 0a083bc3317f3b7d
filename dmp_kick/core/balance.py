"""Feedback on top of the feed-forward joint trajectory (paper section 2.3).

The plan assumes a rigid robot; servo compliance and model error tip the body about the support
foot. As in the gyro feedback of B-Human's kick engines, the support ankle's pitch and roll are
corrected in proportion to the measured torso tilt and its rate: leaning forward by φ (about y)
rotates the body back by a larger ankle pitch, leaning sideways by ψ (about x) by a larger ankle
roll. Corrections are bounded so feedback can never command a large jump.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class BalanceGains:
    pitch_p: float = 0.6  # rad of ankle per rad of torso tilt
    pitch_d: float = 0.02  # rad per rad/s
    roll_p: float = 0.6
    roll_d: float = 0.02
    limit: float = 0.15  # rad, largest correction

    def __post_init__(self) -> None:
        for name in ("pitch_p", "pitch_d", "roll_p", "roll_d", "limit"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"balance gain {name} must be finite and ≥ 0, got {value}")


def torso_pitch_roll(rotation: NDArray[np.float64]) -> tuple[float, float]:
    """Forward pitch (about y) and roll (about x) of the torso's up axis, rad."""
    up = rotation[:, 2]
    return math.atan2(up[0], up[2]), math.atan2(-up[1], up[2])


class BalanceFeedback:
    """Support-ankle PD on the torso tilt, one control period at a time."""

    def __init__(self, support_side: str, gains: BalanceGains, period: float) -> None:
        prefix = "L" if support_side == "left" else "R"
        self.pitch_joint = f"{prefix}AnklePitch"
        self.roll_joint = f"{prefix}AnkleRoll"
        self.gains = gains
        self.period = period
        self._previous: tuple[float, float] | None = None

    def correction(self, torso_rotation: NDArray[np.float64]) -> tuple[float, float]:
        pitch, roll = torso_pitch_roll(torso_rotation)
        previous = self._previous or (pitch, roll)
        self._previous = (pitch, roll)
        g = self.gains
        d_pitch = g.pitch_p * pitch + g.pitch_d * (pitch - previous[0]) / self.period
        d_roll = g.roll_p * roll + g.roll_d * (roll - previous[1]) / self.period
        return (
            float(np.clip(d_pitch, -g.limit, g.limit)),
            float(np.clip(d_roll, -g.limit, g.limit)),
        )

    def apply(self, targets: Mapping[str, float], torso_rotation: NDArray[np.float64]) -> dict[str, float]:
        d_pitch, d_roll = self.correction(torso_rotation)
        corrected = dict(targets)
        corrected[self.pitch_joint] = corrected[self.pitch_joint] + d_pitch
        corrected[self.roll_joint] = corrected[self.roll_joint] + d_roll
        return corrected
