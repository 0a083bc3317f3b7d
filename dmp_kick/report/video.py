"""The video of a recorded run: MP4 frames rendered offscreen from the bag's states.

Nothing is simulated again: every frame puts the recorded state (``/joint_states``,
``/sim/torso_pose``, ``/sim/ball_pose``) of its instant into MuJoCo's model and renders it. Drawn
over it, as the ``viz`` node's markers draw them (:class:`~dmp_kick.core.plan_view.PlanView`,
same colours): the planned support polygon and eq. 6 ZMP bounds at that instant, the planned
ZMP path and point, and the measured centre of pressure (``/sim/zmp``) with its trace since the
kick started.

Frames are taken every 1/``fps`` s of simulated time (the state in force at that instant) from
``LEAD`` before the first plan's start to ``TAIL`` after the last plan's end (the whole run when
the bag holds no plan), at a modest size without shadows or multisampling: llvmpipe, the
software renderer of a machine without a GPU, then takes tens of ms a frame, not hundreds.
The encoder is ffmpeg's libx264 from ``imageio-ffmpeg`` (which ships its ffmpeg). Needs
``MUJOCO_GL=egl`` before ``mujoco`` is first imported (:mod:`dmp_kick.report` sets it).
"""

from __future__ import annotations

import contextlib
import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import imageio_ffmpeg
import mujoco
import numpy as np
from numpy.typing import NDArray

from dmp_kick.bag.kick_analysis import TRUTH_JOINT_TOPIC
from dmp_kick.bag.reader import BagReader
from dmp_kick.core.plan_view import COLORS, KICK_SIDE_OF_FRAME, PlanView
from dmp_kick.model import load_mujoco_model
from dmp_kick.model.mjcf import (
    BALL_JOINT,
    KICK_CAMERA_POSITION,
    KICK_CAMERA_TARGET,
    ROOT_JOINT,
)
from dmp_kick.nodes.cdr import (
    PathArrays,
    decode_joint_positions,
    decode_path,
    decode_pose_stamped,
)

Array = NDArray[np.float64]

FPS = 25
WIDTH, HEIGHT = 640, 480
LEAD = 0.5  # s of the run shown before the kick starts
TAIL = 2.5  # s shown after it ends: the ball rolling away
#: The kick camera moved back along its line of sight, so the rolling ball stays in view.
CAMERA_DISTANCE_SCALE = 1.25
#: The corner view from above: its size (pixels), height (m) and the feet's opacity in it; it
#: hides the upper body (MJCF geom group 1) and the leg capsules, which would stand between the
#: camera and the feet.
INSET_SIZE = 240
INSET_VIEW_DISTANCE = 0.36
INSET_ALPHA = 0.35
UPPER_BODY_GROUP = 1
LEG_GEOMS = ("l_thigh", "l_shin", "r_thigh", "r_shin")
LINE_WIDTH = 3.0  # pixels
POINT_RADIUS = 0.012
FLOOR_CLEARANCE = 0.002
#: A CoP older than this (s) is not drawn: nothing of the robot loads the floor.
COP_MAX_AGE = 0.015
STATE_TOPICS = ("/joint_states", "/sim/torso_pose", "/sim/ball_pose")
PLAN_TOPICS = ("/planner/foot_path", "/planner/pelvis_path", "/planner/zmp", "/planner/zmp_bounds")


class VideoError(ValueError):
    """A bag that cannot be made into a video; the message says why."""


