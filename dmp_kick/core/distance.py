"""Kick distance control: a requested rest distance to a contact speed, through a fitted model.

The model (``DistanceModel``) follows the ball from the strike to rest:

* the impact: the foot meets the ball at the planned contact speed v (m/s); the ball leaves with
  (1 + e)·m_f/(m_f + m_b) of the foot's speed (shared/reference/kick_power_direction.md §1.5), and
  the servos deliver a share of the planned speed;
* the slide: hit at its centre height the ball leaves without spin and slides until friction
  rolls it, at 5/7 of its speed for a solid sphere;
* the roll: it then slows at the floor's constant deceleration a and rests after
  d = v_roll²/(2a) (B-Human's ``BallPhysics`` model, §4.2).

None of these shares is known for a NAO and a foam ball, so their product is fitted from
simulated kicks (``dmp-kick calibrate``) as the rolling speed's affine law in the planned speed,

    v_roll = gain·v + offset,   d(v) = max(v_roll, 0)² / (2a),

by least squares on the measured v_roll = √(2a·d). The fit holds for the floor it was made on
(``FloorParameters``: rolling deceleration, friction, the impact's restitution and contact
time) and for the kick primitive it was made with (its strike's signature: the demonstrated
strike sampled at 11 instants, compared to 1e-6, so that the last bits a CPU gives a fit do not
matter): the planner uses it only for those, and the calibration command refits it when either
changes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field, fields
from typing import Any

import numpy as np

from dmp_kick.core.primitive import KickPrimitive

CALIBRATION_FORMAT_VERSION = 1
CALIBRATION_KIND = "dmp_kick/DistanceModel"


class CalibrationError(ValueError):
    """A calibration file or fit that cannot be used; the message says why."""


@dataclass(frozen=True)
class FloorParameters:
    """What the strike and the roll depend on in the simulator (SI units)."""

    rolling_deceleration: float
    floor_friction: float
    ball_restitution: float
    ball_contact_time: float


@dataclass(frozen=True)
class CalibrationKick:
    """One simulated kick of the fit: planned contact speed (m/s), measured rest distance (m)."""

    contact_speed: float
    distance: float
    ball: tuple[float, float]


@dataclass(frozen=True)
class DistanceModel:
    """v_roll = gain·v + offset and d = v_roll²/(2a) over the calibrated speeds (module docs)."""

    gain: float
    offset: float
    min_speed: float
    max_speed: float
    floor: FloorParameters
    strike: tuple[float, ...]
    kicks: tuple[CalibrationKick, ...] = field(default=())

    def __post_init__(self) -> None:
        if not (self.gain > 0.0 and math.isfinite(self.offset)):
            raise CalibrationError(f"calibration gain must be > 0, got {self.gain}")
        if not 0.0 < self.min_speed < self.max_speed:
            raise CalibrationError(
                f"calibrated speeds must satisfy 0 < min < max, got {self.min_speed}, "
                f"{self.max_speed}"
            )
        if self.rest_distance(self.min_speed) <= 0.0:
            raise CalibrationError("the slowest calibrated kick does not move the ball")

    @property
    def deceleration(self) -> float:
        return self.floor.rolling_deceleration

    @property
    def min_distance(self) -> float:
        return self.rest_distance(self.min_speed)

    @property
    def max_distance(self) -> float:
        return self.rest_distance(self.max_speed)

    def rest_distance(self, contact_speed: float) -> float:
        """Predicted rest distance (m) of a kick at ``contact_speed`` (m/s)."""
        rolling = max(self.gain * contact_speed + self.offset, 0.0)
        return rolling**2 / (2.0 * self.deceleration)

    def contact_speed(self, distance: float) -> float:
        """The contact speed (m/s) for a rest ``distance`` (m) inside the calibrated range."""
        if not self.min_distance <= distance <= self.max_distance:
            raise CalibrationError(
                f"distance {distance:.2f} m is outside the calibrated "
                f"{self.min_distance:.2f}..{self.max_distance:.2f} m"
            )
        return (math.sqrt(2.0 * self.deceleration * distance) - self.offset) / self.gain

    def residuals(self) -> np.ndarray:
        """Measured minus predicted rest distance (m) of every calibration kick."""
        return np.array([k.distance - self.rest_distance(k.contact_speed) for k in self.kicks])

    def holds_for(self, floor: FloorParameters, primitive: KickPrimitive) -> str | None:
        """Why this model does not hold for ``floor`` and ``primitive``, or None if it does."""
        if floor != self.floor:
            return f"it was fitted on floor {asdict(self.floor)}, not {asdict(floor)}"
        signature = strike_signature(primitive)
        if (
            len(signature) != len(self.strike)
            or np.max(np.abs(np.subtract(signature, self.strike))) > SIGNATURE_TOLERANCE
        ):
            return "it was fitted with another kick primitive (its strike differs)"
        return None

    def to_dict(self) -> dict[str, Any]:
        residuals = self.residuals()
        return {
            "format_version": CALIBRATION_FORMAT_VERSION,
            "kind": CALIBRATION_KIND,
            "gain": self.gain,
            "offset": self.offset,
            "min_speed": self.min_speed,
            "max_speed": self.max_speed,
            "min_distance": self.min_distance,
            "max_distance": self.max_distance,
            "floor": asdict(self.floor),
            "strike": list(self.strike),
            "residual_rms": float(np.sqrt(np.mean(residuals**2))) if len(residuals) else 0.0,
            "residual_max": float(np.max(np.abs(residuals))) if len(residuals) else 0.0,
            "kicks": [asdict(kick) | {"ball": list(kick.ball)} for kick in self.kicks],
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> DistanceModel:
        if not isinstance(data, Mapping):
            raise CalibrationError(f"a calibration must be a mapping, got {type(data).__name__}")
        if data.get("kind") != CALIBRATION_KIND:
            raise CalibrationError(f"calibration kind is {data.get('kind')!r}, not a DistanceModel")
        if data.get("format_version") != CALIBRATION_FORMAT_VERSION:
            raise CalibrationError(
                f"calibration format_version {data.get('format_version')!r} is not supported "
                f"(expected {CALIBRATION_FORMAT_VERSION})"
            )
        try:
            floor = FloorParameters(
                **{f.name: float(data["floor"][f.name]) for f in fields(FloorParameters)}
            )
            kicks = tuple(
                CalibrationKick(
                    float(k["contact_speed"]), float(k["distance"]), tuple(map(float, k["ball"]))
                )
                for k in data.get("kicks", ())
            )
            return cls(
                gain=float(data["gain"]),
                offset=float(data["offset"]),
                min_speed=float(data["min_speed"]),
                max_speed=float(data["max_speed"]),
                floor=floor,
                strike=tuple(float(v) for v in data["strike"]),
                kicks=kicks,
            )
        except (KeyError, TypeError, ValueError) as error:
            raise CalibrationError(f"calibration is malformed: {error!r}") from error


def fit_distance_model(
    kicks: Sequence[CalibrationKick],
    floor: FloorParameters,
    primitive: KickPrimitive,
) -> DistanceModel:
    """Least-squares fit of v_roll = gain·v + offset to simulated kicks (module docstring)."""
    if len(kicks) < 3:
        raise CalibrationError(f"a distance fit needs at least 3 kicks, got {len(kicks)}")
    speed = np.array([k.contact_speed for k in kicks])
    rolling = np.sqrt(2.0 * floor.rolling_deceleration * np.array([k.distance for k in kicks]))
    if np.ptp(speed) <= 0.0:
        raise CalibrationError("the calibration kicks all have one contact speed")
    gain, offset = np.polyfit(speed, rolling, 1)
    return DistanceModel(
        gain=float(gain),
        offset=float(offset),
        min_speed=float(speed.min()),
        max_speed=float(speed.max()),
        floor=floor,
        strike=strike_signature(primitive),
        kicks=tuple(kicks),
    )


#: Largest difference (m, and quaternion components) of two strikes that count as the same.
SIGNATURE_TOLERANCE = 1e-6


def strike_signature(primitive: KickPrimitive) -> tuple[float, ...]:
    """The demonstrated strike (position and sole orientation) at 11 equally spaced instants,
    rounded to 1e-9: what the distance fit depends on."""
    times = np.linspace(0.0, primitive.foot_strike.duration, 11)
    position = primitive.foot_strike.rollout(times=times).position
    orientation = primitive.foot_strike_orientation.rollout(times=times).quaternion
    samples = np.concatenate([position, orientation], axis=1).ravel()
    return tuple(round(float(v), 9) for v in samples)
