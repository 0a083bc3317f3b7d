"""planner and ik nodes in-process: real rclpy, real DDS, messages asserted by value."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Path as PathMsg
from rclpy.parameter import Parameter
from ros_helpers import StatusProbe, ros_context, spinning, wait_for
from std_msgs.msg import Float64, String
from test_ik import rotation_y, rotation_z
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.bench.message_objects import path_arrays
from dmp_kick.core.distance import load_calibration
from dmp_kick.core.ik import KickIK
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive, primitive_to_yaml
from dmp_kick.model.nao_table import joint_limits
from dmp_kick.nodes.bridge_common import CONTROL_PERIOD_TOPIC
from dmp_kick.nodes.cdr import encode_path
from dmp_kick.nodes.conversions import duration_to_seconds, time_to_ns
from dmp_kick.nodes.ik import IKNode
from dmp_kick.nodes.planner import TARGET_TOPIC, Planner
from dmp_kick.nodes.qos import LATCHED, RELIABLE_LATEST
from dmp_kick.resources import default_calibration_file, default_primitive_file

DEFAULT_BALL = (0.17, -0.05)
CALIBRATION = load_calibration(default_calibration_file())


class Listener:
    """Keeps the plan and trajectory messages stamped after it was made (latched messages of
    an earlier test's nodes may still be delivered while their participant goes away)."""

    def __init__(self, node) -> None:
        self.foot: list[PathMsg] = []
        self.pelvis: list[PathMsg] = []
        self.trajectories: list[JointTrajectory] = []
        self.since_ns = node.get_clock().now().nanoseconds
        for topic, kind, store in (
            ("/planner/foot_path", PathMsg, self.foot),
            ("/planner/pelvis_path", PathMsg, self.pelvis),
            ("/kick/joint_trajectory", JointTrajectory, self.trajectories),
        ):
            node.create_subscription(kind, topic, self._keeper(store), LATCHED)
        self.ball = node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.node = node

    def _keeper(self, store: list):
        def keep(msg) -> None:
            if time_to_ns(msg.header.stamp) >= self.since_ns:
                store.append(msg)

        return keep

    def send_ball(
        self,
        x: float,
        y: float,
        frame: str = "base_footprint",
        age: float = 0.0,
        quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
    ) -> None:
        msg = PoseStamped()
        msg.header.frame_id = frame
        stamp = self.node.get_clock().now().nanoseconds - round(age * 1e9)
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 1_000_000_000)
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, 0.05
        (
            msg.pose.orientation.x,
            msg.pose.orientation.y,
            msg.pose.orientation.z,
            msg.pose.orientation.w,
        ) = quaternion
        self.ball.publish(msg)


@pytest.fixture
def pipeline():
    with ros_context() as context:
        planner = Planner(
            context=context, parameter_overrides=[Parameter("busy_margin", value=0.0)]
        )
        ik = IKNode(context=context)
        probe_node = rclpy_node(context)
        listener = Listener(probe_node)
        status = StatusProbe(probe_node, "/planner/status")
        nodes = (planner, ik, probe_node)
        try:
            with spinning(context, *nodes):
                wait_for(lambda: listener.ball.get_subscription_count() > 0, 10, "planner up")
                yield planner, listener, status
        finally:
            # Gone from the graph before the next test starts, latched messages and all.
            for node in nodes:
                node.destroy_node()


def rclpy_node(context):
    from rclpy.node import Node

    return Node("test_probe", context=context)


