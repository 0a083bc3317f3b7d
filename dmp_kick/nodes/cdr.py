"""CDR bytes of the plan's bulk messages, straight from and to numpy arrays.

A plan is a few hundred samples. Built as rclpy message objects, a ``nav_msgs/Path`` of 231
poses costs ~2 ms to build and ~3 ms to deserialise (seven Python objects per pose), which is
most of the planner → ik → sim_bridge latency. ``Publisher.publish`` takes serialised bytes and a
``raw=True`` subscription hands them over, so the planner and the ik node write and read the
standard wire format (XCDR1, little endian, as rmw_fastrtps does) with numpy instead; every
other reader (the recorder, a tool, rviz) sees ordinary messages.

Layout rules (OMG XCDR1): after the 4-byte encapsulation header, each primitive is aligned to
its size relative to the start of the payload; a string is a uint32 length (with the NUL) and
the bytes; a sequence is a uint32 count and the elements, an empty one without padding.
"""

from __future__ import annotations

import struct
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

#: CDR, little endian, no options: the encapsulation header rmw_fastrtps writes.
ENCAPSULATION = b"\x00\x01\x00\x00"
NS_PER_S = 1_000_000_000
#: The smallest PoseStamped: stamp, an empty frame id (length and NUL), seven doubles.
MIN_POSE_BYTES = 8 + 5 + 56

#: (name, alignment, size in bytes, numpy format) of a record field.
Field = tuple[str, int, int, str]


class CdrError(ValueError):
    """Bytes that are not the CDR of the expected message."""


@dataclass(frozen=True)
class PathArrays:
    """A decoded ``nav_msgs/Path``: header, and per pose its stamp, position and orientation."""

    frame_id: str
    stamp_ns: int
    pose_stamps_ns: NDArray[np.int64]  # (T,)
    positions: Array  # (T, 3)
    orientations: Array  # (T, 4), x y z w


def _record_dtype(start: int, fields: Sequence[Field]) -> np.dtype:
    """A structured dtype of ``fields`` laid out by the CDR rules from payload offset ``start``."""
    offset, names, formats, offsets = start, [], [], []
    for name, alignment, size, fmt in fields:
        if size == 0:
            continue  # an empty sequence's elements: no padding, no bytes
        offset += -offset % alignment
        names.append(name)
        formats.append(fmt)
        offsets.append(offset - start)
        offset += size
    return np.dtype(
        {"names": names, "formats": formats, "offsets": offsets, "itemsize": offset - start}
    )


def _records(start: int, count: int, fields: Sequence[Field]) -> tuple[list[tuple], int]:
    """Where ``count`` equal-layout records go from ``start``: [(offset, dtype, n)], end.

    Alignment depends on the offset modulo 8, so the first record may be padded differently
    from the others; from the second on, each record starts where the last one ended, at the
    same residue (every record size here is a multiple of 8 from an 8-aligned start).
    """
    if count == 0:
        return [], start
    first = _record_dtype(start, fields)
    runs = [(start, first, 1)]
    end = start + first.itemsize
    if count > 1:
        rest = _record_dtype(end, fields)
        assert rest.itemsize % 8 == 0, "records of this type would not share one layout"
        runs.append((end, rest, count - 1))
        end += rest.itemsize * (count - 1)
    return runs, end


def _string(text: str) -> bytes:
    data = text.encode() + b"\0"
    return struct.pack("<I", len(data)) + data


def _header(stamp_ns: int, frame_id: str) -> bytearray:
    sec, nanosec = divmod(stamp_ns, NS_PER_S)
    return bytearray(struct.pack("<iI", sec, nanosec) + _string(frame_id))


def _pad4(payload: bytearray) -> None:
    payload.extend(b"\0" * (-len(payload) % 4))


