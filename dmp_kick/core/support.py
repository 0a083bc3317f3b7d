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

from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]

#: Relative tolerance (to the polygon size) for collinearity and convexity decisions.
_GEOMETRY_TOLERANCE = 1e-12


def _cross(o: Array, a: Array, b: Array) -> Array:
    """z of (a − o) × (b − o); positive when o → a → b turns left (CCW)."""
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (
        b[..., 0] - o[..., 0]
    )


def _size(points: Array) -> float:
    return float(max(np.ptp(points, axis=0).max(), np.finfo(float).tiny))


def convex_hull(points: ArrayLike) -> Array:
    """Convex hull (K,2), CCW, starting at the lowest-x (then lowest-y) point.

    Andrew's monotone chain; collinear points are dropped. A chain of our own rather than
    scipy's Qhull because it is deterministic in its start vertex and has no failure mode for
    the few-dozen-point polygons used here.
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < 3 or not np.all(np.isfinite(p)):
        raise ValueError(f"need at least three finite 2-D points, got shape {p.shape}")
    p = np.unique(p, axis=0)  # sorts by x, then y
    tolerance = _GEOMETRY_TOLERANCE * _size(p) ** 2

    def chain(sorted_points: Array) -> list[Array]:
        out: list[Array] = []
        for q in sorted_points:
            while len(out) >= 2 and _cross(out[-2], out[-1], q) <= tolerance:
                out.pop()
            out.append(q)
        return out

    lower = chain(p)
    upper = chain(p[::-1])
    hull = np.array(lower[:-1] + upper[:-1])
    if len(hull) < 3:
        raise ValueError("points are collinear: the hull has no area")
    return hull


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
    v = ccw_polygon(polygon)
    edge = np.roll(v, -1, axis=0) - v
    # For a CCW polygon the interior is on the left of each edge, so (ey, −ex) points out.
    normals = np.column_stack([edge[:, 1], -edge[:, 0]])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    return normals, np.einsum("ij,ij->i", normals, v)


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
    normals, offsets = edge_halfplanes(v)
    offsets = offsets - margin
    i, j = np.triu_indices(len(normals), k=1)
    det = normals[i, 0] * normals[j, 1] - normals[i, 1] * normals[j, 0]
    keep = np.abs(det) > 1e-12  # parallel lines do not intersect
    i, j, det = i[keep], j[keep], det[keep]
    x = (offsets[i] * normals[j, 1] - offsets[j] * normals[i, 1]) / det
    y = (normals[i, 0] * offsets[j] - normals[j, 0] * offsets[i]) / det
    corners = np.column_stack([x, y])
    slack = offsets[None, :] - corners @ normals.T
    corners = corners[np.all(slack >= -1e-9 * _size(v), axis=1)]
    if len(corners) < 3:
        raise ValueError(f"margin {margin} m leaves no area inside the polygon")
    try:
        return convex_hull(corners)
    except ValueError as error:
        raise ValueError(f"margin {margin} m leaves no area inside the polygon") from error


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
    normals, offsets = edge_halfplanes(polygon)
    g = np.column_stack([normals, np.maximum(normals, 0.0)])
    vertices = ccw_polygon(polygon)
    centre = vertices.mean(axis=0)
    depth = float(np.min(offsets - normals @ centre))  # > 0: a convex polygon holds its centroid
    # A square of side depth/2 around the centroid reaches at most depth/√2 < depth along any
    # unit normal, so this start is strictly feasible.
    v = np.array([centre[0] - depth / 4, centre[1] - depth / 4, depth / 2, depth / 2])
    m = len(offsets)
    slack = offsets - g @ v
    dual = 1.0 / (m * slack)
    for _ in range(100):
        gap = float(slack @ dual)
        if gap < 1e-10:
            break
        inverse_size = 1.0 / v[2:]
        # Objective −log w − log h: gradient and (diagonal) Hessian in (w, h).
        residual = g.T @ dual
        residual[2:] -= inverse_size
        kkt = (g.T * (dual / slack)) @ g
        kkt[2, 2] += inverse_size[0] ** 2
        kkt[3, 3] += inverse_size[1] ** 2
        state = (g, kkt, residual, slack, dual)
        dv, ds, dd = _box_newton(state, np.zeros(m))
        alpha = _box_step_length(v, slack, dual, dv, ds, dd)
        affine_gap = float((slack + alpha * ds) @ (dual + alpha * dd))
        # Mehrotra: centre by (affine gap / gap)³ and correct the second-order term.
        dv, ds, dd = _box_newton(state, (affine_gap / gap) ** 3 * gap / m - ds * dd)
        alpha = 0.99 * _box_step_length(v, slack, dual, dv, ds, dd)
        v = v + alpha * dv
        dual = dual + alpha * dd
        slack = offsets - g @ v
    if np.any(slack <= 0.0):
        raise RuntimeError("inscribed_box left the polygon; the polygon is degenerate")
    return v[:2].copy(), v[:2] + v[2:]


def _box_newton(
    state: tuple[Array, Array, Array, Array, Array], target: Array
) -> tuple[Array, Array, Array]:
    """Newton step (dv, dslack, ddual) towards slack∘dual = target, slack = d − g·v kept."""
    g, kkt, residual, slack, dual = state
    dv = np.linalg.solve(kkt, g.T @ (dual - target / slack) - residual)
    ds = -g @ dv
    return dv, ds, (target - slack * dual - dual * ds) / slack


def _box_step_length(v: Array, slack: Array, dual: Array, dv: Array, ds: Array, dd: Array) -> float:
    """Largest step in (0, 1] that keeps slack, dual, w and h non-negative."""
    x = np.concatenate([slack, dual, v[2:]])
    dx = np.concatenate([ds, dd, dv[2:]])
    shrinking = dx < 0.0
    return min(1.0, float(np.min(-x[shrinking] / dx[shrinking], initial=np.inf)))


def support_box(polygon: ArrayLike, margin: float) -> tuple[Array, Array]:
    """Eq. 6 bounds (lower (2,), upper (2,)): :func:`inscribed_box` of the polygon shrunk by
    ``margin``, so every point of the box has at least ``margin`` to every polygon edge."""
    return inscribed_box(shrink(polygon, margin))


Polygon = tuple[tuple[float, float], ...]
Box = tuple[tuple[float, float], tuple[float, float]]

#: Grid (m) to which a double-support placement is rounded, conservatively, so that plans
#: share cached boxes: one box costs ~2 ms (hull, erosion, interior point), a hit ~10 µs.
_PLACEMENT_GRID = 1e-3


def _polygon_key(polygon: ArrayLike) -> Polygon:
    return tuple((float(x), float(y)) for x, y in ccw_polygon(polygon))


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
    try:
        sole = shrink(kick, creep)
    except ValueError:
        return None
    lower, upper = support_box(double_support_polygon(support, sole, centre), margin)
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

    support = _polygon_key(support_polygon)
    kick = _polygon_key(kick_polygon)
    single_lower, single_upper = (np.array(bound) for bound in _single_box(support, margin))
    if ankle_reach is not None:
        reach = np.asarray(ankle_reach, dtype=float)
        single_lower = np.maximum(single_lower, -reach)
        single_upper = np.minimum(single_upper, reach)
        if np.any(single_lower >= single_upper):
            raise ValueError(f"ankle_reach {ankle_reach} leaves no room in the support box")
    lower = np.tile(single_lower, (n, 1))
    upper = np.tile(single_upper, (n, 1))
    for start, stop in _contact_segments(contact):
        run = positions[start:stop]
        centre = np.round(0.5 * (run.min(axis=0) + run.max(axis=0)) / _PLACEMENT_GRID)
        centre *= _PLACEMENT_GRID
        creep = float(np.max(np.linalg.norm(run - centre, axis=1)))
        creep = _PLACEMENT_GRID * max(0.0, np.ceil(creep / _PLACEMENT_GRID - 1e-3))
        double = _double_box(support, kick, (float(centre[0]), float(centre[1])), creep, margin)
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
        lower[start:stop] = (1.0 - w) * np.array(double[0]) + w * single_lower
        upper[start:stop] = (1.0 - w) * np.array(double[1]) + w * single_upper
    return lower, upper
