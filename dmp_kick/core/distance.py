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
simulated kicks (``dmp-kick calibrate``) as a quadratic law of the rolling speed in the planned
speed, with the ball's place,

    v_roll = c0 + c1·v + c2·v² + c3·(x − x_r) + c4·(|y| − y_r),   d = max(v_roll, 0)² / (2a),

(x, y the ball in ``base_footprint``, |y| for both feet; x_r, y_r the middle of the workspace) by
least squares on the measured v_roll = √(2a·d). On the default floor an affine law in v alone
left 0.31 m RMS: the servos deliver less of a fast swing and the slowest pushes lose more to the
slide (the quadratic: 0.23 m), and the farther the ball, the less of the swing's speed meets it
(with the place: 0.19 m, at most 13 % of the distance). The fit is used only where it rises,
within the calibrated speeds. The fit holds for the floor it was made on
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
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from dmp_kick.core.primitive import KickPrimitive

CALIBRATION_FORMAT_VERSION = 1
CALIBRATION_KIND = "dmp_kick/DistanceModel"
#: The ball place the model's place terms are relative to: the middle of the workspace of a
#: right kick (x, |y|), base_footprint.
REFERENCE_BALL = (0.17, 0.045)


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
    """v_roll(v, ball) and d = v_roll²/(2a) over the calibrated speeds (module docstring);
    ``coefficients`` are (c0, c1, c2, c3, c4)."""

    coefficients: tuple[float, ...]
    min_speed: float
    max_speed: float
    floor: FloorParameters
    strike: tuple[float, ...]
    kicks: tuple[CalibrationKick, ...] = field(default=())

    def __post_init__(self) -> None:
        if len(self.coefficients) != 5 or not all(map(math.isfinite, self.coefficients)):
            raise CalibrationError(f"calibration needs 5 finite coefficients: {self.coefficients}")
        if not 0.0 < self.min_speed < self.max_speed:
            raise CalibrationError(
                f"calibrated speeds must satisfy 0 < min < max, got {self.min_speed}, "
                f"{self.max_speed}"
            )
        if self.rest_distance(self.min_speed, REFERENCE_BALL) <= 0.0:
            raise CalibrationError("the slowest calibrated kick does not move the ball")
        _, c1, c2, _, _ = self.coefficients
        if min(c1 + 2.0 * c2 * v for v in (self.min_speed, self.max_speed)) <= 0.0:
            raise CalibrationError(
                "the fitted rolling speed does not rise with the contact speed over the "
                f"calibrated {self.min_speed}..{self.max_speed} m/s"
            )

    @property
    def deceleration(self) -> float:
        return self.floor.rolling_deceleration

    def min_distance(self, ball: tuple[float, float]) -> float:
        """The shortest calibrated rest distance (m) from ``ball`` (base_footprint x, y)."""
        return self.rest_distance(self.min_speed, ball)

    def max_distance(self, ball: tuple[float, float]) -> float:
        """The longest calibrated rest distance (m) from ``ball``."""
        return self.rest_distance(self.max_speed, ball)

    def _place(self, ball: tuple[float, float]) -> float:
        """c0 plus the ball's place terms."""
        c0, _, _, c3, c4 = self.coefficients
        return c0 + c3 * (ball[0] - REFERENCE_BALL[0]) + c4 * (abs(ball[1]) - REFERENCE_BALL[1])

    def rolling_speed(self, contact_speed: float, ball: tuple[float, float]) -> float:
        _, c1, c2, _, _ = self.coefficients
        return self._place(ball) + contact_speed * (c1 + c2 * contact_speed)

    def rest_distance(self, contact_speed: float, ball: tuple[float, float]) -> float:
        """Predicted rest distance (m) of a kick from ``ball`` at ``contact_speed`` (m/s)."""
        rolling = self.rolling_speed(contact_speed, ball)
        return max(rolling, 0.0) ** 2 / (2.0 * self.deceleration)

    def contact_speed(self, distance: float, ball: tuple[float, float]) -> float:
        """The contact speed (m/s) for a rest ``distance`` (m) from ``ball``, inside the
        calibrated range."""
        low, high = self.min_distance(ball), self.max_distance(ball)
        if not low <= distance <= high:
            raise CalibrationError(
                f"distance {distance:.2f} m is outside the calibrated {low:.2f}..{high:.2f} m "
                f"from this ball"
            )
        wanted = math.sqrt(2.0 * self.deceleration * distance)
        _, c1, c2, _, _ = self.coefficients
        c0 = self._place(ball)
        if abs(c2) < 1e-12:
            return (wanted - c0) / c1
        # The rising root: v_roll increases over the calibrated speeds (checked at the fit).
        root = math.sqrt(max(c1 * c1 - 4.0 * c2 * (c0 - wanted), 0.0))
        return (-c1 + root) / (2.0 * c2)

    def residuals(self) -> np.ndarray:
        """Measured minus predicted rest distance (m) of every calibration kick."""
        return np.array(
            [k.distance - self.rest_distance(k.contact_speed, k.ball) for k in self.kicks]
        )

    def relative_residual_max(self) -> float:
        """Largest |measured − predicted| / measured rest distance over the calibration."""
        if not self.kicks:
            return 0.0
        measured = np.array([k.distance for k in self.kicks])
        return float(np.max(np.abs(self.residuals()) / measured))

    def holds_for(
        self, primitive: KickPrimitive, floor: FloorParameters | None = None
    ) -> str | None:
        """Why this model does not hold for ``primitive`` (and ``floor``, if given), or None
        if it does."""
        if floor is not None and floor != self.floor:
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
            "coefficients": list(self.coefficients),
            "min_speed": self.min_speed,
            "max_speed": self.max_speed,
            "reference_ball": list(REFERENCE_BALL),
            "min_distance": self.min_distance(REFERENCE_BALL),
            "max_distance": self.max_distance(REFERENCE_BALL),
            "floor": asdict(self.floor),
            "strike": list(self.strike),
            "residual_rms": float(np.sqrt(np.mean(residuals**2))) if len(residuals) else 0.0,
            "residual_max": float(np.max(np.abs(residuals))) if len(residuals) else 0.0,
            "relative_residual_max": self.relative_residual_max(),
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
                coefficients=tuple(float(c) for c in data["coefficients"]),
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
    """Least-squares fit of v_roll = c0 + c1 v + c2 v² to simulated kicks (module docs)."""
    if len(kicks) < 4:
        raise CalibrationError(f"a distance fit needs at least 4 kicks, got {len(kicks)}")
    speed = np.array([k.contact_speed for k in kicks])
    rolling = np.sqrt(2.0 * floor.rolling_deceleration * np.array([k.distance for k in kicks]))
    if np.ptp(speed) <= 0.0:
        raise CalibrationError("the calibration kicks all have one contact speed")
    x = np.array([k.ball[0] for k in kicks]) - REFERENCE_BALL[0]
    y = np.abs(np.array([k.ball[1] for k in kicks])) - REFERENCE_BALL[1]
    design = np.column_stack([np.ones_like(speed), speed, speed**2, x, y])
    coefficients, *_ = np.linalg.lstsq(design, rolling, rcond=None)
    return DistanceModel(
        coefficients=tuple(float(c) for c in coefficients),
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


def load_calibration(path: Path) -> DistanceModel:
    """A calibration file (``dmp-kick calibrate``); CalibrationError names the problem."""
    if not path.is_file():
        raise CalibrationError(f"calibration file {path} does not exist")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as error:
        raise CalibrationError(f"{path}: not valid YAML ({error})") from error
    try:
        return DistanceModel.from_dict(data)
    except CalibrationError as error:
        raise CalibrationError(f"{path}: {error}") from error


def save_calibration(model: DistanceModel, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(model.to_dict(), sort_keys=False), encoding="utf-8")
    return path
