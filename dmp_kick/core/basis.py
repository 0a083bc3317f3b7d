"""Phase variable and normalised Gaussian basis of the DMP forcing term (paper eq. 1–2).

The phase s obeys τ ṡ = −α s with s(0) = 1 (eq. 1), so s(t) = exp(−α t / τ) in closed form;
it is never integrated numerically, which keeps it exact at every Runge–Kutta stage time.

The forcing term (eq. 2, normalised by Σφ_i as in Pastor 2009; the paper's Σw_iφ_i is a typo) is

    f(s) = s · Σ w_i φ_i(s) / Σ φ_i(s),    φ_i(s) = exp(−a_i (s − b_i)²).

Centres b_i sit at the phase of equally spaced times in [0, τ] and the widths a_i make
neighbouring Gaussians overlap at ``overlap`` — the same construction as movement_primitives,
so weights are directly comparable (its weights are stiffness × ours).

Beyond t = τ the phase falls below the last centre, where no demonstration data exists and a
normalised Gaussian mixture would extrapolate with its last (often large, alternating)
weights — the source of the 10–40 mm post-τ drift seen in movement_primitives. Here the
normalised mixture is held at its value at the last centre, s(τ) = exp(−α), so for t > τ the
forcing term decays like s itself from the value it had at the end of the demonstration.
"""

import math

import numpy as np
from numpy.typing import ArrayLike

DEFAULT_PHASE_DECAY = math.log(100.0)
"""α: the phase decays to 0.01 at t = τ."""

DEFAULT_OVERLAP = 0.8
"""Value of each Gaussian at its neighbour's centre."""

_PHASES_KEPT = 8
"""Phase arrays whose activations a basis keeps (the oldest goes first)."""


class PhaseBasis:
    """Phase function and normalised Gaussian basis in phase space.

    Parameters
    ----------
    n_bases
        Number of Gaussians (≥ 2).
    phase_decay
        α of the canonical system τ ṡ = −α s (> 0).
    overlap
        Value in (0, 1) each Gaussian takes at the neighbouring centre.
    """

    def __init__(
        self,
        n_bases: int,
        phase_decay: float = DEFAULT_PHASE_DECAY,
        overlap: float = DEFAULT_OVERLAP,
    ) -> None:
        if isinstance(n_bases, bool) or not isinstance(n_bases, int | np.integer) or n_bases < 2:
            raise ValueError(f"n_bases must be an integer >= 2, got {n_bases!r}")
        if not (math.isfinite(phase_decay) and phase_decay > 0.0):
            raise ValueError(f"phase_decay must be finite and > 0, got {phase_decay!r}")
        if not (0.0 < overlap < 1.0):
            raise ValueError(f"overlap must lie in (0, 1), got {overlap!r}")
        self.n_bases = int(n_bases)
        self.phase_decay = float(phase_decay)
        self.overlap = float(overlap)
        centers = np.exp(-self.phase_decay * np.arange(self.n_bases) / (self.n_bases - 1))
        widths = np.empty(self.n_bases)
        widths[:-1] = math.log(1.0 / self.overlap) / np.diff(centers) ** 2
        # The last Gaussian has no right-hand neighbour; reuse the previous width.
        widths[-1] = widths[-2]
        centers.flags.writeable = False
        widths.flags.writeable = False
        self.centers = centers
        self.widths = widths
        # The activations and their normaliser s/Σφ by phase array: a planner evaluates the
        # forcing term at the same stage phases on every plan (one dt and duration).
        self._normalised: dict[bytes, tuple[np.ndarray, np.ndarray]] = {}

    @property
    def final_phase(self) -> float:
        """s(τ) = exp(−α), which is also the last centre."""
        return float(self.centers[-1])

    def phase(self, times: ArrayLike, duration: float) -> np.ndarray:
        """s(t) = exp(−α t / τ) for ``duration`` τ."""
        return np.exp((-self.phase_decay / duration) * np.asarray(times, dtype=float))

    def _activations(self, phase: np.ndarray) -> np.ndarray:
        """Unnormalised φ_i at the held phase, shape (n_bases, n_phases)."""
        held = np.maximum(phase, self.centers[-1])
        # Laid out bases × phases and updated in place: this is the rollout's hot loop.
        act = self.centers[:, np.newaxis] - held
        act *= act
        act *= -self.widths[:, np.newaxis]
        np.exp(act, out=act)
        return act

    def design_matrix(self, phase: ArrayLike) -> np.ndarray:
        """Regressors X with f(s) = X @ w, shape (n_phases, n_bases)."""
        s = np.atleast_1d(np.asarray(phase, dtype=float))
        act = self._activations(s)
        act *= s / act.sum(axis=0)
        return act.T

    def forcing(self, phase: ArrayLike, weights: np.ndarray) -> np.ndarray:
        """f(s) for weights of shape (n_dims, n_bases); returns shape (n_phases, n_dims)."""
        s = np.atleast_1d(np.asarray(phase, dtype=float))
        key = s.tobytes()
        if (cached := self._normalised.get(key)) is None:
            act = self._activations(s)
            norm = s / act.sum(axis=0)
            act.flags.writeable = norm.flags.writeable = False
            if len(self._normalised) >= _PHASES_KEPT:
                del self._normalised[next(iter(self._normalised))]
            self._normalised[key] = cached = (act, norm)
        act, norm = cached
        # Normalising the (n_dims × n_phases) product is cheaper than the activation matrix.
        return ((weights @ act) * norm).T
