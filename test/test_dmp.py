"""DMP core: reproduction, integrator exactness and order, movement_primitives as a differential
reference, generalisation (goal, start, duration), stepping, endpoint goals, serialisation."""

import itertools
import math

import numpy as np
import pytest
import yaml
from movement_primitives.dmp import DMP as MPDMP
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from dmp_kick.core.basis import PhaseBasis
from dmp_kick.core.dmp import DMP, FORMAT_VERSION, DemoFitter

DT = 0.002
K, D = 156.25, 25.0
ALPHA = math.log(100.0)


def min_jerk(t, t0, t1, a, b):
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return a + (b - a) * (10 * u**3 - 15 * u**4 + 6 * u**5)


def kick(t, z_rise=0.03):
    """dmp_peers.md §3: back-swing and forward swing in x, drift in y, sin² plus a rise in z."""
    t = np.asarray(t, dtype=float)
    x = np.where(t < 0.4, min_jerk(t, 0.0, 0.4, 0.0, -0.12), min_jerk(t, 0.4, 1.0, -0.12, 0.30))
    y = min_jerk(t, 0.0, 1.0, 0.0, 0.03)
    z = 0.06 * np.sin(np.pi * t) ** 2 + min_jerk(t, 0.0, 1.0, 0.0, z_rise)
    return np.stack([x, y, z], axis=1)


def kick_velocity(t, z_rise=0.03):
    return (kick(t + 1e-6, z_rise) - kick(t - 1e-6, z_rise)) / 2e-6


T_DEMO = np.arange(501) * DT
Y_DEMO = kick(T_DEMO)


@pytest.fixture(scope="module")
def dmp():
    return DMP.fit(T_DEMO, Y_DEMO)


def rms(a, b):
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


def plain_rk4(dmp, times, *, start, goal, duration, velocity, forcing=None, phase_lead=0.0):
    """Textbook per-step RK4 of eq. 1 in (x, v = τẋ); independent of the module's integrator.

    ``phase_lead`` evaluates the phase that much later than the stage time (movement_primitives'
    steppers lead by one step)."""
    forcing = dmp.forcing if forcing is None else forcing
    start, goal = np.asarray(start, float), np.asarray(goal, float)

    def rhs(t, x, v):
        s = math.exp(-dmp.phase_decay * (t + phase_lead) / duration)
        f = forcing(np.array([s]))[0]
        dv = (K * (goal - x) - D * v - K * (goal - start) * s + K * f) / duration
        return v / duration, dv

    x, v = start.copy(), duration * np.asarray(velocity, float)
    xs, vs = [x], [v]
    for t0, t1 in itertools.pairwise(times):
        h = t1 - t0
        k1 = rhs(t0, x, v)
        k2 = rhs(t0 + h / 2, x + h / 2 * k1[0], v + h / 2 * k1[1])
        k3 = rhs(t0 + h / 2, x + h / 2 * k2[0], v + h / 2 * k2[1])
        k4 = rhs(t1, x + h * k3[0], v + h * k3[1])
        x = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v = v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        xs.append(x)
        vs.append(v)
    return np.array(xs), np.array(vs) / duration


