"""The transforms of a recorded robot, for viewers: ``/tf`` and ``/tf_static`` derived from the
URDF on ``/robot_description``, the joint states and the poses that a run records.

The PyPI ROS wheels have no ``tf2_msgs``, so no node here can publish transforms over DDS. The
recorder derives them into its bag as the messages arrive (:class:`TransformDerivation`,
msg_docs/recorder.md): what robot_state_publisher and a pose broadcaster would have published.

* ``/tf_static``: one message when the URDF arrives, every fixed joint (parent link → child
  link), stamp 0 (tf2 takes static transforms as valid at every time).
* ``/tf``: one message per joint-state stamp at which every pose topic has a message with the
  same stamp: each pose (its header frame → its child frame), then every moving joint (parent
  link → child link) at the recorded position, all stamped with the joint state's header stamp;
  the bag time is the joint state's. A state whose stamp was already derived (the simulator
  republishes a state while it waits for a command) is not derived again.

The kinematics are the URDF's own: a joint's transform is its ``<origin>`` (xyz, then rpy), then
a rotation about its ``<axis>`` (revolute, continuous) or a translation along it (prismatic) by
the joint position. A mimic joint missing from a joint state follows the joint it mimics.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bag.io import deserialize
from dmp_kick.nodes.cdr import CdrError, decode_joint_positions, decode_pose_stamped
from dmp_kick.nodes.fixed_cdr import FixedLayout, tf_message_layout

Array = NDArray[np.float64]

TF_TOPIC = "/tf"
TF_STATIC_TOPIC = "/tf_static"
TF_TYPE = "tf2_msgs/msg/TFMessage"
DESCRIPTION_TOPIC = "/robot_description"
MOVING_KINDS = ("revolute", "continuous", "prismatic")
#: Complete states kept while the URDF has not arrived yet, and incomplete ones kept waiting for
#: their other parts: a few seconds of a 100 Hz stream.
PENDING_STATES = 1000


def quaternion_from_rpy(roll: float, pitch: float, yaw: float) -> Array:
    """(x, y, z, w) of the URDF rotation Rz(yaw) · Ry(pitch) · Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array(
        [
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        ]
    )


