"""Quaternion DMP core: reproduction of a foot orientation, generalisation to new goals and
endpoints, integrator accuracy and order against an independent reference, stepping,
serialisation, and movement_primitives' CartesianDMP as a differential reference."""

import itertools
import math

import numpy as np
import pytest
import pytransform3d.rotations as pr
import yaml
from movement_primitives.dmp import CartesianDMP
from scipy.integrate import solve_ivp

from dmp_kick.core.basis import PhaseBasis
from dmp_kick.core.dmp import DMP
from dmp_kick.core.quaternion_dmp import FORMAT_VERSION, QuaternionDMP

DT = 0.005  # the demonstrations' 200 Hz
K, D = 156.25, 25.0
DEG = math.pi / 180.0


def min_jerk(t, t0, t1, a, b):
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return a + (b - a) * (10 * u**3 - 15 * u**4 + 6 * u**5)


def min_jerk_rate(t, t0, t1, a, b):
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return (b - a) / (t1 - t0) * (30 * u**2 - 60 * u**3 + 30 * u**4)


def min_jerk_acceleration(t, t0, t1, a, b):
    u = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
    return (b - a) / (t1 - t0) ** 2 * (60 * u - 180 * u**2 + 120 * u**3)


def about(axis, angle):
    """Quaternions (n, 4) of rotations by ``angle`` (n,) about axis 0 (x), 1 (y) or 2 (z)."""
    angle = np.atleast_1d(np.asarray(angle, dtype=float))
    q = np.zeros((angle.size, 4))
    q[:, 0] = np.cos(angle / 2)
    q[:, 1 + axis] = np.sin(angle / 2)
    return q


def hamilton(p, q):
    """p ∗ q written out (independently of the module's table), over the first axis."""
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def qmul(p, q):
    """Hamilton product of quaternion rows (n, 4), broadcast."""
    return hamilton(np.atleast_2d(p).T, np.atleast_2d(q).T).T


def conj(q):
    return np.atleast_2d(q) * [1.0, -1.0, -1.0, -1.0]


def rotvec(q):
    """Rotation vectors (n, 3) with pytransform3d (shorter rotation, angle in [0, π])."""
    return np.array([pr.compact_axis_angle_from_quaternion(row) for row in np.atleast_2d(q)])


def angle_between(p, q):
    """Rotation angle (rad) between orientations, row by row, sign of either ignored."""
    d = qmul(p, conj(q))
    return 2.0 * np.arctan2(np.linalg.norm(d[:, 1:], axis=1), np.abs(d[:, 0]))


def yaw_pitch(q):
    """Heading and elevation (rad) of the foot's forward axis R(q) e_x."""
    w, x, y, z = np.atleast_2d(q).T
    forward = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)])
    return np.arctan2(forward[1], forward[0]), np.arcsin(-forward[2])


def foot_orientation(t):
    """A kicking foot through the strike: the toe turns 15° and pitches up 20° in the
    back-swing, then down through the swing; the demonstration ends at contact while the foot
    still turns (yaw, pitch and roll in min-jerk segments, z-y-x order)."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    yaw = min_jerk(t, 0.0, 0.8, 0.0, 15 * DEG)
    pitch = np.where(
        t < 0.3, min_jerk(t, 0.0, 0.3, 0.0, -20 * DEG), min_jerk(t, 0.3, 0.75, -20 * DEG, 10 * DEG)
    )
    roll = min_jerk(t, 0.1, 0.5, 0.0, 4 * DEG)
    return qmul(qmul(about(2, yaw), about(1, pitch)), about(0, roll))


def angular_velocity(t, h=1e-6):
    """World-frame ω of ``foot_orientation`` by a central difference on the exact function."""
    return rotvec(qmul(foot_orientation(t + h), conj(foot_orientation(t - h)))) / (2 * h)


T_DEMO = np.arange(121) * DT  # 0.6 s
Q_DEMO = foot_orientation(T_DEMO)
TURN_30 = about(2, 30 * DEG)[0]  # the ball sent 30° further left


@pytest.fixture(scope="module")
def dmp():
    return QuaternionDMP.fit(T_DEMO, Q_DEMO)


def reference(forcing, times, *, start, goal, duration, angular_velocity, phase_decay):
    """DOP853 at rtol = atol = 1e-12 of the system as written, τη̇ = K Log(g∗q̄) − Dη −
    K Log(g∗q̄0)s + K f(s), τq̇ = ½ η∗q, with q in R⁴ and pytransform3d's Log."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    goal_conj = goal * [1.0, -1.0, -1.0, -1.0]
    start_term = pr.compact_axis_angle_from_quaternion(hamilton(goal, conj(start)[0]))

    def rhs(t, z):
        q, eta = z[:4], z[4:]
        s = math.exp(-phase_decay * t / duration)
        # Log(g ∗ q̄) = −Log(q ∗ ḡ)
        attractor = -pr.compact_axis_angle_from_quaternion(hamilton(q, goal_conj))
        eta_dot = (K * attractor - D * eta - K * start_term * s + K * forcing(s)) / duration
        q_dot = 0.5 * hamilton((0.0, *(eta / duration)), q)
        return np.concatenate([q_dot, eta_dot])

    z0 = np.concatenate([start, duration * np.asarray(angular_velocity, float)])
    sol = solve_ivp(
        rhs, (0.0, times[-1]), z0, method="DOP853", rtol=1e-12, atol=1e-12, t_eval=times
    )
    assert sol.success
    return sol.y[:4].T


