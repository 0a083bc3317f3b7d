"""plan_kick: the foot meets the ball, the pelvis keeps the model ZMP in, the CLI prints it."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.ik import KickIK
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.resources import default_primitive_file

PRIMITIVE = load_primitive(default_primitive_file())
BALLS = [(0.165, -0.05), (0.18, -0.035), (0.17, -0.06), (0.165, 0.05), (0.18, 0.04)]


@pytest.mark.parametrize("ball", BALLS)
def test_foot_passes_through_the_ball_contact_point(ball) -> None:
    options = PlanOptions()
    plan = plan_kick(PRIMITIVE, np.array([*ball, 0.05]), options)
    ball_in_support = np.array([ball[0], ball[1] - (0.05 if plan.kick_side == "right" else -0.05)])
    contact = plan.foot[plan.contact_index]
    np.testing.assert_allclose(contact, plan.contact_point, atol=1e-9)
    offset = np.array(options.contact_offset) * [
        1.0,
        1.0 if plan.kick_side == "right" else -1.0,
        1.0,
    ]
    expected = np.array([*ball_in_support, 0.05]) + offset
    # Fig. 4: the planned foot path reaches the ball to 1 mm (here exactly).
    assert np.linalg.norm(contact - expected) < 1e-3
    assert plan.kick_side == ("right" if ball[1] < 0 else "left")


@pytest.mark.parametrize("ball", BALLS)
def test_qp_keeps_the_model_zmp_in_and_the_demonstrated_pelvis_does_not(ball) -> None:
    qp = plan_kick(PRIMITIVE, np.array([*ball, 0.05]), PlanOptions(method="qp"))
    demo = plan_kick(PRIMITIVE, np.array([*ball, 0.05]), PlanOptions(method="none"))
    assert qp.zmp_violation <= 1e-9
    # The paper's point: the demonstration replayed leaves the bounds (by millimetres).
    assert demo.zmp_violation > 0.002
    # The QP pelvis stays near the demonstrated pattern.
    deviation = np.abs(qp.pelvis[:, :2] - qp.pelvis_pattern[:, :2]).max()
    assert deviation < 0.06


def test_com_correction_makes_the_whole_body_com_follow_the_planned_com() -> None:
    model = calibrated_com_model()[0]
    ik = KickIK("right")
    ball = np.array([0.165, -0.05, 0.05])
    plain = plan_kick(PRIMITIVE, ball, PlanOptions(com_correction=False))
    corrected = plan_kick(PRIMITIVE, ball, PlanOptions(com_correction=True))
    # The ZMP plan is exact for this eq. 4 COM of the uncorrected pelvis.
    planned = model.com(plain.pelvis[:, :2], plain.foot[:, :2])
    errors = {}
    for name, plan in (("plain", plain), ("corrected", corrected)):
        com = ik.com_in_support_frame(plan.joint_positions, plan.pelvis)[:, :2]
        errors[name] = float(np.abs(com - planned).max())
    # Without it the eq. 4 residual (a few mm) remains; with it, far less.
    assert errors["plain"] > 1e-3
    assert errors["corrected"] < 0.2 * errors["plain"]
    assert np.abs(corrected.pelvis - plain.pelvis).max() < 0.01


def test_outside_the_workspace_is_refused_with_the_box_in_the_message() -> None:
    with pytest.raises(BallRefused, match="outside the reachable workspace"):
        plan_kick(PRIMITIVE, np.array([0.4, -0.05, 0.05]))


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "dmp_kick.cli", *args], capture_output=True, text=True, timeout=120
    )


def test_cli_plan_prints_the_plan_as_json() -> None:
    result = run_cli("plan", "--ball", "0.165", "-0.05", "--json")
    assert result.returncode == 0, result.stderr
    plan = json.loads(result.stdout)
    assert plan["kick_side"] == "right" and plan["method"] == "qp"
    assert (
        len(plan["times"]) == len(plan["foot"]) == len(plan["joint_positions"]) == plan["samples"]
    )
    assert len(plan["joint_names"]) == 26
    assert plan["zmp_violation"] <= 1e-9


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--ball", "0.9", "0.0"), "outside the reachable workspace"),
        (("--ball", "nan", "-0.05"), "not finite"),
        (("--ball", "0.165", "-0.05", "--primitive", "/nonexistent.yaml"), "does not exist"),
    ],
)
def test_cli_plan_bad_input_exits_2_with_a_clear_message(args, message) -> None:
    result = run_cli("plan", *args)
    assert result.returncode == 2
    assert message in result.stderr and result.stderr.startswith("dmp-kick plan:")
