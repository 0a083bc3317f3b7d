"""Support polygons and the per-axis ZMP bounds of eq. 6 (paper section 2.2).

Polygons are (N,2) float arrays of vertices in counter-clockwise (CCW) order, in the
support-sole frame S (docs/CONVENTIONS.md). Soles are taken axis-aligned with S: the paper
plans positions only ("the orientation information is not included").

Eq. 6 bounds each ZMP axis separately (x⁻ ≤ x_ZMP ≤ x⁺, y⁻ ≤ y_ZMP ≤ y⁺), i.e. it keeps the ZMP
in an axis-aligned box. The box used here is the LARGEST-AREA axis-aligned rectangle inscribed
in the support polygon shrunk by the safety margin (:func:`support_box`). Because the box lies
inside the shrunken polygon, any ZMP meeting the per-axis bounds is inside the real support
polygon with at least the margin to every edge.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.compiled import kernel

Array = NDArray[np.float64]

#: Relative tolerance (to the polygon size) for collinearity and convexity decisions.
_GEOMETRY_TOLERANCE = 1e-12
#: The smallest positive normal float: the size of a polygon of one point.
_TINY = float(np.finfo(float).tiny)


def _cross(o: Array, a: Array, b: Array) -> Array:
    """z of (a − o) × (b − o); positive when o → a → b turns left (CCW)."""
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (
        b[..., 0] - o[..., 0]
    )


def _size(points: Array) -> float:
    return float(max(np.ptp(points, axis=0).max(), _TINY))


def convex_hull(points: ArrayLike) -> Array:
    """Convex hull (K,2), CCW, starting at the lowest-x (then lowest-y) point.

    Andrew's monotone chain; collinear points are dropped. A chain of our own rather than
    scipy's Qhull because it is deterministic in its start vertex and has no failure mode for
    the few-dozen-point polygons used here.
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < 3 or not np.all(np.isfinite(p)):
        raise ValueError(f"need at least three finite 2-D points, got shape {p.shape}")
    hull = _hull(np.ascontiguousarray(p))
    if len(hull) < 3:
        raise ValueError("points are collinear: the hull has no area")
    return hull


@kernel
def _hull(points: Array) -> Array:
    """``convex_hull`` of finite points (N,2) without its checks: fewer than three rows when
    the points are collinear."""
    # Sorted by x, then y (two stable sorts), and exact duplicates dropped, as np.unique does.
    by_y = np.argsort(points[:, 1], kind="mergesort")
    order = by_y[np.argsort(points[by_y, 0], kind="mergesort")]
    p = np.empty((len(points), 2))
    count = 0
    for i in order:
        if count == 0 or points[i, 0] != p[count - 1, 0] or points[i, 1] != p[count - 1, 1]:
            p[count] = points[i]
            count += 1
    spread = max(p[count - 1, 0] - p[0, 0], np.max(p[:count, 1]) - np.min(p[:count, 1]))
    tolerance = _GEOMETRY_TOLERANCE * max(spread, _TINY) ** 2
    chain = np.empty((2 * count, 2))
    length = 0
    # The lower chain left to right, then the upper one right to left; each drops its last
    # point (the other chain's first).
    for direction in range(2):
        start = length
        for k in range(count):
            q = p[k] if direction == 0 else p[count - 1 - k]
            while length - start >= 2 and (
                (chain[length - 1, 0] - chain[length - 2, 0]) * (q[1] - chain[length - 2, 1])
                - (chain[length - 1, 1] - chain[length - 2, 1]) * (q[0] - chain[length - 2, 0])
                <= tolerance
            ):
                length -= 1
            chain[length] = q
            length += 1
        length -= 1
    return chain[:length].copy()


