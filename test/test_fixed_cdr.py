"""Fixed-layout CDR: the sim's state bytes are the messages rclpy builds.

Compared by what rclpy and rosbags (an independent reader) read back: rclpy leaves its padding
bytes as they were in memory, so whole byte strings differ where no reader looks.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry_msgs.msg import Point, PointStamped, Pose, PoseStamped, Quaternion
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Header

from dmp_kick.bag.io import deserialize, serialize
from dmp_kick.model.nao_table import joint_names
from dmp_kick.nodes.conversions import ns_to_time
from dmp_kick.nodes.fixed_cdr import (
    BOOL_LAYOUT,
    CLOCK_LAYOUT,
    joint_state_layout,
    point_stamped_layout,
    pose_stamped_layout,
)


def assert_same_message(encoded: bytes, message) -> None:
    assert deserialize_message(encoded, type(message)) == message
    # rosbags reads it too: what it reads, written again, is the message for rclpy as well.
    msgtype = message.__class__.__module__.split(".")[0] + "/msg/" + type(message).__name__
    again = serialize(deserialize(encoded, msgtype), msgtype)
    assert deserialize_message(again, type(message)) == message
    assert len(encoded) % 4 == 0


STAMPS = [0, 1, 999_999_999, 1_000_000_000, 12_345_678_901_234]
# Frame ids of every length modulo 8: each shifts the alignment of the doubles after it.
FRAMES = ["", "a", "ab", "abc", "l_sole", "r_sole_x", "base_footprint", "abcdefgh"]


@pytest.mark.parametrize("stamp_ns", STAMPS)
@pytest.mark.parametrize("names", [list(joint_names()), ["a"], ["ab", "abc", "abcde"], []])
def test_joint_state(stamp_ns, names):
    rng = np.random.default_rng(len(names))
    position, velocity, effort = rng.normal(size=(3, len(names)))
    message = JointState(
        header=Header(stamp=ns_to_time(stamp_ns)),
        name=names,
        position=position.tolist(),
        velocity=velocity.tolist(),
        effort=effort.tolist(),
    )
    encoded = joint_state_layout(names).encode(position, velocity, effort, stamp_ns=stamp_ns)
    assert_same_message(encoded, message)


@pytest.mark.parametrize("stamp_ns", STAMPS)
@pytest.mark.parametrize("names", [list(joint_names()), ["a"], ["ab", "abc", "abcde"], []])
def test_joint_state_of_positions_only(stamp_ns, names):
    position = np.random.default_rng(len(names)).normal(size=len(names))
    message = JointState(
        header=Header(stamp=ns_to_time(stamp_ns)), name=names, position=position.tolist()
    )
    layout = joint_state_layout(names, positions_only=True)
    assert_same_message(layout.encode(position, stamp_ns=stamp_ns), message)
    with pytest.raises(ValueError, match="1 fields, 3 values"):
        layout.encode(position, position, position, stamp_ns=stamp_ns)


@pytest.mark.parametrize("frame", FRAMES)
def test_pose_and_point_stamped(frame):
    rng = np.random.default_rng(len(frame))
    values = rng.normal(size=7)
    x, y, z, qx, qy, qz, qw = values.tolist()
    header = Header(stamp=ns_to_time(STAMPS[-1]), frame_id=frame)
    pose = PoseStamped(
        header=header,
        pose=Pose(position=Point(x=x, y=y, z=z), orientation=Quaternion(x=qx, y=qy, z=qz, w=qw)),
    )
    point = PointStamped(header=header, point=Point(x=x, y=y, z=z))
    layout = pose_stamped_layout(frame)
    assert_same_message(layout.encode(values, stamp_ns=STAMPS[-1]), pose)
    encoded = point_stamped_layout(frame).encode(values[:3], stamp_ns=STAMPS[-1])
    assert_same_message(encoded, point)


@pytest.mark.parametrize("stamp_ns", STAMPS)
def test_clock_and_bool(stamp_ns):
    assert_same_message(CLOCK_LAYOUT.encode(stamp_ns=stamp_ns), Clock(clock=ns_to_time(stamp_ns)))
    for flag in (False, True):
        assert_same_message(BOOL_LAYOUT.encode([flag]), Bool(data=flag))


def test_a_template_is_never_changed_by_encoding():
    layout = point_stamped_layout("base_footprint")
    first = layout.encode([1.0, 2.0, 3.0], stamp_ns=5)
    layout.encode([4.0, 5.0, 6.0], stamp_ns=7)
    assert layout.encode([1.0, 2.0, 3.0], stamp_ns=5) == first


def test_wrong_values_are_refused():
    layout = joint_state_layout(["a", "b"])
    with pytest.raises(ValueError, match="2 numbers got 3"):
        layout.encode([1, 2, 3], [1, 2], [1, 2], stamp_ns=0)
    with pytest.raises(ValueError, match="3 fields, 2 values"):
        layout.encode([1, 2], [1, 2], stamp_ns=0)
    with pytest.raises(ValueError, match="stamp"):
        layout.encode([1, 2], [1, 2], [1, 2])
    with pytest.raises(ValueError, match="stamp"):
        BOOL_LAYOUT.encode([1], stamp_ns=0)
