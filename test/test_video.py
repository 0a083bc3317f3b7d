"""The video of a recorded run: frames rendered from the bag's states, encoded as MP4."""

from __future__ import annotations

import itertools
from pathlib import Path

import imageio_ffmpeg
import numpy as np
import pytest

from dmp_kick.bag.writer import BagWriter
from dmp_kick.cli import main as cli_main
from dmp_kick.model.nao_table import joint_names
from dmp_kick.nodes.fixed_cdr import joint_state_layout, point_stamped_layout, pose_stamped_layout
from dmp_kick.report.video import HEIGHT, WIDTH, VideoError, render_video
from dmp_kick.sim.world import NaoWorld

PERIOD_NS = 10_000_000


def short_bag(path: Path, periods: int = 40) -> Path:
    """A bag as the sim writes it: the robot standing, a ball rolling past it, 100 Hz."""
    world = NaoWorld()
    world.place_ball((0.25, -0.3), velocity=(0.0, 1.5, 0.0))
    joints = joint_state_layout(joint_names())
    pose = pose_stamped_layout("base_footprint")
    point = point_stamped_layout("base_footprint")
    topics = {
        "/joint_states": "sensor_msgs/msg/JointState",
        "/sim/torso_pose": "geometry_msgs/msg/PoseStamped",
        "/sim/ball_pose": "geometry_msgs/msg/PoseStamped",
        "/sim/zmp": "geometry_msgs/msg/PointStamped",
    }
    with BagWriter(path) as bag:
        for topic, msgtype in topics.items():
            bag.add_topic(topic, msgtype)
        for period in range(periods):
            stamp = (period + 1) * PERIOD_NS
            world.step()
            positions, velocities = world.joint_arrays()
            torso = world.torso_pose()
            ball = world.data.qpos[-7:]
            messages = {
                "/joint_states": joints.encode(positions, velocities, velocities, stamp_ns=stamp),
                "/sim/torso_pose": pose.encode(
                    [*torso.position, *torso.quaternion[1:], torso.quaternion[0]], stamp_ns=stamp
                ),
                "/sim/ball_pose": pose.encode([*ball[:3], *ball[4:], ball[3]], stamp_ns=stamp),
                "/sim/zmp": point.encode(world.center_of_pressure().point, stamp_ns=stamp),
            }
            for topic, data in messages.items():
                bag.write(topic, stamp, data)
    return path


def read_video(path: Path) -> tuple[dict, list[np.ndarray]]:
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    frames = [np.frombuffer(f, dtype=np.uint8).reshape(height, width, 3) for f in reader]
    return meta, frames


def test_a_short_bag_renders_to_an_mp4_of_its_frames(tmp_path: Path) -> None:
    bag = short_bag(tmp_path / "bag")
    video = render_video(bag, tmp_path / "run.mp4")
    # 0.39 s of states from 10 ms to 400 ms: frames at 0, 40, ..., 360 ms after the first.
    assert video.frames == 10
    meta, frames = read_video(video.path)
    assert meta["size"] == (WIDTH, HEIGHT)
    assert meta["fps"] == pytest.approx(25.0)
    assert len(frames) == 10
    # The ball rolls through the view: consecutive frames differ, the last from the first a lot.
    changes = [np.abs(a.astype(int) - b).mean() for a, b in itertools.pairwise(frames)]
    assert min(changes) > 0.0
    assert np.abs(frames[-1].astype(int) - frames[0]).mean() > 3 * min(changes)


def test_the_render_command_writes_the_video_and_a_still(tmp_path: Path, capsys) -> None:
    bag = short_bag(tmp_path / "bag", periods=12)
    still = tmp_path / "still.png"
    args = ["render", str(bag), "--out", str(tmp_path / "run.mp4"), "--still", str(still)]
    assert cli_main([*args, "--still-at", "0.05"]) == 0
    assert "run.mp4: 3 frames at 25 fps" in capsys.readouterr().out
    from matplotlib.image import imread

    assert imread(still).shape[:2] == (HEIGHT, WIDTH)


def test_a_bag_without_states_is_refused_by_name(tmp_path: Path, capsys) -> None:
    with BagWriter(tmp_path / "bag") as bag:
        bag.add_topic("/joint_states", "sensor_msgs/msg/JointState")
        bag.write(
            "/joint_states", 1, joint_state_layout(["HeadYaw"]).encode([0], [0], [0], stamp_ns=1)
        )
    with pytest.raises(VideoError, match="no /sim/torso_pose, /sim/ball_pose"):
        render_video(tmp_path / "bag", tmp_path / "x.mp4")
    assert cli_main(["render", str(tmp_path / "nothing"), "--out", str(tmp_path / "x.mp4")]) == 2
    assert "does not exist" in capsys.readouterr().err
