"""Pelvis x_P, y_P plan for a sampled kick that keeps the eq. 5 ZMP inside the eq. 6 bounds.

The methods (``method``, :data:`METHODS`):

* ``"none"``: the pelvis DMP rollout (the demonstrated pattern) replayed unchanged.
* ``"paper"``: eq. 8-9 of the paper exactly as printed: backward-difference pelvis acceleration
  and, per sample, the pelvis that puts that ZMP at the midpoint of the bounds,
  ``x_P(t) = (x⁻ + x⁺ − 2C) / (2(k1 − l/(gΔt²)))`` with
  ``C = k2·x_E − (l/g)·k2·ẍ_E + (l/(gΔt²))·(2x_P(t−Δt) − x_P(t−2Δt))`` (y alike with k3, k4 and
  the offset k5 in C). The first two samples come from the current state. The recursion runs
  the inverted pendulum forward, i.e. in its unstable direction: its homogeneous part
  ``x(t) = α(2x(t−Δt) − x(t−2Δt))``, ``α = c/(c − k1)``, ``c = l/(gΔt²)``, has a root
  ``r ≈ 1 + Δt·√(k1·g/l)`` > 1. With k1 = 0.9, l = 0.25 m a 1 µm error of the start position
  grows to 3.88 mm after 1.5 s at Δt = 2 ms (4.13 mm at 5 ms, 4.61 mm at 10 ms), a 1 µm/s
  error of the start velocity to 0.66 mm (0.82 mm at 10 ms), i.e. ×1/√(k1·g/l); test_pelvis.py
  pins these. It is kept faithful, not "fixed", as the paper's reference.
* ``"paper-start"``, ``"paper-backward"``, ``"paper-nearest"``: per-sample readings of eq. 8-9
  that stay bounded (:mod:`dmp_kick.core.pelvis_readings` gives their equations, why they are
  stable and the readings tried and dropped): eq. 8 in the central-difference form below, each
  sample one point of its band given the plan's own previous two, the midpoint or the point
  nearest the demonstrated pattern, with the free start of the recursion chosen over the
  weight shift so that the pendulum's unstable mode is cancelled. Their ZMP is checked: a
  kick the reading cannot keep inside raises :class:`ReadingOutOfBounds` (a
  :class:`PelvisPlanRefused`) with the reason.
* ``"qp"`` (default): a convex QP over the whole kick, per axis (x and y decouple)::

      minimise   Σ_k (x_k − d_k)² + (τ/Δt)⁴ Σ_k (Δ²(x − d)_k)²      (d: the demonstrated pelvis)
      subject to x⁻_k ≤ ZMP_k(x) ≤ x⁺_k  at every sample k,
                 x_0 = current position, velocity at t_0 = current velocity,
                 velocity and acceleration at the last sample = 0 (the kick ends at rest).

  The smoothness term penalises the acceleration of the DEVIATION from the demonstration
  (τ = ``smoothing_time``), not of the pelvis itself, so a demonstration that already meets all
  constraints costs zero and is returned unchanged, bit for bit.

Discretisation, shared by the QP constraint, the readings and every reported quantity:
central differences ``ẍ_k = (x_{k+1} − 2x_k + x_{k−1})/Δt²``, ``ẋ_k = (x_{k+1} − x_{k−1})/(2Δt)``
with two ghost samples: before the plan the pelvis moved with the current velocity
(``x_{−1} = x_1 − 2Δt·v_0``), after it the pelvis holds its last position (``x_T = x_{T−1}``).
So ``ẋ_0`` is the current velocity exactly, and "ends at rest" is the one equality
``x_{T−1} = x_{T−2}``. The foot acceleration is the one given (the DMP's, eq. 1). z_P is the
demonstration's, as in the paper.

QP solver (``_solve_qp``), times for both axes on this machine (kick-like problems as in
test_pelvis.py, 100 Hz, 60 kicks per duration):

1. Primal-dual active set (PDAS, a semismooth Newton method on the KKT conditions), started
   from the constraints the demonstration violates. Each iteration is ONE banded LU solve of
   the KKT matrix of both axes, with the multipliers interleaved with the pelvis samples so the
   bandwidth is 4. It converges in 1-5 iterations: solve median 0.4-0.5 ms for 0.5-4 s kicks
   (51-401 samples; the per-iteration cost is O(T), numpy call overhead dominates), the whole
   ``plan_pelvis`` call median 0.6-0.9 ms. The iterations now run compiled
   (``_pdas_iterations``), their LU solve LAPACK's dgbsv operation for operation
   (``_banded_solve``, the same bits): dgbsv's own cost at bandwidth 4 is its four BLAS calls
   per column, 70 µs for a 1.5 s kick against 47 µs compiled.
2. With the unstable pendulum, one PDAS step can overshoot so far that every row turns active
   (a singular KKT matrix). That happened on 2-13 % of the kicks (most for violent 0.5 s ones),
   and on half of a stress set with 0.5 m/s start velocities. Then a Mehrotra primal-dual
   interior-point method runs on the banded normal equations (Cholesky, bandwidth 2, O(T) per
   iteration); its active set restarts PDAS for an exact finish (2.5-6 ms in all).
3. If that fails too, an LP (HiGHS) computes the least achievable worst-case bound violation;
   if it is positive the problem has no solution and :class:`InfeasiblePelvisPlan` reports it
   with the sample where that least-violating plan is worst (tens of ms; an error path).

A dense active-set solver (quadprog, Goldfarb-Idnani) solved the same problems exactly but
cost O(T³): 0.5 ms at 80 samples, 2-18 ms at 150-250 and 20-330 ms at 300-500, too slow for a
replanning budget of a few ms, so the structure-exploiting solver above is used instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse
from scipy.linalg import cho_solve_banded, cholesky_banded
from scipy.optimize import linprog

from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.compiled import kernel
from dmp_kick.core.pelvis_readings import READINGS, ReadingStart, reading_pelvis

Array = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

PelvisMethod = Literal["qp", "paper", "paper-start", "paper-backward", "paper-nearest", "none"]
#: Every pelvis method, the one list the planner parameter, the CLI and the evaluation use.
METHODS: tuple[PelvisMethod, ...] = ("qp", "paper", *READINGS, "none")

#: Accepted bound violation of a plan, m (the QP's exact solves reach ~1e-14).
FEASIBILITY_TOLERANCE = 1e-9
#: PDAS iteration cap; it converges in ≤ 6 iterations on kick-like problems.
_PDAS_ITERATIONS = 25
_IPM_ITERATIONS = 150
#: KKT half-bandwidth with the multipliers interleaved (see _QpStructure.kkt).
_BAND = 4


class PelvisPlanRefused(ValueError):
    """The pelvis method cannot plan this kick inside the ZMP bounds; the message says why."""


class InfeasiblePelvisPlan(PelvisPlanRefused):
    """No pelvis trajectory keeps the model ZMP in the bounds with the start and end states."""

    def __init__(
        self, reason: str, axis: str, worst_sample: int, worst_time: float, least_violation: float
    ) -> None:
        super().__init__(
            f"{reason}: the least-violating {axis} plan still leaves the ZMP bounds by "
            f"{least_violation * 1000:.3f} mm, worst at sample {worst_sample} "
            f"(t = {worst_time:.3f} s)"
        )
        self.reason = reason
        self.axis = axis
        self.worst_sample = worst_sample
        self.worst_time = worst_time
        self.least_violation = least_violation


class ReadingOutOfBounds(PelvisPlanRefused):
    """A per-sample reading of eq. 8-9 (:mod:`dmp_kick.core.pelvis_readings`) leaves the ZMP
    bounds on this kick; a method over the whole horizon (``qp``) may still plan it."""

    def __init__(
        self,
        method: str,
        reason: str,
        axis: str,
        worst_sample: int,
        worst_time: float,
        excess: float,
    ) -> None:
        where = (
            f"by {excess * 1000:.3f} mm, worst at sample {worst_sample} (t = {worst_time:.3f} s)"
            if np.isfinite(excess)
            else "(no bounded plan)"
        )
        super().__init__(f"{method}: {reason}; its model ZMP leaves the {axis} bounds {where}")
        self.method = method
        self.reason = reason
        self.axis = axis
        self.worst_sample = worst_sample
        self.worst_time = worst_time
        self.excess = excess


@dataclass(frozen=True)
class PelvisPlan:
    """A planned pelvis point P in S: times (T,), position/velocity/acceleration (T,3), the model
    ZMP (T,2) of eq. 5 and the eq. 6 bounds (T,2) it was planned against."""

    times: Array
    position: Array
    velocity: Array
    acceleration: Array
    zmp: Array
    zmp_lower: Array
    zmp_upper: Array
    method: PelvisMethod

    @property
    def zmp_violation(self) -> Array:
        """Per sample, how far the ZMP is outside the bounds (m, ≤ 0 when inside)."""
        return np.max(np.maximum(self.zmp - self.zmp_upper, self.zmp_lower - self.zmp), axis=1)


def central_differences(
    position: ArrayLike, start_velocity: ArrayLike, dt: float
) -> tuple[Array, Array]:
    """Velocity and acceleration (T,D) of samples (T,D) by central differences, with the ghost
    samples of the module docstring (moving at ``start_velocity`` (D,) before, holding after)."""
    x = np.asarray(position, dtype=float)
    before = x[1] - 2.0 * dt * np.asarray(start_velocity, dtype=float)
    previous = np.concatenate([before[None], x[:-1]])
    following = np.concatenate([x[1:], x[-1:]])
    return (following - previous) / (2.0 * dt), (following - 2.0 * x + previous) / dt**2


def plan_pelvis(
    dt: float,
    foot_position: ArrayLike,
    foot_acceleration: ArrayLike,
    demo_pelvis: ArrayLike,
    model: ComModel,
    zmp_lower: ArrayLike,
    zmp_upper: ArrayLike,
    start_position: ArrayLike,
    start_velocity: ArrayLike,
    method: PelvisMethod = "qp",
    smoothing_time: float = 0.05,
    warm_start: PelvisPlan | None = None,
) -> PelvisPlan:
    """Plan the pelvis for a kick sampled every ``dt`` s (see the module docstring).

    ``foot_position``/``foot_acceleration`` (T,3): the kicking-foot point E and ẍ_E (from the
    DMP); ``demo_pelvis`` (T,3): the pelvis DMP rollout, whose z is kept; ``zmp_lower``/
    ``zmp_upper`` (T,2): eq. 6 bounds (e.g. :func:`dmp_kick.core.support.zmp_bounds`);
    ``start_position``/``start_velocity`` (3,): the current pelvis state (x, y planned from it;
    z follows the demonstration, the z velocity only enters its reported derivative).
    ``smoothing_time`` τ (s) weighs the deviation-acceleration penalty of the QP.
    ``warm_start``, a ``qp`` plan of a similar kick (the planner's previous round, with its
    bounds moved a little), starts the QP's active-set iterations from the samples whose ZMP it
    held at a bound: the same plan in fewer iterations (3 instead of 5 on the power kick).
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    foot = np.asarray(foot_position, dtype=float)
    foot_acc = np.asarray(foot_acceleration, dtype=float)
    demo = np.asarray(demo_pelvis, dtype=float)
    lower = np.asarray(zmp_lower, dtype=float)
    upper = np.asarray(zmp_upper, dtype=float)
    p0 = np.asarray(start_position, dtype=float)
    v0 = np.asarray(start_velocity, dtype=float)
    n = len(demo)
    if not dt > 0.0 or not smoothing_time > 0.0:
        # τ = 0 leaves the ZMP free to chatter between the bounds; both QP solvers then failed
        # on a few hard (but feasible) stress problems, none did with τ > 0.
        raise ValueError(f"need dt > 0 and smoothing_time > 0, got {dt}, {smoothing_time}")
    if n < 4 or any(a.shape != (n, 3) for a in (foot, foot_acc, demo)):
        raise ValueError("foot, foot acceleration and demo pelvis must be (T,3) with T ≥ 4")
    if lower.shape != (n, 2) or upper.shape != (n, 2) or p0.shape != (3,) or v0.shape != (3,):
        raise ValueError("bounds must be (T,2) and the start state (3,) each")
    if np.any(lower > upper):
        raise ValueError("zmp_lower exceeds zmp_upper")

    if method == "none":
        xy = demo[:, :2].copy()
    elif method == "paper":
        xy = _paper_recursion(dt, foot, foot_acc, model, lower, upper, p0[:2], v0[:2])
    elif method in READINGS:
        _, demo_acc = central_differences(demo[:, :2], v0[:2], dt)
        pattern_zmp = model.zmp(demo[:, :2], demo_acc, foot[:, :2], foot_acc[:, :2])
        xy, start = reading_pelvis(
            method, dt, foot, foot_acc, pattern_zmp, model, lower, upper, p0[:2], v0[:2]
        )
    else:
        qp, xy = _build_qp(
            dt, foot, foot_acc, demo, model, lower, upper, p0[:2], v0[:2], smoothing_time
        )
        xy[1:] += _solve_qp(qp, dt, _held_at_bounds(warm_start)).reshape(2, qp.n).T
    position = np.column_stack([xy, demo[:, 2]])
    velocity, acceleration = central_differences(position, v0, dt)
    zmp = model.zmp(position[:, :2], acceleration[:, :2], foot[:, :2], foot_acc[:, :2])
    plan = PelvisPlan(
        times=dt * np.arange(n),
        position=position,
        velocity=velocity,
        acceleration=acceleration,
        zmp=zmp,
        zmp_lower=lower,
        zmp_upper=upper,
        method=method,
    )
    if method == "qp" and np.max(plan.zmp_violation) > FEASIBILITY_TOLERANCE:
        raise RuntimeError(  # the solvers verify their own results; this is a consistency net
            f"QP plan leaves the bounds by {np.max(plan.zmp_violation):.3g} m"
        )
    if method in READINGS:
        _check_reading(plan, start, dt)
    return plan


