"""DMP fit and rollout against movement_primitives' ``DMP(smooth_scaling=True)``, same process.

The demonstration and settings are those of shared/reference/dmp_peers.md §3: a 3-D kick foot
path of 1 s at 500 Hz (501 samples), 50 bases per dimension, K = 156.25, D = 25 (mp's
alpha_y = 25, beta_y = 6.25), mp's Euler substep 1 ms. Both libraries fit the same samples;
the reproduction error is the RMS over the samples of ‖x(t) − x_demo(t)‖, aligned by time.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import Timing, format_stats, repeat
from dmp_kick.core.dmp import DMP

Array = NDArray[np.float64]

DT = 0.002
DURATION = 1.0
N_BASES = 50
STEPPERS = ("rk4-cython", "euler-cython")
SPEEDUP_TARGET = 10.0
ERROR_RATIO_TARGET = 1.0 / 50.0


def _min_jerk(t: Array, start: float, end: float, t0: float, t1: float) -> Array:
    """Quintic minimum-jerk segment from ``start`` at t0 to ``end`` at t1, held outside."""
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return start + (end - start) * (10 * u**3 - 15 * u**4 + 6 * u**5)


def demonstration() -> tuple[Array, Array]:
    """Times (501,) and positions (501, 3) of the dmp_peers.md §3 kick foot path."""
    t = np.arange(round(DURATION / DT) + 1) * DT
    x = np.where(t <= 0.4, _min_jerk(t, 0.0, -0.12, 0.0, 0.4), _min_jerk(t, -0.12, 0.30, 0.4, 1.0))
    y = _min_jerk(t, 0.0, 0.03, 0.0, 1.0)
    z = 0.06 * np.sin(np.pi * t) ** 2 + _min_jerk(t, 0.0, 0.03, 0.0, 1.0)
    return t, np.column_stack([x, y, z])


def _rms_error(times: Array, positions: Array, demo_t: Array, demo_x: Array) -> float:
    """RMS of the position error at the demonstration's times (mp's grid may differ by one)."""
    index = np.round(times / DT).astype(int)
    keep = (index >= 0) & (index < len(demo_t)) & np.isclose(times, index * DT, atol=1e-9)
    error = positions[keep] - demo_x[index[keep]]
    return float(np.sqrt(np.mean(np.sum(error**2, axis=1))))


def run(smoke: bool) -> Section:
    from movement_primitives import dmp as mp_dmp

    fits, rollouts, mp_repeats = (1, 1, 1) if smoke else (300, 500, 50)
    times, positions = demonstration()
    section = Section("dmp", "DMP: fit and 500-step rollout vs movement_primitives")
    section.add(
        "3-D demonstration, 1 s at 500 Hz (501 samples, the kick path of"
        " shared/reference/dmp_peers.md §3), 50 bases per dimension, K = 156.25, D = 25."
        " movement_primitives `DMP(smooth_scaling=True, alpha_y=25, beta_y=6.25, int_dt=0.001)`"
        " runs in the same process; its fit is `imitate`, its rollout `open_loop`."
        " Reproduction error: RMS over the samples of ‖x − x_demo‖.",
        "",
    )

    ours_fit = repeat(lambda: DMP.fit(times, positions, n_bases=N_BASES), fits)
    dmp = DMP.fit(times, positions, n_bases=N_BASES)
    ours_rollout = repeat(lambda: dmp.rollout(dt=DT), rollouts)
    trajectory = dmp.rollout(dt=DT)
    if len(trajectory.times) != 501:
        raise RuntimeError(f"rollout gave {len(trajectory.times)} samples, expected 501")
    ours_error = _rms_error(trajectory.times, trajectory.position, times, positions)

    def make_mp() -> mp_dmp.DMP:
        mp = mp_dmp.DMP(
            n_dims=3,
            execution_time=DURATION,
            dt=DT,
            n_weights_per_dim=N_BASES,
            int_dt=0.001,
            smooth_scaling=True,
            alpha_y=25.0,
            beta_y=6.25,
        )
        mp.imitate(times, positions)
        return mp

    mp_fit = repeat(make_mp, mp_repeats)
    mp = make_mp()
    mp.configure(start_y=positions[0], goal_y=positions[-1])
    mp_results: dict[str, tuple[Timing, float]] = {}
    for stepper in STEPPERS:
        timing = repeat(lambda s=stepper: mp.open_loop(step_function=s), mp_repeats)
        mp_times, mp_positions = mp.open_loop(step_function=stepper)
        mp_results[stepper] = (timing, _rms_error(mp_times, mp_positions, times, positions))

    rows = [
        ["dmp_kick `DMP.fit`", format_stats(ours_fit.wall), format_stats(ours_fit.cpu), ""],
        [
            "dmp_kick `DMP.rollout(dt=0.002)`",
            format_stats(ours_rollout.wall),
            format_stats(ours_rollout.cpu),
            f"{1e6 * ours_error:.2f} µm",
        ],
        ["mp `imitate`", format_stats(mp_fit.wall), format_stats(mp_fit.cpu), ""],
    ]
    for stepper, (timing, error) in mp_results.items():
        rows.append(
            [
                f"mp `open_loop('{stepper}')`",
                format_stats(timing.wall),
                format_stats(timing.cpu),
                f"{1e6 * error:.1f} µm",
            ]
        )
    section.table(["operation", "wall ms", "CPU ms", "reproduction RMS"], rows)

    ratio_rows = []
    for stepper, (timing, error) in mp_results.items():
        speedup = timing.wall.median / ours_rollout.wall.median
        total = (mp_fit.wall.median + timing.wall.median) / (
            ours_fit.wall.median + ours_rollout.wall.median
        )
        error_ratio = ours_error / error
        ratio_rows.append([stepper, f"{speedup:.0f}×", f"{total:.1f}×", f"1/{1 / error_ratio:.0f}"])
        section.checks.append(
            Check(
                f"DMP rollout vs mp {stepper}",
                f"{speedup:.0f}× faster, error 1/{1 / error_ratio:.0f} of mp's",
                f"≥ {SPEEDUP_TARGET:.0f}× faster at ≤ 1/{1 / ERROR_RATIO_TARGET:.0f} of the error",
                speedup >= SPEEDUP_TARGET and error_ratio <= ERROR_RATIO_TARGET,
            )
        )
    section.add("Ratios (medians of wall time; error = ours / mp's):", "")
    section.table(
        ["mp stepper", "rollout speed-up", "fit + rollout speed-up", "error ratio"], ratio_rows
    )
    section.add(
        "Why the errors differ: mp's steppers evaluate the phase one step ahead"
        " (dmp_peers.md §2 item 1), an O(dt) error of about peak speed × dt; dmp_kick"
        " integrates with the exact phase at the RK4 stage times, so what remains is the fit."
        " Why the times differ: mp steps 500 times through Python/Cython per rollout;"
        " dmp_kick evaluates the forcing term on all stage times at once and runs the exact RK4"
        " recurrence as one second-order IIR filter (`scipy.signal.lfilter`)."
    )
    return section
