"""Where the ball is, which foot kicks, and where the foot meets the ball.

Plans are made for a right-foot kick in the support-sole frame S (docs/CONVENTIONS.md). A left
kick is its mirror image: the ball is mirrored (y → −y) before planning and every planned
trajectory is mirrored back, so one learned primitive serves both feet.

Where the foot meets the ball (``strike_geometry``). The front of the foot shell is the sole
outline, a convex polygon, extruded upwards. A sphere pushed by a flat face leaves along the
face's normal wherever on the face it is touched, but pushed by a corner it leaves along the line
from the corner through its centre, which turns with every millimetre of misplacement. So the
ball is met with the middle of one of the front edges of the outline, turned (the sole's yaw)
until that edge faces the requested direction; of the edges at least ``MIN_STRIKE_EDGE`` long,
the one needing the least yaw is used. The foot then moves along that direction at contact, so
that no sliding friction between shell and ball pulls the ball aside. The point of the edge that
touches the ball is at ``strike_height`` above the sole, the ball's centre height. Where the sole
so placed would graze the support foot (a ball in front of its inner edge), the planner meets the
ball off the middle instead, towards the sole's inner side (``inward``): on the same edge, so
along the same normal, as far as leaves the corner the room the shortest strike edge's middle
has.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from dmp_kick.core.compiled import kernel
from dmp_kick.core.support import ccw_polygon, point_depth
from dmp_kick.model.nao_table import BALL_RADIUS, HIP_OFFSET_Y, sole_hull

#: Shortest front edge of the sole outline the ball is struck with (m): the ball may land off
#: the edge's middle by half its length before a corner strikes it.
MIN_STRIKE_EDGE = 0.012

Array = NDArray[np.float64]

KICK_FOOT_CHOICES = ("auto", "left", "right")


class BallRefused(ValueError):
    """A ball pose no kick is planned for; the message says why."""


@dataclass(frozen=True)
class Workspace:
    """Reachable ball centres for a right kick, in ``base_footprint`` (m); mirrored for the left.

    The box of the power kick: nearer than 0.155 m the ball touches the resting toe (the toe
    is 99 mm ahead of the ankle), beyond 0.185 m the swing's knee cannot give a 2 m kick within
    its 6.96 rad/s, outward of 0.06 m the kicking ankle's roll leaves its range; outside it a
    ball is refused rather than kicked badly.
    """

    x_min: float = 0.155
    x_max: float = 0.185
    y_min: float = -0.06
    y_max: float = -0.025

    def __post_init__(self) -> None:
        if not (self.x_min < self.x_max and self.y_min < self.y_max):
            raise ValueError(f"workspace bounds must be ordered (min < max): {self}")

    def check(self, ball_xy_right: Array) -> None:
        """Raise :class:`BallRefused` unless the (right-kick) ball centre is inside the box."""
        x, y = float(ball_xy_right[0]), float(ball_xy_right[1])
        if not (self.x_min <= x <= self.x_max and self.y_min <= y <= self.y_max):
            raise BallRefused(
                f"ball at x={x:.3f} y={y:.3f} m (kicking-foot side) is outside the reachable "
                f"workspace x {self.x_min:.3f}..{self.x_max:.3f}, "
                f"y {self.y_min:.3f}..{self.y_max:.3f}"
            )


@dataclass(frozen=True)
class KickTarget:
    """A ball to kick: which foot, and the ball centre in the right-kick support frame S."""

    kick_side: str
    ball_in_support: Array  # (3,) ball centre in (right-kick) S


def choose_kick_side(ball_y: float, kick_foot: str) -> str:
    """``auto`` kicks with the foot on the ball's side (y < 0 → right)."""
    if kick_foot not in KICK_FOOT_CHOICES:
        raise ValueError(f"kick_foot must be one of {KICK_FOOT_CHOICES}, got {kick_foot!r}")
    if kick_foot != "auto":
        return kick_foot
    return "right" if ball_y <= 0.0 else "left"


