"""Randomised robots: every real NAO differs from the table, so each kick may meet another one.

A :class:`RobotSample` is one robot, floor and ball drawn from :class:`Ranges` (issue 14): link
masses ±10 %, link COM offsets ±5 mm, servo gains ±20 %, a servo delay of 0-30 ms, joint
friction ×0.5-2, floor friction 0.6-1.2, a floor tilt of up to 1°, the ball's mass and diameter
within the SPL ball's tolerance, and Gaussian noise (σ 5 mm) on the ball position the planner is
told. Only the simulated robot changes; the planner keeps its nominal model.

Samples come from a seed: :func:`sample_robot` draws sample ``index`` of stream ``stream`` from
``numpy.random.SeedSequence(seed, spawn_key=(stream, index))``, so one sample never depends on
how many others were drawn, in which order, or on which machine (a resumed or distributed run
draws the same robots). A sample is also written out whole (:meth:`RobotSample.to_dict`), so a
recorded failure can be rerun from the file alone.

:class:`RandomizedWorld` applies a sample by editing its compiled ``MjModel`` in place (no
MJCF is regenerated; a sample costs ~0.1 ms): it restores the nominal values of every field a
sample may touch, writes the sample's, and lets ``mj_setConst`` recompute the derived constants
(subtree masses, inverse weights). What each parameter edits:

* masses: ``body_mass`` and ``body_inertia`` of every robot link by the link's factor (the
  link's shape kept); COM offsets: ``body_ipos`` (the inertia about the COM kept);
* servo gains: per actuator, kp (``actuator_gainprm[0]``, ``-actuator_biasprm[1]``) and kv
  (``-actuator_biasprm[2]``) by their own factors;
* servo delay: ``actuator_delay`` of all actuators (the model is compiled with a 30 ms control
  history, which for a zero delay gives bit for bit the undelayed servo);
* joint friction: ``dof_frictionloss`` and ``dof_damping`` of the 26 joints, one factor (the
  gear-train losses of ``model/servo.py``), drawn log-uniformly so ×0.5 and ×2 are as likely;
* floor friction: the sliding friction of every geom built with ``SimParameters.floor_friction``
  (floor, sole contact points, leg capsules, ball), as a scene built with that value has it;
* floor tilt: gravity turned by the tilt (the floor stays z = 0, so contacts, the CoP and the
  success rule keep their frame; what the robot senses is turned with gravity,
  ``NaoWorld.attitude``); the slope's angle is uniform in 0-1°, its direction uniform;
* ball: ``body_mass``, ``body_inertia`` (a solid sphere), ``geom_size``, ``geom_rbound`` and
  ``geom_aabb`` of the ball, which is placed at its own radius.

SPL ball tolerance: the rule book (RoboCup-SPL/Rules ``setup_environment.tex``, via
``shared/reference/kick_power_direction.md`` §4.1) names a 100 mm, 44 g foam ball and states no
tolerance; the sources of ``shared/nao/nao_parameters.md`` §6 give 44 g (HULKs, Webots) and 45 g
(B-Human's simulator). So the mass is drawn from 43-45 g (±1 g: the spread between the sources,
around the rule's 44 g) and the diameter from 99-101 mm (±1 mm, ±1 %: a foam ball's
manufacturing spread, our choice, as no source gives one).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, replace
from typing import Any

import mujoco
import numpy as np

from dmp_kick.model.mjcf import BALL_BODY
from dmp_kick.model.nao_table import BALL_MASS, BALL_RADIUS, LINKS, joint_names
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, GRAVITY, SimParameters
from dmp_kick.sim.world import NaoWorld

#: The longest servo delay a sample may ask for (s); the model's control history covers it.
MAX_DELAY = 0.030
#: Inertia of a solid sphere over m r².
_SPHERE = 0.4


@dataclass(frozen=True)
class Ranges:
    """The randomisation ranges (issue 14); units: share, m, s, rad, kg."""

    mass: float = 0.10  # link mass × U(1 - mass, 1 + mass)
    com_offset: float = 0.005  # link COM + U(-com_offset, com_offset) per axis
    gain: float = 0.20  # kp and kv × U(1 - gain, 1 + gain), per actuator
    delay: tuple[float, float] = (0.0, MAX_DELAY)
    joint_friction: tuple[float, float] = (0.5, 2.0)  # × log-uniform
    floor_friction: tuple[float, float] = (0.6, 1.2)
    floor_tilt: float = math.radians(1.0)  # slope angle U(0, floor_tilt)
    ball_mass: tuple[float, float] = (0.043, 0.045)
    ball_diameter: tuple[float, float] = (0.099, 0.101)
    ball_noise: float = 0.005  # σ of the planner's ball position error, per axis

    def __post_init__(self) -> None:
        if not 0.0 <= self.delay[0] <= self.delay[1] <= MAX_DELAY:
            raise ValueError(f"delay range must lie within 0..{MAX_DELAY} s, got {self.delay}")


RANGES = Ranges()


@dataclass(frozen=True)
class RobotSample:
    """One simulated robot, floor and ball, and the planner's ball error (see the module
    docstring). The defaults are the nominal robot: :data:`NOMINAL`."""

    mass_scale: Mapping[str, float] = field(default_factory=dict)  # link -> factor (1 if absent)
    com_offset: Mapping[str, tuple[float, float, float]] = field(default_factory=dict)  # m
    kp_scale: Mapping[str, float] = field(default_factory=dict)  # actuator -> factor
    kv_scale: Mapping[str, float] = field(default_factory=dict)
    delay: float = 0.0  # s
    joint_friction: float = 1.0  # factor
    floor_friction: float = DEFAULT_SIM_PARAMETERS.floor_friction
    floor_tilt: tuple[float, float] = (0.0, 0.0)  # rad: the floor turned about world x, y
    ball_mass: float = BALL_MASS  # kg
    ball_radius: float = BALL_RADIUS  # m
    ball_noise: tuple[float, float] = (0.0, 0.0)  # m, added to the ball the planner is told

    def __post_init__(self) -> None:
        if not 0.0 <= self.delay <= MAX_DELAY:
            raise ValueError(f"servo delay {self.delay} s is outside 0..{MAX_DELAY} s")
        for name, value in (
            ("joint_friction", self.joint_friction),
            ("floor_friction", self.floor_friction),
            ("ball_mass", self.ball_mass),
            ("ball_radius", self.ball_radius),
            *(("mass_scale", v) for v in self.mass_scale.values()),
            *(("kp_scale", v) for v in self.kp_scale.values()),
            *(("kv_scale", v) for v in self.kv_scale.values()),
        ):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be finite and positive, got {value}")

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["com_offset"] = {k: list(v) for k, v in self.com_offset.items()}
        data["floor_tilt"] = list(self.floor_tilt)
        data["ball_noise"] = list(self.ball_noise)
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> RobotSample:
        unknown = set(data) - {f for f in cls.__dataclass_fields__}
        if unknown:
            raise ValueError(f"unknown robot sample fields {sorted(unknown)}")
        values = dict(data)
        if "com_offset" in values:
            values["com_offset"] = {k: tuple(v) for k, v in values["com_offset"].items()}
        for key in ("floor_tilt", "ball_noise"):
            if key in values:
                values[key] = tuple(values[key])
        return cls(**values)

    def with_only(self, *names: str) -> RobotSample:
        """This sample with every parameter but ``names`` nominal (to isolate a factor)."""
        nominal = NOMINAL.to_dict()
        mine = self.to_dict()
        return RobotSample.from_dict({k: mine[k] if k in names else nominal[k] for k in mine})

    @property
    def tilt(self) -> float:
        """Slope of the floor, rad."""
        return math.hypot(*self.floor_tilt)


NOMINAL = RobotSample()

#: The robot's link names (bodies with mass) and its actuated joints, in table order.
LINK_NAMES: tuple[str, ...] = tuple(link.name for link in LINKS if link.mass > 0.0)


def actuator_names(model: mujoco.MjModel) -> tuple[str, ...]:
    return tuple(model.actuator(i).name for i in range(model.nu))


def sample_rng(seed: int, stream: int, index: int) -> np.random.Generator:
    """The generator of sample ``index`` of ``stream`` (independent of every other sample)."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(stream, index)))


