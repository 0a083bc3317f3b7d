"""Node `sim` in-process with real DDS and real MuJoCo: lock-step, reset, ball, bad commands."""

import math
import time
from collections.abc import Iterable
from typing import Any

import numpy as np
import pytest
from geometry_msgs.msg import Point, PointStamped, PoseStamped
from rclpy.constants import S_TO_NS
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, qos_policy_name_from_kind
from ros_helpers import ros_context, spinning, wait_for
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Header
from std_srvs.srv import Trigger

from dmp_kick.core.support import convex_hull, signed_distance
from dmp_kick.model.nao_table import BALL_RADIUS, joint_names, sole_hull
from dmp_kick.nodes.conversions import ns_to_time as stamp
from dmp_kick.nodes.conversions import time_to_ns as stamp_ns
from dmp_kick.nodes.qos import RELIABLE_10
from dmp_kick.nodes.sim import Sim, kick_stance

PERIOD_NS = 10_000_000
STANCE = kick_stance()
#: The tests step the world as fast as they answer; the node's default is real time.
AS_FAST_AS_POSSIBLE = Parameter("max_real_time_factor", value=0.0)
# The servos sag under the robot's weight by a few mrad (NaoWorld's position servos reach their
# effort limit at a 40 mrad error; the legs carry a fraction of it).
STANCE_TOLERANCE = 0.015


class Driver:
    """The test's side of the lock-step loop: answers /joint_states and records every output."""

    def __init__(self, context) -> None:
        self.node = Node("driver", context=context)
        self.commands = self.node.create_publisher(JointState, "/joint_commands", RELIABLE_10)
        self.place_ball = self.node.create_publisher(PointStamped, "/sim/place_ball", RELIABLE_10)
        self.reset = self.node.create_client(Trigger, "/sim/reset")
        self.clock: list[int] = []
        self.states: list[JointState] = []
        self.zmp: list[PointStamped] = []
        self.fallen: list[bool] = []
        self.ball: list[PoseStamped] = []
        self.torso: list[PoseStamped] = []
        self.answer_until_ns = -1
        self.posture = dict(STANCE)
        node = self.node
        node.create_subscription(
            Clock, "/clock", lambda m: self.clock.append(stamp_ns(m.clock)), RELIABLE_10
        )
        node.create_subscription(JointState, "/joint_states", self._on_state, RELIABLE_10)
        node.create_subscription(PointStamped, "/sim/zmp", self.zmp.append, RELIABLE_10)
        node.create_subscription(
            Bool, "/sim/fallen", lambda m: self.fallen.append(m.data), RELIABLE_10
        )
        node.create_subscription(PoseStamped, "/sim/ball_pose", self.ball.append, RELIABLE_10)
        node.create_subscription(PoseStamped, "/sim/torso_pose", self.torso.append, RELIABLE_10)

    @property
    def now_ns(self) -> int:
        return stamp_ns(self.states[-1].header.stamp) if self.states else -1

    def _on_state(self, state: JointState) -> None:
        self.states.append(state)
        if stamp_ns(state.header.stamp) < self.answer_until_ns:
            self.send(state.header.stamp, self.posture)

    def send(self, when, posture: dict[str, float]) -> None:
        self.commands.publish(
            JointState(
                header=Header(stamp=when), name=list(posture), position=list(posture.values())
            )
        )

    def matched(self, sim: Sim) -> bool:
        return (
            sim.count_publishers("/joint_commands") >= 1
            and sim.count_publishers("/sim/place_ball") >= 1
            and all(
                self.node.count_publishers(t) >= 1
                for t in ("/clock", "/joint_states", "/sim/zmp", "/sim/fallen", "/sim/ball_pose")
            )
            and self.reset.service_is_ready()
        )

    def call_reset(self) -> Trigger.Response:
        future = self.reset.call_async(Trigger.Request())
        wait_for(future.done, 5, "/sim/reset")
        return future.result()

    def settle(self, ns: int) -> None:
        """Wait for the republication of the state at ``ns``: everything of ``ns`` is in."""
        wait_for(lambda: self.clock.count(ns) >= 2, 5, f"the state at {ns / S_TO_NS} s again")

    def run(self, seconds: float, timeout: float = 20.0) -> int:
        """Answer states for ``seconds`` of sim time from now; returns the end stamp."""
        start = self.now_ns
        end = start + round(seconds * S_TO_NS)
        self.answer_until_ns = end
        # Kick the loop off by answering the latest state (it arrived before answering began).
        self.send(stamp(start), self.posture)
        wait_for(lambda: self.now_ns >= end, timeout, f"sim time {end / S_TO_NS} s")
        return end


