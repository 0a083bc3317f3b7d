"""The paper's figures for our plans and runs, written as PNG files (matplotlib, no display).

Figures are built on :class:`matplotlib.figure.Figure` directly, never through ``pyplot``: no
backend is selected, no global figure state is kept, so this works headless and in worker
processes. A PNG is ``size × dpi`` pixels exactly (no tight bounding box).

Frames: Fig. 2 and the ZMP/CoP plot are in the executing support-sole frame S of each plan
(docs/CONVENTIONS.md; a left kick's S is the mirror image), Fig. 4 and the workspace map are in
``base_footprint``, where the balls are given.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Patch, Polygon, Rectangle
from numpy.typing import NDArray

from dmp_kick.core.demonstration import FOOT_REST
from dmp_kick.core.kick_geometry import Workspace, mirror_if_left, support_to_footprint
from dmp_kick.core.pelvis import central_differences
from dmp_kick.core.plan import KickPlan
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.rotations import mirror, quaternion_to_matrix, yaw
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.model.nao_table import BALL_RADIUS, sole_hull
from dmp_kick.sim.kick_run import KickRecord

Array = NDArray[np.float64]

GENERATED = "tab:red"
DEMONSTRATED = "tab:blue"
BOUND = "black"
#: Inches of one Fig. 2 column (8 rows: x_E, y_E, the sole's yaw and pitch, x_P, y_P, model
#: ZMP x and y).
FIG2_COLUMN_SIZE = (4.2, 18.0)
#: Every how many samples Fig. 4 draws the kicking sole's heading on its path, and how long
#: (m, to scale).
HEADING_EVERY = 10
HEADING_LENGTH = 0.02
FIG4_SIZE = (7.0, 6.0)
ZMP_SIZE = (8.0, 6.0)
WORKSPACE_MAP_SIZE = (9.5, 8.0)
#: Inches of the measured workspace map: one panel per mapped direction, three per row.
WORKSPACE_CODES_SIZE = (12.0, 11.0)
#: Colours of the map's cell codes (core/workspace_map.py).
CODE_COLOURS = {
    "o": "tab:green",
    "s": "black",
    "l": "lightgrey",
    "v": "darkgrey",
    "p": "tab:purple",
    "d": "white",
    "f": "tab:red",
    "m": "tab:orange",
    "a": "gold",
    "b": "tab:brown",
}
CODE_NAMES = {
    "o": "served",
    "s": "hits the support foot",
    "l": "out of the leg's reach",
    "v": "joint speed",
    "p": "no ZMP-feasible pelvis",
    "d": "direction not calibrated",
    "f": "fell (sim)",
    "m": "missed the contact point (sim)",
    "a": "ball > 5° off (sim)",
    "b": "CoP or sole tilt (sim)",
}
#: Smallest y range of a Fig. 2 panel (m), so a trajectory that barely moves looks flat instead
#: of showing its rounding noise magnified.
MIN_PANEL_SPAN = 0.005
#: The same for an angle panel (degrees).
MIN_ANGLE_SPAN = 2.0


def support_side(kick_side: str) -> str:
    return "left" if kick_side == "right" else "right"


def _bounds_in_right_frame(lower: Array, upper: Array, kick_side: str) -> tuple[Array, Array]:
    """Per-axis bounds (T,2) under the y → −y mirror of a left kick (the mirror is its own
    inverse, so the same call maps both ways): y bounds swap and change sign."""
    if kick_side == "right":
        return lower, upper
    mirrored_lower, mirrored_upper = lower.copy(), upper.copy()
    mirrored_lower[:, 1] = -upper[:, 1]
    mirrored_upper[:, 1] = -lower[:, 1]
    return mirrored_lower, mirrored_upper


def demonstration_foot(primitive: KickPrimitive, dt: float, samples: int) -> Array:
    """The demonstrated kicking-foot path E (samples,3) in the right-kick S, on the plans' grid.

    It is the primitive rolled out with the demonstration's own start and goal (strike, then the
    retraction from the strike's end state), timed as :func:`~dmp_kick.core.plan.plan_kick`
    times a kick at ``time_scale`` 1, so it lines up sample by sample with the plans. Past its
    end the foot rests.
    """
    strike_steps = max(round(primitive.contact_time / dt), 2)
    strike = primitive.foot_strike.rollout(dt=dt, duration=strike_steps * dt)
    retract_steps = max(round(primitive.foot_retract.duration / dt), 2)
    retract = primitive.foot_retract.rollout(
        dt=dt,
        start=strike.position[-1],
        duration=retract_steps * dt,
        initial_velocity=strike.velocity[-1],
    )
    path = np.vstack([strike.position, retract.position[1:]])[:samples]
    if len(path) < samples:
        path = np.vstack([path, np.repeat(path[-1:], samples - len(path), axis=0)])
    path[:, 2] = np.maximum(path[:, 2], 0.0)  # as planned feet: never below the floor
    return path


def demonstration_foot_orientation(primitive: KickPrimitive, dt: float, samples: int) -> Array:
    """The demonstrated kicking-sole orientation (samples,4; w, x, y, z) in the right-kick S,
    on the plans' grid as :func:`demonstration_foot`: the orientation DMPs rolled out with the
    demonstration's own start and goals. Past its end the sole keeps its last orientation."""
    strike_steps = max(round(primitive.contact_time / dt), 2)
    turning = primitive.foot_strike_orientation.rollout(dt=dt, duration=strike_steps * dt)
    retract_steps = max(round(primitive.foot_retract_orientation.duration / dt), 2)
    untwist = primitive.foot_retract_orientation.rollout(
        dt=dt,
        start=turning.quaternion[-1],
        duration=retract_steps * dt,
        initial_angular_velocity=turning.angular_velocity[-1],
    )
    path = np.vstack([turning.quaternion, untwist.quaternion[1:]])[:samples]
    if len(path) < samples:
        path = np.vstack([path, np.repeat(path[-1:], samples - len(path), axis=0)])
    return path


