"""Unit quaternions (w, x, y, z) of the kicking sole: to matrices, yaw, turns and the mirror;
the cross product of two 3-vectors.

Vectorised over leading axes. The sole's rotations in this package are R_z(yaw)·R_y(pitch)
(docs/CONVENTIONS.md), so the yaw of a rotation is the heading of its x axis.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.compiled import kernel

Array = NDArray[np.float64]

IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def quaternion_to_matrix(quaternion: ArrayLike) -> Array:
    """Rotation matrices (…,3,3) of unit quaternions (…,4: w, x, y, z)."""
    array = np.asarray(quaternion, dtype=float)
    # Compiled: a plan turns ~150 sole quaternions several times, and the 36 numpy operations
    # and stacks of the vectorised form cost 60 µs a call, the loop 2 µs.
    rows = _matrices(np.ascontiguousarray(array.reshape(-1, 4)))
    return rows.reshape(*array.shape[:-1], 3, 3)


@kernel
def _matrices(quaternions: Array) -> Array:
    """``quaternion_to_matrix`` of rows (N,4), the same operations per entry."""
    out = np.empty((len(quaternions), 3, 3))
    for n in range(len(quaternions)):
        w, x, y, z = quaternions[n, 0], quaternions[n, 1], quaternions[n, 2], quaternions[n, 3]
        out[n, 0, 0] = 1.0 - 2.0 * (y * y + z * z)
        out[n, 0, 1] = 2.0 * (x * y - z * w)
        out[n, 0, 2] = 2.0 * (x * z + y * w)
        out[n, 1, 0] = 2.0 * (x * y + z * w)
        out[n, 1, 1] = 1.0 - 2.0 * (x * x + z * z)
        out[n, 1, 2] = 2.0 * (y * z - x * w)
        out[n, 2, 0] = 2.0 * (x * z - y * w)
        out[n, 2, 1] = 2.0 * (y * z + x * w)
        out[n, 2, 2] = 1.0 - 2.0 * (x * x + y * y)
    return out


def multiply(p: ArrayLike, q: ArrayLike) -> Array:
    """Hamilton product p ∗ q (…,4)."""
    left, right = np.broadcast_arrays(np.asarray(p, dtype=float), np.asarray(q, dtype=float))
    products = _products(
        np.ascontiguousarray(left.reshape(-1, 4)), np.ascontiguousarray(right.reshape(-1, 4))
    )
    return products.reshape(left.shape)


@kernel
def _products(p: Array, q: Array) -> Array:
    """``multiply`` of rows (N,4), compiled for the same reason as ``_matrices``."""
    out = np.empty((len(p), 4))
    for n in range(len(p)):
        pw, px, py, pz = p[n, 0], p[n, 1], p[n, 2], p[n, 3]
        qw, qx, qy, qz = q[n, 0], q[n, 1], q[n, 2], q[n, 3]
        out[n, 0] = pw * qw - px * qx - py * qy - pz * qz
        out[n, 1] = pw * qx + px * qw + py * qz - pz * qy
        out[n, 2] = pw * qy - px * qz + py * qw + pz * qx
        out[n, 3] = pw * qz + px * qy - py * qx + pz * qw
    return out


def about_z(angle: ArrayLike) -> Array:
    """Quaternions (…,4) of turns by ``angle`` (rad) about the vertical."""
    half = 0.5 * np.asarray(angle, dtype=float)
    turns = np.zeros((*half.shape, 4))
    turns[..., 0] = np.cos(half)
    turns[..., 3] = np.sin(half)
    return turns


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


def cross(a: ArrayLike, b: ArrayLike) -> Array:
    """a × b of two 3-vectors, term for term as ``np.cross`` computes it (same bits), without its
    axis handling, which cost 10-20 µs a call: a foot plan makes several (and the simulator's
    IMU reading of every control period, compiled, :func:`cross3`)."""
    return cross3(np.asarray(a, dtype=float).reshape(3), np.asarray(b, dtype=float).reshape(3))


@kernel
def cross3(a: Array, b: Array) -> Array:
    """:func:`cross` of two float 3-vectors, for compiled callers."""
    a0, a1, a2 = a[0], a[1], a[2]
    b0, b1, b2 = b[0], b[1], b[2]
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