@pytest.fixture
def context():
    with ros_context() as context:
        yield context


@pytest.fixture
def loop(context):
    sim = Sim(context=context, parameter_overrides=[AS_FAST_AS_POSSIBLE])
    driver = Driver(context)
    with spinning(context, sim, driver.node):
        wait_for(lambda: driver.matched(sim), 10, "discovery between the sim and the driver")
        wait_for(lambda: driver.states, 5, "a (republished) first state")
        yield sim, driver
    driver.node.destroy_node()
    sim.destroy_node()


def one_per_stamp(messages: Iterable[Any]) -> list[Any]:
    """The messages in order with republications dropped; a republication repeats its original."""
    first: dict[int, Any] = {}
    for message in messages:
        when = stamp_ns(message.header.stamp)
        if when in first:
            assert message == first[when], f"a republication at {when} ns differs from its original"
        else:
            first[when] = message
    return list(first.values())


def double_support_polygon() -> np.ndarray:
    corners = [
        np.array(sole_hull(side)) + np.array([0.0, y])
        for side, y in (("left", 0.05), ("right", -0.05))
    ]
    return convex_hull(np.vstack(corners))


def test_lockstep_holds_the_stance_for_exactly_one_second(loop):
    sim, driver = loop
    response = driver.call_reset()
    assert response.success
    wait_for(lambda: driver.now_ns == sim.time_ns, 5, "the state after the reset")
    start = driver.now_ns
    first_state = len(driver.states)
    wall = time.monotonic()
    end = driver.run(1.0)
    wall = time.monotonic() - wall
    # Taken now: a state left unanswered is published again after republish_period.
    published_zmp = list(driver.zmp)
    print(f"lock-step in-process: 1 s of sim time in {wall:.3f} s, {1.0 / wall:.1f}x real time")
    ticks = sorted({t for t in driver.clock if start < t <= end})
    assert len(ticks) == 100
    assert ticks == [start + k * PERIOD_NS for k in range(1, 101)]
    # A state the driver answers later than republish_period (a loaded machine) comes again.
    sent = [s for s in driver.states[first_state:] if stamp_ns(s.header.stamp) > start]
    states = one_per_stamp(sent)
    print(f"{len(sent) - len(states)} state(s) republished")
    assert [stamp_ns(s.header.stamp) for s in states] == ticks
    last = states[-1]
    assert list(last.name) == list(joint_names())
    assert len(last.velocity) == len(last.effort) == 26
    error = {n: abs(p - STANCE[n]) for n, p in zip(last.name, last.position, strict=True)}
    assert max(error.values()) < STANCE_TOLERANCE, error
    assert max(abs(v) for v in last.velocity) < 0.05
    # The legs carry the robot: the knees' servos work against gravity.
    assert min(abs(last.effort[last.name.index(n)]) for n in ("LKneePitch", "RKneePitch")) > 0.1
    assert not any(driver.fallen[-100:])
    polygon = double_support_polygon()
    zmp = one_per_stamp(z for z in published_zmp if stamp_ns(z.header.stamp) > start)
    assert len(zmp) == 100
    margins = [signed_distance((z.point.x, z.point.y), polygon)[0] for z in zmp]
    assert min(margins) > 0.02
    assert all(z.header.frame_id == "base_footprint" and z.point.z == 0.0 for z in zmp)


