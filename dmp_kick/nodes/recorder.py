"""Node `recorder`: records topics into a new bag, as the serialized bytes it receives.

Each topic gets a raw subscription (no decoding) whose bytes go straight to the bag, stamped
with the DDS receive time. Topics are found on the graph every ``discovery_period``: the listed
``topics``, or every topic but ``exclude_topics`` when the list is empty. A subscription is
reliable with a deep KEEP_LAST history, adapted to what the topic's publishers offer:

* best-effort if any publisher is best-effort (a reliable subscription would not match it),
* transient-local if every publisher is transient-local, so a latched message sent before the
  recorder started is still recorded.

The offered QoS profiles go into the bag's metadata, so that the player can replay latched
topics latched. SIGINT and SIGTERM end the spin between two callbacks (``run_node``); the bag is
then closed in the main thread (never inside a handler, where a write could be half done), which
writes metadata.yaml. ``~/status`` (diagnostic_msgs/msg/DiagnosticStatus, reliable,
transient-local, depth 1) reports the bag and the count written, every ``status_period``.

With ``derive_transforms``, a recorded URDF (``/robot_description``), joint states and poses
also give ``/tf`` and ``/tf_static`` (tf2_msgs/TFMessage) in the bag, derived on the writer
thread as the messages arrive (:mod:`dmp_kick.bag.transforms`): the PyPI ROS wheels cannot
publish that type, but a viewer of the bag needs it to draw the robot.
See msg_docs/recorder.md.
"""

from __future__ import annotations

import functools
import sys
import time
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.subscription import Subscription
from rclpy.topic_endpoint_info import TopicEndpointInfo

from dmp_kick.bag.io import BagError, Storage
from dmp_kick.bag.ros import bag_qos, message_class
from dmp_kick.bag.transforms import (
    DESCRIPTION_TOPIC,
    TF_STATIC_TOPIC,
    TF_TOPIC,
    TF_TYPE,
    TransformDerivation,
)
from dmp_kick.bag.writer import BagWriter
from dmp_kick.nodes.parameters import (
    TOPIC_NAMES,
    ParameterError,
    ParameterSpec,
    ParameterTable,
    Rule,
    Validator,
)
from dmp_kick.nodes.spin import run_node

#: Wall seconds the recorder may take to stop: its teardown writes out the queue its writer
#: thread is behind on, then closes the bag, so it gets longer than run_node's default; as long
#: as ``dmp-kick kick`` waits for it before it kills it.
CLOSE_TIMEOUT = 30.0


def _pose_frame(pair: str) -> tuple[str, str] | None:
    topic, _, frame = pair.partition("=")
    return (topic, frame) if topic.startswith("/") and frame else None


def _pose_frames(pairs: list[str]) -> bool:
    parsed = [_pose_frame(p) for p in pairs]
    topics = [p[0] for p in parsed if p is not None]
    return None not in parsed and len(set(topics)) == len(topics)


PARAMETERS = ParameterTable(
    node="recorder",
    specs=(
        ParameterSpec(
            "bag_path",
            "",
            "Bag to create, a new directory; empty: rosbag2_<date>-<time> in the working"
            " directory. An existing path is never overwritten: the node refuses to start.",
            read_only=True,
        ),
        ParameterSpec(
            "storage",
            "mcap",
            "Storage format of the bag.",
            choices=tuple(s.value for s in Storage),
            read_only=True,
        ),
        ParameterSpec(
            "topics",
            [],
            "Topics to record; empty records every topic except exclude_topics.",
            item_type=str,
            validator=TOPIC_NAMES,
            read_only=True,
        ),
        ParameterSpec(
            "exclude_topics",
            ["/rosout", "/parameter_events"],
            "Topics left out when recording every topic (the node's own ~/status always is).",
            validator=TOPIC_NAMES,
            read_only=True,
        ),
        ParameterSpec(
            "queue_depth",
            30000,
            "History depth (KEEP_LAST) of each subscription: how many messages may wait for"
            " the writer before the oldest is dropped (30 s at 1 kHz).",
            range=(1, 1000000),
            read_only=True,
        ),
        ParameterSpec(
            "discovery_period",
            0.5,
            "Seconds between looks at the graph for new topics.",
            range=(0.05, 60.0),
            read_only=True,
        ),
        ParameterSpec(
            "status_period",
            1.0,
            "Seconds between ~/status messages.",
            range=(0.1, 60.0),
            read_only=True,
        ),
        ParameterSpec(
            "derive_transforms",
            True,
            f"Write /tf and /tf_static into the bag, derived from the URDF on {DESCRIPTION_TOPIC}"
            " (when recorded), the joint_states_topic and the pose_frames topics.",
            read_only=True,
        ),
        ParameterSpec(
            "joint_states_topic",
            "/joint_states",
            "The sensor_msgs/JointState topic whose positions move the URDF's joints.",
            validator=Validator(lambda t: t.startswith("/"), "an absolute topic name"),
            read_only=True,
        ),
        ParameterSpec(
            "pose_frames",
            ["/sim/torso_pose=torso", "/sim/ball_pose=ball"],
            "TOPIC=FRAME: each geometry_msgs/PoseStamped on TOPIC places FRAME in the pose's"
            " header frame (the URDF's root link among them, for a robot that is not fixed).",
            validator=Validator(
                _pose_frames, "TOPIC=FRAME pairs, absolute topic names, each topic listed once"
            ),
            read_only=True,
        ),
    ),
    rules=(
        Rule(
            ("topics", "exclude_topics"),
            lambda topics, excluded: not set(topics) & set(excluded),
            "a topic cannot be both listed in topics and excluded",
        ),
    ),
)


