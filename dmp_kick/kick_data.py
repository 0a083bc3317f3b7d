"""The data a planner of a primitive needs beside it: its distance calibration and its workspace
map, loaded from their files (the shipped ones by default) and used only if they hold for it.

The planner node, the CLI, the kick session and the evaluation all load them here, so that
each says the same thing when one is missing or does not hold.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from dmp_kick.core.distance import CalibrationError, DistanceModel, load_calibration
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.workspace_map import WorkspaceMap, WorkspaceMapError, load_workspace_map
from dmp_kick.resources import default_calibration_file, default_workspace_file


@dataclass(frozen=True)
class KickData:
    """The calibration and map that hold for one primitive (None: none does), and why the
    others were not used."""

    calibration: DistanceModel | None
    workspace_map: WorkspaceMap | None
    problems: list[str] = field(default_factory=list)

    def required_map(self) -> WorkspaceMap:
        """The workspace map, for a command that cannot run without one (evaluation, study)."""
        if self.workspace_map is None:
            raise ValueError(f"{'; '.join(self.problems)}: run dmp-kick workspace first")
        return self.workspace_map


def load_kick_data(
    primitive: KickPrimitive,
    calibration_file: Path | None = None,
    workspace_file: Path | None = None,
) -> KickData:
    """Load both files (None: the shipped ones) and keep what holds for ``primitive``."""
    problems = []
    calibration_path = calibration_file or default_calibration_file()
    try:
        calibration: DistanceModel | None = load_calibration(calibration_path)
    except CalibrationError as error:
        calibration = None
        problems.append(
            f"no distance calibration ({error}): targets are refused, a ball is kicked at the "
            "demonstrated contact speed"
        )
    if calibration is not None and (why := calibration.holds_for(primitive)):
        problems.append(
            f"the distance calibration {calibration_path} does not hold for this primitive "
            f"({why}): targets are refused, a ball is kicked at the demonstrated contact speed "
            "(dmp-kick calibrate)"
        )
        calibration = None
    workspace_path = workspace_file or default_workspace_file()
    try:
        workspace: WorkspaceMap | None = load_workspace_map(workspace_path)
    except WorkspaceMapError as error:
        workspace = None
        problems.append(f"no workspace map ({error}): balls are bounded by the workspace box")
    if workspace is not None and (why := workspace.holds_for(primitive, calibration)):
        problems.append(
            f"the workspace map {workspace_path} does not hold ({why}): balls are bounded by "
            "the workspace box (dmp-kick workspace)"
        )
        workspace = None
    return KickData(calibration, workspace, problems)
