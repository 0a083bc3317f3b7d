"""Node `recorder` with real DDS: no loss at 1 kHz, QoS matching, signals, refusing to overwrite."""

import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.duration import Duration as RclpyDuration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from ros_helpers import StatusProbe, ros_context, spinning, wait_for
from rosbags.interfaces import QosDurability
from sensor_msgs.msg import JointState
from std_msgs.msg import String

from dmp_kick.bag.io import BagError
from dmp_kick.bag.reader import BagReader
from dmp_kick.nodes.recorder import DRAIN_LIMIT, Recorder

JOINT_NAMES = [f"Joint{j:02d}" for j in range(25)]
RECORDER = Path(sys.executable).with_name("recorder")


def joint_state(i: int) -> bytes:
    msg = JointState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(i * 1_000_000, 1_000_000_000)
    msg.name = JOINT_NAMES
    msg.position = [0.001 * i + j for j in range(25)]
    msg.velocity = [0.01 * j for j in range(25)]
    msg.effort = []
    return serialize_message(msg)


def padded(data: bytes) -> bytes:
    return data + b"\x00" * (-len(data) % 4)


def make_recorder(context, bag: Path, **overrides) -> Recorder:
    params = [Parameter("bag_path", value=str(bag)), Parameter("discovery_period", value=0.1)]
    params += [Parameter(name, value=value) for name, value in overrides.items()]
    return Recorder(context=context, parameter_overrides=params)


@pytest.mark.slow
def test_records_a_1khz_joint_state_stream_for_30_s_without_loss(tmp_path):
    count = 30_000
    frames = [joint_state(i) for i in range(count)]
    bag = tmp_path / "joints"
    # Two contexts, so that publisher and recorder are separate DDS participants, as two
    # processes would be.
    with ros_context() as recorder_context, ros_context() as talker_context:
        recorder = make_recorder(recorder_context, bag, topics=["/joint_states"])
        talker = Node("joint_talker", context=talker_context)
        qos = QoSProfile(depth=count, reliability=ReliabilityPolicy.RELIABLE)
        publisher = talker.create_publisher(JointState, "/joint_states", qos)
        with spinning(recorder_context, recorder):
            wait_for(lambda: publisher.get_subscription_count() >= 1, 15, "the recorder")
            start = time.monotonic()
            # Absolute deadlines: a late message is sent at once, so the rate stays 1 kHz.
            for i, frame in enumerate(frames):
                delay = start + i * 1e-3 - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                publisher.publish(frame)
            sending = time.monotonic() - start
            behind = count - recorder.message_count
            wait_for(lambda: recorder.message_count >= count, 30, "every message in the bag")
        recorder.close()
        talker.destroy_node()
        recorder.destroy_node()
    assert sending == pytest.approx(30.0, abs=0.5)

    with BagReader(bag) as reader:
        assert reader.topics["/joint_states"].count == count
        recorded = list(reader.messages())
    assert [m.data for m in recorded] == frames
    stamps = [m.timestamp_ns for m in recorded]
    assert stamps == sorted(stamps)
    assert (stamps[-1] - stamps[0]) / 1e9 == pytest.approx(sending, abs=0.5)

    # The independent reader sees the same messages.
    (mcap_file,) = bag.glob("*.mcap")
    with mcap_file.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        decoded = list(reader.iter_decoded_messages())
    assert [m.data for _, _, m, _ in decoded] == frames
    assert {(s.name, s.encoding, c.topic, c.message_encoding) for s, c, _, _ in decoded} == {
        ("sensor_msgs/msg/JointState", "ros2msg", "/joint_states", "cdr")
    }
    for i in (0, 12_345, count - 1):
        msg = decoded[i][3]
        assert list(msg.name) == JOINT_NAMES
        assert list(msg.position) == pytest.approx([0.001 * i + j for j in range(25)])
        assert msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec == i * 1_000_000
    print(
        f"1 kHz for {sending:.2f} s: {count} sent, {len(recorded)} recorded, {behind} still queued"
    )


