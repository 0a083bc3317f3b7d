"""Contact forces with a flat floor and support-polygon geometry (pure functions)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class FloorContact:
    """One active contact with the floor: the other geom, where, and the force the floor applies."""

    geom: int
    position: np.ndarray
    force: np.ndarray


def floor_contacts(
    model: mujoco.MjModel, data: mujoco.MjData, floor_geom: int
) -> list[FloorContact]:
    """Active floor contacts of the current ``data`` (call after ``mj_forward``), world frame."""
    contacts = []
    wrench = np.zeros(6)
    for index in range(data.ncon):
        contact = data.contact[index]
        if contact.exclude != 0 or contact.efc_address < 0:
            continue
        if floor_geom not in (contact.geom[0], contact.geom[1]):
            continue
        mujoco.mj_contactForce(model, data, index, wrench)
        # frame rows are the contact axes; the force acts on geom[1] along +normal.
        force_on_second = contact.frame.reshape(3, 3).T @ wrench[:3]
        if contact.geom[1] == floor_geom:
            other, force = contact.geom[0], -force_on_second
        else:
            other, force = contact.geom[1], force_on_second
        contacts.append(FloorContact(int(other), contact.pos.copy(), force))
    return contacts


def center_of_pressure(contacts: list[FloorContact]) -> tuple[np.ndarray, float] | None:
    """CoP on a floor at z = 0 and the total normal force, or None without load."""
    normal = sum(c.force[2] for c in contacts)
    if not contacts or normal <= 0.0:
        return None
    xy = sum(c.position[:2] * c.force[2] for c in contacts) / normal
    return np.array([xy[0], xy[1], 0.0]), float(normal)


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
