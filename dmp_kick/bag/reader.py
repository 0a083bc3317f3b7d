"""Read a rosbag2 bag (a directory, or a bare .mcap / .db3 file) as raw messages."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any, Self

from rosbags.interfaces import Connection, ConnectionExtRosbag2
from rosbags.rosbag2 import Reader

from dmp_kick.bag.io import BagError, RawMessage, TopicInfo, deserialize


class BagReader:
    """An open bag; use it as a context manager, or call close().

    Opening fails with BagError when the path is missing, is not a bag or is corrupt, when it
    holds no messages (unless ``allow_empty``), or when one of ``topics`` is not in it.
    """

    def __init__(
        self, path: Path | str, *, topics: Sequence[str] = (), allow_empty: bool = False
    ) -> None:
        self.path = Path(path)
        if not self.path.exists():
            raise BagError(self.path, "does not exist")
        if self.path.is_dir() and not (self.path / "metadata.yaml").is_file():
            # Also what a recording that was killed before it could close leaves behind.
            raise BagError(self.path, "is a directory without metadata.yaml, not a rosbag2 bag")
        try:
            self._reader = Reader(self.path)
            self._reader.open()
        # rosbags reports a bad bag with whatever its parsers raise (ReaderError, OSError,
        # struct or sqlite errors, ...); all of them mean the same thing here.
        except Exception as err:
            raise BagError(self.path, f"is not a readable bag ({err})") from err
        try:
            self._check(topics, allow_empty)
        except BagError:
            self.close()
            raise

    def _check(self, topics: Sequence[str], allow_empty: bool) -> None:
        known = self.topics
        if missing := [t for t in topics if t not in known]:
            holds = ", ".join(sorted(known)) or "no topics"
            raise BagError(self.path, f"has no topic {', '.join(missing)} (it holds {holds})")
        selected = topics or list(known)
        if not allow_empty and sum(known[t].count for t in selected) == 0:
            raise BagError(
                self.path, "holds no messages" + (f" on {', '.join(topics)}" if topics else "")
            )

    @property
    def topics(self) -> dict[str, TopicInfo]:
        """Every topic of the bag, by name."""
        topics = {}
        for name, info in self._reader.topics.items():
            if info.msgtype is None:
                raise BagError(self.path, f"topic {name} is recorded with several types")
            qos = tuple(
                q
                for c in info.connections
                if isinstance(c.ext, ConnectionExtRosbag2)
                for q in c.ext.offered_qos_profiles
            )
            topics[name] = TopicInfo(name, info.msgtype, info.msgcount, qos)
        return topics

    @property
    def message_count(self) -> int:
        return self._reader.message_count

    @property
    def start_ns(self) -> int:
        """Timestamp of the first message."""
        return self._reader.start_time

    @property
    def end_ns(self) -> int:
        """Timestamp of the last message."""
        # rosbags' end_time is one past the last message.
        return self._reader.end_time - 1

    def messages(
        self,
        topics: Sequence[str] = (),
        *,
        start_ns: int | None = None,
        stop_ns: int | None = None,
    ) -> Iterator[RawMessage]:
        """The messages on ``topics`` (all when empty) in timestamp order, from ``start_ns``
        (inclusive) to ``stop_ns`` (exclusive)."""
        connections = self._connections(topics)
        try:
            for conn, timestamp, data in self._reader.messages(connections, start_ns, stop_ns):
                yield RawMessage(conn.topic, conn.msgtype, timestamp, bytes(data))
        # As when opening: a corrupt chunk can surface as any parser error.
        except Exception as err:
            raise BagError(self.path, f"is corrupt ({err})") from err

    def _connections(self, topics: Sequence[str]) -> list[Connection]:
        if missing := set(topics) - self.topics.keys():
            raise BagError(self.path, f"has no topic {', '.join(sorted(missing))}")
        wanted = set(topics) or self.topics.keys()
        return [c for c in self._reader.connections if c.topic in wanted]

    def deserialize(self, message: RawMessage) -> Any:
        """The message as a rosbags object (its type must be a Jazzy standard type)."""
        try:
            return deserialize(message.data, message.msgtype)
        except Exception as err:
            raise BagError(
                self.path, f"cannot decode a {message.msgtype} on {message.topic} ({err})"
            ) from err

    def close(self) -> None:
        if self._reader.is_open:
            self._reader.close()

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.close()
