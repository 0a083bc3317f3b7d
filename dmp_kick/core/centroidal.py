"""The multibody ZMP of a planned kick, from pinocchio's centroidal momentum.

The cart-table model of the paper (eq. 3–5) gives the ZMP from the COM's horizontal
acceleration alone. A kicking leg also turns: the thigh and shank swing about the hip, and the
rate of change of that angular momentum moves the ZMP too. For the gentle 2.3 s kick it did not
matter; the power kick's swing moves the multibody ZMP of its plan by up to ±50 mm from the eq. 5
ZMP for about 0.1 s each (forward as the swing accelerates the leg, back as it brakes it), where
the support ankle can hold the centre of pressure within about ±57 mm of itself.

For every sample the whole robot (a floating base with the twelve leg joints; arms and head are
held, fused into the torso as in :class:`~dmp_kick.core.ik.KickIK`) is placed with its torso
erect above the pelvis point P, turned by the IK's torso yaw, and given the joint angles of the
plan; velocities are the central differences of the configurations. pinocchio's ``ccrba`` then
gives the centre of mass c and the angular momentum L about it, and with ċ, c̈, L̇ by central
differences the ZMP on the floor (z = 0 in S) is

    p_x = c_x − (c_z c̈_x + L̇_y / m) / (g + c̈_z),    p_y = c_y − (c_z c̈_y − L̇_x / m) / (g + c̈_z).

The planner uses it to correct the eq. 6 bounds: the difference between this ZMP and the eq. 5
ZMP of the same plan is a known disturbance of the cart-table model, so the next pelvis plan
keeps eq. 5's ZMP inside the bounds shifted by it (``KickPlanner``).
"""

from __future__ import annotations

import itertools

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import HIP_OFFSET_Z, STAND_INIT, joint_names, leg_joints
from dmp_kick.model.servo import GRAVITY

Array = NDArray[np.float64]


class CentroidalModel:
    """The floating-base leg model of the whole robot, built once; ``zmp`` per plan."""

    def __init__(self) -> None:
        full = load_pinocchio_model(floating_base=True)
        names = joint_names()
        legs = {name for side in ("left", "right") for name in leg_joints(side)}
        posture = pin.neutral(full)
        for name in names:
            posture[full.joints[full.getJointId(name)].idx_q] = STAND_INIT.get(name, 0.0)
        held = [full.getJointId(name) for name in names if name not in legs]
        self._model = pin.buildReducedModel(full, held, posture)
        self._data = self._model.createData()
        self._mass = float(sum(inertia.mass for inertia in self._model.inertias))
        model = self._model
        self._leg_columns = np.array([i for i, name in enumerate(names) if name in legs])
        self._q_columns = np.array(
            [model.joints[model.getJointId(names[i])].idx_q for i in self._leg_columns]
        )

    @property
    def mass(self) -> float:
        return self._mass

    def configurations(self, pelvis: Array, torso_yaw: Array, joint_positions: Array) -> Array:
        """Floating-base configurations (T, nq) in S: erect torso above P, turned by the yaw."""
        count = len(pelvis)
        q = np.tile(pin.neutral(self._model), (count, 1))
        q[:, :3] = pelvis + np.array([0.0, 0.0, HIP_OFFSET_Z])
        q[:, 5] = np.sin(0.5 * torso_yaw)  # quaternion x y z w of a turn about z
        q[:, 6] = np.cos(0.5 * torso_yaw)
        q[:, self._q_columns] = joint_positions[:, self._leg_columns]
        return q

    def zmp(
        self, dt: float, pelvis: Array, torso_yaw: Array, joint_positions: Array
    ) -> tuple[Array, Array]:
        """Multibody ZMP (T,2) and COM (T,3) in S of a sampled plan (module docstring)."""
        q = self.configurations(pelvis, torso_yaw, joint_positions)
        count = len(q)
        model, data = self._model, self._data
        rows = list(q)  # rows once, not a slice per call: the loops are ~150 pinocchio calls
        forward = np.array([pin.difference(model, a, b) for a, b in itertools.pairwise(rows)])
        # Central differences inside, one-sided at the ends (the plan starts and ends at rest).
        velocity = np.empty((count, model.nv))
        velocity[0], velocity[-1] = forward[0] / dt, forward[-1] / dt
        velocity[1:-1] = 0.5 * (forward[:-1] + forward[1:]) / dt
        com = np.empty((count, 3))
        momentum = np.empty((count, 3))
        # data.com[0] and data.hg are views of data's own storage, which ccrba overwrites:
        # looked up once and copied out after each call (the lookups cost as much as ccrba).
        centre, centroidal = data.com[0], data.hg
        for k, (configuration, rate) in enumerate(zip(rows, velocity, strict=True)):
            pin.ccrba(model, data, configuration, rate)
            com[k] = centre
            momentum[k] = centroidal.angular
        com_acceleration = np.gradient(np.gradient(com, dt, axis=0), dt, axis=0)
        momentum_rate = np.gradient(momentum, dt, axis=0) / self._mass
        height = GRAVITY + com_acceleration[:, 2]
        zmp = np.column_stack(
            [
                com[:, 0] - (com[:, 2] * com_acceleration[:, 0] + momentum_rate[:, 1]) / height,
                com[:, 1] - (com[:, 2] * com_acceleration[:, 1] - momentum_rate[:, 0]) / height,
            ]
        )
        return zmp, com
