"""The dmp-kick entry point: export-model writes the generated models, bad input exits 2."""

import subprocess
import sys
from pathlib import Path

import mujoco
import pinocchio

from dmp_kick.model.mjcf import build_mjcf
from dmp_kick.model.urdf import build_urdf


def test_export_model_writes_urdf_and_mjcf_that_load(tmp_path: Path) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "dmp_kick.cli", "export-model", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    urdf, mjcf = tmp_path / "nao.urdf", tmp_path / "nao.xml"
    assert urdf.read_text() == build_urdf() and mjcf.read_text() == build_mjcf()
    assert pinocchio.buildModelFromUrdf(str(urdf)).nq == 26
    scene = mujoco.MjModel.from_xml_path(str(mjcf))
    assert scene.nu == 25 and scene.body("ball").id > 0


def test_unknown_subcommand_is_a_usage_error() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "dmp_kick.cli", "fly"], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 2 and "invalid choice: 'fly'" in result.stderr


def test_every_pelvis_method_is_a_choice_of_plan_kick_and_eval() -> None:
    from dmp_kick.cli import build_parser
    from dmp_kick.core.pelvis import METHODS

    parser = build_parser()
    for method in METHODS:
        assert (
            parser.parse_args(["plan", "--ball", "0.17", "-0.05", "--method", method]).method
            == method
        )
        assert parser.parse_args(["kick", "--method", method]).method == method
    evaluate = parser.parse_args(["eval", "--method", "paper-nearest", "--method", "none"])
    assert evaluate.method == ["paper-nearest", "none"]
    assert parser.parse_args(["eval"]).method is None  # every method