def draw_robot(
    rng: np.random.Generator, actuators: tuple[str, ...], ranges: Ranges = RANGES
) -> RobotSample:
    """A robot with every parameter drawn from ``ranges`` (in a fixed order, so a generator
    gives the same robot on every machine)."""
    masses = 1.0 + rng.uniform(-ranges.mass, ranges.mass, len(LINK_NAMES))
    offsets = rng.uniform(-ranges.com_offset, ranges.com_offset, (len(LINK_NAMES), 3))
    kp = 1.0 + rng.uniform(-ranges.gain, ranges.gain, len(actuators))
    kv = 1.0 + rng.uniform(-ranges.gain, ranges.gain, len(actuators))
    delay = rng.uniform(*ranges.delay)
    low, high = ranges.joint_friction
    friction = math.exp(rng.uniform(math.log(low), math.log(high)))
    floor = rng.uniform(*ranges.floor_friction)
    slope, heading = rng.uniform(0.0, ranges.floor_tilt), rng.uniform(-math.pi, math.pi)
    ball_mass = rng.uniform(*ranges.ball_mass)
    ball_radius = 0.5 * rng.uniform(*ranges.ball_diameter)
    noise = rng.normal(0.0, ranges.ball_noise, 2)
    return RobotSample(
        mass_scale={n: float(v) for n, v in zip(LINK_NAMES, masses, strict=True)},
        com_offset={n: tuple(map(float, v)) for n, v in zip(LINK_NAMES, offsets, strict=True)},
        kp_scale={n: float(v) for n, v in zip(actuators, kp, strict=True)},
        kv_scale={n: float(v) for n, v in zip(actuators, kv, strict=True)},
        delay=float(delay),
        joint_friction=float(friction),
        floor_friction=float(floor),
        floor_tilt=(float(slope * math.cos(heading)), float(slope * math.sin(heading))),
        ball_mass=float(ball_mass),
        ball_radius=float(ball_radius),
        ball_noise=(float(noise[0]), float(noise[1])),
    )


