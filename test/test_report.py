"""Figures and snapshots of dmp_kick.report: the plotted quantities, PNG sizes, moving frames."""

import itertools

import matplotlib.image
import numpy as np
import pytest

from dmp_kick.core.pelvis import central_differences
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.workspace_map import REASONS, SERVED, WorkspaceMap
from dmp_kick.report import figures, snapshots
from dmp_kick.resources import default_primitive_file

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
RIGHT_BALL = (0.165, -0.05, 0.05)
LEFT_BALL = (0.175, 0.06, 0.05)
DPI = 40  # small images: the tests check sizes, not looks


@pytest.fixture(scope="module")
def primitive():
    return load_primitive(default_primitive_file())


@pytest.fixture(scope="module")
def plans(primitive):
    """qp and none plans of one right and one left kick."""
    return {
        (side, method): plan_kick(primitive, np.array(ball), PlanOptions(method=method))
        for side, ball in (("right", RIGHT_BALL), ("left", LEFT_BALL))
        for method in ("qp", "none")
    }


@pytest.fixture(scope="module")
def kick(plans):
    """Snapshots of the right qp kick: (times, frames, record, model)."""
    plan = plans["right", "qp"]
    times = snapshots.snapshot_times(plan)
    frames, record, model = snapshots.kick_snapshots(plan, times)
    return times, frames, record, model


def png_shape(path):
    assert path.read_bytes()[:8] == PNG_SIGNATURE
    return matplotlib.image.imread(path).shape


@pytest.mark.parametrize("side", ["right", "left"])
def test_pattern_zmp_is_what_method_none_replays(plans, side):
    # Our ZMP of the demonstrated pelvis must be the planner's own for method none, bit for bit
    # up to rounding, or the blue ZMP curve of Fig. 2 would not be the demonstration's.
    np.testing.assert_allclose(
        figures.pattern_zmp(plans[side, "qp"]), plans[side, "none"].zmp, atol=1e-12
    )


@pytest.mark.parametrize("side", ["right", "left"])
def test_eq8_bounds_put_the_backward_difference_zmp_on_the_eq6_bounds(plans, side):
    """Independent recomputation: with x_P(t) at an eq. 8 bound and the backward-difference
    acceleration, the eq. 5 ZMP lands exactly on an eq. 6 bound."""
    plan = plans[side, "none"]
    dt = plan.times[1] - plan.times[0]
    lower, upper = figures.eq8_pelvis_bounds(plan)
    p = plan.pelvis[:, :2]
    mirror = np.array([1.0, -1.0]) if side == "left" else np.ones(2)
    for k in (5, plan.contact_index, len(p) - 3):
        for bound in (lower[k], upper[k]):
            acc = (bound - 2.0 * p[k - 1] + p[k - 2]) / dt**2
            zmp = plan.com_model.zmp(
                bound * mirror,
                acc * mirror,
                plan.foot[k, :2] * mirror,
                plan.foot_acceleration[k, :2] * mirror,
            )
            zmp *= mirror
            edges = np.array([plan.zmp_lower[k], plan.zmp_upper[k]])
            assert np.min(np.abs(edges - zmp), axis=0) == pytest.approx([0.0, 0.0], abs=1e-9)
    assert np.all(upper > lower)


def test_demonstrated_pelvis_leaves_its_eq8_band_and_its_zmp_the_bounds(plans):
    plan = plans["right", "none"]
    lower, upper = figures.eq8_pelvis_bounds(plan)
    pelvis = plan.pelvis[:, :2]
    outside = (pelvis < lower - 1e-9) | (pelvis > upper + 1e-9)
    assert outside.any()
    # The shipped human demonstration shifts the weight too little.
    assert plan.zmp_violation > 0.002


def test_demonstration_foot_follows_the_primitive_on_the_plan_grid(primitive, plans):
    plan = plans["right", "qp"]
    dt = float(plan.times[1] - plan.times[0])
    foot = figures.demonstration_foot(primitive, dt, len(plan.times))
    assert foot.shape == plan.foot.shape
    np.testing.assert_allclose(foot[0], primitive.foot_strike.start, atol=1e-9)
    # The strike ends near the demonstrated contact (the DMP reaches its goal at the end).
    contact = round(primitive.contact_time / dt)
    assert np.linalg.norm(foot[contact] - primitive.contact_position) < 0.01
    assert np.all(foot[:, 2] >= 0.0)
    _, acceleration = central_differences(foot, np.zeros(3), dt)
    assert np.all(np.isfinite(acceleration))