def _check_reading(plan: PelvisPlan, start: ReadingStart, dt: float) -> None:
    """Raise ReadingOutOfBounds unless the reading's ZMP is inside the bounds, saying why."""
    excess = np.maximum(plan.zmp - plan.zmp_upper, plan.zmp_lower - plan.zmp)
    excess[~np.isfinite(excess)] = np.inf
    if np.max(excess) <= FEASIBILITY_TOLERANCE:
        return
    sample, axis = np.unravel_index(int(np.argmax(excess)), excess.shape)
    offset = start.offsets[axis]
    if not np.isfinite(offset):
        reason = (
            "no ZMP offset in the weight shift cancels the unstable mode from the current state "
            "(no room towards the bound it needs)"
        )
    elif abs(offset) > 1.0:
        reason = (
            "cancelling the unstable mode from the current state needs a ZMP offset of "
            f"{offset:+.2f} of its room during the weight shift (samples 0-"
            f"{start.join_samples - 1}; beyond ±1 it leaves the bounds)"
        )
    else:
        reason = "the ZMP leaves the bounds although the start offset fits"
        if plan.method == "paper-start":
            reason += (
                " (the forward eq. 9 recursion amplifies its rounding by e^(ωT); "
                "paper-backward plans the same pelvis without that growth)"
            )
    raise ReadingOutOfBounds(
        plan.method,
        reason,
        "xy"[axis],
        int(sample),
        float(sample) * dt,
        float(excess[sample, axis]),
    )