def test_ball_pose_gives_plan_and_trajectory_equal_to_the_core(pipeline) -> None:
    _, listener, status = pipeline
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.trajectories, 20, "a joint trajectory")
    primitive = load_primitive(default_primitive_file())
    # The planner node plans with the shipped calibration: the default distance, straight.
    expected = plan_kick(
        primitive, np.array([*DEFAULT_BALL, 0.05]), PlanOptions(), calibration=CALIBRATION
    )

    times, foot = path_arrays(listener.foot[-1])
    _, pelvis = path_arrays(listener.pelvis[-1])
    assert listener.foot[-1].header.frame_id == "l_sole"  # right kick, left support
    np.testing.assert_allclose(times, expected.times, atol=1e-9)
    np.testing.assert_allclose(foot, expected.foot, atol=1e-9)
    np.testing.assert_allclose(pelvis, expected.pelvis, atol=1e-9)

    trajectory = listener.trajectories[-1]
    names = list(trajectory.joint_names)
    assert len(names) == 26
    positions = np.array([p.positions for p in trajectory.points])
    columns = [list(expected.joint_names).index(n) for n in names]
    # The ik node solves the published paths again: the same joints as the planner's own IK.
    np.testing.assert_allclose(positions, expected.joint_positions[:, columns], atol=1e-9)
    point_times = [duration_to_seconds(p.time_from_start) for p in trajectory.points]
    np.testing.assert_allclose(point_times, expected.times, atol=1e-9)
    limits = joint_limits()
    for column, name in enumerate(names):
        lower, upper = limits[name]
        assert lower <= positions[:, column].min() and positions[:, column].max() <= upper
    assert status.values.get("state") == "planned"


@pytest.mark.parametrize("period", [0.012, 0.01])
def test_the_plan_is_sampled_at_the_announced_control_period(pipeline, period) -> None:
    """A bridge announces its control period (lola_bridge 12 ms, sim_bridge 10 ms): the plan's
    and the trajectory's knots are that far apart, and the kick lasts as long either way."""
    _, listener, _ = pipeline
    announcer = listener.node.create_publisher(Float64, CONTROL_PERIOD_TOPIC, LATCHED)
    announcer.publish(Float64(data=period))
    wait_for(lambda: pipeline[0].bridge_period == period, 5, "the planner to take the period")
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.trajectories, 20, "a joint trajectory")
    times, _ = path_arrays(listener.foot[-1])
    point_times = [duration_to_seconds(p.time_from_start) for p in listener.trajectories[-1].points]
    np.testing.assert_allclose(np.diff(times), period, atol=1e-9)
    np.testing.assert_allclose(np.diff(point_times), period, atol=1e-9)
    # The DMP's duration is the demonstration's, rounded to whole periods.
    assert abs(times[-1] - 1.47) < 2 * period


def test_left_ball_is_kicked_with_the_left_foot(pipeline) -> None:
    _, listener, _ = pipeline
    listener.send_ball(DEFAULT_BALL[0], -DEFAULT_BALL[1])
    wait_for(lambda: listener.trajectories, 20, "a joint trajectory")
    assert listener.foot[-1].header.frame_id == "r_sole"
    _, foot = path_arrays(listener.foot[-1])
    # Mirror of the right kick: the kicking foot rests at +0.1 m from the right support sole.
    assert foot[0, 1] == pytest.approx(0.1, abs=1e-9)


@pytest.mark.parametrize(
    ("ball", "kwargs", "reason"),
    [
        ((math.nan, -0.05), {}, "not finite"),
        ((0.165, -0.05), {"frame": "map"}, "frame 'map'"),
        ((0.165, -0.05), {"age": 5.0}, "stale"),
        ((0.165, -0.05), {"quaternion": (0.0, 0.0, 0.0, 2.0)}, "not normalised"),
        ((0.5, -0.05), {}, "out of reach: outside the mapped x"),
        ((0.05, 0.0), {}, "overlaps the support foot"),
    ],
)
def test_bad_ball_is_refused_with_a_reason_and_nothing_is_planned(pipeline, ball, kwargs, reason):
    _, listener, status = pipeline
    listener.send_ball(*ball, **kwargs)
    wait_for(lambda: status.history, 10, "a planner status")
    assert status.level == DiagnosticStatus.WARN
    assert reason in status.message
    assert not listener.foot and not listener.trajectories
    # The node is still up and plans the next good ball.
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.trajectories, 20, "a trajectory after the refusal")


def test_ball_during_a_running_kick_is_refused(pipeline) -> None:
    planner, listener, status = pipeline
    planner.set_parameters([Parameter("busy_margin", value=5.0)])
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.foot, 20, "the first plan")
    # 2 mm from the planned ball: below replan_min_shift, the running kick serves it (a ball
    # that moved more re-plans the kick: test_replan.py).
    listener.send_ball(0.17, -0.048)
    wait_for(lambda: "kick is running" in status.message, 10, "a busy refusal")
    assert len(listener.foot) == 1


