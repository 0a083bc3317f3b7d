"""Pastor/Park dynamic movement primitive: fit, exact-phase RK4 rollout, stepping, serialisation.

Transformation and canonical systems (paper eq. 1, with the K(g − x0)s term entering with a
minus sign as in Pastor et al. 2009) and forcing term (eq. 2, see ``basis.py``):

    τ v̇ = K(g − x) − D v − K(g − x0) s + K f(s),    τ ẋ = v,    τ ṡ = −α s.

Paper symbols and the names used in code: τ ``duration``, K ``stiffness``, D ``damping``,
α ``phase_decay``, x0 ``start``, g ``goal``, s ``phase``, w_i ``weights``, b_i / a_i
``centers`` / ``widths``. f is *not* multiplied by (g − x0), so a dimension whose goal equals its
start keeps its shape and nothing is divided by g − x0. Positions are in metres; the state
velocity v = τ ẋ is internal, the API reports physical ẋ (m/s) and ẍ (m/s²).

Integration. With s(t) = exp(−α t/τ) in closed form the system is linear with constant
coefficients, ż = A z + (0, q(t)), z = (x, v), driven by the known input

    q(t) = K (g − (g − x0) s(t) + f(s(t))) / τ.

One classic RK4 step of size h is therefore exactly z_{k+1} = M z_k + c₀ q(t_k) + c_½ q(t_k + h/2)
+ c₁ q(t_k + h) with constant M, c (polynomials in hA), the phase being evaluated at the true
stage times. On a uniform grid all inputs are evaluated at once and the recurrence runs as the
equivalent second-order IIR filter (``scipy.signal.lfilter``); ``DMPStepper`` takes the same
step one at a time (with a goal that may change) and agrees with the rollout to rounding.

After t = τ the forcing term decays like s from its value at the end of the demonstration
(``basis.py``), so the rollout settles at g without the extrapolation drift of plain normalised
Gaussians; what remains is the demonstration's own end state (a strike that ends with speed
follows through and returns).

Contact velocity (a strike that must meet the ball at a given velocity ġ). The goal moves
during the last share w (``goal_velocity_window``, 0 < w ≤ 1) of the movement, T = w τ:

    g_m(t) = g + ġ T Q((t − τ + T)/T),    Q(u) = −u³(1 − u)(4 − 3u)  for 0 ≤ u ≤ 1, 0 outside,
    τ v̇ = K(g_m − x) − D(v − τ ġ_m) − K(g − x0) s + K f(s) + τ² g̈_m.

Q is the quintic with Q = Q' = Q'' = 0 at u = 0 and Q(1) = 0, Q'(1) = 1, Q''(1) = 0: the goal
stays where the paper's fixed goal is until the window opens, swings back by at most 0.16 T ġ
and arrives at g with velocity ġ and no acceleration. A window shorter than the movement keeps
the demonstrated path (a kick's lift and back-swing) where it was and changes only its last
part, the swing through the ball: with w = 1 a strike of 0.8 s asked for 0.15 m/s more vertical
speed lifts its back-swing by 2 cm. This is the Mülling et al. 2013
moving goal (the form of B-Human's DmpKickEngine, Böckmann & Laue 2016), which joins the start
state to the goal state by one 5th-order polynomial, split in two: its position part is
replaced by the paper's fixed goal with the −K(g − x0)s term, and only its velocity part
ġ τ Q(t/τ) is kept. That is why it was chosen over the two published forms:
(1) ġ = 0 is the paper's eq. 1 exactly, term for term, so every fixed-goal result holds;
(2) Kober et al. 2010's linear moving goal g + ġ(t − τ) starts the goal ġτ behind the foot
(0.5 m for a 1 m/s, 0.5 s strike) and drags the foot back with it, where Q's bounded swing
does not; (3) the extra drive is ġ·h(t) with a known h, so the system stays linear with
constant coefficients and keeps the exact RK4 integration, and x(τ), ẋ(τ) stay affine in
(g, ġ): ``goal_for_contact`` meets a contact position AND velocity exactly with one solve.
In the drive below the moving goal adds ġ (K w Q + D Q' + Q''/w), evaluated at the stage times.
A DMP fitted with ``moving_goal=True`` learns its forcing term with ġ = the demonstration's
final velocity (``goal_velocity``) and its window; one fitted without it has ``goal_velocity``
= 0.

A contact speed far from the demonstrated one is more than the moving goal should carry: the
forcing term still drives the demonstrated swing, and the goal would have to brake or push it
hard within its window (a power swing asked for 0.8 of its speed needed 1.4–1.5 times the
joints' speed limits). As in B-Human's DmpKickEngine (Böckmann & Laue 2016), every method that
integrates takes a per-dimension ``forcing_scale`` η, f → η f, which scales the demonstrated
shape along a dimension (η = new contact speed / demonstrated one in the kick's direction: a
softer kick swings back less and forward slower); the moving goal then makes the contact exact.
η = 1 everywhere is the fitted DMP.

η f alone would not leave the rest of the movement alone: in the paper's form the spring pulls
from the start towards the goal over the whole movement and the forcing term holds the
demonstrated path against it, so a smaller f lets the foot creep towards the contact from the
first instant (a 0.7 m/s kick lifted its foot during the weight shift). With g = x0 + η (g_d − x0)
and η f the rollout is exactly the demonstration scaled about its start, x0 + η (x_d − x0);
the contact is then met by moving the goal only inside the window, by a shift Δ as well as the
velocity ġ,

    g_m(t) = g + Δ P(u) + ġ T Q(u),    P(u) = u³(10 − 15u + 6u²),

P rising from 0 to 1 with zero slope and curvature at both ends; ``goal_for_contact`` with a
given ``goal`` solves (Δ, ġ) exactly, as it solves (g, ġ) without one. The shift's drive is
Δ (K P + D P'/w + P''/w²) / τ.
"""

import math
from collections.abc import Mapping
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import make_interp_spline, make_splrep
from scipy.signal import lfilter

