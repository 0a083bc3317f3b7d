"""CDR from numpy: what the planner and the ik node put on the wire is what rclpy reads."""

from __future__ import annotations

import numpy as np
import pytest
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
from rclpy.serialization import deserialize_message, serialize_message
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dmp_kick.bench.message_objects import path_message, trajectory_message
from dmp_kick.nodes.cdr import (
    CdrError,
    decode_joint_positions,
    decode_joint_trajectory,
    decode_path,
    decode_stamp,
    encode_joint_trajectory,
    encode_path,
)
from dmp_kick.nodes.conversions import ns_to_time, seconds_to_duration

START_NS = 12_345_678_901_234
# Frame ids of every length modulo 8: each shifts the alignment of what follows differently.
FRAMES = ["", "a", "ab", "l_sole", "r_sole_x", "base_footprint", "abcdefg", "abcdefgh"]


def _plan_samples(count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    times = np.round(np.arange(count) * 0.01 + rng.uniform(0, 1e-3, count), 9)
    return times, rng.normal(size=(count, 3))


@pytest.mark.parametrize("frame", FRAMES)
@pytest.mark.parametrize("count", [0, 1, 2, 231])
def test_encoded_path_is_the_message_rclpy_builds(frame, count):
    times, points = _plan_samples(count, seed=count)
    stamps = START_NS + np.round(times * 1e9).astype(np.int64)
    encoded = encode_path(frame, START_NS, stamps, points)
    assert deserialize_message(encoded, Path) == path_message(frame, START_NS, times, points)


def _path_with_orientations(frames: list[str], seed: int) -> Path:
    rng = np.random.default_rng(seed)
    path = Path()
    path.header.frame_id = "l_sole"
    path.header.stamp = ns_to_time(START_NS)
    for i, frame in enumerate(frames):
        pose = PoseStamped()
        pose.header.frame_id = frame
        pose.header.stamp = ns_to_time(START_NS + 10_000_000 * i + i)
        p, q = rng.normal(size=3), rng.normal(size=4)
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = map(float, p)
        o = pose.pose.orientation
        o.x, o.y, o.z, o.w = map(float, q / np.linalg.norm(q))
        path.poses.append(pose)
    return path


@pytest.mark.parametrize(
    "frames",
    [
        ["l_sole"] * 231,
        [""] * 5,
        ["a", "abc", "abc", "", "abcdefghij", "ab"],  # another layout at almost every pose
        ["abc"] * 3 + ["abcdefgh"] * 4 + ["x"],
    ],
    ids=["planner", "empty_frames", "mixed", "runs"],
)
def test_decoded_path_is_what_rclpy_serialised(frames):
    message = _path_with_orientations(frames, seed=len(frames))
    decoded = decode_path(serialize_message(message))
    assert decoded.frame_id == "l_sole"
    assert decoded.stamp_ns == START_NS
    want_stamps = [p.header.stamp.sec * 10**9 + p.header.stamp.nanosec for p in message.poses]
    assert decoded.pose_stamps_ns.tolist() == want_stamps
    positions = [[p.pose.position.x, p.pose.position.y, p.pose.position.z] for p in message.poses]
    q = [
        [p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z, p.pose.orientation.w]
        for p in message.poses
    ]
    assert decoded.positions.tolist() == positions
    assert decoded.orientations.tolist() == q


def test_decode_inverts_encode_with_orientations():
    times, points = _plan_samples(40, seed=3)
    stamps = START_NS + np.round(times * 1e9).astype(np.int64)
    quaternions = np.random.default_rng(4).normal(size=(40, 4))
    decoded = decode_path(encode_path("r_sole", START_NS, stamps, points, quaternions))
    assert np.array_equal(decoded.pose_stamps_ns, stamps)
    assert np.array_equal(decoded.positions, points)
    assert np.array_equal(decoded.orientations, quaternions)


@pytest.mark.parametrize(
    ("bad", "words"),
    [
        (b"", "not little-endian CDR"),
        (b"\x00\x00\x00\x00" + bytes(40), "not little-endian CDR"),
        ("cut", "truncated"),
        ("huge_count", "truncated: 1000000 poses"),
        ("unterminated", "not NUL-terminated"),
    ],
)
def test_malformed_path_bytes_raise_a_cdr_error_naming_the_problem(bad, words):
    good = encode_path("l_sole", START_NS, np.array([START_NS, START_NS + 1]), np.ones((2, 3)))
    frame_end = 4 + 12 + len("l_sole\0")  # encapsulation, stamp, length, the frame id
    data = {
        "cut": good[:-10],
        "huge_count": good[: frame_end + 1] + (1_000_000).to_bytes(4, "little") + good[28:],
        "unterminated": good[: frame_end - 1] + b"x" + good[frame_end:],
    }.get(bad, bad)
    with pytest.raises(CdrError, match=words):
        decode_path(data)


@pytest.mark.parametrize("frame", FRAMES[:4])
@pytest.mark.parametrize("joints", [0, 1, 3, 26])
@pytest.mark.parametrize("count", [0, 1, 2, 231])
def test_encoded_joint_trajectory_is_the_message_rclpy_builds(frame, joints, count):
    rng = np.random.default_rng(joints * 1000 + count)
    names = [f"J{'x' * k}" for k in range(joints)]  # names of every length modulo 4
    times, _ = _plan_samples(count, seed=joints)
    positions, velocities = rng.normal(size=(2, count, joints))
    encoded = encode_joint_trajectory(frame, START_NS, names, times, positions, velocities)
    decoded = deserialize_message(encoded, JointTrajectory)
    assert decoded == trajectory_message(frame, START_NS, names, times, positions, velocities)


def test_time_from_start_rounds_to_the_nanosecond_like_seconds_to_duration():
    times = np.array([0.0, 0.1, 1.0000000005, 2.3, 1e-10, 0.9999999996])
    encoded = encode_joint_trajectory("", 0, ["a"], times, np.zeros((6, 1)), np.zeros((6, 1)))
    decoded = deserialize_message(encoded, JointTrajectory)
    assert [p.time_from_start for p in decoded.points] == [seconds_to_duration(t) for t in times]
    assert decoded.points[2].time_from_start == Duration(sec=1, nanosec=0)


def test_mismatched_trajectory_arrays_are_refused():
    with pytest.raises(ValueError, match="2 joint names, positions \\(3, 1\\)"):
        encode_joint_trajectory("", 0, ["a", "b"], np.zeros(3), np.zeros((3, 1)), np.zeros((3, 1)))


def _points(lengths: list[tuple[int, int, int, int]], seed: int) -> list[JointTrajectoryPoint]:
    rng = np.random.default_rng(seed)
    points = []
    for i, (p, v, a, e) in enumerate(lengths):
        point = JointTrajectoryPoint()
        point.positions, point.velocities, point.accelerations, point.effort = (
            rng.normal(size=n).tolist() for n in (p, v, a, e)
        )
        point.time_from_start = Duration(sec=i, nanosec=7 * i)
        points.append(point)
    return points


@pytest.mark.parametrize("frame", FRAMES[:4])
@pytest.mark.parametrize(
    "lengths",
    [
        [(26, 26, 0, 0)] * 231,  # what the ik node sends
        [(3, 3, 3, 3)] * 5,
        [(1, 0, 0, 0)] * 4,  # odd record sizes: each point starts at another alignment
        [(2, 2, 0, 0), (2, 0, 0, 0), (2, 0, 0, 0), (0, 0, 1, 0), (2, 2, 0, 0)],  # ragged
        [],
    ],
    ids=["ik", "all_fields", "odd", "ragged", "empty"],
)
def test_decoded_joint_trajectory_is_what_rclpy_serialised(frame, lengths):
    message = JointTrajectory()
    message.header.frame_id = frame
    message.header.stamp = ns_to_time(START_NS)
    message.joint_names = [f"J{'x' * k}" for k in range(3)]
    message.points = _points(lengths, seed=len(lengths))
    decoded = decode_joint_trajectory(serialize_message(message))
    assert (decoded.frame_id, decoded.stamp_ns) == (frame, START_NS)
    assert decoded.joint_names == tuple(message.joint_names)
    expected_times = [
        p.time_from_start.sec * 10**9 + p.time_from_start.nanosec for p in message.points
    ]
    np.testing.assert_array_equal(decoded.times_ns, expected_times)
    assert len(decoded.positions) == len(decoded.velocities) == len(lengths)
    for point, positions, velocities in zip(
        message.points, decoded.positions, decoded.velocities, strict=True
    ):
        np.testing.assert_array_equal(positions, point.positions)
        np.testing.assert_array_equal(velocities, point.velocities)


def test_decode_inverts_encode_for_a_trajectory():
    times, positions = _plan_samples(231, seed=3)
    velocities = np.gradient(positions, times, axis=0)
    names = ["a", "bb", "ccc"]
    data = encode_joint_trajectory("l_sole", START_NS, names, times, positions, velocities)
    decoded = decode_joint_trajectory(data)
    np.testing.assert_array_equal(decoded.times_ns, np.round(times * 1e9).astype(np.int64))
    np.testing.assert_array_equal(np.array(decoded.positions), positions)
    np.testing.assert_array_equal(np.array(decoded.velocities), velocities)


@pytest.mark.parametrize(
    ("cut", "words"),
    [
        (3, "not little-endian"),
        (10, "header stamp"),
        (33, "joint name"),
        (60, "point"),
        (-5, "truncated"),
    ],
)
def test_malformed_trajectory_bytes_raise_a_cdr_error_naming_the_problem(cut, words):
    times, positions = _plan_samples(4, seed=1)
    data = encode_joint_trajectory("l_sole", START_NS, ["a", "b", "c"], times, positions, positions)
    with pytest.raises(CdrError, match=words):
        decode_joint_trajectory(data[:cut])


@pytest.mark.parametrize("frame", FRAMES)
def test_the_stamp_of_a_joint_state_and_its_positions_are_what_rclpy_serialised(frame):
    from sensor_msgs.msg import JointState

    message = JointState(name=["HeadYaw", "LHipRoll"], position=[0.25, -1.5])
    message.header.stamp = ns_to_time(START_NS)
    message.header.frame_id = frame
    data = serialize_message(message)
    assert decode_stamp(data) == START_NS
    stamp, names, positions, _ = decode_joint_positions(data)
    assert (stamp, names) == (START_NS, ("HeadYaw", "LHipRoll"))
    np.testing.assert_array_equal(positions, [0.25, -1.5])


def test_a_stamp_cut_short_raises_a_cdr_error():
    from sensor_msgs.msg import JointState

    data = serialize_message(JointState())
    with pytest.raises(CdrError, match="header stamp"):
        decode_stamp(data[:8])
