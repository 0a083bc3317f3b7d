"""Fit the eq. 4 COM model to the whole-body COM of the NAO model (pinocchio), not by hand.

Postures are sampled along the shipped kick styles: each demonstrated kick is perturbed as the
planner will perturb it (the foot moved to other balls, the pelvis shifted by the ZMP plan), the
legs are solved with :class:`~dmp_kick.core.ik.KickIK`, and pinocchio gives the COM. The last
kick of the set is held out to report the error on motion the fit has not seen.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import NamedTuple

import numpy as np

from dmp_kick.core.cart_table import ComFitReport, ComModel, fit_com_model
from dmp_kick.core.demonstration import STYLES, make_demonstration
from dmp_kick.core.ik import KickIK
from dmp_kick.core.rotations import quaternion_to_matrix


@dataclass(frozen=True)
class CalibrationSpread:
    """How far sampled postures stray from the demonstrations (m), per kick."""

    foot_xy: float = 0.05
    pelvis_xy: float = 0.03
    pelvis_z: float = 0.01


class Postures(NamedTuple):
    """Kick postures in S (N samples): pelvis P, foot E (N,3), the kicking sole's rotation
    (N,3,3) and pinocchio's whole-body COM (N,3)."""

    pelvis: np.ndarray
    foot: np.ndarray
    foot_rotation: np.ndarray
    com: np.ndarray


def sample_postures(
    kicks_per_style: int = 6,
    rate_hz: float = 50.0,
    seed: int = 7,
    spread: CalibrationSpread = CalibrationSpread(),
) -> Postures:
    """Reachable kick postures: pelvis, foot, the foot's rotation and the whole-body COM."""
    rng = np.random.default_rng(seed)
    ik = KickIK("right")
    pelvis_rows, foot_rows, rotation_rows, com_rows = [], [], [], []
    for _ in range(kicks_per_style):
        for style in STYLES:
            demo = make_demonstration(style, rate_hz)
            lifted = demo.foot[:, 2] > 1e-4
            # A constant offset per kick while the foot is in the air, ramped with the lift so
            # the foot stays on the floor where the demonstration has it down.
            lift_share = np.clip(demo.foot[:, 2] / max(demo.foot[:, 2].max(), 1e-9), 0.0, 1.0)
            foot = demo.foot.copy()
            foot[:, :2] += lift_share[:, None] * rng.uniform(-1, 1, 2) * spread.foot_xy
            foot[~lifted, 2] = 0.0
            pelvis = demo.pelvis.copy()
            pelvis[:, :2] += (
                rng.uniform(-1, 1, 2)
                * spread.pelvis_xy
                * np.sin(np.pi * demo.times / demo.times[-1])[:, None]
            )
            pelvis[:, 2] += rng.uniform(-1, 1) * spread.pelvis_z
            rotation = quaternion_to_matrix(demo.foot_orientation)
            solution = ik.solve(pelvis, foot, rotation, verify=False)
            usable = solution.report.out_of_reach == 0.0
            pelvis_rows.append(pelvis[usable])
            foot_rows.append(foot[usable])
            rotation_rows.append(rotation[usable])
            com_rows.append(ik.com_in_support_frame(solution.positions[usable], pelvis[usable]))
    return Postures(
        np.concatenate(pelvis_rows),
        np.concatenate(foot_rows),
        np.concatenate(rotation_rows),
        np.concatenate(com_rows),
    )


@cache
def calibrated_com_model() -> tuple[ComModel, ComFitReport]:
    """The eq. 4 model of this NAO (cached: the fit depends only on the model and the arms)."""
    kicks_per_style = 6
    pelvis, foot, _, com = sample_postures(kicks_per_style)
    # Hold out one whole kick (the last one): neighbouring samples of a kick are near copies.
    return fit_com_model(pelvis, foot, com, held_out_fraction=1.0 / (kicks_per_style * len(STYLES)))