from dmp_kick.core.basis import DEFAULT_OVERLAP, DEFAULT_PHASE_DECAY, PhaseBasis

DEFAULT_STIFFNESS = 156.25
"""K; with D = 25 the spring-damper is critically damped (D² = 4K)."""

DEFAULT_DAMPING = 25.0
"""D."""

DEFAULT_N_BASES = 50

FORMAT_VERSION = 2
"""Version of the ``to_dict`` layout (2 added ``goal_velocity``); ``from_dict`` also reads 1,
whose DMPs all had the fixed goal (``goal_velocity`` 0), and rejects any other."""

_SPLINE_DEGREE = 5
"""Quintic splines keep the estimated acceleration smooth (C³) and exact for smooth data."""

_UNIFORM_RTOL = 1e-12
"""Given sample times whose steps agree to this are integrated on the fast uniform path."""

_GRID_RTOL = 1e-9
"""Tolerance for "end time is a multiple of dt" and "τ is one of the given times"."""

_GAINS_KEPT = 8
"""Stage grids whose moving-goal and shift gains a DMP keeps (the oldest goes first)."""

_DICT_KEYS = (
    "format_version",
    "n_dims",
    "n_bases",
    "stiffness",
    "damping",
    "phase_decay",
    "overlap",
    "duration",
    "start",
    "goal",
    "initial_velocity",
    "final_velocity",
    "goal_velocity",
    "goal_velocity_window",
    "weights",
    "regularization",
    "smoothing",
)


class Trajectory(NamedTuple):
    """Sampled DMP output: times (n,), position/velocity/acceleration (n, n_dims), SI units."""

    times: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


class ContactGoal(NamedTuple):
    """The moving goal of a strike (``DMP.goal_for_contact``): g, shift Δ, velocity ġ (m, m/s)."""

    goal: np.ndarray
    goal_shift: np.ndarray
    goal_velocity: np.ndarray


class DMPState(NamedTuple):
    """State of a ``DMPStepper`` after a step: time (s), position, velocity, acceleration."""

    time: float
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


