"""The saturation sweep of docs/MODEL.md: a kick's row (the plan's effort shares, the periods
at the torque limit by servo and phase) and the counts by servo role."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_kick.core.balance import BalanceGains
from dmp_kick.model.nao_table import joint
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS
from dmp_kick.report.saturation_sweep import periods_by_role, run_kick, summary, trace


def test_a_kick_row_has_the_plan_s_torques_and_the_saturated_periods() -> None:
    row = run_kick((0.17, -0.03), 1.0, BalanceGains())
    assert row["success"] and row["kick_side"] == "right"
    shares = row["plan_effort_share"]
    # The plan holds its single-support ZMP at 0.7 of the support ankle's pitch effort
    # (PlanOptions.ankle_torque_share), plus the swing's dynamics; the kicking leg needs little.
    assert 0.7 <= shares["LAnklePitch"] < 0.8
    assert shares["RHipPitch"] < 0.5
    periods = row["saturated_periods"]
    assert (
        sum(before + after for before, after in periods.values())
        >= row["servo_saturation"] * row["kick_periods"]
    )
    # docs/MODEL.md: at this distance no servo is at its limit before the strike, and none
    # through a whole control period.
    assert all(before == 0 for before, _ in periods.values())
    assert row["held_periods"] == {} and row["held_saturation"] == 0.0
    assert summary([row])["success"] == 1


def test_a_trace_splits_the_support_ankle_s_target_and_torque() -> None:
    """In single support the plan needs about 2 N m of the support ankle (its ZMP held at 0.7
    of the effort), and the feed-forward adds ``ankle_torque_ff`` of that (its ZMP's torque, a
    few per cent above RNEA's: it leaves out the floor's shear force times the ankle's height)
    over kp."""
    rows = trace((0.17, -0.03), 1.0, "LAnklePitch", BalanceGains())
    single = [r for r in rows if r["weight"] >= 1.0]
    assert len(single) > 70  # of about 150 periods: 0.7 s on one foot
    planned = np.median([r["planned_torque"] for r in single])
    assert planned == pytest.approx(0.7 * joint("LAnklePitch").effort, rel=0.1)
    kp = DEFAULT_SIM_PARAMETERS.kp(joint("LAnklePitch"))
    ratio = np.median([r["feedforward"] for r in single]) * kp / planned
    share = BalanceGains().ankle_torque_ff
    assert share < ratio < 1.12 * share


def test_periods_are_counted_by_role_and_phase() -> None:
    rows = [
        {"kick_side": "right", "saturated_periods": {"LAnklePitch": [3, 1], "RHipPitch": [0, 4]}},
        {"kick_side": "left", "saturated_periods": {"RAnklePitch": [2, 0]}},
        {"refused": "too far"},
    ]
    counts = periods_by_role(rows)
    assert counts[("support AnklePitch", "before")] == 5
    assert counts[("support AnklePitch", "after")] == 1
    assert counts[("kicking HipPitch", "after")] == 4
    assert counts[("kicking HipPitch", "before")] == 0
    assert sum(counts.values()) == pytest.approx(10)
