"""What a viewer draws of a planned kick at a given time, in ``base_footprint``.

The ``viz`` node (its markers) and the video of a run (:mod:`dmp_kick.report.video`) draw the
same things from the planner's published plan: the foot, pelvis and ZMP paths, the eq. 6 ZMP
bounds and the support polygon at the current sample. The plan lives in the support-sole frame
S, fixed on the floor at the support sole's rest position (docs/CONVENTIONS.md); it is drawn in
``base_footprint`` through :func:`~dmp_kick.core.kick_geometry.support_to_footprint`.

The support polygon at a sample follows the rule of the bounds (``zmp_bounds``, paper eq. 6):
the support sole's outline while the planned kicking foot is lifted (higher than the plan's
``lift_height``), else the convex hull of both soles with the kicking sole where the plan puts
it. Before the plan starts it is the first sample's (both feet down), after it the last one's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from dmp_kick.core.kick_geometry import support_to_footprint
from dmp_kick.core.plan import PlanOptions
from dmp_kick.core.support import convex_hull
from dmp_kick.model.nao_table import sole_frame, sole_hull

Array = NDArray[np.float64]

SIDES = ("left", "right")
#: RGBA of what both draw.
COLORS = {
    "foot_path": (1.0, 0.55, 0.0, 1.0),
    "pelvis_path": (0.6, 0.2, 0.8, 1.0),
    "zmp_path": (0.1, 0.4, 1.0, 0.6),
    "support_polygon": (0.1, 0.8, 0.2, 1.0),
    "zmp_bounds": (1.0, 0.85, 0.0, 1.0),
    "planned_zmp": (0.1, 0.4, 1.0, 1.0),
    "measured_cop": (0.9, 0.1, 0.1, 1.0),
    "ball": (0.95, 0.95, 0.95, 1.0),
}


def other_side(side: str) -> str:
    if side not in SIDES:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    return "left" if side == "right" else "right"


#: The kicking side of a plan published in a support-sole frame (``l_sole``: a right kick).
KICK_SIDE_OF_FRAME = {sole_frame(side): other_side(side) for side in SIDES}


@dataclass(frozen=True)
class PlanView:
    """A plan as published, in ``base_footprint``: per sample its stamp (ns, the simulation's
    clock), the kicking-foot point E, the pelvis point P, the model ZMP and its bounds."""

    kick_side: str
    stamps_ns: NDArray[np.int64]  # (T,)
    foot: Array  # (T,3)
    pelvis: Array  # (T,3)
    zmp: Array  # (T,2)
    zmp_lower: Array  # (T,2)
    zmp_upper: Array  # (T,2)
    lift_height: float = PlanOptions().lift_height

    @classmethod
    def from_support_frame(
        cls,
        kick_side: str,
        stamps_ns: NDArray[np.int64],
        foot: Array,
        pelvis: Array,
        zmp: Array,
        bounds: Array,
    ) -> PlanView:
        """From the planner's arrays in S: ``bounds`` (T,4) rows x_min, x_max, y_min, y_max
        (``/planner/zmp_bounds``); ValueError if their lengths disagree."""
        stamps = np.asarray(stamps_ns, dtype=np.int64)
        count = len(stamps)
        arrays = {"foot": foot, "pelvis": pelvis, "zmp": zmp, "bounds": bounds}
        if count == 0 or any(len(a) != count for a in arrays.values()):
            lengths = ", ".join(f"{name} {len(a)}" for name, a in arrays.items())
            raise ValueError(
                f"a plan's arrays must have one row per sample: {count} stamps, {lengths}"
            )

        def planar(points: Array) -> Array:
            xyz = np.column_stack([points[:, :2], np.zeros(len(points))])
            return support_to_footprint(xyz, kick_side)[:, :2]

        bounds = np.asarray(bounds, dtype=float)
        return cls(
            kick_side=kick_side,
            stamps_ns=stamps,
            foot=support_to_footprint(np.asarray(foot, dtype=float), kick_side),
            pelvis=support_to_footprint(np.asarray(pelvis, dtype=float), kick_side),
            zmp=planar(np.asarray(zmp, dtype=float)),
            zmp_lower=planar(bounds[:, [0, 2]]),
            zmp_upper=planar(bounds[:, [1, 3]]),
        )

    @property
    def support_side(self) -> str:
        return other_side(self.kick_side)

    def index(self, stamp_ns: int) -> int:
        """The sample in force at ``stamp_ns``: the last one at or before it (the first before
        the plan starts)."""
        return max(int(np.searchsorted(self.stamps_ns, stamp_ns, side="right")) - 1, 0)

    def support_polygon(self, index: int) -> Array:
        """(K,2) counter-clockwise support polygon at sample ``index`` (module docstring)."""
        origin = support_to_footprint(np.zeros((1, 3)), self.kick_side)[0, :2]
        support = np.array(sole_hull(self.support_side)) + origin
        if self.foot[index, 2] > self.lift_height:
            return support
        kicking = np.array(sole_hull(self.kick_side)) + self.foot[index, :2]
        return convex_hull(np.vstack([support, kicking]))

    def bounds_box(self, index: int) -> Array:
        """(4,2) counter-clockwise corners of the eq. 6 box at sample ``index``."""
        (x0, y0), (x1, y1) = self.zmp_lower[index], self.zmp_upper[index]
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
