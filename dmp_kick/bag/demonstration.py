"""Kick demonstrations as rosbag2 bags: two ``geometry_msgs/msg/PoseStamped`` topics in S.

``/demonstration/foot_pose`` carries the kicking-foot point E and the kicking sole's
orientation, ``/demonstration/pelvis_pose`` the pelvis point P (its orientation is the erect
torso's, identity), both with ``header.frame_id = "support_sole"`` and stamped with the sample time;
the bag time of each message equals its stamp (as ``ros2 bag record`` of a replay would give).
See msg_docs/demonstration.md.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bag.io import BagError, Storage, serialize, typestore
from dmp_kick.bag.reader import BagReader
from dmp_kick.bag.writer import BagWriter
from dmp_kick.core.demonstration import KickDemonstration

Array = NDArray[np.float64]

FOOT_TOPIC = "/demonstration/foot_pose"
PELVIS_TOPIC = "/demonstration/pelvis_pose"
DEMONSTRATION_TOPICS = (FOOT_TOPIC, PELVIS_TOPIC)
POSE_TYPE = "geometry_msgs/msg/PoseStamped"
SUPPORT_FRAME = "support_sole"
#: Stamp of the first sample of a written demonstration: fixed so the shipped bags are reproducible.
RECORDING_START_NS = 1_700_000_000_000_000_000


IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def pose_message(
    stamp_ns: int,
    position: Array,
    frame_id: str = SUPPORT_FRAME,
    orientation: Array = IDENTITY,
) -> object:
    """A PoseStamped (rosbags class) at ``position`` with ``orientation`` (w, x, y, z)."""
    types = typestore().types
    header = types["std_msgs/msg/Header"](
        stamp=types["builtin_interfaces/msg/Time"](
            sec=int(stamp_ns // 1_000_000_000), nanosec=int(stamp_ns % 1_000_000_000)
        ),
        frame_id=frame_id,
    )
    pose = types["geometry_msgs/msg/Pose"](
        position=types["geometry_msgs/msg/Point"](
            x=float(position[0]), y=float(position[1]), z=float(position[2])
        ),
        orientation=types["geometry_msgs/msg/Quaternion"](
            w=float(orientation[0]),
            x=float(orientation[1]),
            y=float(orientation[2]),
            z=float(orientation[3]),
        ),
    )
    return types[POSE_TYPE](header=header, pose=pose)


def write_demonstration_bag(
    path: Path, demonstration: KickDemonstration, storage: Storage = Storage.MCAP
) -> Path:
    """Write one demonstration (times in s from its start) as a new bag at ``path``; one
    without foot orientations has the flat foot's (the identity)."""
    orientations = demonstration.foot_orientation
    if orientations is None:
        orientations = np.tile(IDENTITY, (len(demonstration.times), 1))
    with BagWriter(path, storage=storage) as writer:
        for topic in DEMONSTRATION_TOPICS:
            writer.add_topic(topic, POSE_TYPE)
        for t, e, q, p in zip(
            demonstration.times, demonstration.foot, orientations, demonstration.pelvis, strict=True
        ):
            stamp = RECORDING_START_NS + round(float(t) * 1e9)
            foot = pose_message(stamp, e, orientation=q)
            writer.write(FOOT_TOPIC, stamp, serialize(foot, POSE_TYPE))
            writer.write(PELVIS_TOPIC, stamp, serialize(pose_message(stamp, p), POSE_TYPE))
    return path


def read_demonstration_bag(path: Path) -> KickDemonstration:
    """The demonstration of a bag: times from the first sample (s), foot (T,3), pelvis (T,3),
    foot orientation (T,4, w x y z; a bag written before orientations were recorded holds the
    identity, the flat foot).

    Samples are paired by header stamp; a stamp present on only one topic is dropped.
    """
    samples: dict[str, dict[int, Array]] = {FOOT_TOPIC: {}, PELVIS_TOPIC: {}}
    orientations: dict[int, Array] = {}
    with BagReader(path, topics=DEMONSTRATION_TOPICS) as reader:
        for message in reader.messages(DEMONSTRATION_TOPICS):
            if message.msgtype != POSE_TYPE:
                raise BagError(path, f"{message.topic} holds {message.msgtype}, not {POSE_TYPE}")
            pose = reader.deserialize(message)
            stamp = pose.header.stamp.sec * 1_000_000_000 + pose.header.stamp.nanosec
            # Positions in any other frame would be learned as if they were in S.
            if pose.header.frame_id != SUPPORT_FRAME:
                raise BagError(
                    path,
                    f"{message.topic} has a pose in frame '{pose.header.frame_id}' "
                    f"(stamp {stamp * 1e-9:.3f} s), not '{SUPPORT_FRAME}'",
                )
            p = pose.pose.position
            samples[message.topic][stamp] = np.array([p.x, p.y, p.z])
            if message.topic == FOOT_TOPIC:
                q = pose.pose.orientation
                orientations[stamp] = np.array([q.w, q.x, q.y, q.z])
    stamps = sorted(samples[FOOT_TOPIC].keys() & samples[PELVIS_TOPIC].keys())
    if not stamps:
        raise BagError(path, "foot and pelvis poses share no stamps: nothing to learn from")
    times = (np.array(stamps, dtype=np.int64) - stamps[0]) * 1e-9
    foot = np.array([samples[FOOT_TOPIC][s] for s in stamps])
    pelvis = np.array([samples[PELVIS_TOPIC][s] for s in stamps])
    orientation = np.array([orientations[s] for s in stamps])
    return KickDemonstration(times, foot, pelvis, orientation)
