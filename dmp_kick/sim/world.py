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
)
from dmp_kick.model.nao_table import (
    BALL_RADIUS,
    COUPLED_JOINTS,
    ROOT_LINK,
    foot_link,
    joint_names,
    sole_frame,
    sole_hull,
)
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.contact import center_of_pressure, floor_contacts

# The robot counts as fallen once its torso's up axis leans more than 30 deg from vertical.
FALLEN_TILT = math.radians(30.0)
COS_FALLEN_TILT = math.cos(FALLEN_TILT)
# Coupled joint targets must agree to this (rad); IK that respects the coupling gives equality.
COUPLING_TOLERANCE = 1e-6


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
        self._stale = True
        self.reset()

    # --- commands -------------------------------------------------------------------------

    def reset(self, keyframe: str = STAND_INIT_KEY) -> None:
        """Load a keyframe (state and servo targets) and release the torso hold."""
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key(keyframe).id)
        self.data.eq_active[self._hold_equality] = 0
        self._stale = True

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

    def targets(self) -> dict[str, float]:
        """Current servo targets of all 26 joints (the coupled joint reports its leader's)."""
        ctrl = {name: float(self.data.ctrl[i]) for name, i in self._actuator.items()}
        for follower, leader in COUPLED_JOINTS.items():
            ctrl[follower] = ctrl[leader]
        return {name: ctrl[name] for name in joint_names()}

    def step(self, periods: int = 1) -> None:
        """Advance ``periods`` control periods with the targets held."""
        for _ in range(periods * self.physics_steps_per_period):
            mujoco.mj_step(self.model, self.data)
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
        self._stale = True

    # --- measurements ---------------------------------------------------------------------

    def _sync(self) -> None:
        if self._stale:
            mujoco.mj_forward(self.model, self.data)
            self._stale = False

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
        contacts = floor_contacts(self.model, self.data, self._floor_geom)
        if foot is None:
            selected = self._is_robot_geom[contacts.geoms]
        else:
            selected = self.model.geom_bodyid[contacts.geoms] == self._foot_bodies[foot]
        result = center_of_pressure(contacts.where(selected))
        return None if result is None else PressureCenter(*result)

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

    def sole_pose(self, side: str) -> Pose:
        return self._site_pose(self._sole_sites[side])

    def fallen(self) -> bool:
        # Pose.tilt > FALLEN_TILT without building the pose: checked every control period.
        self._sync()
        return bool(self.data.site_xmat[self._torso_site, 8] < COS_FALLEN_TILT)

    def ball_position(self) -> np.ndarray:
        return self.data.qpos[self._ball_qpos : self._ball_qpos + 3].copy()

    def ball_velocity(self) -> np.ndarray:
        """Linear velocity of the ball centre, world frame."""
        return self.data.qvel[self._ball_dof : self._ball_dof + 3].copy()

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
