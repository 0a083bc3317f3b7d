"""Demonstration bags: the shipped ones read by an independent mcap reader, reproduced by
`dmp-kick make-demo`, and read back (and refused) by read_demonstration_bag."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from dmp_kick.bag.demonstration import (
    DEMONSTRATION_TOPICS,
    FOOT_TOPIC,
    PELVIS_TOPIC,
    POSE_TYPE,
    RECORDING_START_NS,
    pose_message,
    read_demonstration_bag,
    write_demonstration_bag,
)
from dmp_kick.bag.io import BagError, Storage, deserialize, serialize, typestore
from dmp_kick.bag.writer import BagWriter
from dmp_kick.core.demonstration import STYLES, make_demonstration
from dmp_kick.resources import demonstration_bag

SAMPLES = {"instep": 481, "quick": 401, "power": 295}


def raw_messages(bag: Path) -> list[tuple[str, str, int, int, bytes]]:
    """(topic, schema, log time, publish time, CDR bytes) of every message, in file order."""
    with (bag / f"{bag.name}.mcap").open("rb") as stream:
        reader = make_reader(stream)
        return [
            (channel.topic, schema.name, message.log_time, message.publish_time, message.data)
            for schema, channel, message in reader.iter_messages(log_time_order=False)
        ]


def metadata(bag: Path) -> dict:
    return yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]


@pytest.mark.parametrize("style", sorted(STYLES))
def test_shipped_bag_read_by_the_mcap_library(style):
    bag = demonstration_bag(style)
    demo = make_demonstration(style)
    stamps: dict[str, list[int]] = {topic: [] for topic in DEMONSTRATION_TOPICS}
    with (bag / f"{style}.mcap").open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        for schema, channel, message, pose in reader.iter_decoded_messages():
            assert schema.name == POSE_TYPE
            assert channel.message_encoding == "cdr"
            assert pose.header.frame_id == "support_sole"
            stamp = pose.header.stamp.sec * 1_000_000_000 + pose.header.stamp.nanosec
            # The bag time is the sample's stamp, as recording a replay would give.
            assert message.log_time == stamp
            q = pose.pose.orientation
            if channel.topic == PELVIS_TOPIC:
                assert (q.x, q.y, q.z, q.w) == (0.0, 0.0, 0.0, 1.0)  # the erect torso
            else:  # the kicking sole, as synthesised
                wanted = demo.foot_orientation[len(stamps[FOOT_TOPIC])]
                assert np.allclose([q.w, q.x, q.y, q.z], wanted, rtol=0.0, atol=1e-12)
            stamps[channel.topic].append(stamp)
    assert stamps[FOOT_TOPIC] == stamps[PELVIS_TOPIC]
    assert len(stamps[FOOT_TOPIC]) == SAMPLES[style]
    steps = np.diff(stamps[FOOT_TOPIC])
    assert steps.min() == steps.max() == 5_000_000  # 200 Hz, ≥ 100 Hz as msg_docs/README.md asks
    assert stamps[FOOT_TOPIC][0] == RECORDING_START_NS
    info = metadata(bag)
    assert info["version"] == 9
    assert info["storage_identifier"] == "mcap"
    assert info["message_count"] == 2 * SAMPLES[style]
    counts = {
        t["topic_metadata"]["name"]: t["message_count"] for t in info["topics_with_message_count"]
    }
    assert counts == {topic: SAMPLES[style] for topic in DEMONSTRATION_TOPICS}
    assert {t["topic_metadata"]["type"] for t in info["topics_with_message_count"]} == {POSE_TYPE}


def test_make_demo_reproduces_the_shipped_bags(tmp_path):
    cli = Path(sys.executable).with_name("dmp-kick")
    done = subprocess.run(
        [str(cli), "make-demo", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    for style in sorted(STYLES):
        made, shipped = raw_messages(tmp_path / style), raw_messages(demonstration_bag(style))
        assert len(made) == len(shipped) == 2 * SAMPLES[style]
        assert [m[:4] for m in made] == [m[:4] for m in shipped]  # topics, types, times
        # Positions to 1e-12 m: another CPU ends the demonstration's arithmetic in other last
        # bits (an AMD EPYC differed from an Intel Xeon in 13 of 1764 messages, by <= 3e-17 m).
        (made_frames, made_values), (frames, values) = pose_values(made), pose_values(shipped)
        assert made_frames == frames
        assert np.allclose(made_values, values, rtol=0.0, atol=1e-12)
        assert metadata(tmp_path / style) == metadata(demonstration_bag(style))


def pose_values(messages: list[tuple[str, str, int, int, bytes]]) -> tuple[list[str], np.ndarray]:
    """Frame id, and stamp, position and orientation, of every PoseStamped."""
    frames, rows = [], []
    for _, schema, _, _, data in messages:
        pose = deserialize(data, schema)
        p, q, stamp = pose.pose.position, pose.pose.orientation, pose.header.stamp
        frames.append(pose.header.frame_id)
        rows.append([stamp.sec, stamp.nanosec, p.x, p.y, p.z, q.x, q.y, q.z, q.w])
    return frames, np.array(rows)


@pytest.mark.parametrize("storage", list(Storage))
def test_written_bag_reads_back_exactly(tmp_path, storage):
    demo = make_demonstration("power")
    bag = write_demonstration_bag(tmp_path / "power", demo, storage)
    times, foot, pelvis, orientation = read_demonstration_bag(bag)
    np.testing.assert_allclose(times, demo.times, rtol=0, atol=1e-12)
    assert np.array_equal(foot, demo.foot)
    assert np.array_equal(pelvis, demo.pelvis)
    assert np.array_equal(orientation, demo.foot_orientation)


def write_poses(path: Path, poses: dict[str, list[tuple[int, object]]], msgtype: str = POSE_TYPE):
    with BagWriter(path) as writer:
        for topic, messages in poses.items():
            writer.add_topic(topic, msgtype)
            for stamp, message in messages:
                writer.write(topic, stamp, serialize(message, msgtype))
    return path


def test_unpaired_stamps_are_dropped(tmp_path):
    at = np.array([0.0, -0.1, 0.0])
    bag = write_poses(
        tmp_path / "bag",
        {
            FOOT_TOPIC: [(s, pose_message(s, at)) for s in (10, 20, 30)],
            PELVIS_TOPIC: [(s, pose_message(s, at)) for s in (20, 30, 40)],
        },
    )
    times, foot, _, orientation = read_demonstration_bag(bag)
    assert times.tolist() == pytest.approx([0.0, 1e-8])
    assert foot.shape == (2, 3)
    assert orientation.tolist() == [[1.0, 0.0, 0.0, 0.0]] * 2


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (
            lambda at: {
                FOOT_TOPIC: [(1, pose_message(1, at, frame_id="base_footprint"))],
                PELVIS_TOPIC: [(1, pose_message(1, at))],
            },
            f"{FOOT_TOPIC} has a pose in frame 'base_footprint' (stamp 0.000 s), not "
            "'support_sole'",
        ),
        (
            lambda at: {
                FOOT_TOPIC: [(1, pose_message(1, at))],
                PELVIS_TOPIC: [(2, pose_message(2, at))],
            },
            "foot and pelvis poses share no stamps: nothing to learn from",
        ),
        (
            lambda at: {FOOT_TOPIC: [(1, pose_message(1, at))]},
            f"has no topic {PELVIS_TOPIC} (it holds {FOOT_TOPIC})",
        ),
    ],
    ids=["frame", "no-shared-stamp", "missing-topic"],
)
def test_bad_bags_are_refused_with_the_reason(tmp_path, content, message):
    bag = write_poses(tmp_path / "bad", content(np.zeros(3)))
    with pytest.raises(BagError) as error:
        read_demonstration_bag(bag)
    assert message in str(error.value)
    assert str(error.value).startswith(f"bag {bag}: ")


def test_wrong_message_type_is_refused(tmp_path):
    text = typestore().types["std_msgs/msg/String"](data="kick")
    bag = write_poses(
        tmp_path / "strings",
        {topic: [(1, text)] for topic in DEMONSTRATION_TOPICS},
        "std_msgs/msg/String",
    )
    with pytest.raises(BagError, match=f"{FOOT_TOPIC} holds std_msgs/msg/String, not {POSE_TYPE}"):
        read_demonstration_bag(bag)