def foot_overlap(ball_xy_right: Array, kick_side: str, margin: float = 0.0) -> str | None:
    """How a ball (right-kick frame, m) overlaps a resting foot of a ``kick_side`` kick, or None
    if it clears both: a ball whose centre is nearer a sole outline than its radius lies on or
    in the foot, and the foot would push it away before the kick (MuJoCo does, out of the
    penetration). ``margin`` (m) > 0 asks for that much more clearance."""
    support = "left" if kick_side == "right" else "right"
    # In the right-kick frame the support sole is the left one, the kicking sole the right.
    support_outline, kicking_outline = _sole_outlines()
    x, y = float(ball_xy_right[0]), float(ball_xy_right[1])
    for foot, outline, sole_y in (
        (support, support_outline, HIP_OFFSET_Y),
        (kick_side, kicking_outline, -HIP_OFFSET_Y),
    ):
        # The compiled single-point depth on the cached outlines: the general signed_distance,
        # which validated both outlines on every call, took 0.44 ms a call (now 2 µs).
        clearance = -point_depth(x, y - sole_y, outline)
        if clearance < BALL_RADIUS + margin:
            role = "support" if foot == support else "kicking"
            where = (
                "inside the sole"
                if clearance <= 0.0
                else f"{1000 * clearance:.1f} mm from the sole outline, less than the ball radius"
                + (f" and {1000 * margin:.0f} mm" if margin > 0.0 else "")
            )
            return f"overlaps the {role} foot ({foot} sole): its centre is {where}"
    return None


def kick_target(
    ball_in_footprint: Array, kick_foot: str, workspace: Workspace | None
) -> KickTarget:
    """Validate a ball centre given in ``base_footprint`` and express it for planning;
    ``workspace`` None: no box (a workspace map bounds the balls instead)."""
    ball = np.asarray(ball_in_footprint, dtype=float).reshape(3)
    if not np.all(np.isfinite(ball)):
        raise BallRefused(f"ball position is not finite: {ball.tolist()}")
    side = choose_kick_side(float(ball[1]), kick_foot)
    mirrored = ball * np.array([1.0, -1.0, 1.0]) if side == "left" else ball.copy()
    if workspace is not None:
        workspace.check(mirrored[:2])
    # The workspace parameters may be widened up to the feet: a ball either foot stands on (or
    # touches) is refused by this rule, whatever the box or the map says.
    overlap = foot_overlap(mirrored[:2], side)
    if overlap is not None:
        raise BallRefused(f"ball at x={ball[0]:.3f} y={ball[1]:.3f} m {overlap}")
    # Support sole (left for a right kick) sits at +HIP_OFFSET_Y in base_footprint; the ball
    # rests on the floor whatever z the message carried.
    in_support = mirrored - np.array([0.0, HIP_OFFSET_Y, 0.0])
    in_support[2] = BALL_RADIUS
    return KickTarget(kick_side=side, ball_in_support=in_support)


def mirror_if_left(points: Array, kick_side: str) -> Array:
    """Trajectories planned for a right kick, as the ``kick_side`` foot must execute them."""
    if kick_side == "right":
        return points
    return points * np.array([1.0, -1.0, 1.0][: points.shape[-1]])


def support_to_footprint(points: Array, kick_side: str) -> Array:
    """Points (…,3) in the executing support frame S to ``base_footprint``."""
    support_y = HIP_OFFSET_Y if kick_side == "right" else -HIP_OFFSET_Y
    return points + np.array([0.0, support_y, 0.0])


@dataclass(frozen=True)
class StrikeGeometry:
    """How the right kicking sole meets the ball for a ball direction (S, rad from +x).

    ``strike_point`` is the sole-frame point (m) that touches the ball: the middle of ``edge``
    of the outline at the strike height; ``foot_yaw`` turns the sole so that the edge's outward
    normal points along ``direction``.
    """

    direction: float
    foot_yaw: float
    edge: int
    strike_point: Array
    #: The direction (S, rad) the foot moves in at contact.
    swing_direction: float = 0.0
    #: Struck off the edge's middle towards the sole's inner side (:func:`strike_geometry`).
    inward: bool = False

    @property
    def unit(self) -> Array:
        """The horizontal unit vector of ``direction``."""
        return np.array([np.cos(self.direction), np.sin(self.direction), 0.0])

    @property
    def swing_unit(self) -> Array:
        """The horizontal unit vector of ``swing_direction``."""
        return np.array([np.cos(self.swing_direction), np.sin(self.swing_direction), 0.0])


class _Edge(NamedTuple):
    index: int
    normal: float  # outward normal angle (rad)
    middle: Array  # (2,) m
    along: Array  # (2,) unit vector, counter-clockwise: from the outer side to the inner one
    half_length: float  # m


