"""Per-sample readings of the paper's eq. 8-9 that stay bounded.

The paper picks the pelvis sample by sample: given x_P(t−Δt), x_P(t−2Δt), eq. 8 is the band of
x_P(t) that keeps the eq. 5 ZMP inside the eq. 6 bounds, and eq. 9 takes its middle. Run
forward from the current state (method ``paper``, :mod:`dmp_kick.core.pelvis`), that drives the
inverted pendulum in its unstable direction: any mismatch between the state and the pelvis the
ZMP reference needs grows by e^(ωT) (~1e6 over a 2.3 s kick; every grid ball refused). The
readings here keep the per-sample rule, ``x_P(t)`` = one point of its eq. 8 band given the
plan's own two previous samples, at every sample of the kick, and choose the one thing eq. 9
leaves free, the start, so that the unstable mode is never excited.

Form of eq. 7-8 used. The pelvis gain k1 multiplies ẍ_P as eq. 5 has it (the printed eq. 8
drops it; ``paper`` keeps the print), and the ZMP is the planner's central difference, the one
every reported ZMP and the QP use: x_P(t) = x_{k+1} is chosen from ZMP_k ∈ [x⁻_k, x⁺_k] with::

    ZMP_k = kp·x_k + ke·x_E,k + k0 − (l/g)·(kp·(x_{k+1} − 2x_k + x_{k−1})/Δt² + ke·ẍ_E,k)

the same three pelvis samples as eq. 7, with the foot, kp·x_P and the bounds taken at t − Δt
(kp, ke, k0 = k1, k2, k0 for x and k3, k4, k5 for y). Writing z_k for the ZMP chosen in the
band, eq. 9 becomes the recursion ``x_{k+1} = β·x_k − x_{k−1} + f_k``, β = 2 + 1/c,
c = l/(gΔt²), f_k = (known_k − z_k)/(kp·c) (``_Axis``). Its homogeneous roots are r = e^(ωΔt)
and 1/r with cosh(ωΔt) = 1 + gΔt²/(2l), ω ≈ √(g/l) ≈ 6.1/s: one mode grows forward, the other
backward.

Readings (all per sample; the target is what eq. 9's midpoint becomes):

* ``paper-backward``: z_k = (x⁻_k + x⁺_k)/2, eq. 9 itself, after the weight shift. In the weight
  shift (samples 0 .. s−1, the bounds as at the start; s: :func:`join_samples`, the kicking
  foot lifts) z_k = target_k + λ·room_k, room_k the distance from the target to the upper
  (λ > 0) or lower (λ < 0) bound, so |λ| ≤ 1 keeps the ZMP inside. The pelvis leaves the
  current state (x_0, v_0) by eq. 9 through the shift; after it, the recursion is split into
  its modes: y_k = x_{k+1} − x_k/r obeys y_k = r·y_{k−1} + f_k, which runs BACKWARD contracting,
  y_{k−1} = (y_k − f_k)/r, from the end at rest (x_{T−1} = x_{T−2} = X, so y_{T−2} = (1 − 1/r)X);
  then x_{k+1} = x_k/r + y_k runs forward, contracting too. λ and X are one 2×2 solve per axis:
  the shift's y_{s−1} equals the backward one, and the forward x_{T−2} equals X. The result
  satisfies eq. 9 at every sample after the shift, starts in the current state and ends at
  rest. Stability: every recursion contracts by 1/r per step in the direction it runs, except
  the forward run through the shift (s samples, its rounding grows by r^s ≈ e^(ω·0.6 s) ≈ 40,
  harmless); a start error is absorbed by λ (1 µm of start position leaves 2.1 nm at the end,
  1 µm/s of start velocity moves the pelvis by 0.12 µm at most, test_pelvis.py). Any kick
  length and Δt: an 8 s kick plans like a 1.5 s one.
* ``paper-start``: the same equations with eq. 9 run forward over the whole kick, the paper's
  own loop, from the free start λ: the end rate x_{T−1} − x_{T−2} is affine in λ (two forward
  runs give it), one linear solve per axis zeroes it, which is exactly cancelling the unstable
  mode; then eq. 9 runs once more with that λ. Same plan as ``paper-backward`` in exact
  arithmetic (to 1e-10 m on a 1.5 s kick), but the forward recursion amplifies its own rounding
  by e^(ω(T−s)): fine for kicks of a few seconds, kilometres off on an 8 s kick (the ZMP check
  of ``plan_pelvis`` then refuses it; test_pelvis.py pins both).
* ``paper-nearest``: the point of the eq. 8 band nearest the demonstrated pattern. Evaluated
  along the pattern (its own previous samples), that point is the pattern itself where its ZMP
  is inside the bounds and the one putting the ZMP on the nearer bound where it is not, so the
  target is z_k = clip(ZMP_pattern,k, x⁻_k, x⁺_k), fixed before the recursion runs; eq. 9 with
  it, started as ``paper-backward``. Where the demonstration's ZMP is inside, the pelvis
  follows the demonstration up to the decaying start transient; where it is not, the ZMP rides
  the bound and the backward part makes the pelvis lean early, just enough.

Measured by ``make eval`` (docs/EVALUATION.md at 4ed8527: the 50 grid balls, the 1.47 s power
kick asked for 2 m): the midpoint target ignores the demonstration and centres the COM over the
support sole, far from the demonstrated pelvis, and ``paper-start`` and ``paper-backward`` are
refused on all 50 (the kicking leg's reach, or its ankle roll 0.05-0.07 rad past its limit).
``paper-nearest`` plans all 50 with the model ZMP inside the bounds, its pelvis within 23.8 mm of
the pattern (median RMS 10.0 mm; ``qp`` 4.7 and 13.8 mm), and kicks 50/50 successfully; it is
the reading docs/EVALUATION.md shows in its own Fig. 2. Its pelvis trails the pattern at the
strike more than ``qp``'s (8.8 mm at (0.1945, −0.0353)), so the kicking leg is more extended
there: from the two farthest balls (x 0.195 m) the knee would need 6.97-6.99 rad/s of its 6.96,
and the planner strikes 1-2 % slower instead (``PlanOptions.joint_speed_slack``; the balls
rolled 1.98 and 1.92 m). Pinned to the demonstration's ZMP where that is inside the bounds, the
pelvis's deviation from the pattern evolves as the free pendulum and can only grow towards the
phases where the ZMP rides a bound; ``qp`` uses the band's room before them. Asked for the
largest distance ``qp`` serves, it is refused on 22 of the 50 balls (the knee's speed or the
ankle roll's limit at the fastest strikes).

Tried and dropped (test_pelvis.py::test_dropped_readings_diverge measures them on a 1.5 s kick):

* Eq. 9 run backward from the rest end state as a second-order recursion: time-reversed, the
  pendulum is unstable again (the root 1/r becomes the growing one), a 1 µm end error grows
  ×5824 by the start, and the plan misses the current state by 210 m (3 km on the grid's kick).
  Only the divergent part may run backward, as ``paper-backward`` does.
* The point of the band nearest the demonstration given the plan's OWN past, forward, with no
  start choice: where the demonstrated ZMP leaves the bounds the ZMP rides a bound, but moving
  the COM back needs the ZMP pushed forward first, past the very bound it rides (the
  pendulum's non-minimum phase), so the error's divergent part grows: y ends 3.7 m away (54 m
  on the grid's kick). A per-sample rule needs the horizon through its start, not its past.
* The free start as the first pelvis sample alone (no weight shift) needs 10 times the ZMP's
  room; as the discrete instant the pelvis starts to move it cannot zero a continuous mode
  amplitude (the best instant still runs 5.4 m away). The weight-shift offset λ is the smallest
  free start that works.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from dmp_kick.core.cart_table import ComModel

Array = NDArray[np.float64]

Reading = Literal["paper-start", "paper-backward", "paper-nearest"]
READINGS: tuple[Reading, ...] = ("paper-start", "paper-backward", "paper-nearest")


@dataclass(frozen=True)
class ReadingStart:
    """How a reading left the current state: the weight shift is samples ``0 .. join_samples-1``
    and ``offsets`` the start offset λ of x and y, as a fraction of the ZMP's room towards the
    bound it moves to (|λ| ≤ 1 keeps the ZMP inside; nan: no room in the needed direction)."""

    join_samples: int
    offsets: tuple[float, float]


@dataclass(frozen=True)
class _Axis:
    """Eq. 5 on one axis in the planner's central difference, per sample k::

        ZMP_k = kp·((1 + 2c)·x_k − c·(x_{k+1} + x_{k−1})) + known_k,   c = l/(gΔt²)

    so ZMP_k = z_k names the next sample: x_{k+1} = β·x_k − x_{k−1} + f_k with β = 2 + 1/c and
    f_k = (known_k − z_k)/(kp·c). At k = 0 the ghost x_{−1} = x_1 − 2Δt·v_0 carries the current
    velocity: x_1 = ((1 + 2c)·x_0 + 2cΔt·v_0 + c·f_0)/(2c)."""

    c: float
    kp: float
    known: Array  # (T,) ke·x_E − (l/g)·ke·ẍ_E + offset
    dt: float

    @property
    def root(self) -> float:
        """The unstable root r = e^{ωΔt} > 1 of r + 1/r = β (cosh ωΔt = 1 + gΔt²/(2l))."""
        return 1.0 + 0.5 / self.c + math.sqrt(1.0 / self.c + 0.25 / self.c**2)

    def forcing(self, zmp: Array) -> Array:
        return (self.known - zmp) / (self.kp * self.c)

    def forward(self, forcing: Array, stop: int, x0: float, v0: float) -> Array:
        """x_0 .. x_stop by the recursion from (x0, v0), with f_0 .. f_{stop−1}."""
        c, beta = self.c, 2.0 + 1.0 / self.c
        f = forcing.tolist()
        x = [x0, ((1.0 + 2.0 * c) * x0 + 2.0 * c * self.dt * v0 + c * f[0]) / (2.0 * c)]
        for k in range(1, stop):
            x.append(beta * x[k] - x[k - 1] + f[k])
        return np.array(x[: stop + 1])


def join_samples(lower: Array, upper: Array) -> int:
    """Samples of the weight shift: up to the first sample whose eq. 6 bounds differ from the
    start's (the kicking foot lifts, or its double-support box starts to blend), within
    [1, T − 2] so that both the start and the rest of the kick have a sample."""
    changed = np.flatnonzero(np.any(lower != lower[0], axis=1) | np.any(upper != upper[0], axis=1))
    first = int(changed[0]) if len(changed) else len(lower)
    return min(max(first, 1), len(lower) - 2)


def reading_pelvis(
    reading: Reading,
    dt: float,
    foot: Array,
    foot_acc: Array,
    pattern_zmp: Array,
    model: ComModel,
    lower: Array,
    upper: Array,
    start_position: Array,
    start_velocity: Array,
) -> tuple[Array, ReadingStart]:
    """Pelvis x, y (T,2) of one reading (see the module docstring) and how it started.

    ``foot``/``foot_acc`` (T,≥2): E and ẍ_E; ``pattern_zmp`` (T,2): the eq. 5 ZMP of the
    demonstrated pelvis pattern (what method ``none`` replays); ``lower``/``upper`` (T,2): the
    eq. 6 bounds; ``start_position``/``start_velocity`` (2,): the current pelvis x, y state.
    The caller checks the result against the bounds (|λ| > 1 leaves them in the weight shift).
    """
    if reading not in READINGS:
        raise ValueError(f"unknown reading {reading!r}; choose one of {', '.join(READINGS)}")
    samples = len(foot)
    join = join_samples(lower, upper)
    c = model.l / (model.gravity * dt**2)
    xy = np.empty((samples, 2))
    offsets = []
    for axis, (kp, ke, offset) in enumerate(model.axis_terms):
        known = ke * foot[:, axis] - (model.l / model.gravity) * ke * foot_acc[:, axis] + offset
        recursion = _Axis(c, kp, known, dt)
        lo, hi = lower[:, axis], upper[:, axis]
        if reading == "paper-nearest":
            target = np.clip(pattern_zmp[:, axis], lo, hi)
        else:
            target = 0.5 * (lo + hi)
        in_join = np.arange(samples) < join
        # ZMP = target + λ·room in the weight shift: λ > 0 towards the upper bound, λ < 0
        # towards the lower one; |λ| = 1 reaches the bound.
        rooms = (np.where(in_join, hi - target, 0.0), np.where(in_join, target - lo, 0.0))
        state = (float(start_position[axis]), float(start_velocity[axis]))
        if reading == "paper-start":
            xy[:, axis], lam = _shoot(recursion, target, rooms, *state)
        else:
            xy[:, axis], lam = _split(recursion, target, rooms, join, *state)
        offsets.append(lam)
    return xy, ReadingStart(join, (offsets[0], offsets[1]))


def _branch(solutions: tuple[float, float]) -> int | None:
    """Which of the two λ (for the upward, then the downward room) has its branch's sign."""
    up, down = solutions
    if math.isfinite(up) and up >= 0.0:
        return 0
    if math.isfinite(down) and down <= 0.0:
        return 1
    return None