def _split_ns(ns: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    return ns // NS_PER_S, ns % NS_PER_S


def _pose_fields(frame_length: int) -> list[Field]:
    return [
        ("sec", 4, 4, "<i4"),
        ("nanosec", 4, 4, "<u4"),
        ("frame_length", 4, 4, "<u4"),
        ("frame", 1, frame_length, f"S{frame_length}"),
        ("pose", 8, 56, "(7,)<f8"),
    ]


def encode_path(
    frame_id: str,
    stamp_ns: int,
    pose_stamps_ns: NDArray[np.int64],
    positions: Array,
    orientations: Array | None = None,
) -> bytes:
    """CDR of a ``nav_msgs/Path`` whose poses all carry ``frame_id``.

    ``orientations`` (T, 4) are x y z w; None: the identity for every pose.
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    count = len(positions)
    poses = np.zeros((count, 7))
    poses[:, :3] = positions
    if orientations is None:
        poses[:, 6] = 1.0
    else:
        poses[:, 3:] = np.asarray(orientations, dtype=np.float64).reshape(count, 4)
    stamps = np.asarray(pose_stamps_ns, dtype=np.int64).reshape(count)
    frame = frame_id.encode()
    payload = _header(stamp_ns, frame_id)
    _pad4(payload)
    payload += struct.pack("<I", count)
    runs, end = _records(len(payload), count, _pose_fields(len(frame) + 1))
    payload.extend(b"\0" * (end - len(payload)))
    sec, nanosec = _split_ns(stamps)
    taken = 0
    for offset, dtype, n in runs:
        view = np.frombuffer(payload, dtype=dtype, count=n, offset=offset)
        chunk = slice(taken, taken + n)
        view["sec"], view["nanosec"] = sec[chunk], nanosec[chunk]
        view["frame_length"] = len(frame) + 1
        view["frame"] = frame
        view["pose"] = poses[chunk]
        taken += n
    return ENCAPSULATION + bytes(payload)


def _read(fmt: str, body: memoryview, offset: int, what: str) -> tuple:
    size = struct.calcsize(fmt)
    if offset + size > len(body):
        raise CdrError(f"truncated: {what} at byte {offset} lies past the end ({len(body)} bytes)")
    return struct.unpack_from(fmt, body, offset)


def _read_string(body: memoryview, offset: int, what: str) -> tuple[str, int]:
    offset += -offset % 4
    (length,) = _read("<I", body, offset, f"{what} length")
    start, end = offset + 4, offset + 4 + length
    if length == 0 or end > len(body):
        raise CdrError(f"{what}: length {length} does not fit the message ({len(body)} bytes)")
    if body[end - 1] != 0:
        raise CdrError(f"{what} is not NUL-terminated")
    try:
        return bytes(body[start : end - 1]).decode(), end
    except UnicodeDecodeError as error:
        raise CdrError(f"{what} is not UTF-8: {error}") from None


def _payload(data: bytes) -> memoryview:
    """The bytes after the encapsulation header; CdrError unless little-endian CDR."""
    if len(data) < 4 or bytes(data[:2]) != ENCAPSULATION[:2]:
        raise CdrError(
            f"not little-endian CDR: encapsulation {bytes(data[:4]).hex()}, expected "
            f"{ENCAPSULATION.hex()}"
        )
    return memoryview(data)[4:]


def _read_header(body: memoryview) -> tuple[int, str, int]:
    """A ``std_msgs/Header`` at the payload's start: stamp (ns), frame id, the next 4-aligned
    offset."""
    sec, nanosec = _read("<iI", body, 0, "header stamp")
    frame_id, offset = _read_string(body, 8, "header frame_id")
    return sec * NS_PER_S + nanosec, frame_id, offset + (-offset % 4)


#: The record at an offset (and its index): its fields, and the values of the length fields
#: that fix its layout.
Layout = Callable[[int, int], tuple[list[Field], dict[str, int]]]


def _record_runs(
    body: memoryview, offset: int, count: int, what: str, layout_at: Layout
) -> Iterator[tuple[int, np.ndarray]]:
    """``count`` variable-layout records from ``offset`` as numpy record views, run by run.

    A run is consecutive records of one layout (the same length fields), read as one array;
    it ends at the first record whose lengths differ. Yields (index of the run's first record,
    its view).
    """
    taken = 0
    while taken < count:
        fields, lengths = layout_at(offset, taken)
        dtype = _record_dtype(offset, fields)
        # The next record has this layout too only if it starts at the same offset modulo 8.
        repeat = count - taken if dtype.itemsize % 8 == 0 else 1
        available = (len(body) - offset) // dtype.itemsize
        if available < 1:
            raise CdrError(
                f"truncated: {what} {taken} of {count} needs {dtype.itemsize} bytes at byte"
                f" {offset}, the message has {len(body)}"
            )
        view = np.frombuffer(body, dtype=dtype, count=min(repeat, available), offset=offset)
        same = np.ones(len(view), dtype=bool)
        for name, expected in lengths.items():
            same &= view[name] == expected
        n = len(view) if same.all() else int(np.argmin(same))
        yield taken, view[:n]
        taken += n
        offset += n * dtype.itemsize


def _stamps_ns(view: np.ndarray) -> NDArray[np.int64]:
    return view["sec"].astype(np.int64) * NS_PER_S + view["nanosec"]


def decode_path(data: bytes) -> PathArrays:
    """The arrays of a ``nav_msgs/Path`` from its CDR; CdrError names what is wrong."""
    body = _payload(data)
    stamp_ns, frame_id, offset = _read_header(body)
    (count,) = _read("<I", body, offset, "pose count")
    offset += 4
    if count * MIN_POSE_BYTES > len(body) - offset:
        raise CdrError(
            f"truncated: {count} poses need at least {count * MIN_POSE_BYTES} bytes after byte"
            f" {offset}, the message has {len(body)}"
        )
    stamps = np.empty(count, dtype=np.int64)
    poses = np.empty((count, 7))

    def pose_layout(at: int, index: int) -> tuple[list[Field], dict[str, int]]:
        # Poses whose frame ids have one length share one layout (every pose of a planner's
        # path carries the path's frame).
        (frame_length,) = _read("<I", body, at + (-at % 4) + 8, f"pose {index} frame_id")
        return _pose_fields(frame_length), {"frame_length": frame_length}

    for first, view in _record_runs(body, offset, count, "pose", pose_layout):
        chunk = slice(first, first + len(view))
        stamps[chunk] = _stamps_ns(view)
        poses[chunk] = view["pose"]
    return PathArrays(
        frame_id=frame_id,
        stamp_ns=stamp_ns,
        pose_stamps_ns=stamps,
        positions=poses[:, :3].copy(),
        orientations=poses[:, 3:].copy(),
    )


def encode_joint_trajectory(
    frame_id: str,
    stamp_ns: int,
    joint_names: Sequence[str],
    times: Array,
    positions: Array,
    velocities: Array,
) -> bytes:
    """CDR of a ``trajectory_msgs/JointTrajectory``: per point positions, velocities and
    ``time_from_start`` = ``times`` (s, rounded to the ns); accelerations and efforts empty."""
    positions = np.asarray(positions, dtype=np.float64)
    velocities = np.asarray(velocities, dtype=np.float64)
    count, joints = positions.shape
    if len(joint_names) != joints or velocities.shape != positions.shape:
        raise ValueError(
            f"{len(joint_names)} joint names, positions {positions.shape} and velocities"
            f" {velocities.shape} do not agree"
        )
    payload = _header(stamp_ns, frame_id)
    _pad4(payload)
    payload += struct.pack("<I", len(joint_names))
    for name in joint_names:
        _pad4(payload)
        payload += _string(name)
    _pad4(payload)
    payload += struct.pack("<I", count)
    runs, end = _records(len(payload), count, _point_fields((joints, joints, 0, 0)))
    payload.extend(b"\0" * (end - len(payload)))
    sec, nanosec = _split_ns(np.round(np.asarray(times, dtype=np.float64) * 1e9).astype(np.int64))
    taken = 0
    for offset, dtype, n in runs:
        view = np.frombuffer(payload, dtype=dtype, count=n, offset=offset)
        chunk = slice(taken, taken + n)
        view["positions_count"] = view["velocities_count"] = joints
        if joints:
            view["positions"], view["velocities"] = positions[chunk], velocities[chunk]
        view["sec"], view["nanosec"] = sec[chunk], nanosec[chunk]
        taken += n
    return ENCAPSULATION + bytes(payload)


@dataclass(frozen=True)
class TrajectoryArrays:
    """A decoded ``trajectory_msgs/JointTrajectory``: header, joint names, and per point its
    time from start and its positions and velocities (accelerations and efforts are skipped:
    nothing here reads them). Points may differ in length, as the message allows."""

    frame_id: str
    stamp_ns: int
    joint_names: tuple[str, ...]
    times_ns: NDArray[np.int64]  # (T,) time_from_start
    positions: list[Array]  # T arrays
    velocities: list[Array]  # T arrays


#: The float64 sequences of a ``trajectory_msgs/JointTrajectoryPoint``, in wire order.
POINT_SEQUENCES = ("positions", "velocities", "accelerations", "effort")


def _point_fields(counts: Sequence[int]) -> list[Field]:
    fields: list[Field] = []
    for name, count in zip(POINT_SEQUENCES, counts, strict=True):
        fields += [(f"{name}_count", 4, 4, "<u4"), (name, 8, 8 * count, f"({count},)<f8")]
    return [*fields, ("sec", 4, 4, "<i4"), ("nanosec", 4, 4, "<u4")]


def _point_counts(body: memoryview, offset: int, index: int) -> tuple[int, ...]:
    """The four sequence lengths of the point at ``offset``."""
    counts = []
    for name in POINT_SEQUENCES:
        offset += -offset % 4
        (count,) = _read("<I", body, offset, f"point {index} {name} count")
        offset += 4 + (-(offset + 4) % 8 if count else 0) + 8 * count
        counts.append(count)
    return tuple(counts)


def decode_joint_trajectory(data: bytes) -> TrajectoryArrays:
    """The arrays of a ``trajectory_msgs/JointTrajectory`` from its CDR; CdrError names what is
    wrong. Points of one layout (the same four lengths) are read as one numpy record array."""
    body = _payload(data)
    stamp_ns, frame_id, offset = _read_header(body)
    (name_count,) = _read("<I", body, offset, "joint name count")
    offset += 4
    if name_count * 5 > len(body) - offset:
        raise CdrError(f"truncated: {name_count} joint names do not fit the message")
    names = []
    for index in range(name_count):
        name, offset = _read_string(body, offset, f"joint name {index}")
        names.append(name)
    offset += -offset % 4
    (count,) = _read("<I", body, offset, "point count")
    offset += 4
    if count * 24 > len(body) - offset:
        raise CdrError(f"truncated: {count} points do not fit the message ({len(body)} bytes)")
    times = np.empty(count, dtype=np.int64)
    positions: list[Array] = []
    velocities: list[Array] = []

    def point_layout(at: int, index: int) -> tuple[list[Field], dict[str, int]]:
        counts = _point_counts(body, at, index)
        lengths = {f"{name}_count": n for name, n in zip(POINT_SEQUENCES, counts, strict=True)}
        return _point_fields(counts), lengths

    for first, view in _record_runs(body, offset, count, "point", point_layout):
        times[first : first + len(view)] = _stamps_ns(view)
        for field, rows in (("positions", positions), ("velocities", velocities)):
            # An empty sequence has no field in the record (no bytes).
            empty = view[f"{field}_count"][0] == 0
            rows.extend(np.zeros((len(view), 0)) if empty else view[field].copy())
    return TrajectoryArrays(
        frame_id=frame_id,
        stamp_ns=stamp_ns,
        joint_names=tuple(names),
        times_ns=times,
        positions=positions,
        velocities=velocities,
    )


def decode_pose_stamped(data: bytes) -> tuple[int, str, Array]:
    """A ``geometry_msgs/PoseStamped``: stamp (ns), frame id, and position x y z with
    orientation x y z w (7,); CdrError names what is wrong."""
    body = _payload(data)
    stamp_ns, frame_id, offset = _read_header(body)
    offset += -offset % 8
    return stamp_ns, frame_id, np.array(_read("<7d", body, offset, "pose"))


def decode_stamp(data: bytes) -> int:
    """The header stamp (ns) of a message that starts with a ``std_msgs/Header``; CdrError
    names what is wrong."""
    return _read_header(_payload(data))[0]


def decode_joint_positions(
    data: bytes, known_names: tuple[bytes, tuple[str, ...]] | None = None
) -> tuple[int, tuple[str, ...], Array, tuple[bytes, tuple[str, ...]]]:
    """A ``sensor_msgs/JointState``'s stamp (ns), names and positions (velocity and effort are
    not read); CdrError names what is wrong. The last item pairs the names' bytes with the
    names: given back as ``known_names`` for the next message of a stream, whose names are
    then not decoded again while their bytes stay the same."""
    body = _payload(data)
    stamp_ns, _, offset = _read_header(body)
    (count,) = _read("<I", body, offset, "joint name count")
    start = offset = offset + 4
    for index in range(count):
        offset += -offset % 4
        (length,) = _read("<I", body, offset, f"joint name {index} length")
        offset += 4 + length
    raw_names = bytes(body[start:offset])
    if known_names is not None and known_names[0] == raw_names:
        names = known_names[1]
    else:
        decoded, at = [], start
        for index in range(count):
            name, at = _read_string(body, at, f"joint name {index}")
            decoded.append(name)
        names = tuple(decoded)
    offset += -offset % 4
    (position_count,) = _read("<I", body, offset, "position count")
    if position_count != count:
        raise CdrError(f"{count} joint names but {position_count} positions")
    offset += 4
    offset += -offset % 8 if count else 0
    if offset + 8 * count > len(body):
        raise CdrError(f"truncated: {count} positions do not fit the message ({len(body)} bytes)")
    positions = np.frombuffer(body, dtype="<f8", count=count, offset=offset).copy()
    return stamp_ns, names, positions, (raw_names, names)