def _paper_recursion(
    dt: float,
    foot: Array,
    foot_acc: Array,
    model: ComModel,
    lower: Array,
    upper: Array,
    p0: Array,
    v0: Array,
) -> Array:
    """Eq. 9 sample by sample; samples 0 and 1 from the current state (x_0, x_0 + v_0Δt)."""
    c = model.l / (model.gravity * dt**2)
    xy = np.empty((len(foot), 2))
    for axis, (kp, ke, offset) in enumerate(model.axis_terms):
        x = xy[:, axis]
        x[0] = p0[axis]
        x[1] = p0[axis] + v0[axis] * dt
        # The foot and offset part of C is known for all samples up front.
        known = ke * foot[:, axis] - (model.l / model.gravity) * ke * foot_acc[:, axis] + offset
        midpoint_sum = lower[:, axis] + upper[:, axis]
        for k in range(2, len(x)):
            big_c = known[k] + c * (2.0 * x[k - 1] - x[k - 2])
            x[k] = (midpoint_sum[k] - 2.0 * big_c) / (2.0 * (kp - c))
    return xy


@dataclass
class _Qp:
    """Both axes' QPs in deviation variables ε = x[1:] − d[1:] (d: demo with d_0 = x_0)::

        min ½εᵀHε + gᵀε   s.t.  lo ≤ Aε ≤ hi (the ZMP rows, scaled),  Eε = β (end at rest)

    H is block-diagonal pentadiagonal (bands ``h``), A has ≤ 3 entries per row.
    """

    samples: int  # T
    h: tuple[Array, Array, Array]  # H diagonal and first two super-diagonals, (2n,) each
    g: Array  # (2n,)
    a_rows: Array
    a_cols: Array
    a_vals: Array
    lo: Array  # (2T,) scaled bounds on Aε
    hi: Array
    beta: Array  # (2,)
    row_scale: Array  # (2T,) m per scaled ZMP unit
    structure: _QpStructure

    @property
    def n(self) -> int:
        return self.samples - 1

    def a_times(self, eps: Array) -> Array:
        return np.bincount(self.a_rows, self.a_vals * eps[self.a_cols], 2 * self.samples)

    def at_times(self, y: Array) -> Array:
        return np.bincount(self.a_cols, self.a_vals * y[self.a_rows], 2 * self.n)

    def e_cols(self) -> Array:
        """Columns of the two equality rows ε_{n−1} − ε_{n−2} (per axis): (2, 2)."""
        return _equality_columns(self.n)


