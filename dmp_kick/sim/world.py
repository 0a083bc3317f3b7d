"""The MuJoCo simulation core (no ROS): the NAO scene, position targets, stepping, measurements.

Measurements always describe the current state under the current targets: after ``step`` or
``set_targets`` the next read runs ``mj_forward`` first. So the sequence set targets -> read ->
step reads exactly the contact forces the step then applies (the timing pitfall of
``shared/reference/kick_sim_bags.md`` section 2.1: after ``mj_step`` MuJoCo's derived fields are
one step old).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike

from dmp_kick.core.compiled import kernel
from dmp_kick.core.rotations import cross3
from dmp_kick.core.support import convex_hull
from dmp_kick.model import load_mujoco_model
from dmp_kick.model.mjcf import (
    BALL_BODY,
    BALL_JOINT,
    FLOOR_GEOM,
    STAND_INIT_KEY,
    TORSO_HOLD,
    TORSO_HOLD_ANCHOR,
    TORSO_SITE,
    build_ball_mjcf,
)
from dmp_kick.model.nao_table import (
    ACCELEROMETER_POSITION,
    BALL_RADIUS,
    COUPLED_JOINTS,
    FSR_POSITIONS,
    FSR_RANGE,
    ROOT_LINK,
    foot_link,
    joint_names,
    sole_frame,
    sole_hull,
)
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.contact import PRESSURE_PARTS, FloorContacts, floor_contacts, pressure_sums

# The robot counts as fallen once its torso's up axis leans more than 30 deg from vertical.
FALLEN_TILT = math.radians(30.0)
COS_FALLEN_TILT = math.cos(FALLEN_TILT)
# Coupled joint targets must agree to this (rad); IK that respects the coupling gives equality.
COUPLING_TOLERANCE = 1e-6
_ACCELEROMETER = np.array(ACCELEROMETER_POSITION)
# The integrators mj_implicit serves, as plain ints (comparing pybind11 enums costs more).
_IMPLICIT = (int(mujoco.mjtIntegrator.mjINT_IMPLICIT), int(mujoco.mjtIntegrator.mjINT_IMPLICITFAST))


@dataclass(frozen=True)
class Pose:
    """A frame in the world: position (m) and rotation matrix (columns are the frame's axes)."""

    position: np.ndarray
    rotation: np.ndarray

    @property
    def tilt(self) -> float:
        """Angle between the frame's z axis and the world's vertical, rad."""
        return math.acos(float(np.clip(self.rotation[2, 2], -1.0, 1.0)))

    @property
    def quaternion(self) -> np.ndarray:
        """Orientation as a unit quaternion (w, x, y, z)."""
        quaternion = np.zeros(4)
        mujoco.mju_mat2Quat(quaternion, self.rotation.ravel())
        return quaternion


@dataclass(frozen=True)
class ImuReading:
    """What the torso's inertial board measures, in torso axes (x forward, y left, z up).

    ``linear_acceleration``: specific force at the accelerometer, m/s² (+9.81 in z when upright
    at rest, as sensor_msgs/Imu wants it); ``angular_velocity``: rad/s; ``roll``, ``pitch``: the
    torso's ZYX Euler angles, rad (0 upright; the yaw is not observable from gravity).
    """

    angular_velocity: np.ndarray
    linear_acceleration: np.ndarray
    roll: float
    pitch: float


@dataclass(frozen=True)
class PressureCenter:
    """Centre of pressure on the floor (world, z = 0) and the normal force that produces it (N)."""

    point: np.ndarray
    normal_force: float


class NaoWorld:
    """NAO standing on a floor with an SPL ball, driven by position targets per control period."""

    def __init__(
        self,
        params: SimParameters = DEFAULT_SIM_PARAMETERS,
        control_period: float = 0.01,
    ) -> None:
        self.params = params
        self.model = load_mujoco_model(params)
        self.data = mujoco.MjData(self.model)
        steps = round(control_period / params.timestep)
        if steps < 1 or not math.isclose(steps * params.timestep, control_period, rel_tol=1e-9):
            raise ValueError(
                f"control period {control_period} s is not a multiple of {params.timestep} s"
            )
        self.control_period = control_period
        self.physics_steps_per_period = steps
        model = self.model
        self._torso_body = model.body(ROOT_LINK).id
        self._ball_body = model.body(BALL_BODY).id
        self._floor_geom = model.geom(FLOOR_GEOM).id
        self._torso_site = model.site(TORSO_SITE).id
        self._hold_anchor = model.body_mocapid[model.body(TORSO_HOLD_ANCHOR).id]
        self._hold_equality = model.equality(TORSO_HOLD).id
        self._ball_qpos = model.joint(BALL_JOINT).qposadr[0]
        self._ball_dof = model.joint(BALL_JOINT).dofadr[0]
        self._foot_bodies = {side: model.body(foot_link(side)).id for side in ("left", "right")}
        self._sole_sites = {side: model.site(sole_frame(side)).id for side in ("left", "right")}
        self._robot_geoms = frozenset(
            g
            for g in range(model.ngeom)
            if model.body_rootid[model.geom_bodyid[g]] == self._torso_body
        )
        self._is_robot_geom = np.isin(np.arange(model.ngeom), sorted(self._robot_geoms))
        self._joint_qpos = {name: model.joint(name).qposadr[0] for name in joint_names()}
        self._joint_dof = {name: model.joint(name).dofadr[0] for name in joint_names()}
        self._qpos_columns = np.array([self._joint_qpos[name] for name in joint_names()])
        self._dof_columns = np.array([self._joint_dof[name] for name in joint_names()])
        self._actuator = {model.actuator(i).name: i for i in range(model.nu)}
        # Full-stiffness servo gains; a stiffness s in [0, 1] scales kp and kv (set_stiffness).
        self._kp = model.actuator_gainprm[:, 0].copy()
        self._bias = model.actuator_biasprm[:, 1:3].copy()
        self._fsr_basis = {side: _fsr_basis(FSR_POSITIONS[side]) for side in ("left", "right")}
        self._ball_alone: tuple[mujoco.MjModel, mujoco.MjData] | None = None
        # The state (_moved) the last read's mj_forward was of; None once a method moved it.
        self._forwarded: bytes | None = None
        self._stale = True
        self._contacts: FloorContacts | None = None
        self._pressure: np.ndarray | None = None  # pressure_sums of the current state
        # (gravity, its turn): the IMU's attitude is read every control period, the gravity
        # changes only when a test or the randomisation tilts the floor.
        self._attitude_turn: tuple[tuple[float, ...], np.ndarray | None] = ((), None)
        self.reset()

    # --- commands -------------------------------------------------------------------------

    def reset(self, keyframe: str = STAND_INIT_KEY) -> None:
        """Load a keyframe (state and servo targets) and release the torso hold."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key(keyframe).id)
        self.data.eq_active[self._hold_equality] = 0
        self.hold_targets_in_history()
        self._forwarded = None
        self._stale = True

    def hold_targets_in_history(self) -> None:
        """Make delayed servos (``SimParameters.actuator_delay``) look back on the current
        targets: after a reset MuJoCo's control history holds zeros, so for the length of the
        delay every servo would pull towards the zero posture (knees straight)."""
        model = self.model
        for i in np.flatnonzero(model.actuator_history[:, 0]):
            samples = int(model.actuator_history[i, 0])
            mujoco.mj_initCtrlHistory(
                model, self.data, int(i), None, np.full((samples, 1), self.data.ctrl[i])
            )

    def set_targets(self, targets: Mapping[str, float]) -> None:
        """Set servo position targets by joint name (rad; LHand/RHand: open ratio).

        LHipYawPitch and RHipYawPitch share one servo: either name sets it, and if both are given
        they must agree.
        """
        resolved: dict[str, float] = {}
        for name, value in targets.items():
            actuator = COUPLED_JOINTS.get(name, name)
            if actuator not in self._actuator:
                raise KeyError(f"unknown joint {name!r}")
            if actuator in resolved and abs(resolved[actuator] - value) > COUPLING_TOLERANCE:
                raise ValueError(
                    f"coupled joints disagree: {actuator}={resolved[actuator]} vs {name}={value}"
                )
            resolved[actuator] = float(value)
        for actuator, value in resolved.items():
            self.data.ctrl[self._actuator[actuator]] = value
        self._stale = True

    def set_stiffness(self, stiffness: Mapping[str, float]) -> None:
        """Scale servo gains by joint name: 1 is the model's servo, 0 a limp joint (as a NAO's
        stiffness 0..1 limits its motor). The coupled pair follows as in :meth:`set_targets`."""
        for name, value in stiffness.items():
            actuator = COUPLED_JOINTS.get(name, name)
            if actuator not in self._actuator:
                raise KeyError(f"unknown joint {name!r}")
            if not 0.0 <= value <= 1.0:
                raise ValueError(f"stiffness of {name} must be in [0, 1], got {value}")
            i = self._actuator[actuator]
            self.model.actuator_gainprm[i, 0] = value * self._kp[i]
            self.model.actuator_biasprm[i, 1:3] = value * self._bias[i]
        self._stale = True

    def stiffness(self) -> dict[str, float]:
        """Current stiffness (gain scale) of all 26 joints."""
        scale = self.model.actuator_gainprm[:, 0] / self._kp
        by_actuator = {name: float(scale[i]) for name, i in self._actuator.items()}
        return {n: by_actuator[COUPLED_JOINTS.get(n, n)] for n in joint_names()}

    def targets(self) -> dict[str, float]:
        """Current servo targets of all 26 joints (the coupled joint reports its leader's)."""
        ctrl = {name: float(self.data.ctrl[i]) for name, i in self._actuator.items()}
        for follower, leader in COUPLED_JOINTS.items():
            ctrl[follower] = ctrl[leader]
        return {name: ctrl[name] for name in joint_names()}

    def step(self, periods: int = 1) -> None:
        """Advance ``periods`` control periods with the targets held."""
        model, data = self.model, self.data
        steps = periods * self.physics_steps_per_period
        if self._forwarded is not None and model.opt.integrator in _IMPLICIT:
            mujoco.mj_checkPos(model, data)
            mujoco.mj_checkVel(model, data)
            if _moved(data) == self._forwarded:
                # What mj_step does, without the position and velocity stages of its
                # mj_forward: the last read computed them for this very state (only the
                # acceleration stage reads the targets), so the step is the same to the bit.
                # The model is taken to hold still between a read and a step: the world's own
                # edits of it either touch the acceleration stage alone (set_stiffness) or end
                # in a reset (the randomisation).
                mujoco.mj_forwardSkip(model, data, mujoco.mjtStage.mjSTAGE_VEL, 0)
                mujoco.mj_checkAcc(model, data)
                mujoco.mj_implicit(model, data)
                steps -= 1
        for _ in range(steps):
            mujoco.mj_step(model, data)
        self._forwarded = None
        self._stale = True

    def hold_torso(self, hold: bool = True) -> None:
        """Weld the torso to the world where it is now (for tests in the air), or release it."""
        self._sync()
        if hold:
            self.data.mocap_pos[self._hold_anchor] = self.data.site_xpos[self._torso_site]
            mujoco.mju_mat2Quat(
                self.data.mocap_quat[self._hold_anchor], self.data.site_xmat[self._torso_site]
            )
        self.data.eq_active[self._hold_equality] = int(hold)
        self._forwarded = None
        self._stale = True

    def place_ball(self, position: ArrayLike, velocity: ArrayLike = (0.0, 0.0, 0.0)) -> None:
        """Put the ball at ``position`` (x, y, or x, y, z; z defaults to resting on the floor)."""
        xyz = np.asarray(position, dtype=float)
        if xyz.shape == (2,):
            xyz = np.append(xyz, BALL_RADIUS)
        self.data.qpos[self._ball_qpos : self._ball_qpos + 3] = xyz
        self.data.qpos[self._ball_qpos + 3 : self._ball_qpos + 7] = (1.0, 0.0, 0.0, 0.0)
        self.data.qvel[self._ball_dof : self._ball_dof + 3] = np.asarray(velocity, dtype=float)
        self.data.qvel[self._ball_dof + 3 : self._ball_dof + 6] = 0.0
        self._forwarded = None
        self._stale = True

    # --- measurements ---------------------------------------------------------------------

    def _sync(self) -> None:
        if self._stale:
            data = self.data
            mujoco.mj_forward(self.model, data)
            self._forwarded = _moved(data)
            self._stale = False
            self._contacts = None
            self._pressure = None

    def _floor_contacts(self) -> FloorContacts:
        """The floor contacts of the current state, read once per state: a published period
        asks for them three times (the CoP and both feet's FSRs)."""
        self._sync()
        if self._contacts is None:
            self._contacts = floor_contacts(self.model, self.data, self._floor_geom)
        return self._contacts

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def robot_mass(self) -> float:
        """Mass of the robot alone (the ball excluded), kg."""
        return float(self.model.body_subtreemass[self._torso_body])

    def com(self) -> np.ndarray:
        """Whole-robot centre of mass in the world (the ball excluded)."""
        self._sync()
        return self.data.subtree_com[self._torso_body].copy()

    def com_velocity(self) -> np.ndarray:
        self._sync()
        mujoco.mj_subtreeVel(self.model, self.data)
        return self.data.subtree_linvel[self._torso_body].copy()

    def center_of_pressure(self, foot: str | None = None) -> PressureCenter | None:
        """CoP of the floor contacts of one foot ('left'/'right') or of the whole robot (None).

        None when that part of the robot carries no load.
        """
        self._sync()
        if self._pressure is None:
            self._pressure = pressure_sums(
                self._floor_contacts(),
                self._is_robot_geom,
                self.model.geom_bodyid,
                (self._foot_bodies["left"], self._foot_bodies["right"]),
            )
        normal, moment_x, moment_y, count = self._pressure[PRESSURE_PARTS.index(foot)]
        if count == 0 or normal <= 0.0:
            return None
        return PressureCenter(np.array([moment_x / normal, moment_y / normal, 0.0]), normal)

    def servo_loads(self) -> dict[str, float]:
        """Each servo's |torque| over its limit (the actuator's force range: 1 is saturated,
        the servo gives no more), at the last physics step."""
        load = np.abs(self.data.actuator_force) / self.model.actuator_forcerange[:, 1]
        return {name: float(load[i]) for name, i in self._actuator.items()}

    def foot_in_contact(self, foot: str) -> bool:
        return self.center_of_pressure(foot) is not None

    def support_polygon(self) -> np.ndarray:
        """Convex hull (world x, y, counter-clockwise) of the sole outlines of loaded feet."""
        corners = []
        for side in ("left", "right"):
            if not self.foot_in_contact(side):
                continue
            sole = self.sole_pose(side)
            outline = np.array(sole_hull(side))
            local = np.column_stack([outline, np.zeros(len(outline))])
            corners.append((sole.position + local @ sole.rotation.T)[:, :2])
        return convex_hull(np.vstack(corners)) if corners else np.zeros((0, 2))

    def _site_pose(self, site: int) -> Pose:
        self._sync()
        return Pose(
            self.data.site_xpos[site].copy(), self.data.site_xmat[site].reshape(3, 3).copy()
        )

    def torso_pose(self) -> Pose:
        return self._site_pose(self._torso_site)

    def attitude(self, rotation: np.ndarray) -> np.ndarray:
        """A world rotation turned into the frame whose z axis points against gravity: what an
        IMU's tilt refers to. The identity turn while gravity is -z (MuJoCo's default); a floor
        tilt is simulated by tilting gravity (:mod:`dmp_kick.sim.randomize`)."""
        gravity = tuple(self.model.opt.gravity)
        if self._attitude_turn[0] != gravity:
            self._attitude_turn = (gravity, _gravity_turn(self.model.opt.gravity))
        turn = self._attitude_turn[1]
        return rotation if turn is None else turn.T @ rotation

    def sole_pose(self, side: str) -> Pose:
        return self._site_pose(self._sole_sites[side])

    def imu(self) -> ImuReading:
        """The torso's accelerometer and gyrometer (see :class:`ImuReading`)."""
        self._sync()
        model, data = self.model, self.data
        # Accelerations of the bodies (cacc) are not part of mj_forward without an acceleration
        # sensor; MuJoCo's cacc of the world is -gravity, so the result is the specific force.
        mujoco.mj_rnePostConstraint(model, data)
        rotation = data.site_xmat[self._torso_site].reshape(3, 3)
        velocity = np.empty(6)
        acceleration = np.empty(6)
        mujoco.mj_objectVelocity(
            model, data, mujoco.mjtObj.mjOBJ_SITE, self._torso_site, velocity, 1
        )
        mujoco.mj_objectAcceleration(
            model, data, mujoco.mjtObj.mjOBJ_SITE, self._torso_site, acceleration, 1
        )
        rotation = self.attitude(rotation)
        roll = math.atan2(rotation[2, 1], rotation[2, 2])
        pitch = math.asin(min(max(-float(rotation[2, 0]), -1.0), 1.0))
        return ImuReading(
            velocity[:3].copy(),
            _specific_force(velocity, acceleration, _ACCELEROMETER),
            roll,
            pitch,
        )

    def fsr(self, side: str) -> np.ndarray:
        """Forces (4,) on the FSRs of one foot, N, LoLA order (FSR_POSITIONS), each within the
        sensor's 0..25 N range.

        The foot's floor contacts give its normal force and CoP in the sole frame; the four forces
        are the least-squares split with that sum and that CoP (exact while the CoP lies inside
        the sensors' quadrilateral). Beyond it, as on a robot, a sensor cannot pull: negative
        shares are cut to 0 and the rest rescaled to the foot's force.
        """
        pressure = self.center_of_pressure(side)
        if pressure is None:
            return np.zeros(4)
        site = self._sole_sites[side]
        return _fsr_forces(
            pressure.point,
            pressure.normal_force,
            self.data.site_xpos[site],
            self.data.site_xmat[site],
            self._fsr_basis[side],
            FSR_RANGE,
        )

    def fallen(self) -> bool:
        # Pose.tilt > FALLEN_TILT without building the pose: checked every control period.
        self._sync()
        return bool(self.data.site_xmat[self._torso_site, 8] < COS_FALLEN_TILT)

    def ball_position(self) -> np.ndarray:
        return self.data.qpos[self._ball_qpos : self._ball_qpos + 3].copy()

    def ball_velocity(self) -> np.ndarray:
        """Linear velocity of the ball centre, world frame."""
        return self.data.qvel[self._ball_dof : self._ball_dof + 3].copy()

    def roll_ball_alone(self, max_time: float, stopped_speed: float) -> np.ndarray:
        """Where the ball comes to rest (world x, y) if nothing touches it again: its present
        state rolled on in a scene of the floor and the ball alone (``build_ball_mjcf``: the
        same options, contact and timestep), until its speed is below ``stopped_speed`` (m/s) or
        ``max_time`` (s) has passed. The robot's state is left as it is. Microseconds a step,
        where the whole scene costs about a millisecond."""
        if self._ball_alone is None:
            model = mujoco.MjModel.from_xml_string(build_ball_mjcf(self.params))
            self._ball_alone = (model, mujoco.MjData(model))
        model, data = self._ball_alone
        mujoco.mj_resetData(model, data)
        data.qpos[:7] = self.data.qpos[self._ball_qpos : self._ball_qpos + 7]
        data.qvel[:6] = self.data.qvel[self._ball_dof : self._ball_dof + 6]
        for _ in range(round(max_time / self.control_period)):
            mujoco.mj_step(model, data, nstep=self.physics_steps_per_period)
            if np.linalg.norm(data.qvel[:2]) < stopped_speed:
                break
        return data.qpos[:2].copy()

    def ball_contacts(self) -> frozenset[str]:
        """Names of the robot geoms touching the ball now."""
        self._sync()
        touching = set()
        for contact in self.data.contact[: self.data.ncon]:
            bodies = {self.model.geom_bodyid[g] for g in contact.geom}
            if self._ball_body in bodies:
                for geom in contact.geom:
                    if geom in self._robot_geoms:
                        touching.add(self.model.geom(geom).name)
        return frozenset(touching)

    def joint_positions(self, names: Sequence[str] | None = None) -> dict[str, float]:
        """Joint positions by name (all 26 by default)."""
        return {n: float(self.data.qpos[self._joint_qpos[n]]) for n in names or joint_names()}

    def joint_velocities(self, names: Sequence[str] | None = None) -> dict[str, float]:
        return {n: float(self.data.qvel[self._joint_dof[n]]) for n in names or joint_names()}

    def joint_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities of all 26 joints, in ``joint_names()`` order."""
        return self.data.qpos[self._qpos_columns], self.data.qvel[self._dof_columns]


def _gravity_turn(gravity: np.ndarray) -> np.ndarray | None:
    """The smallest turn that takes the world's z onto "up" (against ``gravity``), by
    Rodrigues' formula; None while gravity is -z."""
    up = -gravity / np.linalg.norm(gravity)
    axis = np.cross((0.0, 0.0, 1.0), up)
    sine = float(np.linalg.norm(axis))
    if sine < 1e-15:
        return None
    k = axis / sine
    skew = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + sine * skew + (1.0 - up[2]) * skew @ skew


def _moved(data: mujoco.MjData) -> bytes:
    """What the position and velocity stages of ``mj_forward`` read from ``data``: the state,
    the active equalities and the mocap bodies' poses, as bytes (comparing five small arrays
    with numpy cost 14 µs, most of what skipping those stages saves)."""
    return b"".join(
        values.tobytes()
        for values in (data.qpos, data.qvel, data.eq_active, data.mocap_pos, data.mocap_quat)
    )


@kernel
def _specific_force(
    velocity: np.ndarray, acceleration: np.ndarray, lever: np.ndarray
) -> np.ndarray:
    """The specific force at the accelerometer, ``lever`` off the torso frame's origin, from
    that origin's spatial velocity and acceleration (angular, then linear; torso axes): the
    origin's plus the rigid body's a x r + w x (w x r) (the gyrometer needs no lever: a rigid
    body turns at one rate everywhere). Each term as ``np.cross`` and numpy's sums give it, to
    the bit; compiled, as the IMU is read every control period."""
    omega, alpha = velocity[:3], acceleration[:3]
    turn = cross3(alpha, lever)
    spin = cross3(omega, cross3(omega, lever))
    specific = np.empty(3)
    for i in range(3):
        specific[i] = acceleration[3 + i] + turn[i] + spin[i]
    return specific


@kernel
def _fsr_forces(
    point: np.ndarray,
    normal_force: float,
    sole_position: np.ndarray,
    sole_rotation: np.ndarray,
    basis: np.ndarray,
    limit: float,
) -> np.ndarray:
    """:meth:`NaoWorld.fsr` of a loaded foot: the CoP ``point`` (world) in the frame of the sole
    (``sole_rotation`` row-major), the basis's shares of it, cut at 0 and rescaled to
    ``normal_force``, each within ``limit``. Compiled: numpy's dozen small array operations
    cost five times as much; the sums run in a fixed order where numpy's BLAS products took
    their own, a difference of a few 1e-15 N."""
    local_x = 0.0
    local_y = 0.0
    for k in range(3):
        offset = point[k] - sole_position[k]
        local_x += sole_rotation[3 * k] * offset
        local_y += sole_rotation[3 * k + 1] * offset
    shares = np.empty(4)
    total = 0.0
    for i in range(4):
        shares[i] = max(basis[i, 0] + basis[i, 1] * local_x + basis[i, 2] * local_y, 0.0)
        total += shares[i]
    forces = np.empty(4)
    for i in range(4):
        forces[i] = min(normal_force * shares[i] / total, limit)
    return forces


def _fsr_basis(positions: Sequence[tuple[float, float]]) -> np.ndarray:
    """(4, 3): the minimum-norm shares w of four sensors with sum(w) = 1, sum(w p) = c are
    basis @ (1, c_x, c_y)."""
    constraints = np.vstack([np.ones(len(positions)), np.array(positions).T])
    return np.linalg.pinv(constraints)
