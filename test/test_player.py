"""Node `player`, in-process with real DDS: bytes and timing as recorded, control, bad bags."""

import subprocess
import sys
import time
from itertools import pairwise
from pathlib import Path

import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from ros_helpers import (
    LATCHED,
    StatusProbe,
    get_remote,
    ros_context,
    set_remote,
    spinning,
    wait_for,
)
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from std_msgs.msg import Bool, String

from dmp_kick.bag.io import serialize, typestore
from dmp_kick.bag.writer import BagWriter
from dmp_kick.nodes.player import Player

T = typestore().types
POSE = "geometry_msgs/msg/PoseStamped"
PERIOD_NS = 10_000_000  # 100 Hz
TOPICS = ["/pose_a", "/pose_b"]
RELIABLE = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)


def pose(i: int, frame: str) -> bytes:
    t = 1_000_000_000 + i * PERIOD_NS
    msg = T[POSE](
        header=T["std_msgs/msg/Header"](
            stamp=T["builtin_interfaces/msg/Time"](sec=t // 10**9, nanosec=t % 10**9),
            frame_id=frame,
        ),
        pose=T["geometry_msgs/msg/Pose"](
            position=T["geometry_msgs/msg/Point"](x=0.001 * i, y=0.0, z=0.05),
            orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
        ),
    )
    return serialize(msg, POSE)


def write_poses(path: Path, count: int) -> dict[str, list[tuple[int, bytes]]]:
    """``count`` PoseStamped at 100 Hz on each of two topics (5 ms apart), plus a String
    topic that the tests leave out by selection."""
    content: dict[str, list[tuple[int, bytes]]] = {t: [] for t in TOPICS}
    with BagWriter(path) as bag:
        for topic in TOPICS:
            bag.add_topic(topic, POSE)
        bag.add_topic("/chatter", "std_msgs/msg/String")
        for i in range(count):
            for k, topic in enumerate(TOPICS):
                t = 1_000_000_000 + i * PERIOD_NS + k * PERIOD_NS // 2
                data = pose(i, topic)
                bag.write(topic, t, data)
                content[topic].append((t, data))
            text = serialize(T["std_msgs/msg/String"](data=f"{i}"), "std_msgs/msg/String")
            bag.write("/chatter", 1_000_000_000 + i * PERIOD_NS, text)
    return content


class Probe:
    """Receives the player's outputs: raw bytes with their DDS receive times, and ~/done."""

    def __init__(self, context, topics: list[str]) -> None:
        self.node = Node("probe", context=context)
        self.received: dict[str, list[tuple[int, bytes]]] = {t: [] for t in topics}
        self.subscriptions = [
            self.node.create_subscription(
                PoseStamped,
                t,
                lambda data, info, t=t: self._on_message(t, data, info),
                RELIABLE,
                raw=True,
            )
            for t in topics
        ]
        self.chatter: list[bytes] = []
        self.node.create_subscription(String, "/chatter", self.chatter.append, RELIABLE, raw=True)
        self.done: list[bool] = []
        self.node.create_subscription(
            Bool, "/player/done", lambda m: self.done.append(m.data), LATCHED
        )
        self.status = StatusProbe(self.node, "/player/status")
        self.client = AsyncParameterClient(self.node, "player")

    def _on_message(self, topic: str, data: bytes, info: dict) -> None:
        self.received[topic].append((info["received_timestamp"], data))

    def count(self) -> int:
        return sum(len(v) for v in self.received.values())

    def matched(self) -> bool:
        return all(s.get_publisher_count() >= 1 for s in self.subscriptions)


def make_player(context, bag: Path | str, **overrides) -> Player:
    params = [Parameter("bag_path", value=str(bag))]
    params += [Parameter(name, value=value) for name, value in overrides.items()]
    return Player(context=context, parameter_overrides=params)


def start_when_matched(probe: Probe, player: Player) -> None:
    wait_for(probe.matched, 10, "the probe to match the player's publishers")
    wait_for(lambda: all(player.count_subscribers(t) >= 1 for t in probe.received), 10, "discovery")
    assert set_remote(probe.client, "paused", False).successful


def timing_errors_ms(
    received: list[tuple[int, bytes]], recorded: list[tuple[int, bytes]], rate: float
):
    """Largest error of the intervals between consecutive messages, and of each message's time
    since the first, between playback (receive times) and the bag (divided by ``rate``)."""
    got = [t for t, _ in received]
    want = [t / rate for t, _ in recorded]
    got_steps = [b - a for a, b in pairwise(got)]
    want_steps = [b - a for a, b in pairwise(want)]
    intervals = max(abs(g - w) for g, w in zip(got_steps, want_steps, strict=True))
    offsets = max(abs((g - got[0]) - (w - want[0])) for g, w in zip(got, want, strict=True))
    return intervals / 1e6, offsets / 1e6


# The pacing thread sleeps between messages; on a busy 2-CPU machine the kernel can wake it a
# few ms late (measured: median 0.17 ms, rare outliers of 3-6 ms while other test suites ran).
# A rerun separates that from a real timing fault, which fails every run.
TIMING_RERUNS = pytest.mark.flaky(reruns=2)


@TIMING_RERUNS
def test_playback_matches_bag_bytes_and_timing(tmp_path):
    content = write_poses(tmp_path / "bag", 200)
    with ros_context() as context:
        player = make_player(context, tmp_path / "bag", topics=TOPICS, paused=True)
        probe = Probe(context, TOPICS)
        with spinning(context, player, probe.node):
            start_when_matched(probe, player)
            wait_for(lambda: probe.done[-1:] == [True], 10, "~/done to turn true")
            wait_for(lambda: probe.count() == 400, 5, "all 400 messages")
            assert probe.status.values["state"] == "done"
            assert probe.status.values["messages_published"] == "400"
        player.destroy_node()
        probe.node.destroy_node()
    errors = {}
    for topic in TOPICS:
        received, recorded = probe.received[topic], content[topic]
        assert [d for _, d in received] == [d for _, d in recorded]
        errors[topic] = timing_errors_ms(received, recorded, 1.0)
        assert errors[topic][0] < 5.0, errors
        assert errors[topic][1] < 5.0, errors
    # Across topics too: merged by receive time, the messages come in the bag's order.
    merged = sorted((t, d) for topic in TOPICS for t, d in probe.received[topic])
    in_bag = sorted((t, d) for topic in TOPICS for t, d in content[topic])
    assert [d for _, d in merged] == [d for _, d in in_bag]
    assert probe.chatter == [], "a topic left out of `topics` was played"
    print(f"player timing error (max interval ms, max offset ms): {errors}")


@TIMING_RERUNS
def test_rate_start_offset_pause_and_rate_change(tmp_path):
    content = write_poses(tmp_path / "bag", 100)
    with ros_context() as context:
        player = make_player(
            context, tmp_path / "bag", topics=["/pose_a"], rate=4.0, start_offset=0.5, paused=True
        )
        probe = Probe(context, ["/pose_a"])
        with spinning(context, player, probe.node):
            start_when_matched(probe, player)
            wait_for(lambda: probe.done[-1:] == [True], 10, "~/done")
            # From 0.5 s on: messages 50..99, at 4x, so 0.5 s of bag in 0.125 s.
            recorded = content["/pose_a"][50:]
            received = probe.received["/pose_a"]
            assert [d for _, d in received] == [d for _, d in recorded]
            interval_error, offset_error = timing_errors_ms(received, recorded, 4.0)
            assert interval_error < 5.0 and offset_error < 5.0

            # Play again from the start at 1x, pause for 0.5 s midway, then go on at 2x.
            received.clear()
            client = probe.client
            assert set_remote(client, "paused", True).successful
            assert set_remote(client, "rate", 1.0).successful
            assert set_remote(client, "start_offset", 0.0).successful
            wait_for(lambda: probe.done[-1:] == [False], 5, "~/done to turn false")
            assert set_remote(client, "paused", False).successful
            wait_for(lambda: len(received) >= 30, 5, "30 messages")
            assert set_remote(client, "paused", True).successful
            held = len(received)
            time.sleep(0.5)
            assert len(received) <= held + 1  # at most the one that was due already
            assert probe.status.values["state"] == "paused"
            assert set_remote(client, "rate", 2.0).successful
            resumed = time.monotonic()
            assert set_remote(client, "paused", False).successful
            wait_for(lambda: probe.done[-1:] == [True], 10, "~/done after the pause")
            rest = 100 - held
            # The rest of the bag at 2x takes about rest * 5 ms.
            assert time.monotonic() - resumed == pytest.approx(rest * 0.005, abs=0.1)
            assert [d for _, d in received] == [d for _, d in content["/pose_a"]]
        player.destroy_node()
        probe.node.destroy_node()


def test_wait_for_subscribers_holds_the_first_message_until_every_reader_is_matched(tmp_path):
    content = write_poses(tmp_path / "bag", 50)
    with ros_context() as context:
        player = make_player(context, tmp_path / "bag", topics=TOPICS, wait_for_subscribers=2)
        probe = Probe(context, TOPICS)
        with spinning(context, player, probe.node) as executor:
            wait_for(probe.matched, 10, "the probe to match the player's publishers")
            wait_for(lambda: probe.status.values.get("state") == "waiting", 10, "state waiting")
            time.sleep(0.5)
            assert probe.count() == 0, "played before the second reader was matched"
            late = Node("late_reader", context=context)
            late_received: dict[str, list[bytes]] = {t: [] for t in TOPICS}
            for topic in TOPICS:
                late.create_subscription(
                    PoseStamped, topic, late_received[topic].append, RELIABLE, raw=True
                )
            executor.add_node(late)
            wait_for(lambda: probe.done[-1:] == [True], 10, "~/done to turn true")
            wait_for(lambda: probe.count() == 100, 5, "all 100 messages at the probe")
            wait_for(lambda: sum(map(len, late_received.values())) == 100, 5, "the late reader")
            assert probe.status.values["state"] == "done"
        player.destroy_node()
        probe.node.destroy_node()
        late.destroy_node()
    for topic in TOPICS:
        recorded = [d for _, d in content[topic]]
        assert [d for _, d in probe.received[topic]] == recorded
        assert late_received[topic] == recorded


def test_loop_repeats_until_switched_off(tmp_path):
    content = write_poses(tmp_path / "bag", 5)
    with ros_context() as context:
        player = make_player(context, tmp_path / "bag", topics=["/pose_b"], loop=True, paused=True)
        probe = Probe(context, ["/pose_b"])
        with spinning(context, player, probe.node):
            start_when_matched(probe, player)
            wait_for(lambda: probe.count() >= 15, 5, "three passes")
            assert probe.done[-1] is False
            assert set_remote(probe.client, "loop", False).successful
            wait_for(lambda: probe.done[-1:] == [True], 5, "~/done after the last pass")
        player.destroy_node()
        probe.node.destroy_node()
    data = [d for _, d in probe.received["/pose_b"]]
    assert data[:15] == [d for _, d in content["/pose_b"]] * 3


def test_latched_topic_is_replayed_latched(tmp_path):
    forever = QosTime(9223372036, 854775807)
    latched = Qos(
        QosHistory.KEEP_LAST,
        1,
        QosReliability.RELIABLE,
        QosDurability.TRANSIENT_LOCAL,
        forever,
        forever,
        QosLiveliness.AUTOMATIC,
        forever,
        False,
    )
    text = serialize(T["std_msgs/msg/String"](data="<robot/>"), "std_msgs/msg/String")
    with BagWriter(tmp_path / "bag") as bag:
        bag.add_topic("/robot_description", "std_msgs/msg/String", offered_qos=[latched])
        bag.write("/robot_description", 5, text)
    with ros_context() as context:
        player = make_player(context, tmp_path / "bag")
        late = Node("late", context=context)
        done, got = [], []
        late.create_subscription(Bool, "/player/done", lambda m: done.append(m.data), LATCHED)
        with spinning(context, player, late):
            wait_for(lambda: done[-1:] == [True], 10, "~/done")
            # Subscribed only after the playback ended: gets the message from the publisher's
            # transient-local history.
            qos = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)
            late.create_subscription(String, "/robot_description", got.append, qos, raw=True)
            wait_for(lambda: got, 5, "the latched message")
        assert got == [text]
        player.destroy_node()
        late.destroy_node()