def exact(forcing, times, *, start, goal, duration, velocity, phase_decay=ALPHA):
    """DOP853 at rtol = atol = 1e-12 of eq. 1 with a forcing f(s) -> (n_dims,)."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    n = start.size

    def rhs(t, z):
        x, v = z[:n], z[n:]
        s = math.exp(-phase_decay * t / duration)
        dv = (K * (goal - x) - D * v - K * (goal - start) * s + K * forcing(s)) / duration
        return np.concatenate([v / duration, dv])

    z0 = np.concatenate([start, duration * np.asarray(velocity, float)])
    sol = solve_ivp(
        rhs, (0.0, times[-1]), z0, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=times
    )
    assert sol.success
    return sol.y[:n].T


def mp_dmp():
    mp = MPDMP(
        n_dims=3,
        execution_time=1.0,
        dt=DT,
        n_weights_per_dim=50,
        smooth_scaling=True,
        alpha_y=D,
        beta_y=K / D,
    )
    mp.imitate(T_DEMO, Y_DEMO)
    return mp


# --- reproduction -------------------------------------------------------------------------------


def test_reproduces_kick_demonstration(dmp):
    out = dmp.rollout(dt=DT)
    assert out.times.shape == (501,) and out.position.shape == (501, 3)
    error = np.linalg.norm(out.position - Y_DEMO, axis=1)
    assert rms(out.position, Y_DEMO) <= 20e-6  # measured 1.3 µm
    assert error[-1] <= 10e-6  # measured 0.9 µm
    assert np.abs(out.velocity - kick_velocity(T_DEMO)).max() <= 2e-3  # 1.3 m/s peak
    assert np.allclose(dmp.start, Y_DEMO[0]) and np.allclose(dmp.goal, Y_DEMO[-1])
    assert dmp.duration == pytest.approx(1.0)


def test_strike_keeps_initial_and_final_velocity():
    # A segment that starts in the back-swing and ends mid forward swing, like a ball contact.
    keep = (T_DEMO >= 0.1 - 1e-9) & (T_DEMO <= 0.85 + 1e-9)
    times, positions = T_DEMO[keep], Y_DEMO[keep]
    truth = kick_velocity(times)
    strike = DMP.fit(times, positions)
    assert np.abs(strike.initial_velocity - truth[0]).max() <= 1e-6
    assert np.abs(strike.final_velocity - truth[-1]).max() <= 1e-6
    assert np.linalg.norm(truth[-1]) > 0.7
    out = strike.rollout(dt=DT)
    assert out.times[-1] == pytest.approx(0.75)
    assert rms(out.position, positions) <= 20e-6  # measured 0.5 µm
    assert np.abs(out.velocity[0] - strike.initial_velocity).max() <= 1e-15
    assert np.abs(out.velocity[-1] - truth[-1]).max() <= 1e-4  # measured 5 µm/s


def test_noisy_non_uniform_demonstration():
    rng = np.random.default_rng(7)
    times = T_DEMO.copy()
    times[1:-1] += rng.uniform(-0.4, 0.4, times.size - 2) * DT  # recorder jitter
    truth = kick(times)
    noise = 1e-4  # 0.1 mm, motion-capture-like
    noisy = truth + rng.normal(0.0, noise, truth.shape)
    smoothed = DMP.fit(times, noisy, smoothing=noise)
    out = smoothed.rollout(times=times)
    assert rms(out.position, truth) <= 0.1e-3  # measured 0.04 mm
    assert np.linalg.norm(out.position[-1] - truth[-1]) <= 0.3e-3  # measured 0.09 mm
    assert np.abs(out.velocity - kick_velocity(times)).max() <= 0.05  # of 1.3 m/s; measured 0.008
    # Interpolating the noise instead turns it into garbage accelerations.
    raw = DMP.fit(times, noisy).rollout(times=times)
    assert rms(raw.position, truth) > 3 * rms(out.position, truth)


def test_fitter_reuse_matches_one_shot_fit(dmp):
    fitter = DemoFitter(T_DEMO)
    assert np.array_equal(fitter.fit(Y_DEMO).weights, dmp.weights)
    shift = np.array([0.1, 0.0, 0.0])
    shifted = fitter.fit(Y_DEMO + shift)  # a translation only moves start and goal
    assert np.allclose(shifted.weights, dmp.weights, rtol=0, atol=1e-7)
    moved = shifted.rollout(dt=DT).position - shift
    assert np.abs(moved - dmp.rollout(dt=DT).position).max() <= 1e-10


# --- integrator -----------------------------------------------------------------------------------


def test_rollout_equals_plain_rk4_bit_level(dmp):
    start, goal, v0 = [-0.02, 0.01, 0.0], [0.35, 0.01, 0.04], [0.1, -0.2, 0.3]
    out = dmp.rollout(dt=DT, end_time=1.5, start=start, goal=goal, initial_velocity=v0)
    ref_x, ref_v = plain_rk4(dmp, out.times, start=start, goal=goal, duration=1.0, velocity=v0)
    assert np.abs(out.position - ref_x).max() <= 1e-12
    assert np.abs(out.velocity - ref_v).max() <= 1e-12


def test_non_uniform_times_equal_plain_rk4(dmp):
    rng = np.random.default_rng(3)
    times = np.concatenate([[0.0], np.cumsum(rng.uniform(0.5, 1.5, 400) * 0.0025)])
    out = dmp.rollout(times=times, goal=[0.2, 0.0, 0.05])
    ref_x, ref_v = plain_rk4(
        dmp,
        times,
        start=dmp.start,
        goal=[0.2, 0.0, 0.05],
        duration=1.0,
        velocity=dmp.initial_velocity,
    )
    assert np.abs(out.position - ref_x).max() <= 1e-12
    assert np.abs(out.velocity - ref_v).max() <= 1e-12


def test_acceleration_is_the_ode_right_hand_side(dmp):
    out = dmp.rollout(dt=DT)
    s = dmp.basis.phase(out.times, 1.0)[:, None]
    x0, g = dmp.start, dmp.goal
    rhs = K * (g - out.position) - D * out.velocity - K * (g - x0) * s + K * dmp.forcing(s[:, 0])
    assert np.abs(out.acceleration - rhs).max() <= 1e-11
    # and it is the demonstrated acceleration (peak 6.7 m/s²) except at x's jerk step at 0.4 s,
    # a kink 50 Gaussians round off
    demo_acc = (kick(T_DEMO + 1e-4) - 2 * Y_DEMO + kick(T_DEMO - 1e-4)) / 1e-8
    acc_error = np.abs(out.acceleration - demo_acc)
    assert rms(out.acceleration, demo_acc) <= 0.06  # measured 0.043 m/s²
    assert acc_error.max() <= 0.6 and np.argmax(acc_error[:, 0]) == 200


def order_of(errors):
    return [math.log2(a / b) for a, b in itertools.pairwise(errors)]


def test_rk4_order_four_against_matrix_exponential():
    # Zero weights: eq. 1 is linear and autonomous in (x, v, s, 1) and expm solves it exactly.
    start, goal, v0, tau = 0.1, 0.4, 0.5, 1.0
    zero = DMP(np.zeros((1, 10)), duration=tau, start=[start], goal=[goal], initial_velocity=[v0])
    a = (
        np.array(
            [
                [0.0, 1.0, 0.0, 0.0],
                [-K, -D, -K * (goal - start), K * goal],
                [0.0, 0.0, -ALPHA, 0.0],
                [0.0, 0.0, 0.0, 0.0],
            ]
        )
        / tau
    )
    times = np.arange(101) * 0.01
    truth = np.array([(expm(a * t) @ [start, tau * v0, 1.0, 1.0])[0] for t in times])
    errors = [np.abs(zero.rollout(dt=0.01 / n).position[::n, 0] - truth).max() for n in (1, 2, 4)]
    assert all(3.8 <= p <= 4.2 for p in order_of(errors)), (errors, order_of(errors))


def test_rk4_order_four_with_forcing(dmp):
    times = np.arange(101) * 0.01
    truth = exact(
        lambda s: dmp.forcing(np.array([s]))[0],
        times,
        start=dmp.start,
        goal=dmp.goal,
        duration=1.0,
        velocity=dmp.initial_velocity,
    )
    errors = [np.abs(dmp.rollout(dt=0.01 / n).position[::n] - truth).max() for n in (1, 2, 4)]
    assert all(3.8 <= p <= 4.2 for p in order_of(errors)), (errors, order_of(errors))


def test_time_grid_at_awkward_rate(dmp):
    out = dmp.rollout(dt=1.0 / 103.0)  # arange(0, T + dt, dt) gives 105 samples here
    assert out.times.size == 104
    assert out.times[-1] == pytest.approx(1.0, abs=1e-12)


# --- movement_primitives as a differential reference ------------------------------------------


def test_basis_matches_movement_primitives():
    mp = mp_dmp()
    basis = PhaseBasis(50)
    assert np.allclose(basis.centers, mp.forcing_term.centers, rtol=1e-14, atol=0)
    assert np.allclose(basis.widths, mp.forcing_term.widths, rtol=1e-12, atol=0)
    assert basis.phase_decay == pytest.approx(mp.forcing_term.alpha_z, rel=1e-15)


def test_forcing_matches_movement_primitives_for_identical_weights():
    mp = mp_dmp()
    ours = DMP(mp.forcing_term.weights_ / K, duration=1.0, start=Y_DEMO[0], goal=Y_DEMO[-1])
    s = mp.forcing_term.phase(T_DEMO)
    theirs = mp.forcing_term.forcing_term(s).T
    assert np.abs(K * ours.forcing(s) - theirs).max() <= 1e-12 * np.abs(theirs).max()


def test_fit_matches_movement_primitives_with_its_targets():
    # movement_primitives differentiates with np.gradient and zeroes the final velocity and
    # acceleration; with the same targets both ridge fits give the same forcing term.
    mp = mp_dmp()
    vel = np.gradient(Y_DEMO, T_DEMO, axis=0)
    vel[-1] = 0.0
    acc = np.gradient(vel, T_DEMO, axis=0)
    acc[-1] = 0.0
    ours = DMP.fit(T_DEMO, Y_DEMO, velocities=vel, accelerations=acc)
    s = mp.forcing_term.phase(T_DEMO)
    theirs = mp.forcing_term.forcing_term(s).T
    # measured: forcing 3e-11 relative, weights 2.5e-7 of |w_mp| ≤ 1823
    assert np.abs(K * ours.forcing(s) - theirs).max() <= 1e-9 * np.abs(theirs).max()
    assert np.allclose(K * ours.weights, mp.forcing_term.weights_, rtol=0, atol=1e-5)


def test_rollout_matches_exact_solution_of_movement_primitives_system():
    mp = mp_dmp()
    ours = DMP(mp.forcing_term.weights_ / K, duration=1.0, start=Y_DEMO[0], goal=Y_DEMO[-1])
    mp_forcing = mp.forcing_term.forcing_term
    truth = exact(
        lambda s: mp_forcing(s)[:, 0] / K,
        T_DEMO,
        start=Y_DEMO[0],
        goal=Y_DEMO[-1],
        duration=1.0,
        velocity=[0, 0, 0],
    )
    out = ours.rollout(dt=DT, initial_velocity=[0, 0, 0])
    assert np.abs(out.position - truth).max() <= 1e-6  # measured ≈ 3e-10 m
    # movement_primitives' own RK4 is ≈ 2.6 mm off its ODE: its phase leads by one step ...
    mp_times, mp_y = mp.open_loop()
    assert mp_times.size == 501
    mp_error = np.abs(mp_y - truth).max()
    assert 1e-3 <= mp_error <= 5e-3
    # ... which a textbook RK4 with the phase shifted by +dt reproduces to rounding.
    led, _ = plain_rk4(
        ours,
        T_DEMO,
        start=Y_DEMO[0],
        goal=Y_DEMO[-1],
        duration=1.0,
        velocity=[0, 0, 0],
        forcing=lambda s: mp_forcing(s).T / K,
        phase_lead=DT,
    )
    assert np.abs(led - mp_y).max() <= 1e-9


# --- generalisation -------------------------------------------------------------------------------


def test_converges_after_tau_without_drift(dmp):
    out = dmp.rollout(dt=DT, end_time=3.0)
    after = np.abs(out.position[500:] - dmp.goal).max(axis=0)
    # x ends at rest: nothing moves it. z ends with 1.2 m/s² (sin² minimum), which decays with
    # the phase: a few mm of bounded, demonstrated dynamics, not extrapolation.
    assert after[0] <= 0.5e-3 and after[1] <= 0.05e-3 and after[2] <= 4e-3
    assert np.abs(out.position[-1] - dmp.goal).max() <= 5e-6
    # Extrapolating the normalised mixture below the last centre (what the held phase avoids)
    # drifts by ≈ 22 mm, as dmp_peers.md §2 item 4 reports for movement_primitives.
    basis = dmp.basis

    def raw_mixture(s):
        act = np.exp(-basis.widths * (s[:, None] - basis.centers) ** 2)
        return s[:, None] * (act @ dmp.weights.T) / act.sum(axis=1, keepdims=True)

    drift, _ = plain_rk4(
        dmp,
        out.times,
        start=dmp.start,
        goal=dmp.goal,
        duration=1.0,
        velocity=[0, 0, 0],
        forcing=raw_mixture,
    )
    assert np.abs(drift[500:, 0] - dmp.goal[0]).max() >= 15e-3


def test_goal_equal_to_start_in_one_dimension():
    # The foot returns to the floor: z_goal == z_start exactly.
    positions = kick(T_DEMO, z_rise=0.0)
    positions[-1, 2] = 0.0  # sin²(π) is 1e-33, not 0
    flat = DMP.fit(T_DEMO, positions)
    assert flat.goal[2] == flat.start[2]
    assert np.abs(flat.weights).max() <= 50.0  # no 1/(g − x0): measured 12
    assert rms(flat.rollout(dt=DT).position, positions) <= 20e-6
    raised = flat.goal + np.array([0.0, 0.0, 0.02])
    out = flat.rollout(dt=DT, end_time=3.0, goal=raised)
    assert np.all(np.isfinite(out.position))
    # At τ the Pastor term still holds back s(τ) = 1 % of the shift, plus lag: measured 0.5 mm.
    assert abs(out.position[500, 2] - raised[2]) <= 0.03 * 0.02
    assert np.abs(out.position[-1] - raised).max() <= 5e-6
    assert out.position[:, 2].max() <= 0.06 + 0.02 + 0.002  # swing height kept, not blown up


def test_new_goal_nearer_than_start(dmp):
    nearer = np.array([0.10, 0.03, 0.03])  # 0.2 m shorter forward swing
    shift = 0.2
    out = dmp.rollout(dt=DT, end_time=3.0, goal=nearer)
    overshoot = out.position[:, 0].max() - nearer[0]
    assert 0.0 <= overshoot <= 0.03 * shift  # measured 5.3 mm, then it settles
    assert abs(out.position[500, 0] - nearer[0]) <= 0.03 * shift
    assert np.abs(out.position[-1] - nearer).max() <= 5e-6
    assert np.abs(out.acceleration).max() <= 8.5  # measured 7.6; demo peak 6.8 m/s²


def test_half_duration_is_the_time_compressed_rollout(dmp):
    slow = dmp.rollout(dt=DT, goal=[0.25, 0.0, 0.05], start=[0.01, 0.0, 0.0])
    fast = dmp.rollout(dt=DT / 2, duration=0.5, goal=[0.25, 0.0, 0.05], start=[0.01, 0.0, 0.0])
    assert np.allclose(fast.times * 2, slow.times, rtol=0, atol=1e-12)
    assert np.abs(fast.position - slow.position).max() <= 1e-12
    assert np.abs(fast.velocity - 2 * slow.velocity).max() <= 1e-11
    assert np.abs(fast.acceleration - 4 * slow.acceleration).max() <= 1e-9


# --- stepping -------------------------------------------------------------------------------------


def test_stepper_equals_rollout(dmp):
    goal, start = [0.32, 0.02, 0.04], [0.0, -0.01, 0.0]
    out = dmp.rollout(dt=DT, end_time=1.2, goal=goal, start=start)
    stepper = dmp.stepper(goal=goal, start=start)
    states = [stepper.state] + [stepper.step(DT) for _ in range(out.times.size - 1)]
    assert np.abs(np.array([s.position for s in states]) - out.position).max() <= 1e-12
    assert np.abs(np.array([s.velocity for s in states]) - out.velocity).max() <= 1e-12
    assert np.abs(np.array([s.acceleration for s in states]) - out.acceleration).max() <= 1e-10
    assert stepper.time == pytest.approx(out.times[-1], abs=1e-12)


def test_stepper_with_varying_dt_equals_rollout_at_those_times(dmp):
    steps = np.tile([0.001, 0.003, 0.002], 200)
    times = np.concatenate([[0.0], np.cumsum(steps)])
    out = dmp.rollout(times=times)
    stepper = dmp.stepper()
    positions = [stepper.state.position] + [stepper.step(h).position for h in steps]
    assert np.abs(np.array(positions) - out.position).max() <= 1e-12


def test_online_goal_change_moves_the_endpoint(dmp):
    new_goal = dmp.goal + np.array([0.05, -0.02, 0.01])
    stepper = dmp.stepper()
    path = [stepper.step(DT).position for _ in range(250)]
    path += [stepper.step(DT, goal=new_goal).position for _ in range(1250)]
    path = np.array(path)
    assert np.array_equal(stepper.goal, new_goal)
    assert np.abs(np.diff(path, axis=0)).max() <= 1.4 * DT * 1.5  # continuous: ≤ peak speed·dt
    assert np.linalg.norm(path[499] - new_goal) <= 0.05 * np.linalg.norm(new_goal - dmp.goal)
    assert np.abs(path[-1] - new_goal).max() <= 10e-6


# --- hitting a point ------------------------------------------------------------------------------


def test_goal_for_endpoint_hits_the_target(dmp):
    target = np.array([0.35, -0.02, 0.05])
    start = [-0.02, 0.01, 0.0]
    goal = dmp.goal_for_endpoint(target, dt=DT, start=start)
    assert np.abs(dmp.rollout(dt=DT, goal=goal, start=start).position[-1] - target).max() <= 1e-9
    # also for a faster kick and with an initial velocity
    goal = dmp.goal_for_endpoint(target, dt=DT, duration=0.8, initial_velocity=[0.1, 0, 0])
    out = dmp.rollout(dt=DT, goal=goal, duration=0.8, initial_velocity=[0.1, 0, 0])
    assert out.times[-1] == pytest.approx(0.8)
    assert np.abs(out.position[-1] - target).max() <= 1e-9


def test_goal_for_endpoint_on_given_times(dmp):
    times = np.concatenate([np.arange(400) * 0.0025, [1.0, 1.1, 1.3]])
    target = [0.30, 0.0, 0.0]
    goal = dmp.goal_for_endpoint(target, times=times)
    out = dmp.rollout(times=times, goal=goal)
    assert np.abs(out.position[400] - target).max() <= 1e-9
    with pytest.raises(ValueError, match="not on the time grid"):
        dmp.goal_for_endpoint(target, dt=0.003)


# --- serialisation --------------------------------------------------------------------------------


def test_round_trip_is_exact(dmp):
    data = dmp.to_dict()
    assert data["format_version"] == FORMAT_VERSION
    text = yaml.safe_dump(data)
    again = DMP.from_dict(yaml.safe_load(text))
    assert again.to_dict() == data
    assert np.array_equal(again.weights, dmp.weights)
    assert np.array_equal(again.basis.centers, dmp.basis.centers)
    assert np.array_equal(again.rollout(dt=DT).position, dmp.rollout(dt=DT).position)


def _broken(dmp, **changes):
    data = dmp.to_dict()
    for key, value in changes.items():
        if value is ...:
            del data[key]
        else:
            data[key] = value
    return data


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"format_version": 3}, "unsupported format_version 3"),
        ({"format_version": "1"}, "unsupported format_version"),
        ({"weights": ...}, "missing key.*weights"),
        ({"goal": ..., "tau": 1.0}, "missing key.*goal"),
        ({"tau": 1.0}, "unknown key.*tau"),
        ({"n_dims": 2}, r"weights must have shape \(n_dims, n_bases\) = \(2, 50\)"),
        ({"start": [0.0, 0.0]}, r"start must have shape \(3,\)"),
        ({"weights": [[math.nan] * 50] * 3}, "weights contains non-finite"),
        ({"weights": [[0.0] * 50, [0.0] * 49, [0.0] * 50]}, "weights must be numeric"),
        ({"goal": ["a", 0.0, 0.0]}, "goal must be numeric"),
        ({"duration": -1.0}, "duration must be > 0"),
        ({"stiffness": True}, "stiffness must be a real number"),
        ({"overlap": 1.5}, r"overlap must lie in \(0, 1\)"),
        ({"n_bases": 1, "weights": [[0.0]] * 3}, "n_bases must be an integer >= 2"),
        ({"final_velocity": [0.0, math.inf, 0.0]}, "final_velocity contains non-finite"),
        ({"goal_velocity": [0.0, 0.0]}, r"goal_velocity must have shape \(3,\)"),
        ({"goal_velocity": ...}, "missing key.*goal_velocity"),
    ],
)
def test_from_dict_rejects_bad_data(dmp, changes, message):
    with pytest.raises(ValueError, match=message):
        DMP.from_dict(_broken(dmp, **changes))


def test_from_dict_rejects_non_mapping():
    with pytest.raises(ValueError, match="must be a mapping"):
        DMP.from_dict([1, 2, 3])


# --- argument checks ------------------------------------------------------------------------------


def test_rollout_argument_errors(dmp):
    with pytest.raises(ValueError, match="exactly one of dt or times"):
        dmp.rollout(dt=DT, times=T_DEMO)
    with pytest.raises(ValueError, match="must start at 0"):
        dmp.rollout(times=T_DEMO + 0.1)
    with pytest.raises(ValueError, match=r"goal must have shape \(3,\)"):
        dmp.rollout(dt=DT, goal=[0.0, 0.0])
    with pytest.raises(ValueError, match="give both velocities and accelerations"):
        DMP.fit(T_DEMO, Y_DEMO, velocities=Y_DEMO)
    with pytest.raises(ValueError, match="strictly increasing"):
        DMP.fit(T_DEMO[::-1], Y_DEMO)


# --- contact velocity (moving goal) -------------------------------------------------------------


def moving_goal_exact(dmp, times, *, start, goal, goal_velocity, duration, velocity):
    """DOP853 of the moving-goal system written out from the module docstring, independent of
    the module's drive and integrator: g_m = g + ġ T Q((t − τ + T)/T), T = w τ,
    Q(u) = −u³(1 − u)(4 − 3u)."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    goal_velocity = np.asarray(goal_velocity, float)
    n = start.size

    window = dmp.goal_velocity_window * duration

    def rhs(t, z):
        x, v = z[:n], z[n:]
        u = min(max((t - duration + window) / window, 0.0), 1.0)
        q = -(u**3) * (1 - u) * (4 - 3 * u)
        dq = -12 * u**2 + 28 * u**3 - 15 * u**4
        ddq = -24 * u + 84 * u**2 - 60 * u**3
        if t > duration:
            q = dq = ddq = 0.0
        g_m = goal + goal_velocity * window * q
        gd_m = goal_velocity * dq
        gdd_m = goal_velocity * ddq / window
        s = math.exp(-dmp.phase_decay * t / duration)
        f = dmp.forcing(np.array([s]))[0]
        dv = (
            K * (g_m - x)
            - D * (v - duration * gd_m)
            - K * (goal - start) * s
            + K * f
            + duration**2 * gdd_m
        ) / duration
        return np.concatenate([v / duration, dv])

    z0 = np.concatenate([start, duration * np.asarray(velocity, float)])
    sol = solve_ivp(
        rhs, (0.0, times[-1]), z0, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=times
    )
    assert sol.success
    return sol.y[:n].T, sol.y[n:].T / duration