def ccw_polygon(vertices: ArrayLike) -> Array:
    """Validated copy of a convex polygon (N,2) in CCW order; a CW input is reversed."""
    v = np.array(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3 or not np.all(np.isfinite(v)):
        raise ValueError(f"a polygon needs at least three finite 2-D vertices, got {v.shape}")
    turns = _cross(v, np.roll(v, -1, axis=0), np.roll(v, -2, axis=0))
    tolerance = _GEOMETRY_TOLERANCE * _size(v) ** 2
    if np.all(turns <= tolerance):
        v, turns = v[::-1].copy(), -turns[::-1]
    if np.any(turns < -tolerance) or not np.any(turns > tolerance):
        raise ValueError("polygon is not convex (or has no area)")
    return v


def edge_halfplanes(polygon: ArrayLike) -> tuple[Array, Array]:
    """Unit outward edge normals n (N,2) and offsets d (N,): inside is n·p ≤ d for all edges."""
    return _halfplanes(ccw_polygon(polygon))


@kernel
def _halfplanes(v: Array) -> tuple[Array, Array]:
    """``edge_halfplanes`` of a CCW polygon, unchecked."""
    count = len(v)
    normals = np.empty((count, 2))
    offsets = np.empty(count)
    for i in range(count):
        following = v[(i + 1) % count]
        # For a CCW polygon the interior is on the left of each edge, so (ey, −ex) points out.
        nx, ny = following[1] - v[i, 1], -(following[0] - v[i, 0])
        length = math.sqrt(nx * nx + ny * ny)
        normals[i, 0], normals[i, 1] = nx / length, ny / length
        offsets[i] = normals[i, 0] * v[i, 0] + normals[i, 1] * v[i, 1]
    return normals, offsets


def edge_distances(points: ArrayLike, polygon: ArrayLike) -> Array:
    """Signed distances (M,N) of points (M,2) to the lines of the N edges, positive inside."""
    normals, offsets = edge_halfplanes(polygon)
    return offsets - np.atleast_2d(np.asarray(points, dtype=float)) @ normals.T


def signed_distance(points: ArrayLike, polygon: ArrayLike) -> Array:
    """Signed Euclidean distance (M,) of points (M,2) to the polygon boundary, positive inside.

    Inside, it is the distance to the nearest edge line (the ZMP stability margin). Outside, it
    is minus the distance to the nearest boundary point, which near a vertex is the distance to
    the vertex, not to an edge line.
    """
    p = np.atleast_2d(np.asarray(points, dtype=float))
    v = ccw_polygon(polygon)
    line = edge_distances(p, v)
    inside = np.all(line >= 0.0, axis=1)
    a = v[None, :, :]
    ab = np.roll(v, -1, axis=0)[None, :, :] - a
    ap = p[:, None, :] - a
    along = np.clip(np.sum(ap * ab, axis=2) / np.sum(ab * ab, axis=2), 0.0, 1.0)
    outside = np.min(np.linalg.norm(ap - along[..., None] * ab, axis=2), axis=1)
    return np.where(inside, np.min(line, axis=1), -outside)


@kernel
def point_depth(px: float, py: float, v: Array) -> float:
    """:func:`signed_distance` of one point (px, py) to the CCW polygon ``v`` (compiled, for
    loops over many points: a plan's sole outlines)."""
    count = len(v)
    inside = np.inf
    outside2 = np.inf
    for e in range(count):
        ax, ay = v[e, 0], v[e, 1]
        dx, dy = v[(e + 1) % count, 0] - ax, v[(e + 1) % count, 1] - ay
        length2 = dx * dx + dy * dy
        # CCW: the inside is left of every edge.
        inside = min(inside, (dx * (py - ay) - dy * (px - ax)) / math.sqrt(length2))
        along = min(max(((px - ax) * dx + (py - ay) * dy) / length2, 0.0), 1.0)
        ex, ey = px - ax - along * dx, py - ay - along * dy
        outside2 = min(outside2, ex * ex + ey * ey)
    return inside if inside >= 0.0 else -math.sqrt(outside2)


def translate(polygon: ArrayLike, offset_xy: ArrayLike) -> Array:
    """Polygon moved by ``offset_xy`` (2,)."""
    return np.asarray(polygon, dtype=float) + np.asarray(offset_xy, dtype=float)[:2]


def double_support_polygon(
    support_polygon: ArrayLike, kick_polygon: ArrayLike, kick_position_xy: ArrayLike
) -> Array:
    """Convex hull of the support sole and the kicking sole placed at ``kick_position_xy``."""
    placed = translate(kick_polygon, kick_position_xy)
    return convex_hull(np.vstack([np.asarray(support_polygon, dtype=float), placed]))


def shrink(polygon: ArrayLike, margin: float) -> Array:
    """Convex polygon with every edge moved inward by ``margin`` (m) (Minkowski erosion).

    Short edges may vanish, so the result is the intersection of the shifted half-planes,
    found as the hull of all pairwise line intersections that satisfy every half-plane (cheap
    for sole polygons of tens of edges). Raises ValueError when nothing of area is left.
    """
    if margin < 0.0:
        raise ValueError(f"margin must be non-negative, got {margin}")
    v = ccw_polygon(polygon)
    if margin == 0.0:
        return v
    return _shrunk(v, margin)


def _shrunk(v: Array, margin: float) -> Array:
    """``shrink`` of a CCW polygon by a positive margin, unchecked."""
    shrunk = _shrink_hull(v, float(margin))
    if len(shrunk) < 3:
        raise ValueError(f"margin {margin} m leaves no area inside the polygon")
    return shrunk


@kernel
def _shrink_hull(v: Array, margin: float) -> Array:
    """The hull of the shifted half-planes' corners (fewer than three rows: no area left)."""
    normals, offsets = _halfplanes(v)
    offsets = offsets - margin
    count = len(offsets)
    spread = max(np.max(v[:, 0]) - np.min(v[:, 0]), np.max(v[:, 1]) - np.min(v[:, 1]))
    allowance = -1e-9 * max(spread, _TINY)
    corners = np.empty((count * (count - 1) // 2, 2))
    found = 0
    for i in range(count):
        for j in range(i + 1, count):
            det = normals[i, 0] * normals[j, 1] - normals[i, 1] * normals[j, 0]
            if not abs(det) > 1e-12:  # parallel lines do not intersect
                continue
            x = (offsets[i] * normals[j, 1] - offsets[j] * normals[i, 1]) / det
            y = (normals[i, 0] * offsets[j] - normals[j, 0] * offsets[i]) / det
            inside = True
            for k in range(count):
                if offsets[k] - (x * normals[k, 0] + y * normals[k, 1]) < allowance:
                    inside = False
                    break
            if inside:
                corners[found, 0], corners[found, 1] = x, y
                found += 1
    if found < 3:
        return corners[:0]
    return _hull(corners[:found])


def inscribed_box(polygon: ArrayLike) -> tuple[Array, Array]:
    """Largest-area axis-aligned rectangle inside a convex polygon: (lower (2,), upper (2,)).

    With the box v = (x0, y0, w, h), an edge n·p ≤ d is binding at the corner that maximises
    n·p, so each edge gives ONE linear constraint nx·x0 + ny·y0 + max(nx,0)·w + max(ny,0)·h ≤ d.
    Maximising log w + log h under these is a small convex problem, solved by a feasible
    primal-dual interior-point method (Mehrotra predictor-corrector, 12-15 iterations on sole
    polygons; a plain log-barrier path needed ~70 Newton steps). Every iterate is strictly
    inside, so the box is inside the polygon by construction, not only to a solver tolerance.
    The duality gap at exit bounds the area loss to a relative 1e-10.
    """
    lower, upper = _box(ccw_polygon(polygon))
    return lower, upper


def _box(v: Array) -> tuple[Array, Array]:
    """``inscribed_box`` of a CCW polygon, unchecked."""
    box, inside = _box_interior_point(v)
    if not inside:
        raise RuntimeError("inscribed_box left the polygon; the polygon is degenerate")
    return box[:2].copy(), box[:2] + box[2:]


@kernel
def _box_interior_point(vertices: Array) -> tuple[Array, bool]:
    """The interior point of ``inscribed_box``: the box (x0, y0, w, h) and whether it ends
    strictly inside. Written in scalar loops: the 4 × 4 systems and the few-dozen-row
    products are too small for BLAS and LAPACK calls to pay."""
    normals, offsets = _halfplanes(vertices)
    m = len(offsets)
    g = np.empty((m, 4))
    for i in range(m):
        g[i, 0], g[i, 1] = normals[i, 0], normals[i, 1]
        g[i, 2], g[i, 3] = max(normals[i, 0], 0.0), max(normals[i, 1], 0.0)
    cx, cy = 0.0, 0.0
    for vertex in vertices:
        cx += vertex[0]
        cy += vertex[1]
    cx /= len(vertices)
    cy /= len(vertices)
    # > 0: a convex polygon holds its centroid.
    depth = np.inf
    for i in range(m):
        depth = min(depth, offsets[i] - (normals[i, 0] * cx + normals[i, 1] * cy))
    # A square of side depth/2 around the centroid reaches at most depth/√2 < depth along any
    # unit normal, so this start is strictly feasible.
    v = np.array([cx - depth / 4, cy - depth / 4, depth / 2, depth / 2])
    slack = np.empty(m)
    dual = np.empty(m)
    for i in range(m):
        slack[i] = offsets[i] - _row_times(g, i, v)
        dual[i] = 1.0 / (m * slack[i])
    target = np.zeros(m)
    kkt = np.empty((4, 4))
    residual = np.empty(4)
    dv, ds, dd = np.empty(4), np.empty(m), np.empty(m)
    for _ in range(100):
        gap = 0.0
        for i in range(m):
            gap += slack[i] * dual[i]
        if gap < 1e-10:
            break
        # Objective −log w − log h: gradient and (diagonal) Hessian in (w, h).
        for a in range(4):
            residual[a] = 0.0
            for b in range(4):
                kkt[a, b] = 0.0
        for i in range(m):
            weight = dual[i] / slack[i]
            for a in range(4):
                residual[a] += g[i, a] * dual[i]
                for b in range(4):
                    kkt[a, b] += g[i, a] * weight * g[i, b]
        for a in (2, 3):
            residual[a] -= 1.0 / v[a]
            kkt[a, a] += (1.0 / v[a]) ** 2
        target[:] = 0.0
        _box_newton(g, kkt, residual, slack, dual, target, dv, ds, dd)
        alpha = _box_step_length(v, slack, dual, dv, ds, dd)
        affine_gap = 0.0
        for i in range(m):
            affine_gap += (slack[i] + alpha * ds[i]) * (dual[i] + alpha * dd[i])
        # Mehrotra: centre by (affine gap / gap)³ and correct the second-order term.
        centring = (affine_gap / gap) ** 3 * gap / m
        for i in range(m):
            target[i] = centring - ds[i] * dd[i]
        _box_newton(g, kkt, residual, slack, dual, target, dv, ds, dd)
        alpha = 0.99 * _box_step_length(v, slack, dual, dv, ds, dd)
        for a in range(4):
            v[a] += alpha * dv[a]
        for i in range(m):
            dual[i] += alpha * dd[i]
            slack[i] = offsets[i] - _row_times(g, i, v)
    return v, bool(np.all(slack > 0.0))


@kernel
def _row_times(g: Array, row: int, v: Array) -> float:
    return g[row, 0] * v[0] + g[row, 1] * v[1] + g[row, 2] * v[2] + g[row, 3] * v[3]


@kernel
def _box_newton(
    g: Array,
    kkt: Array,
    residual: Array,
    slack: Array,
    dual: Array,
    target: Array,
    dv: Array,
    ds: Array,
    dd: Array,
) -> None:
    """Newton step (dv, dslack, ddual) towards slack∘dual = target, slack = d − g·v kept."""
    rhs = -residual
    for i in range(len(slack)):
        pull = dual[i] - target[i] / slack[i]
        for a in range(4):
            rhs[a] += g[i, a] * pull
    dv[:] = _solve_small(kkt, rhs)
    for i in range(len(slack)):
        ds[i] = -_row_times(g, i, dv)
        dd[i] = (target[i] - slack[i] * dual[i] - dual[i] * ds[i]) / slack[i]


@kernel
def _solve_small(matrix: Array, rhs: Array) -> Array:
    """x of matrix · x = rhs: Gaussian elimination with partial pivoting (LAPACK's gesv)."""
    n = len(rhs)
    a = matrix.copy()
    x = rhs.copy()
    for column in range(n):
        pivot = column
        for row in range(column + 1, n):
            if abs(a[row, column]) > abs(a[pivot, column]):
                pivot = row
        if pivot != column:
            for k in range(n):
                a[column, k], a[pivot, k] = a[pivot, k], a[column, k]
            x[column], x[pivot] = x[pivot], x[column]
        for row in range(column + 1, n):
            factor = a[row, column] / a[column, column]
            for k in range(column, n):
                a[row, k] -= factor * a[column, k]
            x[row] -= factor * x[column]
    for row in range(n - 1, -1, -1):
        for k in range(row + 1, n):
            x[row] -= a[row, k] * x[k]
        x[row] /= a[row, row]
    return x


@kernel
def _box_step_length(v: Array, slack: Array, dual: Array, dv: Array, ds: Array, dd: Array) -> float:
    """Largest step in (0, 1] that keeps slack, dual, w and h non-negative."""
    return _shortest_step(_shortest_step(_shortest_step(1.0, slack, ds), dual, dd), v[2:], dv[2:])


@kernel
def _shortest_step(step: float, x: Array, dx: Array) -> float:
    """``step``, or the shortest step that takes an entry of x along dx to zero if shorter."""
    for i in range(len(x)):
        if dx[i] < 0.0:
            step = min(step, -x[i] / dx[i])
    return step


def support_box(polygon: ArrayLike, margin: float) -> tuple[Array, Array]:
    """Eq. 6 bounds (lower (2,), upper (2,)): :func:`inscribed_box` of the polygon shrunk by
    ``margin``, so every point of the box has at least ``margin`` to every polygon edge."""
    return inscribed_box(shrink(polygon, margin))


Polygon = tuple[tuple[float, float], ...]
Box = tuple[tuple[float, float], tuple[float, float]]

#: Grid (m) to which a double-support placement is rounded, conservatively, so that plans
#: share cached boxes.
_PLACEMENT_GRID = 1e-3


def _polygon_key(polygon: ArrayLike) -> Polygon:
    vertices = np.ascontiguousarray(polygon, dtype=float)
    return _validated_polygon(vertices.tobytes(), vertices.shape)


@lru_cache(maxsize=32)
def _validated_polygon(data: bytes, shape: tuple[int, ...]) -> Polygon:
    """The CCW polygon of these vertices, validated once: every plan passes the same two soles
    (validating them took 0.2 of the 0.46 ms of a plan's bounds)."""
    vertices = np.frombuffer(data, dtype=float).reshape(shape)
    return tuple((float(x), float(y)) for x, y in ccw_polygon(vertices))


@lru_cache(maxsize=16)
def _single_box(support: Polygon, margin: float) -> Box:
    lower, upper = support_box(support, margin)
    return (float(lower[0]), float(lower[1])), (float(upper[0]), float(upper[1]))


@lru_cache(maxsize=256)
def _double_box(
    support: Polygon, kick: Polygon, centre: tuple[float, float], creep: float, margin: float
) -> Box | None:
    """Double-support box with the kicking sole eroded by ``creep`` and placed at ``centre``;
    None if the erosion leaves no sole."""
    # support_box's steps on polygons that are CCW already: no checks, compiled throughout.
    sole = np.array(kick)
    if creep > 0.0:
        try:
            sole = _shrunk(sole, creep)
        except ValueError:
            return None
    hull = _hull(np.vstack([np.array(support), sole + np.array(centre)]))
    lower, upper = _box(_shrunk(hull, margin) if margin > 0.0 else hull)
    return (float(lower[0]), float(lower[1])), (float(upper[0]), float(upper[1]))


def _smoothstep(u: Array) -> Array:
    """Quintic 0 → 1 ramp with zero slope and curvature at both ends."""
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


def _contact_segments(contact: Array) -> list[tuple[int, int]]:
    """[start, stop) index ranges of consecutive True samples."""
    edges = np.diff(np.concatenate([[0], contact.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1), strict=True))


def zmp_bounds(
    kick_foot_heights_or_contact: ArrayLike,
    support_polygon: ArrayLike,
    kick_polygon: ArrayLike,
    kick_positions_xy: ArrayLike,
    margin: float,
    lift_height: float = 0.005,
    transition_samples: int = 0,
    ankle_reach: tuple[float, float] | None = None,
    landing_margin: float = 0.0,
) -> tuple[Array, Array]:
    """Time-varying eq. 6 bounds: (lower (T,2), upper (T,2)).

    ``kick_foot_heights_or_contact`` (T,) is either the kicking sole height above the floor in
    m (the foot is lifted when higher than ``lift_height``) or boolean contact flags (True =
    the kicking foot is on the floor). ``support_polygon`` is the support sole in S,
    ``kick_polygon`` the kicking sole about its own origin, ``kick_positions_xy`` (T,2) that
    origin's position in S.

    * Foot lifted: the single-support box of the support sole, always, exactly; with
      ``ankle_reach`` (x, y) also no farther from the support sole's origin (the ankle's foot
      point) than the ankle's torque can hold the centre of pressure: a CoP a from the ankle
      needs an ankle torque of a times the robot's weight.
    * Foot down: the box of the double-support polygon (hull of both soles). The foot does not
      slide while down, but a planned trajectory may creep a little below ``lift_height``; so a
      contact run uses the kicking sole eroded by a creep radius r and placed at a centre c with
      |p − c| ≤ r for every position p of the run: the eroded sole then lies inside the sole at
      every p. c is the run's bounding-box centre rounded to 1 mm and r is rounded up to 1 mm
      (float noise below 1 µm is ignored). If the erosion eats the whole sole, the run keeps
      the single-support box, which lies inside every double-support hull.
    * ``transition_samples`` > 0 blends the two boxes smoothly over that many samples, only
      inside double support (before each lift-off, after each touch-down). A blend of two boxes
      that both lie in the convex double-support polygon lies in it too, so the blend is safe.
    * ``landing_margin``: from the first touch-down on, both boxes are those of ``margin +
      landing_margin``: every point of them that far from the polygon's edges.
    """
    raw = np.asarray(kick_foot_heights_or_contact)
    contact = raw.astype(bool) if raw.dtype == bool else raw.astype(float) <= lift_height
    positions = np.asarray(kick_positions_xy, dtype=float)
    n = len(contact)
    if contact.ndim != 1 or positions.shape != (n, 2):
        raise ValueError(
            f"expected (T,) contact and (T,2) positions, got {raw.shape}, {positions.shape}"
        )
    if transition_samples < 0:
        raise ValueError(f"transition_samples must be non-negative, got {transition_samples}")
    if not landing_margin >= 0.0:
        raise ValueError(f"landing_margin must be non-negative, got {landing_margin}")

    support = _polygon_key(support_polygon)
    kick = _polygon_key(kick_polygon)

    def single_box(box_margin: float) -> tuple[Array, Array]:
        box_lower, box_upper = (np.array(bound) for bound in _single_box(support, box_margin))
        if ankle_reach is not None:
            reach = np.asarray(ankle_reach, dtype=float)
            box_lower = np.maximum(box_lower, -reach)
            box_upper = np.minimum(box_upper, reach)
            if np.any(box_lower >= box_upper):
                raise ValueError(f"ankle_reach {ankle_reach} leaves no room in the support box")
        return box_lower, box_upper

    single_lower, single_upper = single_box(margin)
    lower = np.tile(single_lower, (n, 1))
    upper = np.tile(single_upper, (n, 1))
    segments = _contact_segments(contact)
    touch_downs = [start for start, _ in segments if start > 0]
    if landing_margin > 0.0 and touch_downs:
        lower[touch_downs[0] :], upper[touch_downs[0] :] = single_box(margin + landing_margin)
    for start, stop in segments:
        run = positions[start:stop]
        centre = np.round(0.5 * (run.min(axis=0) + run.max(axis=0)) / _PLACEMENT_GRID)
        centre *= _PLACEMENT_GRID
        creep = float(np.max(np.linalg.norm(run - centre, axis=1)))
        creep = _PLACEMENT_GRID * max(0.0, np.ceil(creep / _PLACEMENT_GRID - 1e-3))
        run_margin = margin + (landing_margin if start > 0 else 0.0)
        double = _double_box(support, kick, (float(centre[0]), float(centre[1])), creep, run_margin)
        if double is None:
            continue
        k = np.arange(start, stop)
        weight = np.zeros(stop - start)  # 1 = single-support box
        if transition_samples > 0:
            ramp = transition_samples + 1
            if stop < n:  # a lift-off follows this run
                weight = np.maximum(weight, _smoothstep(1.0 - (stop - k) / ramp))
            if start > 0:  # this run starts with a touch-down
                weight = np.maximum(weight, _smoothstep(1.0 - (k - start + 1) / ramp))
        w = weight[:, None]
        lower[start:stop] = (1.0 - w) * np.array(double[0]) + w * lower[start:stop]
        upper[start:stop] = (1.0 - w) * np.array(double[1]) + w * upper[start:stop]
    return lower, upper