def sole_pitch(quaternion: Array) -> Array:
    """Pitch (rad) of the rotated x axis above the horizontal, toe down positive (the sole's
    rotation about its y axis, as AnklePitch)."""
    matrix = quaternion_to_matrix(quaternion)
    return np.arcsin(np.clip(-matrix[..., 2, 0], -1.0, 1.0))


def pattern_zmp(plan: KickPlan) -> Array:
    """Model ZMP (T,2, eq. 5) of the demonstrated pelvis pattern with the plan's foot, in S.

    This is what method ``none`` replays, with the planner's discretisation (central
    differences, the pelvis at rest before the kick).
    """
    side = plan.kick_side
    dt = float(plan.times[1] - plan.times[0])
    pattern = mirror_if_left(plan.pelvis_pattern, side)[:, :2]
    _, acceleration = central_differences(pattern, np.zeros(2), dt)
    foot = mirror_if_left(plan.foot, side)[:, :2]
    foot_acc = mirror_if_left(plan.foot_acceleration, side)[:, :2]
    return mirror_if_left(plan.com_model.zmp(pattern, acceleration, foot, foot_acc), side)


def eq8_pelvis_bounds(plan: KickPlan, pelvis: Array | None = None) -> tuple[Array, Array]:
    """Eq. 8: per sample, the pelvis x_P, y_P (lower, upper (T,2), S) that keep the model ZMP
    within the plan's eq. 6 bounds, given the pelvis's own two previous samples.

    With the backward difference ẍ_P(t) = (x_P(t) − 2x_P(t−Δt) + x_P(t−2Δt))/Δt², eq. 5 is
    affine in x_P(t): ZMP = a·x_P(t) + C. a and C are read off the plan's COM model itself
    (so any offset it carries is in C). Eq. 5 puts k1 on ẍ_P, so a = k1·(1 − l/(gΔt²)) and C
    carries k1·l/(gΔt²)·(2x_P(t−Δt) − x_P(t−2Δt)); the paper prints eq. 8 with k1 − l/(gΔt²)
    and without that k1, which drops k1 from the pelvis acceleration. The bounds here are the
    ones consistent with the eq. 5 ZMP the plans are checked against. a < 0, so x⁺ gives the
    lower pelvis bound. The band is only |x⁺ − x⁻|/|a| wide (≈ 0.1-0.3 mm at Δt = 10 ms):
    given its past, the pelvis has almost no freedom at the next sample. Before the kick the
    pelvis rests at its first sample. ``pelvis`` defaults to the plan's.
    """
    side = plan.kick_side
    dt = float(plan.times[1] - plan.times[0])
    p = mirror_if_left(plan.pelvis if pelvis is None else pelvis, side)[:, :2]
    foot = mirror_if_left(plan.foot, side)[:, :2]
    foot_acc = mirror_if_left(plan.foot_acceleration, side)[:, :2]
    previous = np.vstack([p[:1], p[:-1]])
    before_previous = np.vstack([p[:1], p[:1], p[:-2]])
    zero = np.zeros_like(p)
    model = plan.com_model
    constant = model.zmp(zero, (before_previous - 2.0 * previous) / dt**2, foot, foot_acc)
    slope = model.zmp(np.ones_like(p), np.ones_like(p) / dt**2, foot, foot_acc) - model.zmp(
        zero, zero, foot, foot_acc
    )
    zmp_lower, zmp_upper = _bounds_in_right_frame(plan.zmp_lower, plan.zmp_upper, side)
    first = (zmp_lower - constant) / slope
    second = (zmp_upper - constant) / slope
    return _bounds_in_right_frame(np.minimum(first, second), np.maximum(first, second), side)