def tilted_gravity(tilt: tuple[float, float]) -> np.ndarray:
    """Gravity (3,) on a floor turned by ``tilt[0]`` about x, then ``tilt[1]`` about y: in the
    floor's frame gravity turns the other way."""
    about_x, about_y = tilt
    cx, sx, cy, sy = math.cos(about_x), math.sin(about_x), math.cos(about_y), math.sin(about_y)
    floor = np.array([[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]]) @ np.array(
        [[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]]
    )
    return floor.T @ np.array([0.0, 0.0, -GRAVITY])


#: The MjModel fields a sample writes, and the ones mj_setConst derives from them.
EDITED_FIELDS = (
    "body_mass",
    "body_inertia",
    "body_ipos",
    "actuator_gainprm",
    "actuator_biasprm",
    "actuator_delay",
    "dof_frictionloss",
    "dof_damping",
    "geom_friction",
    "geom_size",
    "geom_rbound",
    "geom_aabb",
)
DERIVED_FIELDS = (
    "body_subtreemass",
    "body_invweight0",
    "dof_invweight0",
    "tendon_invweight0",
    "actuator_acc0",
    "stat",
)


class RandomizedWorld(NaoWorld):
    """A :class:`NaoWorld` whose robot, floor and ball :meth:`apply` sets to a sample."""

    def __init__(
        self, params: SimParameters = DEFAULT_SIM_PARAMETERS, control_period: float = 0.01
    ) -> None:
        if params.actuator_delay != 0.0:
            raise ValueError("the servo delay of a randomised world is the sample's")
        # The control history covers the longest delay; a delay of 0 reads its latest sample.
        super().__init__(replace(params, actuator_delay=MAX_DELAY), control_period)
        model = self.model
        model.actuator_delay[:] = 0.0
        self.nominal_params = params
        self._nominal = {name: getattr(model, name).copy() for name in EDITED_FIELDS}
        self._actuators = actuator_names(model)
        self._links = np.array([model.body(n).id for n in LINK_NAMES])
        self._dofs = np.array([model.joint(n).dofadr[0] for n in joint_names()])
        ball = model.body(BALL_BODY).id
        self._ball_geom = model.geom(BALL_BODY).id
        self._ball = ball
        # Every geom built with the floor friction (floor, soles, legs, ball) takes the sample's.
        collides = (model.geom_contype | model.geom_conaffinity) != 0
        self._floor_geoms = np.flatnonzero(
            collides & (model.geom_friction[:, 0] == params.floor_friction)
        )
        self.sample = NOMINAL

    @property
    def actuators(self) -> tuple[str, ...]:
        return self._actuators

    def apply(self, sample: RobotSample) -> None:
        """Make the simulated robot, floor and ball ``sample``'s, and reset to the stand."""
        unknown = (set(sample.mass_scale) | set(sample.com_offset)) - set(LINK_NAMES)
        unknown |= (set(sample.kp_scale) | set(sample.kv_scale)) - set(self._actuators)
        if unknown:
            raise ValueError(f"sample names unknown links or actuators {sorted(unknown)}")
        model = self.model
        for name, nominal in self._nominal.items():
            getattr(model, name)[:] = nominal
        masses = np.array([sample.mass_scale.get(n, 1.0) for n in LINK_NAMES])
        model.body_mass[self._links] *= masses
        model.body_inertia[self._links] *= masses[:, None]
        model.body_ipos[self._links] += np.array(
            [sample.com_offset.get(n, (0.0, 0.0, 0.0)) for n in LINK_NAMES]
        )
        kp = np.array([sample.kp_scale.get(n, 1.0) for n in self._actuators])
        kv = np.array([sample.kv_scale.get(n, 1.0) for n in self._actuators])
        model.actuator_gainprm[:, 0] *= kp
        model.actuator_biasprm[:, 1] *= kp
        model.actuator_biasprm[:, 2] *= kv
        model.actuator_delay[:] = sample.delay
        model.dof_frictionloss[self._dofs] *= sample.joint_friction
        model.dof_damping[self._dofs] *= sample.joint_friction
        model.geom_friction[self._floor_geoms, 0] = sample.floor_friction
        model.opt.gravity[:] = tilted_gravity(sample.floor_tilt)
        radius = sample.ball_radius
        model.body_mass[self._ball] = sample.ball_mass
        model.body_inertia[self._ball] = _SPHERE * sample.ball_mass * radius**2
        model.geom_size[self._ball_geom, 0] = radius
        model.geom_rbound[self._ball_geom] = radius
        model.geom_aabb[self._ball_geom, 3:] = radius
        # NaoWorld scales these full-stiffness gains by a joint's stiffness.
        self._kp = model.actuator_gainprm[:, 0].copy()
        self._bias = model.actuator_biasprm[:, 1:3].copy()
        mujoco.mj_setConst(model, self.data)
        self.sample = sample
        self.reset()

    def ball_resting(self, xy: np.ndarray) -> np.ndarray:
        """The ball centre (3,) of this world's ball resting at ``xy`` on the floor."""
        return np.array([float(xy[0]), float(xy[1]), self.sample.ball_radius])
