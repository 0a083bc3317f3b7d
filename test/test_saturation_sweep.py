"""The saturation sweep of docs/MODEL.md: a kick's row (the plan's effort shares, the periods
at the torque limit by servo and phase) and the counts by servo role."""

from __future__ import annotations

import pytest

from dmp_kick.core.balance import BalanceGains
from dmp_kick.report.saturation_sweep import periods_by_role, run_kick, summary


def test_a_kick_row_has_the_plan_s_torques_and_the_saturated_periods() -> None:
    row = run_kick((0.17, -0.03), 1.0, BalanceGains())
    assert row["success"] and row["kick_side"] == "right"
    shares = row["plan_effort_share"]
    # The plan holds its single-support ZMP at 0.7 of the support ankle's pitch effort
    # (PlanOptions.ankle_torque_share), plus the swing's dynamics; the kicking leg needs little.
    assert 0.7 <= shares["LAnklePitch"] < 0.8
    assert shares["RHipPitch"] < 0.5
    periods = row["saturated_periods"]
    assert sum(before + after for before, after in periods.values()) >= row[
        "servo_saturation"
    ] * row["kick_periods"]
    # docs/MODEL.md: at this distance no servo is at its limit before the strike.
    assert all(before == 0 for before, _ in periods.values())
    assert summary([row])["success"] == 1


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