def test_lockstep_does_not_advance_without_commands(loop):
    sim, driver = loop
    end = driver.run(0.05)
    clocks_before = len(driver.clock)
    time.sleep(0.45)
    # Only republications of the same instant (republish_period 0.1 s wall) come meanwhile.
    assert sim.time_ns == end
    republished = driver.clock[clocks_before:]
    assert 2 <= len(republished) <= 6
    assert set(republished) == {end}
    # A late answer to the republished state resumes the loop where it stopped.
    driver.run(0.05)
    assert sim.time_ns == end + 5 * PERIOD_NS


def test_place_ball_moves_the_ball(loop):
    sim, driver = loop
    driver.place_ball.publish(
        PointStamped(header=Header(frame_id="base_footprint"), point=_point(0.25, -0.08, 3.0))
    )
    wait_for(lambda: sim.world.ball_position()[0] == 0.25, 5, "the ball placed")
    end = driver.run(0.3)
    ball = [b for b in driver.ball if stamp_ns(b.header.stamp) == end][-1]
    # z is ignored: the ball rests on the floor, and stays put.
    assert (ball.pose.position.x, ball.pose.position.y) == pytest.approx((0.25, -0.08), abs=1e-4)
    assert ball.pose.position.z == pytest.approx(BALL_RADIUS, abs=1e-3)
    # A point in another frame is not guessed at.
    driver.place_ball.publish(PointStamped(header=Header(frame_id="l_sole"), point=_point(1, 1, 0)))
    driver.run(0.05)
    assert sim.world.ball_position()[:2] == pytest.approx((0.25, -0.08), abs=1e-4)
    # The reset parks the ball again, away from the robot.
    driver.call_reset()
    assert abs(sim.world.ball_position()[1]) > 0.5


@pytest.mark.parametrize(
    ("names", "positions"),
    [(["HeadYaw", "Tail"], [0.1, 0.0]), (["HeadYaw"], [math.nan]), (["HeadYaw"], [0.1, 0.2])],
    ids=["unknown-joint", "nan", "lengths"],
)
def test_an_invalid_command_is_rejected_and_the_targets_kept(loop, names, positions):
    sim, driver = loop
    end = driver.run(0.05)
    before = sim.world.targets()
    driver.commands.publish(
        JointState(header=Header(stamp=stamp(end)), name=names, position=positions)
    )
    # The rejected command still answers its instant: time goes on, the targets stay.
    wait_for(lambda: driver.now_ns == end + PERIOD_NS, 5, "the next state")
    after = driver.run(0.05)
    assert sim.time_ns == after
    assert sim.world.targets() == before
    # A valid partial command moves one joint and keeps the rest.
    driver.posture = {"HeadYaw": 0.2}
    driver.run(0.05)
    assert sim.world.targets() == before | {"HeadYaw": pytest.approx(0.2)}


@pytest.mark.parametrize(
    "data",
    [b"\x00\x01\x00\x00\x39\x30", b"\x00\x00\x00\x00" + b"\x00" * 12],
    ids=["stamp-cut-short", "big-endian"],
)
def test_a_command_whose_stamp_cannot_be_read_is_ignored_and_the_loop_goes_on(loop, data, capfd):
    # Only a raw publisher can send such bytes: the sim cannot tell which instant they answer.
    sim, driver = loop
    end = driver.run(0.05)
    before = sim.world.targets()
    driver.commands.publish(data)
    wait_for(lambda: "ignored /joint_commands: " in capfd.readouterr().err, 5, "the error log")
    after = driver.run(0.05)
    assert sim.time_ns == after > end
    assert sim.world.targets() == before