STRIKE = T_DEMO <= 0.7  # the kick up to its fastest forward instant, which ends with speed


@pytest.fixture(scope="module", params=[1.0, 0.3], ids=["whole", "last-30%"])
def strike_dmp(request):
    return DMP.fit(
        T_DEMO[STRIKE], Y_DEMO[STRIKE], moving_goal=True, goal_velocity_window=request.param
    )


def test_a_window_keeps_the_path_before_it(strike_dmp):
    goal, _, goal_velocity = strike_dmp.goal_for_contact([0.3, 0.0, 0.03], [1.5, 0.0, 0.0], dt=DT)
    moved = strike_dmp.rollout(dt=DT, goal=goal, goal_velocity=goal_velocity)
    demonstrated = strike_dmp.rollout(dt=DT, goal=goal, goal_velocity=strike_dmp.goal_velocity)
    before = moved.times < strike_dmp.duration * (1.0 - strike_dmp.goal_velocity_window)
    # Before the window the two differ only by what the fixed-goal system carries forward.
    deviation = np.abs(moved.position[before] - demonstrated.position[before]).max(initial=0.0)
    assert deviation == 0.0


def test_moving_goal_fit_reproduces_a_strike_ending_with_speed(strike_dmp):
    times = T_DEMO[STRIKE]
    assert np.allclose(strike_dmp.goal_velocity, kick_velocity(times[-1:])[0], atol=1e-6)
    out = strike_dmp.rollout(times=times)
    assert rms(out.position, Y_DEMO[STRIKE]) < 1e-5
    assert np.abs(out.velocity[-1] - kick_velocity(times[-1:])[0]).max() < 1e-3


