"""Eq. 3-5 COM/ZMP model and its fit, and the pelvis plans ("none", "paper" eq. 8-9, "qp")."""

import time

import numpy as np
import pytest
from scipy.linalg import get_lapack_funcs

from dmp_kick.core import pelvis as pelvis_module
from dmp_kick.core import pelvis_readings, support
from dmp_kick.core.cart_table import ComModel, fit_com_model
from dmp_kick.core.pelvis import (
    InfeasiblePelvisPlan,
    ReadingOutOfBounds,
    central_differences,
    plan_pelvis,
)
from dmp_kick.core.pelvis_readings import READINGS

NAO = ComModel(k1=0.9, k2=0.07, k3=0.9, k4=0.07, k5=0.003, l=0.25)
LEFT_SOLE_HULL_MM = [
    (-50.72, -21.38),
    (-42.62, -30.60),
    (-32.97, -34.35),
    (57.70, -38.77),
    (73.95, -37.29),
    (87.65, -31.48),
    (96.87, -18.80),
    (99.42, -10.15),
    (98.99, 8.69),
    (94.00, 24.18),
    (84.54, 36.10),
    (65.68, 46.15),
    (49.91, 48.18),
    (-31.25, 50.02),
    (-49.05, 37.60),
]  # fmt: skip  (nao_parameters.md §4)
LEFT_SOLE = np.array(LEFT_SOLE_HULL_MM) / 1000.0
RIGHT_SOLE = (LEFT_SOLE * [1.0, -1.0])[::-1]
FOOT_REST = np.array([0.0, -0.100, 0.0])  # docs/CONVENTIONS.md, in S
PELVIS_REST = np.array([0.0, -0.050, 0.225])
MARGIN = 0.010


# --- eq. 3-5 and the fit ---------------------------------------------------------------------


def test_zmp_of_a_static_posture_is_the_com_projection():
    rng = np.random.default_rng(0)
    pelvis, foot = rng.uniform(-0.1, 0.1, (50, 2)), rng.uniform(-0.2, 0.2, (50, 2))
    zeros = np.zeros((50, 2))
    np.testing.assert_array_equal(NAO.zmp(pelvis, zeros, foot, zeros), NAO.com(pelvis, foot))


def test_zmp_by_hand():
    # COM x = 0.9·0.01 + 0.07·0.1 = 0.016, ẍ_COM = 0.9·1 + 0.07·10 = 1.6,
    # ZMP x = 0.016 − (0.25/9.81)·1.6 = −0.0247747;
    # COM y = 0.9·(−0.02) + 0.07·(−0.1) + 0.003 = −0.022, ÿ_COM = 0.9·(−2) + 0.07·5 = −1.45,
    # ZMP y = −0.022 + (0.25/9.81)·1.45 = 0.0149521.
    zmp = NAO.zmp((0.01, -0.02), (1.0, -2.0), (0.1, -0.1), (10.0, 5.0))
    np.testing.assert_allclose(zmp, [-0.0247747, 0.0149521], atol=1e-7)


