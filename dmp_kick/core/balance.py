"""Feedback and counterbalance on top of the feed-forward joint trajectory (paper section 2.3).

The plan assumes a rigid robot with the arms held and the torso upright. Three measured effects
break that on one leg (MuJoCo NAO, kp = effort / 0.04 rad position servos; numbers from the
default ball, ``docs`` of this module's tests):

* **Servo sag of the support hip roll.** In single support the support HipRoll carries the
  upper body and the kicking leg, whose centre of mass hangs ~57 mm to the kicking side of the
  hip: 0.85-0.90 of its 3.35 N m effort limit (pinocchio inverse dynamics of the plan). A
  proportional servo then sits 2.0-2.3 deg short of its target; the upper body rolls towards the
  kicking side and, held on one leg without compensation, the robot tips over the inner sole edge
  within 0.2 s. The sag is removed by integrating the hip's own tracking error (encoder) while
  the kicking foot is off the floor; the integral is clipped to the servo's saturation error
  (effort / kp = 0.04 rad), beyond which a servo produces no more torque, so it cannot wind up.
* **Arm counterbalance.** Even without sag the hip roll keeps only ~10 % torque reserve, which
  the lift-off and the swing use up (the servo saturates, the torso rolls by 3-4 deg and the
  centre of pressure pins the inner sole edge). Swinging both arms towards the support side by
  0.6 rad of shoulder roll moves the upper-body COM over the support hip: the hip load drops to
  ~0.74 and the whole-body COM moves 9 mm outwards, away from the inner bound the ZMP plan rides
  on. Like a human's arms it is scheduled with the weight shift (:func:`support_schedule`).
* **Sway on the ankle.** The body sways on the stiff support ankle at ~2.2 Hz with little
  damping (servo kv only, damping ratio ~0.1), and the CoP (the ankle torque over the weight)
  rings by +-10-20 mm after every disturbance. As in B-Human's gyro feedback, the support ankle's
  pitch and roll are corrected in proportion to the torso tilt (a lean of the whole body) and its
  rate; the rate term damps the sway (in a push test roll_d 0.03-0.05 decays it ~3x per 0.25 s,
  0.08 and more destabilise it through the 10 ms control delay).

Corrections are bounded, so feedback can never command a large jump.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


@dataclass(frozen=True)
class BalanceGains:
    pitch_p: float = 0.6  # rad of support ankle pitch per rad of torso pitch
    pitch_d: float = 0.02  # rad per rad/s
    roll_p: float = 0.6  # rad of support ankle roll per rad of torso roll
    roll_d: float = 0.03  # rad per rad/s: damps the ~2.2 Hz sway on the ankle (see above)
    limit: float = 0.15  # rad, largest ankle correction
    #: 1/s: rate at which the support hip roll's tracking error is integrated in single support.
    #: 10/s settles the lift-off sag in ~0.1 s; 20/s and more oscillate with the ankle sway.
    hip_roll_i: float = 10.0
    #: rad: bound of that integral, the servo's saturation error effort / kp (docs/MODEL.md).
    hip_roll_i_limit: float = 0.04
    #: s: time constant with which the integral fades once the kicking foot is down again.
    hip_roll_decay: float = 0.1
    #: rad of shoulder roll towards the support side at full single-support weight (both arms;
    #: 0.6 rad is what the inner arm has from StandInit to its joint limit).
    arm_roll: float = 0.6

    def __post_init__(self) -> None:
        for name in (
            "pitch_p",
            "pitch_d",
            "roll_p",
            "roll_d",
            "limit",
            "hip_roll_i",
            "hip_roll_i_limit",
            "hip_roll_decay",
            "arm_roll",
        ):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"balance gain {name} must be finite and ≥ 0, got {value}")


def torso_pitch_roll(rotation: NDArray[np.float64]) -> tuple[float, float]:
    """Forward pitch (about y) and roll (about x) of the torso's up axis, rad."""
    up = rotation[:, 2]
    return math.atan2(up[0], up[2]), math.atan2(-up[1], up[2])