def test_zero_goal_velocity_is_the_fixed_goal_form(dmp):
    fixed = dmp.rollout(dt=DT, goal=[0.1, 0.0, 0.02])
    again = dmp.rollout(dt=DT, goal=[0.1, 0.0, 0.02], goal_velocity=np.zeros(3))
    assert np.array_equal(fixed.position, again.position)
    assert np.array_equal(dmp.goal_velocity, np.zeros(3))


@pytest.mark.parametrize(
    ("position", "velocity", "duration"),
    [
        ([0.2, 0.02, 0.03], [1.5, 0.0, 0.0], None),  # about twice the demonstrated speed
        ([0.1, -0.03, 0.02], [0.3, -0.1, 0.0], None),  # a slow push, sideways
        ([0.15, 0.05, 0.025], [1.2, 0.6, -0.05], 0.5),  # another duration, 27° to the left
    ],
)
def test_goal_for_contact_meets_position_and_velocity(strike_dmp, position, velocity, duration):
    tau = strike_dmp.duration if duration is None else duration
    goal, _, goal_velocity = strike_dmp.goal_for_contact(
        position, velocity, dt=0.01 if duration else DT, duration=duration
    )
    out = strike_dmp.rollout(
        dt=0.01 if duration else DT, goal=goal, goal_velocity=goal_velocity, duration=duration
    )
    assert np.abs(out.position[-1] - position).max() < 1e-12
    assert np.abs(out.velocity[-1] - velocity).max() < 1e-12
    # Checked by an integration of the ODE that does not use the module's rollout.
    x, v = moving_goal_exact(
        strike_dmp,
        np.array([0.0, tau]),
        start=strike_dmp.start,
        goal=goal,
        goal_velocity=goal_velocity,
        duration=tau,
        velocity=strike_dmp.initial_velocity * strike_dmp.duration / tau,
    )
    assert np.linalg.norm(x[-1] - position) < 1e-3
    speed = np.linalg.norm(velocity)
    assert abs(np.linalg.norm(v[-1]) - speed) < 0.03 * speed
    cos = np.dot(v[-1], velocity) / (np.linalg.norm(v[-1]) * speed)
    assert math.degrees(math.acos(min(cos, 1.0))) < 2.0