# --- reproduction -------------------------------------------------------------------------------


def test_reproduces_foot_orientation_demonstration(dmp):
    out = dmp.rollout(dt=DT)
    assert out.times.shape == (121,) and out.quaternion.shape == (121, 4)
    assert out.angular_velocity.shape == (121, 3) and out.angular_acceleration.shape == (121, 3)
    error = angle_between(out.quaternion, Q_DEMO)
    assert error.max() <= 30e-6  # rad; measured 8.1 µrad
    assert error[-1] <= 2e-6  # measured 0.23 µrad
    assert np.abs(np.linalg.norm(out.quaternion, axis=1) - 1.0).max() <= 1e-15
    truth = angular_velocity(T_DEMO)
    # 50 Gaussians round off the pitch's jerk step at 0.3 s: measured 2.1e-3 of 2.2 rad/s
    assert np.abs(out.angular_velocity - truth).max() <= 5e-3
    # The strike ends while the foot still turns (1.76 rad/s); the fit keeps that.
    assert np.linalg.norm(truth[-1]) > 1.5
    assert np.abs(dmp.final_angular_velocity - truth[-1]).max() <= 1e-6
    assert np.abs(dmp.initial_angular_velocity).max() <= 1e-6
    assert np.abs(out.angular_velocity[-1] - truth[-1]).max() <= 1e-3  # measured 9.5e-5
    assert np.array_equal(dmp.start, Q_DEMO[0]) and np.array_equal(dmp.goal, Q_DEMO[-1])
    assert dmp.duration == pytest.approx(0.6)


def test_fit_ignores_quaternion_signs(dmp):
    rng = np.random.default_rng(5)
    signs = rng.choice([-1.0, 1.0], size=T_DEMO.size)
    signs[0] = 1.0
    flipped = QuaternionDMP.fit(T_DEMO, Q_DEMO * signs[:, None])
    assert np.count_nonzero(signs < 0) > 40
    assert np.array_equal(flipped.weights, dmp.weights)
    assert np.array_equal(flipped.goal, dmp.goal)  # taken on the continuous path's side
    # A start given with the other sign is the same orientation: the rollout keeps its sign.
    out = dmp.rollout(dt=DT, start=-Q_DEMO[0])
    assert np.allclose(out.quaternion, -dmp.rollout(dt=DT).quaternion, rtol=0, atol=1e-15)


def test_non_uniform_demonstration_times():
    rng = np.random.default_rng(11)
    times = T_DEMO.copy()
    times[1:-1] += rng.uniform(-0.4, 0.4, times.size - 2) * DT  # recorder jitter
    truth = foot_orientation(times)
    jittered = QuaternionDMP.fit(times, truth)
    out = jittered.rollout(times=times)
    assert angle_between(out.quaternion, truth).max() <= 0.1e-3  # measured 42 µrad
    assert np.abs(out.angular_velocity - angular_velocity(times)).max() <= 8e-3  # 3.2e-3


def test_identity_demonstration_gives_identity():
    identity = np.tile([1.0, 0.0, 0.0, 0.0], (T_DEMO.size, 1))
    still = QuaternionDMP.fit(T_DEMO, identity)
    assert np.abs(still.weights).max() == 0.0
    out = still.rollout(dt=0.01, end_time=1.0)
    assert np.array_equal(out.quaternion, np.tile([1.0, 0.0, 0.0, 0.0], (out.times.size, 1)))
    assert np.abs(out.angular_velocity).max() == 0.0
    assert np.abs(out.angular_acceleration).max() == 0.0
    # held elsewhere, it holds there too
    held = QuaternionDMP.fit(T_DEMO, np.tile(Q_DEMO[-1], (T_DEMO.size, 1)))
    assert angle_between(held.rollout(dt=0.01).quaternion, Q_DEMO[-1]).max() <= 1e-12


# --- generalisation -----------------------------------------------------------------------------


