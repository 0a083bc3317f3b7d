"""Shared pieces of the bag helpers: the error type, message and topic records, the typestore.

Bags are rosbag2 bags (metadata v9, mcap by default or sqlite3) read and written with rosbags;
messages travel as raw CDR bytes so that nothing is re-encoded on the way through.
"""

from __future__ import annotations

from enum import StrEnum
from functools import cache
from pathlib import Path
from typing import Any, NamedTuple

from rosbags.interfaces import Qos
from rosbags.rosbag2 import StoragePlugin
from rosbags.typesys import Stores, get_typestore
from rosbags.typesys.store import Typestore

# Jazzy's own rosbag2 writes version 9 too, so bags written here look like `ros2 bag` ones.
BAG_VERSION = 9


class BagError(Exception):
    """A bag cannot be opened, read or written; the message names the bag and the problem."""

    def __init__(self, path: Path | str, problem: str) -> None:
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"bag {self.path}: {problem}")


class Storage(StrEnum):
    """Storage formats of rosbag2; the values are metadata.yaml's storage_identifier."""

    MCAP = "mcap"
    SQLITE3 = "sqlite3"

    @property
    def plugin(self) -> StoragePlugin:
        return StoragePlugin.MCAP if self is Storage.MCAP else StoragePlugin.SQLITE3


class RawMessage(NamedTuple):
    """One recorded message: where it was, its type, its bag timestamp and its CDR bytes."""

    topic: str
    msgtype: str
    timestamp_ns: int
    data: bytes


class TopicInfo(NamedTuple):
    """One topic of a bag: its message type, how many messages it holds, the QoS it was offered
    with when recorded (empty when the recorder did not say)."""

    name: str
    msgtype: str
    count: int
    offered_qos: tuple[Qos, ...]


@cache
def typestore() -> Typestore:
    """The rosbags typestore of ROS 2 Jazzy's standard message types."""
    return get_typestore(Stores.ROS2_JAZZY)


def deserialize(data: bytes, msgtype: str) -> Any:
    """A rosbags message object from CDR bytes of a Jazzy type such as 'std_msgs/msg/String'."""
    return typestore().deserialize_cdr(data, msgtype)


def serialize(message: Any, msgtype: str) -> bytes:
    """CDR bytes of a rosbags message object (built from ``typestore().types[msgtype]``)."""
    return bytes(typestore().serialize_cdr(message, msgtype))
