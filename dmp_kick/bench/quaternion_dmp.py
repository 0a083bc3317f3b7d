"""Quaternion DMP: fit, rollouts and endpoint goal of one plan, against movement_primitives.

The demonstration is a kicking foot's orientation through a 0.6 s strike at 200 Hz (121
samples): the toe turns 15° (yaw over 0.8 s, cut at contact) and pitches −20° in the back-swing
then +30° through the swing, with a 4° roll; it ends while turning at 1.76 rad/s. A plan rolls
out the strike (0.6 s) and a retraction-length movement (0.7 s) at the planner's 10 ms, after
``goal_for_endpoint`` for a contact orientation turned 30°. movement_primitives'
``CartesianDMP(smooth_scaling=True, alpha_y=25, beta_y=6.25, int_dt=0.001)`` runs in the same
process on the same samples (its position part on zeros).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import format_stats, repeat
from dmp_kick.core.quaternion_dmp import QuaternionDMP

Array = NDArray[np.float64]

DEMO_DT = 0.005
PLAN_DT = 0.01
STRIKE = 0.6
RETRACTION = 0.7
TURN = math.radians(30.0)
ROLLOUT_TARGET = 1e-3  # s per rollout


def _min_jerk(t: Array, t0: float, t1: float, start: float, end: float) -> Array:
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return start + (end - start) * (10 * u**3 - 15 * u**4 + 6 * u**5)


def _about(axis: int, angle: Array) -> Array:
    q = np.zeros((angle.size, 4))
    q[:, 0] = np.cos(angle / 2)
    q[:, 1 + axis] = np.sin(angle / 2)
    return q


def _product(p: Array, q: Array) -> Array:
    w1, x1, y1, z1 = np.moveaxis(p, -1, 0)
    w2, x2, y2, z2 = np.moveaxis(q, -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def _angle(p: Array, q: Array) -> Array:
    """Rotation angle (rad) between orientations, row by row."""
    d = _product(p, q * np.array([1.0, -1.0, -1.0, -1.0]))
    return 2.0 * np.arctan2(np.linalg.norm(d[..., 1:], axis=-1), np.abs(d[..., 0]))


def demonstration() -> tuple[Array, Array]:
    """Times (121,) and foot orientations (121, 4), (w, x, y, z), yaw-pitch-roll order."""
    t = np.arange(round(STRIKE / DEMO_DT) + 1) * DEMO_DT
    deg = math.pi / 180.0
    yaw = _min_jerk(t, 0.0, 0.8, 0.0, 15 * deg)
    pitch = np.where(
        t < 0.3,
        _min_jerk(t, 0.0, 0.3, 0.0, -20 * deg),
        _min_jerk(t, 0.3, 0.75, -20 * deg, 10 * deg),
    )
    roll = _min_jerk(t, 0.1, 0.5, 0.0, 4 * deg)
    return t, _product(_product(_about(2, yaw), _about(1, pitch)), _about(0, roll))


def run(smoke: bool) -> Section:
    from movement_primitives.dmp import CartesianDMP

    repeats, mp_repeats = (1, 1) if smoke else (300, 20)
    times, quaternions = demonstration()
    target = _product(_about(2, np.array([TURN]))[0], quaternions[-1])
    section = Section("quaternion_dmp", "Quaternion DMP: foot orientation of one plan")
    section.add(
        "Foot orientation through a 0.6 s strike at 200 Hz (121 samples; yaw 15°, pitch −20° then"
        " +30°, roll 4°, ending at 1.76 rad/s), 50 bases per axis, K = 156.25, D = 25. A plan"
        " rolls out the strike (0.6 s) and a retraction-length movement (0.7 s) at 10 ms after"
        " `goal_for_endpoint` for a contact orientation turned 30°. movement_primitives"
        " `CartesianDMP(smooth_scaling=True, alpha_y=25, beta_y=6.25, int_dt=0.001)` runs in the"
        " same process (`imitate(allow_final_velocity=True)`, `open_loop`).",
        "",
    )
    fit = repeat(lambda: QuaternionDMP.fit(times, quaternions), repeats)
    dmp = QuaternionDMP.fit(times, quaternions)
    strike = repeat(lambda: dmp.rollout(dt=PLAN_DT), repeats)
    retraction = repeat(lambda: dmp.rollout(dt=PLAN_DT, duration=RETRACTION), repeats)
    endpoint = repeat(lambda: dmp.goal_for_endpoint(target, dt=PLAN_DT), repeats)
    goal = dmp.goal_for_endpoint(target, dt=PLAN_DT)
    endpoint_error = float(_angle(dmp.rollout(dt=PLAN_DT, goal=goal).quaternion[-1], target))
    reproduction = float(_angle(dmp.rollout(dt=DEMO_DT).quaternion, quaternions).max())

    def make_mp() -> CartesianDMP:
        mp = CartesianDMP(
            execution_time=STRIKE,
            dt=PLAN_DT,
            n_weights_per_dim=50,
            int_dt=0.001,
            smooth_scaling=True,
            alpha_y=25.0,
            beta_y=6.25,
        )
        poses = np.hstack([np.zeros((times.size, 3)), quaternions])
        mp.imitate(times, poses, allow_final_velocity=True)
        return mp

    mp_fit = repeat(make_mp, mp_repeats)
    mp = make_mp()
    mp_rollout = repeat(mp.open_loop, mp_repeats)
    mp.dt_ = DEMO_DT
    _, mp_poses = mp.open_loop()
    mp_reproduction = float(_angle(mp_poses[: times.size, 3:], quaternions).max())
    mp.dt_ = PLAN_DT
    mp.configure(goal_y=np.concatenate([np.zeros(3), target]))
    _, mp_turned = mp.open_loop()
    mp_short = float(_angle(mp_turned[round(STRIKE / PLAN_DT), 3:], target))

    rows = [
        ["`QuaternionDMP.fit`", format_stats(fit.wall), format_stats(fit.cpu), ""],
        [
            "`rollout(dt=0.01)`, 0.6 s strike",
            format_stats(strike.wall),
            format_stats(strike.cpu),
            f"reproduction at 200 Hz: {1e6 * reproduction:.1f} µrad max",
        ],
        [
            "`rollout(dt=0.01, duration=0.7)`",
            format_stats(retraction.wall),
            format_stats(retraction.cpu),
            "",
        ],
        [
            "`goal_for_endpoint(dt=0.01)`, 30° turn",
            format_stats(endpoint.wall),
            format_stats(endpoint.cpu),
            f"end {endpoint_error:.1e} rad from the target",
        ],
        ["mp `imitate`", format_stats(mp_fit.wall), format_stats(mp_fit.cpu), ""],
        [
            "mp `open_loop` (dt 0.01, int_dt 0.001)",
            format_stats(mp_rollout.wall),
            format_stats(mp_rollout.cpu),
            f"reproduction: {1e3 * mp_reproduction:.1f} mrad max; the plain goal turned 30°"
            f" ends {1e3 * mp_short:.1f} mrad short",
        ],
    ]
    section.table(["operation", "wall ms", "CPU ms", "accuracy"], rows)
    slowest = max(strike.wall.median, retraction.wall.median)
    section.checks.append(
        Check(
            "quaternion DMP rollout (0.7 s at 10 ms)",
            f"{1e3 * slowest:.2f} ms median",
            f"< {1e3 * ROLLOUT_TARGET:.0f} ms per rollout",
            slowest < ROLLOUT_TARGET,
        )
    )
    section.add(
        "The rollout is RK4 in the goal's exponential chart on Python floats (one step per 10 ms"
        " sample, the phase at the true stage times); mp steps Euler substeps of 1 ms, whose"
        " phase at each substep's end makes its O(int_dt) error. `goal_for_endpoint` costs one"
        " rollout to τ per Broyden iteration (3–4 here)."
    )
    return section
