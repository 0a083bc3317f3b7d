"""Kick distance and direction control: a requested rest point to a strike, through a fitted model.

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
speed, with the ball's place and the strike's direction α (the direction the planner struck
along: the outline edge's normal, kick_geometry.strike_geometry),

    v_roll = c0 + c1·v + c2·v² + c3·(x − x_r) + c4·(y − y_r)
             + c5·α² + c6·α²·v + c7·α + c8·α·v
             + (c9·(x − x_r) + c10·(y − y_r))·v + (c11·(x − x_r) + c12·(y − y_r))·v²,
    d = max(v_roll, 0)² / (2a),

(x, y the ball in ``base_footprint`` as a right kick sees it: a left kick's y mirrored; x_r, y_r
the middle of the straight workspace), by least squares on the measured v_roll = √(2a·d). A
turned strike meets the ball off the swing's direction, spending some of the foot's speed on
sliding along it, and more so outward than inward (the α and α·v terms). The ball's place
changes the share of the planned speed the leg delivers, and how it runs out (the place·v and
place·v² terms): a ball near the robot is struck more squarely at mid speeds, but its swing
meets the hip's and knee's torque limits sooner, and its distance levels off above ~1.2 m/s
(from x 0.155 m, 4.1 m at 1.2 m/s, 4.6 m at 1.49 m/s). Where the law so fitted peaks inside the
calibrated speeds, its peak is the ball's longest kick: a faster command would roll it no
farther.

The ball does not leave quite along the struck edge's normal either: the foot's friction drags it
towards the swing's direction, the more the faster. The direction law is fitted from the same
kicks,

    φ = g0 + g1·α + g3·α³ + g4·v,

α and φ in the frame of a right kick (a left kick is mirrored; positive is inwards, towards the
support foot), and the planner strikes along the α whose φ is the direction asked for, at the
speed whose distance is asked for (``DistanceModel.strike_for``), within the calibrated aims.
A kick that leaves more than 5° off the others' direction law is a glancing strike and is left
out of both fits (listed in the calibration file as ``glancing``).

On the default floor (``dmp-kick calibrate``, the shipped data/calibration/kick_distance.yaml):
181 kicks at 0.3..1.4 m/s (the straight ones struck along the aim the planner strikes a straight
request with: ``sim/calibration.calibrate``), none glancing (the strikes whose sole the planner
finds would overlap the support foot are refused, not kicked); the rolling law leaves 0.147 m
RMS (at most 0.68 m; relatively at most 38 %), the direction law 3.0° at most; the calibrated
directions at 1 m/s span -48.4..+46.5°. The kick-to-kick scatter of the fastest kicks is of
that size: when the calibration reached 1.5 m/s, the ball rolled 4.9, 5.7 and 5.3 m at that
speed from three balls 5 mm apart (x 0.165 m at y -0.035 and -0.03, x 0.17 at -0.03), and 4.9
and 5.1 m from one ball kicked by the right foot and its mirror by the left. The fit is used
only where it rises, within the calibrated speeds and aims. It holds for the floor it was
made on (``FloorParameters``: rolling deceleration, friction, the impact's restitution and
contact time) and for the kick primitive it was made with (its strike's signature: the
demonstrated strike sampled at 11 instants, compared to 1e-6, so that the last bits a CPU gives
a fit do not matter): the planner uses it only for those, and the calibration command refits it
when either changes.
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

#: 2: the aim of every kick and the direction law; 3: the place·v and place·v² terms.
CALIBRATION_FORMAT_VERSION = 3
CALIBRATION_KIND = "dmp_kick/DistanceModel"
#: The ball place the model's place terms are relative to: the middle of the straight
#: workspace of a right kick (base_footprint, m).
REFERENCE_BALL = (0.17, -0.045)
#: The rolling speed's terms (c0 … c12, module docstring) and the direction law's (g0 … g4).
ROLLING_TERMS = (
    *("1", "v", "v²", "x − x_r", "y − y_r", "α²", "α²·v", "α", "α·v"),
    *("(x − x_r)·v", "(y − y_r)·v", "(x − x_r)·v²", "(y − y_r)·v²"),
)
DIRECTION_TERMS = ("1", "α", "α³", "v")
#: A kick whose ball leaves farther than this (rad) from the direction law of the others is a
#: glancing strike: the sole's edge met the ball off its normal (a corner, or sliding along it),
#: and the ball followed the foot's friction instead. It is left out of both fits and listed.
GLANCING_DIRECTION = math.radians(5.0)
#: Angles (rad) this close beyond a calibrated limit count as on it: the limit's own rounding.
ANGLE_ROUNDING = 1e-9
DISTANCE_ROUNDING = 1e-9  # m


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
    """One simulated kick of the fit: planned contact speed (m/s), measured rest distance (m),
    the ball (base_footprint, m), the direction struck along and the ball's measured direction
    (rad), all as a right kick sees them (a left kick's y and angles mirrored)."""

    contact_speed: float
    distance: float
    ball: tuple[float, float]
    aim: float = 0.0
    direction: float = 0.0


@dataclass(frozen=True)
class DistanceModel:
    """v_roll(v, ball, α) and d = v_roll²/(2a) over the calibrated speeds, and φ(α, v) (module
    docstring); ``coefficients`` are (c0, …, c12), ``direction_coefficients`` (g0, g1, g3, g4),
    ``aims`` the calibrated strike directions' range (rad, right-kick frame). ``kicks`` are
    the kicks fitted, ``glancing`` those left out of the fit (module docstring)."""

    coefficients: tuple[float, ...]
    direction_coefficients: tuple[float, ...]
    aims: tuple[float, float]
    min_speed: float
    max_speed: float
    floor: FloorParameters
    strike: tuple[float, ...]
    kicks: tuple[CalibrationKick, ...] = field(default=())
    glancing: tuple[CalibrationKick, ...] = field(default=())

    def __post_init__(self) -> None:
        if len(self.coefficients) != len(ROLLING_TERMS) or not all(
            map(math.isfinite, self.coefficients)
        ):
            raise CalibrationError(
                f"calibration needs {len(ROLLING_TERMS)} finite coefficients "
                f"({', '.join(ROLLING_TERMS)}): {self.coefficients}"
            )
        low, high = self.aims
        if not (
            len(self.direction_coefficients) == len(DIRECTION_TERMS)
            and all(map(math.isfinite, (*self.direction_coefficients, low, high)))
            and low <= 0.0 <= high
            and min(self._turning(aim) for aim in (low, 0.0, high)) > 0.0
        ):
            raise CalibrationError(
                f"the fitted direction law {self.direction_coefficients} "
                f"({', '.join(DIRECTION_TERMS)}) does not rise over the calibrated aims "
                f"{self.aims} rad (which must include 0)"
            )
        if not 0.0 < self.min_speed < self.max_speed:
            raise CalibrationError(
                f"calibrated speeds must satisfy 0 < min < max, got {self.min_speed}, "
                f"{self.max_speed}"
            )
        if self.rest_distance(self.min_speed, REFERENCE_BALL) <= 0.0:
            raise CalibrationError("the slowest calibrated kick does not move the ball")
        # Rising from the slowest kick: beyond its peak the law is cut (fastest_speed).
        for aim in (low, 0.0, high):
            _, linear, quadratic = self._in_speed(REFERENCE_BALL, aim)
            if linear + 2.0 * quadratic * self.min_speed <= 0.0:
                raise CalibrationError(
                    "the fitted rolling speed does not rise with the contact speed from the "
                    f"slowest calibrated kick ({self.min_speed} m/s) at aims {self.aims} rad"
                )

    @property
    def deceleration(self) -> float:
        return self.floor.rolling_deceleration

    def min_distance(self, ball: tuple[float, float], aim: float = 0.0) -> float:
        """The shortest calibrated rest distance (m) from ``ball`` (right-kick frame, m)."""
        return self.rest_distance(self.min_speed, ball, aim)

    def max_distance(self, ball: tuple[float, float], aim: float = 0.0) -> float:
        """The longest calibrated rest distance (m) from ``ball``."""
        return self.rest_distance(self.fastest_speed(ball, aim), ball, aim)

    def fastest_speed(self, ball: tuple[float, float], aim: float = 0.0) -> float:
        """The contact speed (m/s) of the longest kick from ``ball``: the calibrated fastest, or
        the peak of the law where it peaks before (a faster command rolls the ball no farther;
        module docstring)."""
        _, linear, quadratic = self._in_speed(ball, aim)
        if quadratic < 0.0:
            peak = -linear / (2.0 * quadratic)
            return min(max(peak, self.min_speed), self.max_speed)
        return self.max_speed

    def _in_speed(self, ball: tuple[float, float], aim: float) -> tuple[float, float, float]:
        """v_roll as constant + linear·v + quadratic·v² for this ball and aim."""
        c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, c12 = self.coefficients
        x, y = ball[0] - REFERENCE_BALL[0], ball[1] - REFERENCE_BALL[1]
        constant = c0 + c3 * x + c4 * y + aim * (c5 * aim + c7)
        return constant, c1 + aim * (c6 * aim + c8) + c9 * x + c10 * y, c2 + c11 * x + c12 * y

    def rolling_speed(
        self, contact_speed: float, ball: tuple[float, float], aim: float = 0.0
    ) -> float:
        constant, linear, quadratic = self._in_speed(ball, aim)
        return constant + contact_speed * (linear + quadratic * contact_speed)

    def rest_distance(
        self, contact_speed: float, ball: tuple[float, float], aim: float = 0.0
    ) -> float:
        """Predicted rest distance (m) of a kick from ``ball`` (right-kick frame, m) at
        ``contact_speed`` (m/s), struck along ``aim`` (rad, right-kick frame)."""
        rolling = self.rolling_speed(contact_speed, ball, aim)
        return max(rolling, 0.0) ** 2 / (2.0 * self.deceleration)

    def direction(self, aim: float, contact_speed: float) -> float:
        """The ball's direction (rad, right-kick frame) of a strike along ``aim`` at
        ``contact_speed``."""
        g0, g1, g3, g4 = self.direction_coefficients
        return g0 + aim * (g1 + g3 * aim * aim) + g4 * contact_speed

    def _turning(self, aim: float) -> float:
        _, g1, g3, _ = self.direction_coefficients
        return g1 + 3.0 * g3 * aim * aim

    def directions(self, contact_speed: float) -> tuple[float, float]:
        """The calibrated ball directions (rad, right-kick frame) at ``contact_speed``."""
        low, high = self.aims
        return self.direction(low, contact_speed), self.direction(high, contact_speed)

    def aim_for(self, direction: float, contact_speed: float) -> float:
        """The strike direction (rad, right-kick frame) that sends the ball along
        ``direction`` at ``contact_speed``; CalibrationError beyond the calibrated aims."""
        low, high = self.directions(contact_speed)
        if not low - ANGLE_ROUNDING <= direction <= high + ANGLE_ROUNDING:
            raise CalibrationError(
                f"direction {math.degrees(direction):+.1f}° is outside the calibrated "
                f"{math.degrees(low):+.1f}°..{math.degrees(high):+.1f}° at "
                f"{contact_speed:.2f} m/s"
            )
        return self._solve_aim(direction, contact_speed)

    def _solve_aim(self, direction: float, contact_speed: float) -> float:
        aim = direction
        for _ in range(30):  # Newton on a cubic that rises over the aims (checked at the fit)
            step = (self.direction(aim, contact_speed) - direction) / self._turning(aim)
            aim -= step
            if abs(step) < 1e-12:
                break
        return aim

    def contact_speed(self, distance: float, ball: tuple[float, float], aim: float = 0.0) -> float:
        """The contact speed (m/s) for a rest ``distance`` (m) from ``ball`` struck along
        ``aim``, inside the calibrated range."""
        low, high = self.min_distance(ball, aim), self.max_distance(ball, aim)
        if not low - DISTANCE_ROUNDING <= distance <= high + DISTANCE_ROUNDING:
            raise CalibrationError(
                f"distance {distance:.2f} m is outside the calibrated {low:.2f}..{high:.2f} m "
                f"from this ball in this direction"
            )
        wanted = math.sqrt(2.0 * self.deceleration * distance)
        constant, linear, quadratic = self._in_speed(ball, aim)
        fastest = self.fastest_speed(ball, aim)
        if abs(quadratic) < 1e-12:
            return min(max((wanted - constant) / linear, self.min_speed), fastest)
        # The rising root: v_roll increases up to the fastest speed (its peak at most).
        root = math.sqrt(max(linear * linear - 4.0 * quadratic * (constant - wanted), 0.0))
        return min(max((-linear + root) / (2.0 * quadratic), self.min_speed), fastest)

    def strike_for(
        self, distance: float, direction: float, ball: tuple[float, float]
    ) -> tuple[float, float]:
        """(aim, contact speed) for a ball sent ``distance`` (m) along ``direction`` (rad) from
        ``ball``, all in the right-kick frame; CalibrationError beyond the calibration. The
        speed depends on the aim and the aim on the speed, so they are solved in turn: each
        law moves the other's input little (8 rounds converge to 1e-12 on the shipped fit)."""
        speed = 0.5 * (self.min_speed + self.max_speed)
        for _ in range(8):
            aim = self._solve_aim(direction, speed)
            low, high = self.min_distance(ball, aim), self.max_distance(ball, aim)
            if not low - DISTANCE_ROUNDING <= distance <= high + DISTANCE_ROUNDING:
                break
            speed = self.contact_speed(distance, ball, aim)
        aim = self.aim_for(direction, speed)
        return aim, self.contact_speed(distance, ball, aim)

    def residuals(self) -> np.ndarray:
        """Measured minus predicted rest distance (m) of every calibration kick."""
        return np.array(
            [k.distance - self.rest_distance(k.contact_speed, k.ball, k.aim) for k in self.kicks]
        )

    def direction_residuals(self) -> np.ndarray:
        """Measured minus predicted ball direction (rad) of every calibration kick."""
        return np.array([k.direction - self.direction(k.aim, k.contact_speed) for k in self.kicks])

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
            "direction_coefficients": list(self.direction_coefficients),
            "aims": list(self.aims),
            "direction_residual_max_deg": float(
                np.degrees(np.max(np.abs(self.direction_residuals()), initial=0.0))
            ),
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
            "glancing": [asdict(kick) | {"ball": list(kick.ball)} for kick in self.glancing],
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
            kicks, glancing = (
                tuple(
                    CalibrationKick(
                        float(k["contact_speed"]),
                        float(k["distance"]),
                        tuple(map(float, k["ball"])),
                        float(k["aim"]),
                        float(k["direction"]),
                    )
                    for k in data.get(name, ())
                )
                for name in ("kicks", "glancing")
            )
            return cls(
                coefficients=tuple(float(c) for c in data["coefficients"]),
                direction_coefficients=tuple(float(g) for g in data["direction_coefficients"]),
                aims=tuple(float(a) for a in data["aims"]),
                min_speed=float(data["min_speed"]),
                max_speed=float(data["max_speed"]),
                floor=floor,
                strike=tuple(float(v) for v in data["strike"]),
                kicks=kicks,
                glancing=glancing,
            )
        except (KeyError, TypeError, ValueError) as error:
            raise CalibrationError(f"calibration is malformed: {error!r}") from error


def _rolling_design(kicks: Sequence[CalibrationKick]) -> np.ndarray:
    """The ROLLING_TERMS of every kick, one row each."""
    speed = np.array([k.contact_speed for k in kicks])
    x = np.array([k.ball[0] for k in kicks]) - REFERENCE_BALL[0]
    y = np.array([k.ball[1] for k in kicks]) - REFERENCE_BALL[1]
    aim = np.array([k.aim for k in kicks])
    return np.column_stack(
        [
            *(np.ones_like(speed), speed, speed**2, x, y),
            *(aim**2, aim**2 * speed, aim, aim * speed),
            *(x * speed, y * speed, x * speed**2, y * speed**2),
        ]
    )


def _direction_design(kicks: Sequence[CalibrationKick]) -> np.ndarray:
    """The DIRECTION_TERMS of every kick, one row each."""
    aim = np.array([k.aim for k in kicks])
    speed = np.array([k.contact_speed for k in kicks])
    return np.column_stack([np.ones_like(aim), aim, aim**3, speed])


def fit_distance_model(
    kicks: Sequence[CalibrationKick],
    floor: FloorParameters,
    primitive: KickPrimitive,
) -> DistanceModel:
    """Least-squares fits of v_roll(v, ball, α) and φ(α, v) to simulated kicks, the glancing
    ones left out (module docstring)."""
    if len(kicks) < 2 * len(ROLLING_TERMS):
        raise CalibrationError(
            f"a distance fit needs at least {2 * len(ROLLING_TERMS)} kicks, got {len(kicks)}"
        )
    if np.ptp([k.contact_speed for k in kicks]) <= 0.0:
        raise CalibrationError("the calibration kicks all have one contact speed")
    kept = list(kicks)
    while True:
        measured = np.array([k.direction for k in kept])
        law, *_ = np.linalg.lstsq(_direction_design(kept), measured, rcond=None)
        off = np.abs(measured - _direction_design(kept) @ law)
        worst = int(np.argmax(off))
        if off[worst] <= GLANCING_DIRECTION or len(kept) <= 2 * len(ROLLING_TERMS):
            break
        kept.pop(worst)
    rolling = np.sqrt(2.0 * floor.rolling_deceleration * np.array([k.distance for k in kept]))
    coefficients, *_ = np.linalg.lstsq(_rolling_design(kept), rolling, rcond=None)
    aim = np.array([k.aim for k in kept])
    speed = np.array([k.contact_speed for k in kept])
    return DistanceModel(
        coefficients=tuple(float(c) for c in coefficients),
        direction_coefficients=tuple(float(g) for g in law),
        aims=(min(float(aim.min()), 0.0), max(float(aim.max()), 0.0)),
        min_speed=float(speed.min()),
        max_speed=float(speed.max()),
        floor=floor,
        strike=strike_signature(primitive),
        kicks=tuple(kept),
        glancing=tuple(k for k in kicks if k not in kept),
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