def test_moving_goal_rollout_equals_the_exact_solution(strike_dmp):
    times = np.arange(451) * DT  # through contact (τ = 0.698 s, on the grid) and beyond
    goal, goal_velocity = [0.2, 0.0, 0.03], [1.4, 0.1, 0.0]
    out = strike_dmp.rollout(times=times, goal=goal, goal_velocity=goal_velocity)
    x, v = moving_goal_exact(
        strike_dmp,
        times,
        start=strike_dmp.start,
        goal=goal,
        goal_velocity=goal_velocity,
        duration=strike_dmp.duration,
        velocity=strike_dmp.initial_velocity,
    )
    # The window opening inside a step is a kink in the slope of the drive (the third derivative
    # of Q at 0): RK4 is of lower order in that one step.
    whole = strike_dmp.goal_velocity_window == 1.0
    assert np.abs(out.position - x).max() < (1e-8 if whole else 1e-6)
    assert np.abs(out.velocity - v).max() < (1e-6 if whole else 3e-5)


def test_stepper_with_goal_velocity_equals_rollout(strike_dmp):
    goal, goal_velocity = [0.2, 0.0, 0.03], [1.4, 0.1, 0.0]
    out = strike_dmp.rollout(dt=DT, goal=goal, goal_velocity=goal_velocity)
    stepper = strike_dmp.stepper(goal=goal, goal_velocity=goal_velocity)
    states = [stepper.step(DT) for _ in range(len(out.times) - 1)]
    assert np.abs(np.array([s.position for s in states]) - out.position[1:]).max() < 1e-12
    assert np.abs(np.array([s.velocity for s in states]) - out.velocity[1:]).max() < 1e-10