def quaternion_multiply(a: Array, b: Array) -> Array:
    """a ⊗ b of (…, 4) quaternions (x, y, z, w): rotation b, then a."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def rotate(quaternion: Array, vector: Array) -> Array:
    """(…, 3) vectors rotated by (…, 4) unit quaternions (x, y, z, w)."""
    q = quaternion[..., :3]
    t = 2.0 * np.cross(q, vector)
    return vector + quaternion[..., 3:] * t + np.cross(q, t)


@dataclass(frozen=True)
class UrdfJoint:
    name: str
    kind: str
    parent: str
    child: str
    translation: Array  # (3,) <origin xyz>
    rotation: Array  # (4,) <origin rpy> as x y z w
    axis: Array  # (3,) unit
    mimic: tuple[str, float, float] | None  # (joint, multiplier, offset)


def _numbers(element: ET.Element | None, attribute: str, default: str, count: int) -> Array:
    text = default if element is None else element.get(attribute, default)
    try:
        values = np.array([float(v) for v in text.split()])
    except ValueError:
        raise ValueError(f"{attribute}={text!r} is not {count} numbers") from None
    if values.shape != (count,) or not np.all(np.isfinite(values)):
        raise ValueError(f"{attribute}={text!r} is not {count} finite numbers")
    return values


def urdf_joints(urdf: str) -> list[UrdfJoint]:
    """The joints of a URDF document; ValueError names what cannot be read."""
    try:
        robot = ET.fromstring(urdf)
    except ET.ParseError as error:
        raise ValueError(f"the URDF is not XML: {error}") from None
    if robot.tag != "robot":
        raise ValueError(f"the URDF's root element is <{robot.tag}>, not <robot>")
    joints = []
    for element in robot.iter("joint"):
        name, kind = element.get("name", ""), element.get("type", "")
        parent, child = element.find("parent"), element.find("child")
        if kind not in (*MOVING_KINDS, "fixed"):
            raise ValueError(f"joint {name!r}: type {kind!r} has no transform here")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise ValueError(f"joint {name!r} lacks a parent or a child link")
        origin = element.find("origin")
        try:
            xyz = _numbers(origin, "xyz", "0 0 0", 3)
            rpy = _numbers(origin, "rpy", "0 0 0", 3)
            axis = _numbers(element.find("axis"), "xyz", "1 0 0", 3)
        except ValueError as error:
            raise ValueError(f"joint {name!r}: {error}") from None
        if kind != "fixed" and not np.linalg.norm(axis) > 0.0:
            raise ValueError(f"joint {name!r}: the axis is zero")
        mimic = element.find("mimic")
        joints.append(
            UrdfJoint(
                name,
                kind,
                parent.get("link", ""),
                child.get("link", ""),
                xyz,
                quaternion_from_rpy(*rpy),
                axis / (np.linalg.norm(axis) or 1.0),
                None
                if mimic is None
                else (
                    mimic.get("joint", ""),
                    float(mimic.get("multiplier", "1")),
                    float(mimic.get("offset", "0")),
                ),
            )
        )
    return joints


class RobotKinematics:
    """The transforms of a URDF's joints: the fixed ones, and the moving ones at given joint
    positions (vectorised over the joints)."""

    def __init__(self, urdf: str) -> None:
        joints = urdf_joints(urdf)
        fixed = [j for j in joints if j.kind == "fixed"]
        self.moving = [j for j in joints if j.kind in MOVING_KINDS]
        self.static_frames = [(j.parent, j.child) for j in fixed]
        self.static_values = [np.concatenate([j.translation, j.rotation]) for j in fixed]
        self.moving_frames = [(j.parent, j.child) for j in self.moving]
        self._translation = np.array([j.translation for j in self.moving]).reshape(-1, 3)
        self._rotation = np.array([j.rotation for j in self.moving]).reshape(-1, 4)
        self._axis = np.array([j.axis for j in self.moving]).reshape(-1, 3)
        self._prismatic = np.array([j.kind == "prismatic" for j in self.moving], dtype=bool)
        self._index_cache: tuple[tuple[str, ...], NDArray[np.intp], Array, Array] | None = None

    def _columns(self, names: tuple[str, ...]) -> tuple[NDArray[np.intp], Array, Array]:
        """For each moving joint: the column of ``names`` with its position (the mimicked
        joint's for a mimic joint the state lacks), and the mimic's multiplier and offset."""
        if self._index_cache is None or self._index_cache[0] != names:
            where = {name: i for i, name in enumerate(names)}
            columns, scale, offset = [], [], []
            for joint in self.moving:
                if joint.name in where:
                    columns.append(where[joint.name])
                    scale.append(1.0)
                    offset.append(0.0)
                elif joint.mimic is not None and joint.mimic[0] in where:
                    columns.append(where[joint.mimic[0]])
                    scale.append(joint.mimic[1])
                    offset.append(joint.mimic[2])
                else:
                    raise ValueError(f"the joint state has no position of joint {joint.name!r}")
            self._index_cache = (
                names,
                np.array(columns, dtype=np.intp),
                np.array(scale),
                np.array(offset),
            )
        return self._index_cache[1:]

    def moving_values(self, names: tuple[str, ...], positions: Array) -> Array:
        """(J, 7) translation and rotation (x y z w) of every moving joint's child link in its
        parent link at the joint ``positions`` (by ``names``); ValueError names a missing joint."""
        columns, scale, offset = self._columns(names)
        value = np.asarray(positions, dtype=float)[columns] * scale + offset
        angle = np.where(self._prismatic, 0.0, value)
        turn = np.column_stack([self._axis * np.sin(angle / 2)[:, None], np.cos(angle / 2)])
        rotation = quaternion_multiply(self._rotation, turn)
        slide = np.where(self._prismatic, value, 0.0)[:, None] * self._axis
        translation = self._translation + rotate(self._rotation, slide)
        return np.column_stack([translation, rotation])


@dataclass
class _State:
    log_ns: int = 0
    joints: tuple[tuple[str, ...], Array] | None = None
    poses: dict[str, tuple[str, Array]] | None = None


class TransformDerivation:
    """Derives ``/tf`` and ``/tf_static`` from a stream of recorded messages (see the module
    docstring). ``poses`` maps each pose topic (geometry_msgs/PoseStamped) to the child frame
    it places in its header's frame."""

    def __init__(
        self,
        joint_states_topic: str,
        poses: Mapping[str, str],
        description_topic: str = DESCRIPTION_TOPIC,
    ) -> None:
        self.joint_states_topic = joint_states_topic
        self.poses = dict(poses)
        self.description_topic = description_topic
        self.kinematics: RobotKinematics | None = None
        self._states: dict[int, _State] = {}
        self._waiting: deque[tuple[int, _State]] = deque(maxlen=PENDING_STATES)
        self._derived: deque[int] = deque(maxlen=64)
        self._names: tuple[bytes, tuple[str, ...]] | None = None
        self._layouts: dict[tuple[tuple[str, str], ...], FixedLayout] = {}

    @property
    def inputs(self) -> frozenset[str]:
        return frozenset((self.joint_states_topic, self.description_topic, *self.poses))

    def feed(self, topic: str, log_ns: int, data: bytes) -> list[tuple[str, int, bytes]]:
        """The derived (topic, bag time, CDR) that ``data`` on ``topic`` completes. ValueError
        (CdrError, a bad URDF, a joint the state lacks) names what is wrong with the input."""
        if topic == self.description_topic:
            return self._on_description(log_ns, data)
        if topic == self.joint_states_topic:
            stamp, names, positions, self._names = decode_joint_positions(data, self._names)
            state = self._state(stamp)
            state.log_ns, state.joints = log_ns, (names, positions)
        elif topic in self.poses:
            stamp, frame_id, values = decode_pose_stamped(data)
            state = self._state(stamp)
            state.poses = (state.poses or {}) | {topic: (frame_id, values)}
        else:
            return []
        if state.joints is None or len(state.poses or ()) < len(self.poses):
            return []
        del self._states[stamp]
        if stamp in self._derived:
            return []
        self._derived.append(stamp)
        if self.kinematics is None:
            self._waiting.append((stamp, state))
            return []
        return [self._transforms(stamp, state)]

    def _state(self, stamp: int) -> _State:
        if stamp not in self._states:
            if len(self._states) >= PENDING_STATES:
                # The oldest incomplete state: a part of it was never recorded.
                del self._states[next(iter(self._states))]
            self._states[stamp] = _State()
        return self._states[stamp]

    def _on_description(self, log_ns: int, data: bytes) -> list[tuple[str, int, bytes]]:
        try:
            urdf = deserialize(data, "std_msgs/msg/String").data
        except Exception as error:
            raise CdrError(f"{self.description_topic} is not a std_msgs/String: {error}") from None
        self.kinematics = RobotKinematics(urdf)
        derived = []
        if self.kinematics.static_frames:
            layout = tf_message_layout(self.kinematics.static_frames)
            derived.append(
                (TF_STATIC_TOPIC, log_ns, layout.encode(*self.kinematics.static_values, stamp_ns=0))
            )
        while self._waiting:
            stamp, state = self._waiting.popleft()
            derived.append(self._transforms(stamp, state))
        return derived

    def _transforms(self, stamp: int, state: _State) -> tuple[str, int, bytes]:
        assert self.kinematics is not None and state.joints is not None and state.poses
        frames = [(state.poses[t][0], child) for t, child in self.poses.items()]
        frames += self.kinematics.moving_frames
        key = tuple(frames)
        if key not in self._layouts:
            self._layouts[key] = tf_message_layout(frames)
        moving = self.kinematics.moving_values(*state.joints)
        values: Sequence[Array] = [state.poses[t][1] for t in self.poses] + list(moving)
        return TF_TOPIC, state.log_ns, self._layouts[key].encode(*values, stamp_ns=stamp)