def test_a_fall_is_detected_and_latched_until_reset(loop):
    _, driver = loop
    driver.settle(driver.run(0.05))
    first_flag, first_clock = len(driver.fallen), len(driver.clock)
    # Both ankles pitched 0.5 rad up from the stance tip the robot over backwards.
    driver.posture = STANCE | {"LAnklePitch": 0.5, "RAnklePitch": 0.5}
    driver.settle(driver.run(1.0))
    # One clock and one flag per publication, each topic in order: they pair up one to one.
    flags = driver.fallen[first_flag:]
    clocks = driver.clock[first_clock:]
    assert len(flags) == len(clocks)
    fell = clocks[flags.index(True)]
    assert all(flags[flags.index(True) :])
    # The flag rises in the period the torso's up axis passes 30 deg from vertical.
    tilts = {}
    for pose in driver.torso:
        q = pose.pose.orientation
        tilts[stamp_ns(pose.header.stamp)] = math.degrees(math.acos(1 - 2 * (q.x**2 + q.y**2)))
    assert fell == min(ns for ns in clocks if tilts[ns] > 30.0)
    assert tilts[fell - PERIOD_NS] <= 30.0
    assert 0.1 < (fell - clocks[0]) / S_TO_NS < 0.5
    driver.call_reset()
    driver.posture = dict(STANCE)
    driver.run(0.05)
    assert driver.fallen[-1] is False


def test_divergence_resets_the_world_and_latches_fallen(loop):
    sim, driver = loop
    driver.run(0.05)
    assert driver.fallen[-1] is False
    # Blow up the state between two periods (the loop is waiting, so nothing else touches it).
    sim.world.data.qvel[:] = np.nan
    driver.run(0.05)
    assert driver.fallen[-1] is True
    state = driver.states[-1]
    assert all(math.isfinite(p) for p in state.position + state.velocity + state.effort)
    error = max(abs(p - STANCE[n]) for n, p in zip(state.name, state.position, strict=True))
    assert error < STANCE_TOLERANCE
    driver.call_reset()
    driver.run(0.05)
    assert driver.fallen[-1] is False


def test_actuation_delay_applies_commands_later(context):
    sim = Sim(
        context=context,
        parameter_overrides=[Parameter("actuation_delay", value=0.03), AS_FAST_AS_POSSIBLE],
    )
    driver = Driver(context)
    with spinning(context, sim, driver.node):
        wait_for(lambda: driver.matched(sim) and driver.states, 10, "discovery")
        driver.posture = {"HeadYaw": 0.3}
        seen = []
        for _ in range(5):
            driver.run(0.01)
            seen.append(sim.world.targets()["HeadYaw"])
    assert seen == [0.0, 0.0, 0.0, 0.3, 0.3]
    driver.node.destroy_node()
    sim.destroy_node()


def test_a_sim_started_as_shipped_runs_in_real_time(context):
    # A user who starts the sim by hand gets a robot standing in real time, not a core spinning.
    sim = Sim(context=context)
    driver = Driver(context)
    with spinning(context, sim, driver.node):
        wait_for(lambda: driver.matched(sim) and driver.states, 10, "discovery")
        start_ns, start = driver.now_ns, time.monotonic()
        end_ns = driver.run(0.3)
        wall = time.monotonic() - start
    assert (end_ns - start_ns) / S_TO_NS / wall <= 1.0 + 0.05
    driver.node.destroy_node()
    sim.destroy_node()


def test_max_real_time_factor_caps_the_lockstep_rate(context):
    sim = Sim(context=context, parameter_overrides=[Parameter("max_real_time_factor", value=2.0)])
    driver = Driver(context)
    with spinning(context, sim, driver.node):
        wait_for(lambda: driver.matched(sim) and driver.states, 10, "discovery")
        start_ns, start = driver.now_ns, time.monotonic()
        end_ns = driver.run(0.6)
        wall = time.monotonic() - start
    # 0.6 s of sim time at most twice as fast as real time: at least 0.3 s of wall time.
    assert (end_ns - start_ns) / S_TO_NS / wall <= 2.0 + 0.05
    driver.node.destroy_node()
    sim.destroy_node()


