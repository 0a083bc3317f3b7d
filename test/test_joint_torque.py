"""Inverse dynamics with the support sole fixed (core/joint_torque.py): statics of a held
stance, the ZMP of a planned kick against the centroidal model's, the plan's torques against
the servos' limits, the coupled HipYawPitch servo."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.core.balance import support_schedule
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.joint_torque import SupportDynamics, effort_share
from dmp_kick.core.kick_control import kick_stance
from dmp_kick.core.plan import KickPlan, PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.model import center_of_mass, load_pinocchio_model
from dmp_kick.model.nao_table import joint, joint_names, sole_frame, total_mass
from dmp_kick.model.servo import GRAVITY
from dmp_kick.resources import default_primitive_file

PERIOD = 0.01
NAMES = joint_names()


@pytest.fixture(scope="module")
def dynamics() -> SupportDynamics:
    return SupportDynamics()


@pytest.fixture(scope="module")
def plan() -> KickPlan:
    """The default ball's kick at the demonstrated contact speed (1.52 m/s, no calibration)."""
    return plan_kick(
        load_primitive(default_primitive_file()), np.array([0.17, -0.05, 0.05]), PlanOptions()
    )


def _joints(plan: KickPlan) -> np.ndarray:
    return plan.joint_positions[:, [plan.joint_names.index(n) for n in NAMES]]


def test_a_held_stance_on_one_sole_presses_its_weight_under_its_com(dynamics) -> None:
    """At rest the floor carries the robot's weight at the COM's floor point, and the support
    ankle's pitch torque is that of the weight above it about the ankle."""
    stance = kick_stance()
    posture = np.array([stance[n] for n in NAMES])
    result = dynamics.torques(np.tile(posture, (5, 1)), PERIOD, "left")
    model = load_pinocchio_model()
    data = model.createData()
    q = pin.neutral(model)
    for name, value in zip(NAMES, posture, strict=True):
        q[model.joints[model.getJointId(name)].idx_q] = value
    com = center_of_mass(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    sole = data.oMf[model.getFrameId(sole_frame("left"))]
    weight = total_mass() * GRAVITY
    np.testing.assert_allclose(result.wrench[:, :3], [[0.0, 0.0, weight]] * 5, atol=1e-9)
    np.testing.assert_allclose(
        result.pressure_center, np.tile((sole.inverse() * com)[:2], (5, 1)), atol=1e-9
    )
    # The COM 15.7 mm ahead of the ankle (test_balance): about m g times that, less the foot's
    # share of the weight below the ankle.
    pitch = result.joints[0, NAMES.index("LAnklePitch")]
    assert 0.9 * weight * 0.0157 < pitch < weight * 0.0157


def test_a_planned_kick_presses_where_its_multibody_zmp_is(dynamics, plan) -> None:
    """RNEA's floor wrench and the centroidal momentum's ZMP are two computations of the same
    motion: their centres of pressure agree within 1 mm over the whole kick."""
    joints = _joints(plan)
    result = dynamics.torques(joints, PERIOD, "left")
    zmp = LegKinematics().support_zmp(joints, PERIOD, "left")
    assert np.max(np.abs(result.pressure_center - zmp)) < 1e-3
    assert np.ptp(zmp[:, 0]) > 0.03  # the swing moves it by centimetres


def test_the_plan_asks_the_servos_for_less_than_they_give_but_the_support_hip_roll(
    dynamics, plan
) -> None:
    """docs/MODEL.md: in single support the plan needs at most 0.9 of a leg servo's effort
    (the support hip pitch and ankle pitch of this 1.5 m/s kick), the kicking leg at most 0.75;
    only the support hip roll is asked 1.1 of it, with the arms where the plan holds them
    (the feedback's arm counterbalance takes that off in execution)."""
    result = dynamics.torques(_joints(plan), PERIOD, "left")
    single = support_schedule(plan.foot[:, 2], PERIOD) >= 1.0
    share = dict(zip(NAMES, effort_share(result.joints)[single].max(axis=0), strict=True))
    print({n: round(float(s), 2) for n, s in share.items() if s > 0.3})
    assert 1.05 < share["LHipRoll"] < 1.2
    assert max(share[n] for n in ("LHipPitch", "LAnklePitch")) == pytest.approx(0.9, abs=0.05)
    assert max(s for n, s in share.items() if n[0] == "R" and n != "RHipYawPitch") < 0.75
    assert max(s for n, s in share.items() if n not in ("LHipRoll",)) < 0.95


def test_the_hip_yaw_pitch_pair_is_one_servo() -> None:
    torques = np.zeros((1, len(NAMES)))
    torques[0, NAMES.index("LHipYawPitch")] = 1.0
    torques[0, NAMES.index("RHipYawPitch")] = 0.5
    share = effort_share(torques)
    limit = joint("LHipYawPitch").effort
    assert share[0, NAMES.index("LHipYawPitch")] == pytest.approx(1.5 / limit)
    assert share[0, NAMES.index("RHipYawPitch")] == pytest.approx(1.5 / limit)
