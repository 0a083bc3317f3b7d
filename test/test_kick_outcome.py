"""kick_outcome's rules on a hand-made record: the numbers it reads and the success rule."""

from __future__ import annotations

import numpy as np
import pytest

from dmp_kick.bag.kick_analysis import KickReference
from dmp_kick.core.kick_geometry import support_to_footprint
from dmp_kick.sim.kick_run import KickRecord, kick_outcome

CONTACT = np.array([0.17, -0.1, 0.02])  # right-kick support frame


def standing_record(periods: int, saturated: list[frozenset[str]]) -> KickRecord:
    """A kick of ``periods`` periods on the left foot (CoP under its centre), the right sole
    lifted through the contact point, the ball rolled 1 m straight ahead."""
    contact = support_to_footprint(CONTACT, "right")
    lifted = contact + np.array([0.0, 0.0, 0.05])
    record = KickRecord()
    for k in range(periods):
        record.times.append(0.01 * k)
        record.cop.append(np.array([0.0, 0.05]))
        record.kick_foot_down.append(k < 10 or k >= periods - 10)
        record.torso_up.append(1.0)
        record.sole_tilt.append(0.0)
        record.kick_sole.append(contact if k == periods // 2 else lifted)
        record.ball.append(np.array([contact[0] + 0.03 + (k > periods // 2), contact[1], 0.05]))
        record.saturated.append(saturated[k])
    record.kick_end_index = periods
    return record


def test_the_servo_longest_at_its_limit_and_its_share_of_the_kick() -> None:
    periods = 100
    saturated = [frozenset()] * periods
    for k in range(20, 50):
        saturated[k] = frozenset({"LAnklePitch"})
    for k in range(40, 60):
        saturated[k] = saturated[k] | {"LHipPitch"}
    outcome = kick_outcome(standing_record(periods, saturated), KickReference("right", CONTACT))
    assert outcome.saturated_servo == "LAnklePitch"
    assert outcome.servo_saturation == pytest.approx(0.30)
    assert outcome.foot_ball_error == pytest.approx(0.0, abs=1e-12)
    assert outcome.ball_travel == pytest.approx(1.0)
    assert outcome.cop_share_inside == 1.0 and outcome.single_support_samples == 80
    # Saturation is reported, not part of the success rule.
    assert outcome.success


def test_no_servo_at_its_limit() -> None:
    outcome = kick_outcome(standing_record(50, [frozenset()] * 50), KickReference("right", CONTACT))
    assert outcome.saturated_servo == "" and outcome.servo_saturation == 0.0