def _build_qp(
    dt: float,
    foot: Array,
    foot_acc: Array,
    demo: Array,
    model: ComModel,
    lower: Array,
    upper: Array,
    p0: Array,
    v0: Array,
    smoothing_time: float,
) -> tuple[_Qp, Array]:
    """The QP and the start-corrected demonstration d (T,2) it is relative to."""
    structure = _qp_structure(len(demo), float(dt), model, float(smoothing_time))
    d = demo[:, :2].copy()
    start_error = p0 - d[0]
    d[0] = p0
    _, acceleration = central_differences(d, v0, dt)
    z_demo = model.zmp(d, acceleration, foot[:, :2], foot_acc[:, :2])
    # W[1:, 0]·e_0: the fixed start error enters the cost linearly.
    g = np.concatenate([structure.coupling * start_error[axis] for axis in range(2)])
    qp = _Qp(
        samples=structure.samples,
        h=structure.h,
        g=g,
        a_rows=structure.a_rows,
        a_cols=structure.a_cols,
        a_vals=structure.a_vals,
        lo=(lower - z_demo).T.ravel() / structure.row_scale,
        hi=(upper - z_demo).T.ravel() / structure.row_scale,
        beta=d[-2] - d[-1],
        row_scale=structure.row_scale,
        structure=structure,
    )
    return qp, d


