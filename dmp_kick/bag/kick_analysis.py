"""A recorded kick, read back from its bag, measured with the same rule as the pure-core runs.

The bag holds what the nodes published: ``/joint_states``, ``/sim/torso_pose``, ``/sim/ball_pose``
and ``/sim/zmp`` every control period, stamped with the simulation time. Sole poses are not
published, so they are recomputed by forward kinematics of the recorded state on the same MuJoCo
model; the kicking foot counts as down while its sole is within ``FOOT_DOWN_HEIGHT`` of the floor.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from numpy.typing import NDArray

from dmp_kick.bag.reader import BagReader
from dmp_kick.model import load_mujoco_model
from dmp_kick.model.mjcf import BALL_JOINT, ROOT_JOINT
from dmp_kick.model.nao_table import joint as joint_spec
from dmp_kick.model.nao_table import sole_frame
from dmp_kick.sim.kick_run import BALL_STOPPED_SPEED, SATURATED_LOAD, KickRecord

Array = NDArray[np.float64]

STATE_TOPICS = ("/joint_states", "/sim/torso_pose", "/sim/ball_pose", "/sim/zmp")
#: Where the simulator publishes its joints when a LoLA bridge publishes the robot's on
#: /joint_states (sim mode lola): the simulation's truth, stamped like the other state topics.
TRUTH_JOINT_TOPIC = "/sim/joint_states"
#: A sole lower than this above the floor (m) is taken to be standing on it.
FOOT_DOWN_HEIGHT = 0.002


@dataclass(frozen=True)
class KickReference:
    """What a kick was meant to do: the kicking side and the planned contact point (S frame)."""

    kick_side: str
    contact_point: Array


def _stamp_ns(header: object) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def read_states(path: Path, joint_topic: str = "/joint_states") -> dict[str, dict[int, object]]:
    """Messages of the state topics, by topic and header stamp; the joints of ``joint_topic``
    are filed under ``/joint_states``."""
    topics = (joint_topic, *STATE_TOPICS[1:])
    states: dict[str, dict[int, object]] = {topic: {} for topic in STATE_TOPICS}
    with BagReader(path, topics=topics) as reader:
        for message in reader.messages(topics):
            decoded = reader.deserialize(message)
            topic = "/joint_states" if message.topic == joint_topic else message.topic
            states[topic][_stamp_ns(decoded.header)] = decoded
    return states


@dataclass
class RecordedRun:
    """The simulation states of a bag: stamps (ns) with every state topic, and the messages."""

    states: dict[str, dict[int, object]]
    stamps: list[int]

    @classmethod
    def read(cls, path: Path, start_ns: int = 0, joint_topic: str = "/joint_states") -> RecordedRun:
        states = read_states(path, joint_topic)
        stamps = sorted(set.intersection(*(set(s) for s in states.values())))
        stamps = [s for s in stamps if s >= start_ns]
        if not stamps:
            raise ValueError(f"bag {path} holds no complete simulation state after {start_ns} ns")
        return cls(states, stamps)

    def set_qpos(self, model: mujoco.MjModel, data: mujoco.MjData, stamp: int) -> None:
        """Put the recorded robot (joints, torso pose) and ball at ``stamp`` into ``data``."""
        joints = self.states["/joint_states"][stamp]
        for name, position in zip(joints.name, joints.position, strict=True):
            data.qpos[model.joint(name).qposadr[0]] = position
        for joint, topic in ((ROOT_JOINT, "/sim/torso_pose"), (BALL_JOINT, "/sim/ball_pose")):
            pose = self.states[topic][stamp].pose
            address = model.joint(joint).qposadr[0]
            data.qpos[address : address + 3] = (pose.position.x, pose.position.y, pose.position.z)
            q = pose.orientation
            data.qpos[address + 3 : address + 7] = (q.w, q.x, q.y, q.z)


def kick_record_from_bag(
    path: Path,
    kick_side: str,
    start_ns: int,
    duration: float,
    after_time: float = 2.0,
    joint_topic: str = "/joint_states",
) -> KickRecord:
    """The KickRecord of the kick that started at sim time ``start_ns`` and lasted ``duration``
    (joints from ``joint_topic``: :data:`TRUTH_JOINT_TOPIC` for a run through LoLA)."""
    run = RecordedRun.read(path, start_ns, joint_topic)
    states = run.states
    model = load_mujoco_model()
    data = mujoco.MjData(model)
    support_side = "left" if kick_side == "right" else "right"
    support_site = model.site(sole_frame(support_side)).id
    kick_site = model.site(sole_frame(kick_side)).id
    record = KickRecord()
    for stamp in run.stamps:
        run.set_qpos(model, data, stamp)
        q = states["/sim/torso_pose"][stamp].pose.orientation
        mujoco.mj_kinematics(model, data)
        rotation = data.site_xmat[support_site].reshape(3, 3)
        kick_sole = data.site_xpos[kick_site].copy()
        torso_up = 1.0 - 2.0 * (q.x * q.x + q.y * q.y)  # z of the torso's up axis
        cop = states["/sim/zmp"][stamp].point
        ball = states["/sim/ball_pose"][stamp].pose.position
        record.times.append((stamp - start_ns) * 1e-9)
        record.cop.append(np.array([cop.x, cop.y]))
        record.kick_foot_down.append(bool(kick_sole[2] < FOOT_DOWN_HEIGHT))
        record.torso_up.append(float(torso_up))
        record.sole_tilt.append(float(np.arccos(np.clip(rotation[2, 2], -1.0, 1.0))))
        record.kick_sole.append(kick_sole)
        record.ball.append(np.array([ball.x, ball.y, ball.z]))
        joints = states["/joint_states"][stamp]
        record.saturated.append(
            frozenset(
                name
                for name, effort in zip(joints.name, joints.effort, strict=False)
                if abs(effort) >= SATURATED_LOAD * joint_spec(name).effort
            )
        )
    record.kick_end_index = int(np.searchsorted(record.times, duration))
    return _until_ball_stopped(record, after_time)


def _until_ball_stopped(record: KickRecord, after_time: float) -> KickRecord:
    """The record cut where ``execute_plan`` stops: the first sample ``after_time`` past the
    kick with the ball slower than BALL_STOPPED_SPEED. The recorder runs on for a wall-clock
    while longer; cutting by the same rule makes the measured travel independent of that."""
    ball = np.array(record.ball)[:, :2]
    speed = np.linalg.norm(np.gradient(ball, np.array(record.times), axis=0), axis=1)
    first = int(np.searchsorted(record.times, record.times[record.kick_end_index - 1] + after_time))
    stopped = np.flatnonzero(speed[first:] < BALL_STOPPED_SPEED)
    if stopped.size:
        end = first + int(stopped[0]) + 1
        for name in (
            "times",
            "cop",
            "kick_foot_down",
            "torso_up",
            "sole_tilt",
            "kick_sole",
            "ball",
            "saturated",
        ):
            setattr(record, name, getattr(record, name)[:end])
    return record