def test_bad_bags_are_reported_and_the_node_stays_up(tmp_path):
    write_poses(tmp_path / "good", 20)
    with BagWriter(tmp_path / "empty") as bag:
        bag.add_topic("/pose_a", POSE)
    corrupt = tmp_path / "corrupt.mcap"
    corrupt.write_bytes(b"\x89MCAP0\r\n" + b"\x00garbage" * 100)
    missing = tmp_path / "missing"
    with ros_context() as context:
        player = make_player(context, missing)
        probe = Probe(context, ["/pose_a"])
        with spinning(context, player, probe.node):
            status = probe.status

            def reported(path: Path, problem: str) -> None:
                wait_for(
                    lambda: status.level == DiagnosticStatus.ERROR and problem in status.message,
                    5,
                    f"an error status naming '{problem}'",
                )
                assert str(path) in status.message
                assert status.values["state"] == "error"

            reported(missing, "does not exist")
            assert set_remote(probe.client, "bag_path", str(tmp_path / "empty")).successful
            reported(tmp_path / "empty", "holds no messages")
            assert set_remote(probe.client, "bag_path", str(corrupt)).successful
            reported(corrupt, "is not a readable bag")
            assert set_remote(probe.client, "topics", ["/pose_a", "/ball"]).successful
            assert set_remote(probe.client, "bag_path", str(tmp_path / "good")).successful
            reported(tmp_path / "good", "has no topic /ball")

            # Invalid values are refused and change nothing.
            rejected = set_remote(probe.client, "rate", 0.0)
            assert not rejected.successful and "out of range" in rejected.reason
            rejected = set_remote(probe.client, "topics", ["pose_a"])
            assert not rejected.successful and "absolute topic names" in rejected.reason
            assert get_remote(probe.client, "rate") == 1.0
            assert get_remote(probe.client, "topics") == ["/pose_a", "/ball"]

            # Still up: a good selection plays the good bag to the end.
            assert set_remote(probe.client, "paused", True).successful
            assert set_remote(probe.client, "topics", ["/pose_a"]).successful
            start_when_matched(probe, player)
            wait_for(lambda: probe.done[-1:] == [True], 5, "~/done for the good bag")
            assert len(probe.received["/pose_a"]) == 20
            assert status.level == DiagnosticStatus.OK
        player.destroy_node()
        probe.node.destroy_node()


def test_process_refuses_to_start_with_an_invalid_parameter():
    done = subprocess.run(
        [str(Path(sys.executable).with_name("player")), "--ros-args", "-p", "rate:=0.0"],
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert done.returncode == 1
    assert "node 'player' refuses to start" in done.stderr
    assert "'rate'" in done.stderr
    assert "out of range" in done.stderr
