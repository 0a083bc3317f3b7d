"""Node `player`: replays a bag's messages onto their topics with the recorded timing.

The CDR bytes from the bag are published as they are (``Publisher.publish`` takes bytes), so
nothing is decoded or re-encoded. A playback thread paces the messages on the monotonic clock
(the bag timestamps divided by ``rate``); the executor only serves parameters.

Outputs besides the replayed topics (both reliable, transient-local, depth 1, so a late
subscriber gets the latest state):

* ``~/done`` (std_msgs/msg/Bool): false when a playback starts, true once its last message is
  out. A looping playback never gets there.
* ``~/status`` (diagnostic_msgs/msg/DiagnosticStatus): level OK / ERROR, a message in words and
  values ``state`` (idle, waiting, playing, paused, done, error), ``bag_path``,
  ``messages_published``.

A bad bag (missing, empty, corrupt, lacking a requested topic) is logged and reported on
``~/status`` with level ERROR; the node stays up and plays whatever ``bag_path`` is set to next.
See msg_docs/player.md.
"""

from __future__ import annotations

import sys
import threading
import time
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool

from dmp_kick.bag.io import BagError, TopicInfo
from dmp_kick.bag.reader import BagReader
from dmp_kick.bag.ros import message_class, offered_latched
from dmp_kick.nodes.parameters import (
    TOPIC_NAMES,
    ParameterError,
    ParameterSpec,
    ParameterTable,
    Value,
)
from dmp_kick.nodes.spin import run_node

PARAMETERS = ParameterTable(
    node="player",
    specs=(
        ParameterSpec(
            "bag_path",
            "",
            "Bag to play: a rosbag2 directory or a bare .mcap/.db3 file; empty: idle until set."
            " Setting it starts a new playback.",
        ),
        ParameterSpec(
            "topics",
            [],
            "Topics to play; empty plays every topic of the bag. A listed topic missing from"
            " the bag is an error.",
            item_type=str,
            validator=TOPIC_NAMES,
        ),
        ParameterSpec(
            "rate",
            1.0,
            "Playback speed factor (2.0 plays twice as fast); a change applies at once.",
            range=(0.01, 100.0),
        ),
        ParameterSpec(
            "start_offset",
            0.0,
            "Seconds after the bag's first message at which playback starts.",
            range=(0.0, 1.0e6),
        ),
        ParameterSpec(
            "loop",
            False,
            "Start over from start_offset after the last message, until stopped.",
        ),
        ParameterSpec(
            "paused",
            False,
            "Hold playback (its clock stops) while true. Starting paused and unpausing once"
            " the subscribers are matched loses no message to discovery.",
        ),
        ParameterSpec(
            "wait_for_subscribers",
            0,
            "Playback starts once every replayed publisher has at least this many matched"
            " subscriptions (like `ros2 topic pub --wait-matching-subscriptions`), so that no"
            " reader still in discovery misses the first messages; 0 starts at once.",
            range=(0, 1000),
        ),
        ParameterSpec(
            "queue_depth",
            1000,
            "History depth (KEEP_LAST) of the replay publishers; deep enough that a reader which"
            " stalls for a moment (a loaded machine) catches up instead of losing poses.",
            range=(1, 100000),
            read_only=True,
        ),
    ),
)

# A change of one of these starts the playback anew; rate and paused apply to the running one.
RESTART_PARAMETERS = frozenset({"bag_path", "topics", "start_offset", "loop"})

#: Seconds between looks at the matched-subscription counts while waiting for subscribers.
SUBSCRIBER_POLL_PERIOD = 0.01

# ~/done and ~/status: reliable and transient-local, so a late subscriber gets the latest state.
STATUS_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)


class PlaybackClock:
    """Maps bag time to monotonic time. A rate change or a pause re-anchors the map at the
    current position, so that playback goes on from where it is."""

    def __init__(self, rate: float, paused: bool) -> None:
        self.rate = rate
        self.paused = paused
        self._bag_anchor_ns = 0
        self._wall_anchor = 0.0

    def start(self, bag_ns: int, now: float) -> None:
        self._bag_anchor_ns = bag_ns
        self._wall_anchor = now

    def position_ns(self, now: float) -> float:
        if self.paused:
            return self._bag_anchor_ns
        return self._bag_anchor_ns + (now - self._wall_anchor) * self.rate * 1e9

    def delay(self, bag_ns: int, now: float) -> float | None:
        """Seconds until ``bag_ns`` is due (<= 0: now), or None while paused."""
        if self.paused:
            return None
        return self._wall_anchor + (bag_ns - self._bag_anchor_ns) / (self.rate * 1e9) - now

    def set_rate(self, rate: float, now: float) -> None:
        self.start(round(self.position_ns(now)), now)
        self.rate = rate

    def set_paused(self, paused: bool, now: float) -> None:
        self.start(round(self.position_ns(now)), now)
        self.paused = paused


