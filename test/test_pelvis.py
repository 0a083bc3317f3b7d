"""Eq. 3-5 COM/ZMP model and its fit, and the pelvis plans ("none", "paper" eq. 8-9, "qp")."""

import time

import numpy as np
import pytest

from dmp_kick.core import pelvis as pelvis_module
from dmp_kick.core import support
from dmp_kick.core.cart_table import ComModel, fit_com_model
from dmp_kick.core.pelvis import InfeasiblePelvisPlan, central_differences, plan_pelvis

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