def subscription_qos(publishers: list[TopicEndpointInfo], depth: int) -> QoSProfile:
    """Reliable and volatile unless the publishers need otherwise (see the module docstring)."""
    reliable = all(p.qos_profile.reliability == ReliabilityPolicy.RELIABLE for p in publishers)
    latched = all(p.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in publishers)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )


# ~/status: reliable and transient-local, so that a late subscriber still gets the latest one.
STATUS_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
# What robot_state_publisher offers: /tf_static latched (a late reader still gets it), /tf a
# stream. In the bag's metadata, so the player replays them so.
DERIVED_QOS = {
    TF_STATIC_TOPIC: bag_qos(STATUS_QOS),
    TF_TOPIC: bag_qos(QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)),
}


#: The most messages of one topic taken in one callback, so that a burst on one topic does not
#: hold up the others for long.
DRAIN_LIMIT = 64


def _receive_stamp(info: dict[str, int]) -> int:
    """The rmw's receive time of a message; an rmw that does not fill it in reports 0."""
    return info.get("received_timestamp") or time.time_ns()


class Recorder(Node):
    """Records into a new bag; see the module docstring. Raises BagError if the bag exists."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        self._params = PARAMETERS.declare(self)
        path = self._params.get("bag_path", str) or time.strftime("rosbag2_%Y_%m_%d-%H_%M_%S")
        # The bag is opened, written and closed on one worker thread: an sqlite3 connection
        # only works on the thread that opened it, and disk writes then never hold up the
        # executor taking messages from DDS. The pool runs its calls in submission order.
        self._io = ThreadPoolExecutor(max_workers=1, thread_name_prefix="bag_writer")
        storage = self._params.get("storage", str)
        try:
            self._writer = self._io.submit(BagWriter, Path(path), storage=storage).result()
        except BagError:
            self._io.shutdown()
            raise
        self._write_failed = False
        self._status = self.create_publisher(DiagnosticStatus, "~/status", STATUS_QOS)
        self._recordings: dict[str, Subscription] = {}
        self._counts: dict[str, int] = {}
        # Topics that cannot be recorded (several types, type not installed or not known to
        # the bag's typestore): warned about once, not retried every discovery.
        self._skipped: set[str] = set()
        self._closed = False
        self._derivation: TransformDerivation | None = None
        if self._params.get("derive_transforms", bool):
            poses = dict(_pose_frame(p) for p in self._params.get("pose_frames", list))
            self._derivation = TransformDerivation(
                self._params.get("joint_states_topic", str), poses
            )
        self._derived_counts: dict[str, int] = {}
        self._derivation_failed: set[str] = set()  # input topics whose problem was logged
        self.get_logger().info(f"recording to {self._writer.path}")
        self._discover()
        self.create_timer(self._params.get("discovery_period", float), self._discover)
        self.create_timer(self._params.get("status_period", float), self._publish_status)

    @property
    def path(self) -> Path:
        return self._writer.path

    @property
    def message_count(self) -> int:
        """Messages written to the bag so far."""
        return self._writer.message_count

    @property
    def received_count(self) -> int:
        """Messages taken from DDS so far; the bag's count follows once they are written."""
        return sum(self._counts.values())

    @property
    def recorded_topics(self) -> list[str]:
        """The topics subscribed to so far."""
        return sorted(self._recordings)

    def _wanted(self, topic: str) -> bool:
        listed = self._params.get("topics", list)
        if listed:
            return topic in listed
        excluded = self._params.get("exclude_topics", list)
        return topic not in excluded and topic != self._status.topic_name

    def _discover(self) -> None:
        """Subscribe to every wanted topic that has appeared on the graph since last time."""
        added = False
        for topic, types in self.get_topic_names_and_types():
            if topic in self._recordings or topic in self._skipped or not self._wanted(topic):
                continue
            publishers = self.get_publishers_info_by_topic(topic)
            if not publishers:
                # Only subscribers so far: nothing to record yet, look again later.
                continue
            try:
                if len(types) != 1:
                    raise LookupError(f"it has several types: {', '.join(types)}")
                msgtype = types[0]
                msg_class = message_class(msgtype)
                offered = [bag_qos(p.qos_profile) for p in publishers]
                self._io.submit(
                    self._writer.add_topic, topic, msgtype, offered_qos=offered
                ).result()
            except (LookupError, BagError) as err:
                self.get_logger().warning(f"not recording {topic}: {err}")
                self._skipped.add(topic)
                continue
            self._counts[topic] = 0
            self._recordings[topic] = self.create_subscription(
                msg_class,
                topic,
                functools.partial(self._on_message, topic),
                subscription_qos(publishers, self._params.get("queue_depth", int)),
                raw=True,
            )
            self.get_logger().info(f"recording {topic} ({msgtype})")
            added = True
        if added:
            self._publish_status()

    def _on_message(self, topic: str, data: bytes, info: dict[str, int]) -> None:
        # One callback at a time (the node's default callback group is mutually exclusive),
        # and close() runs only after spinning has stopped.
        if self._closed:
            return
        batch = [(_receive_stamp(info), data)]
        # The messages DDS already holds for this topic are taken here, up to DRAIN_LIMIT: an
        # executor wake per message (rclpy's rebuilt its whole wait set for each, the nodes' one
        # still refills it and waits) was most of the recorder's time under a 1 kHz stream.
        subscription = self._recordings[topic]
        with subscription.handle:
            while len(batch) < DRAIN_LIMIT:
                taken = subscription.handle.take_message(subscription.msg_type, subscription.raw)
                if taken is None:
                    break
                batch.append((_receive_stamp(taken[1]), taken[0]))
        self._io.submit(self._write_batch, topic, batch).add_done_callback(self._written)
        self._counts[topic] += len(batch)

    def _write_batch(self, topic: str, batch: list[tuple[int, bytes]]) -> None:
        derive = self._derivation is not None and topic in self._derivation.inputs
        for stamp, data in batch:
            self._writer.write(topic, stamp, data)
            if derive:
                self._derive(topic, stamp, data)

    def _derive(self, topic: str, stamp: int, data: bytes) -> None:
        """Write what ``data`` completes of the derived topics (on the writer thread)."""
        assert self._derivation is not None
        try:
            derived = self._derivation.feed(topic, stamp, data)
        except ValueError as error:
            if topic not in self._derivation_failed:  # logged once, not every message
                self._derivation_failed.add(topic)
                self.get_logger().warning(f"no transforms from {topic}: {error}")
            return
        for derived_topic, derived_stamp, derived_data in derived:
            if derived_topic not in self._derived_counts:
                if derived_topic in self._writer.topics:
                    # Recorded from DDS as well (a tf2 install): that one is kept.
                    continue
                self._writer.add_topic(
                    derived_topic, TF_TYPE, offered_qos=[DERIVED_QOS[derived_topic]]
                )
                self._derived_counts[derived_topic] = 0
            self._writer.write(derived_topic, derived_stamp, derived_data)
            self._derived_counts[derived_topic] += 1

    def _written(self, future: Future[None]) -> None:
        if (err := future.exception()) is not None and not self._write_failed:
            # Logged once: a full disk would otherwise log every message.
            self._write_failed = True
            self.get_logger().error(f"writing to the bag failed: {err}")

    def _publish_status(self) -> None:
        values = {
            "bag_path": str(self._writer.path),
            "storage": self._writer.storage.value,
            "messages_written": str(self._writer.message_count),
            "topics": ",".join(sorted(self._recordings)),
            "waiting_for": ",".join(
                t for t in self._params.get("topics", list) if t not in self._recordings
            ),
        }
        values |= {f"count {topic}": str(n) for topic, n in sorted(self._counts.items())}
        values |= {
            f"derived {topic}": str(n) for topic, n in sorted(dict(self._derived_counts).items())
        }
        self._status.publish(
            DiagnosticStatus(
                level=DiagnosticStatus.OK,
                name=self.get_fully_qualified_name(),
                message=f"recording {len(self._recordings)} topics to {self._writer.path}",
                values=[KeyValue(key=k, value=v) for k, v in values.items()],
            )
        )

    def close(self) -> None:
        """Stop recording and close the bag (writes metadata.yaml); later calls do nothing."""
        if self._closed:
            return
        self._closed = True
        # After every write submitted before it.
        self._io.submit(self._writer.close).result()
        self._io.shutdown()
        self.get_logger().info(
            f"closed {self._writer.path}: {self._writer.message_count} messages on"
            f" {len(self._recordings)} topics"
        )

    def destroy_node(self) -> None:
        self.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(
        "recorder", Recorder, (ParameterError, BagError), args, teardown_timeout=CLOSE_TIMEOUT
    )


if __name__ == "__main__":
    sys.exit(main())