def test_primitive_on_the_topic_replaces_the_file_and_garbage_is_refused(pipeline) -> None:
    planner, listener, status = pipeline
    publisher = listener.node.create_publisher(String, "/learner/primitive", LATCHED)
    publisher.publish(String(data="format_version: 99"))
    wait_for(lambda: "primitive refused" in status.message, 10, "a refused primitive")
    before = planner.primitive
    assert before is not None
    good = primitive_to_yaml(load_primitive(default_primitive_file()))
    publisher.publish(String(data=good))
    wait_for(lambda: planner.primitive is not before, 10, "the new primitive")


def test_invalid_parameter_change_is_rejected_and_old_value_kept(pipeline) -> None:
    planner, _, _ = pipeline
    result = planner.set_parameters([Parameter("workspace_x_min", value=0.3)])[0]
    assert not result.successful and "x_min must be < x_max" in result.reason
    assert planner.params["workspace_x_min"] == PlanOptions().workspace.x_min
    result = planner.set_parameters([Parameter("method", value="magic")])[0]
    assert not result.successful
    assert planner.params["method"] == "qp"


@pytest.fixture
def ik_alone():
    """The ik node with a probe that publishes plans to it (raw bytes or messages)."""
    with ros_context() as context:
        ik = IKNode(context=context)
        probe = rclpy_node(context)
        paths = {
            kind: probe.create_publisher(PathMsg, f"/planner/{kind}_path", LATCHED)
            for kind in ("foot", "pelvis")
        }
        trajectories: list[JointTrajectory] = []
        probe.create_subscription(
            JointTrajectory, "/kick/joint_trajectory", trajectories.append, LATCHED
        )
        status = StatusProbe(probe, "/ik/status")
        try:
            with spinning(context, ik, probe):
                wait_for(
                    lambda: all(p.get_subscription_count() > 0 for p in paths.values()),
                    10,
                    "the ik node",
                )
                yield paths, trajectories, status
        finally:
            ik.destroy_node()
            probe.destroy_node()


def _plan_bytes(
    stamp_ns: int,
    frame: str = "l_sole",
    pelvis_shift: float = 0.0,
    foot_orientations: np.ndarray | None = None,
):
    """The default ball's foot and pelvis paths as the planner publishes them (the foot's
    orientations x y z w: None, the plan's)."""
    plan = plan_kick(
        load_primitive(default_primitive_file()),
        np.array([*DEFAULT_BALL, 0.05]),
        calibration=CALIBRATION,
    )
    stamps = stamp_ns + np.round(plan.times * 1e9).astype(np.int64)
    pelvis = plan.pelvis + np.array([0.0, 0.0, pelvis_shift])
    if foot_orientations is None:
        foot_orientations = np.roll(plan.foot_orientation, -1, axis=1)
    return (
        encode_path(frame, stamp_ns, stamps, plan.foot, foot_orientations),
        encode_path(frame, stamp_ns, stamps, pelvis),
        plan,
    )


