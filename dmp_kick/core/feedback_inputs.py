"""What :class:`~dmp_kick.core.balance.BalanceFeedback` needs beyond the torso pose, from joints.

An executor (the ``sim_bridge`` node, or a robot's motion cycle) gets a joint trajectory and the
measured joint angles, not foot poses. pinocchio's forward kinematics recovers both inputs: the
planned kicking-foot height over the support sole (which schedules the single-support weight)
and the measured support-sole orientation (for the sole levelling). With the support sole flat
on the floor, the joints alone also place the whole robot, so the trajectory's own multibody
ZMP follows from them (for the support ankle's torque feed-forward).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from dmp_kick.core.balance import support_ankle_feedforward
from dmp_kick.core.centroidal import CentroidalModel
from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import HIP_OFFSET_Z, joint_names, sole_frame

Array = NDArray[np.float64]


class LegKinematics:
    """Sole frames of the fixed-base NAO model for joint angles given by name."""

    def __init__(self) -> None:
        self.model = load_pinocchio_model()
        self.data = self.model.createData()
        self._q_index = {
            self.model.names[j]: self.model.joints[j].idx_q for j in range(1, self.model.njoints)
        }
        self._sole = {side: self.model.getFrameId(sole_frame(side)) for side in ("left", "right")}
        self._centroidal = CentroidalModel()
        # The feed-forward's first call loads compiled kernels (the sole's box, ~75 MB): load
        # them now, as a bridge builds this at start, so its memory holds still from the first
        # kick on.
        for side in ("left", "right"):
            self.ankle_feedforward(np.zeros((3, len(joint_names()))), 0.01, side, np.ones(3), 1.0)

    def _placements(self, joints: Mapping[str, float]) -> dict[str, pin.SE3]:
        q = pin.neutral(self.model)
        for name, value in joints.items():
            if name in self._q_index:
                q[self._q_index[name]] = value
        pin.framesForwardKinematics(self.model, self.data, q)
        return {side: self.data.oMf[frame] for side, frame in self._sole.items()}

    def kick_foot_heights(self, names: Sequence[str], positions: Array, kick_side: str) -> Array:
        """Height (T,) of the kicking sole over the support sole's plane, per trajectory point."""
        support_side = "left" if kick_side == "right" else "right"
        heights = np.empty(len(positions))
        for i, row in enumerate(positions):
            soles = self._placements(dict(zip(names, row, strict=True)))
            heights[i] = (soles[support_side].inverse() * soles[kick_side]).translation[2]
        return heights

    def sole_rotation(self, joints: Mapping[str, float], torso_rotation: Array, side: str) -> Array:
        """World rotation of ``side``'s sole from the measured joints and torso orientation."""
        return torso_rotation @ self._placements(joints)[side].rotation

    def support_zmp(self, positions: Array, period: float, support_side: str) -> Array:
        """Multibody ZMP (T,2, m) of a joint trajectory in the frame of the support sole held
        flat on the floor: ``positions`` (T,26) in ``joint_names()`` order, one row every
        ``period`` s. The torso's place over the sole comes from the legs' kinematics; the ZMP
        is :meth:`CentroidalModel.zmp`'s of that motion (arms and head held, the torso erect
        as every plan keeps it)."""
        names = joint_names()
        pelvis = np.empty((len(positions), 3))
        torso_yaw = np.empty(len(positions))
        for i, row in enumerate(positions):
            torso = self._placements(dict(zip(names, row, strict=True)))[support_side].inverse()
            pelvis[i] = torso.translation - np.array([0.0, 0.0, HIP_OFFSET_Z])
            torso_yaw[i] = math.atan2(torso.rotation[1, 0], torso.rotation[0, 0])
        zmp, _ = self._centroidal.zmp(period, pelvis, torso_yaw, positions)
        return zmp

    def ankle_feedforward(
        self,
        positions: Array,
        period: float,
        support_side: str,
        support_weight: Array,
        share: float,
    ) -> Array:
        """The support ankle's (pitch, roll) offsets (T,2, rad) of
        :func:`~dmp_kick.core.balance.support_ankle_feedforward` for a joint trajectory
        (``positions`` and ``period`` as in :meth:`support_zmp`) from its own ZMP; zeros when
        ``share`` is 0 (the ZMP is then not computed)."""
        if share == 0.0:
            return np.zeros((len(positions), 2))
        zmp = self.support_zmp(positions, period, support_side)
        return support_ankle_feedforward(zmp, support_weight, support_side, share, period)
