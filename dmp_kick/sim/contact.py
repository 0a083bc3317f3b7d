"""Contact forces with a flat floor and support-polygon geometry (pure functions)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class FloorContacts:
    """The active contacts with the floor: the other geom of each, where, and the force the
    floor applies (world frame), one row per contact."""

    geoms: np.ndarray  # (K,) int
    positions: np.ndarray  # (K, 3)
    forces: np.ndarray  # (K, 3)

    def where(self, selected: np.ndarray) -> FloorContacts:
        return FloorContacts(self.geoms[selected], self.positions[selected], self.forces[selected])


def floor_contacts(model: mujoco.MjModel, data: mujoco.MjData, floor_geom: int) -> FloorContacts:
    """Active floor contacts of the current ``data`` (call after ``mj_forward``)."""
    contact = data.contact
    geoms = contact.geom.reshape(-1, 2)
    active = np.flatnonzero(
        (contact.exclude == 0) & (contact.efc_address >= 0) & np.any(geoms == floor_geom, axis=1)
    )
    local = np.empty((len(active), 3))
    wrench = np.zeros(6)
    for row, index in enumerate(active):
        mujoco.mj_contactForce(model, data, int(index), wrench)
        local[row] = wrench[:3]
    # The frame's rows are the contact axes; the force acts on geom[1] along +normal.
    on_second = np.einsum("kji,kj->ki", contact.frame.reshape(-1, 3, 3)[active], local)
    floor_is_second = geoms[active, 1] == floor_geom
    return FloorContacts(
        geoms=np.where(floor_is_second, geoms[active, 0], geoms[active, 1]),
        positions=contact.pos.reshape(-1, 3)[active],
        forces=np.where(floor_is_second[:, None], -on_second, on_second),
    )


def center_of_pressure(contacts: FloorContacts) -> tuple[np.ndarray, float] | None:
    """CoP on a floor at z = 0 and the total normal force, or None without load."""
    normal = float(np.sum(contacts.forces[:, 2]))
    if len(contacts.geoms) == 0 or normal <= 0.0:
        return None
    xy = contacts.forces[:, 2] @ contacts.positions[:, :2] / normal
    return np.array([xy[0], xy[1], 0.0]), normal


def _cross2(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def convex_hull(points: ArrayLike) -> np.ndarray:
    """Convex hull of 2-D points, counter-clockwise, without collinear points (monotone chain)."""
    unique = sorted({(float(x), float(y)) for x, y in np.asarray(points, dtype=float)[:, :2]})
    if len(unique) <= 2:
        return np.array(unique).reshape(-1, 2)

    def half(sequence: list[tuple[float, float]]) -> list[np.ndarray]:
        chain: list[np.ndarray] = []
        for point in sequence:
            p = np.array(point)
            while len(chain) >= 2 and _cross2(chain[-1] - chain[-2], p - chain[-2]) <= 0.0:
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(unique), half(unique[::-1])
    return np.array(lower[:-1] + upper[:-1])


def _distance_to_segment(point: np.ndarray, start: np.ndarray, end: np.ndarray) -> float:
    edge = end - start
    t = np.clip(np.dot(point - start, edge) / np.dot(edge, edge), 0.0, 1.0)
    return float(np.linalg.norm(point - (start + t * edge)))


def polygon_margin(point: ArrayLike, polygon: ArrayLike) -> float:
    """Signed distance of a 2-D point to a convex counter-clockwise polygon: > 0 inside."""
    p = np.asarray(point, dtype=float)[:2]
    vertices = np.asarray(polygon, dtype=float)[:, :2]
    if len(vertices) < 3:
        raise ValueError("a support polygon needs at least 3 vertices")
    starts, ends = vertices, np.roll(vertices, -1, axis=0)
    distance = min(_distance_to_segment(p, a, b) for a, b in zip(starts, ends, strict=True))
    inside = all(_cross2(b - a, p - a) >= 0.0 for a, b in zip(starts, ends, strict=True))
    return distance if inside else -distance