class Playback:
    """One pass (or loop) through one bag, on its own thread."""

    def __init__(
        self,
        player: Player,
        bag: BagReader,
        topics: list[str],
        start_ns: int,
        loop: bool,
        clock: PlaybackClock,
    ) -> None:
        self._player = player
        self._bag = bag
        self.path = bag.path
        self.topics = topics
        self._start_ns = start_ns
        self._loop = loop
        self.clock = clock
        # Guards the clock and the stop flag; notified on pause, rate change and stop so that
        # a waiting thread re-plans at once.
        self.condition = threading.Condition()
        self._stopping = False
        self.published = 0
        self._thread = threading.Thread(target=self._run, name="playback", daemon=True)

    def start(self) -> None:
        self._thread.start()

    @property
    def running(self) -> bool:
        return self._thread.is_alive()

    def stop(self) -> None:
        with self.condition:
            self._stopping = True
            self.condition.notify_all()
        self._thread.join()

    def _run(self) -> None:
        try:
            if not self._player.wait_for_subscribers(self):
                return
            while True:
                first = True
                for message in self._bag.messages(self.topics, start_ns=self._start_ns):
                    if first:
                        with self.condition:
                            self.clock.start(message.timestamp_ns, time.monotonic())
                        first = False
                    if not self._wait_until_due(message.timestamp_ns):
                        return
                    self._player.publish_raw(message.topic, message.data)
                    self.published += 1
                if first:
                    raise BagError(
                        self._bag.path, "holds no message on the selected topics after start_offset"
                    )
                if not self._loop:
                    break
            self._player.finished(self)
        except BagError as err:
            self._player.failed(err)
        finally:
            self._bag.close()

    def wait(self, seconds: float) -> bool:
        """Sleep up to ``seconds``; False if stopped meanwhile."""
        with self.condition:
            if not self._stopping:
                self.condition.wait(seconds)
            return not self._stopping

    def _wait_until_due(self, bag_ns: int) -> bool:
        """Block until ``bag_ns`` is due; False if stopped meanwhile."""
        with self.condition:
            while not self._stopping:
                delay = self.clock.delay(bag_ns, time.monotonic())
                if delay is not None and delay <= 0:
                    return True
                self.condition.wait(delay)
            return False