def test_a_backlog_is_taken_many_messages_per_callback(tmp_path):
    """A recorder that fell behind catches up: each callback takes up to DRAIN_LIMIT messages of
    its topic that DDS already holds, instead of one per executor wake."""
    count = 1000
    frames = [joint_state(i) for i in range(count)]
    bag = tmp_path / "burst"
    with ros_context() as recorder_context, ros_context() as talker_context:
        recorder = make_recorder(recorder_context, bag, topics=["/burst"])
        talker = Node("burst_talker", context=talker_context)
        qos = QoSProfile(depth=count, reliability=ReliabilityPolicy.RELIABLE)
        publisher = talker.create_publisher(JointState, "/burst", qos)
        executor = SingleThreadedExecutor(context=recorder_context)
        executor.add_node(recorder)
        deadline = time.monotonic() + 15
        while publisher.get_subscription_count() < 1 or "/burst" not in recorder.recorded_topics:
            assert time.monotonic() < deadline, "the recorder did not subscribe to /burst"
            executor.spin_once(timeout_sec=0.05)
        for frame in frames:
            publisher.publish(frame)
        # Not spinning meanwhile: every message waits in the recorder's DDS reader.
        assert publisher.wait_for_all_acked(RclpyDuration(seconds=10))
        wakes = 0
        while recorder.received_count < count and wakes < count:
            executor.spin_once(timeout_sec=0.05)
            wakes += 1
        wait_for(lambda: recorder.message_count == count, 10, "the writer")
        executor.shutdown()
        recorder.close()
        talker.destroy_node()
        recorder.destroy_node()
    print(f"{count} queued messages taken in {wakes} executor wakes")
    # ceil(1000 / 64) = 16 callbacks; a few more wakes may be the node's timers. One message a
    # wake, as rclpy hands them out, would be 1000.
    assert wakes <= math.ceil(count / DRAIN_LIMIT) + 4 <= 20
    with BagReader(bag) as reader:
        assert [m.data for m in reader.messages()] == frames


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_all_topics_with_latched_and_best_effort_publishers(tmp_path, storage):
    bag = tmp_path / "all"
    with ros_context() as context:
        talker = Node("talker", context=context)
        latched_qos = QoSProfile(
            depth=1,
            reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL,
        )
        latched = talker.create_publisher(String, "/latched", latched_qos)
        latched.publish(String(data="sent before the recorder existed"))
        best_effort_qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT)
        best_effort = talker.create_publisher(String, "/best_effort", best_effort_qos)
        recorder = make_recorder(context, bag, storage=storage)
        status = StatusProbe(talker, "/recorder/status")
        with spinning(context, recorder, talker):
            wanted = {"/latched", "/best_effort"}
            wait_for(lambda: wanted <= set(recorder.recorded_topics), 10, "both topics")
            wait_for(lambda: best_effort.get_subscription_count() >= 1, 10, "matching")
            sent = [serialize_message(String(data=f"{i}")) for i in range(20)]
            for data in sent:
                best_effort.publish(data)
                time.sleep(0.005)
            wait_for(lambda: recorder.message_count >= 21, 5, "the messages")
            wait_for(lambda: int(status.values.get("messages_written", 0)) >= 21, 5, "the status")
        recorder.close()
        recorder.destroy_node()
        talker.destroy_node()
    assert status.values["storage"] == storage
    metadata = yaml.safe_load((bag / "metadata.yaml").read_text())
    assert metadata["rosbag2_bagfile_information"]["storage_identifier"] == storage
    with BagReader(bag) as reader:
        topics = reader.topics
        # Left out: the default exclude_topics and the recorder's own status.
        assert not {"/rosout", "/parameter_events", "/recorder/status"} & topics.keys()
        assert [m.data for m in reader.messages(["/best_effort"])] == sent
        (first,) = reader.messages(["/latched"])
        assert reader.deserialize(first).data == "sent before the recorder existed"
    # Kept for the player, which replays such a topic latched.
    assert [q.durability for q in topics["/latched"].offered_qos] == [QosDurability.TRANSIENT_LOCAL]


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_signal_mid_recording_leaves_a_closed_readable_bag(tmp_path, signum):
    bag = tmp_path / "signalled"
    process = subprocess.Popen(
        [
            str(RECORDER),
            *("--ros-args", "-p", f"bag_path:={bag}", "-p", "topics:=[/chatter]"),
            *("-p", "discovery_period:=0.1", "-p", "status_period:=0.1"),
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        with ros_context() as context:
            talker = Node("chatter_talker", context=context)
            qos = QoSProfile(depth=10_000, reliability=ReliabilityPolicy.RELIABLE)
            publisher = talker.create_publisher(String, "/chatter", qos)
            status = StatusProbe(talker, "/recorder/status")
            sent: list[bytes] = []

            def send(n: int) -> None:
                for _ in range(n):
                    sent.append(serialize_message(String(data=f"message {len(sent)}")))
                    publisher.publish(sent[-1])
                    time.sleep(0.002)

            with spinning(context, talker):
                wait_for(lambda: publisher.get_subscription_count() >= 1, 20, "the recorder")
                send(300)
                wait_for(lambda: status.values.get("messages_written") == "300", 10, "300 written")
                confirmed = 300
                # Signal while the stream goes on: what was in flight may or may not be kept.
                send(50)
                process.send_signal(signum)
                send(100)
            talker.destroy_node()
        _, err = process.communicate(timeout=20)
    finally:
        process.kill()
    assert process.returncode == 0, err
    assert "closed" in err
    assert (bag / "metadata.yaml").is_file()
    with BagReader(bag) as reader:
        recorded = [m.data for m in reader.messages()]
        assert reader.message_count == len(recorded)
    assert len(recorded) >= confirmed
    # Between processes DDS pads the CDR payload to 4 bytes; otherwise the bytes are the same.
    assert recorded == [padded(data) for data in sent[: len(recorded)]]


def test_refuses_to_overwrite_an_existing_bag(tmp_path):
    existing = tmp_path / "existing"
    existing.mkdir()
    (existing / "keep.txt").write_text("precious")
    with ros_context() as context, pytest.raises(BagError, match="already exists; refusing"):
        make_recorder(context, existing)
    done = subprocess.run(
        [str(RECORDER), "--ros-args", "-p", f"bag_path:={existing}"],
        capture_output=True,
        text=True,
        timeout=30,
    )
    assert done.returncode == 1
    assert f"bag {existing}: already exists; refusing to overwrite it" in done.stderr
    assert [p.name for p in existing.iterdir()] == ["keep.txt"]
    assert (existing / "keep.txt").read_text() == "precious"


@pytest.mark.parametrize(
    ("urdf", "derive", "expected_tf"),
    [("nao", True, 5), ("<robot><joint", True, 0), ("nao", False, 0)],
    ids=["derived", "bad-urdf", "off"],
)
def test_transforms_derived_into_the_bag_from_the_urdf_joints_and_poses(
    tmp_path, urdf, derive, expected_tf
):
    from geometry_msgs.msg import PoseStamped

    from dmp_kick.model.nao_table import joint_names
    from dmp_kick.model.urdf import build_urdf

    bag = tmp_path / "tf"
    latched_qos = QoSProfile(
        depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
    )
    with ros_context() as context:
        talker = Node("robot", context=context)
        description = talker.create_publisher(String, "/robot_description", latched_qos)
        description.publish(String(data=build_urdf() if urdf == "nao" else urdf))
        joints = talker.create_publisher(JointState, "/joint_states", 10)
        poses = {
            t: talker.create_publisher(PoseStamped, t, 10)
            for t in ("/sim/torso_pose", "/sim/ball_pose")
        }
        recorder = make_recorder(context, bag, derive_transforms=derive)
        status = StatusProbe(talker, "/recorder/status")
        with spinning(context, recorder, talker):
            wanted = {"/robot_description", "/joint_states", *poses}
            wait_for(lambda: wanted <= set(recorder.recorded_topics), 10, "the topics")
            wait_for(lambda: joints.get_subscription_count() >= 1, 10, "matching")
            wait_for(lambda: recorder.message_count >= 1, 10, "the URDF")
            for i in range(5):
                state = JointState(name=list(joint_names()), position=[0.01 * i] * 26)
                state.header.stamp.sec = 3 + i
                joints.publish(state)
                for publisher in poses.values():
                    pose = PoseStamped()
                    pose.header.stamp.sec, pose.header.frame_id = 3 + i, "base_footprint"
                    pose.pose.orientation.w = 1.0
                    publisher.publish(pose)
            wait_for(
                lambda: recorder.message_count >= 16 + expected_tf + (expected_tf > 0), 10, "all"
            )
            wait_for(lambda: int(status.values.get("messages_written", 0)) >= 16, 5, "the status")
        recorder.close()
        recorder.destroy_node()
        talker.destroy_node()
    with BagReader(bag) as reader:
        topics = reader.topics
        assert topics["/joint_states"].count == 5  # recorded whatever happened to the URDF
        if expected_tf:
            assert topics["/tf"].count == 5
            assert topics["/tf_static"].count == 1
            assert status.values["derived /tf"] == "5"
            last = reader.deserialize(list(reader.messages(["/tf"]))[-1])
            assert {t.header.stamp.sec for t in last.transforms} == {7}
            assert len(last.transforms) == 2 + 26  # torso, ball, every moving joint
        else:
            assert not {"/tf", "/tf_static"} & topics.keys()
            assert not [key for key in status.values if key.startswith("derived")]
