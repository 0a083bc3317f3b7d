"""A ball that moves during the kick: the core re-plan, the control law's trajectory switch, and
both over DDS with the real planner, ik and sim_bridge nodes (a fake robot follows the
commands in lock-step, as in test_sim_bridge_node.py)."""

from __future__ import annotations

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from ros_helpers import StatusProbe, ros_context, spinning, wait_for
from test_sim_bridge_node import FakeRobot

from dmp_kick.core.balance import BalanceGains, support_schedule
from dmp_kick.core.distance import load_calibration
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.kick_control import SWITCH_TOLERANCE, KickController, initial_posture
from dmp_kick.core.kick_geometry import Workspace
from dmp_kick.core.plan import KickPlanner, PlanOptions
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.replan import Replanner, ReplanRefused
from dmp_kick.core.trajectory_follow import TrajectoryRefused, nao_bounds
from dmp_kick.model.nao_table import joint, joint_names
from dmp_kick.nodes.conversions import ns_to_time, time_to_ns
from dmp_kick.nodes.ik import IKNode
from dmp_kick.nodes.planner import Planner
from dmp_kick.nodes.qos import RELIABLE_LATEST
from dmp_kick.nodes.sim_bridge import SimBridge
from dmp_kick.resources import default_calibration_file, default_primitive_file

BALL = np.array([0.17, -0.05, 0.05])
MOVED = np.array([0.165, -0.03, 0.05])  # 21 mm, inside the workspace box
DT = 0.01
NAMES = joint_names()


@pytest.fixture(scope="module")
def planner() -> KickPlanner:
    return KickPlanner(
        load_primitive(default_primitive_file()),
        PlanOptions(),
        calibration=load_calibration(default_calibration_file()),
    )


@pytest.fixture(scope="module")
def plan(planner):
    return planner.plan(BALL)


def test_the_same_ball_replans_to_the_running_foot(planner, plan) -> None:
    switch = plan.contact_index - 30
    again = Replanner(planner).replan(plan, BALL, switch)
    # The strike stepped on with its own goal is the planned one; the pelvis QP of the rest
    # alone differs from the whole kick's optimum by 0.01 mm (1e-4 rad in the joints).
    assert np.max(np.abs(again.foot - plan.foot)) < 1e-9
    assert np.array_equal(again.joint_positions[: switch + 1], plan.joint_positions[: switch + 1])
    assert np.max(np.abs(again.pelvis - plan.pelvis)) < 5e-5
    assert np.max(np.abs(again.joint_positions - plan.joint_positions)) < 5e-4


def test_a_kick_struck_off_the_edge_middle_replans_with_that_strike() -> None:
    """A slow kick near the support foot, met off the edge's middle (test_plan.py): the
    re-plan steps on with the same strike point."""
    planner = KickPlanner(
        load_primitive(default_primitive_file()),
        PlanOptions(workspace=Workspace(0.15, 0.2, -0.06, -0.01)),
        calibration=load_calibration(default_calibration_file()),
    )
    ball = np.array([0.1878, -0.0259, 0.05])
    plan = planner.plan(ball, (ball[0] + 0.5, ball[1]))
    assert plan.inward_strike
    switch = plan.contact_index - 30
    again = Replanner(planner).replan(plan, ball, switch)
    assert np.max(np.abs(again.foot - plan.foot)) < 1e-9


def test_a_moved_ball_is_met_where_it_lies_without_a_jump(planner, plan) -> None:
    switch = plan.contact_index - 20
    moved = Replanner(planner).replan(plan, MOVED, switch)
    fresh = planner.plan(MOVED, contact_speed=plan.contact_speed, aim=plan.aim)
    # The contact is where a plan for the moved ball with the running strike (its aim and
    # contact speed are kept) puts it, at the same instant, with the same velocity.
    assert moved.contact_index == plan.contact_index
    np.testing.assert_allclose(moved.contact_point, fresh.contact_point, atol=1e-6)
    np.testing.assert_allclose(
        moved.foot_velocity[moved.contact_index],
        plan.foot_velocity[plan.contact_index],
        atol=1e-6,
    )
    assert moved.contact_speed == plan.contact_speed
    # Everything up to the switch is the running plan's; the joints go on from there.
    assert np.array_equal(moved.joint_positions[: switch + 1], plan.joint_positions[: switch + 1])
    assert np.array_equal(moved.foot[: switch + 1], plan.foot[: switch + 1])
    limits = np.array([joint(n).velocity for n in moved.joint_names])
    assert np.all(np.abs(moved.joint_velocities) <= limits)
    step = np.abs(np.diff(moved.joint_positions, axis=0)) / DT
    assert np.all(step <= limits)
    assert moved.zmp_violation < 1e-6 or moved.zmp_violation <= plan.zmp_violation + 1e-6