class DMP:
    """A fitted (or hand-made) multi-dimensional DMP sharing one phase.

    Parameters
    ----------
    weights
        Forcing-term weights w, shape (n_dims, n_bases), in metres (movement_primitives'
        weights are ``stiffness`` times these).
    duration
        τ, the demonstrated duration (s).
    start, goal
        x0 and g of the demonstration (m), shape (n_dims,).
    initial_velocity, final_velocity
        Demonstrated ẋ at t = 0 and t = τ (m/s); zero if omitted. The initial one is the default
        start velocity of rollouts; the final one is informational (the fit reproduces it).
    goal_velocity
        ġ of the moving goal the forcing term was fitted with (m/s, module docstring); zero
        (the paper's fixed goal) if omitted. The default goal velocity of rollouts.
    goal_velocity_window
        w, the share of the movement at whose end the goal moves (module docstring).
    stiffness, damping, phase_decay, overlap
        K, D, α and the basis overlap.
    regularization, smoothing
        The fit settings that produced the weights, kept for provenance.
    """

    def __init__(
        self,
        weights: ArrayLike,
        *,
        duration: float,
        start: ArrayLike,
        goal: ArrayLike,
        initial_velocity: ArrayLike | None = None,
        final_velocity: ArrayLike | None = None,
        goal_velocity: ArrayLike | None = None,
        goal_velocity_window: float = 1.0,
        stiffness: float = DEFAULT_STIFFNESS,
        damping: float = DEFAULT_DAMPING,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
        regularization: float = 0.0,
        smoothing: float = 0.0,
    ) -> None:
        w = _finite_array("weights", weights)
        if w.ndim != 2:
            raise ValueError(f"weights must have shape (n_dims, n_bases), got {w.shape}")
        n_dims = w.shape[0]
        if n_dims < 1:
            raise ValueError("weights must have at least one dimension (row)")
        self.basis = PhaseBasis(w.shape[1], phase_decay, overlap)
        self.weights = w
        self.duration = _positive("duration", duration)
        self.stiffness = _positive("stiffness", stiffness)
        self.damping = _positive("damping", damping)
        self.start = _vector("start", start, n_dims)
        self.goal = _vector("goal", goal, n_dims)
        zeros = np.zeros(n_dims)
        self.initial_velocity = _vector(
            "initial_velocity", zeros if initial_velocity is None else initial_velocity, n_dims
        )
        self.final_velocity = _vector(
            "final_velocity", zeros if final_velocity is None else final_velocity, n_dims
        )
        self.goal_velocity = _vector(
            "goal_velocity", zeros if goal_velocity is None else goal_velocity, n_dims
        )
        self.goal_velocity_window = _window(goal_velocity_window)
        self.regularization = _non_negative("regularization", regularization)
        self.smoothing = _non_negative("smoothing", smoothing)
        self._kept_gains: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}

    @property
    def n_dims(self) -> int:
        return int(self.weights.shape[0])

    @property
    def n_bases(self) -> int:
        return self.basis.n_bases

    @property
    def phase_decay(self) -> float:
        return self.basis.phase_decay

    @property
    def overlap(self) -> float:
        return self.basis.overlap

    @classmethod
    def fit(
        cls,
        times: ArrayLike,
        positions: ArrayLike,
        *,
        velocities: ArrayLike | None = None,
        accelerations: ArrayLike | None = None,
        n_bases: int = DEFAULT_N_BASES,
        regularization: float = 0.0,
        smoothing: float = 0.0,
        stiffness: float = DEFAULT_STIFFNESS,
        damping: float = DEFAULT_DAMPING,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
        moving_goal: bool = False,
        goal_velocity_window: float = 1.0,
    ) -> "DMP":
        """Fit to one demonstration; see ``DemoFitter`` (reuse one to fit many at fixed times)."""
        fitter = DemoFitter(
            times,
            n_bases=n_bases,
            regularization=regularization,
            smoothing=smoothing,
            stiffness=stiffness,
            damping=damping,
            phase_decay=phase_decay,
            overlap=overlap,
        )
        return fitter.fit(
            positions,
            velocities=velocities,
            accelerations=accelerations,
            moving_goal=moving_goal,
            goal_velocity_window=goal_velocity_window,
        )

    def forcing(self, phase: ArrayLike) -> np.ndarray:
        """f(s), shape (n_phases, n_dims)."""
        return self.basis.forcing(phase, self.weights)

    def rollout(
        self,
        *,
        dt: float | None = None,
        times: ArrayLike | None = None,
        end_time: float | None = None,
        start: ArrayLike | None = None,
        goal: ArrayLike | None = None,
        duration: float | None = None,
        initial_velocity: ArrayLike | None = None,
        goal_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
        goal_shift: ArrayLike | None = None,
    ) -> Trajectory:
        """Integrate with RK4 from t = 0, one step per output interval.

        Give either ``dt`` (uniform grid t_k = k·dt up to the first grid time ≥ ``end_time``,
        default the duration; 1.0 s at 0.002 s gives exactly 501 samples) or ``times``
        (strictly increasing, starting at 0; non-uniform allowed). ``start``, ``goal``,
        ``duration`` (τ), ``initial_velocity`` and ``goal_velocity`` (m/s) default to the
        demonstration's; the default velocities are the demonstrated ones rescaled by the
        duration change, so a rollout with duration τ/c is exactly the demonstration-time
        rollout compressed by c.
        """
        x0, g, tau, v0, gv = self._resolve(start, goal, duration, initial_velocity, goal_velocity)
        scale = self._scale(forcing_scale)
        grid, steps = _grid(dt, times, end_time, tau)
        stages = _stage_times(grid, steps)
        shift = self._shift(goal_shift)
        drive = self._drive(
            self.basis.phase(stages, tau),
            stages,
            g,
            gv,
            x0,
            tau,
            scale,
            shift,
            self._grid_gains(stages, tau),
        )
        contact = np.flatnonzero(np.abs(grid - tau) <= _GRID_RTOL * tau)
        if not np.any(gv) or contact.size == 0 or contact[0] == grid.size - 1:
            x, v = _integrate(drive, steps, x0, v0, tau, self.stiffness, self.damping)
        else:
            # The moving goal stops at τ (its velocity steps from ġ to 0), so a step starting
            # there sees the drive's right limit: integrate up to τ, then on from there.
            k = int(contact[0])
            before, after = (steps, steps) if np.isscalar(steps) else (steps[:k], steps[k:])
            x1, v1 = _integrate(
                drive[: 2 * k + 1], before, x0, v0, tau, self.stiffness, self.damping
            )
            right = drive[2 * k :].copy()
            right[0] -= self.damping * gv  # K w Q(1) + D Q'(1) + Q''(1)/w = D
            x2, v2 = _integrate(right, after, x1[-1], v1[-1], tau, self.stiffness, self.damping)
            x, v = np.vstack([x1, x2[1:]]), np.vstack([v1, v2[1:]])
        acceleration = self._acceleration(drive[::2], x, v, tau)
        return Trajectory(grid, x, v / tau, acceleration)

    def goal_for_endpoint(
        self,
        target: ArrayLike,
        *,
        dt: float | None = None,
        times: ArrayLike | None = None,
        start: ArrayLike | None = None,
        duration: float | None = None,
        initial_velocity: ArrayLike | None = None,
        goal_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
    ) -> np.ndarray:
        """Goal g for which ``rollout`` with the same arguments passes through ``target`` at τ.

        The RK4 solution is affine in g, x(τ) = x(τ)|_{g=0} + S g with one scalar S (the unit-goal
        response of the forcing-free system), so g follows from one integration of n_dims + 1
        columns. τ must lie on the grid: a multiple of ``dt``, or one of ``times``.
        """
        x0, _, tau, v0, gv = self._resolve(start, None, duration, initial_velocity, goal_velocity)
        wanted = _vector("target", target, self.n_dims)
        scale = self._scale(forcing_scale)
        free, responses = self._unit_responses(dt, times, x0, v0, gv, tau, scale)
        return (wanted - free[0]) / responses[0, 0]

    def goal_for_contact(
        self,
        position: ArrayLike,
        velocity: ArrayLike,
        *,
        dt: float | None = None,
        times: ArrayLike | None = None,
        start: ArrayLike | None = None,
        duration: float | None = None,
        initial_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
        goal: ArrayLike | None = None,
    ) -> ContactGoal:
        """The moving goal for which ``rollout`` passes ``position`` at t = τ with ``velocity``
        (m/s): the strike meets the ball where and how it is asked.

        Without ``goal``, the goal g and velocity ġ (shift Δ = 0); with ``goal``, that g is
        kept and the window's shift Δ and ġ are solved (module docstring). x(τ) and ẋ(τ) of the
        RK4 solution are affine in each pair with the same 2 × 2 matrix in every dimension (the
        unit responses of the forcing-free system), so one integration of n_dims + 3 columns
        and a 2 × 2 solve per dimension give both, exactly. τ must lie on the grid, as for
        ``goal_for_endpoint``.
        """
        x0, _, tau, v0, _ = self._resolve(start, None, duration, initial_velocity, None)
        wanted = np.stack(
            [
                _vector("position", position, self.n_dims),
                tau * _vector("velocity", velocity, self.n_dims),
            ]
        )
        free, responses = self._unit_responses(
            dt, times, x0, v0, np.zeros(self.n_dims), tau, self._scale(forcing_scale)
        )
        goal_response, velocity_response, shift_response = responses.T
        if goal is None:
            response = np.column_stack([goal_response, velocity_response])
            fixed, goal_velocity = np.linalg.solve(response, wanted - free)
            return ContactGoal(fixed, np.zeros(self.n_dims), goal_velocity)
        fixed = _vector("goal", goal, self.n_dims)
        response = np.column_stack([shift_response, velocity_response])
        shift, goal_velocity = np.linalg.solve(
            response, wanted - free - np.outer(goal_response, fixed)
        )
        return ContactGoal(fixed, shift, goal_velocity)

    def _unit_responses(
        self,
        dt: float | None,
        times: ArrayLike | None,
        x0: np.ndarray,
        v0: np.ndarray,
        goal_velocity: np.ndarray,
        tau: float,
        scale: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """State (x, v = τ ẋ) at t = τ of the rollout with g = 0 and the given ġ, (2, n_dims),
        and (2, 3) of the forcing-free responses from rest at 0 to a unit goal, goal velocity
        and goal shift (columns)."""
        grid, steps = _grid(dt, times, tau if dt is not None else None, tau)
        hits = np.flatnonzero(np.abs(grid - tau) <= _GRID_RTOL * tau)
        if hits.size == 0:
            raise ValueError(
                f"duration {tau!r} is not on the time grid "
                "(make it a multiple of dt or one of the times)"
            )
        last = int(hits[0])
        if not np.isscalar(steps):
            steps = steps[:last]
        stages = _stage_times(grid[: last + 1], steps)
        phase = self.basis.phase(stages, tau)
        gain = self.stiffness / tau
        moving, shift_gain = self._grid_gains(stages, tau)
        n = self.n_dims
        # Columns 0..n-1: the rollout with g = 0; n: unit goal; n + 1: unit goal velocity;
        # n + 2: unit goal shift.
        drive = np.empty((phase.size, n + 3))
        drive[:, :n] = gain * (x0 * phase[:, np.newaxis] + scale * self.forcing(phase))
        drive[:, :n] += moving[:, np.newaxis] * goal_velocity
        drive[:, n] = gain * (1.0 - phase)
        drive[:, n + 1] = moving
        drive[:, n + 2] = shift_gain
        x, v = _integrate(
            drive,
            steps,
            np.concatenate([x0, np.zeros(3)]),
            np.concatenate([v0, np.zeros(3)]),
            tau,
            self.stiffness,
            self.damping,
        )
        free = np.stack([x[-1, :n], v[-1, :n]])
        return free, np.stack([x[-1, n:], v[-1, n:]])

    def stepper(
        self,
        *,
        start: ArrayLike | None = None,
        goal: ArrayLike | None = None,
        duration: float | None = None,
        initial_velocity: ArrayLike | None = None,
        goal_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
        goal_shift: ArrayLike | None = None,
    ) -> "DMPStepper":
        """A ``DMPStepper`` at t = 0 with the same defaults as ``rollout``."""
        x0, g, tau, v0, gv = self._resolve(start, goal, duration, initial_velocity, goal_velocity)
        scale, shift = self._scale(forcing_scale), self._shift(goal_shift)
        return DMPStepper(self, x0, g, tau, v0, gv, scale, shift)

    def to_dict(self) -> dict[str, Any]:
        """Weights and all metaparameters as YAML/JSON-safe plain types (``FORMAT_VERSION``).

        The basis is stored through its generating parameters (n_bases, phase_decay, overlap);
        centres and widths follow from them exactly as in ``PhaseBasis``.
        """
        return {
            "format_version": FORMAT_VERSION,
            "n_dims": self.n_dims,
            "n_bases": self.n_bases,
            "stiffness": self.stiffness,
            "damping": self.damping,
            "phase_decay": self.phase_decay,
            "overlap": self.overlap,
            "duration": self.duration,
            "start": _floats(self.start),
            "goal": _floats(self.goal),
            "initial_velocity": _floats(self.initial_velocity),
            "final_velocity": _floats(self.final_velocity),
            "goal_velocity": _floats(self.goal_velocity),
            "goal_velocity_window": self.goal_velocity_window,
            "weights": [_floats(row) for row in self.weights],
            "regularization": self.regularization,
            "smoothing": self.smoothing,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "DMP":
        """Inverse of ``to_dict``; any malformed content raises ValueError naming the problem."""
        if not isinstance(data, Mapping):
            raise ValueError(f"DMP data must be a mapping, got {type(data).__name__}")
        if _integer(data.get("format_version")) == 1 and "goal_velocity" not in data:
            # Version 1 knew only the fixed goal, i.e. a zero goal velocity.
            zeros = [0.0] * max(_integer(data.get("n_dims")) or 1, 1)
            data = {
                **data,
                "format_version": FORMAT_VERSION,
                "goal_velocity": zeros,
                "goal_velocity_window": 1.0,
            }
        missing = [key for key in _DICT_KEYS if key not in data]
        if missing:
            raise ValueError(f"DMP data is missing key(s): {', '.join(missing)}")
        unknown = sorted(str(key) for key in data if key not in _DICT_KEYS)
        if unknown:
            raise ValueError(f"DMP data has unknown key(s): {', '.join(unknown)}")
        version = data["format_version"]
        if _integer(version) != FORMAT_VERSION:
            raise ValueError(
                f"unsupported format_version {version!r} (this code reads {FORMAT_VERSION})"
            )
        n_dims = _integer(data["n_dims"])
        n_bases = _integer(data["n_bases"])
        if n_dims is None or n_dims < 1:
            raise ValueError(f"n_dims must be a positive integer, got {data['n_dims']!r}")
        if n_bases is None:
            raise ValueError(f"n_bases must be an integer, got {data['n_bases']!r}")
        weights = _finite_array("weights", data["weights"])
        if weights.shape != (n_dims, n_bases):
            raise ValueError(
                f"weights must have shape (n_dims, n_bases) = ({n_dims}, {n_bases}), "
                f"got {weights.shape}"
            )
        vectors = {
            key: _vector(key, data[key], n_dims)
            for key in ("start", "goal", "initial_velocity", "final_velocity", "goal_velocity")
        }
        scalars = {
            key: _real(key, data[key])
            for key in (
                "stiffness",
                "damping",
                "phase_decay",
                "overlap",
                "duration",
                "regularization",
                "smoothing",
                "goal_velocity_window",
            )
        }
        return cls(weights, **vectors, **scalars)

    def _resolve(
        self,
        start: ArrayLike | None,
        goal: ArrayLike | None,
        duration: float | None,
        initial_velocity: ArrayLike | None,
        goal_velocity: ArrayLike | None,
    ) -> tuple[np.ndarray, np.ndarray, float, np.ndarray, np.ndarray]:
        """(x0, g, τ, v0 = τ ẋ0, ġ) with the demonstration's values as defaults."""
        n = self.n_dims
        x0 = self.start if start is None else _vector("start", start, n)
        g = self.goal if goal is None else _vector("goal", goal, n)
        tau = self.duration if duration is None else _positive("duration", duration)
        if initial_velocity is None:
            # v = τ ẋ is the time-scale-free quantity; keeping it keeps rollouts self-similar.
            v0 = self.duration * self.initial_velocity
        else:
            v0 = tau * _vector("initial_velocity", initial_velocity, n)
        if goal_velocity is None:
            gv = (self.duration / tau) * self.goal_velocity
        else:
            gv = _vector("goal_velocity", goal_velocity, n)
        return x0, g, tau, v0, gv

    def _scale(self, forcing_scale: ArrayLike | None) -> np.ndarray:
        if forcing_scale is None:
            return np.ones(self.n_dims)
        return _vector("forcing_scale", forcing_scale, self.n_dims)

    def _shift(self, goal_shift: ArrayLike | None) -> np.ndarray:
        if goal_shift is None:
            return np.zeros(self.n_dims)
        return _vector("goal_shift", goal_shift, self.n_dims)

    def _drive(
        self,
        phase: np.ndarray,
        times: np.ndarray,
        goal: np.ndarray,
        goal_velocity: np.ndarray,
        start: np.ndarray,
        tau: float,
        scale: np.ndarray,
        shift: np.ndarray,
        gains: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray:
        """q = K (g − (g − x0) s + η f(s)) / τ + ġ (K w Q + D Q' + Q''/w)
        + Δ (K P + D P'/w + P''/w²) / τ, shape (n_times, n_dims), for the phases at ``times``;
        ``gains``: the moving-goal and shift gains at ``times`` if known (``_grid_gains``)."""
        s = phase[:, np.newaxis]
        drive = (self.stiffness / tau) * (goal - (goal - start) * s + scale * self.forcing(phase))
        if np.any(goal_velocity):
            moving = self._moving_goal_gain(times, tau) if gains is None else gains[0]
            drive = drive + moving[:, np.newaxis] * goal_velocity
        if np.any(shift):
            shift_gain = self._shift_gain(times, tau) if gains is None else gains[1]
            drive = drive + shift_gain[:, np.newaxis] * shift
        return drive

    def _grid_gains(self, stages: np.ndarray, tau: float) -> tuple[np.ndarray, np.ndarray]:
        """``_moving_goal_gain`` and ``_shift_gain`` at a rollout's stage times, kept by grid:
        a planner asks for them at the same stage times and τ on every plan (the stepper's
        one-step grids are not kept)."""
        key = (stages.tobytes(), tau, self.stiffness, self.damping, self.goal_velocity_window)
        if (kept := self._kept_gains.get(key)) is None:
            moving, shift = self._moving_goal_gain(stages, tau), self._shift_gain(stages, tau)
            moving.flags.writeable = shift.flags.writeable = False
            if len(self._kept_gains) >= _GAINS_KEPT:
                del self._kept_gains[next(iter(self._kept_gains))]
            self._kept_gains[key] = kept = (moving, shift)
        return kept

    def _shift_gain(self, times: np.ndarray, tau: float) -> np.ndarray:
        """(K P + D P'/w + P''/w²) / τ at u = (t − τ + wτ)/(wτ): the drive per unit shift Δ."""
        w = self.goal_velocity_window
        u = np.clip((np.asarray(times, dtype=float) - tau) / (w * tau) + 1.0, 0.0, 1.0)
        p = u**3 * (10.0 + u * (-15.0 + 6.0 * u))
        dp = u**2 * (30.0 + u * (-60.0 + 30.0 * u))
        ddp = u * (60.0 + u * (-180.0 + 120.0 * u))
        return (self.stiffness * p + self.damping * dp / w + ddp / w**2) / tau

    def _moving_goal_gain(self, times: np.ndarray, tau: float) -> np.ndarray:
        return _moving_goal_gain(
            times, tau, self.stiffness, self.damping, self.goal_velocity_window
        )

    def _acceleration(
        self, drive: np.ndarray, x: np.ndarray, v: np.ndarray, tau: float
    ) -> np.ndarray:
        """ẍ = v̇ / τ from the state and the drive at the same times."""
        return (drive - (self.stiffness * x + self.damping * v) / tau) / tau


class DMPStepper:
    """Online integration of a DMP, one RK4 step at a time; the goal may change between steps.

    Each step is the rollout's RK4 step — phase at t, t + dt/2 and t + dt, the true stage times —
    with the goal held over the step, so stepping with a fixed goal reproduces ``DMP.rollout``
    to rounding. Create it with ``DMP.stepper``.
    """

    def __init__(
        self,
        dmp: DMP,
        start: np.ndarray,
        goal: np.ndarray,
        duration: float,
        velocity: np.ndarray,
        goal_velocity: np.ndarray,
        scale: np.ndarray,
        shift: np.ndarray,
    ) -> None:
        self._dmp = dmp
        self._scale = scale
        self._shift = shift
        self._start = start
        self._goal = goal
        self._goal_velocity = goal_velocity
        self._tau = duration
        self._t = 0.0
        self._state = np.stack([start, velocity])  # rows: x and v = τ ẋ
        drive = dmp._drive(
            np.ones(1), np.zeros(1), goal, goal_velocity, start, duration, scale, shift
        )[0]
        self._acc = dmp._acceleration(drive, start, velocity, duration)
        # A control loop steps with one dt, so the step matrices are computed once per dt.
        self._dt = math.nan
        self._propagator = np.eye(2)
        self._inputs = np.zeros((3, 2))

    @property
    def time(self) -> float:
        return self._t

    @property
    def goal(self) -> np.ndarray:
        return self._goal.copy()

    @property
    def goal_velocity(self) -> np.ndarray:
        return self._goal_velocity.copy()

    @property
    def state(self) -> DMPState:
        x, v = self._state
        return DMPState(self._t, x.copy(), v / self._tau, self._acc.copy())

    def step(
        self, dt: float, goal: ArrayLike | None = None, goal_velocity: ArrayLike | None = None
    ) -> DMPState:
        """Advance by ``dt`` (s); a given ``goal`` or ``goal_velocity`` (m/s) takes effect from
        this step on."""
        h = _positive("dt", dt)
        dmp, tau, t = self._dmp, self._tau, self._t
        if goal is not None:
            self._goal = _vector("goal", goal, dmp.n_dims)
        if goal_velocity is not None:
            self._goal_velocity = _vector("goal_velocity", goal_velocity, dmp.n_dims)
        if h != self._dt:
            propagator, inputs = _rk4_coefficients(np.array([h]), tau, dmp.stiffness, dmp.damping)
            self._dt, self._propagator, self._inputs = h, propagator[0], inputs[0]
        stages = np.array([t, t + 0.5 * h, t + h])
        # A step from τ on is after contact, where the goal has stopped (see DMP.rollout).
        goal_velocity = self._goal_velocity if t < tau * (1.0 - _GRID_RTOL) else 0.0 * self._goal
        phase = dmp.basis.phase(stages, tau)
        drive = dmp._drive(
            phase, stages, self._goal, goal_velocity, self._start, tau, self._scale, self._shift
        )
        self._state = self._propagator @ self._state + self._inputs.T @ drive
        self._t = t + h
        self._acc = dmp._acceleration(drive[2], self._state[0], self._state[1], tau)
        return self.state


class DemoFitter:
    """Fits DMPs to demonstrations sampled at one fixed set of times.

    The phase samples and the ridge solver (XᵀX + λI)⁻¹Xᵀ of the design matrix X are computed
    once here, so each ``fit`` only differentiates the demonstration and applies a matrix.

    Parameters
    ----------
    times
        Sample times (s), strictly increasing, at least 6 of them, non-uniform allowed; τ is
        their span and they are shifted to start at 0.
    n_bases
        Gaussians per dimension.
    regularization
        Ridge λ ≥ 0 in min ‖X w − f_target‖² + λ‖w‖² (movement_primitives'
        ``regularization_coefficient`` has the same meaning).
    smoothing
        Standard deviation (m) of the position noise. 0 interpolates the samples with a
        quintic spline (exact derivatives for clean data); > 0 fits a quintic smoothing spline
        whose residual sum of squares per dimension is n·smoothing², and the smoothed
        positions replace the samples.
    stiffness, damping, phase_decay, overlap
        As in ``DMP``.
    """

    def __init__(
        self,
        times: ArrayLike,
        *,
        n_bases: int = DEFAULT_N_BASES,
        regularization: float = 0.0,
        smoothing: float = 0.0,
        stiffness: float = DEFAULT_STIFFNESS,
        damping: float = DEFAULT_DAMPING,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
    ) -> None:
        t = _finite_array("times", times)
        if t.ndim != 1 or t.size <= _SPLINE_DEGREE:
            raise ValueError(f"times must be 1-D with at least {_SPLINE_DEGREE + 1} samples")
        if np.any(np.diff(t) <= 0.0):
            raise ValueError("times must be strictly increasing")
        self.times = t - t[0]
        self.duration = float(self.times[-1])
        self.regularization = _non_negative("regularization", regularization)
        self.smoothing = _non_negative("smoothing", smoothing)
        self.stiffness = _positive("stiffness", stiffness)
        self.damping = _positive("damping", damping)
        self.basis = PhaseBasis(n_bases, phase_decay, overlap)
        self.phase = self.basis.phase(self.times, self.duration)
        design = self.basis.design_matrix(self.phase)
        # Via the SVD rather than normal equations: X alone is already ill-conditioned
        # (≈ 4e4 for 50 bases), squaring that would cost eight digits.
        u, sv, vt = np.linalg.svd(design, full_matrices=False)
        if self.regularization > 0.0:
            gain = sv / (sv**2 + self.regularization)
        else:
            cutoff = np.finfo(float).eps * max(design.shape) * sv[0]
            gain = np.divide(1.0, sv, out=np.zeros_like(sv), where=sv > cutoff)
        self._solver = (vt.T * gain) @ u.T

    def fit(
        self,
        positions: ArrayLike,
        *,
        velocities: ArrayLike | None = None,
        accelerations: ArrayLike | None = None,
        moving_goal: bool = False,
        goal_velocity_window: float = 1.0,
    ) -> DMP:
        """Fit the weights to positions (n_samples, n_dims) or (n_samples,).

        Without ``velocities``/``accelerations`` (m/s, m/s², same shape; give both or neither)
        the derivatives come from the spline described by ``smoothing``. The demonstration's
        initial and final velocities are kept, not zeroed: a strike ends with speed at contact.
        With ``moving_goal`` the forcing term is learnt against the moving goal of the
        demonstration's final velocity in the last ``goal_velocity_window`` share of the
        movement (module docstring), so that a rollout can be given another contact velocity;
        without it, against the paper's fixed goal.
        """
        x = self._samples("positions", positions)
        if velocities is None and accelerations is None:
            x, xd, xdd = _spline_derivatives(self.times, x, self.smoothing)
        elif velocities is None or accelerations is None:
            raise ValueError("give both velocities and accelerations, or neither")
        elif self.smoothing > 0.0:
            raise ValueError("smoothing applies only when the derivatives are estimated")
        else:
            xd = self._samples("velocities", velocities, x.shape[1])
            xdd = self._samples("accelerations", accelerations, x.shape[1])
        tau, stiffness = self.duration, self.stiffness
        start, goal = x[0], x[-1]
        goal_velocity = xd[-1] if moving_goal else np.zeros(x.shape[1])
        # Eq. 1 solved for f at every sample, with v = τ ẋ and τ v̇ = τ² ẍ.
        target = (
            (tau**2 * xdd + self.damping * tau * xd) / stiffness
            - (goal - x)
            + (goal - start) * self.phase[:, np.newaxis]
        )
        if moving_goal:
            window = _window(goal_velocity_window)
            gain = _moving_goal_gain(self.times, tau, stiffness, self.damping, window)
            target -= (tau / stiffness) * gain[:, np.newaxis] * goal_velocity
        return DMP(
            (self._solver @ target).T,
            duration=tau,
            start=start,
            goal=goal,
            initial_velocity=xd[0],
            final_velocity=xd[-1],
            goal_velocity=goal_velocity,
            goal_velocity_window=goal_velocity_window,
            stiffness=stiffness,
            damping=self.damping,
            phase_decay=self.basis.phase_decay,
            overlap=self.basis.overlap,
            regularization=self.regularization,
            smoothing=self.smoothing,
        )

    def _samples(self, name: str, values: ArrayLike, n_dims: int | None = None) -> np.ndarray:
        arr = _finite_array(name, values)
        if arr.ndim == 1:
            arr = arr[:, np.newaxis]
        if arr.ndim != 2 or arr.shape[0] != self.times.size or arr.shape[1] < 1:
            raise ValueError(f"{name} must have shape ({self.times.size}, n_dims), got {arr.shape}")
        if n_dims is not None and arr.shape[1] != n_dims:
            raise ValueError(f"{name} must have {n_dims} dimensions, got {arr.shape[1]}")
        return arr


def _moving_goal_gain(
    times: np.ndarray, tau: float, stiffness: float, damping: float, window: float
) -> np.ndarray:
    """K w Q(u) + D Q'(u) + Q''(u)/w at u = (t − τ + wτ)/(wτ), 0 outside the window: the drive
    per unit goal velocity ġ.

    Q' steps from 1 to 0 at τ (the goal stops there), so a stage time that lands on τ up to
    rounding, as a stepper's summed steps do, counts as τ itself.
    """
    t = np.asarray(times, dtype=float)
    u = np.clip((t - tau) / (window * tau) + 1.0, 0.0, 1.0)
    q = u**3 * (-4.0 + u * (7.0 - 3.0 * u))
    dq = u**2 * (-12.0 + u * (28.0 - 15.0 * u))
    ddq = u * (-24.0 + u * (84.0 - 60.0 * u))
    gain = stiffness * window * q + damping * dq + ddq / window
    return np.where(t <= tau * (1.0 + _GRID_RTOL), gain, 0.0)


def _window(value: Any) -> float:
    number = _real("goal_velocity_window", value)
    if not 0.0 < number <= 1.0:
        raise ValueError(f"goal_velocity_window must lie in (0, 1], got {value!r}")
    return number


def _spline_derivatives(
    times: np.ndarray, positions: np.ndarray, smoothing: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(positions, velocities, accelerations) of a quintic (smoothing) spline at the samples."""
    if smoothing == 0.0:
        spline = make_interp_spline(times, positions, k=_SPLINE_DEGREE, axis=0)
        return positions, spline(times, 1), spline(times, 2)
    smoothed = np.empty((3, *positions.shape))
    budget = times.size * smoothing**2
    for dim in range(positions.shape[1]):
        spline = make_splrep(times, positions[:, dim], k=_SPLINE_DEGREE, s=budget)
        for order in range(3):
            smoothed[order, :, dim] = spline(times, order)
    return smoothed[0], smoothed[1], smoothed[2]


def _grid(
    dt: float | None, times: ArrayLike | None, end_time: float | None, duration: float
) -> tuple[np.ndarray, float | np.ndarray]:
    """Output times and the RK4 step: a float on a uniform grid, else one per interval."""
    if (dt is None) == (times is None):
        raise ValueError("give exactly one of dt or times")
    if dt is not None:
        h = _positive("dt", dt)
        end = duration if end_time is None else _positive("end_time", end_time)
        ratio = end / h
        n_steps = max(1, math.ceil(ratio - _GRID_RTOL * max(1.0, ratio)))
        return np.arange(n_steps + 1) * h, h
    if end_time is not None:
        raise ValueError("end_time applies only with dt; times already say where to stop")
    grid = _finite_array("times", times)
    if grid.ndim != 1 or grid.size < 2:
        raise ValueError("times must be 1-D with at least 2 samples")
    if grid[0] != 0.0:
        raise ValueError(f"times must start at 0 (the DMP's start), got {grid[0]!r}")
    steps = np.diff(grid)
    if np.any(steps <= 0.0):
        raise ValueError("times must be strictly increasing")
    h = grid[-1] / steps.size
    if np.all(np.abs(steps - h) <= _UNIFORM_RTOL * h):
        return grid, float(h)
    return grid, steps


def _stage_times(grid: np.ndarray, steps: float | np.ndarray) -> np.ndarray:
    """RK4 stage times t_0, t_0 + h_0/2, t_1, …, t_n interleaved, shape (2n + 1,)."""
    if np.isscalar(steps):
        return np.arange(2 * grid.size - 1) * (0.5 * steps)
    stages = np.empty(2 * grid.size - 1)
    stages[::2] = grid
    stages[1::2] = grid[:-1] + 0.5 * steps
    return stages


def _rk4_coefficients(
    steps: np.ndarray, duration: float, stiffness: float, damping: float
) -> tuple[np.ndarray, np.ndarray]:
    """Exact per-step form of classic RK4 for ż = A z + (0, q(t)), z = (x, v).

    Returns M (n, 2, 2) and C (n, 3, 2) with z_{k+1} = M_k z_k + Σ_j C_k[j] q_j, where q_0, q_1,
    q_2 are the drive at t_k, t_k + h/2, t_k + h. Expanding the four stages gives, with H = hA,
        M = I + H + H²/2 + H³/6 + H⁴/24,
        input at t_k:       (h/6)(I + H + H²/2 + H³/4),
        input at t_k + h/2: (h/6)(4I + 2H + H²/2),
        input at t_k + h:   (h/6) I,
    of which only the second column acts because the drive enters the v equation alone.
    """
    a = np.array([[0.0, 1.0], [-stiffness, -damping]]) / duration
    powers = np.empty((5, 2, 2))
    powers[0] = np.eye(2)
    for j in range(1, 5):
        powers[j] = powers[j - 1] @ a
    h_pow = steps[:, np.newaxis] ** np.arange(5)
    propagator = np.einsum("nj,jab->nab", h_pow / [1.0, 1.0, 2.0, 6.0, 24.0], powers)
    input_coef = np.array(
        [
            [0.0, 1 / 6, 1 / 6, 1 / 12, 1 / 24],
            [0.0, 2 / 3, 1 / 3, 1 / 12, 0.0],
            [0.0, 1 / 6, 0.0, 0.0, 0.0],
        ]
    )
    # input matrices: Σ_j coef[i, j] h^j A^(j−1); only their second column is needed.
    inputs = np.einsum("nj,ij,jab->niab", h_pow, input_coef, np.roll(powers, 1, axis=0))
    return propagator, inputs[..., 1]


@lru_cache(maxsize=32)
def _uniform_rk4_coefficients(
    step: float, duration: float, stiffness: float, damping: float
) -> tuple[np.ndarray, np.ndarray]:
    """``_rk4_coefficients`` of one step size, kept: a planner integrates with one dt."""
    propagator, inputs = _rk4_coefficients(np.array([step]), duration, stiffness, damping)
    propagator.flags.writeable = inputs.flags.writeable = False
    return propagator, inputs


def _integrate(
    drive: np.ndarray,
    steps: float | np.ndarray,
    x0: np.ndarray,
    v0: np.ndarray,
    duration: float,
    stiffness: float,
    damping: float,
) -> tuple[np.ndarray, np.ndarray]:
    """RK4 positions and scaled velocities (n + 1, c) from the interleaved drive (2n + 1, c)."""
    uniform = np.isscalar(steps)
    if uniform:
        propagator, inputs = _uniform_rk4_coefficients(float(steps), duration, stiffness, damping)
    else:
        propagator, inputs = _rk4_coefficients(np.asarray(steps), duration, stiffness, damping)
    stages = np.stack([drive[0:-2:2], drive[1::2], drive[2::2]])  # (3, n, c)
    if not uniform:
        forced = np.einsum("njr,jnc->nrc", inputs, stages)
        state = np.stack([x0, v0])
        out = np.empty((drive.shape[0] // 2 + 1, 2, drive.shape[1]))
        out[0] = state
        for k in range(forced.shape[0]):
            state = propagator[k] @ state + forced[k]
            out[k + 1] = state
        return out[:, 0], out[:, 1]
    (m11, m12), (m21, m22) = propagator[0]
    # e_k = Σ_j C[j] q_j per component, preceded by the initial state as a unit impulse so that
    # the filter output at index k is z_k itself.
    # Σ_j C[j] q_j as np.tensordot(C[:, i], stages, axes=1) computes it, one (1, 3) by
    # (3, n·c) np.dot, without its axis bookkeeping (a third of this function's time).
    flat = stages.reshape(3, -1)
    forced_x = np.dot(inputs[0, :, 0].reshape(1, 3), flat).reshape(stages.shape[1:])
    forced_v = np.dot(inputs[0, :, 1].reshape(1, 3), flat).reshape(stages.shape[1:])
    ex = np.concatenate([x0[np.newaxis], forced_x])
    ev = np.concatenate([v0[np.newaxis], forced_v])
    # z = (zI − M)⁻¹ e and (zI − M)⁻¹ = adj(zI − M) / det(zI − M) give each component as the
    # all-pole filter 1 / (1 − tr M z⁻¹ + det M z⁻²) applied to a two-tap mix of the inputs.
    rx = ex.copy()
    rx[1:] += m12 * ev[:-1] - m22 * ex[:-1]
    rv = ev.copy()
    rv[1:] += m21 * ex[:-1] - m11 * ev[:-1]
    denominator = [1.0, -(m11 + m22), m11 * m22 - m12 * m21]
    filtered = lfilter([1.0], denominator, np.concatenate([rx, rv], axis=1), axis=0)
    width = drive.shape[1]
    return filtered[:, :width], filtered[:, width:]


def _floats(values: np.ndarray) -> list[float]:
    return [float(v) for v in values]


def _finite_array(name: str, value: ArrayLike) -> np.ndarray:
    """A read-only float copy of ``value``; non-numeric or non-finite content is a ValueError."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError) as err:
        raise ValueError(f"{name} must be numeric: {err}") from None
    # The method, not np.all: every rollout validates a dozen small vectors this way.
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} contains non-finite values (NaN or inf)")
    arr.flags.writeable = False
    return arr


def _vector(name: str, value: ArrayLike, n_dims: int) -> np.ndarray:
    arr = _finite_array(name, value)
    if arr.shape != (n_dims,):
        raise ValueError(f"{name} must have shape ({n_dims},), got {arr.shape}")
    return arr


def _real(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return float(value)


def _positive(name: str, value: Any) -> float:
    number = _real(name, value)
    if number <= 0.0:
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return number


def _non_negative(name: str, value: Any) -> float:
    number = _real(name, value)
    if number < 0.0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return number


def _integer(value: Any) -> int | None:
    """``value`` as an int if it is one (bools excluded), else None."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        return None
    return int(value)
