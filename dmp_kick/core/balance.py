"""Feedback and counterbalance on top of the feed-forward joint trajectory (paper section 2.3).

The plan assumes a rigid robot with the torso upright and the arms held. On one leg the MuJoCo
NAO (position servos, kp = effort / 0.04 rad) breaks that in four measured ways; each term below
answers one of them (numbers: default ball, pinocchio inverse dynamics of the plan and MuJoCo runs
of :mod:`dmp_kick.sim.kick_run`).

* **Support hip-roll sag.** In single support the support HipRoll carries the upper body and the
  kicking leg, whose centre of mass hangs ~57 mm to the kicking side of the hip: 0.86-0.89 of its
  3.35 N m effort limit. A proportional servo then sits 2.0-2.3 deg short of its target, the upper
  body rolls towards the kicking side and, held on one leg without compensation, the robot tips
  over the inner sole edge within 0.2 s. The hip target is therefore raised by ``hip_roll_ff``
  in proportion to the single-support weight (the static sag of ~0.03 rad plus a small lean of
  the upper body over the stance leg, which lowers the hip load further), and the remaining
  tracking error is integrated while the kicking foot is off the floor. The integral is clipped
  to the saturation error effort / kp, beyond which a servo produces no more torque, so it
  cannot wind up.
* **Arm counterbalance.** Even without sag the hip roll keeps ~10 % torque reserve, which the
  lift-off and the swing use up (the servo saturates, the torso rolls by 3-4 deg and the CoP pins
  the inner sole edge). Both arms swing towards the support side by ``arm_roll`` of shoulder roll
  with the weight shift: the hip load drops to 0.72-0.75 and the whole-body COM moves ~9 mm
  outwards, away from the inner bound the ZMP plan rides on.
* **Sway on the ankle.** The body sways on the stiff support ankle at ~2.2 Hz with the servo's
  damping only (damping ratio ~0.1); the CoP, the ankle torque over the weight, rings by
  +-10-20 mm after each disturbance. As in B-Human's gyro feedback the support ankle's pitch and
  roll are corrected by the torso tilt and its rate; the rate term damps the sway (in a push test
  a roll rate gain of 0.03-0.05 decays it ~3x per 0.25 s; 0.08 and more destabilise it through
  the 10 ms control delay). The correction is scaled by the square root of the single-support
  weight: with the kicking foot carrying the body, a support-ankle torque only tips the lightly
  loaded support foot (and, in the closed chain of double support, fights the other leg).
* **The support ankle's compliance.** A position servo gives a torque τ only ``τ / kp`` short of
  its target (``kp = effort / saturation_error``, docs/MODEL.md). The plan asks the support ankle
  for the torque that puts the centre of pressure at its ZMP, up to 0.7 of the effort in single
  support and more when the weight shifts back after touch-down (the ZMP at the sole's outer
  edge); the ankle then sits 20-40 mrad short in pitch and roll and the body leans by as much
  over the support foot (measured on the power kick: the torso rolled 2-3 deg outward, the
  kicking foot rose 2-5 mm off the floor and carried nothing, and the support foot's centre of
  pressure ran 1-2.5 cm past the planned ZMP to its front-outer corner). That static error is
  fed forward (:func:`support_ankle_feedforward`): the ankle torque that the trajectory's own
  multibody ZMP needs on the support sole, ``ankle_torque_ff`` of it divided by kp, scheduled
  by the single-support weight. It is derived from the plan, not from measured torques: a
  loop closed on the measured centre of pressure (the FSRs) or the servo's error runs through
  the same ankle with a gain of +1 per unit share, cancelling the servo's stiffness (tried at
  a share of 0.5, it lost CoP share on the power kick).
* **Levelling the unloaded sole.** Around touch-down the weight moves onto the kicking foot and the
  support foot carries as little as 2-10 N; its sole then follows the leg rather than the floor
  and tilts by 1.3-1.9 deg. In double support the support ankle therefore integrates the measured
  sole tilt away, in proportion to the share of the weight the schedule gives the kicking foot;
  the integral fades (0.1 s) once the support foot carries the body again. The tilt is measured
  against the floor as the sole lay on it at the first period, both feet flat (IMU and leg
  kinematics sense the sole against gravity, not against the floor): levelled against gravity,
  the sole on a floor sloped by up to 1 deg was driven onto its edge, and 114 of 200 kicks of
  the randomised robustness study failed on the sole's tilt (with the floor's slope alone, 4 of
  12 of those robots; with every other parameter but the slope, 1 of 12).

Corrections are bounded, so feedback can never command a large jump.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.support import support_box
from dmp_kick.model.nao_table import joint, sole_hull, total_mass
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, GRAVITY

Array = NDArray[np.float64]

#: s: time constant with which the sole-levelling integral fades in single support.
_LEVEL_FADE = 0.1
#: s: the ZMP of the ankle torque feed-forward is averaged over the samples within ±this. The
#: ZMP of a sampled trajectory (second differences) carries 10-20 Hz content that a body
#: swaying on its ankle at ~2 Hz cannot follow and a servo should not be sent. Power-kick
#: sweep (docs/MODEL.md, this constant patched), successful of 84: ±0 and ±0.03 s: 84, ±0.05 s:
#: 82 (with a support transition of 0.2 s an earlier sweep found ±0.03 s best, unsmoothed the
#: worst).
TORQUE_SMOOTHING = 0.03


@dataclass(frozen=True)
class BalanceGains:
    pitch_p: float = 0.6  # rad of support ankle pitch per rad of torso pitch
    #: rad per rad/s. 0.0275 from the 7x7 grid of both feet: 0.02 lets the support leg rock in
    #: pitch during the swing (ball travel down to 0.34 m), 0.035 costs CoP share (0.987).
    pitch_d: float = 0.0275
    #: rad of support ankle roll per rad of torso roll. Small: at lift-off the torso rolls with
    #: the hip sag, and a stiff whole-body roll answer (0.6) throws the CoP onto the inner edge.
    roll_p: float = 0.1
    roll_d: float = 0.045  # rad per rad/s: damps the ~2.2 Hz sway on the ankle (see above)
    limit: float = 0.15  # rad, largest ankle correction
    #: rad added to the support hip roll at full single-support weight: the static sag (~0.03 rad
    #: at 0.72-0.75 of the effort) plus ~0.9 deg of upper-body lean over the stance leg.
    hip_roll_ff: float = 0.045
    #: 1/s: rate at which the support hip roll's remaining tracking error is integrated (a slow
    #: trim of the feed-forward; 3/s and more start to excite the ankle sway).
    hip_roll_i: float = 1.0
    #: rad: bound of that integral, the servo's saturation error effort / kp (docs/MODEL.md).
    hip_roll_i_limit: float = 0.04
    #: s: time constant with which the integral fades once the kicking foot is down again.
    hip_roll_decay: float = 0.1
    #: rad of shoulder roll towards the support side at full single-support weight (both arms;
    #: 0.6 rad is what the inner arm has from StandInit to its joint limit).
    arm_roll: float = 0.6
    #: 1/s: rate at which the support sole's measured tilt is integrated away in double support
    #: (60/s leaves 0.8-0.9 deg of tilt at the end of the kick, 150/s 0.4 deg).
    sole_level_i: float = 150.0
    #: Share of the support ankle's planned torque fed forward as its servo's static error (the
    #: module docstring); 0 turns it off, 1 cancels the simulated servo's error. Power-kick
    #: sweep (docs/MODEL.md), successful of 84: 0: 39, 0.7: 83, 1.0: 84, 1.2: 84, 1.3: 84.
    #: 1.2, not 1: the support knee and hip sag too, and with them the body tipped up to
    #: 26 mrad forward as the weight came onto the support foot; the pitch feedback's answer
    #: drove the support ankle to its torque limit there in every straight kick (206 control
    #: periods over the saturation sweep's 34 kicks); at 1.2 the tip is 20 mrad and no period
    #: (1.1: 30; 1.3, 1.4: none, but more periods after the strike), all 34 still successful
    #: (docs/MODEL.md, "Servo torque saturation"). 1.4 since the sole is levelled against the
    #: floor it started on: levelled against gravity, the integral had wound up ~0.8 deg of
    #: toe-down against a sole held flat in double support (a 0.05 deg contact tilt integrated
    #: at sole_level_i), more feed-forward in effect; without it, periods with the support
    #: ankle at its limit before the contact, 1.2: 221, 1.3: 38, 1.4 and 1.5: none (1.5: 41 %
    #: more after it than 1.4).
    ankle_torque_ff: float = 1.4

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"balance gain {item.name} must be finite and ≥ 0, got {value}")


def torso_pitch_roll(rotation: NDArray[np.float64]) -> tuple[float, float]:
    """Forward pitch (about y) and roll (about x) of the torso's up axis, rad."""
    up = rotation[:, 2]
    return math.atan2(up[0], up[2]), math.atan2(-up[1], up[2])


