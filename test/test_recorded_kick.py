"""A recorded kick opens in a viewer: its bag, read by an independent reader (mcap with
mcap-ros2-support), carries the robot, its transforms and the markers, and the run's video shows
it. One ``dmp-kick kick`` (the ``recorded_kick`` fixture) serves every test here."""

from __future__ import annotations

import itertools
import json
from collections import defaultdict
from pathlib import Path
from typing import Any

import imageio_ffmpeg
import mujoco
import numpy as np
import pinocchio as pin
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from dmp_kick.model import load_mujoco_model
from dmp_kick.model.mjcf import BALL_JOINT, ROOT_JOINT

REPO = Path(__file__).resolve().parents[1]
WORLD = "base_footprint"
MARKER_TOPICS = {
    "/viz/foot_path": "latched",
    "/viz/pelvis_path": "latched",
    "/viz/zmp_path": "latched",
    "/viz/support_polygon": "per period",
    "/viz/zmp_bounds": "per period",
    "/viz/planned_zmp": "per period",
    "/viz/measured_cop": "per period",
    "/viz/ball": "per period",
}


def stamp_ns(header: Any) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


@pytest.fixture(scope="module")
def bag(recorded_kick: dict) -> dict[str, Any]:
    """Every message of the kick's bag, decoded by mcap's own ROS 2 decoder, by topic."""
    path = next(Path(recorded_kick["bag"]).glob("*.mcap"))
    messages: dict[str, list[Any]] = defaultdict(list)
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        channels = {c.topic: c for c in reader.get_summary().channels.values()}
        schemas = {
            c.topic: reader.get_summary().schemas[c.schema_id].name for c in channels.values()
        }
        for _, channel, _, decoded in reader.iter_decoded_messages(log_time_order=True):
            messages[channel.topic].append(decoded)
    return {"messages": messages, "channels": channels, "schemas": schemas}


@pytest.fixture(scope="module")
def urdf(bag: dict[str, Any]) -> str:
    (description,) = bag["messages"]["/robot_description"]
    return description.data


@pytest.fixture(scope="module")
def transforms(bag: dict[str, Any]) -> tuple[dict, dict[int, dict]]:
    """Static edges child -> (parent, xyz, xyzw) and, per stamp, the moving ones."""

    def edges(message: Any) -> dict[str, tuple[str, np.ndarray, np.ndarray]]:
        out = {}
        for t in message.transforms:
            v, r = t.transform.translation, t.transform.rotation
            out[t.child_frame_id] = (
                t.header.frame_id,
                np.array([v.x, v.y, v.z]),
                np.array([r.x, r.y, r.z, r.w]),
            )
        return out

    (static,) = bag["messages"]["/tf_static"]
    moving = {}
    for message in bag["messages"]["/tf"]:
        stamps = {stamp_ns(t.header) for t in message.transforms}
        assert len(stamps) == 1
        moving[stamps.pop()] = edges(message)
    return edges(static), moving


def world_pose(edges: dict, frame: str) -> pin.SE3:
    pose = pin.SE3.Identity()
    while frame != WORLD:
        parent, xyz, (x, y, z, w) = edges[frame]
        pose = pin.SE3(pin.Quaternion(w, x, y, z).matrix(), xyz) * pose
        frame = parent
    return pose


def test_the_urdf_is_on_robot_description_latched_and_parses(bag: dict, urdf: str) -> None:
    assert bag["schemas"]["/robot_description"] == "std_msgs/msg/String"
    qos = bag["channels"]["/robot_description"].metadata["offered_qos_profiles"]
    assert "durability: transient_local" in qos
    model = pin.buildModelFromXML(urdf)
    assert model.nq == 26
    links = {f.name for f in model.frames if f.type == pin.FrameType.BODY}
    assert len(links) == 31  # 27 links with mass and the 4 fixed frames (soles, grippers)


