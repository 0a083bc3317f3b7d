"""Node `sim_bridge` in-process against a fake robot: the test publishes /joint_states and
/sim/torso_pose at chosen stamps and checks every /joint_commands message the bridge sends."""

import itertools
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from builtin_interfaces.msg import Duration
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import Pose, PoseStamped, Quaternion
from rclpy.constants import S_TO_NS
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from ros_helpers import LATCHED, ros_context, spinning, wait_for
from rosgraph_msgs.msg import Clock
from scipy.interpolate import CubicHermiteSpline
from sensor_msgs.msg import JointState
from std_msgs.msg import Header
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dmp_kick.model.nao_table import joint, joint_limits, joint_names
from dmp_kick.nodes.conversions import ns_to_time as stamp
from dmp_kick.nodes.conversions import time_to_ns as stamp_ns
from dmp_kick.nodes.qos import RELIABLE_10
from dmp_kick.nodes.sim import Sim, kick_stance
from dmp_kick.nodes.sim_bridge import SimBridge

MS = 1_000_000
STANCE = kick_stance()
NAMES = joint_names()
LIMITS = joint_limits()
TILT = 0.05  # rad, the fake torso leans forward by this much about y


def trajectory(names, points, frame="l_sole", start_ns=0, velocities=None) -> JointTrajectory:
    """``points``: (time s, positions); ``velocities``: one row per point or None."""
    message = JointTrajectory(
        header=Header(stamp=stamp(start_ns), frame_id=frame), joint_names=list(names)
    )
    for k, (t, positions) in enumerate(points):
        ns = round(t * S_TO_NS)
        message.points.append(
            JointTrajectoryPoint(
                positions=list(positions),
                velocities=[] if velocities is None else list(velocities[k]),
                time_from_start=Duration(sec=ns // S_TO_NS, nanosec=ns % S_TO_NS),
            )
        )
    return message


def torso_rotation_quaternion(pitch: float) -> Quaternion:
    return Quaternion(x=0.0, y=math.sin(pitch / 2), z=0.0, w=math.cos(pitch / 2))


class FakeRobot:
    """Publishes states at chosen stamps; records the bridge's commands and statuses."""

    def __init__(self, context) -> None:
        self.node = Node("fake_robot", context=context)
        self.states = self.node.create_publisher(JointState, "/joint_states", RELIABLE_10)
        self.torso = self.node.create_publisher(PoseStamped, "/sim/torso_pose", RELIABLE_10)
        self.trajectory = self.node.create_publisher(
            JointTrajectory, "/kick/joint_trajectory", LATCHED
        )
        self.commands: list[JointState] = []
        self.status: list[DiagnosticStatus] = []
        self.node.create_subscription(
            JointState, "/joint_commands", self.commands.append, RELIABLE_10
        )
        self.node.create_subscription(
            DiagnosticStatus, "/sim_bridge/status", self.status.append, RELIABLE_10
        )
        self.measured = dict(STANCE)
        self.pitch = 0.0

    def matched(self, bridge: SimBridge) -> bool:
        return (
            bridge.count_publishers("/joint_states") >= 1
            and bridge.count_publishers("/sim/torso_pose") >= 1
            and bridge.count_publishers("/kick/joint_trajectory") >= 1
            and self.node.count_publishers("/joint_commands") >= 1
            and self.node.count_publishers("/sim_bridge/status") >= 1
        )

    def publish_state(self, ns: int) -> None:
        header = Header(stamp=stamp(ns), frame_id="base_footprint")
        pose = Pose(orientation=torso_rotation_quaternion(self.pitch))
        pose.position.z = 0.3
        self.torso.publish(PoseStamped(header=header, pose=pose))
        self.states.publish(
            JointState(
                header=Header(stamp=stamp(ns)),
                name=list(self.measured),
                position=list(self.measured.values()),
                velocity=[0.0] * len(self.measured),
            )
        )

    def step(self, ns: int, follow: bool = True) -> JointState:
        """One control period: the state at ``ns``, then the bridge's answer for ``ns``.

        With ``follow`` the fake servos reach the command by the next state (one period of lag).
        """
        count = len(self.commands)
        self.publish_state(ns)
        wait_for(lambda: len(self.commands) > count, 5, f"the command for {ns / S_TO_NS} s")
        command = self.commands[-1]
        assert stamp_ns(command.header.stamp) == ns
        if follow:
            self.measured = dict(zip(command.name, command.position, strict=True))
        return command

    def values(self, status: DiagnosticStatus) -> dict[str, str]:
        return {kv.key: kv.value for kv in status.values}

    def latest(self, state: str) -> dict[str, str]:
        for status in reversed(self.status):
            values = self.values(status)
            if values["state"] == state:
                return values | {"level": status.level, "message": status.message}
        raise AssertionError(f"no status {state!r} among {[self.values(s) for s in self.status]}")


@pytest.fixture
def robot():
    with ros_context() as context:
        bridge = SimBridge(context=context)
        fake = FakeRobot(context)
        with spinning(context, bridge, fake.node):
            wait_for(lambda: fake.matched(bridge), 10, "discovery between bridge and fake robot")
            fake.bridge = bridge
            yield fake
        fake.node.destroy_node()
        bridge.destroy_node()


def posture(command: JointState) -> dict[str, float]:
    return dict(zip(command.name, command.position, strict=True))


def assert_safe(commands: list[JointState]) -> None:
    for command in commands:
        assert list(command.name) == list(NAMES)
        for name, value in posture(command).items():
            assert math.isfinite(value)
            assert LIMITS[name][0] <= value <= LIMITS[name][1], (name, value)


def test_trajectory_sampled_with_hermite_and_feedback_then_done(robot):
    robot.pitch = TILT
    times = [0.2, 0.5]
    yaw, pitch = [0.15, 0.3], [-0.1, -0.05]
    velocities = [[0.8, 0.1], [0.0, 0.0]]
    start_ns = 1000 * MS
    robot.step(900 * MS)
    robot.trajectory.publish(
        trajectory(
            ["HeadYaw", "HeadPitch"],
            list(zip(times, zip(yaw, pitch, strict=True), strict=True)),
            start_ns=start_ns,
            velocities=velocities,
        )
    )
    wait_for(lambda: any(robot.values(s)["state"] == "executing" for s in robot.status), 5, "go")
    # The torso (and with it the sensed sole, both feet down) tips a further TILT at 1.25 s.
    tipped_ns = 1250 * MS
    commands = {ns: robot.step(ns) for ns in range(910 * MS, tipped_ns, 10 * MS)}
    robot.pitch = 2 * TILT
    commands |= {ns: robot.step(ns) for ns in range(tipped_ns, 1600 * MS, 10 * MS)}
    # From the held stance (at rest) to the first point, then through both points.
    reference = CubicHermiteSpline(
        [0.0, *times],
        [[STANCE["HeadYaw"], STANCE["HeadPitch"]], *zip(yaw, pitch, strict=True)],
        [[0.0, 0.0], *velocities],
    )
    for ns, command in commands.items():
        got = posture(command)
        if ns < start_ns:
            assert got == STANCE
            continue
        elapsed = (ns - start_ns) / S_TO_NS
        expected = reference(min(elapsed, 0.5))
        assert abs(got["HeadYaw"] - expected[0]) < 1e-9
        assert abs(got["HeadPitch"] - expected[1]) < 1e-9
        # Both feet stay down (the trajectory moves the head): only the support ankle's bounded
        # corrections act, levelling the sole against its attitude at the start: none while it
        # lies as it lay, once it is tipped (a state later) against the tip; the other ankle
        # holds.
        if ns < tipped_ns:
            assert abs(got["LAnklePitch"] - STANCE["LAnklePitch"]) < 1e-12
        elif ns >= tipped_ns + 20 * MS:
            assert STANCE["LAnklePitch"] - got["LAnklePitch"] > 0.01  # toe up, against the tip
        assert abs(got["LAnklePitch"] - STANCE["LAnklePitch"]) <= 0.15 + 1e-12
        assert got["RAnklePitch"] == STANCE["RAnklePitch"]
        others = set(NAMES) - {"HeadYaw", "HeadPitch", "LAnklePitch", "LAnkleRoll"}
        assert {n: got[n] for n in others} == {n: STANCE[n] for n in others}
    assert_safe(list(commands.values()))
    done = robot.latest("done")
    assert done["level"] == DiagnosticStatus.OK
    assert done["trajectory_id"] == "1"
    assert done["t_start"] == "1.000000000"
    assert done["support_side"] == "left"
    # The fake servos lag one period: the error is the largest change of one period.
    ordered = [posture(commands[ns]) for ns in sorted(commands) if ns >= start_ns - 10 * MS]
    steps = [max(abs(b[n] - a[n]) for n in NAMES) for a, b in itertools.pairwise(ordered)]
    assert float(done["tracking_error_max"]) == pytest.approx(max(steps), rel=1e-5)
    assert done["clamped_joints"] == ""
    # Done: the last command holds, whatever the torso does now.
    robot.pitch = 0.0
    held = robot.step(1700 * MS)
    assert posture(held) == posture(commands[1590 * MS])


def test_a_duplicate_state_gets_the_same_command(robot):
    first = robot.step(10 * MS)
    count = len(robot.commands)
    robot.publish_state(10 * MS)
    wait_for(lambda: len(robot.commands) > count, 5, "the repeated command")
    assert robot.commands[-1] == first


def test_a_trajectory_before_any_state_waits_for_it(robot):
    robot.trajectory.publish(trajectory(["HeadYaw"], [(0.0, [0.0]), (0.1, [0.2])], frame=""))
    time.sleep(0.2)
    assert robot.commands == []
    commands = [robot.step(ns) for ns in range(0, 200 * MS, 10 * MS)]
    assert posture(commands[5])["HeadYaw"] == pytest.approx(0.1, abs=1e-12)
    assert robot.latest("done")["support_side"] == "none"


NAN_POINTS = [(0.0, [0.0]), (0.5, [math.nan])]


@pytest.mark.parametrize(
    ("message", "reason"),
    [
        (trajectory(["HeadYaw"], NAN_POINTS), "HeadYaw at point 1 is not finite"),
        (trajectory(["HeadYaw", "Tail"], [(0.5, [0.1, 0.0])]), "unknown joint names"),
        (trajectory(["HeadYaw"], []), "no points"),
        (trajectory([], []), "names no joints"),
        (trajectory(["HeadYaw"], [(0.5, [0.1]), (0.4, [0.2])]), "strictly increase"),
        (trajectory(["HeadYaw"], [(0.5, [0.1]), (0.6, [2.0])]), "beyond its velocity limit"),
        (
            trajectory(["HeadYaw"], [(0.5, [0.1])], velocities=[[9.0]]),
            "beyond its limit 7.460 rad/s",
        ),
        (trajectory(["HeadYaw"], [(0.5, [0.1])], frame="torso"), "not a support sole frame"),
        # Bytes on the topic that are no JointTrajectory (five bytes: a header and a scrap).
        (b"\x00\x01\x00\x00\x05", "not a trajectory_msgs/JointTrajectory: truncated"),
    ],
    ids=[
        "nan",
        "unknown",
        "no-points",
        "no-names",
        "non-monotonic",
        "speed",
        "velocity",
        "frame",
        "garbage",
    ],
)
def test_refused_trajectories_execute_nothing(robot, message, reason):
    robot.step(0)
    robot.trajectory.publish(message)
    wait_for(lambda: any(robot.values(s)["state"] == "refused" for s in robot.status), 5, "refusal")
    commands = [robot.step(ns) for ns in range(10 * MS, 800 * MS, 10 * MS)]
    assert all(posture(c) == STANCE for c in commands)
    assert_safe(commands)
    refused = robot.latest("refused")
    assert refused["level"] == DiagnosticStatus.ERROR
    assert reason in refused["message"]
    assert refused["trajectory_id"] == "1"
    # The state stays refused until the next trajectory; nothing ever executed.
    assert not any(robot.values(s)["state"] == "executing" for s in robot.status)
    assert robot.values(robot.status[-1])["state"] == "refused"


def test_positions_beyond_limits_are_clamped_and_reported(robot):
    upper = joint("HeadPitch").upper
    robot.step(0)
    robot.trajectory.publish(trajectory(["HeadPitch"], [(0.5, [upper + 0.08])]))
    commands = [robot.step(ns) for ns in range(10 * MS, 700 * MS, 10 * MS)]
    assert_safe(commands)
    assert posture(commands[-1])["HeadPitch"] == upper
    executing = robot.latest("executing")
    assert executing["level"] == DiagnosticStatus.WARN
    assert executing["clamped_joints"] == "HeadPitch 0.0800 rad beyond its limit at 1 point(s)"
    assert robot.latest("done")["level"] == DiagnosticStatus.WARN


def test_velocity_limit_factor_admits_faster_trajectories(robot):
    # 1 rad in 0.1 s: 10 rad/s, beyond HeadYaw's 7.46 rad/s but within 1.5 times it.
    fast = trajectory(["HeadYaw"], [(0.1, [1.0])], frame="")
    robot.step(0)
    robot.trajectory.publish(fast)
    wait_for(lambda: any(robot.values(s)["state"] == "refused" for s in robot.status), 5, "refusal")
    result = robot.bridge.set_parameters([Parameter("velocity_limit_factor", value=1.5)])[0]
    assert result.successful
    robot.trajectory.publish(fast)
    # It starts at the next state, 10 ms: 60 ms is half-way.
    commands = [robot.step(ns) for ns in range(10 * MS, 200 * MS, 10 * MS)]
    assert posture(commands[5])["HeadYaw"] == pytest.approx(0.5, abs=1e-12)
    assert posture(commands[-1])["HeadYaw"] == 1.0
    assert robot.latest("done")["trajectory_id"] == "2"


def test_a_trajectory_during_another_is_refused(robot):
    robot.step(0)
    robot.trajectory.publish(trajectory(["HeadYaw"], [(1.0, [0.3])], frame=""))
    first = [robot.step(ns) for ns in range(10 * MS, 200 * MS, 10 * MS)]
    # Another plan (another stamp; one with the running stamp would be a re-plan of it).
    robot.trajectory.publish(trajectory(["HeadYaw"], [(1.0, [-0.3])], frame="", start_ns=MS))
    wait_for(lambda: any(robot.values(s)["state"] == "refused" for s in robot.status), 5, "refusal")
    rest = [robot.step(ns) for ns in range(200 * MS, 1100 * MS, 10 * MS)]
    yaw = [posture(c)["HeadYaw"] for c in first + rest]
    assert np.all(np.diff(yaw) >= 0.0)
    assert yaw[-1] == pytest.approx(0.3, abs=1e-12)
    refused = robot.latest("refused")
    assert "trajectory 1 is still executing" in refused["message"]
    assert refused["trajectory_id"] == "2"
    assert robot.latest("done")["trajectory_id"] == "1"


def test_losing_the_state_holds_and_reports_then_resumes_or_aborts(robot):
    robot.step(0)
    robot.trajectory.publish(trajectory(["HeadYaw"], [(1.0, [0.3])], frame=""))
    commands = [robot.step(ns) for ns in range(10 * MS, 300 * MS, 10 * MS)]
    count = len(robot.commands)
    time.sleep(0.3)
    # Nothing is published without a state: the robot keeps the last command.
    assert len(robot.commands) == count
    stalled = robot.status[-1]
    assert stalled.level == DiagnosticStatus.WARN
    assert "no /joint_states for" in stalled.message
    assert "holding the last command" in stalled.message
    # The next period comes (lock-step: the simulation waited too): the trajectory goes on.
    resumed = robot.step(300 * MS)
    assert posture(resumed)["HeadYaw"] > posture(commands[-1])["HeadYaw"]
    assert "resuming" in robot.status[-1].message
    last = [robot.step(ns) for ns in range(310 * MS, 400 * MS, 10 * MS)][-1]
    time.sleep(0.3)
    # Sim time went on meanwhile (realtime): resuming would jump, so the trajectory is aborted.
    after = [robot.step(ns) for ns in range(700 * MS, 800 * MS, 10 * MS)]
    aborted = robot.latest("aborted")
    assert aborted["level"] == DiagnosticStatus.WARN
    assert "came back 0.310 s of sim time after the last one" in aborted["message"]
    assert all(posture(c) == posture(last) for c in after)
    assert 0.0 < posture(last)["HeadYaw"] < 0.3


DEEP = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
HEAD_START_NS = 500 * MS
RUN_END_NS = 2000 * MS


def head_yaw_run() -> tuple[list[JointState], list[DiagnosticStatus], float]:
    """The real sim and the bridge in lock-step: HeadYaw 0 -> 0.3 rad over 1 s from t = 0.5 s.

    The trajectory reaches the bridge before the simulation exists, so every run starts alike.
    Endpoints of one context share a DDS participant and match at once: the sim's first state,
    published by its constructor, already reaches the bridge and the probe.
    """
    with ros_context() as context:
        bridge = SimBridge(context=context)
        probe = Node("probe", context=context)
        publisher = probe.create_publisher(JointTrajectory, "/kick/joint_trajectory", LATCHED)
        states: list[JointState] = []
        statuses: list[DiagnosticStatus] = []
        probe.create_subscription(JointState, "/joint_states", states.append, DEEP)
        probe.create_subscription(DiagnosticStatus, "/sim_bridge/status", statuses.append, DEEP)
        with spinning(context, bridge, probe) as executor:
            wait_for(
                lambda: (
                    publisher.get_subscription_count() >= 1
                    and probe.count_publishers("/sim_bridge/status") >= 1
                ),
                10,
                "discovery",
            )
            publisher.publish(
                trajectory(["HeadYaw"], [(1.0, [0.3])], velocities=[[0.0]], start_ns=HEAD_START_NS)
            )
            wait_for(
                lambda: any("waits for the first" in s.message for s in statuses), 5, "receipt"
            )
            wall = time.monotonic()
            sim = Sim(
                context=context,
                parameter_overrides=[Parameter("max_real_time_factor", value=0.0)],
            )
            executor.add_node(sim)
            wait_for(lambda: any(stamp_ns(s.header.stamp) >= RUN_END_NS for s in states), 30, "2 s")
            wall = time.monotonic() - wall
            # Stop the loop before the executor: shutting it down mid-callback races in rclpy.
            executor.remove_node(sim)
            time.sleep(0.1)
        for node in (probe, sim, bridge):
            node.destroy_node()
    by_stamp = {stamp_ns(s.header.stamp): s for s in states}
    return [by_stamp[ns] for ns in range(0, RUN_END_NS + 1, 10 * MS)], statuses, wall


def test_sim_and_bridge_track_a_head_motion_reproducibly():
    first, statuses, wall = head_yaw_run()
    print(f"sim + bridge in lock-step: 2 s of sim time in {wall:.2f} s, {2.0 / wall:.1f}x")
    reference = CubicHermiteSpline([0.0, 1.0], [0.0, 0.3], [0.0, 0.0])
    yaw_index = NAMES.index("HeadYaw")
    errors = []
    for state in first:
        elapsed = (stamp_ns(state.header.stamp) - HEAD_START_NS) / S_TO_NS
        commanded = float(reference(np.clip(elapsed, 0.0, 1.0)))
        errors.append(abs(state.position[yaw_index] - commanded))
    print(f"HeadYaw tracking error: max {max(errors) * 1000:.2f} mrad")
    # A servo lags its target by about kv / kp = 10 ms plus the command's hold of one period:
    # at the peak speed of 0.45 rad/s that is 0.45 * 0.02 = 9 mrad.
    assert max(errors) < 0.012
    assert first[-1].position[yaw_index] == pytest.approx(0.3, abs=0.002)
    done = [s for s in statuses if {kv.key: kv.value for kv in s.values}["state"] == "done"]
    assert done and done[0].level == DiagnosticStatus.OK
    values = {kv.key: kv.value for kv in done[0].values}
    assert values["t_start"] == "0.500000000"
    # Over all joints, with the legs' sag under the weight and the ankle feedback.
    print(f"bridge-reported tracking error: {values['tracking_error_max']} rad")
    assert float(values["tracking_error_max"]) < 0.02
    second, _, _ = head_yaw_run()
    assert [(s.position, s.velocity, s.effort) for s in first] == [
        (s.position, s.velocity, s.effort) for s in second
    ]


def test_sim_and_bridge_as_processes_run_lockstep_and_stop_cleanly():
    bin_dir = Path(sys.executable).parent
    processes = {
        name: subprocess.Popen(
            [str(bin_dir / name)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
        for name in ("sim", "sim_bridge")
    }
    try:
        with ros_context() as context:
            probe = Node("probe", context=context)
            clock: list[int] = []
            probe.create_subscription(
                Clock, "/clock", lambda m: clock.append(stamp_ns(m.clock)), DEEP
            )
            commands: list[JointState] = []
            probe.create_subscription(JointState, "/joint_commands", commands.append, RELIABLE_10)
            with spinning(context, probe):
                # The bridge in the loop (a fresh clone's first start loads its compiled kernels
                # while the sim already runs), then half a simulated second of the two.
                wait_for(lambda: commands, 90, "the bridge's first command")
                started = clock[-1] if clock else 0
                # The probe's /clock reader may be matched after its /joint_commands one.
                wait_for(
                    lambda: clock and clock[-1] >= started + 500 * MS, 90, "the processes' loop"
                )
                sim_start, wall = clock[-1], time.monotonic()
                time.sleep(0.5)
                rate = (clock[-1] - sim_start) / S_TO_NS / (time.monotonic() - wall)
            probe.destroy_node()
        print(f"sim + sim_bridge processes in lock-step: {rate:.1f} sim s per wall s")
        assert rate > 0.5
        # Ticks are consecutive control periods: nothing skipped, nothing repeated.
        ticks = sorted(set(clock))
        assert np.all(np.diff(ticks) == 10 * MS)
    finally:
        processes["sim"].send_signal(signal.SIGTERM)
        processes["sim_bridge"].send_signal(signal.SIGINT)
        outputs = {name: p.communicate(timeout=20) for name, p in processes.items()}
    assert {name: p.returncode for name, p in processes.items()} == {"sim": 0, "sim_bridge": 0}
    for name, (_, stderr) in outputs.items():
        assert "Traceback" not in stderr, (name, stderr)


def test_an_unusable_torso_pose_aborts_and_holds(robot):
    robot.step(0)
    robot.trajectory.publish(trajectory(["HeadYaw"], [(1.0, [0.3])]))
    last = [robot.step(ns) for ns in range(10 * MS, 200 * MS, 10 * MS)][-1]
    # A zero quaternion: no orientation, so no feedback can be computed from it.
    robot.torso.publish(
        PoseStamped(header=Header(stamp=stamp(200 * MS)), pose=Pose(orientation=Quaternion(w=0.0)))
    )
    wait_for(lambda: any(robot.values(s)["state"] == "aborted" for s in robot.status), 5, "abort")
    assert "unusable" in robot.latest("aborted")["message"]
    after = [robot.step(ns) for ns in range(200 * MS, 300 * MS, 10 * MS)]
    assert_safe(after)
    assert all(posture(c) == posture(last) for c in after)