def sole_pitch_roll(rotation: NDArray[np.float64]) -> tuple[float, float]:
    """Pitch (about y) and roll (about x) of a sole frame against the floor, rad; a support ankle
    pitch or roll of +δ with the shank held turns the sole by +δ about the same axis."""
    return math.atan2(-rotation[2, 0], rotation[2, 2]), math.atan2(rotation[2, 1], rotation[2, 2])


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
    falling = (
        np.clip(1.0 - (times - touch_down) / fall, 0.0, 1.0) if fall > 0.0 else times <= touch_down
    )
    weight = 0.5 - 0.5 * np.cos(np.pi * np.minimum(rising, falling))
    weight[lifted[0] : lifted[-1] + 1] = 1.0
    return weight


def support_ankle_feedforward(
    zmp: ArrayLike, support_weight: ArrayLike, support_side: str, share: float, period: float
) -> Array:
    """Support ankle (pitch, roll) target offsets (T,2), rad, that make its servo give the torque
    of the planned ZMP (the module docstring's compliance term).

    ``zmp`` (T,2): the trajectory's ZMP in the support sole frame (the ankle above its origin);
    ``support_weight`` (T,): :func:`support_schedule`; one row every ``period`` s. The support
    foot carries the weight times the robot's weight with its centre of pressure at the ZMP
    (averaged within ±:data:`TORQUE_SMOOTHING`) clipped to the sole's box, so the ankle torque
    is that force times the lever; ``share`` of torque / kp is returned, each axis within the
    servo's saturation error (beyond it a servo gives no more torque).
    """
    point = np.atleast_2d(np.asarray(zmp, dtype=float))
    half = round(TORQUE_SMOOTHING / period)
    if half > 0:
        padded = np.pad(point, ((half, half), (0, 0)), mode="edge")
        window = np.ones(2 * half + 1) / (2 * half + 1)
        point = np.column_stack([np.convolve(column, window, "valid") for column in padded.T])
    weight = np.asarray(support_weight, dtype=float).reshape(-1, 1)
    lower, upper = support_box(sole_hull(support_side), 0.0)
    torque = np.clip(weight, 0.0, 1.0) * total_mass() * GRAVITY * np.clip(point, lower, upper)
    prefix = "L" if support_side == "left" else "R"
    saturation = DEFAULT_SIM_PARAMETERS.saturation_error
    compliance = np.array(
        [saturation / joint(f"{prefix}Ankle{axis}").effort for axis in ("Pitch", "Roll")]
    )
    # A CoP ahead of the ankle needs a toe-down pitch torque (+); outward of it (+y on the
    # left foot, -y on the right) a roll torque about -x on both, as both roll joints turn
    # about +x.
    offsets = share * compliance * torque * np.array([1.0, -1.0])
    return np.clip(offsets, -saturation, saturation)


