"""CDR of messages whose layout never changes, written into a template: the sim's state, and the
transforms the recorder derives into a bag.

Every control period the simulator publishes the same messages with new numbers (ten; seven in
mode lola): the joint names and frame ids, and so every byte offset, stay the same. Building them
as rclpy message objects took a large share of a lock-step period (a py-spy profile of the sim). A
:class:`FixedLayout` is serialised once by the CDR rules (XCDR1, little endian, as
rmw_fastrtps writes; see :mod:`dmp_kick.nodes.cdr`), and each period writes the stamp and the
numbers at their offsets into a copy and publishes the bytes. Readers see ordinary messages.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from dmp_kick.nodes.cdr import ENCAPSULATION, NS_PER_S


class FixedLayout:
    """A message's CDR with the offsets of its stamp and of its numeric fields."""

    def __init__(
        self,
        template: bytes,
        stamp_offsets: Sequence[int],
        fields: Sequence[tuple[int, str, int]],
    ) -> None:
        self._template = template
        self._stamp_offsets = tuple(stamp_offsets)  # every header of the message: one stamp
        self._fields = tuple(fields)  # (offset, numpy dtype, count) in the message's order

    def encode(self, *values: ArrayLike, stamp_ns: int | None = None) -> bytes:
        """The message with ``values`` (one array per numeric field, in order) and the stamp."""
        if (stamp_ns is None) != (not self._stamp_offsets):
            raise ValueError("a stamp goes with, and only with, a stamped message")
        if len(values) != len(self._fields):
            raise ValueError(f"{len(self._fields)} fields, {len(values)} values given")
        buffer = bytearray(self._template)
        if stamp_ns is not None:
            stamp = divmod(stamp_ns, NS_PER_S)
            for offset in self._stamp_offsets:
                struct.pack_into("<iI", buffer, offset, *stamp)
        for (offset, dtype, count), value in zip(self._fields, values, strict=True):
            array = np.asarray(value, dtype=dtype)
            if array.size != count:
                raise ValueError(f"a field of {count} numbers got {array.size}")
            buffer[offset : offset + array.nbytes] = array.tobytes()
        return bytes(buffer)


class _Builder:
    """Appends CDR fields to a payload; offsets are recorded relative to the whole message."""

    def __init__(self) -> None:
        self._payload = bytearray()
        self._stamps: list[int] = []
        self._fields: list[tuple[int, str, int]] = []

    def _align(self, size: int) -> None:
        self._payload.extend(b"\0" * (-len(self._payload) % size))

    def _u32(self, value: int) -> None:
        self._align(4)
        self._payload += struct.pack("<I", value)

    def stamp(self) -> _Builder:
        self._align(4)
        self._stamps.append(len(ENCAPSULATION) + len(self._payload))
        self._payload += bytes(8)
        return self

    def string(self, text: str) -> _Builder:
        data = text.encode() + b"\0"
        self._u32(len(data))
        self._payload += data
        return self

    def strings(self, texts: Sequence[str]) -> _Builder:
        self._u32(len(texts))
        for text in texts:
            self.string(text)
        return self

    def numbers(self, dtype: str, count: int, sequence: bool = False) -> _Builder:
        """``count`` numbers of ``dtype`` (a sequence of them, with its length, if asked)."""
        if sequence:
            self._u32(count)
        size = np.dtype(dtype).itemsize
        if count:
            self._align(size)
        self._fields.append((len(ENCAPSULATION) + len(self._payload), dtype, count))
        self._payload += bytes(size * count)
        return self

    def sequence(self, count: int) -> _Builder:
        """The length of a sequence of ``count`` structures; their fields follow."""
        self._u32(count)
        return self

    def empty_sequence(self) -> _Builder:
        """A sequence with no elements: its length alone, not a field."""
        self._u32(0)
        return self

    def layout(self) -> FixedLayout:
        # rmw_fastrtps pads a message to whole 4-byte words; so does this.
        self._align(4)
        return FixedLayout(ENCAPSULATION + bytes(self._payload), self._stamps, self._fields)


def joint_state_layout(names: Sequence[str], positions_only: bool = False) -> FixedLayout:
    """``sensor_msgs/JointState`` of ``names`` with an empty frame id; values: position,
    velocity, effort, or with ``positions_only`` position alone (velocity and effort empty)."""
    builder = _Builder().stamp().string("").strings(names)
    builder.numbers("<f8", len(names), sequence=True)
    for _ in range(2):
        if positions_only:
            builder.empty_sequence()
        else:
            builder.numbers("<f8", len(names), sequence=True)
    return builder.layout()


def pose_stamped_layout(frame_id: str) -> FixedLayout:
    """``geometry_msgs/PoseStamped``; value: position x y z and orientation x y z w."""
    return _Builder().stamp().string(frame_id).numbers("<f8", 7).layout()


def point_stamped_layout(frame_id: str) -> FixedLayout:
    """``geometry_msgs/PointStamped``; value: x y z."""
    return _Builder().stamp().string(frame_id).numbers("<f8", 3).layout()


def tf_message_layout(frames: Sequence[tuple[str, str]]) -> FixedLayout:
    """``tf2_msgs/TFMessage`` of one transform per (parent, child) frame pair, all with the
    stamp; values: per transform, translation x y z and rotation x y z w."""
    builder = _Builder().sequence(len(frames))
    for parent, child in frames:
        builder.stamp().string(parent).string(child).numbers("<f8", 7)
    return builder.layout()


def imu_layout(frame_id: str) -> FixedLayout:
    """``sensor_msgs/Imu``; values: orientation x y z w, its covariance (9), angular velocity
    x y z, its covariance (9), linear acceleration x y z, its covariance (9)."""
    builder = _Builder().stamp().string(frame_id)
    for count in (4, 9, 3, 9, 3, 9):
        builder.numbers("<f8", count)
    return builder.layout()


def wrench_stamped_layout(frame_id: str) -> FixedLayout:
    """``geometry_msgs/WrenchStamped``; value: force x y z, torque x y z."""
    return _Builder().stamp().string(frame_id).numbers("<f8", 6).layout()


#: ``rosgraph_msgs/Clock``: the stamp alone.
CLOCK_LAYOUT = _Builder().stamp().layout()
#: ``std_msgs/Bool``; value: 0 or 1.
BOOL_LAYOUT = _Builder().numbers("<u1", 1).layout()
