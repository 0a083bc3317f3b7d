"""Unit quaternions (w, x, y, z) of the kicking sole: to matrices, yaw, turns and the mirror.

Vectorised over leading axes. The sole's rotations in this package are R_z(yaw)·R_y(pitch)
(docs/CONVENTIONS.md), so the yaw of a rotation is the heading of its x axis.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def quaternion_to_matrix(quaternion: ArrayLike) -> Array:
    """Rotation matrices (…,3,3) of unit quaternions (…,4: w, x, y, z)."""
    w, x, y, z = np.moveaxis(np.asarray(quaternion, dtype=float), -1, 0)
    rows = [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ]
    return np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)


def multiply(p: ArrayLike, q: ArrayLike) -> Array:
    """Hamilton product p ∗ q (…,4)."""
    pw, px, py, pz = np.moveaxis(np.asarray(p, dtype=float), -1, 0)
    qw, qx, qy, qz = np.moveaxis(np.asarray(q, dtype=float), -1, 0)
    return np.stack(
        [
            pw * qw - px * qx - py * qy - pz * qz,
            pw * qx + px * qw + py * qz - pz * qy,
            pw * qy - px * qz + py * qw + pz * qx,
            pw * qz + px * qy - py * qx + pz * qw,
        ],
        axis=-1,
    )


def about_z(angle: ArrayLike) -> Array:
    """Quaternions (…,4) of turns by ``angle`` (rad) about the vertical."""
    half = 0.5 * np.asarray(angle, dtype=float)
    zero = np.zeros_like(half)
    return np.stack([np.cos(half), zero, zero, np.sin(half)], axis=-1)


def yaw(quaternion: ArrayLike) -> Array:
    """Heading (rad) of the rotated x axis in the horizontal plane."""
    matrix = quaternion_to_matrix(quaternion)
    return np.arctan2(matrix[..., 1, 0], matrix[..., 0, 0])


def mirror(quaternion: ArrayLike) -> Array:
    """The rotation mirrored in the x–z plane (y → −y), as a left kick mirrors a right one:
    M R M with M = diag(1, −1, 1) negates roll and yaw and keeps pitch."""
    q = np.array(quaternion, dtype=float)
    q[..., 1] *= -1.0
    q[..., 3] *= -1.0
    return q