@dataclass
class RecordedScene:
    """What the video shows of a bag: the MuJoCo states, the CoP and the plans."""

    stamps_ns: NDArray[np.int64]  # (N,) states with joints, torso and ball
    qpos: Array  # (N, nq)
    cop_stamps_ns: NDArray[np.int64]  # (M,)
    cop: Array  # (M, 2)
    plans: list[PlanView]

    @property
    def kick_side(self) -> str:
        return self.plans[-1].kick_side if self.plans else "right"

    def window_ns(self) -> tuple[int, int]:
        """Simulated time the video spans (see the module docstring)."""
        first, last = int(self.stamps_ns[0]), int(self.stamps_ns[-1])
        if not self.plans:
            return first, last
        start = int(self.plans[0].stamps_ns[0]) - round(LEAD * 1e9)
        end = int(self.plans[-1].stamps_ns[-1]) + round(TAIL * 1e9)
        return max(start, first), min(end, last)

    def frame_stamps(self, fps: float = FPS) -> NDArray[np.int64]:
        start, end = self.window_ns()
        count = int((end - start) * fps // 1e9) + 1
        return start + np.round(np.arange(count) * 1e9 / fps).astype(np.int64)

    def state_at(self, stamp_ns: int) -> int:
        """The state in force at ``stamp_ns``: the last one at or before it."""
        return max(int(np.searchsorted(self.stamps_ns, stamp_ns, side="right")) - 1, 0)

    def plan_at(self, stamp_ns: int) -> PlanView | None:
        """The latest plan that started by ``stamp_ns`` (the first one before any started)."""
        started = [p for p in self.plans if p.stamps_ns[0] <= stamp_ns]
        return started[-1] if started else (self.plans[0] if self.plans else None)


def read_scene(bag: Path, model: mujoco.MjModel) -> RecordedScene:
    """The states, CoP and plans of ``bag``; VideoError if it holds no complete state. The
    joints are the simulation's own (``/sim/joint_states``) where a bag has them beside a
    bridge's ``/joint_states`` (a run through LoLA)."""
    with BagReader(bag) as reader:
        missing = [t for t in STATE_TOPICS if t not in reader.topics]
        if missing:
            raise VideoError(f"bag {bag} has no {', '.join(missing)}: nothing to render")
        joint_topic = TRUTH_JOINT_TOPIC if TRUTH_JOINT_TOPIC in reader.topics else STATE_TOPICS[0]
        topics = (joint_topic, *STATE_TOPICS[1:])
        joints: dict[int, tuple[tuple[str, ...], Array]] = {}
        poses: dict[str, dict[int, Array]] = {t: {} for t in STATE_TOPICS[1:]}
        names = None
        for message in reader.messages(topics):
            if message.topic == joint_topic:
                stamp, joint_names, positions, names = decode_joint_positions(message.data, names)
                joints[stamp] = (joint_names, positions)
            else:
                stamp, _, pose = decode_pose_stamped(message.data)
                poses[message.topic][stamp] = pose
        cop: dict[int, Array] = {}
        if "/sim/zmp" in reader.topics:
            for message in reader.messages(["/sim/zmp"]):
                point = reader.deserialize(message)
                stamp = point.header.stamp.sec * 1_000_000_000 + point.header.stamp.nanosec
                cop[stamp] = np.array([point.point.x, point.point.y])
        plans = _plans(reader) if all(t in reader.topics for t in PLAN_TOPICS) else []
    stamps = sorted(set(joints).intersection(*(set(p) for p in poses.values())))
    if not stamps:
        raise VideoError(f"bag {bag} holds no state with joints, torso and ball at one stamp")
    qpos = np.tile(model.qpos0, (len(stamps), 1))
    addresses: dict[str, int] = {}
    for row, stamp in enumerate(stamps):
        joint_names, positions = joints[stamp]
        for name, position in zip(joint_names, positions, strict=True):
            if name not in addresses:
                addresses[name] = model.joint(name).qposadr[0]
            qpos[row, addresses[name]] = position
        for joint, topic in ((ROOT_JOINT, "/sim/torso_pose"), (BALL_JOINT, "/sim/ball_pose")):
            pose = poses[topic][stamp]
            address = model.joint(joint).qposadr[0]
            qpos[row, address : address + 3] = pose[:3]
            qpos[row, address + 3 : address + 7] = (pose[6], *pose[3:6])  # w x y z
    cop_stamps = sorted(cop)
    return RecordedScene(
        stamps_ns=np.array(stamps, dtype=np.int64),
        qpos=qpos,
        cop_stamps_ns=np.array(cop_stamps, dtype=np.int64),
        cop=np.array([cop[s] for s in cop_stamps]).reshape(-1, 2),
        plans=plans,
    )


def _plans(reader: BagReader) -> list[PlanView]:
    """Every plan of the bag: the bounds (published last) with the three paths before them."""
    latest: dict[str, PathArrays] = {}
    plans = []
    for message in reader.messages(PLAN_TOPICS):
        if message.topic != "/planner/zmp_bounds":
            latest[message.topic] = decode_path(message.data)
            continue
        bounds = np.asarray(reader.deserialize(message).data).reshape(-1, 4)
        paths = [latest.get(topic) for topic in PLAN_TOPICS[:3]]
        if None in paths:
            continue
        foot, pelvis, zmp = paths
        if (
            len({p.stamp_ns for p in paths}) > 1
            or len(bounds) != len(foot.positions)
            or foot.frame_id not in KICK_SIDE_OF_FRAME
        ):
            continue
        plans.append(
            PlanView.from_support_frame(
                KICK_SIDE_OF_FRAME[foot.frame_id],
                foot.pose_stamps_ns,
                foot.positions,
                pelvis.positions,
                zmp.positions,
                bounds,
            )
        )
    return plans


def kick_camera(kick_side: str) -> mujoco.MjvCamera:
    """The MJCF's kick camera as a free camera, moved back, mirrored for a left kick."""
    mirror = np.array([1.0, 1.0 if kick_side == "right" else -1.0, 1.0])
    position, target = KICK_CAMERA_POSITION * mirror, KICK_CAMERA_TARGET * mirror
    forward = target - position
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = target
    camera.distance = CAMERA_DISTANCE_SCALE * float(np.linalg.norm(forward))
    camera.azimuth = math.degrees(math.atan2(forward[1], forward[0]))
    camera.elevation = math.degrees(math.asin(forward[2] / np.linalg.norm(forward)))
    return camera


class _Overlay:
    """User geoms added to a rendered scene: lines (thin capsules) and points (spheres)."""

    def __init__(self, scene: mujoco.MjvScene) -> None:
        self.scene = scene

    def _geom(self, name: str) -> mujoco.MjvGeom | None:
        if self.scene.ngeom >= self.scene.maxgeom:
            return None
        geom = self.scene.geoms[self.scene.ngeom]
        mujoco.mjv_initGeom(
            geom,
            mujoco.mjtGeom.mjGEOM_SPHERE,
            np.zeros(3),
            np.zeros(3),
            np.eye(3).ravel(),
            np.array(COLORS[name], dtype=np.float32),
        )
        self.scene.ngeom += 1
        return geom

    def line(self, name: str, points: Array, closed: bool = False) -> None:
        xyz = np.column_stack([points[:, :2], np.full(len(points), FLOOR_CLEARANCE)])
        if closed:
            xyz = np.vstack([xyz, xyz[:1]])
        for start, end in itertools.pairwise(xyz):
            if (geom := self._geom(name)) is not None:
                mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_LINE, LINE_WIDTH, start, end)

    def point(self, name: str, xy: Array) -> None:
        if (geom := self._geom(name)) is not None:
            geom.size[:] = POINT_RADIUS
            geom.pos[:] = (xy[0], xy[1], FLOOR_CLEARANCE)


