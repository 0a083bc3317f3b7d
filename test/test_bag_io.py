"""Bag helpers: round trips in both storages, metadata, and a clear BagError for bad input."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)

from dmp_kick.bag.io import BagError, RawMessage, Storage, deserialize, serialize, typestore
from dmp_kick.bag.reader import BagReader
from dmp_kick.bag.writer import BagWriter

T = typestore().types
POSE = "geometry_msgs/msg/PoseStamped"
JOINTS = "sensor_msgs/msg/JointState"


def header(i: int):
    stamp = T["builtin_interfaces/msg/Time"](sec=i // 100, nanosec=(i % 100) * 10_000_000)
    return T["std_msgs/msg/Header"](stamp=stamp, frame_id="base_footprint")


def pose(i: int) -> bytes:
    msg = T[POSE](
        header=header(i),
        pose=T["geometry_msgs/msg/Pose"](
            position=T["geometry_msgs/msg/Point"](x=0.01 * i, y=-0.1, z=0.02),
            orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
        ),
    )
    return serialize(msg, POSE)


def joints(i: int) -> bytes:
    msg = T[JOINTS](
        header=header(i),
        name=["LHipPitch", "RHipPitch"],
        position=np.array([0.1 * i, -0.1 * i]),
        velocity=np.zeros(2),
        effort=np.zeros(0),
    )
    return serialize(msg, JOINTS)


def write_sample(path: Path, storage: Storage | str = Storage.MCAP) -> list[RawMessage]:
    """50 PoseStamped and 50 JointState, interleaved 5 ms apart."""
    sent = []
    with BagWriter(path, storage=storage) as bag:
        bag.add_topic("/pose", POSE)
        bag.add_topic("/joint_states", JOINTS)
        for i in range(50):
            for k, (topic, msgtype, data) in enumerate(
                [("/pose", POSE, pose(i)), ("/joint_states", JOINTS, joints(i))]
            ):
                t = 1_000_000_000 + i * 10_000_000 + k * 5_000_000
                bag.write(topic, t, data)
                sent.append(RawMessage(topic, msgtype, t, data))
        assert bag.message_count == 100
    return sent


@pytest.mark.parametrize("storage", list(Storage))
def test_round_trip_keeps_bytes_times_and_order(tmp_path, storage):
    sent = write_sample(tmp_path / "bag", storage)
    with BagReader(tmp_path / "bag") as bag:
        assert set(bag.topics) == {"/pose", "/joint_states"}
        assert bag.topics["/pose"].msgtype == POSE
        assert bag.topics["/pose"].count == 50
        assert bag.message_count == 100
        assert (bag.start_ns, bag.end_ns) == (sent[0].timestamp_ns, sent[-1].timestamp_ns)
        assert list(bag.messages()) == sent
        assert list(bag.messages(["/pose"])) == [m for m in sent if m.topic == "/pose"]
        later = list(bag.messages(start_ns=sent[10].timestamp_ns))
        assert later == sent[10:]
        decoded = bag.deserialize(next(bag.messages(["/joint_states"])))
        assert list(decoded.name) == ["LHipPitch", "RHipPitch"]
        assert decoded.header.frame_id == "base_footprint"


@pytest.mark.parametrize(("storage", "suffix"), [(Storage.MCAP, ".mcap"), ("sqlite3", ".db3")])
def test_metadata_is_v9_and_bare_storage_files_open(tmp_path, storage, suffix):
    sent = write_sample(tmp_path / "bag", storage)
    metadata = yaml.safe_load((tmp_path / "bag" / "metadata.yaml").read_text())
    info = metadata["rosbag2_bagfile_information"]
    assert info["version"] == 9
    assert info["storage_identifier"] == Storage(storage).value
    assert info["message_count"] == 100
    (storage_file,) = (tmp_path / "bag").glob(f"*{suffix}")
    with BagReader(storage_file) as bag:
        assert list(bag.messages()) == sent


def test_offered_qos_round_trips(tmp_path):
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
    with BagWriter(tmp_path / "bag") as bag:
        bag.add_topic("/description", "std_msgs/msg/String", offered_qos=[latched])
        bag.write(
            "/description", 1, serialize(T["std_msgs/msg/String"](data="x"), "std_msgs/msg/String")
        )
    with BagReader(tmp_path / "bag") as bag:
        assert bag.topics["/description"].offered_qos == (latched,)


def test_deserialize_serialize_inverse():
    data = pose(7)
    assert serialize(deserialize(data, POSE), POSE) == data


def test_writer_refuses_to_overwrite(tmp_path):
    existing = tmp_path / "bag"
    write_sample(existing)
    before = sorted(p.read_bytes() for p in existing.iterdir())
    with pytest.raises(BagError, match="already exists; refusing to overwrite") as err:
        BagWriter(existing)
    assert err.value.path == existing
    assert sorted(p.read_bytes() for p in existing.iterdir()) == before
    (tmp_path / "file").write_text("keep me")
    with pytest.raises(BagError, match="already exists"):
        BagWriter(tmp_path / "file", storage="sqlite3")
    assert (tmp_path / "file").read_text() == "keep me"


def test_writer_rejects_unknown_types_and_topics(tmp_path):
    with BagWriter(tmp_path / "bag") as bag:
        with pytest.raises(BagError, match=r"my_msgs/msg/Nope .*not a known message type"):
            bag.add_topic("/x", "my_msgs/msg/Nope")
        bag.add_topic("/y", "std_msgs/msg/String")
        with pytest.raises(BagError, match="topic /y was added already"):
            bag.add_topic("/y", "std_msgs/msg/String")
        with pytest.raises(BagError, match="topic /z was not added"):
            bag.write("/z", 0, b"")


def make_empty(folder: Path) -> Path:
    with BagWriter(folder / "bag") as bag:
        bag.add_topic("/pose", POSE)
    return folder / "bag"


def make_garbage(suffix: str):
    def make(folder: Path) -> Path:
        path = folder / f"bag{suffix}"
        path.write_bytes(b"\x89not a bag at all" * 64)
        return path

    return make


def make_truncated(folder: Path) -> Path:
    write_sample(folder / "bag")
    (data,) = (folder / "bag").glob("*.mcap")
    data.write_bytes(data.read_bytes()[: data.stat().st_size // 2])
    return folder / "bag"


def make_bad_metadata(folder: Path) -> Path:
    write_sample(folder / "bag")
    (folder / "bag" / "metadata.yaml").write_text("rosbag2_bagfile_information: [")
    return folder / "bag"


def make_unclosed(folder: Path) -> Path:
    write_sample(folder / "bag")
    (folder / "bag" / "metadata.yaml").unlink()
    return folder / "bag"


@pytest.mark.parametrize(
    ("make", "problem"),
    [
        (lambda folder: folder / "nope", "does not exist"),
        (make_empty, "holds no messages"),
        (make_garbage(".mcap"), "is not a readable bag (File magic is invalid"),
        (make_garbage(".db3"), "is not a readable bag"),
        (make_garbage(".txt"), "is not a readable bag (Unrecognized storage format"),
        (make_truncated, "is not a readable bag"),
        (make_bad_metadata, "is not a readable bag (Could not load YAML"),
        (make_unclosed, "is a directory without metadata.yaml"),
    ],
    ids=[
        "missing",
        "empty",
        "garbage-mcap",
        "garbage-db3",
        "not-a-bag",
        "truncated",
        "metadata",
        "unclosed",
    ],
)
def test_bad_bag_raises_bag_error_naming_path_and_problem(tmp_path, make, problem):
    path = make(tmp_path)
    with pytest.raises(BagError) as err:
        BagReader(path)
    assert problem in str(err.value)
    assert str(path) in str(err.value)
    assert err.value.path == path


def test_empty_bag_opens_when_allowed(tmp_path):
    with BagReader(make_empty(tmp_path / "bag"), allow_empty=True) as bag:
        assert bag.message_count == 0
        assert list(bag.messages()) == []


def test_missing_topics_are_named(tmp_path):
    write_sample(tmp_path / "bag")
    with pytest.raises(
        BagError, match=r"has no topic /ball, /odom \(it holds /joint_states, /pose\)"
    ):
        BagReader(tmp_path / "bag", topics=["/pose", "/ball", "/odom"])


def test_corrupt_chunk_surfaces_as_bag_error_while_reading(tmp_path):
    write_sample(tmp_path / "bag")
    (data,) = (tmp_path / "bag").glob("*.mcap")
    raw = bytearray(data.read_bytes())
    # Overwrite the middle of the file (inside the one chunk) and keep the footer, so the
    # bag opens and the damage shows only when messages are read.
    middle = len(raw) // 2
    raw[middle : middle + 256] = b"\xff" * 256
    data.write_bytes(bytes(raw))
    with BagReader(tmp_path / "bag") as bag, pytest.raises(BagError, match="is corrupt"):
        list(bag.messages())