def test_the_tree_connects_every_link_and_the_ball_at_every_joint_state_time(
    bag: dict, urdf: str, transforms: tuple[dict, dict]
) -> None:
    static, moving = transforms
    assert bag["schemas"]["/tf"] == bag["schemas"]["/tf_static"] == "tf2_msgs/msg/TFMessage"
    assert (
        "durability: transient_local"
        in bag["channels"]["/tf_static"].metadata["offered_qos_profiles"]
    )
    model = pin.buildModelFromXML(urdf)
    frames = {f.name for f in model.frames if f.type == pin.FrameType.BODY} | {"ball"}
    states = sorted({stamp_ns(m.header) for m in bag["messages"]["/joint_states"]})
    poses = [
        {stamp_ns(m.header) for m in bag["messages"][t]}
        for t in ("/sim/torso_pose", "/sim/ball_pose")
    ]
    # A transform needs the state's torso and ball poses; the recorder subscribes to the three
    # topics within one discovery of each other, so at most the first few states lack them,
    # and it stops while the simulator runs on, so the last states' poses may come too late:
    # each topic has its own reader, and the lock-step simulator publishes a period about
    # every millisecond of wall time (10-11x real time), so the readers' last deliveries can
    # lie a period or two apart (two states once in three runs of the suite; one before the
    # simulator was made faster).
    complete = [s for s in states if all(s in p for p in poses)]
    first, last = complete[0], complete[-1]
    assert len(complete) >= 0.95 * len(states)
    assert [s for s in states if first <= s <= last] == complete
    assert len([s for s in states if s > last]) <= 3
    assert sorted(moving) == complete
    for stamp in complete:
        edges = static | moving[stamp]
        for frame in frames:
            walked, at = 0, frame
            while at != WORLD:
                assert at in edges, f"{frame} does not reach {WORLD} at {stamp} ns"
                at, walked = edges[at][0], walked + 1
                assert walked < 20