def test_single_axis_rotation_is_the_position_dmp_on_the_angle():
    # About one fixed axis J⁻¹(x)η = η: the quaternion DMP is the 1-D position DMP on the angle.
    # Both fits get the same (exact) derivatives, so their targets agree to rounding.
    yaw = min_jerk(T_DEMO, 0.0, 0.8, 0.0, 40 * DEG)
    rate = min_jerk_rate(T_DEMO, 0.0, 0.8, 0.0, 40 * DEG)
    rate_dot = min_jerk_acceleration(T_DEMO, 0.0, 0.8, 0.0, 40 * DEG)
    zeros = np.zeros_like(T_DEMO)
    turning = QuaternionDMP.fit(
        T_DEMO,
        about(2, yaw),
        angular_velocities=np.column_stack([zeros, zeros, rate]),
        angular_accelerations=np.column_stack([zeros, zeros, rate_dot]),
    )
    angle = DMP.fit(T_DEMO, yaw, velocities=rate, accelerations=rate_dot)
    scale = np.abs(angle.weights).max()
    assert np.abs(turning.weights[2] - angle.weights[0]).max() <= 1e-12 * scale
    assert np.abs(turning.weights[:2]).max() == 0.0
    new_goal = 80 * DEG
    out = turning.rollout(dt=0.01, end_time=1.0, goal=about(2, new_goal)[0])
    expected = angle.rollout(dt=0.01, end_time=1.0, goal=[new_goal])
    heading, _ = yaw_pitch(out.quaternion)
    assert np.abs(heading - expected.position[:, 0]).max() <= 1e-12
    assert np.abs(out.angular_velocity[:, 2] - expected.velocity[:, 0]).max() <= 1e-11
    assert np.abs(out.angular_acceleration[:, 2] - expected.acceleration[:, 0]).max() <= 1e-9
    assert np.abs(out.angular_velocity[:, :2]).max() == 0.0


@pytest.mark.parametrize("turn", [-45.0, -20.0, 20.0, 45.0])
def test_goal_for_endpoint_turns_the_foot_and_keeps_the_pitch(dmp, turn):
    # The kick sent `turn` degrees to the side: the foot's contact orientation turns with it.
    target = qmul(about(2, turn * DEG), Q_DEMO[-1])[0]
    goal = dmp.goal_for_endpoint(target, dt=DT)
    out = dmp.rollout(dt=DT, goal=goal)
    assert angle_between(out.quaternion[-1], target)[0] <= 1e-9
    # The plain goal falls short by the Pastor term's s(τ) = 1 % plus the lag (2.4 % here).
    short = angle_between(dmp.rollout(dt=DT, goal=target).quaternion[-1], target)[0]
    assert 0.01 * abs(turn) * DEG <= short <= 0.05 * abs(turn) * DEG
    # Shape: the pitch profile stays the demonstrated one (world-frame forcing: measured
    # 2.4° at 30°, 5.2° at 45°) and the heading ends turned by exactly `turn`.
    demo_yaw, demo_pitch = yaw_pitch(Q_DEMO)
    yaw, pitch = yaw_pitch(out.quaternion)
    assert np.abs(pitch - demo_pitch).max() <= abs(turn) / 45.0 * 6.0 * DEG
    assert yaw[-1] - demo_yaw[-1] == pytest.approx(turn * DEG, abs=1e-8)
    # No wild swing: the peak angular speed is at most the demonstration's plus the goal
    # change's own (the spring-damper's unit-goal response: 3.6 rad/s per rad at τ = 0.6 s).
    unit = DMP(np.zeros((1, 2)), duration=0.6, start=[0.0], goal=[1.0]).rollout(dt=DT)
    demo_peak = np.linalg.norm(dmp.rollout(dt=DT).angular_velocity, axis=1).max()
    peak = np.linalg.norm(out.angular_velocity, axis=1).max()
    assert peak <= demo_peak + abs(turn) * DEG * unit.velocity.max()  # 3.8 of 5.1 rad/s at 45°


def test_goal_change_generalises_like_the_position_dmp_in_the_goal_chart(dmp):
    # In exponential coordinates at the goal, x = Log(q ∗ ḡ), the position DMP would move by
    # exactly δx0 (1 − R(t)) for a start offset δx0 (R: its unit-goal response); the quaternion
    # DMP does so up to its kinematic term J⁻¹(x) − I, ~ |x|/2: measured 8.9 % of the offset for
    # a 30° turn about the vertical, 2.7 % for 10° of pitch.
    unit = DMP(np.zeros((1, 2)), duration=0.6, start=[0.0], goal=[1.0]).rollout(dt=DT)
    response = unit.position[:, 0]
    demo_chart = rotvec(qmul(dmp.rollout(dt=DT).quaternion, conj(dmp.goal)))
    for goal in (qmul(TURN_30, dmp.goal)[0], qmul(dmp.goal, about(1, 10 * DEG))[0]):
        chart = rotvec(qmul(dmp.rollout(dt=DT, goal=goal).quaternion, conj(goal)))
        offset = chart[0] - demo_chart[0]
        predicted = demo_chart + (1.0 - response)[:, None] * offset
        deviation = np.linalg.norm(chart - predicted, axis=1).max()
        assert deviation <= 0.12 * np.linalg.norm(offset)
        assert np.linalg.norm(chart[-1]) <= 0.05 * np.linalg.norm(offset)  # 2.4 % short at τ


