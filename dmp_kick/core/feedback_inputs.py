"""What :class:`~dmp_kick.core.balance.BalanceFeedback` needs beyond the torso pose, from joints.

An executor (the ``sim_bridge`` node, or a robot's motion cycle) gets a joint trajectory and the
measured joint angles, not foot poses. pinocchio's forward kinematics recovers both inputs: the
planned kicking-foot height over the support sole (which schedules the single-support weight)
and the measured support-sole orientation (for the sole levelling).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import sole_frame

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
