"""The QoS profiles of msg_docs/README.md, by the names used there."""

from rclpy.event_handler import PublisherEventCallbacks
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

#: Latest wins: a burst of messages never queues up behind the one being handled.
RELIABLE_LATEST = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
RELIABLE_10 = QoSProfile(
    depth=10, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
RELIABLE_100 = QoSProfile(
    depth=100, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
#: The publishers of per-period streams (the simulator's state, the bridge's commands): a
#: reliable keep-last writer drops its oldest sample once its history is full, acknowledged or
#: not, so a subscriber that falls behind for a moment (the recorder on a loaded machine, while
#: the lock-step loop runs at several times real time) would lose messages with depth 10.
#: 1000 samples are seconds of the stream; subscribers still use RELIABLE_10.
RELIABLE_1000 = QoSProfile(
    depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
#: A late subscriber still gets the last message (a primitive, a plan).
LATCHED = QoSProfile(
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    history=HistoryPolicy.KEEP_LAST,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)

#: For the lock-step loop's per-period publishers: no QoS-event handlers on the writer side.
#: rclpy's executor rebuilds its wait set with every handler at every wake, two default handlers
#: per publisher: with the sim's seven publishers they make a wake half again as long
#: (docs/BENCHMARKS.md). An incompatible QoS is still logged, by the reading node's handlers.
NO_WRITER_EVENTS = PublisherEventCallbacks(use_default_callbacks=False)