def test_start_equal_to_goal():
    # A retraction-like demonstration: the foot pitches up 25° and yaws −8°, then returns to
    # exactly the orientation it started from (Log(g ∗ q̄0) = 0).
    t = T_DEMO
    bump = np.sin(np.pi * t / 0.6) ** 2
    q = qmul(about(2, -8 * DEG * bump), about(1, -25 * DEG * bump))
    q[-1] = q[0]
    back = QuaternionDMP.fit(t, q)
    assert np.array_equal(back.goal, back.start)
    assert np.abs(back.weights).max() <= 50.0  # no 1/Log(g ∗ q̄0): measured 21 rad
    assert angle_between(back.rollout(dt=DT).quaternion, q).max() <= 30e-6
    # A new goal 20° to the side keeps the pitch excursion and is reached (settled) later.
    goal = about(2, 20 * DEG)[0]
    out = back.rollout(dt=DT, goal=goal, end_time=3.0)
    assert np.all(np.isfinite(out.quaternion))
    _, pitch = yaw_pitch(out.quaternion)
    _, demo_pitch = yaw_pitch(q)
    assert np.abs(pitch[:121].min() - demo_pitch.min()) <= 2.0 * DEG  # 25° peak: 24.25°
    assert angle_between(out.quaternion[-1], goal)[0] <= 1e-5


def test_goal_for_endpoint_options(dmp):
    target = qmul(TURN_30, qmul(Q_DEMO[-1], about(1, 5 * DEG)))[0]
    start = qmul(about(2, -5 * DEG), Q_DEMO[0])[0]
    # a faster kick from another start with an initial angular velocity
    kwargs = {"start": start, "duration": 0.5, "initial_angular_velocity": [0.0, 0.5, 0.2]}
    goal = dmp.goal_for_endpoint(target, dt=0.01, **kwargs)
    out = dmp.rollout(dt=0.01, goal=goal, **kwargs)
    assert out.times[-1] == pytest.approx(0.5)
    assert angle_between(out.quaternion[-1], target)[0] <= 1e-9
    # on given non-uniform times with τ among them
    times = np.concatenate([np.arange(200) * 0.003, [0.6, 0.65, 0.8]])
    goal = dmp.goal_for_endpoint(target, times=times)
    out = dmp.rollout(times=times, goal=goal)
    assert angle_between(out.quaternion[200], target)[0] <= 1e-9
    with pytest.raises(ValueError, match="not on the time grid"):
        dmp.goal_for_endpoint(target, dt=0.007)
    with pytest.raises(ValueError, match=r"did not converge.*after 2 rollouts"):
        dmp.goal_for_endpoint(target, dt=0.01, max_iterations=2)
    with pytest.raises(ValueError, match="target must be a unit quaternion"):
        dmp.goal_for_endpoint([1.0, 0.1, 0.0, 0.0], dt=0.01)


def test_half_duration_is_the_time_compressed_rollout(dmp):
    goal = qmul(TURN_30, dmp.goal)[0]
    slow = dmp.rollout(dt=DT, goal=goal)
    fast = dmp.rollout(dt=DT / 2, duration=0.3, goal=goal)
    assert np.allclose(fast.times * 2, slow.times, rtol=0, atol=1e-12)
    assert np.abs(fast.quaternion - slow.quaternion).max() <= 1e-12
    assert np.abs(fast.angular_velocity - 2 * slow.angular_velocity).max() <= 1e-11
    assert np.abs(fast.angular_acceleration - 4 * slow.angular_acceleration).max() <= 1e-9


def test_settles_at_the_goal_after_tau(dmp):
    goal = qmul(TURN_30, dmp.goal)[0]
    out = dmp.rollout(dt=0.01, end_time=3.0, goal=goal)
    assert angle_between(out.quaternion[-1], goal)[0] <= 1e-5
    assert np.linalg.norm(out.angular_velocity[-1]) <= 1e-4
    # the demonstrated turn at contact carries on for a while: bounded follow-through (4.8°)
    assert angle_between(out.quaternion[60:], goal).max() <= 8 * DEG


# --- integrator ---------------------------------------------------------------------------------


def order_of(errors):
    return [math.log2(a / b) for a, b in itertools.pairwise(errors)]