def _front_edges() -> list[_Edge]:
    """The right sole's outline edges long enough to strike with and facing forward."""
    hull = np.array(sole_hull("right"))
    edges = []
    for index, (a, b) in enumerate(zip(hull, np.roll(hull, -1, axis=0), strict=True)):
        along = b - a
        length = float(np.linalg.norm(along))
        # Counter-clockwise outline: the outward normal is the edge turned clockwise.
        normal = np.arctan2(-along[0], along[1])
        if length >= MIN_STRIKE_EDGE and abs(normal) < np.pi / 2:
            edges.append(_Edge(index, float(normal), 0.5 * (a + b), along / length, 0.5 * length))
    return edges


_FRONT_EDGES = _front_edges()


def strike_geometry(
    direction: float, strike_height: float, swing_share: float = 1.0, inward: bool = False
) -> StrikeGeometry:
    """The edge, sole yaw and strike point for a ball sent along ``direction`` (module doc),
    the foot swinging along ``swing_share`` of that direction. ``inward``: the strike point is
    not the edge's middle but :func:`inward_strike_offset` from it along the outline towards
    the sole's inner side: the same edge, so the same direction, with the kicking sole that
    much farther out (on the front edges) for the same ball."""
    edge = min(_FRONT_EDGES, key=lambda edge: abs(direction - edge.normal))
    point = edge.middle + (inward_strike_offset(edge.half_length) if inward else 0.0) * edge.along
    return StrikeGeometry(
        direction=float(direction),
        foot_yaw=float(direction - edge.normal),
        edge=edge.index,
        strike_point=np.array([point[0], point[1], strike_height]),
        swing_direction=float(swing_share * direction),
        inward=inward,
    )


def inward_strike_offset(half_length: float) -> float:
    """How far (m) from an edge's middle an inward strike meets the ball: as far as leaves the
    corner the room the middle of the shortest strike edge has (``MIN_STRIKE_EDGE`` / 2) for a
    ball off its place; 3.4 mm on the straight front edge (19 mm long)."""
    return max(half_length - 0.5 * MIN_STRIKE_EDGE, 0.0)


def sole_clearance(foot: Array, foot_yaw: Array) -> Array:
    """Horizontal gap (T,, m; negative: overlapping) between the kicking sole's outline and the
    support sole's, of a right kick in S: the kicking sole at ``foot`` (T,3) turned by
    ``foot_yaw`` (T,), the support sole at the origin. The outlines are convex, so the gap is
    the smallest distance of a vertex of either to the other outline."""
    support, kicking = _sole_outlines()
    return _sole_gaps(
        np.ascontiguousarray(foot[:, :2], dtype=float),
        np.ascontiguousarray(foot_yaw, dtype=float),
        support,
        kicking,
    )


def least_sole_clearance(foot: Array, foot_yaw: Array) -> tuple[int, float]:
    """The sample (the first of equal ones) and the value of the smallest ``sole_clearance``
    of ``foot`` (T,3) and ``foot_yaw`` (T,), T > 0: its ``np.argmin`` and minimum, bit for bit.

    Most samples of a kick are far from the nearest one, and the outlines' bounding boxes prove
    it: only the samples and corners a box does not rule out are measured (``_least_gap``), 0.4
    ms of every plan for all of them. Non-finite input is measured in full, as numpy orders it.
    """
    position = np.ascontiguousarray(foot[:, :2], dtype=float)
    turn = np.ascontiguousarray(foot_yaw, dtype=float)
    if not (np.all(np.isfinite(position)) and np.all(np.isfinite(turn))):
        gaps = sole_clearance(foot, foot_yaw)
        nearest = int(np.argmin(gaps))
        return nearest, float(gaps[nearest])
    support, kicking = _sole_outlines()
    nearest, gap = _least_gap(position, turn, support, kicking)
    return int(nearest), float(gap)


#: How far (m) a box bound must clear the best gap before it rules a sample or corner out:
#: far above the rounding of either (1e-16 m), far below any gap that matters.
_BOUND_MARGIN = 1e-9


@kernel
def _box_distance(
    x: float, y: float, lower_x: float, lower_y: float, upper_x: float, upper_y: float
) -> float:
    """Distance from (x, y) to an axis-aligned box, 0 inside."""
    dx = max(lower_x - x, 0.0, x - upper_x)
    dy = max(lower_y - y, 0.0, y - upper_y)
    return math.sqrt(dx * dx + dy * dy)


