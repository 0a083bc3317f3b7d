"""The support ankle's torque feed-forward (core/balance.py) and the ZMP it is derived from
(core/feedback_inputs.py): signs, sizes, schedule, clipping, smoothing; the ZMP of a held
posture and of a planned kick from the joints alone; the balance sweep's kicks."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.core.balance import TORQUE_SMOOTHING, BalanceFeedback, BalanceGains
from dmp_kick.core.balance import support_ankle_feedforward as feedforward
from dmp_kick.core.centroidal import CentroidalModel
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.kick_control import kick_stance
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.model import center_of_mass, load_pinocchio_model
from dmp_kick.model.nao_table import joint, joint_names, sole_frame, total_mass
from dmp_kick.report.balance_sweep import Setting, run_kick, summary
from dmp_kick.resources import default_primitive_file

PERIOD = 0.01
WEIGHT = total_mass() * 9.81  # N, the robot's weight
SATURATION = 0.04  # rad, the simulated servo's effort / kp (docs/MODEL.md)


def stiffness(axis: str, prefix: str = "L") -> float:
    """kp (N m/rad) of an ankle's Pitch or Roll servo."""
    return joint(f"{prefix}Ankle{axis}").effort / SATURATION


def test_a_cop_ahead_and_outward_of_the_ankle_tilts_the_targets_toward_it() -> None:
    # 20 mm ahead and 10 mm outward: 1.05 N m of pitch, 0.53 N m of roll torque on one leg.
    left = feedforward([[0.02, 0.01]], [1.0], "left", 1.0, PERIOD)
    right = feedforward([[0.02, -0.01]], [1.0], "right", 1.0, PERIOD)
    pitch = 0.02 * WEIGHT / stiffness("Pitch")
    roll = 0.01 * WEIGHT / stiffness("Roll")
    assert pitch == pytest.approx(0.01391, abs=1e-5)
    assert roll == pytest.approx(0.00628, abs=1e-5)
    # Toe down ahead; the roll target turns towards the outer edge: about -x on the left
    # foot, +x on the right one.
    np.testing.assert_allclose(left, [[pitch, -roll]], rtol=1e-12)
    right_pitch = 0.02 * WEIGHT / stiffness("Pitch", "R")
    np.testing.assert_allclose(right, [[right_pitch, 0.01 * WEIGHT / stiffness("Roll", "R")]])
    assert right[0, 1] == pytest.approx(roll, abs=1e-5)
    # Behind and inward: the opposite signs.
    np.testing.assert_allclose(
        feedforward([[-0.02, -0.01]], [1.0], "left", 1.0, PERIOD), [[-pitch, roll]], rtol=1e-12
    )


def test_the_offset_scales_with_the_weight_and_the_share() -> None:
    zmp = [[0.02, 0.01]] * 4
    offsets = feedforward(zmp, [0.0, 0.5, 1.0, 1.7], "left", 1.0, PERIOD)
    full = offsets[2]
    np.testing.assert_array_equal(offsets[0], [0.0, 0.0])  # no weight: no torque
    np.testing.assert_allclose(offsets[1], 0.5 * full, rtol=1e-12)
    np.testing.assert_allclose(offsets[3], full, rtol=1e-12)  # the weight is at most 1
    np.testing.assert_allclose(
        feedforward(zmp, [1.0] * 4, "left", 0.5, PERIOD), 0.5 * offsets[[2, 2, 2, 2]], rtol=1e-12
    )
    np.testing.assert_array_equal(feedforward(zmp, [1.0] * 4, "left", 0.0, PERIOD), 0.0)


def test_the_cop_stays_on_the_sole_and_the_offset_within_the_saturation_error() -> None:
    # 0.1 m outward lies beyond the left sole's outer edge (36.6 mm from the ankle): the torque
    # is that of the CoP on the edge, 1.93 N m, 23 mrad of roll.
    offsets = feedforward([[0.0, 0.1]], [1.0], "left", 1.0, PERIOD)
    np.testing.assert_allclose(offsets, [[0.0, -0.03663012 * WEIGHT / stiffness("Roll")]])
    assert offsets[0, 1] == pytest.approx(-0.02301, abs=1e-5)
    # The toe (83.5 mm ahead) needs 4.4 N m, more than the 3.0 N m the pitch servo gives at
    # its saturation error: the offset stops there, as does twice the share.
    for share in (1.0, 2.0):
        offsets = feedforward([[0.2, -0.1]], [1.0], "left", share, PERIOD)
        np.testing.assert_allclose(offsets[:, 0], SATURATION, rtol=1e-12)
        assert 0.0 < offsets[0, 1] <= SATURATION


def test_the_zmp_is_averaged_over_the_smoothing_window() -> None:
    half = round(TORQUE_SMOOTHING / PERIOD)
    assert half == 3
    zmp = np.zeros((21, 2))
    zmp[10] = (0.014, 0.0)  # one sample's spike, as a second difference makes it
    offsets = feedforward(zmp, np.ones(21), "left", 1.0, PERIOD)
    spread = 0.014 / (2 * half + 1) * WEIGHT / stiffness("Pitch")
    np.testing.assert_allclose(offsets[7:14, 0], spread, rtol=1e-12)
    np.testing.assert_array_equal(offsets[:7], 0.0)
    np.testing.assert_array_equal(offsets[14:], 0.0)


