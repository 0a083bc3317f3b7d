"""Where a ball can be kicked, and in which directions: the measured workspace map.

The map is a grid over the ball's place (x, y in ``base_footprint`` as a right kick sees it: a
left kick's y mirrored) and the ball's direction (rad, right-kick frame, positive inwards). Each
cell holds one code: ``o`` the kick is served there, or why not (:data:`REASONS`). It is made
by ``dmp-kick workspace`` (sim/workspace.py): every cell planned at the slowest calibrated speed,
every planned cell simulated from five ball places in it at the rest distances the map holds for.

A ball is served in a direction when the nearest cell in place is ``o`` at both mapped
directions around it. The map holds for the primitive and the distance calibration it was made
with (their strike signature and direction law); the planner uses it only for those.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from dmp_kick.core.distance import SIGNATURE_TOLERANCE, DistanceModel, strike_signature
from dmp_kick.core.primitive import KickPrimitive

MAP_FORMAT_VERSION = 1
MAP_KIND = "dmp_kick/WorkspaceMap"
SERVED = "o"
#: Why a cell is not served; the planner's refusal names it.
REASONS: dict[str, str] = {
    "s": "the ball, or the kicking foot on its way to it, would hit the support foot",
    "l": "out of reach of the kicking leg (its joint limits)",
    "v": "out of reach at the kick's speed (a joint's speed limit)",
    "p": "the pelvis cannot keep the ZMP in the support polygon for it",
    "d": "the direction is outside the calibrated directions",
    "f": "the simulated kick from there fell",
    "m": "the simulated kick from there missed its contact point",
    "a": "the simulated ball from there left more than 5° off its direction",
    "b": "the simulated kick from there kept too little balance margin (CoP or sole tilt)",
}


class WorkspaceMapError(ValueError):
    """A workspace map file that cannot be used; the message says why."""


@dataclass(frozen=True)
class WorkspaceMap:
    """Codes (directions × xs × ys) over the grid; see the module docstring."""

    xs: tuple[float, ...]  # m, ascending, evenly spaced
    ys: tuple[float, ...]  # m, ascending, evenly spaced
    directions: tuple[float, ...]  # rad, ascending
    codes: tuple[tuple[str, ...], ...]  # per direction, one string of len(ys) per x
    strike: tuple[float, ...]  # the primitive's strike signature (distance.strike_signature)
    direction_law: tuple[float, ...]  # the calibration's direction coefficients

    def __post_init__(self) -> None:
        if len(self.codes) != len(self.directions) or any(
            len(rows) != len(self.xs) or any(len(row) != len(self.ys) for row in rows)
            for rows in self.codes
        ):
            raise WorkspaceMapError(
                f"workspace map codes must be {len(self.directions)} directions × "
                f"{len(self.xs)} x rows of {len(self.ys)} y cells"
            )
        unknown = {c for rows in self.codes for row in rows for c in row} - {SERVED, *REASONS}
        if unknown:
            raise WorkspaceMapError(f"workspace map has unknown cell codes {sorted(unknown)}")
        for name, values in (("xs", self.xs), ("ys", self.ys), ("directions", self.directions)):
            if len(values) < 2 or np.any(np.diff(values) <= 0.0):
                raise WorkspaceMapError(f"workspace map {name} must ascend: {values}")

    @property
    def cell_area(self) -> float:
        """m² of one place cell."""
        return (self.xs[1] - self.xs[0]) * (self.ys[1] - self.ys[0])

    def code(self, direction_index: int, place: tuple[float, float]) -> str | None:
        """The code of the cell nearest ``place`` at one mapped direction; None outside the
        grid (half a cell beyond its outer cells)."""
        x_index = _nearest(self.xs, place[0])
        y_index = _nearest(self.ys, place[1])
        if x_index is None or y_index is None:
            return None
        return self.codes[direction_index][x_index][y_index]

    def refusal(self, place: tuple[float, float], direction: float) -> str | None:
        """Why a ball at ``place`` sent along ``direction`` (right-kick frame) is not served,
        or None if it is."""
        x, y = place
        if not self.directions[0] - 1e-9 <= direction <= self.directions[-1] + 1e-9:
            return (
                f"direction {math.degrees(direction):+.1f}° is outside the mapped "
                f"{math.degrees(self.directions[0]):+.0f}°..{math.degrees(self.directions[-1]):+.0f}°"
            )
        upper = int(np.searchsorted(self.directions, direction - 1e-9))
        around = sorted({max(upper - 1, 0), min(upper, len(self.directions) - 1)})
        if abs(self.directions[upper] - direction) <= 1e-9:
            around = [upper]
        for index in around:
            code = self.code(index, place)
            if code is None:
                return (
                    f"out of reach: outside the mapped x {self.xs[0]:.3f}..{self.xs[-1]:.3f}, "
                    f"y {self.ys[0]:.3f}..{self.ys[-1]:.3f} m (right-kick frame), at "
                    f"x={x:.3f} y={y:.3f}"
                )
            if code != SERVED:
                return (
                    f"not served at x={x:.3f} y={y:.3f} m towards "
                    f"{math.degrees(direction):+.1f}° (right-kick frame): {REASONS[code]} "
                    f"(workspace map, {math.degrees(self.directions[index]):+.0f}°)"
                )
        return None

    def served_area(self, direction_index: int) -> float:
        """m² of places served at one mapped direction."""
        served = sum(row.count(SERVED) for row in self.codes[direction_index])
        return served * self.cell_area

    def served_anywhere_area(self) -> float:
        """m² of places served in at least one mapped direction."""
        cells = sum(
            any(self.codes[d][i][j] == SERVED for d in range(len(self.directions)))
            for i in range(len(self.xs))
            for j in range(len(self.ys))
        )
        return cells * self.cell_area

    def served_places(self, direction_index: int) -> np.ndarray:
        """(n, 2) places (m, right-kick frame) served at one mapped direction."""
        return np.array(
            [
                (x, y)
                for i, x in enumerate(self.xs)
                for j, y in enumerate(self.ys)
                if self.codes[direction_index][i][j] == SERVED
            ]
        ).reshape(-1, 2)

    def holds_for(self, primitive: KickPrimitive, calibration: DistanceModel | None) -> str | None:
        """Why this map does not hold for ``primitive`` and ``calibration``, or None if it
        does."""
        strike = strike_signature(primitive)
        if (
            len(strike) != len(self.strike)
            or np.max(np.abs(np.subtract(strike, self.strike))) > SIGNATURE_TOLERANCE
        ):
            return "it was mapped with another kick primitive (its strike differs)"
        if calibration is None:
            return "it was mapped with a distance calibration, and none holds"
        law = calibration.direction_coefficients
        if len(law) != len(self.direction_law) or not np.allclose(
            law, self.direction_law, rtol=0.0, atol=1e-9
        ):
            return "it was mapped with another distance calibration (its direction law differs)"
        return None

    def to_dict(self) -> dict[str, Any]:
        return {
            "format_version": MAP_FORMAT_VERSION,
            "kind": MAP_KIND,
            "legend": {SERVED: "served", **REASONS},
            "xs": list(self.xs),
            "ys": list(self.ys),
            "directions_deg": [round(math.degrees(d), 9) for d in self.directions],
            "served_area_cm2": {
                f"{math.degrees(d):+.0f}": round(1e4 * self.served_area(i), 2)
                for i, d in enumerate(self.directions)
            },
            "codes": {
                f"{math.degrees(d):+.0f}": list(rows)
                for d, rows in zip(self.directions, self.codes, strict=True)
            },
            "strike": list(self.strike),
            "direction_law": list(self.direction_law),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> WorkspaceMap:
        if not isinstance(data, Mapping) or data.get("kind") != MAP_KIND:
            raise WorkspaceMapError("not a workspace map (kind dmp_kick/WorkspaceMap)")
        if data.get("format_version") != MAP_FORMAT_VERSION:
            raise WorkspaceMapError(
                f"workspace map format_version {data.get('format_version')!r} is not supported "
                f"(expected {MAP_FORMAT_VERSION})"
            )
        try:
            directions = tuple(math.radians(float(d)) for d in data["directions_deg"])
            return cls(
                xs=tuple(float(x) for x in data["xs"]),
                ys=tuple(float(y) for y in data["ys"]),
                directions=directions,
                codes=tuple(
                    tuple(str(row) for row in data["codes"][f"{math.degrees(d):+.0f}"])
                    for d in directions
                ),
                strike=tuple(float(v) for v in data["strike"]),
                direction_law=tuple(float(v) for v in data["direction_law"]),
            )
        except (KeyError, TypeError, ValueError) as error:
            raise WorkspaceMapError(f"workspace map is malformed: {error!r}") from error


def _nearest(grid: Sequence[float], value: float) -> int | None:
    """Index of the grid point nearest ``value``; None beyond half a spacing past the ends."""
    step = grid[1] - grid[0]
    index = round((value - grid[0]) / step)
    if index < 0 or index >= len(grid):
        return None
    return int(index)


def load_workspace_map(path: Path) -> WorkspaceMap:
    """A workspace map file (``dmp-kick workspace``); WorkspaceMapError names the problem."""
    if not path.is_file():
        raise WorkspaceMapError(f"workspace map {path} does not exist")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as error:
        raise WorkspaceMapError(f"{path}: not valid YAML ({error})") from error
    try:
        return WorkspaceMap.from_dict(data)
    except WorkspaceMapError as error:
        raise WorkspaceMapError(f"{path}: {error}") from error


def save_workspace_map(workspace: WorkspaceMap, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(workspace.to_dict(), sort_keys=False), encoding="utf-8")
    return path