def test_link_poses_from_the_transforms_are_the_simulators(
    bag: dict, urdf: str, transforms: tuple[dict, dict]
) -> None:
    static, moving = transforms
    messages = bag["messages"]
    joints = {stamp_ns(m.header): m for m in messages["/joint_states"]}
    torso = {stamp_ns(m.header): m.pose for m in messages["/sim/torso_pose"]}
    ball = {stamp_ns(m.header): m.pose for m in messages["/sim/ball_pose"]}
    com = {stamp_ns(m.header): m.point for m in messages["/sim/com"]}
    model = load_mujoco_model()
    data = mujoco.MjData(model)
    robot = pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer())
    robot_data = robot.createData()
    # Stamps every topic has: each topic's recording starts when the recorder is matched to its
    # publisher, and one matched later lacks the first few periods (a fresh clone's run had no
    # /sim/com at 0.21 s, where its transforms began).
    stamps = sorted(set(moving) & set(joints) & set(torso) & set(ball) & set(com))
    assert len(stamps) > 0.9 * len(moving)
    bodies = [model.body(b).name for b in range(1, model.nbody)]
    bodies.remove("torso_hold_anchor")
    worst = 0.0
    for stamp in stamps[:: max(len(stamps) // 12, 1)]:
        # The simulator's state at that stamp, as its own model places every body.
        state = joints[stamp]
        for name, position in zip(state.name, state.position, strict=True):
            data.qpos[model.joint(name).qposadr[0]] = position
        for joint, pose in ((ROOT_JOINT, torso[stamp]), (BALL_JOINT, ball[stamp])):
            a = model.joint(joint).qposadr[0]
            p, q = pose.position, pose.orientation
            data.qpos[a : a + 7] = (p.x, p.y, p.z, q.w, q.x, q.y, q.z)
        mujoco.mj_kinematics(model, data)
        edges = static | moving[stamp]
        for body in bodies:
            from_tf = world_pose(edges, body)
            worst = max(worst, float(np.linalg.norm(from_tf.translation - data.body(body).xpos)))
            rotation = data.body(body).xmat.reshape(3, 3)
            assert np.linalg.norm(from_tf.rotation - rotation) < 1e-6, body
        # The whole-robot CoM of the URDF, placed by the transforms, is the one the sim publishes.
        base = world_pose(edges, "torso")
        q = np.concatenate(
            [base.translation, pin.Quaternion(base.rotation).coeffs(), np.zeros(robot.nq - 7)]
        )
        for name, position in zip(state.name, state.position, strict=True):
            q[robot.joints[robot.getJointId(name)].idx_q] = position
        c = pin.centerOfMass(robot, robot_data, q)
        assert np.linalg.norm(c - [com[stamp].x, com[stamp].y, com[stamp].z]) < 1e-3
    assert worst < 1e-3  # the bound; the two kinematics agree to float rounding
    assert worst < 1e-9


def test_the_marker_topics_are_recorded_in_the_world_frame(bag: dict) -> None:
    messages = bag["messages"]
    (plan,) = messages["/planner/foot_path"]
    start, end = stamp_ns(plan.poses[0].header), stamp_ns(plan.poses[-1].header)
    for topic, kind in MARKER_TOPICS.items():
        assert bag["schemas"][topic] == "visualization_msgs/msg/MarkerArray", topic
        arrays = messages[topic]
        assert {m.header.frame_id for a in arrays for m in a.markers} == {WORLD}, topic
        if kind == "latched":
            assert len(arrays) == 1, topic
            (line,) = arrays[0].markers
            assert len(line.points) == len(plan.poses)  # one point per plan sample
            continue
        # Every 40 ms of simulated time, over the whole kick (a viz node the loaded machine held
        # up for longer than its queue lasts misses states and takes the next one it gets).
        stamps = np.array([stamp_ns(a.markers[0].header) for a in arrays])
        intervals = np.diff(stamps)
        assert np.mean(intervals == 40_000_000) >= 0.95, topic
        assert intervals.min() >= 40_000_000, topic
        assert stamps[0] <= start and stamps[-1] >= end, topic
    polygon = messages["/viz/support_polygon"][-1].markers[0]
    assert polygon.points[0] == polygon.points[-1]  # a closed outline
    ball = {stamp_ns(m.header): m.pose.position for m in messages["/sim/ball_pose"]}
    # The ball as recorded at the stamps of its markers, from the first recorded ball pose on:
    # viz may have heard the sim before the recorder subscribed to it (in a fresh clone's first
    # run the recorder was 1.4 s late to /sim/ball_pose: 80 of 432 markers came before its
    # first pose), but not the kick.
    span = range(min(ball), max(ball) + 1)
    assert min(ball) <= start
    drawn = [a.markers[0] for a in messages["/viz/ball"] if stamp_ns(a.markers[0].header) in span]
    assert len(drawn) >= 0.5 * len(messages["/viz/ball"])
    assert all(stamp_ns(marker.header) in ball for marker in drawn)
    for marker in drawn:
        recorded = ball[stamp_ns(marker.header)]
        assert (marker.pose.position.x, marker.pose.position.y) == (recorded.x, recorded.y)


def test_the_kick_writes_a_video_of_its_run(recorded_kick: dict, bag: dict) -> None:
    video = Path(recorded_kick["video"])
    assert video.name == "kick.mp4"
    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    width, height = meta["size"]
    frames = [np.frombuffer(f, np.uint8).reshape(height, width, 3) for f in reader]
    assert (width, height) == (640, 480)
    assert meta["fps"] == pytest.approx(25.0)
    # From 0.5 s before the plan's start to 2.5 s after its end, at 25 frames a second.
    (plan,) = bag["messages"]["/planner/foot_path"]
    start, end = stamp_ns(plan.poses[0].header), stamp_ns(plan.poses[-1].header)
    last_state = max(stamp_ns(m.header) for m in bag["messages"]["/joint_states"])
    span = min(end + 2_500_000_000, last_state) - (start - 500_000_000)
    assert len(frames) == span * 25 // 1_000_000_000 + 1
    changes = [np.abs(a.astype(int) - b).mean() for a, b in itertools.pairwise(frames)]
    assert np.count_nonzero(changes) > 0.8 * len(changes)  # the robot or the ball moves


def test_the_shipped_foxglove_layout_shows_what_the_bag_holds(bag: dict) -> None:
    layout = json.loads((REPO / "docs" / "foxglove" / "dmp_kick.json").read_text())
    panels = layout["configById"]
    (three_d,) = (p for name, p in panels.items() if name.startswith("3D!"))
    assert three_d["followTf"] == WORLD
    (robot,) = (lay for lay in three_d["layers"].values() if lay["layerId"] == "foxglove.Urdf")
    assert robot["topic"] == "/robot_description"
    assert set(three_d["topics"]) == set(MARKER_TOPICS)
    names = bag["messages"]["/joint_states"][0].name
    commanded = bag["messages"]["/joint_commands"][0].name
    plotted = 0
    for panel in (p for name, p in panels.items() if name.startswith("Plot!")):
        for series in panel["paths"]:
            topic, _, field = series["value"].partition(".")
            assert topic in bag["messages"], series["value"]
            assert series["timestampMethod"] == "headerStamp"  # sim time, as the plan's stamps
            if field.startswith("position["):
                index = int(field[len("position[") : -1])
                joint = series["label"].split()[0]
                assert (names if topic == "/joint_states" else commanded)[index] == joint
            plotted += 1
    assert plotted == 10