def _kkt_positions(t_count: int) -> tuple[Array, Array, Array]:
    """Positions of ε, of the ZMP multipliers and of the 2 equality multipliers in the
    interleaved KKT ordering: per axis λ_0, ε_0, λ_1, ε_1, …, λ_{T-1}, μ (2T unknowns)."""
    n = t_count - 1
    j = np.arange(2 * n)
    r = np.arange(2 * t_count)
    eps_pos = (j // n) * 2 * t_count + 2 * (j % n) + 1
    lam_pos = (r // t_count) * 2 * t_count + 2 * (r % t_count)
    mu_pos = np.array([2 * t_count - 1, 4 * t_count - 1])
    return eps_pos, lam_pos, mu_pos


def _equality_columns(n: int) -> Array:
    """Columns of the two equality rows ε_{n−1} − ε_{n−2} (per axis): (2, 2)."""
    return np.array([[n - 2, n - 1], [2 * n - 2, 2 * n - 1]])


@dataclass(frozen=True, eq=False)
class _QpStructure:
    """The parts of ``_Qp`` that a kick's samples, Δt, τ and COM model fix, whatever the ball:
    H, A, the rows' scales, the start error's cost coupling, and the banded KKT matrix of
    ``_pdas`` with every multiplier in (its active rows are set per iteration)."""

    samples: int
    h: tuple[Array, Array, Array]
    a_rows: Array
    a_cols: Array
    a_vals: Array
    row_scale: Array
    coupling: Array  # (n,) W[1:, 0] scaled: times the start error of an axis, its g
    kkt: Array  # gbsv's band storage transposed (``_banded_solve``): (4T, 3·_BAND + 1)
    eps_pos: Array
    lam_pos: Array
    mu_pos: Array
    a_entries: tuple[Array, Array]  # where A's entries sit in ``kkt`` (λ rows)


@lru_cache(maxsize=8)
def _qp_structure(t_count: int, dt: float, model: ComModel, smoothing_time: float) -> _QpStructure:
    n = t_count - 1
    c = model.l / (model.gravity * dt**2)
    w = (smoothing_time / dt) ** 4
    # W = I + w·D2ᵀD2 over x_0..x_{T-1}, D2 the second differences centred at 1..T-2.
    centre = np.zeros(t_count)
    centre[1:-1] = 1.0
    w0 = 1.0 + w * (4.0 * centre + np.r_[centre[1:], 0.0] + np.r_[0.0, centre[:-1]])
    w1 = -2.0 * w * (centre[:-1] + centre[1:])  # (i, i+1)
    w2 = w * centre[1:-1]  # (i, i+2)
    cost_scale = 1.0 / float(np.max(w0))  # entries O(1) for the LU pivoting
    h0 = w0[1:] * cost_scale
    h1 = np.r_[w1[1:], 0.0] * cost_scale  # length n, last entry unused
    h2 = np.r_[w2[1:], 0.0, 0.0] * cost_scale

    rows, cols, vals, scales = [], [], [], []
    k = np.arange(1, t_count - 1)
    for axis, (kp, _, _) in enumerate(model.axis_terms):
        scale = kp * (1.0 + 2.0 * c)
        # ZMP row k in x_{k-1}, x_k, x_{k+1} (ghost rows 0 and T-1 folded in), as columns of ε.
        r = np.concatenate([[0], k[1:], k, k, [t_count - 1, t_count - 1]])
        x_index = np.concatenate([[1], k[1:] - 1, k, k + 1, [t_count - 2, t_count - 1]])
        v = np.concatenate(
            [
                [-2.0 * c * kp],
                np.full(len(k) - 1, -c * kp),
                np.full(len(k), kp * (1 + 2 * c)),
                np.full(len(k), -c * kp),
                [-c * kp, kp * (1.0 + c)],
            ]
        )
        rows.append(r + axis * t_count)
        cols.append(x_index - 1 + axis * n)
        vals.append(v / scale)
        scales.append(np.full(t_count, scale))
    coupling = np.zeros(n)
    coupling[0], coupling[1] = w1[0], w2[0]
    h = (np.tile(h0, 2), np.tile(h1, 2), np.tile(h2, 2))
    a_rows, a_cols, a_vals = np.concatenate(rows), np.concatenate(cols), np.concatenate(vals)
    # The KKT matrix of _pdas, interleaved (_kkt_positions), in LAPACK's band layout below the
    # _BAND workspace rows gbsv takes, stored transposed for ``_banded_solve``.
    eps_pos, lam_pos, mu_pos = _kkt_positions(t_count)
    base = np.zeros((2 * _BAND + 1, 4 * t_count))

    def put(i: Array, jj: Array, value: Array) -> None:
        np.add.at(base, (_BAND + i - jj, jj), value)

    put(eps_pos, eps_pos, h[0])
    for offset, band in ((1, h[1]), (2, h[2])):
        inside = (np.arange(2 * n) % n) < n - offset  # no coupling across the two axes
        put(
            eps_pos[:-offset][inside[:-offset]],
            eps_pos[offset:][inside[:-offset]],
            band[:-offset][inside[:-offset]],
        )
        put(
            eps_pos[offset:][inside[:-offset]],
            eps_pos[:-offset][inside[:-offset]],
            band[:-offset][inside[:-offset]],
        )
    e_cols = _equality_columns(n)
    for axis in range(2):
        for col, sign in zip(e_cols[axis], (-1.0, 1.0), strict=True):
            put(mu_pos[axis : axis + 1], eps_pos[col : col + 1], np.array([sign]))
            put(eps_pos[col : col + 1], mu_pos[axis : axis + 1], np.array([sign]))
    a_lam, a_eps = lam_pos[a_rows], eps_pos[a_cols]
    put(a_eps, a_lam, a_vals)  # Aᵀλ in the ε rows: always there (λ = 0 when inactive)
    kkt = np.zeros((3 * _BAND + 1, 4 * t_count))
    kkt[_BAND:] = base
    kkt = np.ascontiguousarray(kkt.T)
    row_scale = np.concatenate(scales)
    for array in (*h, a_rows, a_cols, a_vals, row_scale, coupling, kkt, eps_pos, lam_pos, mu_pos):
        array.flags.writeable = False
    return _QpStructure(
        samples=t_count,
        h=h,
        a_rows=a_rows,
        a_cols=a_cols,
        a_vals=a_vals,
        row_scale=row_scale,
        coupling=coupling * cost_scale,
        kkt=kkt,
        eps_pos=eps_pos,
        lam_pos=lam_pos,
        mu_pos=mu_pos,
        a_entries=(2 * _BAND + a_lam - a_eps, a_eps),
    )


def _held_at_bounds(plan: PelvisPlan | None) -> tuple[BoolArray, BoolArray] | None:
    """The ZMP rows a plan holds at its lower and its upper bounds (2T,), in ``_Qp``'s order
    (x samples, then y), as PDAS takes its active sets."""
    if plan is None:
        return None
    held = FEASIBILITY_TOLERANCE
    at_lower = plan.zmp <= plan.zmp_lower + held
    at_upper = (plan.zmp >= plan.zmp_upper - held) & ~at_lower
    return at_lower.T.ravel(), at_upper.T.ravel()


def _solve_qp(qp: _Qp, dt: float, active: tuple[BoolArray, BoolArray] | None = None) -> Array:
    """ε of the QP: PDAS (from ``active``, the lower and upper active sets of a similar QP,
    first if given), else interior point + PDAS, else diagnose infeasibility."""
    tolerance = FEASIBILITY_TOLERANCE / qp.row_scale
    if active is not None and (eps := _pdas(qp, *active)) is not None:
        return eps
    eps = _pdas(qp, qp.lo > 0.0, qp.hi < 0.0)
    if eps is not None:
        return eps
    guess = _interior_point(qp)
    if guess is not None:
        eps_ipm, active_lower, active_upper = guess
        eps = _pdas(qp, active_lower, active_upper)
        if eps is not None:
            return eps
        z = qp.a_times(eps_ipm)
        if np.all(z >= qp.lo - tolerance) and np.all(z <= qp.hi + tolerance):
            return eps_ipm
    _raise_infeasible(qp, dt)
    raise RuntimeError("QP solvers failed although an LP finds the bounds feasible")


def _pdas(qp: _Qp, lower_active: BoolArray, upper_active: BoolArray) -> Array | None:
    """Primal-dual active set from the given active sets; ε, or None if it does not converge
    or meets a singular active set. Converged means the sets repeat, then the KKT conditions
    hold up to the solve's rounding (bounds to 1e-12 m, multiplier signs)."""
    structure = qp.structure
    rhs_base = np.zeros(4 * qp.samples)
    rhs_base[structure.eps_pos] = -qp.g
    rhs_base[structure.mu_pos] = qp.beta
    eps, converged = _pdas_iterations(
        structure.kkt,
        structure.a_entries,
        structure.eps_pos,
        structure.lam_pos,
        (qp.a_rows, qp.a_cols, qp.a_vals),
        rhs_base,
        qp.lo,
        qp.hi,
        1e-12 / qp.row_scale,
        np.ascontiguousarray(lower_active, dtype=np.bool_),
        np.ascontiguousarray(upper_active, dtype=np.bool_),
        _PDAS_ITERATIONS,
    )
    return eps if converged else None


@kernel
def _pdas_iterations(
    kkt: Array,
    a_entries: tuple[NDArray, NDArray],
    eps_pos: NDArray,
    lam_pos: NDArray,
    a: tuple[NDArray, NDArray, Array],
    rhs_base: Array,
    lo: Array,
    hi: Array,
    tolerance: Array,
    lower_active: BoolArray,
    upper_active: BoolArray,
    iterations: int,
) -> tuple[Array, bool]:
    """``_pdas``'s iterations: per iteration one banded LU solve (``_banded_solve``) of the
    KKT matrix with the active rows' A entries and bounds in; (ε, converged)."""
    entry_rows, entry_columns = a_entries
    a_rows, a_cols, a_vals = a
    rows = len(lam_pos)
    width = hi - lo
    for _ in range(iterations):
        ab = kkt.copy()
        for i in range(len(a_rows)):
            if lower_active[a_rows[i]] or upper_active[a_rows[i]]:
                ab[entry_columns[i], entry_rows[i]] = a_vals[i]
        rhs = rhs_base.copy()
        for row in range(rows):
            if lower_active[row]:
                rhs[lam_pos[row]] = lo[row]
            elif upper_active[row]:
                rhs[lam_pos[row]] = hi[row]
            else:
                ab[lam_pos[row], 2 * _BAND] = 1.0  # inactive rows read λ = 0
        if not _banded_solve(_BAND, _BAND, ab, rhs):
            break  # an over-determined active set; the interior point takes over
        finite = True
        for value in rhs:
            finite = finite and math.isfinite(value)
        if not finite:
            break
        eps = np.empty(len(eps_pos))
        for j in range(len(eps_pos)):
            eps[j] = rhs[eps_pos[j]]
        # Aε summed in the order of A's entries, as ``_Qp.a_times`` (bincount) sums it.
        z = np.zeros(rows)
        for i in range(len(a_rows)):
            z[a_rows[i]] += a_vals[i] * eps[a_cols[i]]
        new_lower = np.empty(rows, dtype=np.bool_)
        new_upper = np.empty(rows, dtype=np.bool_)
        same = True
        for row in range(rows):
            inactive = not (lower_active[row] or upper_active[row])
            lam = 0.0 if inactive else rhs[lam_pos[row]]
            # λ > 0: the upper bound pushes; λ < 0: the lower one. A multiplier that changes
            # sign by more than the bound width switches sides (the PDAS rule, unit weight).
            new_upper[row] = (
                (upper_active[row] and lam >= 0.0)
                or (inactive and z[row] > hi[row] + tolerance[row])
                or (lower_active[row] and lam > width[row])
            )
            new_lower[row] = (
                (lower_active[row] and lam <= 0.0)
                or (inactive and z[row] < lo[row] - tolerance[row])
                or (upper_active[row] and lam < -width[row])
            )
            same = same and new_upper[row] == upper_active[row]
            same = same and new_lower[row] == lower_active[row]
        if same:
            return eps, True
        lower_active, upper_active = new_lower, new_upper
    return np.empty(0), False


@kernel
def _banded_solve(lower: int, upper: int, ab: Array, b: Array) -> bool:
    """Solve the banded system in place, as LAPACK's dgbsv does (dgbtf2's LU with partial
    pivoting, unblocked at this bandwidth, then dgbtrs), operation for operation, so the same
    bits (test_pelvis.py checks them against scipy's gbsv): ``ab`` (N, 2·lower + upper + 1) is
    gbsv's band storage transposed (row j its column j, the top ``lower`` entries workspace),
    ``b`` (N,) becomes the solution. False for a singular matrix (gbsv's info > 0). LAPACK's
    own cost here is its per-column BLAS calls, four for each of the 4T columns."""
    n, width = ab.shape
    a = ab.ravel()
    kv = upper + lower
    pivots = np.empty(n, dtype=np.int64)
    for j in range(upper + 1, min(kv, n)):
        for i in range(kv - j, lower):
            a[j * width + i] = 0.0
    last = 0  # the last column the factorisation has touched
    singular = False
    for j in range(n):
        diagonal = j * width + kv
        if j + kv < n:
            for i in range(lower):
                a[(j + kv) * width + i] = 0.0
        below = min(lower, n - 1 - j)
        pivot = 0
        largest = abs(a[diagonal])
        for i in range(1, below + 1):
            if abs(a[diagonal + i]) > largest:
                largest = abs(a[diagonal + i])
                pivot = i
        pivots[j] = j + pivot
        if a[diagonal + pivot] == 0.0:
            singular = True
            continue
        last = max(last, min(j + upper + pivot, n - 1))
        if pivot != 0:
            for c in range(last - j + 1):
                entry = (j + c) * width + kv - c
                swapped = a[entry + pivot]
                a[entry + pivot] = a[entry]
                a[entry] = swapped
        if below > 0:
            reciprocal = 1.0 / a[diagonal]
            for i in range(1, below + 1):
                a[diagonal + i] = reciprocal * a[diagonal + i]
            for c in range(1, last - j + 1):
                entry = (j + c) * width + kv - c
                factor = -a[entry]
                for i in range(1, below + 1):
                    a[entry + i] = a[entry + i] + a[diagonal + i] * factor
    if singular:
        return False
    for j in range(n - 1):
        if pivots[j] != j:
            swapped = b[pivots[j]]
            b[pivots[j]] = b[j]
            b[j] = swapped
        factor = -b[j]
        for i in range(1, min(lower, n - 1 - j) + 1):
            b[j + i] = b[j + i] + a[j * width + kv + i] * factor
    for i in range(n - 1, -1, -1):
        b[i] = b[i] / a[i * width + kv]
        factor = -b[i]
        for c in range(1, min(i, kv) + 1):
            b[i - c] = b[i - c] + a[i * width + kv - c] * factor
    return True


@dataclass
class _IpmIterate:
    """One interior-point linearisation: the factorised normal matrix and the residuals."""

    qp: _Qp
    factor: Array  # Cholesky of H + AᵀDA (lower banded)
    e_matrix: Array  # (2, 2n) equality rows
    schur_vectors: Array  # (H + AᵀDA)⁻¹Eᵀ
    schur: Array  # E(H + AᵀDA)⁻¹Eᵀ, (2, 2)
    s_l: Array
    s_u: Array
    y_l: Array
    y_u: Array
    r_dual: Array
    r_lower: Array
    r_upper: Array
    r_eq: Array

    def direction(self, target_l: Array, target_u: Array) -> tuple[Array, ...]:
        """Newton step (dε, dν, ds_l, ds_u, dy_l, dy_u) to s∘y = target, residuals → 0."""
        d_l, d_u = self.y_l / self.s_l, self.y_u / self.s_u
        w_l = (target_l - self.s_l * self.y_l) / self.s_l
        w_u = (target_u - self.s_u * self.y_u) / self.s_u
        rhs = -self.r_dual + self.qp.at_times(w_l - d_l * self.r_lower - w_u - d_u * self.r_upper)
        base = cho_solve_banded((self.factor, True), rhs, check_finite=False)
        d_nu = np.linalg.solve(self.schur, self.e_matrix @ base + self.r_eq)
        d_eps = base - self.schur_vectors @ d_nu
        a_step = self.qp.a_times(d_eps)
        ds_l = a_step + self.r_lower
        ds_u = -self.r_upper - a_step
        return d_eps, d_nu, ds_l, ds_u, w_l - d_l * ds_l, w_u - d_u * ds_u

    def step_length(self, ds_l: Array, ds_u: Array, dy_l: Array, dy_u: Array) -> float:
        """Largest step in (0, 1] keeping slacks and duals non-negative."""
        x = np.concatenate([self.s_l, self.s_u, self.y_l, self.y_u])
        dx = np.concatenate([ds_l, ds_u, dy_l, dy_u])
        shrinking = dx < 0.0
        return min(1.0, float(np.min(-x[shrinking] / dx[shrinking], initial=np.inf)))


def _interior_point(qp: _Qp) -> tuple[Array, BoolArray, BoolArray] | None:
    """Mehrotra predictor-corrector on lo ≤ Aε ≤ hi, Eε = β with slacks s_l, s_u and duals
    y_l, y_u; the Newton systems are the banded normal equations H + Aᵀ(Y_l/S_l + Y_u/S_u)A
    (bandwidth 2, block-diagonal per axis) with the two equalities by a Schur complement.
    Returns ε and the active-set guess, or None without convergence. The guess uses Tapia's
    indicator (a constraint is active when its slack shrinks faster than its dual in the last
    step); it is scale-free, unlike "slack < dual", which misnamed hundreds of rows here."""
    n2 = 2 * qp.n
    h0, h1, h2 = qp.h
    # A row has ≤ 3 entries, so AᵀDA gets D_r·a_i·a_j for every pair of entries of a row.
    order = np.argsort(qp.a_rows, kind="stable")
    rows, cols, vals = qp.a_rows[order], qp.a_cols[order], qp.a_vals[order]
    first = np.concatenate([np.arange(len(rows))] + [np.arange(len(rows) - s) for s in (1, 2)])
    second = np.concatenate([np.arange(len(rows))] + [np.arange(s, len(rows)) for s in (1, 2)])
    same_row = rows[first] == rows[second]
    first, second = first[same_row], second[same_row]
    low_col = np.minimum(cols[first], cols[second])
    pair_row, pair_vv = rows[first], vals[first] * vals[second]
    pair_index = np.abs(cols[second] - cols[first]) * n2 + low_col
    e_cols = qp.e_cols()
    e_matrix = np.zeros((2, n2))
    e_matrix[0, e_cols[0]] = (-1.0, 1.0)
    e_matrix[1, e_cols[1]] = (-1.0, 1.0)

    def h_times(v: Array) -> Array:
        out = h0 * v
        out[:-1] += h1[:-1] * v[1:]
        out[1:] += h1[:-1] * v[:-1]
        out[:-2] += h2[:-2] * v[2:]
        out[2:] += h2[:-2] * v[:-2]
        return out

    eps = np.zeros(n2)
    z = qp.a_times(eps)
    spread = np.maximum(qp.hi - qp.lo, 1e-12)
    s_l = np.maximum(z - qp.lo, 0.1 * spread)
    s_u = np.maximum(qp.hi - z, 0.1 * spread)
    y_l = np.ones_like(s_l)
    y_u = np.ones_like(s_u)
    nu = np.zeros(2)
    m = 2 * len(s_l)
    row_scale = np.concatenate([qp.row_scale, qp.row_scale])
    previous: tuple[Array, Array, Array, Array] | None = None
    for _ in range(_IPM_ITERATIONS):
        z = qp.a_times(eps)
        r_lower = z - s_l - qp.lo
        r_upper = z + s_u - qp.hi
        pull = qp.at_times(y_l - y_u)
        r_dual = h_times(eps) + qp.g - pull + e_matrix.T @ nu
        r_eq = e_matrix @ eps - qp.beta
        mu = float(s_l @ y_l + s_u @ y_u) / m
        # In m: the rows' scale grows as 1/Δt², so a scaled residual would mean less at 2 ms.
        primal = float(np.max(np.abs(np.concatenate([r_lower, r_upper])) * row_scale))
        # The dual residual is judged relative to the constraint forces it balances, which
        # grow large when the ZMP rides a bound for long.
        dual = float(np.max(np.abs(r_dual))) / (1.0 + float(np.max(np.abs(pull))))
        # Close enough to name the active set; PDAS then finishes exactly.
        if mu < 1e-11 and primal < 1e-10 and dual < 1e-8 and previous is not None:
            p_sl, p_su, p_yl, p_yu = previous
            return eps, s_l / p_sl < y_l / p_yl, s_u / p_su < y_u / p_yu
        weights = (y_l / s_l + y_u / s_u)[pair_row] * pair_vv
        bands = np.bincount(pair_index, weights, 3 * n2).reshape(3, n2)
        bands[0] += h0
        bands[1, :-1] += h1[:-1]
        bands[2, :-2] += h2[:-2]
        try:
            factor = cholesky_banded(bands, lower=True, check_finite=False)
        except np.linalg.LinAlgError:
            return None
        schur_vectors = cho_solve_banded((factor, True), e_matrix.T, check_finite=False)
        it = _IpmIterate(
            qp,
            factor,
            e_matrix,
            schur_vectors,
            e_matrix @ schur_vectors,
            s_l,
            s_u,
            y_l,
            y_u,
            r_dual,
            r_lower,
            r_upper,
            r_eq,
        )
        zero = np.zeros_like(s_l)
        _, _, ds_l, ds_u, dy_l, dy_u = it.direction(zero, zero)
        alpha = it.step_length(ds_l, ds_u, dy_l, dy_u)
        gap_l = (s_l + alpha * ds_l) @ (y_l + alpha * dy_l)
        mu_affine = float(gap_l + (s_u + alpha * ds_u) @ (y_u + alpha * dy_u)) / m
        sigma_mu = (mu_affine / mu) ** 3 * mu  # Mehrotra's centring
        d_eps, d_nu, ds_l, ds_u, dy_l, dy_u = it.direction(
            sigma_mu - ds_l * dy_l, sigma_mu - ds_u * dy_u
        )
        alpha = 0.995 * it.step_length(ds_l, ds_u, dy_l, dy_u)
        eps = eps + alpha * d_eps
        nu = nu + alpha * d_nu
        previous = (s_l, s_u, y_l, y_u)
        s_l, s_u = s_l + alpha * ds_l, s_u + alpha * ds_u
        y_l, y_u = y_l + alpha * dy_l, y_u + alpha * dy_u
    return None


def _raise_infeasible(qp: _Qp, dt: float) -> None:
    """Raise InfeasiblePelvisPlan if no ε meets the bounds: per axis, an LP minimises the
    worst violation t (lo − t ≤ Aε ≤ hi + t, in m) subject to the end-at-rest equality."""
    t_count, n = qp.samples, qp.n
    for axis, name in enumerate("xy"):
        rows = slice(axis * t_count, (axis + 1) * t_count)
        chosen = (qp.a_rows >= axis * t_count) & (qp.a_rows < (axis + 1) * t_count)
        a = sparse.csr_matrix(
            (
                qp.a_vals[chosen] * qp.row_scale[qp.a_rows[chosen]],
                (qp.a_rows[chosen] - axis * t_count, qp.a_cols[chosen] - axis * n),
            ),
            shape=(t_count, n),
        )
        ones = sparse.csr_matrix(np.ones((t_count, 1)))
        lo = qp.lo[rows] * qp.row_scale[rows]
        hi = qp.hi[rows] * qp.row_scale[rows]
        a_ub = sparse.vstack([sparse.hstack([a, -ones]), sparse.hstack([-a, -ones])])
        a_eq = np.zeros((1, n + 1))
        a_eq[0, n - 2], a_eq[0, n - 1] = -1.0, 1.0
        cost = np.zeros(n + 1)
        cost[-1] = 1.0
        result = linprog(
            cost,
            A_ub=a_ub.tocsr(),
            b_ub=np.concatenate([hi, -lo]),
            A_eq=a_eq,
            b_eq=qp.beta[axis : axis + 1],
            bounds=(None, None),
            method="highs",
        )
        if result.status != 0:
            raise RuntimeError(f"feasibility LP for the {name} axis failed: {result.message}")
        least = float(result.x[-1])
        if least > FEASIBILITY_TOLERANCE:
            z = a @ result.x[:n]
            violation = np.maximum(z - hi, lo - z)
            worst = int(np.argmax(violation))
            raise InfeasiblePelvisPlan(
                "the ZMP bounds cannot be met from the current state with the kick ending at rest",
                name,
                worst,
                worst * dt,
                least,
            )