def _draw(overlay: _Overlay, scene: RecordedScene, stamp: int) -> None:
    plan = scene.plan_at(stamp)
    if plan is not None:
        index = plan.index(stamp)
        overlay.line("support_polygon", plan.support_polygon(index), closed=True)
        overlay.line("zmp_bounds", plan.bounds_box(index), closed=True)
        overlay.line("zmp_path", plan.zmp)
        overlay.point("planned_zmp", plan.zmp[index])
    if not len(scene.cop_stamps_ns):
        return
    last = int(np.searchsorted(scene.cop_stamps_ns, stamp, side="right"))
    since = int(plan.stamps_ns[0]) if plan is not None else int(scene.cop_stamps_ns[0])
    first = int(np.searchsorted(scene.cop_stamps_ns, since))
    if last - first >= 2:
        overlay.line("measured_cop", scene.cop[first:last])
    if last and stamp - scene.cop_stamps_ns[last - 1] <= COP_MAX_AGE * 1e9:
        overlay.point("measured_cop", scene.cop[last - 1])


def balance_camera(plan: PlanView | None) -> mujoco.MjvCamera:
    """Straight down onto the feet as the plan starts (x forward is up in the image)."""
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    if plan is not None:
        camera.lookat[:2] = plan.support_polygon(0).mean(axis=0)
    camera.distance = INSET_VIEW_DISTANCE
    camera.azimuth, camera.elevation = 0.0, -89.9
    return camera