def test_the_feedback_adds_the_offset_to_the_support_ankle_only() -> None:
    targets = {n: 0.0 for n in joint_names()}
    upright = np.eye(3)
    feedback = BalanceFeedback("left", BalanceGains(), PERIOD)
    plain = feedback.apply(targets, upright, support_weight=0.0)
    shifted = BalanceFeedback("left", BalanceGains(), PERIOD).apply(
        targets, upright, support_weight=0.0, ankle_offset=[0.01, -0.02]
    )
    moved = {n for n in targets if shifted[n] != plain[n]}
    assert moved == {"LAnklePitch", "LAnkleRoll"}
    assert shifted["LAnklePitch"] - plain["LAnklePitch"] == pytest.approx(0.01, abs=1e-15)
    assert shifted["LAnkleRoll"] - plain["LAnkleRoll"] == pytest.approx(-0.02, abs=1e-15)


def test_the_sole_is_levelled_against_the_floor_it_started_on() -> None:
    """On a floor sloped by 1° the sole that lies flat on it is level: no correction; tipped a
    further 0.5° (pitch) on it, the levelling turns the ankle back against that 0.5° alone."""
    slope = pin.rpy.rpyToMatrix(0.0, np.radians(1.0), 0.0)
    feedback = BalanceFeedback("left", BalanceGains(), PERIOD)
    for _ in range(5):
        assert np.max(np.abs(feedback.level_correction(slope, 0.0))) < 1e-15
    tipped = slope @ pin.rpy.rpyToMatrix(0.0, np.radians(0.5), 0.0)
    pitch, roll = feedback.level_correction(tipped, 0.0)
    gain = BalanceGains().sole_level_i * PERIOD  # per period at full kicking-foot share
    assert pitch == pytest.approx(-gain * np.radians(0.5), rel=1e-9)
    assert roll == pytest.approx(0.0, abs=1e-12)


@pytest.fixture(scope="module")
def legs() -> LegKinematics:
    return LegKinematics()


def com_over_sole(posture: np.ndarray, side: str) -> np.ndarray:
    """The whole robot's COM (x, y) in ``side``'s sole frame, from pinocchio's fixed-base model
    with every joint where ``posture`` puts it."""
    model = load_pinocchio_model()
    data = model.createData()
    q = pin.neutral(model)
    for name, value in zip(joint_names(), posture, strict=True):
        q[model.joints[model.getJointId(name)].idx_q] = value
    com = center_of_mass(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    return (data.oMf[model.getFrameId(sole_frame(side))].inverse() * com)[:2]


def test_a_held_stance_has_its_zmp_under_its_com(legs) -> None:
    """At rest the ZMP is the COM's floor point: from the joints alone, with the support sole
    flat, within 0.1 mm of pinocchio's centre of mass of the whole fixed-base model."""
    stance = kick_stance()
    posture = np.array([stance[n] for n in joint_names()])
    zmp = legs.support_zmp(np.tile(posture, (20, 1)), PERIOD, "left")
    expected = com_over_sole(posture, "left")
    np.testing.assert_allclose(zmp, np.tile(expected, (20, 1)), atol=1e-4)
    # The kick stance is symmetric, the other sole 0.1 m to the right: the COM midway, 16 mm
    # ahead of the ankles.
    assert zmp[0, 1] == pytest.approx(-0.05, abs=5e-4)
    assert zmp[0, 0] == pytest.approx(0.0157, abs=5e-4)


def test_a_planned_kick_has_the_zmp_of_its_plan_from_its_joints_alone(legs) -> None:
    """The bridges have only the joints: placed on the flat support sole they give the ZMP the
    planner's multibody model gives the planned pelvis, within 1 mm over the whole kick."""
    ball = np.array([0.17, -0.05, 0.05])
    plan = plan_kick(load_primitive(default_primitive_file()), ball, PlanOptions(method="qp"))
    assert plan.kick_side == "right"  # its plan is in the left sole's frame, unmirrored
    columns = [plan.joint_names.index(n) for n in joint_names()]
    joints = plan.joint_positions[:, columns]
    dt = float(plan.times[1] - plan.times[0])
    planned, _ = CentroidalModel().zmp(dt, plan.pelvis, plan.ik_report.torso_yaw, joints)
    zmp = legs.support_zmp(joints, dt, "left")
    assert np.max(np.abs(zmp - planned)) < 1e-3
    # The swing moves the ZMP by centimetres, so the check is not of a standing robot.
    assert np.ptp(zmp[:, 0]) > 0.03


def test_the_balance_sweep_runs_its_kicks_and_counts_them() -> None:
    """docs/MODEL.md's sweep: a served kick's outcome, a refusal's reason, the summary."""
    served = run_kick("qp", (0.1725, -0.045), 0.95, Setting())
    refused = run_kick("qp", (0.185, -0.045), 1.45, Setting())
    assert served["success"] and served["cop_share_inside"] >= 0.99
    assert 1.0 < served["ball_travel"] < 3.0  # m, at 0.95 m/s
    assert "RKneePitch needs" in refused["refused"]
    table = summary([served, refused])["qp"]
    assert table == {
        "kicks": 2,
        "refused": 1,
        "served": 1,
        "success": 1,
        "fell": 0,
        "cop_share_low": 0,
        "cop_share_min": served["cop_share_inside"],
        "cop_share_median": served["cop_share_inside"],
    }
