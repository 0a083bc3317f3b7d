"""Unit-quaternion DMP for orientations (Ude et al. 2014) in the position DMP's Pastor form.

Transformation system (Ude et al. 2014, eq. 16 with η = τ ω; the start term enters as the
K(g − x0)s term of ``dmp.py``, Pastor et al. 2009), canonical system and forcing term as in
``dmp.py`` and ``basis.py`` (same ``PhaseBasis``, same K, D, α):

    τ η̇ = K Log(g ∗ q̄) − D η − K Log(g ∗ q̄0) s + K f(s),    τ q̇ = ½ η ∗ q,    τ ṡ = −α s.

q is the orientation as a unit quaternion (w, x, y, z), q0 its start and g its goal; ∗ is the
Hamilton product, q̄ the conjugate; ω = η/τ is the angular velocity in the world frame (rad/s),
acting by left multiplication; Log is the rotation vector (angle × axis, twice the quaternion
logarithm) of the shorter of the two rotations a quaternion pair stands for, so q and −q are the
same orientation everywhere (start, goal, target). f (rad) is not multiplied by Log(g ∗ q̄0)
(Ude's D0 amplitude scaling): an orientation that ends where it started, about one axis or
all, keeps its shape and nothing is divided by a rotation.

movement_primitives' ``CartesianDMP`` with ``smooth_scaling=True`` is this system (its rotation
part: α_y(β_y Log(g ∗ q̄) − τω − β_y z Log(g ∗ q̄0)) + F, with K = α_y β_y, D = α_y, F = K f);
without smooth scaling its start term is missing, so the forces it learns hold the
demonstration's start-to-goal rotation and a rollout to another goal differs from this one at
once. Its final angular velocity is zeroed unless ``allow_final_velocity``; here the
demonstration's initial and final angular velocities are kept (a strike ends while the foot
still turns).

Integration. In the exponential chart at the goal, x = Log(q ∗ ḡ) (q = Exp(x) ∗ g, and
Log(g ∗ q̄) = −x), the system is the position DMP with goal 0 and start x0 = Log(q0 ∗ ḡ), but for
its kinematics:

    τ η̇ = −K x − D η + K (x0 s + f(s)),    τ ẋ = J⁻¹(x) η,
    J⁻¹(x) = I − ½[x]× + (1 − (a/2) cot(a/2)) / a² [x]×²,    a = |x|,

J⁻¹ being the inverse of SO(3)'s left Jacobian (ω = J(x) ẋ for R = exp([x]×)). Classic RK4 in
(x, η), with the phase at the true stage times as in ``dmp.py``, is therefore fourth order on
the manifold, and every output q = Exp(x) ∗ g is unit to rounding. The chart covers all but the
orientation half a turn from g, where Log itself jumps (the shorter rotation changes side, a
property of the formulation): whenever |x| passes π it is replaced by its shorter twin
x (1 − 2π/|x|), the same orientation, and the output keeps one hemisphere sample to sample;
the step that crosses that jump is first order (``test_half_turn_from_the_goal_passes_the_cut``).

A new goal (``QuaternionDMPStepper.step``) re-expresses x and x0 in the new goal's chart; q and η
are kept.

As the position DMP's, every integrating method takes a per-axis ``forcing_scale`` η, f → η f
(B-Human's amplitude scaling, ``dmp.py``): a softer kick turns its sole less quickly about the
axis it pitches about. A frame turned by r (q → r̄ ∗ q for start, goal and target, ω → Rᵀω)
is the same system with the forcing term turned by R, since Log(r̄ a r) = Rᵀ Log(a): a caller
that wants the demonstrated turning about another axis integrates in such a frame.
"""

import math
from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from dmp_kick.core.basis import DEFAULT_OVERLAP, DEFAULT_PHASE_DECAY, PhaseBasis
from dmp_kick.core.compiled import kernel
from dmp_kick.core.dmp import (
    _GRID_RTOL,
    DEFAULT_DAMPING,
    DEFAULT_N_BASES,
    DEFAULT_STIFFNESS,
    DemoFitter,
    _finite_array,
    _floats,
    _grid,
    _integer,
    _integrate,
    _non_negative,
    _positive,
    _real,
    _spline_derivatives,
    _stage_times,
    _vector,
)

FORMAT_VERSION = 1
"""Version of the ``to_dict`` layout; ``from_dict`` rejects any other."""

UNIT_TOLERANCE = 1e-6
"""Largest |‖q‖ − 1| accepted for a given quaternion (float32 sources pass); it is then
normalised."""

DEFAULT_ENDPOINT_TOLERANCE = 1e-9
"""rad: ``goal_for_endpoint`` iterates until the rollout's end is this close to the target."""