def test_rk4_order_four_against_independent_reference(dmp):
    goal = qmul(TURN_30, qmul(dmp.goal, about(0, 10 * DEG)))[0]
    times = np.arange(61) * 0.01
    truth = reference(
        lambda s: dmp.forcing(np.array([s]))[0],
        times,
        start=dmp.start,
        goal=goal,
        duration=0.6,
        angular_velocity=[0.3, -0.2, 0.5],
        phase_decay=dmp.phase_decay,
    )
    errors = []
    for n in (1, 2, 4):
        out = dmp.rollout(dt=0.01 / n, goal=goal, initial_angular_velocity=[0.3, -0.2, 0.5])
        errors.append(angle_between(out.quaternion[::n], truth).max())
        assert np.abs(np.linalg.norm(out.quaternion, axis=1) - 1.0).max() <= 1e-15
    assert all(3.8 <= p <= 4.3 for p in order_of(errors)), (errors, order_of(errors))
    assert errors[0] <= 1e-5  # the planner's 10 ms: measured 4.0 µrad


def test_acceleration_is_the_ode_right_hand_side(dmp):
    goal = qmul(TURN_30, dmp.goal)[0]
    out = dmp.rollout(dt=DT, goal=goal)
    s = dmp.basis.phase(out.times, 0.6)[:, None]
    attractor = rotvec(qmul(goal, conj(out.quaternion)))
    start_term = rotvec(qmul(goal, conj(dmp.start)))
    eta = 0.6 * out.angular_velocity
    eta_dot = K * attractor - D * eta - K * start_term * s + K * dmp.forcing(s[:, 0])
    assert np.abs(out.angular_acceleration - eta_dot / 0.6**2).max() <= 1e-10


def test_half_turn_from_the_goal_passes_the_cut():
    # Pushed past half a turn from the goal, the shorter rotation changes side and the foot
    # completes the turn; the chart keeps |x| ≤ π (without that, J⁻¹ blows up at 2π).
    still = QuaternionDMP(np.zeros((3, 10)), duration=1.0, start=[1, 0, 0, 0], goal=[1, 0, 0, 0])
    start = about(2, 170 * DEG)[0]
    out = still.rollout(dt=0.01, end_time=3.0, start=start, initial_angular_velocity=[0, 0, 12])
    assert np.all(np.isfinite(out.quaternion))
    assert np.abs(np.linalg.norm(out.quaternion, axis=1) - 1.0).max() <= 1e-15
    assert np.sum(out.quaternion[1:] * out.quaternion[:-1], axis=1).min() >= 0.99  # continuous
    heading = np.unwrap(2 * np.arctan2(out.quaternion[:, 3], out.quaternion[:, 0]))
    assert heading.max() >= 360 * DEG  # went round the far side (to 410°, then back to 360°)
    assert angle_between(out.quaternion[-1], [1, 0, 0, 0])[0] <= 1e-4
    # The jump of Log makes the step that crosses it first order: 10 ms steps end up 6.8 mrad
    # from 0.16 ms steps (4 µrad away from the cut, as the order test shows).
    fine = still.rollout(
        dt=0.01 / 64, end_time=3.0, start=start, initial_angular_velocity=[0, 0, 12]
    )
    assert angle_between(fine.quaternion[::64], out.quaternion).max() <= 0.02


# --- stepping -----------------------------------------------------------------------------------


def test_stepper_equals_rollout(dmp):
    goal, start = qmul(TURN_30, dmp.goal)[0], qmul(about(1, 3 * DEG), dmp.start)[0]
    out = dmp.rollout(dt=DT, end_time=0.9, goal=goal, start=start)
    stepper = dmp.stepper(goal=goal, start=start)
    states = [stepper.state] + [stepper.step(DT) for _ in range(out.times.size - 1)]
    assert np.abs(np.array([s.quaternion for s in states]) - out.quaternion).max() <= 1e-12
    velocities = np.array([s.angular_velocity for s in states])
    assert np.abs(velocities - out.angular_velocity).max() <= 1e-12
    accelerations = np.array([s.angular_acceleration for s in states])
    assert np.abs(accelerations - out.angular_acceleration).max() <= 1e-10
    assert stepper.time == pytest.approx(out.times[-1], abs=1e-12)


def test_stepper_with_varying_dt_equals_rollout_at_those_times(dmp):
    steps = np.tile([0.004, 0.007, 0.005], 40)
    times = np.concatenate([[0.0], np.cumsum(steps)])
    out = dmp.rollout(times=times)
    stepper = dmp.stepper()
    quaternions = [stepper.state.quaternion] + [stepper.step(h).quaternion for h in steps]
    assert np.abs(np.array(quaternions) - out.quaternion).max() <= 1e-12