def test_realtime_mode_follows_the_wall_clock(context):
    sim = Sim(context=context, parameter_overrides=[Parameter("mode", value="realtime")])
    with spinning(context, sim) as executor:
        start = time.monotonic()
        time.sleep(0.5)
        simulated = sim.time_ns / S_TO_NS
        wall = time.monotonic() - start
        # Stop the ticks before the executor: shutting it down mid-callback races in rclpy.
        executor.remove_node(sim)
        time.sleep(0.05)
    # Paced by a 10 ms wall timer; a loaded machine may lose ticks, never gain them.
    assert 0.25 < simulated <= wall + 0.02
    sim.destroy_node()


def _point(x: float, y: float, z: float) -> Point:
    return Point(x=float(x), y=float(y), z=float(z))


def test_a_reader_with_incompatible_qos_is_told_although_the_writer_has_no_event_handlers(context):
    # The sim's per-period publishers carry no QoS-event handlers (NO_WRITER_EVENTS): the
    # reader's side must still hear of the mismatch. A transient-local reader cannot match a
    # volatile writer.
    sim = Sim(context=context, parameter_overrides=[AS_FAST_AS_POSSIBLE])
    reader = Node("latched_reader", context=context)
    told: list[str] = []
    latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    events = SubscriptionEventCallbacks(
        incompatible_qos=lambda event: told.append(
            qos_policy_name_from_kind(event.last_policy_kind)
        )
    )
    reader.create_subscription(
        JointState, "/joint_states", lambda _: None, latched, event_callbacks=events
    )
    with spinning(context, sim, reader):
        wait_for(lambda: told, 10, "the incompatible-QoS event on the reader")
    assert told[0] == "DURABILITY"
    reader.destroy_node()
    sim.destroy_node()


def test_the_robot_s_imu_and_fsrs_are_published_as_the_lola_bridge_publishes_them(loop):
    from geometry_msgs.msg import WrenchStamped
    from sensor_msgs.msg import Imu

    sim, driver = loop
    imu: list[Imu] = []
    wrenches: dict[str, list[WrenchStamped]] = {"left": [], "right": []}
    driver.node.create_subscription(Imu, "/imu", imu.append, RELIABLE_10)
    for side in wrenches:
        driver.node.create_subscription(
            WrenchStamped, f"/fsr/{side}", wrenches[side].append, RELIABLE_10
        )
    driver.run(0.3)
    wait_for(lambda: imu and all(wrenches.values()), 5, "/imu and /fsr/*")
    last = imu[-1]
    assert last.header.frame_id == "torso"
    assert last.linear_acceleration.z == pytest.approx(9.81, abs=0.1)
    assert last.orientation.w == pytest.approx(1.0, abs=1e-4)
    assert last.orientation_covariance[8] == pytest.approx(math.pi**2)
    weight = 0.0
    for side, frame in (("left", "l_sole"), ("right", "r_sole")):
        wrench = wrenches[side][-1]
        assert wrench.header.frame_id == frame
        assert stamp_ns(wrench.header.stamp) == stamp_ns(last.header.stamp)
        force = wrench.wrench.force.z
        weight += force
        # The foot's centre of pressure lies on its sole.
        cop = (-wrench.wrench.torque.y / force, wrench.wrench.torque.x / force)
        assert signed_distance(cop, np.array(sole_hull(side)))[0] > 0.01
    assert weight == pytest.approx(sim.world.robot_mass * 9.81, rel=0.02)


@pytest.mark.parametrize(
    "values",
    [[0.5, -3.0, 2.0], [0.0], [1e300, -1e301], [0.1, math.nan, 5.0], [math.inf], [-math.inf, 1.0]],
)
def test_the_divergence_check_is_numpy_s_finiteness_and_extreme(values):
    from dmp_kick.nodes.sim import _finite_extreme

    array = np.array(values)
    finite, worst = _finite_extreme(array)
    assert finite == bool(np.all(np.isfinite(array)))
    if finite:
        assert worst == float(np.max(np.abs(array)))