class Player(Node):
    """Replays a bag; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("player", **kwargs)
        self._params = PARAMETERS.declare(self)
        self._done = self.create_publisher(Bool, "~/done", STATUS_QOS)
        self._status = self.create_publisher(DiagnosticStatus, "~/status", STATUS_QOS)
        # topic -> (message type, transient-local?, publisher), kept across playbacks so that
        # subscribers stay matched when the same bag is played again.
        self._outputs: dict[str, tuple[str, bool, Publisher]] = {}
        self._playback: Playback | None = None
        self._params.on_change(self._on_change)
        self._restart()

    def _restart(self) -> None:
        self._stop_playback()
        self._done.publish(Bool(data=False))
        path = self._params.get("bag_path", str)
        if not path:
            self._report("idle", "no bag_path set", DiagnosticStatus.OK)
            return
        topics = self._params.get("topics", list)
        try:
            bag = BagReader(path, topics=topics)
        except BagError as err:
            self.failed(err)
            return
        try:
            selected = self._select(bag, topics)
            offset = self._params.get("start_offset", float)
            start_ns = bag.start_ns + round(offset * 1e9)
            if start_ns > bag.end_ns:
                length = (bag.end_ns - bag.start_ns) / 1e9
                raise BagError(
                    path, f"start_offset {offset} s is past its last message ({length} s)"
                )
        except BagError as err:
            bag.close()
            self.failed(err)
            return
        for info in selected:
            self._ensure_output(info)
        paused = self._params.get("paused", bool)
        clock = PlaybackClock(self._params.get("rate", float), paused)
        names = [info.name for info in selected]
        self._playback = Playback(self, bag, names, start_ns, self._params.get("loop", bool), clock)
        state = "paused" if paused else "playing"
        self._report(state, f"{state} {path}", DiagnosticStatus.OK)
        self._playback.start()

    def _select(self, bag: BagReader, topics: list[str]) -> list[TopicInfo]:
        """The topics to play; a type that is not installed fails a requested topic, and is
        skipped with a warning when playing every topic."""
        selected = []
        for name, info in sorted(bag.topics.items()):
            if topics and name not in topics:
                continue
            try:
                message_class(info.msgtype)
            except LookupError as err:
                if topics:
                    raise BagError(bag.path, f"topic {name}: {err}") from None
                self.get_logger().warning(f"skipping topic {name}: {err}")
                continue
            selected.append(info)
        if not selected:
            raise BagError(bag.path, "has no topic whose message type is installed")
        return selected

    def _ensure_output(self, info: TopicInfo) -> None:
        # Latched topics (e.g. a robot description) are replayed latched, so that late
        # subscribers still get them; everything else is volatile.
        latched = offered_latched(info.offered_qos)
        current = self._outputs.get(info.name)
        if current is not None and current[:2] == (info.msgtype, latched):
            return
        if current is not None:
            self.destroy_publisher(current[2])
        qos = QoSProfile(
            history=HistoryPolicy.KEEP_LAST,
            depth=self._params.get("queue_depth", int),
            reliability=ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        )
        publisher = self.create_publisher(message_class(info.msgtype), info.name, qos)
        self._outputs[info.name] = (info.msgtype, latched, publisher)

    def wait_for_subscribers(self, playback: Playback) -> bool:
        """Called by the playback thread before its first message: block until every replayed
        publisher has ``wait_for_subscribers`` matched subscriptions; False if stopped."""
        wanted = self._params.get("wait_for_subscribers", int)
        publishers = [self._outputs[topic][2] for topic in playback.topics]
        reported = False
        while any(p.get_subscription_count() < wanted for p in publishers):
            if not reported:
                self._report(
                    "waiting",
                    f"waiting for {wanted} matched subscriptions on each replayed topic",
                    DiagnosticStatus.OK,
                )
                reported = True
            if not playback.wait(SUBSCRIBER_POLL_PERIOD):
                return False
        if reported:
            state = "paused" if playback.clock.paused else "playing"
            self._report(state, f"{state} {playback.path}", DiagnosticStatus.OK)
        return True

    def publish_raw(self, topic: str, data: bytes) -> None:
        self._outputs[topic][2].publish(data)

    def finished(self, playback: Playback) -> None:
        """Called by the playback thread after its last message."""
        path = playback.path
        self.get_logger().info(f"done: published {playback.published} messages from {path}")
        self._report("done", f"played {path}", DiagnosticStatus.OK, playback.published)
        self._done.publish(Bool(data=True))

    def failed(self, err: BagError) -> None:
        """Called on a bad bag, from either thread: report it and stay up."""
        self.get_logger().error(f"{err}; set bag_path to play another bag")
        self._report("error", str(err), DiagnosticStatus.ERROR)

    def _report(self, state: str, text: str, level: bytes, published: int = 0) -> None:
        values = {
            "state": state,
            "bag_path": self._params.get("bag_path", str),
            "messages_published": str(published),
        }
        self._status.publish(
            DiagnosticStatus(
                level=level,
                name=self.get_fully_qualified_name(),
                message=text,
                values=[KeyValue(key=k, value=v) for k, v in values.items()],
            )
        )

    def _on_change(self, changed: dict[str, Value]) -> None:
        if changed.keys() & RESTART_PARAMETERS:
            self._restart()
            return
        playback = self._playback
        if playback is None or not playback.running:
            return
        paused = self._params.get("paused", bool)
        with playback.condition:
            now = time.monotonic()
            playback.clock.set_rate(self._params.get("rate", float), now)
            playback.clock.set_paused(paused, now)
            playback.condition.notify_all()
        if "paused" in changed:
            state = "paused" if paused else "playing"
            self._report(state, f"{state} {playback.path}", DiagnosticStatus.OK)

    def _stop_playback(self) -> None:
        if self._playback is not None:
            self._playback.stop()
            self._playback = None

    def destroy_node(self) -> None:
        self._stop_playback()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node("player", Player, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
