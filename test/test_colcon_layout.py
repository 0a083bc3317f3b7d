"""The package builds with colcon into the install layout `ros2 run dmp_kick <node>` relies on."""

import shutil
import subprocess
import sys
from importlib.metadata import distribution
from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parents[1]
COLCON = Path(sys.executable).with_name("colcon")
NOT_SOURCES = shutil.ignore_patterns(
    ".venv", ".git", "build", "install", "log", "out", "__pycache__", "*.egg-info", ".*_cache"
)


def test_colcon_build_installs_nodes_index_marker_and_share_files(tmp_path: Path) -> None:
    source = tmp_path / "src" / "dmp_kick"
    shutil.copytree(PACKAGE_ROOT, source, ignore=NOT_SOURCES)
    result = subprocess.run(
        [str(COLCON), "build", "--base-paths", "src"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stdout + result.stderr

    prefix = tmp_path / "install" / "dmp_kick"
    scripts = {
        ep.name for ep in distribution("dmp_kick").entry_points if ep.group == "console_scripts"
    }
    assert {"learner", "planner", "ik", "sim_bridge", "sim", "player", "recorder"} <= scripts
    for name in scripts:
        assert (prefix / "lib" / "dmp_kick" / name).is_file(), f"lib/dmp_kick/{name} missing"

    share = prefix / "share"
    assert (share / "ament_index" / "resource_index" / "packages" / "dmp_kick").is_file()
    assert (share / "dmp_kick" / "package.xml").is_file()
    for folder in ("config", "models", "msg_docs"):
        shipped = {p.name for p in (PACKAGE_ROOT / folder).iterdir() if p.is_file()}
        installed = {p.name for p in (share / "dmp_kick" / folder).iterdir()}
        missing = shipped - installed
        assert shipped and not missing, f"share/dmp_kick/{folder} lacks {missing}"
