"""Leg IK: targets reached as an independent pinocchio FK measures them, limits reported."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.ik import KickIK
from dmp_kick.model import center_of_mass, load_pinocchio_model
from dmp_kick.model.nao_table import HIP_OFFSET_Z, joint_limits


def measured(ik: KickIK, joints: np.ndarray, support: str, kick: str):
    """Pelvis, kicking sole and the torso and kicking-sole rotations in S, by pinocchio FK."""
    model = load_pinocchio_model()
    data = model.createData()
    q = pin.neutral(model)
    for name, value in zip(ik.joint_names, joints, strict=True):
        q[model.joints[model.getJointId(name)].idx_q] = value
    pin.framesForwardKinematics(model, data, q)
    torso_in_s = data.oMf[model.getFrameId(support)].inverse()
    kick_in_s = torso_in_s * data.oMf[model.getFrameId(kick)]
    pelvis = torso_in_s.translation - torso_in_s.rotation @ np.array([0.0, 0.0, HIP_OFFSET_Z])
    return pelvis, kick_in_s.translation, torso_in_s.rotation, kick_in_s.rotation


@pytest.mark.parametrize(("kick_side", "mirror"), [("right", 1.0), ("left", -1.0)])
def test_random_reachable_targets_are_reached_with_the_torso_upright(kick_side, mirror) -> None:
    rng = np.random.default_rng(3)
    count = 200
    pelvis = np.array(PELVIS_REST) + rng.uniform(
        [-0.02, -0.02, -0.015], [0.02, 0.04, 0.0], (count, 3)
    )
    foot = np.array(FOOT_REST) + rng.uniform([-0.04, -0.02, 0.0], [0.08, 0.02, 0.04], (count, 3))
    pelvis[:, 1] *= mirror
    foot[:, 1] *= mirror
    ik = KickIK(kick_side)
    solution = ik.solve(pelvis, foot)
    assert solution.report.reachable, solution.report.describe()
    support, kick = ("l_sole", "r_sole") if kick_side == "right" else ("r_sole", "l_sole")
    limits = joint_limits()
    names = list(solution.joint_names)
    for row, p, e in zip(solution.positions, pelvis, foot, strict=True):
        pelvis_fk, foot_fk, torso_rotation, foot_rotation = measured(ik, row, support, kick)
        assert np.linalg.norm(pelvis_fk - p) < 1e-4
        assert np.linalg.norm(foot_fk - e) < 1e-4
        assert np.linalg.norm(pin.log3(torso_rotation)) < 1e-3  # erect upper body
        assert np.linalg.norm(pin.log3(foot_rotation)) < 1e-3  # kicking foot flat
        assert row[names.index("LHipYawPitch")] == row[names.index("RHipYawPitch")]
        for name, value in zip(names, row, strict=True):
            assert limits[name][0] <= value <= limits[name][1]
    assert solution.report.fk_position_error < 1e-9


def test_a_target_beyond_reach_is_reported_with_the_distance() -> None:
    ik = KickIK("right")
    foot = np.array([[0.0, -0.1, 0.0], [0.35, -0.1, 0.0]])
    pelvis = np.tile(PELVIS_REST, (2, 1))
    report = ik.solve(pelvis, foot).report
    assert not report.reachable
    # Hip (0, -0.1, 0.225) to ankle (0.35, -0.1, 0.04519): 0.3935 m for a 0.2029 m leg.
    assert report.out_of_reach[0] == 0.0
    assert report.out_of_reach[1] == pytest.approx(np.hypot(0.35, 0.17981) - 0.2029, abs=1e-9)
    assert "190.6 mm beyond the leg's reach at sample 1" in report.describe()


def test_a_joint_beyond_its_limit_is_reported_not_clipped() -> None:
    ik = KickIK("right")
    # Far out to the side: the kicking leg's ankle roll must exceed its 0.398 rad limit.
    pelvis = np.array([[0.0, 0.0, 0.215]])
    foot = np.array([[0.0, -0.16, 0.02]])
    solution = ik.solve(pelvis, foot)
    report = solution.report
    assert not report.reachable
    worst = max(report.limit_violations, key=lambda v: v.excess)
    column = list(solution.joint_names).index(worst.joint)
    assert solution.positions[0, column] == worst.value  # the unclipped angle
    assert worst.value > worst.upper or worst.value < worst.lower
    assert worst.joint in report.describe()


def test_non_finite_targets_are_refused() -> None:
    with pytest.raises(ValueError, match="finite"):
        KickIK("right").solve(np.array([[0.0, np.nan, 0.2]]), np.array([FOOT_REST]))


@pytest.mark.parametrize("kick_side", ["right", "left"])
def test_leg_model_com_is_the_26_joint_model_com(kick_side) -> None:
    # KickIK computes COMs and FK on a model with only the legs free (arms and head fused into
    # the torso at StandInit); the whole-body COM must be the full model's.
    ik = KickIK(kick_side)
    sign = 1.0 if kick_side == "right" else -1.0
    rng = np.random.default_rng(7)
    pelvis = np.array(PELVIS_REST) * [1, sign, 1] + rng.uniform(-0.01, 0.01, (20, 3))
    foot = np.array(FOOT_REST) * [1, sign, 1] + rng.uniform(-0.02, 0.02, (20, 3))
    positions = ik.solve(pelvis, foot).positions
    model = load_pinocchio_model()
    data = model.createData()
    support = "l_sole" if kick_side == "right" else "r_sole"
    expected = []
    for row in positions:
        q = ik.to_configuration(row)
        pin.framesForwardKinematics(model, data, q)
        # The full model's COM, by its own FK, from the torso frame into S.
        com = center_of_mass(model, data, q)
        sole = data.oMf[model.getFrameId(support)]
        expected.append(sole.rotation.T @ (com - sole.translation))
    np.testing.assert_allclose(ik.com_in_support_frame(positions, pelvis), expected, atol=1e-12)
    bent = positions.copy()
    bent[:, ik.joint_names.index("LShoulderPitch")] += 0.1
    with pytest.raises(ValueError, match="arms and head in StandInit"):
        ik.com_in_support_frame(bent, pelvis)
