"""Write a new rosbag2 bag (metadata v9) from raw CDR bytes."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from types import TracebackType
from typing import Self

from rosbags.interfaces import Connection, Qos
from rosbags.rosbag2 import Writer

from dmp_kick.bag.io import BAG_VERSION, BagError, Storage, typestore


class BagWriter:
    """A bag being written; use it as a context manager, or call close().

    The bag is a new directory ``path`` (mcap by default); an existing path is never
    overwritten. close() writes metadata.yaml, without which the bag is not a rosbag2 bag.
    """

    def __init__(self, path: Path | str, *, storage: Storage | str = Storage.MCAP) -> None:
        self.path = Path(path)
        self.storage = Storage(storage)
        if self.path.exists():
            raise BagError(self.path, "already exists; refusing to overwrite it")
        try:
            self._writer = Writer(
                self.path, version=BAG_VERSION, storage_plugin=self.storage.plugin
            )
            self._writer.open()
        except Exception as err:
            raise BagError(self.path, f"cannot be created ({err})") from err
        self._connections: dict[str, Connection] = {}
        self._open = True
        self.message_count = 0

    @property
    def topics(self) -> dict[str, str]:
        """The message type of every topic added so far."""
        return {topic: conn.msgtype for topic, conn in self._connections.items()}

    def add_topic(self, topic: str, msgtype: str, *, offered_qos: Sequence[Qos] = ()) -> None:
        """Register ``topic`` with a Jazzy standard ``msgtype`` before writing to it."""
        if topic in self._connections:
            raise BagError(self.path, f"topic {topic} was added already")
        if msgtype not in typestore().types:
            raise BagError(self.path, f"{msgtype} (topic {topic}) is not a known message type")
        self._connections[topic] = self._writer.add_connection(
            topic, msgtype, typestore=typestore(), offered_qos_profiles=offered_qos
        )

    def write(self, topic: str, timestamp_ns: int, data: bytes) -> None:
        """Append one message's CDR bytes at ``timestamp_ns`` (the bag's time axis)."""
        connection = self._connections.get(topic)
        if connection is None:
            raise BagError(self.path, f"topic {topic} was not added")
        self._writer.write(connection, timestamp_ns, data)
        self.message_count += 1

    def close(self) -> None:
        """Finish the storage file and write metadata.yaml; later calls do nothing."""
        if self._open:
            self._open = False
            self._writer.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()