def _ball_title(plan: KickPlan, label: str) -> str:
    return (
        f"{label}ball ({plan.ball[0]:.3f}, {plan.ball[1]:.3f}) m, {plan.kick_side} foot, "
        f"{plan.method}"
    )


def _save(figure: Figure, path: Path, dpi: int) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=dpi)
    return path


def plot_fig2(
    plans: Sequence[KickPlan],
    primitive: KickPrimitive,
    path: Path,
    labels: Sequence[str] | None = None,
    dpi: int = 100,
) -> Path:
    """Paper Fig. 2: per plan a column x_E, y_E, the kicking sole's yaw and pitch (the
    orientation the paper left out), x_P, y_P and the model ZMP x, y over time.

    Red: the plan. Blue: the demonstration, i.e. the foot of :func:`demonstration_foot` and
    :func:`demonstration_foot_orientation`, and the pelvis pattern (mirrored for a left kick),
    and in the ZMP rows the ZMP of that pattern with the planned foot (:func:`pattern_zmp`, what
    method ``none`` would replay). Dotted: on x_P, y_P the eq. 8 bounds of the plan
    (:func:`eq8_pelvis_bounds`); on the ZMP rows the eq. 6 bounds. All in the plan's support
    frame S.
    """
    columns = len(plans)
    width, height = FIG2_COLUMN_SIZE
    figure = Figure(figsize=(width * columns, height), layout="constrained")
    axes = figure.subplots(8, columns, sharex="col", squeeze=False)
    names = (
        "x_E (m)",
        "y_E (m)",
        "yaw_E (°)",
        "pitch_E (°)",
        "x_P (m)",
        "y_P (m)",
        "x_ZMP, model (m)",
        "y_ZMP, model (m)",
    )
    for column, plan in enumerate(plans):
        dt = float(plan.times[1] - plan.times[0])
        demo_foot = mirror_if_left(
            demonstration_foot(primitive, dt, len(plan.times)), plan.kick_side
        )
        demo_turn = demonstration_foot_orientation(primitive, dt, len(plan.times))
        if plan.kick_side == "left":
            demo_turn = mirror(demo_turn)
        lower, upper = eq8_pelvis_bounds(plan)
        demo_zmp = pattern_zmp(plan)
        series = (
            (plan.foot[:, 0], demo_foot[:, 0], None),
            (plan.foot[:, 1], demo_foot[:, 1], None),
            (np.degrees(yaw(plan.foot_orientation)), np.degrees(yaw(demo_turn)), None),
            (
                np.degrees(sole_pitch(plan.foot_orientation)),
                np.degrees(sole_pitch(demo_turn)),
                None,
            ),
            (plan.pelvis[:, 0], plan.pelvis_pattern[:, 0], (lower[:, 0], upper[:, 0])),
            (plan.pelvis[:, 1], plan.pelvis_pattern[:, 1], (lower[:, 1], upper[:, 1])),
            (plan.zmp[:, 0], demo_zmp[:, 0], (plan.zmp_lower[:, 0], plan.zmp_upper[:, 0])),
            (plan.zmp[:, 1], demo_zmp[:, 1], (plan.zmp_lower[:, 1], plan.zmp_upper[:, 1])),
        )
        for row, (generated, demonstrated, bounds) in enumerate(series):
            ax = axes[row, column]
            ax.plot(plan.times, demonstrated, color=DEMONSTRATED, label="demonstration")
            ax.plot(plan.times, generated, color=GENERATED, label="generated")
            if bounds is not None:
                for bound in bounds:
                    ax.plot(plan.times, bound, color=BOUND, linestyle=":", linewidth=1.0)
            low, high = ax.get_ylim()
            span = MIN_PANEL_SPAN if names[row].endswith("(m)") else MIN_ANGLE_SPAN
            if high - low < span:
                centre = 0.5 * (low + high)
                ax.set_ylim(centre - span / 2, centre + span / 2)
            ax.ticklabel_format(axis="y", useOffset=False)
            ax.set_ylabel(names[row])
            ax.grid(alpha=0.3)
        label = f"({labels[column]}) " if labels is not None else ""
        axes[0, column].set_title(_ball_title(plan, label), fontsize=9)
        axes[-1, column].set_xlabel("time from kick start (s)")
    axes[0, 0].legend(fontsize=8, loc="best")
    figure.suptitle(
        "Fig. 2: foot E, its sole's yaw and pitch, and pelvis P in the support frame S; dotted: "
        "eq. 8 pelvis bounds (rows 5-6) and eq. 6 ZMP bounds (rows 7-8)",
        fontsize=10,
    )
    return _save(figure, path, dpi)