@pytest.mark.parametrize(
    ("case", "reason"),
    [
        ("garbage", "/planner/foot_path is not a nav_msgs/Path: not little-endian CDR"),
        ("truncated", "/planner/foot_path is not a nav_msgs/Path: truncated"),
        ("frame", "plan frames 'map'/'map' are not one support sole frame"),
        ("one_pose", "must share ≥ 2 strictly increasing stamps"),
        ("quaternion", "foot orientation [0.0, 0.0, 0.0, 0.5] at pose 7 is not a unit quaternion"),
        ("unreachable", "plan not executable"),
    ],
)
def test_a_bad_plan_is_refused_with_a_reason_and_the_next_good_one_is_solved(
    ik_alone, case, reason
):
    paths, trajectories, status = ik_alone
    foot, pelvis, plan = _plan_bytes(
        1_000_000_000, pelvis_shift=0.5 if case == "unreachable" else 0.0
    )
    if case == "garbage":
        foot = b"\x00\x00\x00\x00garbage"
    elif case == "truncated":
        foot = foot[: len(foot) // 2]
    elif case == "frame":
        foot, pelvis, _ = _plan_bytes(1_000_000_000, frame="map")
    elif case == "one_pose":
        stamps = np.array([1_000_000_000])
        foot = encode_path("l_sole", 1_000_000_000, stamps, plan.foot[:1])
        pelvis = encode_path("l_sole", 1_000_000_000, stamps, plan.pelvis[:1])
    elif case == "quaternion":
        orientations = np.tile([0.0, 0.0, 0.0, 1.0], (len(plan.times), 1))
        orientations[7, 3] = 0.5
        foot, pelvis, _ = _plan_bytes(1_000_000_000, foot_orientations=orientations)
    paths["foot"].publish(foot)
    paths["pelvis"].publish(pelvis)
    wait_for(lambda: reason in status.message, 10, f"the ik node's refusal ({reason})")
    assert status.level == DiagnosticStatus.ERROR
    assert trajectories == []
    good_foot, good_pelvis, _ = _plan_bytes(2_000_000_000)
    paths["foot"].publish(good_foot)
    paths["pelvis"].publish(good_pelvis)
    wait_for(lambda: trajectories, 10, "the trajectory of the next good plan")
    assert time_to_ns(trajectories[-1].header.stamp) == 2_000_000_000
    positions = np.array([p.positions for p in trajectories[-1].points])
    names = list(trajectories[-1].joint_names)
    columns = [list(plan.joint_names).index(n) for n in names]
    np.testing.assert_allclose(positions, plan.joint_positions[:, columns], atol=1e-9)


def test_a_turned_and_pitched_foot_path_is_solved_with_its_orientation(ik_alone) -> None:
    # The foot path's orientations are the kicking sole's rotation in the support sole frame:
    # toe out to 0.3 rad and pitched to 0.15 rad mid-kick, as quaternions R_z(yaw) R_y(pitch).
    paths, trajectories, status = ik_alone
    plan = plan_kick(
        load_primitive(default_primitive_file()),
        np.array([*DEFAULT_BALL, 0.05]),
        calibration=CALIBRATION,
    )
    bump = np.sin(np.pi * np.arange(len(plan.times)) / (len(plan.times) - 1))
    yaw, pitch = -0.3 * bump, 0.15 * bump
    quaternions = np.column_stack(
        [
            -np.sin(yaw / 2) * np.sin(pitch / 2),
            np.cos(yaw / 2) * np.sin(pitch / 2),
            np.sin(yaw / 2) * np.cos(pitch / 2),
            np.cos(yaw / 2) * np.cos(pitch / 2),
        ]
    )
    foot, pelvis, _ = _plan_bytes(3_000_000_000, foot_orientations=quaternions)
    paths["foot"].publish(foot)
    paths["pelvis"].publish(pelvis)
    wait_for(lambda: trajectories, 10, "the trajectory of the turned plan")
    expected = KickIK("right").solve(plan.pelvis, plan.foot, rotation_z(yaw) @ rotation_y(pitch))
    assert expected.report.reachable
    names = list(trajectories[-1].joint_names)
    positions = np.array([p.positions for p in trajectories[-1].points])
    columns = [list(expected.joint_names).index(n) for n in names]
    np.testing.assert_allclose(positions, expected.positions[:, columns], atol=1e-9)
    # Not the flat kick: the shared hip motor turns and the torso with it.
    assert np.max(np.abs(positions[:, names.index("LHipYawPitch")])) > 0.1
    np.testing.assert_array_equal(
        positions[:, names.index("LHipYawPitch")], positions[:, names.index("RHipYawPitch")]
    )
    assert status.values["state"] == "published"
    assert float(status.values["max_torso_yaw"]) == pytest.approx(
        np.max(np.abs(expected.report.torso_yaw)), abs=1e-4
    )
    assert float(status.values["fk_rotation_error"]) < 1e-9


def send_target(listener: Listener, x: float, y: float, frame: str = "base_footprint", age=0.0):
    publisher = getattr(listener, "_target", None)
    if publisher is None:
        publisher = listener.node.create_publisher(PointStamped, TARGET_TOPIC, RELIABLE_LATEST)
        listener._target = publisher
        wait_for(lambda: publisher.get_subscription_count() > 0, 10, "the planner's /kick/target")
    msg = PointStamped()
    msg.header.frame_id = frame
    stamp = listener.node.get_clock().now().nanoseconds - round(age * 1e9)
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 1_000_000_000)
    msg.point.x, msg.point.y = x, y
    publisher.publish(msg)