def test_online_goal_change(dmp):
    new_goal = qmul(TURN_30, dmp.goal)[0]
    stepper = dmp.stepper()
    states = [stepper.step(DT) for _ in range(60)]
    # The goal arrives with the other sign (as from a message): the same orientation.
    states += [stepper.step(DT, goal=-new_goal) for _ in range(540)]
    path = np.array([state.quaternion for state in states])
    speeds = [state.angular_velocity for state in states]
    assert np.array_equal(stepper.goal, -new_goal)
    speed = np.array([np.linalg.norm(stepper_state) for stepper_state in speeds])
    steps = angle_between(path[1:], path[:-1])
    assert speed.max() <= 5.0  # measured 4.4 rad/s just after the 30° jump of the goal
    assert steps.max() <= 1.05 * speed.max() * DT  # continuous: no step beyond ω · dt
    assert np.sum(path[1:] * path[:-1], axis=1).min() > 0.99  # one hemisphere throughout
    assert angle_between(path[119], new_goal)[0] <= 0.1 * 30 * DEG
    assert angle_between(path[-1], new_goal)[0] <= 1e-5


# --- serialisation ------------------------------------------------------------------------------


def test_round_trip_is_exact(dmp):
    data = dmp.to_dict()
    assert data["format_version"] == FORMAT_VERSION
    again = QuaternionDMP.from_dict(yaml.safe_load(yaml.safe_dump(data)))
    assert again.to_dict() == data
    assert np.array_equal(again.weights, dmp.weights)
    assert np.array_equal(again.start, dmp.start) and np.array_equal(again.goal, dmp.goal)
    assert np.array_equal(again.rollout(dt=DT).quaternion, dmp.rollout(dt=DT).quaternion)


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
        ({"format_version": 2}, "unsupported format_version 2"),
        ({"format_version": True}, "unsupported format_version"),
        ({"weights": ...}, "missing key.*weights"),
        ({"goal": ..., "n_dims": 3}, "missing key.*goal"),
        ({"n_dims": 3}, "unknown key.*n_dims"),
        ({"n_bases": 40}, r"weights must have shape \(3, n_bases\) = \(3, 40\)"),
        ({"n_bases": 2.5}, "n_bases must be an integer"),
        ({"weights": [[0.0] * 50] * 2, "n_bases": 50}, r"got \(2, 50\)"),
        ({"start": [1.0, 0.0, 0.0]}, r"start must have shape \(4,\)"),
        ({"start": [1.1, 0.0, 0.0, 0.0]}, "start must be a unit quaternion.*norm 1.1"),
        ({"goal": [0.0, 0.0, 0.0, 0.0]}, "goal must be a unit quaternion"),
        ({"goal": [math.nan, 0.0, 0.0, 1.0]}, "goal contains non-finite"),
        ({"weights": [[math.nan] * 50] * 3}, "weights contains non-finite"),
        ({"weights": [[0.0] * 50, [0.0] * 49, [0.0] * 50]}, "weights must be numeric"),
        ({"initial_angular_velocity": [0.0, 0.0]}, r"initial_angular_velocity must have shape"),
        ({"final_angular_velocity": [0.0, math.inf, 0.0]}, "final_angular_velocity contains"),
        ({"duration": 0.0}, "duration must be > 0"),
        ({"stiffness": True}, "stiffness must be a real number"),
        ({"overlap": 1.5}, r"overlap must lie in \(0, 1\)"),
        ({"n_bases": 1, "weights": [[0.0]] * 3}, "n_bases must be an integer >= 2"),
        ({"regularization": -1.0}, "regularization must be >= 0"),
    ],
)
def test_from_dict_rejects_bad_data(dmp, changes, message):
    with pytest.raises(ValueError, match=message):
        QuaternionDMP.from_dict(_broken(dmp, **changes))


def test_from_dict_rejects_non_mapping():
    with pytest.raises(ValueError, match="must be a mapping"):
        QuaternionDMP.from_dict([1, 2, 3])


# --- argument checks ----------------------------------------------------------------------------


