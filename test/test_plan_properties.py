"""Property test of the planning call over random ball poses: a valid plan or a clear refusal."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.ik import KickIK
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.pelvis import METHODS
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.model.nao_table import joint_limits
from dmp_kick.resources import default_primitive_file

PRIMITIVE = load_primitive(default_primitive_file())
COM_MODEL = calibrated_com_model()[0]
IK = KickIK("right")
LIMITS = joint_limits()

coordinates = st.one_of(
    st.floats(-0.5, 0.5),
    st.sampled_from([math.nan, math.inf, -math.inf, 0.0, 1e9]),
)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(x=coordinates, y=coordinates, method=st.sampled_from(METHODS))
def test_plan_is_valid_or_refused_with_a_reason(x: float, y: float, method: str) -> None:
    try:
        plan = plan_kick(
            PRIMITIVE, np.array([x, y, 0.05]), PlanOptions(method=method), COM_MODEL, IK
        )
    except BallRefused as refusal:
        assert str(refusal)  # a reason, never an empty refusal
        return
    for array in (plan.foot, plan.pelvis, plan.zmp, plan.joint_positions):
        assert np.all(np.isfinite(array))
    if method != "none":
        assert plan.zmp_violation <= 1e-9
    for column, name in enumerate(plan.joint_names):
        lower, upper = LIMITS[name]
        assert lower <= plan.joint_positions[:, column].min()
        assert plan.joint_positions[:, column].max() <= upper


@pytest.mark.parametrize("method", ["qp", "none"])
def test_default_ball_plans_with_every_sample_inside_limits(method: str) -> None:
    plan = plan_kick(PRIMITIVE, np.array([0.165, -0.05, 0.05]), PlanOptions(method=method))
    assert plan.ik_report.reachable
    assert plan.ik_report.fk_position_error < 1e-9