def test_demonstration_orientation_follows_the_primitive_on_the_plan_grid(primitive, plans):
    """Fig. 2's blue yaw and pitch: the demonstrated sole turns from its start to the
    demonstrated contact orientation by the contact sample, as unit quaternions."""
    plan = plans["right", "qp"]
    dt = float(plan.times[1] - plan.times[0])
    turn = figures.demonstration_foot_orientation(primitive, dt, len(plan.times))
    assert turn.shape == (len(plan.times), 4)
    np.testing.assert_allclose(np.linalg.norm(turn, axis=1), 1.0, atol=1e-9)
    contact = round(primitive.contact_time / dt)
    # Either sign of a quaternion is one rotation.
    assert abs(turn[contact] @ primitive.contact_orientation) > 1.0 - 1e-4
    pitch = np.degrees(figures.sole_pitch(turn))
    # The power demonstration: toe down on the backswing (+23°), up through the ball (-14°).
    assert pitch.max() > 15.0 and pitch.min() < -10.0


def test_fig2_and_fig4_png_sizes(primitive, plans, tmp_path):
    chosen = [plans["right", "qp"], plans["left", "qp"]]
    fig2 = figures.plot_fig2(chosen, primitive, tmp_path / "fig2.png", "ab", dpi=DPI)
    width, height = figures.FIG2_COLUMN_SIZE
    assert png_shape(fig2)[:2] == (round(height * DPI), round(2 * width * DPI))
    fig4 = figures.plot_fig4(chosen, tmp_path / "fig4.png", "ab", dpi=DPI)
    width, height = figures.FIG4_SIZE
    assert png_shape(fig4)[:2] == (round(height * DPI), round(width * DPI))


def test_workspace_map_png_size(tmp_path):
    balls = np.array([[0.15, -0.05], [0.2, -0.02], [0.15, 0.05], [0.2, 0.02]])
    path = figures.plot_workspace_map(
        balls,
        [True, False, False, True],
        np.array([0.006, -0.002, np.nan, 0.001]),
        [False, False, True, False],
        tmp_path / "map.png",
        "test",
        dpi=DPI,
    )
    width, height = figures.WORKSPACE_MAP_SIZE
    assert png_shape(path)[:2] == (round(height * DPI), round(width * DPI))


def test_workspace_codes_png_draws_every_code_the_map_may_hold(tmp_path):
    codes = "".join((SERVED, *REASONS))
    assert set(figures.CODE_COLOURS) == set(figures.CODE_NAMES) == set(codes)
    workspace = WorkspaceMap(
        xs=(0.15, 0.16),
        ys=tuple(0.01 * k for k in range(len(codes))),
        directions=(-0.1, 0.1),
        codes=((codes, codes[::-1]), (codes[::-1], codes)),
        strike=(0.0,),
        direction_law=(0.0, 1.0, 0.0, 0.0),
    )
    path = figures.plot_workspace_codes(workspace, tmp_path / "codes.png", dpi=DPI)
    width, height = figures.WORKSPACE_CODES_SIZE
    assert png_shape(path)[:2] == (round(height * DPI), round(width * DPI))


def test_zmp_plot_png_size(plans, kick, tmp_path):
    _, _, record, _ = kick
    path = figures.plot_zmp(plans["right", "qp"], record, tmp_path / "zmp.png", dpi=DPI)
    width, height = figures.ZMP_SIZE
    assert png_shape(path)[:2] == (round(height * DPI), round(width * DPI))


def test_snapshot_states_come_from_the_kick(plans, kick):
    times, frames, record, model = kick
    plan = plans["right", "qp"]
    assert len(times) == len(frames) == 6
    assert times[0] == 0.0 and times[-1] == pytest.approx(plan.times[-1])
    assert times == sorted(times)
    assert all(frame.shape == (model.nq,) for frame in frames)
    # The robot (and later the ball) moves: consecutive states differ.
    for first, second in itertools.pairwise(frames):
        assert np.max(np.abs(first - second)) > 1e-3
    assert record.kick_end_index == len(plan.times)


def test_rendered_frames_differ_and_strip_has_the_expected_size(kick, tmp_path):
    _, frames, _, model = kick
    height, width = 90, 120
    images = snapshots.render_frames(frames, model, height=height, width=width)
    assert all(image.shape == (height, width, 3) for image in images)
    assert all(image.std() > 5.0 for image in images)  # a scene, not a blank buffer
    for first, second in itertools.pairwise(images):
        assert np.mean(np.abs(first.astype(float) - second.astype(float))) > 0.1
    path = snapshots.render_snapshots(
        frames, model, tmp_path / "fig3.png", labels=["a"] * len(frames), height=height, width=width
    )
    assert png_shape(path)[:2] == (height, len(frames) * width)
