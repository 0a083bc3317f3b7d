"""Simulation snapshots of a kick (paper Fig. 3): the MuJoCo state at chosen instants, rendered.

:func:`~dmp_kick.sim.kick_run.execute_plan` keeps measurements, not states. Rather than a second
copy of its control loop, the kick is run by ``execute_plan`` itself on a :class:`RecordingWorld`,
a :class:`~dmp_kick.sim.world.NaoWorld` whose ``step`` also keeps a copy of ``qpos`` after every
control period. Replaying those ``qpos`` into a fresh ``MjData`` and rendering from the MJCF
camera ``kick_cam`` gives the frames.

Rendering is offscreen and needs ``MUJOCO_GL=egl`` (or ``osmesa``) in the environment before
``mujoco`` is first imported; :mod:`dmp_kick.report` sets it when imported first, the ``eval``
command and the tests set it themselves.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from dmp_kick.core.plan import KickPlan
from dmp_kick.model.mjcf import KICK_CAMERA
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.sim.kick_run import KickRecord, execute_plan
from dmp_kick.sim.world import NaoWorld

Array = NDArray[np.float64]

FRAME_HEIGHT = 300
FRAME_WIDTH = 400


class RecordingWorld(NaoWorld):
    """A NaoWorld that keeps (time, qpos) after every control period it steps."""

    def __init__(
        self, params: SimParameters = DEFAULT_SIM_PARAMETERS, control_period: float = 0.01
    ) -> None:
        self.history_times: list[float] = []
        self.history_qpos: list[Array] = []
        super().__init__(params, control_period)

    def step(self, periods: int = 1) -> None:
        # One period at a time so a multi-period settle is recorded at the same resolution.
        for _ in range(periods):
            super().step(1)
            self.history_times.append(self.time)
            self.history_qpos.append(self.data.qpos.copy())


def snapshot_times(plan: KickPlan) -> list[float]:
    """Six instants (s from kick start): start, lift, back-swing, contact, follow-through, end.

    The back-swing is the rearmost foot position before contact; lift is halfway to it.
    """
    contact = plan.contact_index
    back = int(np.argmin(plan.foot[: contact + 1, 0]))
    end = len(plan.times) - 1
    indices = [0, back // 2, back, contact, (contact + end) // 2, end]
    return [float(plan.times[i]) for i in indices]


def kick_snapshots(
    plan: KickPlan,
    times: Sequence[float],
    params: SimParameters = DEFAULT_SIM_PARAMETERS,
) -> tuple[list[Array], KickRecord, mujoco.MjModel]:
    """Run ``plan`` with ``execute_plan`` and return the qpos at ``times`` (s from kick start,
    the nearest control period), the run's record and the model the states belong to."""
    world = RecordingWorld(params)
    record = execute_plan(world, plan)
    # A frame is the state at the END of the control period that starts at t: the state at the
    # kick start itself was recorded before execute_plan put the ball in place.
    history = np.array(world.history_times) - world.control_period
    kick_start = record.times[0]
    frames = [
        world.history_qpos[int(np.argmin(np.abs(history - (kick_start + t))))].copy() for t in times
    ]
    return frames, record, world.model


def render_frames(
    frames: Sequence[Array],
    model: mujoco.MjModel,
    camera: str = KICK_CAMERA,
    height: int = FRAME_HEIGHT,
    width: int = FRAME_WIDTH,
) -> list[NDArray[np.uint8]]:
    """RGB images (height, width, 3) of the states ``frames`` (qpos vectors of ``model``)."""
    data = mujoco.MjData(model)
    images = []
    with mujoco.Renderer(model, height, width) as renderer:
        for qpos in frames:
            data.qpos[:] = qpos
            mujoco.mj_forward(model, data)
            renderer.update_scene(data, camera=camera)
            images.append(renderer.render().copy())
    return images


def render_snapshots(
    frames: Sequence[Array],
    model: mujoco.MjModel,
    path: Path,
    camera: str = KICK_CAMERA,
    labels: Sequence[str] | None = None,
    height: int = FRAME_HEIGHT,
    width: int = FRAME_WIDTH,
) -> Path:
    """One PNG with the ``frames`` side by side (Fig. 3 style), exactly
    ``len(frames)·width × height`` pixels, each frame optionally labelled in its corner."""
    images = render_frames(frames, model, camera, height, width)
    strip = np.concatenate(images, axis=1)
    dpi = 100
    figure = Figure(figsize=(strip.shape[1] / dpi, strip.shape[0] / dpi), dpi=dpi)
    ax = figure.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.imshow(strip, interpolation="nearest")
    ax.set_axis_off()
    for i, label in enumerate(labels or ()):
        ax.text(
            i * width + 8,
            8,
            label,
            color="white",
            fontsize=11,
            va="top",
            ha="left",
            bbox={"facecolor": "black", "alpha": 0.5, "pad": 2, "linewidth": 0},
        )
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=dpi)
    return path
