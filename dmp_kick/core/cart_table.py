"""Cart-table ZMP of the paper's reduced COM model, and its least-squares fit.

Symbols (paper section 2.2; all positions in the support-sole frame S, docs/CONVENTIONS.md):

* eq. 3, cart-table ZMP: ``x_ZMP = x_COG − (l/g)·ẍ_COG`` (same for y), where ``l`` is the
  pendulum length (COM height above the support sole) and ``g`` the gravity.
* eq. 4, COM from two points: ``x_COG = k1·x_P + k2·x_E + k0`` and
  ``y_COG = k3·y_P + k4·y_E + k5``,
  with ``P`` the pelvis point and ``E`` the kicking-foot point. ``k5`` absorbs the lateral
  offset of the bent-knee posture. The paper's x model has no offset; ``k0`` is ours: in S the
  NAO's COM sits about 16 mm ahead of ``k1·x_P + k2·x_E`` (arms held forward, knees bent), and
  without ``k0`` the fit leaves a 16 mm RMS residual, with it ~1 mm (docs/EVALUATION.md and
  test_com_calibration.py measure it). ``k0 = 0`` is the paper's model.
* eq. 5, eq. 4 put into eq. 3: ``x_ZMP = k1·x_P + k2·x_E + k0 − (l/g)·(k1·ẍ_P + k2·ẍ_E)`` and
  ``y_ZMP = k3·y_P + k4·y_E + k5 − (l/g)·(k3·ÿ_P + k4·ÿ_E)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]


@dataclass(frozen=True)
class ComModel:
    """Eq. 4 COM coefficients ``k1…k5`` (and our x offset ``k0``, m), the eq. 3 pendulum length
    ``l`` (m) and gravity (m/s²)."""

    k1: float
    k2: float
    k3: float
    k4: float
    k5: float
    l: float  # noqa: E741 - the paper's symbol for the pendulum length
    gravity: float = 9.81
    k0: float = 0.0

    def __post_init__(self) -> None:
        if not self.l > 0.0 or not self.gravity > 0.0:
            raise ValueError(f"l and gravity must be positive, got l={self.l}, g={self.gravity}")

    @property
    def axis_terms(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """Eq. 4-5 per axis: (pelvis gain, foot gain, offset), for x (k1, k2, k0) and y (k3, k4,
        k5)."""
        return (self.k1, self.k2, self.k0), (self.k3, self.k4, self.k5)

    def com(self, pelvis_xy: ArrayLike, foot_xy: ArrayLike) -> Array:
        """Eq. 4: horizontal COM (..., 2) from pelvis and kicking-foot positions (..., 2)."""
        p = np.asarray(pelvis_xy, dtype=float)
        e = np.asarray(foot_xy, dtype=float)
        x = self.k1 * p[..., 0] + self.k2 * e[..., 0] + self.k0
        y = self.k3 * p[..., 1] + self.k4 * e[..., 1] + self.k5
        return np.stack([x, y], axis=-1)

    def zmp(
        self,
        pelvis_xy: ArrayLike,
        pelvis_acc_xy: ArrayLike,
        foot_xy: ArrayLike,
        foot_acc_xy: ArrayLike,
    ) -> Array:
        """Eq. 5: cart-table ZMP (..., 2) from positions and accelerations (..., 2) of P and E."""
        # The COM acceleration is eq. 4 without the constants k0, k5: reuse com(), remove them.
        com_acc = self.com(pelvis_acc_xy, foot_acc_xy) - np.array([self.k0, self.k5])
        return self.com(pelvis_xy, foot_xy) - (self.l / self.gravity) * com_acc


@dataclass(frozen=True)
class ComFitReport:
    """Residuals of :func:`fit_com_model` in m.

    ``rms_in_sample_*`` are for the returned model on all samples; ``rms_held_out_*`` are for a
    model refitted without the held-out block, evaluated on that block (an estimate of the error
    on postures the fit has not seen). ``height_std`` is the spread of the COM height, i.e. how
    far the constant-``l`` assumption of eq. 3 is from the data.
    """

    n_samples: int
    n_held_out: int
    rms_in_sample_x: float
    rms_in_sample_y: float
    rms_held_out_x: float
    rms_held_out_y: float
    max_abs_in_sample_x: float
    max_abs_in_sample_y: float
    height_std: float


def _regressors(pelvis: Array, foot: Array) -> tuple[Array, Array]:
    """Eq. 4 design matrices: x from (x_P, x_E, 1); y from (y_P, y_E, 1)."""
    ax = np.column_stack([pelvis[:, 0], foot[:, 0], np.ones(len(pelvis))])
    ay = np.column_stack([pelvis[:, 1], foot[:, 1], np.ones(len(pelvis))])
    return ax, ay


def _solve(design: Array, target: Array, axis: str) -> Array:
    coefficients, _, rank, _ = np.linalg.lstsq(design, target, rcond=None)
    if rank < design.shape[1]:
        raise ValueError(
            f"eq. 4 {axis} regressors are rank deficient (rank {rank} < {design.shape[1]}): "
            "the pelvis and the kicking foot must move independently in the sampled postures"
        )
    return coefficients


def _rms(values: Array) -> float:
    return float(np.sqrt(np.mean(values**2)))


def fit_com_model(
    pelvis_positions: ArrayLike,
    foot_positions: ArrayLike,
    com_positions: ArrayLike,
    held_out_fraction: float = 0.2,
    gravity: float = 9.81,
) -> tuple[ComModel, ComFitReport]:
    """Least-squares fit of eq. 4 (and ``l``) to whole-body COMs of sampled postures.

    All inputs are (N,3) in S, one row per posture: the pelvis point P, the kicking-foot point E
    and the whole-body COM. ``k1, k2, k0`` come from an LS fit of the COM x on (x_P, x_E, 1),
    ``k3, k4, k5`` from an LS fit of the COM y on (y_P, y_E, 1). ``l`` is the mean COM height
    above the support sole (z = 0 in S): eq. 3 takes ``l`` constant, and the mean is exactly the
    LS fit of a constant to the heights, so "mean" and "LS" are the same estimate.

    The held-out block is the LAST ``held_out_fraction`` of the rows, not a random subset:
    postures sampled along a kick are strongly correlated with their neighbours, so a random
    split would report interpolation error; a contiguous block (e.g. the last kick when several
    are concatenated) measures the error on motion the fit has not seen.
    """
    pelvis = np.asarray(pelvis_positions, dtype=float)
    foot = np.asarray(foot_positions, dtype=float)
    com = np.asarray(com_positions, dtype=float)
    n = len(com)
    if pelvis.shape != (n, 3) or foot.shape != (n, 3) or com.shape != (n, 3):
        raise ValueError(
            f"expected three (N,3) arrays, got {pelvis.shape}, {foot.shape}, {com.shape}"
        )
    if not 0.0 < held_out_fraction < 1.0:
        raise ValueError(f"held_out_fraction must be in (0, 1), got {held_out_fraction}")
    n_held_out = round(n * held_out_fraction)
    # Three y coefficients need at least three rows in both the full and the reduced fit.
    if n_held_out < 1 or n - n_held_out < 3:
        raise ValueError(f"{n} samples are too few for a {held_out_fraction:.0%} held-out split")

    ax, ay = _regressors(pelvis, foot)
    kx = _solve(ax, com[:, 0], "x")
    ky = _solve(ay, com[:, 1], "y")
    heights = com[:, 2]
    model = ComModel(
        k1=float(kx[0]),
        k2=float(kx[1]),
        k3=float(ky[0]),
        k4=float(ky[1]),
        k5=float(ky[2]),
        l=float(np.mean(heights)),
        gravity=gravity,
        k0=float(kx[2]),
    )
    residual_x = ax @ kx - com[:, 0]
    residual_y = ay @ ky - com[:, 1]

    train = slice(0, n - n_held_out)
    test = slice(n - n_held_out, n)
    kx_train = _solve(ax[train], com[train, 0], "x")
    ky_train = _solve(ay[train], com[train, 1], "y")
    report = ComFitReport(
        n_samples=n,
        n_held_out=n_held_out,
        rms_in_sample_x=_rms(residual_x),
        rms_in_sample_y=_rms(residual_y),
        rms_held_out_x=_rms(ax[test] @ kx_train - com[test, 0]),
        rms_held_out_y=_rms(ay[test] @ ky_train - com[test, 1]),
        max_abs_in_sample_x=float(np.max(np.abs(residual_x))),
        max_abs_in_sample_y=float(np.max(np.abs(residual_y))),
        height_std=float(np.std(heights)),
    )
    return model, report