def _hide(scene: mujoco.MjvScene, geoms: set[int]) -> None:
    """Make the model's ``geoms`` in ``scene`` fully transparent."""
    for geom in scene.geoms[: scene.ngeom]:
        if geom.objtype == mujoco.mjtObj.mjOBJ_GEOM and geom.objid in geoms:
            geom.rgba[3] = 0.0


def render_frames(
    scene: RecordedScene, model: mujoco.MjModel, stamps: NDArray[np.int64]
) -> Iterator[NDArray[np.uint8]]:
    """RGB frames (HEIGHT, WIDTH, 3) of the scene at ``stamps`` (ns), one at a time: the kick
    camera's view, and in its lower left corner the feet seen from above, see-through, where the
    ZMP and the CoP would otherwise be hidden under the support foot."""
    data = mujoco.MjData(model)
    legs_only = mujoco.MjvOption()
    legs_only.geomgroup[UPPER_BODY_GROUP] = 0
    views = (
        (kick_camera(scene.kick_side), 1.0, mujoco.MjvOption()),
        (balance_camera(scene.plans[-1] if scene.plans else None), INSET_ALPHA, legs_only),
    )
    shell = model.material("nao_shell").id
    legs = {model.geom(name).id for name in LEG_GEOMS}
    # No multisampling: the largest share of a software-rendered frame (module docstring).
    model.vis.quality.offsamples = 0
    with (
        mujoco.Renderer(model, HEIGHT, WIDTH) as main,
        mujoco.Renderer(model, INSET_SIZE, INSET_SIZE) as inset,
    ):
        for stamp in stamps:
            data.qpos[:] = scene.qpos[scene.state_at(int(stamp))]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_camlight(model, data)  # the lights, placed by the kinematics
            images = []
            for renderer, (camera, alpha, options) in zip((main, inset), views, strict=True):
                model.mat_rgba[shell, 3] = alpha
                renderer.update_scene(data, camera=camera, scene_option=options)
                renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
                if renderer is inset:
                    _hide(renderer.scene, legs)
                _draw(_Overlay(renderer.scene), scene, int(stamp))
                images.append(renderer.render())
            frame = images[0].copy()
            frame[-INSET_SIZE - 2 :, : INSET_SIZE + 2] = 255  # a white border
            frame[-INSET_SIZE:, :INSET_SIZE] = images[1]
            yield frame
    model.mat_rgba[shell, 3] = 1.0


@dataclass(frozen=True)
class Video:
    path: Path
    frames: int
    fps: float
    start_ns: int  # simulated time of the first frame


def render_video(bag: Path, out: Path, fps: float = FPS) -> Video:
    """Write the MP4 of the run in ``bag`` to ``out``; VideoError if there is nothing to show."""
    model = load_mujoco_model()
    scene = read_scene(Path(bag), model)
    stamps = scene.frame_stamps(fps)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio_ffmpeg.write_frames(
        str(out),
        (WIDTH, HEIGHT),
        fps=fps,
        codec="libx264",
        ffmpeg_log_level="error",
        output_params=["-preset", "veryfast"],
    )
    writer.send(None)
    try:
        for frame in render_frames(scene, model, stamps):
            writer.send(frame)
    except BaseException:
        # A Ctrl-C reaches ffmpeg too (one process group): its failing close must not hide why.
        with contextlib.suppress(Exception):
            writer.close()
        raise
    writer.close()
    return Video(out, len(stamps), fps, int(stamps[0]))


def render_still(bag: Path, out: Path, at: float) -> Path:
    """A PNG of the frame ``at`` s after the video's first frame."""
    from matplotlib.image import imsave

    model = load_mujoco_model()
    scene = read_scene(Path(bag), model)
    start, end = scene.window_ns()
    stamp = min(start + round(at * 1e9), end)
    (frame,) = render_frames(scene, model, np.array([stamp], dtype=np.int64))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    imsave(out, frame)
    return out