def _shoot(
    recursion: _Axis, target: Array, rooms: tuple[Array, Array], x0: float, v0: float
) -> tuple[Array, float]:
    """paper-start: eq. 9 run forward over the whole kick; λ from the end at rest, by linearity
    (the end rate x_{T−1} − x_{T−2} is affine in λ), then eq. 9 once more with that λ."""
    last = len(target) - 1
    forcing = recursion.forcing(target)
    base = recursion.forward(forcing, last, x0, v0)
    scale = recursion.kp * recursion.c
    solutions = []
    for room in rooms:
        response = recursion.forward(-room / scale, last, 0.0, 0.0)
        gain = response[-1] - response[-2]
        with np.errstate(divide="ignore", invalid="ignore"):
            solutions.append(float(-(base[-1] - base[-2]) / gain))
    branch = _branch((solutions[0], solutions[1]))
    if branch is None:
        return np.full(len(target), np.nan), math.nan
    lam = solutions[branch]
    return recursion.forward(forcing - lam * rooms[branch] / scale, last, x0, v0), lam


def _split(
    recursion: _Axis, target: Array, rooms: tuple[Array, Array], join: int, x0: float, v0: float
) -> tuple[Array, float]:
    """paper-backward (and paper-nearest): the divergent part y_k = x_{k+1} − x_k/r run backward
    from the end at rest, the convergent part x_{k+1} = x_k/r + y_k forward; (λ, X) from one
    2×2 solve. Every recursion here contracts by 1/r per step in the direction it runs, except
    the short forward run over the weight shift."""
    samples = len(target)
    q = 1.0 / recursion.root
    forcing = recursion.forcing(target)
    scale = recursion.kp * recursion.c
    # Backward: y_{k−1} = q·(y_k − f_k) for k = T−2 .. join, from y_{T−2} = (1 − q)·X, kept as
    # y = y_free + X·y_end.
    y_free = np.zeros(samples - 1)
    y_end = np.zeros(samples - 1)
    y_end[-1] = 1.0 - q
    f = forcing.tolist()
    free, end = 0.0, 1.0 - q
    for k in range(samples - 2, join - 1, -1):
        free, end = q * (free - f[k]), q * end
        y_free[k - 1], y_end[k - 1] = free, end
    join_free = recursion.forward(forcing, join, x0, v0)
    candidates = []
    for room in rooms:
        join_unit = recursion.forward(-room / scale, join, 0.0, 0.0)
        # Forward from x_join = join_free + λ·join_unit: x_{T−2} = a_free + λ·a_lam + X·a_end.
        a_free, a_lam, a_end = join_free[-1], join_unit[-1], 0.0
        for k in range(join, samples - 2):
            a_free, a_lam, a_end = q * a_free + y_free[k], q * a_lam, q * a_end + y_end[k]
        # y_{join−1} of the join equals the backward one, and x_{T−2} = X (so x_{T−1} = X too).
        matrix = np.array(
            [[join_unit[-1] - q * join_unit[-2], -y_end[join - 1]], [a_lam, a_end - 1.0]]
        )
        rhs = np.array([y_free[join - 1] - (join_free[-1] - q * join_free[-2]), -a_free])
        try:
            lam, end_position = np.linalg.solve(matrix, rhs)
        except np.linalg.LinAlgError:  # no room in this direction
            lam, end_position = math.nan, math.nan
        candidates.append((float(lam), float(end_position), join_unit))
    branch = _branch((candidates[0][0], candidates[1][0]))
    if branch is None:
        return np.full(samples, np.nan), math.nan
    lam, end_position, join_unit = candidates[branch]
    joined = join_free + lam * join_unit
    x = np.empty(samples)
    x[: join + 1] = joined
    y = (y_free + end_position * y_end).tolist()
    value = float(x[join])
    for k in range(join, samples - 1):
        value = q * value + y[k]
        x[k + 1] = value
    return x, lam