@pytest.mark.parametrize(
    ("ball", "lead", "max_shift", "reason"),
    [
        (MOVED, 0.03, 0.05, "too late"),
        (np.array([0.17, 0.04, 0.05]), 0.3, 0.2, "asks for a left kick"),
        (np.array([0.17, -0.12, 0.05]), 0.3, 0.05, "moved 7.0 cm"),
        (np.array([0.17, -0.065, 0.05]), 0.3, 0.05, "outside the reachable workspace"),
    ],
)
def test_a_change_the_kick_cannot_serve_is_refused_with_the_reason(
    planner, plan, ball, lead, max_shift, reason
) -> None:
    switch = plan.contact_index - round(lead / DT)
    with pytest.raises(ReplanRefused, match=reason):
        Replanner(planner, max_shift=max_shift).replan(plan, ball, switch)


# --- the control law's switch -----------------------------------------------------------------


def _controller_with(plan) -> KickController:
    control = KickController(DT)
    control.begin(
        initial_posture("measured", dict(zip(NAMES, plan.joint_positions[0], strict=True)))
    )
    velocities = np.gradient(plan.joint_positions, DT, axis=0)
    control.accept(
        1,
        5_000_000_000,
        "left",
        plan.joint_names,
        plan.times.tolist(),
        plan.joint_positions.tolist(),
        velocities.tolist(),
        nao_bounds(),
        BalanceGains(),
    )
    control.start(5_000_000_000)
    return control


def _rest(plan, switch: int) -> tuple[list, list, list]:
    velocities = np.gradient(plan.joint_positions[switch:], DT, axis=0)
    return (
        plan.times[switch:].tolist(),
        plan.joint_positions[switch:].tolist(),
        velocities.tolist(),
    )


def test_the_switch_continues_the_running_trajectory_from_its_instant(planner, plan) -> None:
    switch = plan.contact_index - 20
    moved = Replanner(planner).replan(plan, MOVED, switch)
    control = _controller_with(plan)
    assert control.execution is not None and control.execution.ankle_offsets is not None
    running_offsets = control.execution.ankle_offsets.copy()
    now = 5_000_000_000 + round((switch - 5) * DT * 1e9)
    times, positions, velocities = _rest(moved, switch)
    execution = control.accept(
        2,
        5_000_000_000,
        "left",
        moved.joint_names,
        times,
        positions,
        velocities,
        nao_bounds(),
        BalanceGains(),
        now_ns=now,
    )
    assert execution.number == 2 and execution.switched_at == pytest.approx(switch * DT)
    trajectory = execution.trajectory
    columns = [moved.joint_names.index(n) for n in trajectory.joint_names]
    for k in (0, switch - 1, switch, switch + 7, len(plan.times) - 1):
        expected = (plan if k < switch else moved).joint_positions[k, columns]
        np.testing.assert_allclose(trajectory.sample(k * DT), expected, atol=1e-12)
    # The support ankle's torque feed-forward is that of the re-planned motion, as the
    # simulator's loop derives it from the re-planned plan (its weights from the plan's foot
    # heights, the bridge's from the joints), not the running plan's (3.8 mrad apart).
    weights = support_schedule(moved.foot[:, 2], DT)
    ordered = moved.joint_positions[:, [moved.joint_names.index(n) for n in NAMES]]
    expected = LegKinematics().ankle_feedforward(
        ordered, DT, "left", weights, BalanceGains().ankle_torque_ff
    )
    np.testing.assert_allclose(execution.ankle_offsets, expected, atol=1e-9)
    assert np.max(np.abs(running_offsets - expected)) > 1e-3


def test_a_switch_that_comes_too_late_or_jumps_is_refused(planner, plan) -> None:
    switch = plan.contact_index - 20
    moved = Replanner(planner).replan(plan, MOVED, switch)
    control = _controller_with(plan)
    late = 5_000_000_000 + round(switch * DT * 1e9)
    with pytest.raises(TrajectoryRefused, match="too late"):
        control.accept(
            2, 5_000_000_000, "left", moved.joint_names, *_rest(moved, switch), nao_bounds(),
            BalanceGains(), now_ns=late,
        )  # fmt: skip
    times, positions, velocities = _rest(moved, switch)
    positions[0] = list(np.array(positions[0]) + 2 * SWITCH_TOLERANCE)
    with pytest.raises(TrajectoryRefused, match="jump"):
        control.accept(
            3, 5_000_000_000, "left", moved.joint_names, times, positions, velocities,
            nao_bounds(), BalanceGains(), now_ns=late - 100_000_000,
        )  # fmt: skip
    # Refused switches leave the running trajectory as it was.
    assert control.execution is not None and control.execution.number == 1


# --- over DDS with the real nodes -------------------------------------------------------------