_UNIT_AS_IS = 4.0 * np.finfo(float).eps
"""|‖q‖ − 1| up to which a quaternion is taken as it is rather than divided by its norm."""

_SERIES_BELOW = 2.5e-3
"""a² below which J⁻¹'s coefficients come from their series (the closed form cancels there)."""

_DICT_KEYS = (
    "format_version",
    "n_bases",
    "stiffness",
    "damping",
    "phase_decay",
    "overlap",
    "duration",
    "start",
    "goal",
    "initial_angular_velocity",
    "final_angular_velocity",
    "weights",
    "regularization",
)


class OrientationTrajectory(NamedTuple):
    """Sampled output: times (n,), unit quaternions (n, 4) as (w, x, y, z), world-frame angular
    velocity (n, 3, rad/s) and angular acceleration (n, 3, rad/s²)."""

    times: np.ndarray
    quaternion: np.ndarray
    angular_velocity: np.ndarray
    angular_acceleration: np.ndarray


class OrientationState(NamedTuple):
    """State of a ``QuaternionDMPStepper`` after a step: time (s), quaternion, ω, ω̇."""

    time: float
    quaternion: np.ndarray
    angular_velocity: np.ndarray
    angular_acceleration: np.ndarray


class QuaternionDMP:
    """A fitted (or hand-made) orientation DMP.

    Parameters
    ----------
    weights
        Forcing-term weights w, shape (3, n_bases), in rad (movement_primitives' rotation weights
        are ``stiffness`` times these).
    duration
        τ, the demonstrated duration (s).
    start, goal
        q0 and g of the demonstration, unit quaternions (w, x, y, z).
    initial_angular_velocity, final_angular_velocity
        Demonstrated world-frame ω at t = 0 and t = τ (rad/s); zero if omitted. The initial one
        is the default start velocity of rollouts; the final one is informational.
    stiffness, damping, phase_decay, overlap
        K, D, α and the basis overlap, as in ``DMP``.
    regularization
        The ridge λ that produced the weights, kept for provenance.
    """

    def __init__(
        self,
        weights: ArrayLike,
        *,
        duration: float,
        start: ArrayLike,
        goal: ArrayLike,
        initial_angular_velocity: ArrayLike | None = None,
        final_angular_velocity: ArrayLike | None = None,
        stiffness: float = DEFAULT_STIFFNESS,
        damping: float = DEFAULT_DAMPING,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
        regularization: float = 0.0,
    ) -> None:
        w = _finite_array("weights", weights)
        if w.ndim != 2 or w.shape[0] != 3:
            raise ValueError(f"weights must have shape (3, n_bases), got {w.shape}")
        self.basis = PhaseBasis(w.shape[1], phase_decay, overlap)
        self.weights = w
        self.duration = _positive("duration", duration)
        self.stiffness = _positive("stiffness", stiffness)
        self.damping = _positive("damping", damping)
        self.start = _unit_quaternion("start", start)
        self.goal = _unit_quaternion("goal", goal)
        zeros = np.zeros(3)
        self.initial_angular_velocity = _vector(
            "initial_angular_velocity",
            zeros if initial_angular_velocity is None else initial_angular_velocity,
            3,
        )
        self.final_angular_velocity = _vector(
            "final_angular_velocity",
            zeros if final_angular_velocity is None else final_angular_velocity,
            3,
        )
        self.regularization = _non_negative("regularization", regularization)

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
        quaternions: ArrayLike,
        *,
        angular_velocities: ArrayLike | None = None,
        angular_accelerations: ArrayLike | None = None,
        n_bases: int = DEFAULT_N_BASES,
        regularization: float = 0.0,
        stiffness: float = DEFAULT_STIFFNESS,
        damping: float = DEFAULT_DAMPING,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
    ) -> "QuaternionDMP":
        """Fit to one demonstration: ``times`` (n,) as for ``DemoFitter`` (non-uniform allowed),
        ``quaternions`` (n, 4) unit (w, x, y, z), either sign per sample.

        The samples are first made hemisphere-continuous (each takes the sign nearer its
        predecessor). Without ``angular_velocities``/``angular_accelerations`` (world frame,
        rad/s and rad/s², shape (n, 3); give both or neither) they come from a quintic spline
        through the quaternion components, as ``DemoFitter`` differentiates positions:
        ω = 2 vec(q̇ ∗ q̄), ω̇ = 2 vec(q̈ ∗ q̄ + q̇ ∗ q̄̇). The demonstration's first and last ω are
        kept. ``regularization`` is DemoFitter's ridge λ.
        """
        fitter = DemoFitter(
            times,
            n_bases=n_bases,
            regularization=regularization,
            stiffness=stiffness,
            damping=damping,
            phase_decay=phase_decay,
            overlap=overlap,
        )
        n = fitter.times.size
        q = _hemisphere_continuous(_unit_quaternions("quaternions", quaternions, n))
        if angular_velocities is None and angular_accelerations is None:
            _, q_dot, q_ddot = _spline_derivatives(fitter.times, q, 0.0)
            q_bar = _conjugate(q)
            omega = 2.0 * _multiply(q_dot, q_bar)[:, 1:]
            omega_dot = 2.0 * (_multiply(q_ddot, q_bar) + _multiply(q_dot, _conjugate(q_dot)))
            omega_dot = omega_dot[:, 1:]
        elif angular_velocities is None or angular_accelerations is None:
            raise ValueError("give both angular_velocities and angular_accelerations, or neither")
        else:
            omega = _rows("angular_velocities", angular_velocities, n)
            omega_dot = _rows("angular_accelerations", angular_accelerations, n)
        goal = q[-1]
        # In the goal's chart x = Log(q ∗ ḡ) the target forcing is the position DMP's with
        # x0 = x[0], g = x[-1] = 0 and ẋ, ẍ replaced by ω, ω̇: f = (τ²ω̇ + Dτω)/K + x − x0 s.
        chart = _log(_multiply(q, _conjugate(goal)))
        fitted = fitter.fit(chart, velocities=omega, accelerations=omega_dot)
        return cls(
            fitted.weights,
            duration=fitter.duration,
            start=q[0],
            goal=goal,
            initial_angular_velocity=omega[0],
            final_angular_velocity=omega[-1],
            stiffness=stiffness,
            damping=damping,
            phase_decay=phase_decay,
            overlap=overlap,
            regularization=regularization,
        )

    def forcing(self, phase: ArrayLike) -> np.ndarray:
        """f(s), shape (n_phases, 3), rad."""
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
        initial_angular_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
    ) -> OrientationTrajectory:
        """Integrate with RK4 from t = 0, one step per output interval; the grid is ``DMP``'s.

        ``start``, ``goal`` (unit quaternions, either sign), ``duration`` (τ) and
        ``initial_angular_velocity`` (world frame, rad/s) default to the demonstration's; the
        default initial ω is the demonstrated one rescaled by the duration change (η = τω is
        kept). The quaternions keep the sign of ``start`` and one hemisphere throughout.
        """
        q0, g, tau, eta0 = self._resolve(start, goal, duration, initial_angular_velocity)
        grid, steps = _grid(dt, times, end_time, tau)
        phase = self.basis.phase(_stage_times(grid, steps), tau)
        x0 = _log(_multiply(q0, _conjugate(g)))
        drive = self._drive(phase, x0, tau, self._scale(forcing_scale))
        state = _integrate_chart(x0, eta0, drive, steps, tau, self.stiffness, self.damping)
        x, eta = state[:, :3], state[:, 3:]
        quaternion = _same_hemisphere(_multiply(_exp(x), g), q0)
        acceleration = self._acceleration(drive[::2], x, eta, tau)
        return OrientationTrajectory(grid, quaternion, eta / tau, acceleration)

    def goal_for_endpoint(
        self,
        target: ArrayLike,
        *,
        dt: float | None = None,
        times: ArrayLike | None = None,
        start: ArrayLike | None = None,
        duration: float | None = None,
        initial_angular_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
        tolerance: float = DEFAULT_ENDPOINT_TOLERANCE,
        max_iterations: int = 20,
    ) -> np.ndarray:
        """Goal g for which ``rollout`` with the same arguments reaches ``target`` at τ.

        Unlike the position DMP's, the endpoint is not affine in g, so g = Exp(p) ∗ target is
        found by Broyden's method on the endpoint's residual rotation r(p) = Log(q(τ) ∗ target̄),
        starting from the Jacobian S·I, S being the position DMP's exact unit-goal response at
        τ (its linearisation at small rotations): 3–4 rollouts to τ for the foot turned by up
        to 60° (measured on the test's demonstration). ValueError if
        |r| ≤ ``tolerance`` (rad) is not reached in ``max_iterations`` rollouts. τ must lie on
        the grid: a multiple of ``dt``, or one of ``times``.
        """
        q0, _, tau, eta0 = self._resolve(start, None, duration, initial_angular_velocity)
        wanted = _unit_quaternion("target", target)
        tol = _positive("tolerance", tolerance)
        limit = _integer(max_iterations)
        if limit is None or limit < 1:
            raise ValueError(f"max_iterations must be a positive integer, got {max_iterations!r}")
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
        phase = self.basis.phase(_stage_times(grid[: last + 1], steps), tau)
        forcing = self._scale(forcing_scale) * self.forcing(phase)
        gain = (self.stiffness / tau) * (1.0 - phase)[:, np.newaxis]
        response, _ = _integrate(
            gain, steps, np.zeros(1), np.zeros(1), tau, self.stiffness, self.damping
        )
        jacobian = float(response[-1, 0]) * np.eye(3)

        sizes = np.full(phase.size // 2, float(steps)) if np.isscalar(steps) else steps
        goal, error = _broyden_goal(
            wanted,
            q0,
            np.asarray(eta0, dtype=float),
            phase,
            forcing,
            sizes,
            (tau, self.stiffness, self.damping),
            jacobian,
            tol,
            limit,
        )
        if error <= tol:
            return goal
        raise ValueError(
            f"goal_for_endpoint did not converge: the end orientation is "
            f"{error:.3g} rad from the target after {limit} rollouts "
            f"(tolerance {tol:.3g} rad)"
        )

    def stepper(
        self,
        *,
        start: ArrayLike | None = None,
        goal: ArrayLike | None = None,
        duration: float | None = None,
        initial_angular_velocity: ArrayLike | None = None,
        forcing_scale: ArrayLike | None = None,
    ) -> "QuaternionDMPStepper":
        """A ``QuaternionDMPStepper`` at t = 0 with the same defaults as ``rollout``."""
        q0, g, tau, eta0 = self._resolve(start, goal, duration, initial_angular_velocity)
        return QuaternionDMPStepper(self, q0, g, tau, eta0, self._scale(forcing_scale))

    def to_dict(self) -> dict[str, Any]:
        """Weights and all metaparameters as YAML/JSON-safe plain types (``FORMAT_VERSION``)."""
        return {
            "format_version": FORMAT_VERSION,
            "n_bases": self.n_bases,
            "stiffness": self.stiffness,
            "damping": self.damping,
            "phase_decay": self.phase_decay,
            "overlap": self.overlap,
            "duration": self.duration,
            "start": _floats(self.start),
            "goal": _floats(self.goal),
            "initial_angular_velocity": _floats(self.initial_angular_velocity),
            "final_angular_velocity": _floats(self.final_angular_velocity),
            "weights": [_floats(row) for row in self.weights],
            "regularization": self.regularization,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "QuaternionDMP":
        """Inverse of ``to_dict``; any malformed content raises ValueError naming the problem."""
        if not isinstance(data, Mapping):
            raise ValueError(f"QuaternionDMP data must be a mapping, got {type(data).__name__}")
        missing = [key for key in _DICT_KEYS if key not in data]
        if missing:
            raise ValueError(f"QuaternionDMP data is missing key(s): {', '.join(missing)}")
        unknown = sorted(str(key) for key in data if key not in _DICT_KEYS)
        if unknown:
            raise ValueError(f"QuaternionDMP data has unknown key(s): {', '.join(unknown)}")
        version = data["format_version"]
        if _integer(version) != FORMAT_VERSION:
            raise ValueError(
                f"unsupported format_version {version!r} (this code reads {FORMAT_VERSION})"
            )
        n_bases = _integer(data["n_bases"])
        if n_bases is None:
            raise ValueError(f"n_bases must be an integer, got {data['n_bases']!r}")
        weights = _finite_array("weights", data["weights"])
        if weights.shape != (3, n_bases):
            raise ValueError(
                f"weights must have shape (3, n_bases) = (3, {n_bases}), got {weights.shape}"
            )
        scalars = {
            key: _real(key, data[key])
            for key in ("stiffness", "damping", "phase_decay", "overlap", "duration")
        }
        return cls(
            weights,
            start=data["start"],
            goal=data["goal"],
            initial_angular_velocity=data["initial_angular_velocity"],
            final_angular_velocity=data["final_angular_velocity"],
            regularization=_real("regularization", data["regularization"]),
            **scalars,
        )

    def _resolve(
        self,
        start: ArrayLike | None,
        goal: ArrayLike | None,
        duration: float | None,
        initial_angular_velocity: ArrayLike | None,
    ) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
        """(q0, g, τ, η0 = τ ω0) with the demonstration's values as defaults."""
        q0 = self.start if start is None else _unit_quaternion("start", start)
        g = self.goal if goal is None else _unit_quaternion("goal", goal)
        tau = self.duration if duration is None else _positive("duration", duration)
        if initial_angular_velocity is None:
            eta0 = self.duration * self.initial_angular_velocity
        else:
            eta0 = tau * _vector("initial_angular_velocity", initial_angular_velocity, 3)
        return q0, g, tau, eta0

    def _scale(self, forcing_scale: ArrayLike | None) -> np.ndarray:
        if forcing_scale is None:
            return np.ones(3)
        return _vector("forcing_scale", forcing_scale, 3)

    def _drive(
        self, phase: np.ndarray, start_chart: np.ndarray, tau: float, scale: np.ndarray
    ) -> np.ndarray:
        """K (x0 s + η f(s)) / τ, shape (n_phases, 3): the η equation's known input."""
        forcing = scale * self.forcing(phase)
        return (self.stiffness / tau) * (phase[:, np.newaxis] * start_chart + forcing)

    def _acceleration(
        self, drive: np.ndarray, x: np.ndarray, eta: np.ndarray, tau: float
    ) -> np.ndarray:
        """ω̇ = η̇ / τ from the chart state (|x| ≤ π, so Log(g ∗ q̄) = −x) and the drive."""
        return (drive - (self.stiffness * x + self.damping * eta) / tau) / tau


class QuaternionDMPStepper:
    """Online integration of a ``QuaternionDMP``, one RK4 step at a time; the goal may change.

    Each step is the rollout's RK4 step (phase at t, t + dt/2, t + dt) with the goal held over
    the step, so stepping with a fixed goal reproduces ``QuaternionDMP.rollout`` to rounding.
    A new goal keeps the current orientation and angular velocity. Create it with
    ``QuaternionDMP.stepper``.
    """

    def __init__(
        self,
        dmp: QuaternionDMP,
        start: np.ndarray,
        goal: np.ndarray,
        duration: float,
        eta: np.ndarray,
        scale: np.ndarray,
    ) -> None:
        self._dmp = dmp
        self._scale = scale
        self._start = start
        self._tau = duration
        self._t = 0.0
        self._goal = goal
        self._start_chart = _log(_multiply(start, _conjugate(goal)))
        self._x = self._start_chart
        self._eta = np.asarray(eta, dtype=float)
        self._quaternion = _same_hemisphere(_multiply(_exp(self._x), goal)[np.newaxis], start)[0]
        drive = dmp._drive(np.ones(1), self._start_chart, duration, scale)[0]
        self._acc = dmp._acceleration(drive, self._x, self._eta, duration)

    @property
    def time(self) -> float:
        return self._t

    @property
    def goal(self) -> np.ndarray:
        return self._goal.copy()

    @property
    def state(self) -> OrientationState:
        return OrientationState(
            self._t, self._quaternion.copy(), self._eta / self._tau, self._acc.copy()
        )

    def step(self, dt: float, goal: ArrayLike | None = None) -> OrientationState:
        """Advance by ``dt`` (s); a given ``goal`` (unit quaternion) takes effect from this step."""
        h = _positive("dt", dt)
        dmp, tau, t = self._dmp, self._tau, self._t
        if goal is not None:
            new_goal = _unit_quaternion("goal", goal)
            conjugate = _conjugate(new_goal)
            self._x = _log(_multiply(self._quaternion, conjugate))
            self._start_chart = _log(_multiply(self._start, conjugate))
            self._goal = new_goal
        phase = dmp.basis.phase(np.array([t, t + 0.5 * h, t + h]), tau)
        drive = dmp._drive(phase, self._start_chart, tau, self._scale)
        end = _integrate_chart(self._x, self._eta, drive, h, tau, dmp.stiffness, dmp.damping)[-1]
        self._x, self._eta = end[:3], end[3:]
        self._t = t + h
        quaternion = _multiply(_exp(self._x), self._goal)
        self._quaternion = -quaternion if quaternion @ self._quaternion < 0.0 else quaternion
        self._acc = dmp._acceleration(drive[2], self._x, self._eta, tau)
        return self.state


def _integrate_chart(
    x0: np.ndarray,
    eta0: np.ndarray,
    drive: np.ndarray,
    steps: float | np.ndarray,
    tau: float,
    stiffness: float,
    damping: float,
) -> np.ndarray:
    """Classic RK4 of the chart system from the interleaved drive (2n + 1, 3); rows (x, η), n + 1.

    A rollout is ~100 sequential steps of 3-vectors, where numpy's per-call overhead would
    dominate: the steps run compiled (``_chart_rk4``).
    """
    n_steps = drive.shape[0] // 2
    sizes = np.full(n_steps, float(steps)) if np.isscalar(steps) else np.asarray(steps, float)
    return _chart_rk4(
        np.asarray(x0, dtype=float),
        np.asarray(eta0, dtype=float),
        np.ascontiguousarray(drive, dtype=float),
        sizes,
        float(tau),
        float(stiffness),
        float(damping),
    )


@kernel
def _chart_rates(
    x1: float,
    x2: float,
    x3: float,
    e1: float,
    e2: float,
    e3: float,
    u: np.ndarray,
    spring: float,
    damper: float,
    inv_tau: float,
) -> tuple[float, float, float, float, float, float]:
    """(ẋ, η̇) of the chart system at (x, η) with the drive u."""
    a2 = x1 * x1 + x2 * x2 + x3 * x3
    k = spring
    if a2 < _SERIES_BELOW:
        c = 1.0 / 12.0 + a2 * (1.0 / 720.0 + a2 / 30240.0)
        b = 1.0 - a2 * c
    else:
        a = math.sqrt(a2)
        b = 0.5 * a / math.tan(0.5 * a)
        c = (1.0 - b) / a2
        if a2 > math.pi**2:  # Log(g ∗ q̄) is the shorter twin's −x
            k = spring * (a - 2.0 * math.pi) / a
    # J⁻¹(x) η = b η − ½ x × η + c (x·η) x, with b = 1 − c a² = (a/2) cot(a/2)
    cxe = c * (x1 * e1 + x2 * e2 + x3 * e3)
    return (
        (b * e1 - 0.5 * (x2 * e3 - x3 * e2) + cxe * x1) * inv_tau,
        (b * e2 - 0.5 * (x3 * e1 - x1 * e3) + cxe * x2) * inv_tau,
        (b * e3 - 0.5 * (x1 * e2 - x2 * e1) + cxe * x3) * inv_tau,
        u[0] - k * x1 - damper * e1,
        u[1] - k * x2 - damper * e2,
        u[2] - k * x3 - damper * e3,
    )


@kernel
def _chart_rk4(
    x0: np.ndarray,
    eta0: np.ndarray,
    drive: np.ndarray,
    sizes: np.ndarray,
    tau: float,
    stiffness: float,
    damping: float,
) -> np.ndarray:
    """The RK4 steps of ``_integrate_chart``, one per entry of ``sizes`` (s)."""
    inv_tau = 1.0 / tau
    spring = stiffness / tau
    damper = damping / tau
    two_pi = 2.0 * math.pi
    pi_squared = math.pi**2
    rows = np.empty((sizes.size + 1, 6))
    x1, x2, x3 = x0[0], x0[1], x0[2]
    e1, e2, e3 = eta0[0], eta0[1], eta0[2]
    rows[0] = (x1, x2, x3, e1, e2, e3)
    for i in range(sizes.size):
        h = sizes[i]
        half = 0.5 * h
        u_mid = drive[2 * i + 1]
        a1, a2, a3, a4, a5, a6 = _chart_rates(
            x1, x2, x3, e1, e2, e3, drive[2 * i], spring, damper, inv_tau
        )
        b1, b2, b3, b4, b5, b6 = _chart_rates(
            x1 + half * a1,
            x2 + half * a2,
            x3 + half * a3,
            e1 + half * a4,
            e2 + half * a5,
            e3 + half * a6,
            u_mid,
            spring,
            damper,
            inv_tau,
        )
        c1, c2, c3, c4, c5, c6 = _chart_rates(
            x1 + half * b1,
            x2 + half * b2,
            x3 + half * b3,
            e1 + half * b4,
            e2 + half * b5,
            e3 + half * b6,
            u_mid,
            spring,
            damper,
            inv_tau,
        )
        d1, d2, d3, d4, d5, d6 = _chart_rates(
            x1 + h * c1,
            x2 + h * c2,
            x3 + h * c3,
            e1 + h * c4,
            e2 + h * c5,
            e3 + h * c6,
            drive[2 * i + 2],
            spring,
            damper,
            inv_tau,
        )
        sixth = h / 6.0
        x1 += sixth * (a1 + 2.0 * (b1 + c1) + d1)
        x2 += sixth * (a2 + 2.0 * (b2 + c2) + d2)
        x3 += sixth * (a3 + 2.0 * (b3 + c3) + d3)
        e1 += sixth * (a4 + 2.0 * (b4 + c4) + d4)
        e2 += sixth * (a5 + 2.0 * (b5 + c5) + d5)
        e3 += sixth * (a6 + 2.0 * (b6 + c6) + d6)
        norm2 = x1 * x1 + x2 * x2 + x3 * x3
        if norm2 > pi_squared:
            norm = math.sqrt(norm2)
            shorter = (norm - two_pi) / norm
            x1, x2, x3 = x1 * shorter, x2 * shorter, x3 * shorter
        rows[i + 1] = (x1, x2, x3, e1, e2, e3)
    return rows


@kernel
def _broyden_goal(
    wanted: np.ndarray,
    q0: np.ndarray,
    eta0: np.ndarray,
    phase: np.ndarray,
    forcing: np.ndarray,
    sizes: np.ndarray,
    system: tuple[float, float, float],
    jacobian: np.ndarray,
    tolerance: float,
    limit: int,
) -> tuple[np.ndarray, float]:
    """``QuaternionDMP.goal_for_endpoint``'s Broyden iterations, at most ``limit`` rollouts: the
    last goal and the angle (rad) its rollout's end is from ``wanted``. ``forcing`` is η f(s)
    at the stage ``phase``s, ``system`` (τ, K, D)."""
    tau, stiffness, damping = system
    jacobian = jacobian.copy()

    def residual(offset: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        goal = _quaternion_product(_rotation_exp(offset), wanted)
        x0 = _rotation_log(_quaternion_product(q0, _conjugate_one(goal)))
        drive = np.empty((len(phase), 3))
        for i in range(len(phase)):
            for j in range(3):
                drive[i, j] = (stiffness / tau) * (phase[i] * x0[j] + forcing[i, j])
        end = _chart_rk4(x0, eta0, drive, sizes, tau, stiffness, damping)[-1]
        reached = _quaternion_product(_rotation_exp(end[:3]), goal)
        return goal, _rotation_log(_quaternion_product(reached, _conjugate_one(wanted)))

    offset = np.zeros(3)
    goal, r = residual(offset)
    for _ in range(limit - 1):
        if math.sqrt(r @ r) <= tolerance:
            break
        step = -np.linalg.solve(jacobian, r)
        offset = offset + step
        goal, r_next = residual(offset)
        # Broyden's rank-one update: the Jacobian now explains the step just taken.
        jacobian += np.outer(r_next - r - jacobian @ step, step) / (step @ step)
        r = r_next
    return goal, math.sqrt(r @ r)


@kernel
def _quaternion_product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """p ∗ q of two quaternions (w, x, y, z): ``_multiply`` for one pair."""
    return np.array(
        [
            p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
            p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
            p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
            p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0],
        ]
    )


@kernel
def _conjugate_one(q: np.ndarray) -> np.ndarray:
    return np.array([q[0], -q[1], -q[2], -q[3]])


@kernel
def _rotation_exp(rotation: np.ndarray) -> np.ndarray:
    """``_exp`` of one rotation vector."""
    angle = math.sqrt(rotation @ rotation)
    half = 0.5 * angle
    scale = math.sin(half) / angle if angle > 1e-8 else 0.5
    return np.array([math.cos(half), scale * rotation[0], scale * rotation[1], scale * rotation[2]])


@kernel
def _rotation_log(q: np.ndarray) -> np.ndarray:
    """``_log`` of one quaternion."""
    sign = -1.0 if q[0] < 0.0 else 1.0
    w, x, y, z = sign * q[0], sign * q[1], sign * q[2], sign * q[3]
    s = math.sqrt(x * x + y * y + z * z)
    factor = 2.0 * math.atan2(s, w) / s if s > 1e-8 else 2.0
    return np.array([factor * x, factor * y, factor * z])


# --- quaternion algebra on (..., 4) arrays, (w, x, y, z) ---------------------------------------


def _hamilton_table() -> np.ndarray:
    """C with (p ∗ q)_k = Σ_ij C[4i + j, k] p_i q_j for the Hamilton product."""
    table = np.zeros((4, 4, 4))
    for i, j, k, sign in (
        (0, 0, 0, 1), (1, 1, 0, -1), (2, 2, 0, -1), (3, 3, 0, -1),
        (0, 1, 1, 1), (1, 0, 1, 1), (2, 3, 1, 1), (3, 2, 1, -1),
        (0, 2, 2, 1), (1, 3, 2, -1), (2, 0, 2, 1), (3, 1, 2, 1),
        (0, 3, 3, 1), (1, 2, 3, 1), (2, 1, 3, -1), (3, 0, 3, 1),
    ):  # fmt: skip
        table[i, j, k] = sign
    return table.reshape(16, 4)


_HAMILTON = _hamilton_table()


def _multiply(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p ∗ q, broadcast over leading axes."""
    # One outer product and one matrix product: measured 4-5x faster than 16 broadcast products
    # (one quaternion or 71), and the rollout calls this on every plan.
    outer = p[..., :, np.newaxis] * q[..., np.newaxis, :]
    return outer.reshape((*outer.shape[:-2], 16)) @ _HAMILTON


def _conjugate(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def _exp(rotation: np.ndarray) -> np.ndarray:
    """Unit quaternion of rotation vectors (..., 3): (cos(a/2), sin(a/2) r/a)."""
    angle = np.sqrt(np.sum(rotation * rotation, axis=-1, keepdims=True))
    half = 0.5 * angle
    # sin(a/2)/a; below a = 1e-8 it is 1/2 to rounding
    scale = np.full_like(angle, 0.5)
    np.divide(np.sin(half), angle, out=scale, where=angle > 1e-8)
    return np.concatenate([np.cos(half), scale * rotation], axis=-1)


def _log(q: np.ndarray) -> np.ndarray:
    """Rotation vector (..., 3) of the shorter rotation q or −q stands for, angle in [0, π]."""
    q = q * np.where(q[..., :1] < 0.0, -1.0, 1.0)
    w, v = q[..., :1], q[..., 1:]
    s = np.sqrt(np.sum(v * v, axis=-1, keepdims=True))
    # 2 atan2(s, w)/s; below s = 1e-8 (w = 1 to rounding) it is 2 to rounding.
    factor = np.full_like(s, 2.0)
    np.divide(2.0 * np.arctan2(s, w), s, out=factor, where=s > 1e-8)
    return factor * v


def _hemisphere_continuous(q: np.ndarray) -> np.ndarray:
    """Each sample with the sign nearer its predecessor's (q and −q are one orientation)."""
    return _same_hemisphere(q, q[0])


def _same_hemisphere(q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``q`` made continuous, its first sample on ``reference``'s side."""
    # Compiled: numpy's einsum, cumsum and flips cost 35 µs of every rollout. Only the signs
    # of the dot products are used, and consecutive samples of a rollout or a demonstration
    # (and a rollout's first against its start) have dot products near ±1, where any
    # summation order gives the same sign.
    return _continuous_from(
        np.ascontiguousarray(q, dtype=float), np.ascontiguousarray(reference, dtype=float)
    )


@kernel
def _continuous_from(q: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """``_same_hemisphere`` of rows (T,4), T > 0: each sample's sign flipped with every
    predecessor whose dot product with its own successor is negative, then all of them if the
    first one's with ``reference`` is."""
    out = np.empty_like(q)
    sign = 1.0
    for i in range(len(q)):
        if i > 0:
            dot = q[i, 0] * q[i - 1, 0] + q[i, 1] * q[i - 1, 1]
            dot += q[i, 2] * q[i - 1, 2] + q[i, 3] * q[i - 1, 3]
            if dot < 0.0:
                sign = -sign
        for j in range(4):
            out[i, j] = sign * q[i, j]
    first = out[0, 0] * reference[0] + out[0, 1] * reference[1]
    first += out[0, 2] * reference[2] + out[0, 3] * reference[3]
    if first < 0.0:
        for i in range(len(q)):
            for j in range(4):
                out[i, j] = -out[i, j]
    return out


def _unit_quaternions(name: str, value: ArrayLike, n: int | None = None) -> np.ndarray:
    """(n, 4) unit quaternions within ``UNIT_TOLERANCE``, normalised; ValueError otherwise."""
    arr = _finite_array(name, value)
    if arr.ndim != 2 or arr.shape[1] != 4 or (n is not None and arr.shape[0] != n):
        rows = "n" if n is None else str(n)
        raise ValueError(f"{name} must have shape ({rows}, 4) as (w, x, y, z), got {arr.shape}")
    norm = np.linalg.norm(arr, axis=1)
    bad = np.flatnonzero(np.abs(norm - 1.0) > UNIT_TOLERANCE)
    if bad.size:
        raise ValueError(
            f"{name} must be unit quaternions (norm 1 ± {UNIT_TOLERANCE:g}): "
            f"row {int(bad[0])} has norm {float(norm[bad[0]])!r}"
        )
    # Values already unit to rounding are kept, so normalising is idempotent (exact round trip).
    keep = np.abs(norm - 1.0) <= _UNIT_AS_IS
    unit = np.where(keep[:, np.newaxis], arr, arr / norm[:, np.newaxis])
    unit.flags.writeable = False
    return unit


def _unit_quaternion(name: str, value: ArrayLike) -> np.ndarray:
    """One quaternion, as ``_unit_quaternions`` checks and normalises a row."""
    arr = _finite_array(name, value)
    if arr.shape != (4,):
        raise ValueError(f"{name} must have shape (4,) as (w, x, y, z), got {arr.shape}")
    norm = math.sqrt(float(arr @ arr))
    if abs(norm - 1.0) > UNIT_TOLERANCE:
        raise ValueError(
            f"{name} must be a unit quaternion (norm 1 ± {UNIT_TOLERANCE:g}), got norm {norm!r}"
        )
    if abs(norm - 1.0) <= _UNIT_AS_IS:
        return arr
    unit = arr / norm
    unit.flags.writeable = False
    return unit


def _rows(name: str, value: ArrayLike, n: int) -> np.ndarray:
    arr = _finite_array(name, value)
    if arr.shape != (n, 3):
        raise ValueError(f"{name} must have shape ({n}, 3), got {arr.shape}")
    return arr