def support_schedule(
    kick_foot_height: ArrayLike, dt: float, lift_height: float = 0.002, ramp: float = 0.5
) -> Array:
    """Single-support weight (T,) in [0, 1] of a planned kick, for :meth:`BalanceFeedback.apply`.

    1 while the kicking foot is planned above ``lift_height`` (m); before lift-off it rises over
    ``ramp`` seconds and after touch-down it falls over ``ramp`` seconds, or by the end of the plan
    if that comes sooner (cosine blends), so the arm counterbalance moves while both feet are
    still down and is back at rest when the plan ends. All zeros if the foot never lifts.
    """
    height = np.asarray(kick_foot_height, dtype=float)
    lifted = np.flatnonzero(height > lift_height)
    times = dt * np.arange(len(height))
    if len(lifted) == 0:
        return np.zeros(len(height))
    lift_off, touch_down = times[lifted[0]], times[lifted[-1]]
    fall = min(ramp, times[-1] - touch_down)
    rising = np.clip((times - (lift_off - ramp)) / ramp, 0.0, 1.0)
    falling = np.clip(1.0 - (times - touch_down) / fall, 0.0, 1.0) if fall > 0.0 else times <= touch_down
    weight = 0.5 - 0.5 * np.cos(np.pi * np.minimum(rising, falling))
    weight[lifted[0] : lifted[-1] + 1] = 1.0
    return weight


class BalanceFeedback:
    """Support-ankle PD on the torso tilt, support hip-roll sag integral and arm counterbalance,
    one control period at a time."""

    def __init__(self, support_side: str, gains: BalanceGains, period: float) -> None:
        prefix = "L" if support_side == "left" else "R"
        self.pitch_joint = f"{prefix}AnklePitch"
        self.roll_joint = f"{prefix}AnkleRoll"
        self.hip_roll_joint = f"{prefix}HipRoll"
        # +1: "towards the support side" is +y (left support); shoulder roll > 0 moves an arm +y.
        self._outwards = 1.0 if support_side == "left" else -1.0
        self.gains = gains
        self.period = period
        self._previous: tuple[float, float] | None = None
        self._hip_roll_integral = 0.0

    def correction(self, torso_rotation: NDArray[np.float64]) -> tuple[float, float]:
        """Support ankle (pitch, roll) corrections from the torso tilt and its rate, rad."""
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

    def hip_roll_correction(
        self, targets: Mapping[str, float], joint_positions: Mapping[str, float] | None, single: bool
    ) -> float:
        """Support hip-roll sag compensation, rad: the clipped integral of its tracking error."""
        g = self.gains
        if joint_positions is not None and single:
            error = targets[self.hip_roll_joint] - joint_positions[self.hip_roll_joint]
            self._hip_roll_integral += g.hip_roll_i * error * self.period
        elif g.hip_roll_decay > 0.0:
            self._hip_roll_integral *= math.exp(-self.period / g.hip_roll_decay)
        else:
            self._hip_roll_integral = 0.0
        limit = g.hip_roll_i_limit
        self._hip_roll_integral = float(np.clip(self._hip_roll_integral, -limit, limit))
        return self._hip_roll_integral

    def apply(
        self,
        targets: Mapping[str, float],
        torso_rotation: NDArray[np.float64],
        *,
        joint_positions: Mapping[str, float] | None = None,
        support_weight: float | None = None,
    ) -> dict[str, float]:
        """Corrected joint targets for this period.

        ``joint_positions`` (measured, rad) enable the hip-roll sag integral; ``support_weight``
        (:func:`support_schedule` at this period) schedules the arm counterbalance and marks
        single support (weight 1) for the integral. Without a weight the integral runs in every
        phase and the arms stay as planned; without both, only the ankle PD acts.
        """
        d_pitch, d_roll = self.correction(torso_rotation)
        corrected = dict(targets)
        corrected[self.pitch_joint] = corrected[self.pitch_joint] + d_pitch
        corrected[self.roll_joint] = corrected[self.roll_joint] + d_roll
        single = support_weight is None or support_weight >= 1.0
        corrected[self.hip_roll_joint] += self.hip_roll_correction(targets, joint_positions, single)
        if support_weight is not None:
            arm = self._outwards * self.gains.arm_roll * float(np.clip(support_weight, 0.0, 1.0))
            for shoulder in ("LShoulderRoll", "RShoulderRoll"):
                if shoulder in corrected:
                    corrected[shoulder] += arm
        return corrected