class BalanceFeedback:
    """The terms of the module docstring for one support foot, one control period at a time."""

    def __init__(self, support_side: str, gains: BalanceGains, period: float) -> None:
        prefix = "L" if support_side == "left" else "R"
        self.pitch_joint = f"{prefix}AnklePitch"
        self.roll_joint = f"{prefix}AnkleRoll"
        self.hip_roll_joint = f"{prefix}HipRoll"
        # Roll joints turn about +x in both legs and arms: > 0 moves an arm towards +y (the
        # support side of a left support foot) and lifts the pelvis's +y side on a left hip,
        # which is what the support hip's sag (towards the kicking side) takes back.
        self._towards_support = 1.0 if support_side == "left" else -1.0
        self.gains = gains
        self.period = period
        self._previous: tuple[float, float] | None = None
        self._hip_roll_integral = 0.0
        self._level = np.zeros(2)  # (pitch, roll) sole-levelling integral, rad
        self._floor: NDArray[np.float64] | None = None  # the sole's attitude at the start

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
        self,
        targets: Mapping[str, float],
        joint_positions: Mapping[str, float] | None,
        single: bool,
    ) -> float:
        """Support hip-roll sag integral, rad: the clipped integral of its tracking error."""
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

    def level_correction(self, sole_rotation: NDArray[np.float64], weight: float) -> Array:
        """Support ankle (pitch, roll) that levels the sole while the kicking foot carries the
        share ``1 - weight`` of the body, rad; it fades while the support foot carries it. The
        first ``sole_rotation`` is the floor's: the tilt is the sole's against it."""
        kick_share = 1.0 - weight
        if self._floor is None:
            self._floor = np.asarray(sole_rotation, dtype=float).copy()
        tilt = np.array(sole_pitch_roll(self._floor.T @ sole_rotation))
        self._level -= self.gains.sole_level_i * kick_share * tilt * self.period
        self._level *= math.exp(-self.period * weight / _LEVEL_FADE)
        self._level = np.clip(self._level, -self.gains.limit, self.gains.limit)
        return self._level

    def apply(
        self,
        targets: Mapping[str, float],
        torso_rotation: NDArray[np.float64],
        *,
        joint_positions: Mapping[str, float] | None = None,
        support_weight: float | None = None,
        sole_rotation: NDArray[np.float64] | None = None,
        ankle_offset: ArrayLike | None = None,
    ) -> dict[str, float]:
        """Corrected joint targets for this period.

        ``support_weight`` (:func:`support_schedule` at this period) schedules the hip feed-forward,
        the arms and the ankle PD, and marks single support (weight 1) for the hip integral;
        ``joint_positions`` (measured, rad) enable that integral and ``sole_rotation`` (the
        support sole's measured rotation, world) the sole levelling; ``ankle_offset`` (pitch,
        roll, rad: :func:`support_ankle_feedforward` at this period) is added as it is. Without
        a weight the robot is taken to be in single support: the ankle PD acts in full, the hip
        integral runs when joint positions are given, and the hip feed-forward, arms and
        levelling stay off.
        """
        single = support_weight is None or support_weight >= 1.0
        d_pitch, d_roll = self.correction(torso_rotation)
        corrected = dict(targets)
        hip = self.hip_roll_correction(targets, joint_positions, single)
        if support_weight is not None:
            weight = float(np.clip(support_weight, 0.0, 1.0))
            d_pitch *= math.sqrt(weight)
            d_roll *= math.sqrt(weight)
            hip += self._towards_support * self.gains.hip_roll_ff * weight
            arm = self._towards_support * self.gains.arm_roll * weight
            for shoulder in ("LShoulderRoll", "RShoulderRoll"):
                if shoulder in corrected:
                    corrected[shoulder] += arm
            if sole_rotation is not None:
                level_pitch, level_roll = self.level_correction(sole_rotation, weight)
                d_pitch += float(level_pitch)
                d_roll += float(level_roll)
        if ankle_offset is not None:
            offset_pitch, offset_roll = np.asarray(ankle_offset, dtype=float)
            d_pitch += float(offset_pitch)
            d_roll += float(offset_roll)
        corrected[self.pitch_joint] += d_pitch
        corrected[self.roll_joint] += d_roll
        corrected[self.hip_roll_joint] += hip
        return corrected
