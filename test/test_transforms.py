"""Transforms derived from a URDF and recorded states agree with MuJoCo's own kinematics."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from dmp_kick.bag.io import deserialize, serialize, typestore
from dmp_kick.bag.transforms import (
    TF_STATIC_TOPIC,
    TF_TOPIC,
    RobotKinematics,
    TransformDerivation,
    quaternion_multiply,
    rotate,
)
from dmp_kick.model import load_mujoco_model
from dmp_kick.model.mjcf import BALL_JOINT, ROOT_JOINT
from dmp_kick.model.nao_table import FRAMES, joint_limits, joint_names
from dmp_kick.model.urdf import build_urdf
from dmp_kick.nodes.fixed_cdr import joint_state_layout, pose_stamped_layout

POSES = {"/sim/torso_pose": "torso", "/sim/ball_pose": "ball"}


def description(urdf: str) -> bytes:
    return serialize(typestore().types["std_msgs/msg/String"](data=urdf), "std_msgs/msg/String")


def world_poses(messages: list[bytes]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Every child frame's (position, quaternion x y z w) in the root of the given TF messages."""
    edges = {}
    for data in messages:
        for t in deserialize(data, "tf2_msgs/msg/TFMessage").transforms:
            r, v = t.transform.rotation, t.transform.translation
            edges[t.child_frame_id] = (
                t.header.frame_id,
                np.array([v.x, v.y, v.z]),
                np.array([r.x, r.y, r.z, r.w]),
            )

    def pose(frame: str) -> tuple[np.ndarray, np.ndarray]:
        if frame not in edges:
            return np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
        parent, translation, rotation = edges[frame]
        position, orientation = pose(parent)
        return position + rotate(orientation, translation), quaternion_multiply(
            orientation, rotation
        )

    return {frame: pose(frame) for frame in edges}


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return load_mujoco_model()


def random_state(model: mujoco.MjModel, seed: int) -> mujoco.MjData:
    rng = np.random.default_rng(seed)
    data = mujoco.MjData(model)
    for name, (lower, upper) in joint_limits().items():
        data.qpos[model.joint(name).qposadr[0]] = rng.uniform(lower, upper)
    for joint in (ROOT_JOINT, BALL_JOINT):
        address = model.joint(joint).qposadr[0]
        quaternion = rng.normal(size=4)
        data.qpos[address : address + 7] = [
            *rng.uniform(-1, 1, 3),
            *quaternion / np.linalg.norm(quaternion),
        ]
    mujoco.mj_kinematics(model, data)
    return data


def state_messages(model: mujoco.MjModel, data: mujoco.MjData, stamp: int) -> dict[str, bytes]:
    names = joint_names()
    positions = [data.qpos[model.joint(n).qposadr[0]] for n in names]
    messages = {
        "/joint_states": joint_state_layout(names).encode(
            positions, np.zeros(len(names)), np.zeros(len(names)), stamp_ns=stamp
        )
    }
    for topic, joint in (("/sim/torso_pose", ROOT_JOINT), ("/sim/ball_pose", BALL_JOINT)):
        a = model.joint(joint).qposadr[0]
        w, x, y, z = data.qpos[a + 3 : a + 7]
        pose = [*data.qpos[a : a + 3], x, y, z, w]
        messages[topic] = pose_stamped_layout("base_footprint").encode(pose, stamp_ns=stamp)
    return messages


def test_every_link_pose_from_the_transforms_is_mujocos(model: mujoco.MjModel) -> None:
    derivation = TransformDerivation("/joint_states", POSES)
    static = derivation.feed("/robot_description", 5, description(build_urdf()))
    assert [topic for topic, _, _ in static] == [TF_STATIC_TOPIC]
    for seed in range(3):
        data = random_state(model, seed)
        stamp = 1_000_000_000 + seed * 10_000_000
        derived = []
        # The parts of a state arrive in any order; the third one completes it.
        for topic, message in reversed(state_messages(model, data, stamp).items()):
            derived += derivation.feed(topic, 100 + seed, message)
        assert [(topic, log) for topic, log, _ in derived] == [(TF_TOPIC, 100 + seed)]
        stamps = {
            t.header.stamp.sec * 1_000_000_000 + t.header.stamp.nanosec
            for t in deserialize(derived[0][2], "tf2_msgs/msg/TFMessage").transforms
        }
        assert stamps == {stamp}
        poses = world_poses([static[0][2], derived[0][2]])
        bodies = [model.body(b).name for b in range(1, model.nbody)]
        for body in (b for b in bodies if b != "torso_hold_anchor"):
            position, quaternion = poses[body]
            np.testing.assert_allclose(position, data.body(body).xpos, atol=1e-12)
            w, x, y, z = data.body(body).xquat
            # q and −q are one rotation.
            assert abs(float(quaternion @ [x, y, z, w])) == pytest.approx(1.0, abs=1e-12), body
        for frame in FRAMES:
            np.testing.assert_allclose(poses[frame.name][0], data.site(frame.name).xpos, atol=1e-12)


def test_a_state_is_derived_once_after_the_urdf_arrives(model: mujoco.MjModel) -> None:
    derivation = TransformDerivation("/joint_states", POSES)
    data = random_state(model, 7)
    for stamp in (10, 20):
        for topic, message in state_messages(model, data, stamp).items():
            assert derivation.feed(topic, stamp, message) == []
    # Republished with the same stamp: nothing new.
    for topic, message in state_messages(model, data, 20).items():
        derivation.feed(topic, 21, message)
    derived = derivation.feed("/robot_description", 30, description(build_urdf()))
    assert [(topic, log) for topic, log, _ in derived] == [
        (TF_STATIC_TOPIC, 30),
        (TF_TOPIC, 10),
        (TF_TOPIC, 20),
    ]
    # A state with a part missing is never derived.
    messages = state_messages(model, data, 40)
    assert derivation.feed("/joint_states", 40, messages["/joint_states"]) == []
    assert derivation.feed("/sim/torso_pose", 40, messages["/sim/torso_pose"]) == []


def test_a_mimic_joint_missing_from_the_state_follows_its_joint() -> None:
    kinematics = RobotKinematics(build_urdf())
    names = tuple(n for n in joint_names() if n != "RHipYawPitch")
    positions = np.linspace(-0.3, 0.3, len(names))
    mimic = kinematics.moving_values(names, positions)
    full = kinematics.moving_values(
        (*names, "RHipYawPitch"), np.append(positions, positions[names.index("LHipYawPitch")])
    )
    np.testing.assert_allclose(mimic, full, atol=1e-15)
    with pytest.raises(ValueError, match="no position of joint 'LHipYawPitch'"):
        kinematics.moving_values(tuple(n for n in names if n != "LHipYawPitch"), positions[1:])


@pytest.mark.parametrize(
    ("urdf", "problem"),
    [
        ("<robot", "not XML"),
        ("<model/>", "not <robot>"),
        (
            '<robot><joint name="j" type="floating"><parent link="a"/><child link="b"/></joint>'
            "</robot>",
            "type 'floating'",
        ),
        (
            '<robot><joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
            '<axis xyz="0 0 0"/></joint></robot>',
            "axis is zero",
        ),
        (
            '<robot><joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
            '<origin xyz="1 2"/></joint></robot>',
            "not 3 finite numbers",
        ),
    ],
)
def test_a_urdf_that_cannot_be_read_is_refused_by_name(urdf: str, problem: str) -> None:
    with pytest.raises(ValueError, match=problem):
        RobotKinematics(urdf)