@pytest.mark.parametrize(
    ("target", "frame", "reason"),
    [
        ((math.nan, 0.0), "base_footprint", "target is not finite"),
        ((2.0, -0.05), "map", "target frame 'map' is not 'base_footprint'"),
        ((9.0, -0.05), "base_footprint", "distance 8.83 m is outside the calibrated 0."),
        ((0.3, -0.05), "base_footprint", "distance 0.13 m is outside the calibrated 0."),
        ((1.0, 1.5), "base_footprint", "beyond the ±45° the kick serves"),
        # -42° from the default ball: the turned swing would pass through the support foot.
        ((1.0, -0.8), "base_footprint", "the kicking foot on its way to it, would hit the support"),
        # +30° from the default ball: beyond the kicking ankle's roll range.
        ((1.47, 0.7), "base_footprint", "out of reach of the kicking leg (its joint limits)"),
    ],
)
def test_a_bad_target_is_refused_by_its_limit_and_the_next_good_one_is_served(
    pipeline, target, frame, reason
) -> None:
    _, listener, status = pipeline
    send_target(listener, *target, frame=frame)
    # The target is the latest before the ball: a ball right after it is planned with it.
    time.sleep(0.2)
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: reason in status.message, 10, f"the refusal ({reason})")
    assert status.level == DiagnosticStatus.WARN
    assert listener.trajectories == [] and listener.foot == []
    # The node is up and serves the next good request: ball and target.
    send_target(listener, 3.17, -0.05)
    time.sleep(0.2)
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.trajectories, 20, "the trajectory of the good request")
    assert status.values["state"] == "planned"
    rest = (float(status.values["predicted_rest_x"]), float(status.values["predicted_rest_y"]))
    assert rest == pytest.approx((3.17, -0.05), abs=1e-3)
    assert status.values["speed_limited_by"] == "none"
    speed = float(status.values["contact_speed"])
    _, planned = CALIBRATION.strike_for(3.0, 0.0, DEFAULT_BALL)
    assert speed == pytest.approx(planned, abs=1e-4)


def test_a_target_a_little_beyond_the_knee_is_served_slower_and_says_so(pipeline) -> None:
    """From a far ball the knee's speed limits the 2 m straight kick to about 3.03 m: 3.15 m
    asked is struck as fast as the knee allows, the ball predicted to rest within the 5 %
    ``joint_speed_slack`` short of it, and the status names the joint."""
    _, listener, status = pipeline
    ball = (0.19, -0.04)
    send_target(listener, ball[0] + 3.15, ball[1])
    time.sleep(0.2)
    listener.send_ball(*ball)
    wait_for(lambda: listener.trajectories, 20, "the trajectory of the slowed kick")
    assert status.values["state"] == "planned"
    assert status.values["speed_limited_by"] == "RKneePitch"
    assert "slowed to RKneePitch's speed limit" in status.message
    rest = float(status.values["predicted_rest_x"]) - ball[0]
    assert 0.95 * 3.15 <= rest < 3.1


def test_a_stale_target_is_ignored_and_the_ball_kicked_the_default_distance(pipeline) -> None:
    planner, listener, status = pipeline
    send_target(listener, 3.17, -0.05, age=planner.params.get("target_timeout", float) + 1.0)
    time.sleep(0.2)
    listener.send_ball(*DEFAULT_BALL)
    wait_for(lambda: listener.trajectories, 20, "a trajectory")
    assert status.values["target"] == "none"
    distance = planner.params.get("default_distance", float)
    rest = float(status.values["predicted_rest_x"])
    assert rest == pytest.approx(DEFAULT_BALL[0] + distance, abs=1e-3)
