"""The bridge between bag records and rclpy: message classes and QoS in both directions."""

from __future__ import annotations

import importlib
from collections.abc import Iterable

from rclpy.duration import Duration
from rclpy.qos import QoSProfile
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)


def message_class(msgtype: str) -> type:
    """The Python class of an installed message type such as 'sensor_msgs/msg/JointState'.

    rosidl_runtime_py (whose get_message does this) is not among the PyPI wheels, so the
    generated module is imported directly. Raises LookupError if the type is not installed.
    """
    module, _, name = msgtype.rpartition("/")
    try:
        return getattr(importlib.import_module(module.replace("/", ".")), name)
    except (ImportError, AttributeError, ValueError):
        raise LookupError(f"message type {msgtype} is not installed") from None


def bag_qos(profile: QoSProfile) -> Qos:
    """A publisher's offered QoS in the form rosbag2 keeps in metadata.yaml."""

    def span(duration: Duration) -> QosTime:
        sec, nsec = divmod(duration.nanoseconds, 1_000_000_000)
        return QosTime(sec, nsec)

    return Qos(
        history=QosHistory[profile.history.name],
        depth=profile.depth,
        reliability=QosReliability[profile.reliability.name],
        durability=QosDurability[profile.durability.name],
        deadline=span(profile.deadline),
        lifespan=span(profile.lifespan),
        liveliness=QosLiveliness[profile.liveliness.name],
        liveliness_lease_duration=span(profile.liveliness_lease_duration),
        avoid_ros_namespace_conventions=profile.avoid_ros_namespace_conventions,
    )


def offered_latched(offered: Iterable[Qos]) -> bool:
    """Whether a topic was recorded from transient-local ("latched") publishers only."""
    profiles = list(offered)
    return bool(profiles) and all(q.durability == QosDurability.TRANSIENT_LOCAL for q in profiles)
