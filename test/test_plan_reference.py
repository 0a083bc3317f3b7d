"""The planner makes the plans it made before its speed-ups, to 1e-12 (test/plan_reference.py).

Every kick type on random balls over the workspace, both feet: the joint angles, pelvis, ZMP,
momentum correction and bounds of each plan to 1e-12 (rad, m), each refusal's message as it was.
"""

from __future__ import annotations

import numpy as np
import plan_reference
import pytest
from plan_reference import FIELDS, REFERENCE, cases, plan_case, planners

CASES = cases()


@pytest.fixture(scope="module")
def built() -> dict:
    return planners()


@pytest.fixture(scope="module")
def stored() -> dict[str, np.ndarray]:
    with np.load(REFERENCE) as data:
        return {name: data[name] for name in data.files}


def test_the_reference_holds_a_plan_or_a_refusal_of_every_case(stored) -> None:
    indices = {int(name.split("/")[0]) for name in stored}
    assert indices == set(range(len(CASES)))
    refused = [name for name in stored if name.endswith("/refused")]
    # Both outcomes are pinned: most balls are planned, a too-fast knee is refused.
    assert 0 < len(refused) < len(CASES) // 2
    assert {case.kick for case in CASES} == {kick for kick, *_ in plan_reference.KICKS}


@pytest.mark.parametrize("index", range(len(CASES)), ids=lambda i: f"{CASES[i].kick}-{i}")
def test_the_planner_makes_the_reference_plan(built, stored, index: int) -> None:
    case = CASES[index]
    result = plan_case(built[case.kick], case)
    if f"{index}/refused" in stored:
        assert result == str(stored[f"{index}/refused"])
        return
    assert not isinstance(result, str), result
    for name in FIELDS:
        expected = stored[f"{index}/{name}"]
        actual = getattr(result, name)
        assert actual.shape == expected.shape, name
        np.testing.assert_allclose(actual, expected, rtol=0.0, atol=1e-12, err_msg=name)