def test_online_goal_velocity_change_changes_the_contact_speed(strike_dmp):
    stepper = strike_dmp.stepper()
    steps = round(strike_dmp.duration / DT)
    for k in range(steps):
        state = stepper.step(DT, goal_velocity=[2.0, 0.0, 0.0] if k == steps // 2 else None)
    assert np.array_equal(stepper.goal_velocity, [2.0, 0.0, 0.0])
    assert state.velocity[0] > strike_dmp.goal_velocity[0] + 0.3


def test_version_1_data_reads_as_the_fixed_goal(dmp):
    data = dmp.to_dict()
    del data["goal_velocity"]
    data["format_version"] = 1
    again = DMP.from_dict(data)
    assert np.array_equal(again.goal_velocity, np.zeros(3))
    assert np.array_equal(again.rollout(dt=DT).position, dmp.rollout(dt=DT).position)


def test_scaled_demonstration_with_a_goal_shift_meets_the_contact(strike_dmp):
    """η f with g = x0 + η (g_d − x0) is the demonstration scaled about its start, exactly;
    the window's shift and velocity then meet the contact, and nothing changes before it."""
    eta = np.array([0.6, 1.0, 0.6])
    start = strike_dmp.start
    goal = start + eta * (strike_dmp.goal - start)
    scaled = strike_dmp.rollout(
        dt=DT, goal=goal, goal_velocity=eta * strike_dmp.goal_velocity, forcing_scale=eta
    )
    demonstrated = strike_dmp.rollout(dt=DT)
    assert np.abs(scaled.position - (start + eta * (demonstrated.position - start))).max() < 1e-12
    wanted, speed = np.array([0.28, 0.01, 0.03]), np.array([1.1, 0.0, -0.2])
    contact = strike_dmp.goal_for_contact(wanted, speed, dt=DT, forcing_scale=eta, goal=goal)
    assert np.array_equal(contact.goal, goal)
    out = strike_dmp.rollout(
        dt=DT,
        goal=goal,
        goal_velocity=contact.goal_velocity,
        goal_shift=contact.goal_shift,
        forcing_scale=eta,
    )
    assert np.abs(out.position[-1] - wanted).max() < 1e-12
    assert np.abs(out.velocity[-1] - speed).max() < 1e-12
    before = out.times < strike_dmp.duration * (1.0 - strike_dmp.goal_velocity_window)
    assert np.array_equal(out.position[before], scaled.position[before])
    stepper = strike_dmp.stepper(
        goal=goal,
        goal_velocity=contact.goal_velocity,
        goal_shift=contact.goal_shift,
        forcing_scale=eta,
    )
    stepped = [stepper.step(DT).position for _ in range(len(out.times) - 1)]
    assert np.abs(np.array(stepped) - out.position[1:]).max() < 1e-12
