"""The learned kick: foot and pelvis DMPs segmented from rest to rest, and their file format.

A kick demonstration (foot point E with the kicking sole's orientation, and pelvis point P, in
S, docs/CONVENTIONS.md) is cut into

* the active part, from the first to the last sample that moves (speed above ``rest_speed``),
  padded by ``rest_padding`` of rest on either side;
* the strike, from the start to ball contact, taken as the instant of the largest forward
  foot speed: the foot DMP of the strike is then driven to the ball (paper section 2.1) with a
  contact velocity (its moving goal, ``dmp.py``), and the sole's orientation DMP (Ude 2014,
  ``quaternion_dmp.py``) to the sole's orientation at contact;
* the retraction, from contact back to rest; it starts from the strike's end state.

The pelvis pattern is one DMP over the whole active part (its z is used as is, eq. 1–2; x and y
are the pattern the ZMP plan stays close to).

Several demonstrations are time-normalised per segment (start → contact → end, linearly),
averaged sample by sample (orientations: the normalised mean of the sign-aligned quaternions,
exact enough for rotations this close), and one primitive is fitted to the mean kick, with the
mean segment durations: the primitive is the average kick of the recordings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.interpolate import CubicSpline

from dmp_kick.core.demonstration import KickDemonstration
from dmp_kick.core.dmp import DMP
from dmp_kick.core.quaternion_dmp import QuaternionDMP

Array = NDArray[np.float64]

PRIMITIVE_FORMAT_VERSION = 2
_POSITION_PARTS = ("foot_strike", "foot_retract", "pelvis")
_ORIENTATION_PARTS = ("foot_strike_orientation", "foot_retract_orientation")
_PARTS = (*_POSITION_PARTS, *_ORIENTATION_PARTS)
_PRIMITIVE_KEYS = frozenset(
    {"format_version", "kind", "frame", "demonstrations", *_POSITION_PARTS, *_ORIENTATION_PARTS}
)
#: Fewest samples a demonstration segment must have to fit a DMP to it.
MIN_SEGMENT_SAMPLES = 20


class DemonstrationError(ValueError):
    """A demonstration no primitive can be learned from; the message says why."""


@dataclass(frozen=True)
class LearningOptions:
    n_bases: int = 50
    regularization: float = 1e-8
    rest_speed: float = 0.005  # m/s: slower than this counts as rest
    rest_padding: float = 0.05  # s of rest kept before and after the motion
    resample_rate: float = 200.0  # Hz, grid of the averaged kick when several are given
    #: Share of the strike at whose end its goal moves to give the contact velocity (dmp.py):
    #: the last 30 %, about the swing through the ball, so the lift and back-swing stay as
    #: demonstrated whatever speed is asked.
    goal_velocity_window: float = 0.3

    def __post_init__(self) -> None:
        if self.n_bases < 2:
            raise ValueError(f"n_bases must be at least 2, got {self.n_bases}")
        if self.regularization < 0.0 or self.rest_speed <= 0.0 or self.rest_padding < 0.0:
            raise ValueError("regularization, rest_padding must be ≥ 0 and rest_speed > 0")
        if self.resample_rate <= 0.0:
            raise ValueError(f"resample_rate must be positive, got {self.resample_rate}")
        if not 0.0 < self.goal_velocity_window <= 1.0:
            raise ValueError(
                f"goal_velocity_window must lie in (0, 1], got {self.goal_velocity_window}"
            )


@dataclass(frozen=True)
class KickSegments:
    """Sample indices of one demonstration: start, contact, end (inclusive)."""

    start: int
    contact: int
    end: int


@dataclass(frozen=True)
class KickPrimitive:
    """Foot strike and retraction (position and sole orientation) and pelvis DMPs of one kick,
    all in the support frame S. The strike's position DMP has a moving goal whose velocity is
    the demonstrated contact velocity."""

    foot_strike: DMP
    foot_retract: DMP
    pelvis: DMP
    foot_strike_orientation: QuaternionDMP
    foot_retract_orientation: QuaternionDMP
    demonstrations: int = 1

    @property
    def contact_time(self) -> float:
        return self.foot_strike.duration

    @property
    def duration(self) -> float:
        return self.foot_strike.duration + self.foot_retract.duration

    @property
    def contact_position(self) -> Array:
        return self.foot_strike.goal

    @property
    def contact_velocity(self) -> Array:
        """The demonstrated foot velocity at contact (m/s, S)."""
        return self.foot_strike.final_velocity

    @property
    def contact_orientation(self) -> Array:
        """The demonstrated sole orientation at contact (unit quaternion w, x, y, z, S)."""
        return self.foot_strike_orientation.goal

    def to_dict(self) -> dict[str, Any]:
        return {
            "format_version": PRIMITIVE_FORMAT_VERSION,
            "kind": "dmp_kick/KickPrimitive",
            "frame": "support_sole",
            "demonstrations": self.demonstrations,
            **{key: getattr(self, key).to_dict() for key in _PARTS},
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> KickPrimitive:
        if not isinstance(data, Mapping):
            raise ValueError(f"a kick primitive must be a mapping, got {type(data).__name__}")
        version = data.get("format_version")
        if version != PRIMITIVE_FORMAT_VERSION:
            raise ValueError(
                f"kick primitive format_version {version!r} is not supported "
                f"(expected {PRIMITIVE_FORMAT_VERSION})"
            )
        # A file of another kind or frame would otherwise be read as a kick in S without a word.
        for key, expected in (("kind", "dmp_kick/KickPrimitive"), ("frame", "support_sole")):
            if data.get(key) != expected:
                raise ValueError(f"kick primitive '{key}' is {data.get(key)!r}, not {expected!r}")
        if unknown := sorted(str(k) for k in data if k not in _PRIMITIVE_KEYS):
            raise ValueError(f"kick primitive has unknown key(s): {', '.join(unknown)}")
        parts: dict[str, Any] = {}
        for key in _PARTS:
            if key not in data:
                raise ValueError(f"kick primitive lacks '{key}'")
            kind = DMP if key in _POSITION_PARTS else QuaternionDMP
            try:
                parts[key] = kind.from_dict(data[key])
            except ValueError as error:
                raise ValueError(f"kick primitive '{key}': {error}") from error
            if key in _POSITION_PARTS and parts[key].n_dims != 3:
                raise ValueError(f"kick primitive '{key}' must have 3 dimensions")
        demonstrations = data.get("demonstrations", 1)
        if type(demonstrations) is not int or demonstrations < 1:
            raise ValueError(f"'demonstrations' must be a positive integer, got {demonstrations!r}")
        return cls(demonstrations=demonstrations, **parts)


def _validate(times: Array, foot: Array, pelvis: Array) -> None:
    if times.ndim != 1 or foot.shape != (len(times), 3) or pelvis.shape != (len(times), 3):
        raise DemonstrationError(
            f"expected times (T,), foot (T,3), pelvis (T,3); got {times.shape}, "
            f"{foot.shape}, {pelvis.shape}"
        )
    if len(times) < 3 * MIN_SEGMENT_SAMPLES:
        raise DemonstrationError(
            f"demonstration has {len(times)} samples; at least {3 * MIN_SEGMENT_SAMPLES} needed"
        )
    if not (
        np.all(np.isfinite(times)) and np.all(np.isfinite(foot)) and np.all(np.isfinite(pelvis))
    ):
        raise DemonstrationError("demonstration contains NaN or infinite values")
    steps = np.diff(times)
    if np.any(steps <= 0.0):
        bad = int(np.flatnonzero(steps <= 0.0)[0])
        raise DemonstrationError(
            f"demonstration timestamps must increase strictly; sample {bad + 1} at "
            f"{times[bad + 1]:.6f} s does not follow {times[bad]:.6f} s"
        )
    median = float(np.median(steps))
    if np.max(steps) > 10.0 * median:
        gap = int(np.argmax(steps))
        raise DemonstrationError(
            f"demonstration has a gap of {steps[gap]:.3f} s after {times[gap]:.3f} s "
            f"(median step {median:.4f} s)"
        )


def segment_kick(
    times: Array, foot: Array, pelvis: Array, options: LearningOptions
) -> KickSegments:
    """Rest-to-rest span and contact instant of one demonstration (see the module docstring)."""
    _validate(times, foot, pelvis)
    foot_velocity = np.gradient(foot, times, axis=0)
    speed = np.maximum(
        np.linalg.norm(foot_velocity, axis=1),
        np.linalg.norm(np.gradient(pelvis, times, axis=0), axis=1),
    )
    moving = np.flatnonzero(speed > options.rest_speed)
    if moving.size == 0:
        raise DemonstrationError("demonstration never moves (no kick found)")
    start = int(np.searchsorted(times, times[moving[0]] - options.rest_padding))
    end = int(np.searchsorted(times, times[moving[-1]] + options.rest_padding, side="right")) - 1
    contact = start + int(np.argmax(foot_velocity[start : end + 1, 0]))
    if foot_velocity[contact, 0] <= options.rest_speed:
        raise DemonstrationError("the kicking foot never moves forward (no strike found)")
    for name, count in (("strike", contact - start + 1), ("retraction", end - contact + 1)):
        if count < MIN_SEGMENT_SAMPLES:
            raise DemonstrationError(
                f"kick {name} has only {count} samples; at least {MIN_SEGMENT_SAMPLES} needed "
                "(demonstration too short or too coarsely sampled)"
            )
    return KickSegments(start, contact, end)


def _fit(
    times: Array, positions: Array, options: LearningOptions, moving_goal: bool = False
) -> DMP:
    return DMP.fit(
        times - times[0],
        positions,
        n_bases=options.n_bases,
        regularization=options.regularization,
        moving_goal=moving_goal,
        goal_velocity_window=options.goal_velocity_window,
    )


def _fit_orientation(times: Array, quaternions: Array, options: LearningOptions) -> QuaternionDMP:
    return QuaternionDMP.fit(
        times - times[0],
        quaternions,
        n_bases=options.n_bases,
        regularization=options.regularization,
    )


def learn_primitive(
    demonstrations: Sequence[KickDemonstration | tuple[Array, ...]],
    options: LearningOptions = LearningOptions(),
) -> KickPrimitive:
    """Fit a :class:`KickPrimitive` to one or more demonstrations ((times, foot, pelvis) and,
    optionally, the foot's orientations)."""
    if not demonstrations:
        raise DemonstrationError("no demonstration given")
    demos = [_checked(demo) for demo in demonstrations]
    segments = [segment_kick(d.times, d.foot, d.pelvis, options) for d in demos]
    if len(demos) == 1:
        demo, seg = demos[0], segments[0]
    else:
        demo, seg = _average(demos, segments, options)
    times, foot, pelvis, orientation = demo
    strike = slice(seg.start, seg.contact + 1)
    retract = slice(seg.contact, seg.end + 1)
    span = slice(seg.start, seg.end + 1)
    return KickPrimitive(
        foot_strike=_fit(times[strike], foot[strike], options, moving_goal=True),
        foot_retract=_fit(times[retract], foot[retract], options),
        pelvis=_fit(times[span], pelvis[span], options),
        foot_strike_orientation=_fit_orientation(times[strike], orientation[strike], options),
        foot_retract_orientation=_fit_orientation(times[retract], orientation[retract], options),
        demonstrations=len(demos),
    )


def _checked(demo: KickDemonstration | tuple[Array, ...]) -> KickDemonstration:
    """The demonstration as float arrays, its orientation (identity if not given) the right
    shape and unit."""
    given = KickDemonstration(*demo)
    times, foot, pelvis = (np.asarray(a, dtype=float) for a in given[:3])
    if given.foot_orientation is None:
        orientation = np.tile([1.0, 0.0, 0.0, 0.0], (len(times), 1))
    else:
        orientation = np.asarray(given.foot_orientation, dtype=float)
    if orientation.shape != (len(times), 4):
        raise DemonstrationError(
            f"expected foot orientations (T,4) for {len(times)} samples, got {orientation.shape}"
        )
    if not np.all(np.isfinite(orientation)):
        raise DemonstrationError("demonstration contains NaN or infinite foot orientations")
    norms = np.linalg.norm(orientation, axis=1)
    if np.any(np.abs(norms - 1.0) > 1e-6):
        bad = int(np.argmax(np.abs(norms - 1.0)))
        raise DemonstrationError(
            f"foot orientation {bad} is not a unit quaternion (norm {norms[bad]:.6f})"
        )
    return KickDemonstration(times, foot, pelvis, orientation / norms[:, None])


def _average(
    demos: list[KickDemonstration], segments: list[KickSegments], options: LearningOptions
) -> tuple[KickDemonstration, KickSegments]:
    """Mean kick: each demonstration warped linearly per segment onto the mean timing."""
    pairs = list(zip(demos, segments, strict=True))
    strike = float(np.mean([d.times[s.contact] - d.times[s.start] for d, s in pairs]))
    retract = float(np.mean([d.times[s.end] - d.times[s.contact] for d, s in pairs]))
    n_strike = max(round(strike * options.resample_rate), MIN_SEGMENT_SAMPLES)
    n_retract = max(round(retract * options.resample_rate), MIN_SEGMENT_SAMPLES)
    times = np.concatenate(
        [
            np.linspace(0.0, strike, n_strike + 1),
            strike + np.linspace(0.0, retract, n_retract + 1)[1:],
        ]
    )
    foot_sum = np.zeros((len(times), 3))
    pelvis_sum = np.zeros((len(times), 3))
    orientation_sum = np.zeros((len(times), 4))
    reference = demos[0].foot_orientation[segments[0].contact]
    for (t, f, p, q), s in pairs:
        # Map the mean timeline back onto this demonstration's own timeline, segment by segment.
        own = np.where(
            times <= strike,
            t[s.start] + times / strike * (t[s.contact] - t[s.start]),
            t[s.contact] + (times - strike) / retract * (t[s.end] - t[s.contact]),
        )
        foot_sum += CubicSpline(t, f, axis=0)(own)
        pelvis_sum += CubicSpline(t, p, axis=0)(own)
        aligned = q * np.where(q @ reference < 0.0, -1.0, 1.0)[:, None]
        orientation_sum += CubicSpline(t, aligned, axis=0)(own)
    count = len(demos)
    orientation = orientation_sum / np.linalg.norm(orientation_sum, axis=1)[:, None]
    mean = KickDemonstration(times, foot_sum / count, pelvis_sum / count, orientation)
    return mean, KickSegments(0, n_strike, len(times) - 1)