def synthetic_postures(n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    pelvis = np.column_stack(
        [rng.uniform(-0.03, 0.03, n), rng.uniform(-0.06, 0.0, n), rng.uniform(0.2, 0.23, n)]
    )
    foot = np.column_stack(
        [rng.uniform(-0.08, 0.2, n), rng.uniform(-0.14, -0.08, n), rng.uniform(0.0, 0.05, n)]
    )
    return pelvis, foot


def test_fit_recovers_known_model_exactly():
    rng = np.random.default_rng(1)
    pelvis, foot = synthetic_postures(300, rng)
    com = np.column_stack([NAO.com(pelvis[:, :2], foot[:, :2]), np.full(300, NAO.l)])
    com[:, 2] += 0.004 * np.where(np.arange(300) % 2 == 0, 1.0, -1.0)  # zero-mean height wobble
    model, report = fit_com_model(pelvis, foot, com)
    for name in ("k1", "k2", "k3", "k4", "k5", "l"):
        assert getattr(model, name) == pytest.approx(getattr(NAO, name), abs=1e-12), name
    assert report.n_samples == 300 and report.n_held_out == 60
    assert max(report.rms_in_sample_x, report.rms_in_sample_y) < 1e-15
    assert max(report.rms_held_out_x, report.rms_held_out_y) < 1e-15
    assert report.height_std == pytest.approx(0.004)


def test_fit_reports_residuals_of_noisy_data():
    rng = np.random.default_rng(2)
    pelvis, foot = synthetic_postures(2000, rng)
    com = np.column_stack([NAO.com(pelvis[:, :2], foot[:, :2]), np.full(2000, NAO.l)])
    com += rng.normal(0.0, 0.001, com.shape)  # 1 mm noise
    model, report = fit_com_model(pelvis, foot, com)
    assert model.k1 == pytest.approx(NAO.k1, abs=0.01)
    assert model.k4 == pytest.approx(NAO.k4, abs=0.01)
    assert model.l == pytest.approx(NAO.l, abs=1e-4)
    for rms in (report.rms_in_sample_x, report.rms_in_sample_y):
        assert rms == pytest.approx(0.001, rel=0.05)
    for rms in (report.rms_held_out_x, report.rms_held_out_y):
        assert rms == pytest.approx(0.001, rel=0.1)


def test_fit_rejects_a_foot_that_never_moves():
    rng = np.random.default_rng(3)
    pelvis, foot = synthetic_postures(100, rng)
    foot[:, 0] = 0.0
    com = np.column_stack([NAO.com(pelvis[:, :2], foot[:, :2]), np.full(100, NAO.l)])
    with pytest.raises(ValueError, match="rank deficient"):
        fit_com_model(pelvis, foot, com)


# --- synthetic kicks -------------------------------------------------------------------------


def min_jerk(key_times, key_values, t):
    """Positions and accelerations through rest-to-rest quintic segments (analytic)."""
    key_times, key_values = np.asarray(key_times), np.asarray(key_values, dtype=float)
    seg = np.clip(np.searchsorted(key_times, t, side="right") - 1, 0, len(key_times) - 2)
    span = key_times[seg + 1] - key_times[seg]
    u = np.clip((t - key_times[seg]) / span, 0.0, 1.0)
    delta = key_values[seg + 1] - key_values[seg]
    position = key_values[seg] + delta * u**3 * (10 - 15 * u + 6 * u**2)
    acceleration = delta * (60 * u - 180 * u**2 + 120 * u**3) / span**2
    return position, acceleration


def make_kick(rng, duration=None, dt=0.01, shift=None):
    """A right kick in S: weight shift, lift 3-5 cm, back-swing, swing 0.1-0.2 m forward,
    return, weight back. The demo pelvis shifts by ``shift`` (m) towards the support sole."""
    duration = rng.uniform(1.5, 2.5) if duration is None else duration
    t = dt * np.arange(round(duration / dt) + 1)
    lift, land = 0.3 * duration, 0.8 * duration
    swing = land - lift
    forward, back, height = rng.uniform(0.1, 0.2), rng.uniform(0.02, 0.06), rng.uniform(0.03, 0.05)
    key_t = [0.0, lift, lift + 0.3 * swing, lift + 0.55 * swing, land, duration]
    x, ax = min_jerk(key_t, [0.0, 0.0, -back, forward, 0.0, 0.0], t)
    z, az = min_jerk(key_t, [0.0, 0.0, height, 0.6 * height, 0.0, 0.0], t)
    foot = np.column_stack([x, np.full_like(t, FOOT_REST[1]), z])
    foot_acc = np.column_stack([ax, np.zeros_like(t), az])
    shift = rng.uniform(0.0, 0.05) if shift is None else shift
    pelvis_t = [0.0, 0.05 * duration, lift, land, 0.97 * duration, duration]
    shares = [0.0, 0.0, 1.0, 1.0, 0.0, 0.0]
    share, _ = min_jerk(pelvis_t, shares, t)
    demo = PELVIS_REST + share[:, None] * np.array([0.005, shift, -0.01])
    lower, upper = support.zmp_bounds(foot[:, 2], LEFT_SOLE, RIGHT_SOLE, foot[:, :2], MARGIN)
    return t, foot, foot_acc, demo, lower, upper


def plan(kick, method="qp", start=None, velocity=None, dt=0.01):
    _, foot, foot_acc, demo, lower, upper = kick
    start = demo[0] if start is None else start
    velocity = np.zeros(3) if velocity is None else velocity
    return plan_pelvis(dt, foot, foot_acc, demo, NAO, lower, upper, start, velocity, method)


# --- none ------------------------------------------------------------------------------------


def test_none_replays_the_demonstration():
    kick = make_kick(np.random.default_rng(4))
    result = plan(kick, "none")
    np.testing.assert_array_equal(result.position, kick[3])
    velocity, acceleration = central_differences(kick[3], np.zeros(3), 0.01)
    np.testing.assert_array_equal(result.velocity, velocity)
    expected = NAO.zmp(kick[3][:, :2], acceleration[:, :2], kick[1][:, :2], kick[2][:, :2])
    np.testing.assert_array_equal(result.zmp, expected)
    assert result.method == "none"


# --- paper eq. 8-9 ---------------------------------------------------------------------------


def test_paper_recursion_by_hand():
    # g = 10, l = 0.2, Δt = 0.1: c = l/(gΔt²) = 2, so the eq. 9 denominator is 2(k1 − c) = −2.
    model = ComModel(k1=1.0, k2=0.5, k3=1.0, k4=0.5, k5=0.01, l=0.2, gravity=10.0)
    foot = np.array([[0.0, -0.1, 0.0], [0.0, -0.1, 0.0], [0.1, -0.1, 0.0], [0.2, -0.1, 0.0]])
    foot_acc = np.array([[0.0, 0, 0], [0.0, 0, 0], [1.0, 0, 0], [-1.0, 0, 0]])
    lower = np.tile([-0.1, -0.02], (4, 1))
    upper = np.tile([0.3, 0.04], (4, 1))
    result = plan_pelvis(
        0.1, foot, foot_acc, np.zeros((4, 3)), model, lower, upper,
        start_position=(0.1, 0.0, 0.0), start_velocity=(0.5, 0.0, 0.0), method="paper",
    )  # fmt: skip
    # Samples 0, 1 from the state: x = 0.1, 0.1 + 0.5·0.1 = 0.15; y = 0, 0.
    # x2: C = 0.5·0.1 − 0.02·0.5·1 + 2(2·0.15 − 0.1) = 0.44, x2 = (0.2 − 0.88)/(−2) = 0.34.
    # x3: C = 0.5·0.2 + 0.02·0.5·1 + 2(2·0.34 − 0.15) = 1.17, x3 = (0.2 − 2.34)/(−2) = 1.07.
    # y2: C = 0.5·(−0.1) + 0.01 + 2(0 − 0) = −0.04, y2 = (0.02 + 0.08)/(−2) = −0.05.
    # y3: C = −0.05 + 0.01 + 2(−0.1 − 0) = −0.24, y3 = (0.02 + 0.48)/(−2) = −0.25.
    np.testing.assert_allclose(result.position[:, 0], [0.1, 0.15, 0.34, 1.07], atol=1e-12)
    np.testing.assert_allclose(result.position[:, 1], [0.0, 0.0, -0.05, -0.25], atol=1e-12)
    # What eq. 9 guarantees: the ZMP with the BACKWARD acceleration sits at the midpoint.
    x = result.position[:, :2]
    backward = (x[2:] - 2 * x[1:-1] + x[:-2]) / 0.1**2
    zmp = model.zmp(x[2:], backward, foot[2:, :2], foot_acc[2:, :2])
    np.testing.assert_allclose(zmp, 0.5 * (lower + upper)[2:], atol=1e-12)


@pytest.mark.parametrize(
    ("dt", "position_growth", "velocity_growth"),
    [(0.002, 3875.32, 659.86), (0.005, 4129.44, 715.52), (0.010, 4607.92, 821.47)],
)
def test_paper_recursion_amplifies_a_micrometre(dt, position_growth, velocity_growth):
    """A 1 µm (or 1 µm/s) error in the start state, NAO-like k1 = 0.9, l = 0.25 m, after 1.5 s.

    The homogeneous recursion x_k = α(2x_{k−1} − x_{k−2}), α = c/(c − k1), c = l/(gΔt²), has
    roots r = α ± √(α² − α); the growing one is ≈ exp(Δt·√(k1·g/l)) = exp(5.94 Δt/s).
    """
    t_count = round(1.5 / dt) + 1
    foot = np.tile(FOOT_REST, (t_count, 1))
    demo = np.tile(PELVIS_REST, (t_count, 1))
    lower, upper = np.tile([-0.03, -0.02], (t_count, 1)), np.tile([0.07, 0.03], (t_count, 1))
    # Start where the ZMP is already at the midpoint, so the unperturbed plan stands still.
    middle = 0.5 * (lower[0] + upper[0])
    start = np.array(
        [middle[0] / NAO.k1, (middle[1] - NAO.k4 * FOOT_REST[1] - NAO.k5) / NAO.k3, 0.225]
    )

    def final_x(position_error: float, velocity_error: float) -> float:
        result = plan_pelvis(
            dt, foot, np.zeros_like(foot), demo, NAO, lower, upper,
            start + np.array([position_error, 0.0, 0.0]), np.array([velocity_error, 0.0, 0.0]),
            "paper",
        )  # fmt: skip
        return float(result.position[-1, 0])

    reference = final_x(0.0, 0.0)
    assert abs(reference - start[0]) < 1e-9  # only rounding, itself amplified
    position_deviation = final_x(1e-6, 0.0) - reference
    velocity_deviation = final_x(0.0, 1e-6) - reference
    assert position_deviation == pytest.approx(position_growth * 1e-6, rel=1e-5)
    assert velocity_deviation == pytest.approx(velocity_growth * 1e-6, rel=1e-5)
    # Closed form of the same recursion for the position error (x_0 = x_1 = 1 µm).
    c = NAO.l / (NAO.gravity * dt**2)
    alpha = c / (c - NAO.k1)
    r1, r2 = alpha + np.sqrt(alpha**2 - alpha), alpha - np.sqrt(alpha**2 - alpha)
    a = 1e-6 * (1.0 - r2) / (r1 - r2)
    k = t_count - 1
    assert position_deviation == pytest.approx(a * r1**k + (1e-6 - a) * r2**k, rel=1e-6)


# --- qp --------------------------------------------------------------------------------------


def assert_starts_and_rests(result, start, velocity):
    np.testing.assert_array_equal(result.position[0, :2], start[:2])
    np.testing.assert_allclose(result.velocity[0, :2], velocity[:2], atol=1e-12)
    np.testing.assert_allclose(result.velocity[-1, :2], 0.0, atol=1e-12)
    np.testing.assert_allclose(result.acceleration[-1, :2], 0.0, atol=1e-9)


def test_qp_keeps_the_zmp_inside_for_many_kicks():
    rng = np.random.default_rng(5)
    replayed_outside = 0
    for _ in range(40):
        kick = make_kick(rng)
        demo = kick[3]
        replayed_outside += np.max(plan(kick, "none").zmp_violation) > 0.0
        result = plan(kick)
        assert np.max(result.zmp_violation) <= 1e-9
        assert_starts_and_rests(result, demo[0], np.zeros(3))
        # The ZMP really is the eq. 5 ZMP of the returned trajectory.
        _, acceleration = central_differences(result.position, np.zeros(3), 0.01)
        zmp = NAO.zmp(result.position[:, :2], acceleration[:, :2], kick[1][:, :2], kick[2][:, :2])
        np.testing.assert_allclose(result.zmp, zmp, atol=1e-15)
        # Bounded: within 4 cm of the demonstration, inside the pelvis box over both soles.
        assert np.max(np.abs(result.position[:, :2] - demo[:, :2])) < 0.04
        assert np.all(np.abs(result.position[:, 0]) < 0.05)
        assert np.all((result.position[:, 1] > -0.08) & (result.position[:, 1] < 0.03))
        np.testing.assert_array_equal(result.position[:, 2], demo[:, 2])
    assert replayed_outside >= 20  # most demonstrations needed the correction


def test_qp_returns_a_feasible_demonstration_unchanged():
    kick = make_kick(np.random.default_rng(6), duration=2.5, shift=0.045)
    replay = plan(kick, "none")
    assert np.max(replay.zmp_violation) < 0.0  # the demonstration is feasible as it is
    result = plan(kick)
    # Zero start error, zero end-velocity mismatch and no violated row give a zero right-hand
    # side, so the KKT solve returns ε = 0 exactly: bit for bit, well inside the 1e-9 m asked.
    np.testing.assert_array_equal(result.position, kick[3])


def test_qp_starts_from_a_moving_state():
    kick = make_kick(np.random.default_rng(7))
    start = kick[3][0] + [0.01, -0.005, 0.0]
    velocity = np.array([0.05, 0.04, 0.0])
    result = plan(kick, start=start, velocity=velocity)
    assert np.max(result.zmp_violation) <= 1e-9
    assert_starts_and_rests(result, start, velocity)


def test_qp_hard_kick_uses_the_interior_point_fallback(monkeypatch):
    """A 0.5 s kick swings so hard that PDAS, started from the demonstration's violations,
    meets a singular active set; the interior-point method names the active set and PDAS
    finishes from it."""
    kick = make_kick(np.random.default_rng(1), duration=0.5)
    calls = []
    original = pelvis_module._interior_point

    def spy(qp):
        calls.append(qp)
        return original(qp)

    monkeypatch.setattr(pelvis_module, "_interior_point", spy)
    result = plan(kick)
    assert len(calls) == 1
    assert np.max(result.zmp_violation) <= 1e-9
    assert_starts_and_rests(result, kick[3][0], np.zeros(3))


def test_qp_pdas_and_interior_point_agree():
    rng = np.random.default_rng(9)
    for _ in range(5):
        _, foot, foot_acc, demo, lower, upper = make_kick(rng)
        qp, _ = pelvis_module._build_qp(
            0.01, foot, foot_acc, demo, NAO, lower, upper, demo[0, :2], np.zeros(2), 0.05
        )
        fast = pelvis_module._pdas(qp, qp.lo > 0.0, qp.hi < 0.0)
        robust = pelvis_module._interior_point(qp)
        assert robust is not None
        crossed = pelvis_module._pdas(qp, robust[1], robust[2])
        assert crossed is not None
        # The interior point alone stops up to ~10 µm short; PDAS from its active set is exact.
        np.testing.assert_allclose(robust[0], crossed, atol=1e-4)
        if fast is not None:  # about 1 kick in 17 needs the fallback; the 2nd one here does
            np.testing.assert_allclose(crossed, fast, atol=1e-12)


def test_banded_solve_makes_lapacks_gbsv_bits():
    gbsv = get_lapack_funcs("gbsv", dtype=np.float64)
    rng = np.random.default_rng(11)
    _, foot, foot_acc, demo, lower_bound, upper_bound = make_kick(rng)
    qp, _ = pelvis_module._build_qp(
        0.01, foot, foot_acc, demo, NAO, lower_bound, upper_bound, demo[0, :2], np.zeros(2), 0.05
    )
    # A kick's KKT matrix with a random third of its ZMP rows active (as _pdas_iterations
    # builds it), and random bands whose small diagonals make the LU swap rows: (band
    # storage, right-hand side, lower and upper bandwidths).
    structure = qp.structure
    kkt = structure.kkt.copy()
    active = rng.uniform(size=2 * qp.samples) < 0.3
    entries = active[qp.a_rows]
    kkt[structure.a_entries[1][entries], structure.a_entries[0][entries]] = qp.a_vals[entries]
    kkt[structure.lam_pos[~active], 8] = 1.0
    systems = [(kkt.T.copy(), rng.normal(size=4 * qp.samples), 4, 4)]
    for size, lower, upper in ((40, 4, 4), (25, 2, 3), (9, 4, 4), (60, 1, 1)):
        band = np.zeros((2 * lower + upper + 1, size))
        band[lower:] = rng.normal(size=(lower + upper + 1, size))
        band[lower + upper, ::3] *= 1e-3
        systems.append((band, rng.normal(size=size), lower, upper))
    for band, rhs, lower, upper in systems:
        expected = gbsv(lower, upper, band.copy(), rhs.copy())[2]
        solved = rhs.copy()
        assert pelvis_module._banded_solve(lower, upper, np.ascontiguousarray(band.T), solved)
        assert np.array_equal(solved, expected)  # the same bits, not merely close
    singular = systems[1][0].copy()
    singular[4:, 7] = 0.0  # a zero column
    assert gbsv(4, 4, singular.copy(), np.ones(40))[3] > 0
    assert not pelvis_module._banded_solve(4, 4, np.ascontiguousarray(singular.T), np.ones(40))


def test_qp_infeasible_start_is_reported():
    kick = make_kick(np.random.default_rng(10), duration=2.0)
    with pytest.raises(InfeasiblePelvisPlan) as raised:
        plan(kick, velocity=np.array([1.0, 0.0, 0.0]))  # 1 m/s: no ZMP in the sole stops it
    error = raised.value
    assert error.axis == "x"
    assert error.least_violation > 0.01
    assert 0 <= error.worst_sample < len(kick[0])
    assert error.worst_time == pytest.approx(0.01 * error.worst_sample)
    assert "sample" in str(error)


def test_qp_input_validation():
    kick = make_kick(np.random.default_rng(11))
    _, foot, foot_acc, demo, lower, upper = kick
    with pytest.raises(ValueError, match="smoothing_time"):
        plan_pelvis(0.01, foot, foot_acc, demo, NAO, lower, upper, demo[0], np.zeros(3),
                    smoothing_time=0.0)  # fmt: skip
    with pytest.raises(ValueError, match="unknown method"):
        plan_pelvis(0.01, foot, foot_acc, demo, NAO, lower, upper, demo[0], np.zeros(3), "lqr")
    with pytest.raises(ValueError, match="exceeds"):
        plan_pelvis(0.01, foot, foot_acc, demo, NAO, upper, lower, demo[0], np.zeros(3))


def test_qp_is_fast_for_a_kick_at_100_hz():
    """1.5 s at 100 Hz (151 samples): the whole plan_pelvis call, both axes. Measured ~0.7 ms
    median here; the assertion leaves room for a loaded CI machine."""
    rng = np.random.default_rng(12)
    kicks = [make_kick(rng, duration=1.5) for _ in range(10)]
    durations = []
    for kick in kicks * 3:
        start = time.perf_counter()
        plan(kick)
        durations.append(time.perf_counter() - start)
    assert np.median(durations) < 5e-3


# --- per-sample readings of eq. 8-9 (pelvis_readings) ----------------------------------------


def fast_kick(duration, dt, speed=1.5):
    """A power-kick-like right kick: weight shift over 35 % of ``duration``, a 0.2 m swing whose
    peak speed is ``speed`` (min-jerk: 1.875 × mean), back down at 80 %."""
    t = dt * np.arange(round(duration / dt) + 1)
    lift, land, back, forward = 0.35 * duration, 0.8 * duration, 0.06, 0.14
    swing = 1.875 * (back + forward) / speed
    wind_up = lift + 0.3 * (land - lift - swing)
    key_t = [0.0, lift, wind_up, wind_up + swing, land, duration]
    x, ax = min_jerk(key_t, [0.0, 0.0, -back, forward, 0.0, 0.0], t)
    z, az = min_jerk(key_t, [0.0, 0.0, 0.05, 0.03, 0.0, 0.0], t)
    foot = np.column_stack([x, np.full_like(t, FOOT_REST[1]), z])
    foot_acc = np.column_stack([ax, np.zeros_like(t), az])
    pelvis_t = [0.0, 0.05 * duration, lift, land, 0.97 * duration, duration]
    share, _ = min_jerk(pelvis_t, [0.0, 0.0, 1.0, 1.0, 0.0, 0.0], t)
    demo = PELVIS_REST + share[:, None] * np.array([0.005, 0.04, -0.01])
    lower, upper = support.zmp_bounds(foot[:, 2], LEFT_SOLE, RIGHT_SOLE, foot[:, :2], MARGIN)
    return t, foot, foot_acc, demo, lower, upper


def eq9_next(model, dt, axis, foot, foot_acc, x_now, x_before, zmp):
    """The pelvis sample after x_now that puts the central-difference ZMP of x_now's sample at
    ``zmp`` (the eq. 8 band's point for that ZMP), written out from eq. 5 independently."""
    kp, ke, offset = model.axis_terms[axis]
    h = model.l / model.gravity
    static = kp * x_now + ke * foot[axis] + offset - h * ke * foot_acc[axis]
    # zmp = static − h·kp·(x_next − 2x_now + x_before)/dt²
    return (static - zmp) * dt**2 / (h * kp) + 2 * x_now - x_before


@pytest.mark.parametrize("reading", READINGS)
def test_reading_chooses_every_sample_from_its_eq8_band(reading):
    """After the weight shift each pelvis sample is the eq. 9 point of its band for the reading's
    ZMP target (the bounds' midpoint, or the demonstrated ZMP clipped to them), given the plan's
    own two previous samples; in the weight shift the ZMP is that target plus λ of its room."""
    rng = np.random.default_rng(15)
    for _ in range(10):
        kick = make_kick(rng)
        _, foot, foot_acc, demo, lower, upper = kick
        result = plan(kick, reading)
        x = result.position[:, :2]
        join = pelvis_readings.join_samples(lower, upper)
        assert 0.2 * 1.5 < join * 0.01 < 0.35 * 2.5  # the foot lifts at 30 % of the kick
        demo_zmp = plan(kick, "none").zmp
        target = np.clip(demo_zmp, lower, upper) if reading == "paper-nearest" else None
        target = 0.5 * (lower + upper) if target is None else target
        for axis in range(2):
            predicted = [
                eq9_next(NAO, 0.01, axis, foot[k], foot_acc[k], x[k, axis], x[k - 1, axis],
                         target[k, axis])
                for k in range(join, len(x) - 1)
            ]  # fmt: skip
            np.testing.assert_allclose(x[join + 1 :, axis], predicted, rtol=0, atol=1e-12)
            np.testing.assert_allclose(result.zmp[join:-1, axis], target[join:-1, axis], atol=1e-12)
            offset = result.zmp[:join, axis] - target[:join, axis]
            room = (
                np.where(offset >= 0, upper[:join, axis], lower[:join, axis]) - target[:join, axis]
            )
            fraction = offset / np.where(room == 0, np.inf, room)
            assert np.ptp(fraction) < 1e-9 and abs(fraction[0]) <= 1.0
        assert np.max(result.zmp_violation) <= 1e-9
        np.testing.assert_array_equal(result.position[0, :2], demo[0, :2])
        np.testing.assert_allclose(result.velocity[0, :2], 0.0, atol=1e-12)
        # At rest at the end; paper-start only up to its rounding, which the forward
        # recursion amplifies by ~e^(ωT) (see the next test).
        at_rest = 1e-8 if reading == "paper-start" else 1e-12
        np.testing.assert_allclose(result.velocity[-1, :2], 0.0, atol=at_rest)


@pytest.mark.parametrize(
    ("dt", "printed_growth", "end_share", "velocity_reach"),
    [
        (0.002, 3875.32, (0.00208471, 0.00245957), (0.118954, 0.000244072)),
        (0.005, 4129.44, (0.00211118, 0.00249180), (0.118993, 0.000246306)),
        (0.010, 4607.92, (0.00211412, 0.00249693), (0.118657, 0.000253054)),
        (0.012, 4821.17, (0.00219330, 0.00259568), (0.119201, 0.000240309)),
    ],
)
def test_readings_absorb_a_start_error_that_paper_amplifies(
    dt, printed_growth, end_share, velocity_reach
):
    """A 1.5 s kick and a 1 µm start error: the printed eq. 9 ends 3.9-4.8 mm off (the roots of
    test_paper_recursion_amplifies_a_micrometre, whatever the kick). The readings re-solve their
    start offset for the state they are given, so the error is absorbed: at the end 1 µm of
    start position is down to 2.1 nm (midpoint target) or 2.5 nm (nearest), and 1 µm/s of start
    velocity moves the pelvis by at most 0.12 µm or 0.25 nm. paper-start, which runs the
    unstable recursion forward, agrees with paper-backward to its amplified rounding (~1 %)."""
    kick = make_kick(np.random.default_rng(13), duration=1.5, dt=dt)

    def deviation(method, position_error, velocity_error):
        start = kick[3][0] + np.array([position_error, 0.0, 0.0])
        velocity = np.array([velocity_error, 0.0, 0.0])
        perturbed = plan(kick, method, start, velocity, dt).position[:, 0]
        return perturbed - plan(kick, method, dt=dt).position[:, 0]

    assert deviation("paper", 1e-6, 0.0)[-1] / 1e-6 == pytest.approx(printed_growth, rel=1e-5)
    for reading, end, reach, rel in (
        ("paper-backward", end_share[0], velocity_reach[0], 1e-4),
        ("paper-nearest", end_share[1], velocity_reach[1], 1e-4),
        ("paper-start", end_share[0], velocity_reach[0], 0.05),
    ):
        position = deviation(reading, 1e-6, 0.0) / 1e-6
        velocity = deviation(reading, 0.0, 1e-6) / 1e-6
        assert np.max(np.abs(position)) == pytest.approx(1.0, abs=1e-6)  # the start sample
        assert position[-1] == pytest.approx(end, rel=rel)
        assert np.max(np.abs(velocity)) == pytest.approx(reach, rel=rel)
        assert abs(velocity[-1]) < 1e-3


@pytest.mark.parametrize("dt", [0.010, 0.012])
@pytest.mark.parametrize("duration", [1.2, 1.5])
def test_readings_stay_bounded_on_a_fast_kick(duration, dt):
    """A 1.2-1.5 s kick with a 1.5 m/s swing (its demonstrated ZMP leaves the bounds by 4-8 cm):
    eq. 9 as printed runs away by 14-95 m; the readings keep the ZMP inside and the pelvis
    within 11 mm (nearest) or 33 mm (midpoint) of the demonstration."""
    kick = fast_kick(duration, dt)
    _, foot, _, demo, _, _ = kick
    speed = np.max(np.abs(np.gradient(foot[:, 0], dt)))
    assert speed == pytest.approx(1.5, abs=0.02)
    assert np.max(plan(kick, "none", dt=dt).zmp_violation) > 0.035
    assert np.max(np.abs(plan(kick, "paper", dt=dt).position[:, :2] - demo[:, :2])) > 10.0
    for reading, reach in (("paper-nearest", 0.011), ("paper-backward", 0.033)):
        result = plan(kick, reading, dt=dt)
        assert np.max(result.zmp_violation) <= 1e-9
        assert np.max(np.abs(result.position[:, :2] - demo[:, :2])) < reach
        np.testing.assert_allclose(result.velocity[-1, :2], 0.0, atol=1e-12)


def test_readings_keep_the_zmp_inside_for_many_kicks():
    rng = np.random.default_rng(5)
    for duration in [None] * 30 + [0.8, 1.0]:
        kick = make_kick(rng, duration)
        for reading, reach in (("paper-nearest", 0.03), ("paper-backward", 0.06)):
            result = plan(kick, reading)
            assert np.max(result.zmp_violation) <= 1e-9
            assert np.max(np.abs(result.position[:, :2] - kick[3][:, :2])) < reach


def test_paper_start_loses_a_long_kick_to_its_rounding():
    """paper-start and paper-backward solve the same equations: on a 1.5 s kick their plans
    agree to 1e-10 m. paper-start then runs eq. 9 forward, which amplifies its own rounding by
    e^(ωT): over an 8 s kick that is ~1e21 and its ZMP leaves the bounds by kilometres, while
    paper-backward, whose recursions all contract, plans it inside."""
    short = make_kick(np.random.default_rng(13), duration=1.5)
    np.testing.assert_allclose(
        plan(short, "paper-start").position, plan(short, "paper-backward").position, atol=1e-10
    )
    long = make_kick(np.random.default_rng(14), duration=8.0)
    with pytest.raises(ReadingOutOfBounds, match="amplifies its rounding") as raised:
        plan(long, "paper-start")
    assert raised.value.excess > 1e3
    assert raised.value.method == "paper-start"
    for reading in ("paper-backward", "paper-nearest"):
        assert np.max(plan(long, reading).zmp_violation) <= 1e-9


def test_reading_refuses_a_start_it_cannot_join(monkeypatch):
    kick = make_kick(np.random.default_rng(13), duration=1.5)
    assert np.max(plan(kick, "paper-nearest", velocity=np.array([0.3, 0, 0])).zmp_violation) <= 1e-9
    with pytest.raises(ReadingOutOfBounds, match=r"offset of \+1\.01 of its room") as raised:
        plan(kick, "paper-nearest", velocity=np.array([0.5, 0.0, 0.0]))  # 0.5 m/s forward
    assert raised.value.axis == "x" and 0 < raised.value.worst_sample < 51
    # The demonstrated ZMP 9 cm ahead rides the upper bound all through the weight shift, and
    # the COM starts ahead of that bound: stopping it needs the ZMP further ahead, no room.
    ahead = (*kick[:3], kick[3] + [0.1, 0.0, 0.0], *kick[4:])
    with pytest.raises(ReadingOutOfBounds, match="no room towards the bound") as raised:
        plan(ahead, "paper-nearest", start=np.array([0.1, -0.05, 0.225]))
    assert str(raised.value).endswith("leaves the x bounds (no bounded plan)")
    # Only the first sample as the free start (no weight shift): 10 times the room is needed.
    monkeypatch.setattr(pelvis_readings, "join_samples", lambda lower, upper: 1)
    with pytest.raises(ReadingOutOfBounds, match=r"offset of -10\.09 of its room"):
        plan(kick, "paper-backward")


# The readings tried and dropped (pelvis_readings' docstring reports them): written out here
# in the central form of eq. 5, with eq9_next as the step.


def _recursion(kick, axis, zmp_of_sample, first, second, backward=False):
    """Eq. 9 samples from two given ones, forward (or backward from the last two)."""
    _, foot, foot_acc, demo, _, _ = kick
    n = len(demo)
    x = np.empty(n)
    order = range(n - 2, 0, -1) if backward else range(1, n - 1)
    x[[-1, -2] if backward else [0, 1]] = first, second
    c = NAO.l / (NAO.gravity * 0.01**2)
    for k in order:
        kp = NAO.axis_terms[axis][0]
        if backward:  # ZMP_k fixes x_{k−1} from x_k, x_{k+1} (the same three-sample equation)
            x[k - 1] = eq9_next(NAO, 0.01, axis, foot[k], foot_acc[k], x[k], x[k + 1],
                                zmp_of_sample(k, x[k + 1], x[k], c, kp))  # fmt: skip
        else:
            x[k + 1] = eq9_next(NAO, 0.01, axis, foot[k], foot_acc[k], x[k], x[k - 1],
                                zmp_of_sample(k, x[k - 1], x[k], c, kp))  # fmt: skip
    return x


def test_dropped_readings_diverge():
    """1.5 s kick at 100 Hz. (a) Eq. 9 with the midpoint run backward from the end at rest:
    time-reversed, the pendulum is unstable again (its other root), a 1 µm end error grows
    ×5824 by the start and the plan misses the current state by 210 m. (b) The point of the
    band nearest the demonstration given the plan's OWN past, forward: where the demonstrated
    ZMP leaves the bounds the ZMP rides a bound and the error's divergent part grows (the ZMP
    would have had to move the other way first); y ends 3.7 m away. (c) Holding still until a
    start instant, then eq. 9 forward: the instant is discrete and cannot zero the unstable
    mode; the best one still runs 5.4 m away."""
    kick = make_kick(np.random.default_rng(13), duration=1.5)
    _, foot, foot_acc, demo, lower, upper = kick
    middle = 0.5 * (lower + upper)

    def at_midpoint(axis):
        return lambda k, *_: middle[k, axis]

    end = demo[-1, 0]
    backward = _recursion(kick, 0, at_midpoint(0), end, end, backward=True)
    shifted = _recursion(kick, 0, at_midpoint(0), end + 1e-6, end + 1e-6, backward=True)
    assert (shifted[0] - backward[0]) / 1e-6 == pytest.approx(5824.26, rel=1e-4)
    assert abs(backward[0] - demo[0, 0]) == pytest.approx(210.32, rel=1e-3)

    def nearest_own_past(axis):
        def zmp(k, x_before, x_now, c, kp):
            # The ZMP that x_{k+1} = demo_{k+1} would give, clipped to the bounds (the band's
            # point nearest the demonstration, in ZMP terms).
            static = kp * x_now + NAO.axis_terms[axis][1] * foot[k, axis] + NAO.axis_terms[axis][2]
            static -= (NAO.l / NAO.gravity) * NAO.axis_terms[axis][1] * foot_acc[k, axis]
            wanted = static - kp * c * (demo[k + 1, axis] - 2 * x_now + x_before)
            return np.clip(wanted, lower[k, axis], upper[k, axis])

        return zmp

    greedy_y = _recursion(kick, 1, nearest_own_past(1), demo[0, 1], demo[1, 1])
    assert greedy_y[-1] == pytest.approx(-3.7066, rel=1e-3)

    join = pelvis_readings.join_samples(lower, upper)
    still_pelvis = np.tile(demo[0, :2], (len(demo), 1))
    still = NAO.zmp(still_pelvis, 0.0 * still_pelvis, foot[:, :2], foot_acc[:, :2])[:, 0]
    worst = []
    for start in range(2, join + 1):
        zmp = np.where(np.arange(len(demo)) < start, still, middle[:, 0])
        x = _recursion(kick, 0, lambda k, *_, zmp=zmp: zmp[k], demo[0, 0], demo[0, 0])
        worst.append(np.max(np.abs(x - demo[:, 0])))
    assert min(worst) == pytest.approx(5.3967, rel=1e-3)