class Nodes:
    """planner, ik and sim_bridge in-process, a fake robot stepping them in lock-step."""

    def __init__(self, context) -> None:
        self.planner = Planner(
            context=context,
            parameter_overrides=[Parameter("max_ball_age", value=60.0)],
        )
        self.ik = IKNode(context=context)
        self.bridge = SimBridge(context=context)
        self.robot = FakeRobot(context)
        self.ball = self.robot.node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.planner_status = StatusProbe(self.robot.node, "/planner/status")

    def send_ball(self, ball: np.ndarray, stamp_ns: int) -> None:
        msg = PoseStamped()
        msg.header.frame_id = "base_footprint"
        msg.header.stamp = ns_to_time(stamp_ns)
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = map(float, ball)
        msg.pose.orientation.w = 1.0
        self.ball.publish(msg)

    def statuses(self) -> list[dict[str, str]]:
        return [
            {kv.key: kv.value for kv in s.values} | {"message": s.message}
            for s in self.robot.status
        ]


@pytest.fixture
def nodes():
    with ros_context() as context:
        made = Nodes(context)
        all_nodes = (made.planner, made.ik, made.bridge, made.robot.node)
        with spinning(context, *all_nodes):
            wait_for(lambda: made.robot.matched(made.bridge), 10, "bridge and fake robot")
            wait_for(lambda: made.ball.get_subscription_count() > 0, 10, "the planner")
            wait_for(lambda: made.planner.bridge_period == DT, 10, "the bridge's period")
            yield made
        for node in all_nodes:
            node.destroy_node()


def _kick(nodes: Nodes, moved_at: float, moved: np.ndarray) -> tuple[list, int, dict]:
    """A kick of BALL whose ball moves to ``moved`` at ``moved_at`` s after the kick's start:
    the commands from the start, the start stamp, and the planner's answer to the move."""
    robot = nodes.robot
    t0 = (nodes.planner.get_clock().now().nanoseconds // 10_000_000) * 10_000_000
    robot.step(t0)
    nodes.send_ball(BALL, t0)
    wait_for(
        lambda: any(s.get("state") == "executing" for s in nodes.statuses()),
        20,
        "the kick's trajectory at the bridge",
    )
    start = t0 + 500_000_000
    period = round(DT * 1e9)
    commands = []
    t = t0 + period
    answer: dict = {}
    while t < start + round(1.6e9):
        if t == start + round(moved_at * 1e9):
            answered = len(nodes.planner_status.history)
            nodes.send_ball(moved, t)
            wait_for(lambda n=answered: len(nodes.planner_status.history) > n, 20, "the re-plan")
            level, message, values = nodes.planner_status.history[-1]
            answer = values | {"level": level, "message": message}
            if values.get("state") == "replanned":
                wait_for(
                    lambda: any("continues" in s["message"] for s in nodes.statuses()),
                    20,
                    "the bridge's switch",
                )
        command = robot.step(t)
        if t >= start:
            commands.append(command)
        t += period
    return commands, start, answer


def _max_speed(commands: list) -> np.ndarray:
    positions = np.array([c.position for c in commands])
    return np.max(np.abs(np.diff(positions, axis=0)), axis=0) / DT


def test_over_dds_a_moved_ball_is_replanned_and_the_bridge_switches_without_a_jump(
    nodes, planner
) -> None:
    moved_at = 0.5
    commands, _, answer = _kick(nodes, moved_at, MOVED)
    assert answer["state"] == "replanned", answer
    assert answer["level"] == DiagnosticStatus.OK
    switch = round(float(answer["switch_time"]) / DT)
    assert switch == round((moved_at + 0.05) / DT)
    # The bridge executed the core's re-plan from the switch on: the kicking leg (which no
    # feedback touches) is commanded the re-planned joints at every knot.
    expected = Replanner(planner).replan(planner.plan(BALL), MOVED, switch)
    leg = [n for n in ("RHipPitch", "RKneePitch", "RAnklePitch") if n in expected.joint_names]
    for k in range(switch - 3, len(expected.times)):
        got = dict(zip(commands[k].name, commands[k].position, strict=True))
        for name in leg:
            want = expected.joint_positions[k, expected.joint_names.index(name)]
            assert got[name] == pytest.approx(want, abs=1e-9), (k, name)
    # No jump anywhere, the switch included: every joint within its speed limit.
    limits = np.array([joint(n).velocity for n in commands[0].name])
    assert np.all(_max_speed(commands) <= limits)
    assert any(s.get("state") == "done" for s in nodes.statuses())


def test_over_dds_a_move_too_late_to_serve_is_refused_and_the_kick_finishes(nodes, planner) -> None:
    plan = planner.plan(BALL)
    moved_at = (plan.contact_index - 2) * DT
    commands, start, answer = _kick(nodes, moved_at, MOVED)
    assert answer["state"] == "refused" and "too late" in answer["message"], answer
    assert not any("continues" in s["message"] for s in nodes.statuses())
    assert any(s.get("state") == "done" for s in nodes.statuses())
    for k in range(len(plan.times)):
        got = dict(zip(commands[k].name, commands[k].position, strict=True))
        want = plan.joint_positions[k, plan.joint_names.index("RKneePitch")]
        assert got["RKneePitch"] == pytest.approx(want, abs=1e-9)
    assert time_to_ns(commands[0].header.stamp) == start
