"""What the markers and the video draw of a plan: the support polygon and the eq. 6 bounds."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_kick.core.plan import plan_kick
from dmp_kick.core.plan_view import PlanView
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.support import signed_distance
from dmp_kick.model.nao_table import HIP_OFFSET_Y, sole_hull
from dmp_kick.resources import default_primitive_file


@pytest.fixture(scope="module", params=[(0.17, -0.05), (0.175, 0.04)], ids=["right", "left"])
def view(request: pytest.FixtureRequest) -> PlanView:
    plan = plan_kick(load_primitive(default_primitive_file()), np.array([*request.param, 0.05]))
    stamps = 5_000_000_000 + np.round(plan.times * 1e9).astype(np.int64)
    bounds = np.column_stack(
        [plan.zmp_lower[:, 0], plan.zmp_upper[:, 0], plan.zmp_lower[:, 1], plan.zmp_upper[:, 1]]
    )
    planned = plan.zmp + plan.zmp_correction  # what /planner/zmp carries
    return PlanView.from_support_frame(
        plan.kick_side, stamps, plan.foot, plan.pelvis, planned, bounds
    )


def test_the_bounds_and_the_planned_zmp_lie_in_the_drawn_support_polygon(view: PlanView) -> None:
    single = 0
    for index in range(len(view.stamps_ns)):
        polygon = view.support_polygon(index)
        assert np.all(signed_distance(view.bounds_box(index), polygon) >= -1e-9), index
        assert signed_distance(view.zmp[index : index + 1], polygon)[0] > 0.0, index
        single += len(polygon) == len(sole_hull("left"))
    # The kicking foot is in the air for part of the kick, and on the floor at both ends.
    assert 0 < single < len(view.stamps_ns) - 2
    assert len(view.support_polygon(0)) != len(sole_hull("left"))


def test_the_plan_is_drawn_where_the_support_sole_rests(view: PlanView) -> None:
    support_y = HIP_OFFSET_Y if view.kick_side == "right" else -HIP_OFFSET_Y
    lifted = int(np.argmax(view.foot[:, 2]))
    np.testing.assert_allclose(
        view.support_polygon(lifted),
        np.array(sole_hull(view.support_side)) + np.array([0, support_y]),
    )
    # The kicking foot starts at its rest position, 2 x HIP_OFFSET_Y across, in base_footprint.
    np.testing.assert_allclose(view.foot[0, :2], [0.0, -support_y], atol=1e-9)


def test_the_sample_in_force_is_the_last_one_started(view: PlanView) -> None:
    first, second = view.stamps_ns[:2]
    assert view.index(first - 1) == 0
    assert view.index(first) == 0
    assert view.index(second - 1) == 0
    assert view.index(second) == 1
    assert view.index(view.stamps_ns[-1] + 10**9) == len(view.stamps_ns) - 1


def test_arrays_of_different_lengths_are_refused() -> None:
    with pytest.raises(ValueError, match="one row per sample: 2 stamps, foot 3"):
        PlanView.from_support_frame(
            "right",
            np.arange(2),
            np.zeros((3, 3)),
            np.zeros((2, 3)),
            np.zeros((2, 3)),
            np.zeros((2, 4)),
        )