@kernel
def _least_gap(foot: Array, yaw: Array, support: Array, kicking: Array) -> tuple[int, float]:
    """``least_sole_clearance`` of finite input. A sample's gap is at least the distance
    between the two outlines' bounding boxes in S when they are apart, and a corner's depth in
    the other outline at most minus its distance to that outline's box: samples are measured
    in the order of their bound until the next bound exceeds the least gap found, and within a
    sample a corner is measured only if its bound could deepen it, both by ``_BOUND_MARGIN``.
    What is measured is ``_sole_gaps``'s arithmetic, so the least gap is its value."""
    count, corners = len(foot), len(kicking) + len(support)
    support_low_x, support_low_y = support[:, 0].min(), support[:, 1].min()
    support_high_x, support_high_y = support[:, 0].max(), support[:, 1].max()
    kicking_low_x, kicking_low_y = kicking[:, 0].min(), kicking[:, 1].min()
    kicking_high_x, kicking_high_y = kicking[:, 0].max(), kicking[:, 1].max()
    bounds = np.empty(count)
    for t in range(count):
        c, s = math.cos(yaw[t]), math.sin(yaw[t])
        low_x = low_y = np.inf
        high_x = high_y = -np.inf
        for i in range(len(kicking)):
            x, y = kicking[i, 0], kicking[i, 1]
            px, py = c * x - s * y + foot[t, 0], s * x + c * y + foot[t, 1]
            low_x, high_x = min(low_x, px), max(high_x, px)
            low_y, high_y = min(low_y, py), max(high_y, py)
        dx = max(support_low_x - high_x, 0.0, low_x - support_high_x)
        dy = max(support_low_y - high_y, 0.0, low_y - support_high_y)
        bounds[t] = math.sqrt(dx * dx + dy * dy) if dx > 0.0 or dy > 0.0 else -np.inf
    order = np.argsort(bounds, kind="mergesort")
    best, nearest = np.inf, -1
    points = np.empty((corners, 2))
    caps = np.empty(corners)
    for t in order:
        if bounds[t] - _BOUND_MARGIN > best:
            break
        c, s = math.cos(yaw[t]), math.sin(yaw[t])
        # A corner's depth is at most minus its distance to the other outline's box (inside
        # it: no bound); the corner with the highest cap is measured first.
        first = 0
        for i in range(len(kicking)):
            x, y = kicking[i, 0], kicking[i, 1]
            points[i, 0], points[i, 1] = c * x - s * y + foot[t, 0], s * x + c * y + foot[t, 1]
            caps[i] = -_box_distance(
                points[i, 0],
                points[i, 1],
                support_low_x,
                support_low_y,
                support_high_x,
                support_high_y,
            )
        for i in range(len(support)):
            x, y = support[i, 0] - foot[t, 0], support[i, 1] - foot[t, 1]
            j = len(kicking) + i
            points[j, 0], points[j, 1] = c * x + s * y, -s * x + c * y
            caps[j] = -_box_distance(
                points[j, 0],
                points[j, 1],
                kicking_low_x,
                kicking_low_y,
                kicking_high_x,
                kicking_high_y,
            )
        for j in range(corners):
            if caps[j] == 0.0:
                caps[j] = np.inf
            if caps[j] > caps[first]:
                first = j
        deepest = -np.inf
        for step in range(corners):
            j = first if step == 0 else step - 1 if step <= first else step
            # Only depths above -best can make this sample's gap the least.
            if caps[j] + _BOUND_MARGIN < max(deepest, -best):
                continue
            outline = support if j < len(kicking) else kicking
            deepest = max(deepest, point_depth(points[j, 0], points[j, 1], outline))
        gap = -deepest
        if gap < best or (gap == best and t < nearest):
            best, nearest = gap, t
    return nearest, best


@cache
def _sole_outlines() -> tuple[Array, Array]:
    """The support (left) and kicking (right) sole outlines, CCW, of a right kick."""
    return ccw_polygon(sole_hull("left")), ccw_polygon(sole_hull("right"))


@kernel
def _sole_gaps(foot: Array, yaw: Array, support: Array, kicking: Array) -> Array:
    gaps = np.empty(len(foot))
    for t in range(len(foot)):
        c, s = math.cos(yaw[t]), math.sin(yaw[t])
        deepest = -np.inf
        for i in range(len(kicking)):
            # A kicking-sole corner in S, and a support-sole corner in the kicking sole's frame.
            x, y = kicking[i, 0], kicking[i, 1]
            deepest = max(
                deepest,
                point_depth(c * x - s * y + foot[t, 0], s * x + c * y + foot[t, 1], support),
            )
        for i in range(len(support)):
            x, y = support[i, 0] - foot[t, 0], support[i, 1] - foot[t, 1]
            deepest = max(deepest, point_depth(c * x + s * y, -s * x + c * y, kicking))
        gaps[t] = -deepest
    return gaps
