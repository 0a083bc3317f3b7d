"""Where the package's shipped files live: the source tree, or share/dmp_kick when installed."""

from __future__ import annotations

from pathlib import Path

SOURCE_ROOT = Path(__file__).resolve().parents[1]


def share_directory() -> Path:
    """The source checkout when running from it (editable install), else the ament share dir."""
    if (SOURCE_ROOT / "package.xml").is_file():
        return SOURCE_ROOT
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory("dmp_kick"))


def demonstration_bag(style: str = "power") -> Path:
    return share_directory() / "data" / "demonstrations" / style


def default_primitive_file() -> Path:
    """The primitive learned from the shipped power demonstration (``dmp-kick learn``)."""
    return share_directory() / "data" / "primitives" / "kick.yaml"


def default_calibration_file() -> Path:
    """The distance calibration of the default primitive (``dmp-kick calibrate``)."""
    return share_directory() / "data" / "calibration" / "kick_distance.yaml"


def default_workspace_file() -> Path:
    """The workspace map of the default primitive and calibration (``dmp-kick workspace``)."""
    return share_directory() / "data" / "workspace" / "kick_workspace.yaml"


def config_file(node: str) -> Path:
    return share_directory() / "config" / f"{node}.yaml"
