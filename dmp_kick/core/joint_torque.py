"""The joint torques a joint trajectory asks of the servos: inverse dynamics with the support
sole fixed flat on the floor.

The whole robot (pinocchio's floating-base model, all 26 joints) is placed, for every sample,
with the support sole at the origin of S and flat, so the joints alone give the torso's pose;
velocities and accelerations are central differences of the configurations. RNEA then gives the
generalised forces τ = M(q) q̈ + h(q, q̇) (plus the servos' reflected rotor inertia, the MuJoCo
armature, times q̈). With one foot on the floor the six rows of the floating base are the contact
wrench f on the support sole, Jᵀ_base f = τ_base, and the joints give τ_joint − Jᵀ_joint f.

This is the torque of single support. While the kicking foot also carries weight (before the
lift-off and after the touch-down) the split between the feet is not determined by the motion;
there the support leg's torques are those of carrying the whole robot, an upper bound.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import COUPLED_JOINTS, joint, joint_names, sole_frame
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters

Array = NDArray[np.float64]


class SupportTorques(NamedTuple):
    """What :meth:`SupportDynamics.torques` gives, per sample: the joint torques (T,26, N m,
    ``joint_names()`` order) and the floor's wrench on the support sole (T,6: force, N, then
    moment about the sole's origin, N m; in the sole frame, which is S)."""

    joints: Array
    wrench: Array

    @property
    def pressure_center(self) -> Array:
        """(T,2, m) the centre of pressure of ``wrench`` on the sole plane."""
        force, moment = self.wrench[:, 2], self.wrench[:, 3:5]
        return np.column_stack([-moment[:, 1], moment[:, 0]]) / force[:, None]


class SupportDynamics:
    """The floating-base NAO and its fixed-base twin, built once; :meth:`torques` per trajectory."""

    def __init__(self, params: SimParameters = DEFAULT_SIM_PARAMETERS) -> None:
        names = joint_names()
        self.model = load_pinocchio_model(floating_base=True)
        self.data = self.model.createData()
        self._fixed = load_pinocchio_model()
        self._fixed_data = self._fixed.createData()
        model, fixed = self.model, self._fixed
        self._q = np.array([model.joints[model.getJointId(n)].idx_q for n in names])
        self._v = np.array([model.joints[model.getJointId(n)].idx_v for n in names])
        self._fixed_q = np.array([fixed.joints[fixed.getJointId(n)].idx_q for n in names])
        self._armature = np.zeros(model.nv)
        self._armature[self._v] = [params.armature(joint(n)) for n in names]
        self._sole = {side: model.getFrameId(sole_frame(side)) for side in ("left", "right")}
        self._fixed_sole = {side: fixed.getFrameId(sole_frame(side)) for side in ("left", "right")}

    def configurations(self, positions: Array, support_side: str) -> Array:
        """Floating-base configurations (T, nq): ``positions`` (T,26, ``joint_names()`` order)
        with the support sole at the origin, flat."""
        fixed, data = self._fixed, self._fixed_data
        sole = self._fixed_sole[support_side]
        q = np.tile(pin.neutral(self.model), (len(positions), 1))
        q[:, self._q] = positions
        fixed_q = pin.neutral(fixed)
        for k, row in enumerate(positions):
            fixed_q[self._fixed_q] = row
            pin.framesForwardKinematics(fixed, data, fixed_q)
            q[k, :7] = pin.SE3ToXYZQUAT(data.oMf[sole].inverse())
        return q

    def torques(self, positions: Array, period: float, support_side: str) -> SupportTorques:
        """The torques of ``positions`` (T,26, ``joint_names()`` order) sampled every ``period``
        s with the ``support_side`` sole fixed flat (module docstring)."""
        model, data = self.model, self.data
        q = self.configurations(np.asarray(positions, dtype=float), support_side)
        count = len(q)
        forward = np.array([pin.difference(model, q[k], q[k + 1]) for k in range(count - 1)])
        velocity = np.empty((count, model.nv))
        velocity[0], velocity[-1] = forward[0] / period, forward[-1] / period
        velocity[1:-1] = 0.5 * (forward[:-1] + forward[1:]) / period
        acceleration = np.gradient(velocity, period, axis=0)
        sole = self._sole[support_side]
        result = np.empty((count, len(self._v)))
        wrenches = np.empty((count, 6))
        for k in range(count):
            tau = pin.rnea(model, data, q[k], velocity[k], acceleration[k])
            tau += self._armature * acceleration[k]
            jacobian = pin.computeFrameJacobian(model, data, q[k], sole, pin.LOCAL)
            wrenches[k] = np.linalg.solve(jacobian[:, :6].T, tau[:6])
            result[k] = (tau - jacobian.T @ wrenches[k])[self._v]
        return SupportTorques(result, wrenches)


def effort_share(torques: Array) -> Array:
    """|servo torque| / effort limit (T,26) of joint torques (T,26, ``joint_names()`` order).
    The HipYawPitch pair shares one servo, which gives both joints' torques: both columns are
    its share."""
    names = joint_names()
    servo = np.array(torques, dtype=float)
    for follower, leader in COUPLED_JOINTS.items():
        pair = [names.index(follower), names.index(leader)]
        servo[:, pair] = servo[:, pair].sum(axis=1, keepdims=True)
    limits = np.array([joint(n).effort for n in names])
    return np.abs(servo) / limits