def _outline(ax: Axes, polygon: Array, **style: object) -> None:
    ax.add_patch(Polygon(polygon, closed=True, fill=False, **style))


def plot_fig4(
    plans: Sequence[KickPlan],
    path: Path,
    labels: Sequence[str] | None = None,
    dpi: int = 100,
) -> Path:
    """Paper Fig. 4: kicking-foot paths E in the x-y plane of ``base_footprint``.

    Each plan's ball is a filled circle of the ball's radius (axes to scale), the kicking sole
    at contact a dotted outline in the plan's colour (turned by its yaw), the sole's heading an
    arrow every :data:`HEADING_EVERY` samples of the path, the support sole a black outline and
    the kicking sole at rest a grey dashed outline.
    """
    figure = Figure(figsize=FIG4_SIZE, layout="constrained")
    ax = figure.subplots()
    colours = [f"C{i}" for i in range(10)]
    drawn_supports: set[str] = set()
    for i, plan in enumerate(plans):
        colour = colours[i % len(colours)]
        side = plan.kick_side
        foot = support_to_footprint(plan.foot, side)
        label = f"({labels[i]}) " if labels is not None else ""
        ax.plot(
            foot[:, 0],
            foot[:, 1],
            color=colour,
            label=f"{label}ball ({plan.ball[0]:.3f}, {plan.ball[1]:.3f})",
        )
        ax.add_patch(Circle(tuple(plan.ball[:2]), BALL_RADIUS, color=colour, alpha=0.6))
        heading = yaw(plan.foot_orientation)
        shown = slice(0, len(foot), HEADING_EVERY)
        ax.quiver(
            foot[shown, 0],
            foot[shown, 1],
            np.cos(heading[shown]),
            np.sin(heading[shown]),
            color=colour,
            angles="xy",
            scale_units="xy",
            scale=1.0 / HEADING_LENGTH,
            width=0.003,
        )
        contact = foot[plan.contact_index, :2]
        turn = heading[plan.contact_index]
        rotation = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
        outline = np.array(sole_hull(side)) @ rotation.T + contact
        _outline(ax, outline, edgecolor=colour, linestyle=":")
        if side not in drawn_supports:
            drawn_supports.add(side)
            origin = support_to_footprint(np.zeros(3), side)[:2]
            _outline(ax, np.array(sole_hull(support_side(side))) + origin, edgecolor="black")
            rest = support_to_footprint(mirror_if_left(np.array(FOOT_REST), side), side)[:2]
            _outline(ax, np.array(sole_hull(side)) + rest, edgecolor="grey", linestyle="--")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x, base_footprint (m)")
    ax.set_ylabel("y, base_footprint (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title("Fig. 4: kicking-foot paths and balls (to scale)", fontsize=10)
    return _save(figure, path, dpi)


def plot_zmp(plan: KickPlan, record: KickRecord, path: Path, dpi: int = 100) -> Path:
    """Planned model ZMP and its eq. 6 bounds against the measured support-foot CoP of a run.

    Both in ``base_footprint`` (the simulator's world), over time from the kick start; gaps in
    the CoP are samples where the support foot carried no load.
    """
    side = plan.kick_side
    offset = support_to_footprint(np.zeros(3), side)[:2]
    times = np.array(record.times) - record.times[0]
    cop = np.array([np.full(2, np.nan) if c is None else c for c in record.cop])
    figure = Figure(figsize=ZMP_SIZE, layout="constrained")
    axes = figure.subplots(2, 1, sharex=True)
    for axis, name in enumerate("xy"):
        ax = axes[axis]
        ax.plot(plan.times, plan.zmp[:, axis] + offset[axis], color=GENERATED, label="model ZMP")
        for bound in (plan.zmp_lower, plan.zmp_upper):
            ax.plot(plan.times, bound[:, axis] + offset[axis], color=BOUND, linestyle=":")
        ax.plot(times, cop[:, axis], color="tab:green", label="measured CoP (support foot)")
        ax.axvline(plan.times[plan.contact_index], color="grey", linewidth=0.8)
        ax.set_ylabel(f"{name} (m)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, loc="best")
    axes[0].set_xlim(0.0, max(float(plan.times[-1]), 0.0) + 0.3)
    axes[1].set_xlabel("time from kick start (s); grey line: planned ball contact")
    axes[0].set_title(_ball_title(plan, "ZMP vs CoP, "), fontsize=10)
    return _save(figure, path, dpi)


def _cell_size(values: Array) -> float:
    """Grid spacing of ball coordinates (m); 12.5 mm when there is no grid to read it from."""
    steps = np.diff(np.unique(np.round(values, 6)))
    return float(np.min(steps)) if len(steps) else 0.0125


def plot_workspace_map(
    balls: Array,
    success: Sequence[bool],
    min_cop_margin: Array,
    refused: Sequence[bool],
    path: Path,
    title: str,
    dpi: int = 100,
) -> Path:
    """Success and measured minimum CoP margin (mm) per ball over the workspace.

    ``balls`` (N,2) in ``base_footprint``. One row of panels per kicking foot (left-foot balls,
    y > 0, on top), each ball a cell of the grid spacing: green success, red failure, grey with
    an × refused by the planner; on the right the margin, colour and value.
    """
    balls = np.asarray(balls, dtype=float)
    ok = np.asarray(success, dtype=bool)
    no_plan = np.asarray(refused, dtype=bool)
    margin_mm = np.asarray(min_cop_margin, dtype=float) * 1000.0
    width, height = _cell_size(balls[:, 0]), _cell_size(balls[:, 1])
    sides = [
        side
        for side, mask in (("left", balls[:, 1] > 0), ("right", balls[:, 1] <= 0))
        if mask.any()
    ]
    figure = Figure(figsize=WORKSPACE_MAP_SIZE, layout="constrained")
    axes = figure.subplots(len(sides), 2, squeeze=False)
    finite = ~no_plan & np.isfinite(margin_mm)
    limit = max(float(np.max(np.abs(margin_mm[finite]), initial=1.0)), 1.0)
    norm = Normalize(-limit, limit)
    cmap = colormaps["RdYlGn"]
    for row, side in enumerate(sides):
        on_side = balls[:, 1] > 0 if side == "left" else balls[:, 1] <= 0
        for ax in axes[row]:
            ax.set_aspect("equal")
            ax.set_ylabel(f"ball y (m), {side} foot")
            ax.grid(alpha=0.3)
        for i in np.flatnonzero(on_side):
            corner = (balls[i, 0] - width / 2, balls[i, 1] - height / 2)
            state = "grey" if no_plan[i] else ("tab:green" if ok[i] else "tab:red")
            axes[row, 0].add_patch(
                Rectangle(corner, width, height, facecolor=state, edgecolor="white")
            )
            colour = cmap(norm(margin_mm[i])) if finite[i] else "lightgrey"
            axes[row, 1].add_patch(
                Rectangle(corner, width, height, facecolor=colour, edgecolor="white")
            )
            if no_plan[i]:
                for ax in axes[row]:
                    ax.plot(*balls[i], marker="x", color="black", markersize=6)
            elif finite[i]:
                axes[row, 1].text(
                    *balls[i], f"{margin_mm[i]:.0f}", ha="center", va="center", fontsize=7
                )
        for ax in axes[row]:
            ax.set_xlim(balls[on_side, 0].min() - width, balls[on_side, 0].max() + width)
            ax.set_ylim(balls[on_side, 1].min() - height, balls[on_side, 1].max() + height)
    axes[0, 0].set_title(f"{title}: success (green), failure (red), refused (×)", fontsize=10)
    axes[0, 1].set_title(f"{title}: min measured CoP margin, single support (mm)", fontsize=10)
    for ax in axes[-1]:
        ax.set_xlabel("ball x, base_footprint (m)")
    figure.colorbar(ScalarMappable(norm, cmap), ax=axes[:, 1].tolist(), label="mm")
    return _save(figure, path, dpi)


def plot_workspace_codes(workspace: WorkspaceMap, path: Path, dpi: int = 100) -> Path:
    """The measured workspace map of a right kick: per mapped direction the ball places
    (base_footprint; the left foot's map is the mirror image), each cell coloured by its code
    (green served, the others the reason it is not: :data:`CODE_COLOURS`), with the support
    sole, the kicking sole at rest and the old hand-set box (dashed) to scale."""
    columns = 3
    rows = -(-len(workspace.directions) // columns)
    figure = Figure(figsize=WORKSPACE_CODES_SIZE, layout="constrained")
    axes = figure.subplots(rows, columns, squeeze=False, sharex=True, sharey=True)
    dx = workspace.xs[1] - workspace.xs[0]
    dy = workspace.ys[1] - workspace.ys[0]
    support = np.array(sole_hull("left")) + np.array([0.0, 0.05])
    rest = np.array(sole_hull("right")) + np.array([FOOT_REST[0], FOOT_REST[1] + 0.05])
    old = Workspace()
    for index, direction in enumerate(workspace.directions):
        ax = axes[index // columns, index % columns]
        for i, x in enumerate(workspace.xs):
            for j, y in enumerate(workspace.ys):
                code = workspace.codes[index][i][j]
                # Drawn with x up and y to the left, as the robot sees the field.
                ax.add_patch(
                    Rectangle(
                        (-y - dy / 2, x - dx / 2),
                        dy,
                        dx,
                        facecolor=CODE_COLOURS[code],
                        edgecolor="white",
                        linewidth=0.5,
                    )
                )
        for outline, style in ((support, "-"), (rest, "--")):
            ax.add_patch(
                Polygon(outline[:, ::-1] * [-1.0, 1.0], closed=True, fill=False, linestyle=style)
            )
        ax.add_patch(
            Rectangle(
                (-old.y_max, old.x_min),
                old.y_max - old.y_min,
                old.x_max - old.x_min,
                fill=False,
                linestyle=":",
                edgecolor="blue",
            )
        )
        heading = float(direction)
        ax.annotate(  # the direction, from below the grid
            "",
            xy=(0.1 - 0.05 * np.sin(heading), -0.08 + 0.05 * np.cos(heading)),
            xytext=(0.1, -0.08),
            arrowprops={"arrowstyle": "->", "linewidth": 1.5},
        )
        ax.set_title(
            f"{np.degrees(direction):+.0f}°: {1e4 * workspace.served_area(index):.0f} cm²",
            fontsize=10,
        )
        ax.set_aspect("equal")
        ax.set_xlim(-max(workspace.ys[-1], 0.1) - dy, -workspace.ys[0] + dy)
        ax.set_ylim(-0.1, workspace.xs[-1] + dx)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("−ball y, base_footprint (m): the robot's left to the left")
    for ax in axes[:, 0]:
        ax.set_ylabel("ball x (m)")
    figure.legend(
        handles=[
            Patch(facecolor=colour, edgecolor="grey", label=CODE_NAMES[code])
            for code, colour in CODE_COLOURS.items()
        ],
        loc="outside lower center",
        ncol=5,
        fontsize=8,
    )
    figure.suptitle(
        "Measured workspace of a right kick (dmp-kick workspace), per ball direction; "
        "solid: support sole, dashed: kicking sole at rest, dotted blue: the old box",
        fontsize=10,
    )
    return _save(figure, path, dpi)