def test_argument_errors(dmp):
    with pytest.raises(ValueError, match="exactly one of dt or times"):
        dmp.rollout(dt=DT, times=T_DEMO)
    with pytest.raises(ValueError, match="must start at 0"):
        dmp.rollout(times=T_DEMO + 0.1)
    with pytest.raises(ValueError, match="goal must be a unit quaternion"):
        dmp.rollout(dt=DT, goal=[0.7, 0.7, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"initial_angular_velocity must have shape \(3,\)"):
        dmp.rollout(dt=DT, initial_angular_velocity=[0.0, 0.0])
    with pytest.raises(ValueError, match="give both angular_velocities and angular_accel"):
        QuaternionDMP.fit(T_DEMO, Q_DEMO, angular_velocities=np.zeros((121, 3)))
    with pytest.raises(ValueError, match=r"quaternions must have shape \(121, 4\)"):
        QuaternionDMP.fit(T_DEMO, Q_DEMO[:, :3])
    bad = Q_DEMO.copy()
    bad[17] *= 1.01
    with pytest.raises(ValueError, match=r"row 17 has norm 1\.01"):
        QuaternionDMP.fit(T_DEMO, bad)
    with pytest.raises(ValueError, match=r"angular_accelerations must have shape \(121, 3\)"):
        QuaternionDMP.fit(
            T_DEMO, Q_DEMO, angular_velocities=np.zeros((121, 3)), angular_accelerations=[0.0]
        )
    with pytest.raises(ValueError, match="strictly increasing"):
        QuaternionDMP.fit(T_DEMO[::-1], Q_DEMO)
    with pytest.raises(ValueError, match=r"weights must have shape \(3, n_bases\)"):
        QuaternionDMP(np.zeros((2, 10)), duration=1.0, start=[1, 0, 0, 0], goal=[1, 0, 0, 0])
    with pytest.raises(ValueError, match="dt must be > 0"):
        dmp.stepper().step(0.0)


# --- movement_primitives' CartesianDMP as a differential reference ------------------------------
# Its orientation part with smooth_scaling=True is this system (K = α_y β_y, D = α_y, its weights
# K × ours). Known differences, each accounted for below: it integrates with Euler substeps of
# int_dt and the phase of each substep's end (O(int_dt)); it differentiates the demonstration
# with finite differences (pytransform3d's quaternion_gradient, np.gradient) and zeroes the last
# ω̇ (and the last ω unless allow_final_velocity); its rollout starts at rest.


def mp_cartesian(*, smooth_scaling=True, int_dt=0.001):
    mp = CartesianDMP(
        execution_time=0.6,
        dt=DT,
        n_weights_per_dim=50,
        int_dt=int_dt,
        smooth_scaling=smooth_scaling,
        alpha_y=D,
        beta_y=K / D,
    )
    positions = np.zeros((T_DEMO.size, 3))  # the position part is test_dmp.py's subject
    mp.imitate(T_DEMO, np.hstack([positions, Q_DEMO]), allow_final_velocity=True)
    return mp


def mp_rollout(mp, goal=None):
    if goal is not None:
        mp.configure(goal_y=np.concatenate([np.zeros(3), goal]))
    times, y = mp.open_loop()
    assert np.allclose(times[:121], T_DEMO, rtol=0, atol=1e-12)  # aligned by time
    return y[:121, 3:]


def mp_derivatives():
    """movement_primitives' ω and ω̇ of the demonstration (determine_forces_quaternion)."""
    step = np.gradient(T_DEMO)[:, None]
    omega = pr.quaternion_gradient(Q_DEMO) / step
    omega_dot = np.gradient(omega, axis=0) / step
    omega_dot[-1] = 0.0
    return omega, omega_dot


def test_basis_matches_movement_primitives_rotation_forcing_term():
    mp = mp_cartesian()
    basis = PhaseBasis(50)
    assert np.allclose(basis.centers, mp.forcing_term_rot.centers, rtol=1e-14, atol=0)
    assert np.allclose(basis.widths, mp.forcing_term_rot.widths, rtol=1e-12, atol=0)
    assert np.allclose(basis.phase(T_DEMO, 0.6), mp.forcing_term_rot.phase(T_DEMO), rtol=1e-14)


def test_fit_matches_movement_primitives_with_its_derivatives():
    mp = mp_cartesian()
    omega, omega_dot = mp_derivatives()
    ours = QuaternionDMP.fit(
        T_DEMO, Q_DEMO, angular_velocities=omega, angular_accelerations=omega_dot
    )
    s = mp.forcing_term_rot.phase(T_DEMO)
    theirs = mp.forcing_term_rot.forcing_term(s).T
    # measured: forcing 3.3e-11 relative, weights 1.2e-7 of |w_mp| ≤ 11325
    assert np.abs(K * ours.forcing(s) - theirs).max() <= 1e-9 * np.abs(theirs).max()
    assert np.abs(K * ours.weights - mp.forcing_term_rot.weights_).max() <= 1e-5
    # Its finite differences are first order at the ends and O(h²) inside: 2.9e-3 rad/s off
    # inside and 28e-3 at the ends, against 0.18e-3 for the quintic spline here.
    truth = angular_velocity(T_DEMO)
    assert np.abs(omega - truth)[1:-1].max() >= 1e-3
    spline = QuaternionDMP.fit(T_DEMO, Q_DEMO)
    assert np.abs(spline.final_angular_velocity - truth[-1]).max() <= 1e-6
    assert np.abs(omega[-1] - truth[-1]).max() >= 1e-2


@pytest.fixture(scope="module")
def mp_system():
    """movement_primitives' fitted system, ours with its weights, and DOP853 solutions of it for
    the demonstration's goal and a goal 30° to the side (from rest, as its rollout starts)."""
    mp = mp_cartesian()
    weights = mp.forcing_term_rot.weights_ / K
    theirs = QuaternionDMP(weights, duration=0.6, start=Q_DEMO[0], goal=Q_DEMO[-1])

    def forcing(s):
        return mp.forcing_term_rot.forcing_term(s)[:, 0] / K

    goals = {"demo": Q_DEMO[-1], "turned": qmul(TURN_30, Q_DEMO[-1])[0]}
    truth = {
        name: reference(
            forcing,
            T_DEMO,
            start=Q_DEMO[0],
            goal=goal,
            duration=0.6,
            angular_velocity=np.zeros(3),
            phase_decay=theirs.phase_decay,
        )
        for name, goal in goals.items()
    }
    return mp, theirs, goals, truth


def test_rollout_matches_exact_solution_of_movement_primitives_system(mp_system):
    mp, theirs, goals, truth = mp_system
    for name, goal in goals.items():
        ours = theirs.rollout(dt=DT, goal=goal, initial_angular_velocity=np.zeros(3))
        assert angle_between(ours.quaternion, truth[name]).max() <= 1e-6  # measured 1.5e-7 rad
        # movement_primitives' own Euler is 2.8 (demo goal) and 3.8 mrad (turned) off its ODE,
        mp_error = angle_between(mp_rollout(mp, goal), truth[name]).max()
        assert 1e-3 <= mp_error <= 6e-3, (name, mp_error)
    # ... first order in int_dt: halving it halves the error.
    finer = mp_cartesian(int_dt=0.0005)
    finer_error = angle_between(mp_rollout(finer, goals["turned"]), truth["turned"]).max()
    coarse_error = angle_between(mp_rollout(mp, goals["turned"]), truth["turned"]).max()
    assert 1.9 <= coarse_error / finer_error <= 2.1


def test_textbook_euler_with_its_phase_reproduces_movement_primitives(mp_system):
    # Its quaternion step: per int_dt substep the phase at the substep's end, ω updated first,
    # then q ← Exp(int_dt ω) ∗ q. That replica, on our forcing with its weights, is mp to rounding.
    mp, theirs, goals, _ = mp_system
    goal = goals["turned"]
    start_term = rotvec(qmul(goal, conj(Q_DEMO[0])))[0]
    q, omega, path, t = Q_DEMO[0].copy(), np.zeros(3), [Q_DEMO[0]], 0.0
    for _ in range(T_DEMO.size - 1):
        for _ in range(5):  # DT / int_dt
            t += 0.001
            s = math.exp(-theirs.phase_decay * t / 0.6)
            attractor = pr.compact_axis_angle_from_quaternion(qmul(goal, conj(q))[0])
            f = theirs.forcing(np.array([s]))[0]
            omega_dot = (K * attractor - D * 0.6 * omega - K * s * start_term + K * f) / 0.36
            omega = omega + 0.001 * omega_dot
            q = qmul(pr.quaternion_from_compact_axis_angle(0.001 * omega), q)[0]
        path.append(q)
    assert np.abs(np.array(path) - mp_rollout(mp, goal)).max() <= 1e-12  # measured 1.4e-15


def test_fit_and_rollout_agree_with_movement_primitives(dmp):
    # Same demonstration, each library's own fit and rollout: 2.7 mrad apart at the
    # demonstration's goal and 3.8 mrad at a goal 30° to the side, which is its Euler error
    # (above); our fit's rollout is within 0.13 mrad of the exact solution of its learned system.
    for smooth_scaling, new_goal_limit in ((True, 5e-3), (False, None)):
        mp = mp_cartesian(smooth_scaling=smooth_scaling)
        assert angle_between(mp_rollout(mp), dmp.rollout(dt=DT).quaternion).max() <= 5e-3
        goal = qmul(TURN_30, dmp.goal)[0]
        apart = angle_between(mp_rollout(mp, goal), dmp.rollout(dt=DT, goal=goal).quaternion)
        if new_goal_limit is not None:
            assert apart.max() <= new_goal_limit
        else:
            # Without smooth scaling the start term is missing: another system for new goals.
            assert apart.max() >= 0.1  # measured 0.25 rad


def test_our_fit_is_close_to_the_exact_movement_primitives_system(dmp, mp_system):
    _, _, goals, truth = mp_system
    for name, goal in goals.items():
        ours = dmp.rollout(dt=DT, goal=goal, initial_angular_velocity=np.zeros(3))
        # the two derivative estimates' difference, as it shows in the rollouts: 0.13 mrad
        assert angle_between(ours.quaternion, truth[name]).max() <= 0.5e-3
