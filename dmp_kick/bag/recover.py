"""Recover the messages of an mcap bag whose recording was killed before it could close.

A recorder killed by SIGKILL (or a power cut) leaves its bag directory with an ``.mcap`` file
that has no summary section, no footer and no ``metadata.yaml`` beside it; rosbags, and so
:class:`~dmp_kick.bag.reader.BagReader` and ``ros2 bag info``, reject it. rosbags writes the
file as a sequence of chunks (schemas, channels and messages), each written to the file when it
holds more than 1 MiB; the chunk being filled lives in the recorder's memory and dies with it.

:func:`recover_bag` reads the file front to back without seeking (the mcap library's
``StreamReader``, which needs no summary or footer), keeps every complete chunk, stops at the
first truncated or damaged record, and writes what it found into a new, closed rosbag2 bag: the
same topics, message types, offered QoS profiles, CDR bytes and timestamps, in file order.
``dmp-kick recover-bag IN OUT`` is the command line of it.
"""

from __future__ import annotations

import contextlib
import struct
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import BinaryIO

from mcap.exceptions import EndOfFile, McapError
from mcap.records import Channel, Chunk, DataEnd, Footer, McapRecord, Message, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from rosbags.rosbag2.metadata import parse_qos

from dmp_kick.bag.io import BagError
from dmp_kick.bag.writer import BagWriter

# What a cut-off or corrupt record raises inside the mcap library: its own errors (EndOfFile
# among them), struct errors on short fixed-size fields, bad UTF-8 in names.
_DAMAGED = (McapError, struct.error, UnicodeDecodeError, ValueError)
MAGIC = b"\x89MCAP0\r\n"


@dataclass
class Recovery:
    """What :func:`recover_bag` found in ``source`` and wrote to ``target``."""

    source: Path  # the .mcap file read
    target: Path  # the new bag directory
    file_bytes: int  # size of the source file
    kept_bytes: int = 0  # bytes from the start of the file up to the end of the last good record
    chunks: int = 0  # complete chunks whose messages were kept
    messages: Counter[str] = field(default_factory=Counter)  # recovered messages per topic
    problem: str = ""  # why reading stopped; empty when the file ended with its footer

    @property
    def message_count(self) -> int:
        return sum(self.messages.values())

    def describe(self) -> str:
        topics = ", ".join(f"{t} {n}" for t, n in sorted(self.messages.items())) or "none"
        ending = (
            f"stopped at byte {self.kept_bytes}: {self.problem}"
            if self.problem
            else "the file was complete"
        )
        return (
            f"{self.target}: {self.message_count} messages ({topics}) from {self.chunks} complete"
            f" chunk(s) of {self.source} ({self.kept_bytes} of {self.file_bytes} bytes); {ending}"
        )


def mcap_file(source: Path) -> Path:
    """The one ``.mcap`` file of a bag directory, or ``source`` itself if it is that file."""
    if source.is_file():
        if source.suffix != ".mcap":
            raise BagError(source, "is not an .mcap file (only mcap bags can be recovered)")
        return source
    if not source.is_dir():
        raise BagError(source, "does not exist")
    files = sorted(source.glob("*.mcap"))
    if len(files) != 1:
        raise BagError(source, f"holds {len(files)} .mcap files; name the one to recover")
    return files[0]


def recover_bag(source: Path | str, target: Path | str) -> Recovery:
    """Copy every message of the complete chunks of ``source`` into the new bag ``target``.

    ``source`` is a bag directory or its ``.mcap`` file; ``target`` must not exist (it is never
    overwritten). Raises BagError if ``source`` is not an mcap file at all, or holds no message
    in a complete chunk (then ``target`` is not created).
    """
    path = mcap_file(Path(source))
    recovery = Recovery(path, Path(target), path.stat().st_size)
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    with path.open("rb") as stream, contextlib.ExitStack() as closing:
        if stream.read(len(MAGIC)) != MAGIC:
            raise BagError(path, "is not an mcap file (no mcap magic at its start)")
        stream.seek(0)
        writer: BagWriter | None = None
        # Streamed, so that a bag of any size is recovered in constant memory.
        for record in _usable_records(stream, recovery):
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel) and record.id not in channels:
                if record.schema_id not in schemas:
                    raise BagError(path, f"topic {record.topic} has no message type (schema)")
                channels[record.id] = record
                if writer is not None:
                    _add_topic(writer, record, schemas)
            elif isinstance(record, Message):
                if writer is None:
                    # Created with the first message: no empty bag is left behind.
                    writer = closing.enter_context(BagWriter(recovery.target))
                    for channel in channels.values():
                        _add_topic(writer, channel, schemas)
                topic = channels[record.channel_id].topic
                writer.write(topic, record.log_time, record.data)
                recovery.messages[topic] += 1
    if writer is None:
        raise BagError(path, f"holds no message in a complete chunk ({recovery.problem})")
    return recovery


def _add_topic(writer: BagWriter, channel: Channel, schemas: dict[int, Schema]) -> None:
    qos = parse_qos(channel.metadata.get("offered_qos_profiles", ""))
    writer.add_topic(channel.topic, schemas[channel.schema_id].name, offered_qos=qos)


def _usable_records(stream: BinaryIO, recovery: Recovery) -> Iterator[McapRecord]:
    """Schemas, channels and messages of the file up to its first incomplete record, those of
    a chunk only once the whole chunk was read; ``recovery`` follows along (bytes and chunks
    kept, and why reading stopped: empty if the data section ended properly)."""
    records = iter(StreamReader(stream, emit_chunks=True).records)
    while True:
        try:
            record = next(records)
        except StopIteration:
            return
        except EndOfFile:
            # The first record written only in part (or not at all) ends the usable file.
            recovery.problem = (
                "the file ends inside a record (written in part)"
                if stream.tell() > recovery.kept_bytes
                else "the file ends after a complete record, without the summary and footer"
                " a closed recording has"
            )
            return
        except _DAMAGED as error:
            recovery.problem = f"damaged record: {type(error).__name__} {error}".strip()
            return
        if isinstance(record, Chunk):
            try:
                contents = breakup_chunk(record, validate_crc=True)
            except _DAMAGED as error:
                recovery.problem = f"damaged chunk: {type(error).__name__} {error}".strip()
                return
            recovery.chunks += 1
            recovery.kept_bytes = stream.tell()
            yield from contents
        elif isinstance(record, DataEnd | Footer):
            # What follows the data section (the summary) repeats what came before.
            recovery.kept_bytes = stream.tell()
            return
        else:
            recovery.kept_bytes = stream.tell()
            if isinstance(record, Schema | Channel | Message):
                yield record
