"""KickPlanner: the foot meets the ball where and how it is asked, the pelvis keeps the model ZMP
in, the power kick's limits, the CLI prints it."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.distance import load_calibration
from dmp_kick.core.ik import KickIK
from dmp_kick.core.kick_geometry import (
    BallRefused,
    Workspace,
    foot_overlap,
    inward_strike_offset,
    least_sole_clearance,
    sole_clearance,
    strike_geometry,
)
from dmp_kick.core.plan import (
    INWARD_FOLLOW_THROUGHS,
    JointSpeedExceeded,
    KickPlanner,
    KickUnreachable,
    PlanOptions,
    TargetRefused,
    plan_foot,
    plan_kick,
)
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.rotations import cross, quaternion_to_matrix
from dmp_kick.core.support import signed_distance
from dmp_kick.model import load_pinocchio_model
from dmp_kick.model.nao_table import BALL_RADIUS, HIP_OFFSET_Y, joint, sole_hull
from dmp_kick.model.shapes import FOOT_SHELL_HEIGHT
from dmp_kick.resources import default_calibration_file, default_primitive_file

PRIMITIVE = load_primitive(default_primitive_file())
CALIBRATION = load_calibration(default_calibration_file())
BALLS = [(0.165, -0.05), (0.18, -0.035), (0.17, -0.06), (0.165, 0.05), (0.175, 0.04)]


def strike_point_by_kinematics(plan, strike_point: np.ndarray) -> np.ndarray:
    """The strike point's path (T,3) in the executing support frame from the planned joint
    angles through the robot model (pinocchio), not from the DMPs."""
    model = load_pinocchio_model()
    data = model.createData()
    ik = KickIK("right")
    support = "l_sole" if plan.kick_side == "right" else "r_sole"
    kicking = "r_sole" if plan.kick_side == "right" else "l_sole"
    point = strike_point * ([1.0, 1.0, 1.0] if plan.kick_side == "right" else [1.0, -1.0, 1.0])
    path = []
    for row in plan.joint_positions:
        pin.framesForwardKinematics(model, data, ik.to_configuration(row))
        sole = data.oMf[model.getFrameId(support)].inverse() * data.oMf[model.getFrameId(kicking)]
        path.append(sole.act(point))
    return np.array(path)


@pytest.mark.parametrize(
    ("ball", "distance", "direction"),
    [
        ((0.17, -0.05), 1.0, 0.0),
        ((0.165, -0.035), 4.0, 0.0),
        ((0.175, 0.04), 2.5, 0.0),
        ((0.17, -0.09), 2.0, -20.0),
        ((0.17, -0.03), 2.0, 20.0),
    ],
)
def test_the_strike_meets_the_ball_at_the_planned_velocity(ball, distance, direction) -> None:
    """Issue 12's unit test: the strike point passes the ball's contact point within 1 mm and
    at the commanded contact velocity within 3 % in speed and 2° in direction, checked through
    the planned joint angles and the robot's kinematics, not the DMPs' rollout."""
    options = PlanOptions(workspace=PlanOptions().workspace.__class__(0.1, 0.25, -0.12, 0.0))
    planner = KickPlanner(PRIMITIVE, options, calibration=CALIBRATION)
    heading = np.radians(direction)
    target = np.array(ball) + distance * np.array([np.cos(heading), np.sin(heading)])
    plan = planner.plan(np.array([*ball, BALL_RADIUS]), target)
    right = plan.kick_side == "right"
    # The strike the calibration's laws choose for this distance and direction, as a right kick
    # sees it: the edge struck along the aim, at the speed.
    place = (ball[0], ball[1] if right else -ball[1])
    aim, planned_speed = CALIBRATION.strike_for(distance, heading if right else -heading, place)
    strike = strike_geometry(aim, options.strike_height, options.swing_share)
    path = strike_point_by_kinematics(plan, strike.strike_point)
    k, dt = plan.contact_index, options.dt
    ball_in_support = np.array([ball[0], ball[1] - (0.05 if right else -0.05)])
    struck = aim if right else -aim
    normal = np.array([np.cos(struck), np.sin(struck), 0.0])
    contact = np.append(ball_in_support, BALL_RADIUS) - BALL_RADIUS * normal
    assert np.linalg.norm(path[k] - contact) < 1e-3
    velocity = (path[k + 1] - path[k - 1]) / (2 * dt)  # central difference of the kinematics
    wanted = plan.contact_velocity
    speed = np.hypot(*wanted[:2])
    assert abs(np.hypot(*velocity[:2]) - speed) < 0.03 * speed
    cosine = velocity[:2] @ wanted[:2] / (np.hypot(*velocity[:2]) * speed)
    assert np.degrees(np.arccos(min(cosine, 1.0))) < 2.0
    assert speed == pytest.approx(planned_speed, rel=1e-9)
    # The laws send the ball to the target.
    assert plan.predicted_rest == pytest.approx(target, abs=1e-6)


def test_the_power_kick_is_fast_and_within_the_motors() -> None:
    """Issue 12: from the start of the weight shift to both soles flat and the weight back
    in <= 1.5 s, every joint within its V6 speed at the fastest calibrated speed."""
    planner = KickPlanner(PRIMITIVE, calibration=CALIBRATION)
    plan = planner.plan(np.array([0.17, -0.05, BALL_RADIUS]), contact_speed=CALIBRATION.max_speed)
    assert CALIBRATION.max_speed >= 1.4
    assert plan.times[-1] <= 1.5
    limits = np.array([joint(name).velocity for name in plan.joint_names])
    assert np.abs(plan.joint_velocities).max(axis=0) == pytest.approx(
        np.minimum(np.abs(plan.joint_velocities).max(axis=0), limits)
    )
    # Both soles flat and the pelvis back at rest at the end.
    assert plan.foot[-1] == pytest.approx([0.0, -0.1, 0.0], abs=1e-3)
    assert np.abs(plan.pelvis[-1, :2] - plan.pelvis_pattern[-1, :2]).max() < 0.01


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("zmp_margin", -0.001, "zmp_margin must be non-negative"),
        ("support_transition", -0.1, "support_transition must be >= 0"),
        ("landing_margin", -0.001, "landing_margin must be >= 0"),
        ("time_scale", 5.0, "time_scale must be within 0.25 .. 4"),
        ("joint_speed_slack", 0.5, "joint_speed_slack must be within 0 .. 0.5"),
    ],
)
def test_plan_options_refuse_values_out_of_range(field, value, message) -> None:
    with pytest.raises(ValueError, match=message):
        PlanOptions(**{field: value})


@pytest.mark.parametrize(
    ("target", "message"),
    [
        ((np.nan, 0.0), "target is not a finite point"),
        ((9.0, -0.05), "distance 8.83 m is outside the calibrated 0."),
        ((0.2, -0.05), "distance 0.03 m is outside the calibrated 0."),
        ((1.0, 1.5), "beyond the ±45° the kick serves"),
    ],
)
def test_targets_beyond_the_kick_are_refused_by_name(target, message) -> None:
    planner = KickPlanner(PRIMITIVE, calibration=CALIBRATION)
    with pytest.raises(TargetRefused, match=message):
        planner.plan(np.array([0.17, -0.05, BALL_RADIUS]), np.array(target))


def test_a_direction_beyond_the_calibrated_aims_is_refused_by_them() -> None:
    # Allowed 60°, a target 55° outward is beyond the calibrated directions (-4x° there).
    planner = KickPlanner(
        PRIMITIVE, PlanOptions(max_direction=np.radians(60.0)), calibration=CALIBRATION
    )
    target = np.array([0.17, -0.05]) + 1.5 * np.array([np.cos(-0.96), np.sin(-0.96)])
    with pytest.raises(
        TargetRefused, match=r"direction -55.0° is outside the calibrated -4\d\.\d°"
    ):
        planner.plan(np.array([0.17, -0.05, BALL_RADIUS]), target)


def test_without_a_calibration_a_target_is_refused_and_a_ball_is_kicked_as_shown() -> None:
    planner = KickPlanner(PRIMITIVE)
    with pytest.raises(TargetRefused, match="no distance calibration"):
        planner.plan(np.array([0.17, -0.05, BALL_RADIUS]), np.array([2.0, -0.05]))
    plan = planner.plan(np.array([0.17, -0.05, BALL_RADIUS]))
    assert plan.contact_speed == pytest.approx(1.52, abs=0.02)  # the demonstrated speed
    assert np.all(np.isnan(plan.predicted_rest))


@pytest.mark.parametrize("ball", BALLS)
def test_qp_keeps_the_model_zmp_in_and_the_demonstrated_pelvis_does_not(ball) -> None:
    qp = plan_kick(
        PRIMITIVE, np.array([*ball, 0.05]), PlanOptions(method="qp"), calibration=CALIBRATION
    )
    demo = plan_kick(
        PRIMITIVE, np.array([*ball, 0.05]), PlanOptions(method="none"), calibration=CALIBRATION
    )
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
    # Without the momentum correction's second pelvis plan, which moves the pelvis for another
    # reason (centroidal.py).
    plain = plan_kick(
        PRIMITIVE,
        ball,
        PlanOptions(com_correction=False, momentum_correction_iterations=0),
        calibration=CALIBRATION,
    )
    corrected = plan_kick(
        PRIMITIVE,
        ball,
        PlanOptions(com_correction=True, momentum_correction_iterations=0),
        calibration=CALIBRATION,
    )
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


def test_the_sole_clearance_is_the_gap_between_the_outlines() -> None:
    inner = np.array(sole_hull("right"))[:, 1].max()  # = -(the left sole's inner edge)
    # At rest, touching, and 5 mm into the support sole (a negative gap: the overlap's depth).
    feet = np.array([[0.0, -0.1, 0.0], [0.0, -2 * inner, 0.0], [0.0, 0.005 - 2 * inner, 0.0]])
    gap = sole_clearance(feet, np.zeros(3))
    np.testing.assert_allclose(gap[:2], [0.1 - 2 * inner, 0.0], atol=1e-12)
    assert -0.005 <= gap[2] < -0.004
    # Turned toe-in about its ankle, the sole's inner toe comes nearer the support foot.
    turned = sole_clearance(np.array([[0.0, -0.1, 0.0]] * 2), np.radians([5.0, 10.0]))
    assert gap[0] > turned[0] > turned[1]


def test_the_least_sole_clearance_is_the_least_gap_and_its_first_sample() -> None:
    rng = np.random.default_rng(5)
    for trial in range(300):
        count = int(rng.integers(1, 150))
        if trial % 3 == 0:  # scattered over and around the support sole: overlaps and gaps
            foot = np.column_stack(
                [rng.uniform(-0.2, 0.2, count), rng.uniform(-0.2, 0.05, count), np.zeros(count)]
            )
            yaw = rng.uniform(-1.0, 1.0, count)
        elif trial % 3 == 1:  # a swing past the support foot
            s = np.linspace(0.0, 1.0, count)
            lateral = 0.08 * rng.uniform() * np.sin(np.pi * s)
            foot = np.column_stack([0.3 * s - 0.1, lateral - 0.1, np.zeros(count)])
            yaw = rng.uniform(-0.5, 0.5) * np.sin(np.pi * s)
        else:  # one pose held: every sample ties
            foot = np.tile([0.0, rng.uniform(-0.15, -0.08), 0.0], (count, 1))
            yaw = np.full(count, rng.uniform(-0.3, 0.3))
        gaps = sole_clearance(foot, yaw)
        nearest = int(np.argmin(gaps))
        assert least_sole_clearance(foot, yaw) == (nearest, float(gaps[nearest]))


def test_a_kick_whose_sole_would_strike_the_support_foot_is_refused_by_name() -> None:
    wide = Workspace(0.15, 0.2, -0.06, -0.01)
    planner = KickPlanner(PRIMITIVE, PlanOptions(workspace=wide), calibration=CALIBRATION)
    planner.plan(np.array([0.18, -0.04, BALL_RADIUS]))
    with pytest.raises(KickUnreachable, match=r"kicking sole would overlap by [0-9.]+ mm the supp"):
        planner.plan(np.array([0.18, -0.02, BALL_RADIUS]))
    # Allowed to overlap by 1 cm, the same kick is planned.
    overlapping = PlanOptions(workspace=wide, sole_clearance=-0.01)
    KickPlanner(PRIMITIVE, overlapping, calibration=CALIBRATION, warm_up=False).plan(
        np.array([0.18, -0.02, BALL_RADIUS])
    )


def test_an_inward_kick_follows_through_straight_ahead_past_the_support_foot() -> None:
    """From in front of the support foot towards +45° (inward): followed through along the
    strike, the sole would sweep 5.1 mm into the support foot 70 ms after contact; the planner
    then follows through straight ahead, which passes, or further away from the support foot
    where that does not. Where the strike's own follow-through passes (an outward kick), it is
    kept."""
    wide = Workspace(0.12, 0.24, -0.12, 0.12)
    options = PlanOptions(kick_foot="right", workspace=wide, max_direction=math.radians(60.0))
    planner = KickPlanner(PRIMITIVE, options, calibration=CALIBRATION)

    def feet(ball: tuple[float, float], degrees: float):
        """The planned foot, checked against plan_foot, and the strike-long follow-through."""
        position = np.array([*ball, BALL_RADIUS])
        turn = math.radians(degrees)
        target = (ball[0] + math.cos(turn), ball[1] + math.sin(turn))
        plan = planner.plan(position, target=target)  # planned, not refused
        request = planner.request(position, target)
        strike = strike_geometry(request.aim, options.strike_height, options.swing_share)
        common = (PRIMITIVE, request.ball_in_support, strike, request.contact_speed, 0.01, 1.0)
        foot = plan_foot(*common, plan.follow_through)
        np.testing.assert_allclose(foot.position, plan.foot, atol=1e-12)
        return foot, plan_foot(*common), strike

    def least_gap(foot) -> float:
        rotation = quaternion_to_matrix(foot.orientation)
        gaps = sole_clearance(foot.position, np.arctan2(rotation[:, 1, 0], rotation[:, 0, 0]))
        return float(np.min(gaps[foot.position[:, 2] < FOOT_SHELL_HEIGHT]))

    inward, along, strike = feet((0.16, 0.02), 45.0)
    assert strike.swing_direction > 0.0
    assert least_gap(along) < -0.004  # 5.1 mm into the support foot
    assert least_gap(inward) >= 0.0
    np.testing.assert_allclose(inward.settings.retract_frame, np.eye(3), atol=1e-12)
    outward, along, _ = feet((0.16, -0.11), -30.0)
    np.testing.assert_array_equal(outward.position, along.position)
    np.testing.assert_allclose(outward.settings.retract_frame, outward.settings.frame, atol=1e-12)
    # Nearer the support foot, straight ahead still sweeps into it: the planner follows through
    # 0.2 rad away from it; each turn further away clears it by more.
    position = np.array([0.165, 0.022, BALL_RADIUS])
    target = (position[0] + math.cos(math.radians(45)), position[1] + math.sin(math.radians(45)))
    assert planner.plan(position, target=target).follow_through == INWARD_FOLLOW_THROUGHS[1]
    request = planner.request(position, target)
    strike = strike_geometry(request.aim, options.strike_height, options.swing_share)
    common = (PRIMITIVE, request.ball_in_support, strike, request.contact_speed, 0.01, 1.0)
    assert least_gap(plan_foot(*common)) < 0.0
    gaps = [least_gap(plan_foot(*common, turn)) for turn in INWARD_FOLLOW_THROUGHS]
    assert gaps[0] < 0.0 <= gaps[1] < gaps[2]


def test_a_slow_kick_that_would_graze_the_support_foot_meets_the_ball_off_the_edge_middle():
    """A 0.5 m kick of a ball in front of the support foot's inner edge: met with the middle of
    the straight front edge, the sole grazes the support foot at the strike; met 3.4 mm from
    the middle towards the inner side (the same edge, so the same direction), it clears it,
    and the strike point still passes the contact point, checked through the kinematics."""
    wide = PlanOptions(workspace=Workspace(0.15, 0.2, -0.06, -0.01))
    planner = KickPlanner(PRIMITIVE, wide, calibration=CALIBRATION)
    ball = np.array([0.1878, -0.0259, BALL_RADIUS])
    target = (ball[0] + 0.5, ball[1])
    plan = planner.plan(ball, target)
    assert plan.inward_strike and plan.kick_side == "right"
    request = planner.request(ball, target)
    options = planner.options
    middle, inward = (
        strike_geometry(request.aim, options.strike_height, options.swing_share, inward=inward)
        for inward in (False, True)
    )
    assert inward.edge == middle.edge and inward.foot_yaw == middle.foot_yaw
    shift = inward.strike_point - middle.strike_point
    assert np.linalg.norm(shift) == pytest.approx(inward_strike_offset(0.5 * 0.0189), abs=2e-4)
    assert shift[1] > 0.003  # towards the support foot: the kicking sole 3.4 mm farther out

    def least_gap(strike) -> float:
        foot = plan_foot(
            PRIMITIVE, request.ball_in_support, strike, request.contact_speed, 0.01, 1.0
        )
        rotation = quaternion_to_matrix(foot.orientation)
        gaps = sole_clearance(foot.position, np.arctan2(rotation[:, 1, 0], rotation[:, 0, 0]))
        return float(np.min(gaps[foot.position[:, 2] < FOOT_SHELL_HEIGHT]))

    assert -0.002 < least_gap(middle) < 0.0
    assert least_gap(inward) > 0.0015
    path = strike_point_by_kinematics(plan, inward.strike_point)
    normal = np.array([np.cos(request.aim), np.sin(request.aim), 0.0])
    contact = request.ball_in_support - BALL_RADIUS * normal
    assert np.linalg.norm(path[plan.contact_index] - contact) < 1e-3
    # The 2 m kick of the same ball, struck with a more turned sole, passes with the middle.
    assert not planner.plan(ball, (ball[0] + 2.0, ball[1])).inward_strike


def test_a_kick_a_little_too_fast_for_the_knee_is_struck_as_fast_as_the_knee_allows() -> None:
    """The far grid ball that ``paper-nearest`` refused for 2 m (its kicking knee at 6.99 of
    6.96 rad/s): struck a little slower, every joint within its speed limit, the predicted
    rest within the 5 % slack short of the 2 m asked; without the slack, refused by the knee."""
    ball = np.array([0.1945, -0.0308, BALL_RADIUS])
    wide = Workspace(0.15, 0.2, -0.06, -0.025)
    strict = KickPlanner(
        PRIMITIVE,
        PlanOptions(method="paper-nearest", workspace=wide, joint_speed_slack=0.0),
        calibration=CALIBRATION,
    )
    with pytest.raises(JointSpeedExceeded, match=r"RKneePitch needs 6\.9[7-9] rad/s") as refused:
        strict.plan(ball)
    planner = KickPlanner(
        PRIMITIVE, PlanOptions(method="paper-nearest", workspace=wide), calibration=CALIBRATION
    )
    plan = planner.plan(ball)
    asked = planner.request(ball).contact_speed
    assert plan.speed_limited_by == "RKneePitch"
    ratio = refused.value.excess.limit / refused.value.excess.needed
    assert ratio * asked > plan.contact_speed > 0.97 * asked
    limits = np.array([joint(name).velocity for name in plan.joint_names])
    assert np.all(np.abs(plan.joint_velocities) <= limits)
    distance = float(np.hypot(*(plan.predicted_rest - ball[:2])))
    assert 0.95 * 2.0 <= distance < 2.0
    # A ball the kick serves as fast as asked is not slowed.
    assert planner.plan(np.array([0.17, -0.05, BALL_RADIUS])).speed_limited_by is None


def test_a_kick_too_fast_for_the_knee_beyond_the_slack_or_at_a_fixed_speed_is_refused() -> None:
    """A ball 4.5 mm further in needs the knee 2 % beyond its limit: within its speed limit the
    2 m kick would rest 5.7 % short, beyond the 5 % slack, so it is refused by the knee; a
    10 % slack serves it. A contact speed fixed by hand is never slowed."""
    ball = np.array([0.1945, -0.0353, BALL_RADIUS])
    wide = Workspace(0.15, 0.2, -0.06, -0.025)

    def planner(slack: float) -> KickPlanner:
        options = PlanOptions(method="paper-nearest", workspace=wide, joint_speed_slack=slack)
        return KickPlanner(PRIMITIVE, options, calibration=CALIBRATION)

    with pytest.raises(JointSpeedExceeded, match=r"RKneePitch needs 7\.0[0-9] rad/s"):
        planner(0.05).plan(ball)
    looser = planner(0.1)
    plan = looser.plan(ball)
    assert plan.speed_limited_by == "RKneePitch"
    assert 1.8 < float(np.hypot(*(plan.predicted_rest - ball[:2]))) < 0.95 * 2.0
    asked = looser.request(ball).contact_speed
    with pytest.raises(JointSpeedExceeded, match="RKneePitch"):
        looser.plan(ball, contact_speed=asked)


def test_a_ball_overlaps_a_resting_foot_where_its_centre_is_nearer_the_outline_than_its_radius():
    """foot_overlap (the compiled single-point depth) against the general signed distance to
    both resting soles, on 2000 random ball centres around the feet, with and without margin."""
    rng = np.random.default_rng(7)
    centres = np.column_stack([rng.uniform(-0.08, 0.2, 2000), rng.uniform(-0.15, 0.15, 2000)])
    support_sole = np.array(sole_hull("left")) + np.array([0.0, HIP_OFFSET_Y])
    kicking_sole = np.array(sole_hull("right")) - np.array([0.0, HIP_OFFSET_Y])
    clearance = -np.maximum(
        signed_distance(centres, support_sole), signed_distance(centres, kicking_sole)
    )
    for margin in (0.0, 0.01):
        overlapping = [foot_overlap(centre, "right", margin) is not None for centre in centres]
        np.testing.assert_array_equal(overlapping, clearance < BALL_RADIUS + margin)
    assert 200 < sum(overlapping) < 1800  # both outcomes are tried


def test_a_ball_on_the_resting_kicking_toe_is_refused_and_one_clear_of_it_planned() -> None:
    # The right toe reaches 99.4 mm ahead of the sole frame: a ball centre nearer than its
    # radius lies in the foot (test_world shows the foot pushing such a ball away).
    wide = Workspace(0.12, 0.24, -0.12, 0.12)
    planner = KickPlanner(PRIMITIVE, PlanOptions(workspace=wide), calibration=CALIBRATION)
    with pytest.raises(BallRefused, match=r"overlaps the kicking foot \(right sole\).*47\.4 mm"):
        planner.plan(np.array([0.1465, -0.053, BALL_RADIUS]))
    with pytest.raises(BallRefused, match=r"overlaps the kicking foot \(left sole\)"):
        planner.plan(np.array([0.1465, 0.053, BALL_RADIUS]))
    plan = planner.plan(np.array([0.150, -0.050, BALL_RADIUS]))
    assert plan.contact_speed > 0.0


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
        (("--ball", "0.9", "0.0"), "out of reach: outside the mapped x"),
        (("--ball", "nan", "-0.05"), "not finite"),
        (("--ball", "0.165", "-0.05", "--primitive", "/nonexistent.yaml"), "does not exist"),
    ],
)
def test_cli_plan_bad_input_exits_2_with_a_clear_message(args, message) -> None:
    result = run_cli("plan", *args)
    assert result.returncode == 2
    assert message in result.stderr and result.stderr.startswith("dmp-kick plan:")


def test_the_cross_product_is_numpys_to_the_bit() -> None:
    rng = np.random.default_rng(3)
    for a, b in rng.normal(size=(200, 2, 3)) * rng.uniform(1e-3, 1e3, size=(200, 2, 1)):
        assert np.array_equal(cross(a, b), np.cross(a, b))
    with pytest.raises(ValueError):
        cross(np.ones(4), np.ones(3))
