"""The MuJoCo world: standing, servo lag, ball kick and rolling, measurements and helpers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmp_kick.core.support import signed_distance
from dmp_kick.model.mjcf import FLOOR_GEOM, FOOT_SHELL_HEIGHT, ROOT_JOINT, TORSO_SITE
from dmp_kick.model.nao_table import BALL_RADIUS, ROOT_LINK, STAND_INIT, foot_link, sole_hull
from dmp_kick.model.servo import SimParameters
from dmp_kick.sim.world import NaoWorld

GRAVITY = 9.81
SQUAT_FREQUENCY = 1.0
SQUAT_KNEE_AMPLITUDE = 0.10


def fitted_phase(times: np.ndarray, signal: np.ndarray, frequency: float) -> float:
    """Phase (rad) of the ``frequency`` component of ``signal`` by least squares.

    An offset and a linear trend are fitted too, so the slow settling of the stance does not
    leak into the phase.
    """
    omega = 2.0 * math.pi * frequency
    basis = np.column_stack(
        [np.sin(omega * times), np.cos(omega * times), np.ones_like(times), times]
    )
    sine, cosine, _, _ = np.linalg.lstsq(basis, signal, rcond=None)[0]
    return math.atan2(cosine, sine)


def squat_lag(params: SimParameters, joint: str = "RKneePitch") -> float:
    """Lag (s) of ``joint`` behind a 1 Hz standing squat (both knees, hips and ankles).

    The targets change every physics step, so the only extra lag is half a step of hold.
    """
    world = NaoWorld(params, control_period=params.timestep)
    world.step(round(0.5 / params.timestep))
    start = world.time
    times, commanded, measured = [], [], []
    while world.time - start < 4.0:
        t = world.time - start
        wave = math.sin(2.0 * math.pi * SQUAT_FREQUENCY * t)
        targets = {}
        for side in "LR":
            targets[f"{side}KneePitch"] = (
                STAND_INIT[f"{side}KneePitch"] + SQUAT_KNEE_AMPLITUDE * wave
            )
            for pitch in ("HipPitch", "AnklePitch"):
                name = f"{side}{pitch}"
                targets[name] = STAND_INIT[name] - 0.5 * SQUAT_KNEE_AMPLITUDE * wave
        world.set_targets(targets)
        times.append(t)
        commanded.append(targets[joint])
        world.step()
        measured.append(world.joint_positions([joint])[joint])
    assert not world.fallen()
    # Skip the first period, where the servo settles into the periodic response.
    steady = np.array(times) >= 1.0
    t = np.array(times)[steady]
    # A measurement is taken one step after its command was set.
    command_phase = fitted_phase(t, np.array(commanded)[steady], SQUAT_FREQUENCY)
    response_phase = fitted_phase(t + params.timestep, np.array(measured)[steady], SQUAT_FREQUENCY)
    # Wrapped to (-pi, pi]: hip and ankle move against the knee, so their phases sit near +-pi.
    difference = (command_phase - response_phase + math.pi) % (2.0 * math.pi) - math.pi
    lag = difference / (2.0 * math.pi * SQUAT_FREQUENCY)
    print(f"{joint} lag behind a 1 Hz squat: {1000.0 * lag:.1f} ms")
    return lag


def test_stands_ten_seconds_with_cop_on_the_com_projection() -> None:
    world = NaoWorld()
    start = world.torso_pose()
    weight = world.robot_mass * GRAVITY
    cop_offsets = []
    cop_margins = []
    while world.time < 10.0 - 1e-9:
        world.step()
        cop = world.center_of_pressure()
        assert cop is not None
        cop_margins.append(signed_distance(cop.point[:2], world.support_polygon())[0])
        assert cop_margins[-1] > 0.03
        if world.time >= 2.0:
            cop_offsets.append(np.linalg.norm(cop.point[:2] - world.com()[:2]))
            assert cop.normal_force == pytest.approx(weight, rel=1e-3)
    end = world.torso_pose()
    # StandInit itself pitches the torso 5.73 deg forward; the servos must hold that posture.
    assert math.degrees(abs(end.tilt - start.tilt)) < 2.0
    assert np.linalg.norm(end.position - start.position) < 0.005
    assert max(cop_offsets) < 0.001
    left, right = world.center_of_pressure("left"), world.center_of_pressure("right")
    assert left is not None and right is not None
    assert left.normal_force == pytest.approx(0.5 * weight, rel=0.05)
    total = (left.point * left.normal_force + right.point * right.normal_force) / (
        left.normal_force + right.normal_force
    )
    np.testing.assert_allclose(world.center_of_pressure().point, total, atol=1e-12)
    assert not world.fallen()
    print(
        f"10 s stand: torso drift {1000 * np.linalg.norm(end.position - start.position):.1f} mm,"
        f" tilt change {math.degrees(abs(end.tilt - start.tilt)):.2f} deg, CoP at least"
        f" {1000 * min(cop_margins):.0f} mm inside the support polygon, CoP - COM"
        f" {1000 * max(cop_offsets):.3f} mm after 2 s"
    )


def test_leg_tracks_a_1hz_motion_within_20ms() -> None:
    lag = squat_lag(SimParameters())
    assert 0.0 < lag < 0.020
    assert 0.0 < squat_lag(SimParameters(), joint="LHipPitch") < 0.020


def test_actuator_delay_adds_its_latency_to_the_lag() -> None:
    undelayed = squat_lag(SimParameters())
    delayed = squat_lag(SimParameters(actuator_delay=0.020))
    assert delayed - undelayed == pytest.approx(0.020, abs=0.003)


def ramp(start: float, end: float, fraction: float) -> float:
    """Cosine blend from ``start`` to ``end`` as ``fraction`` goes 0 -> 1 (clamped)."""
    s = min(max(fraction, 0.0), 1.0)
    return start + (end - start) * (0.5 - 0.5 * math.cos(math.pi * s))


def test_right_foot_kicks_the_ball_which_rolls_and_stops() -> None:
    world = NaoWorld()
    world.step(50)
    # Held at the torso so the scripted swing cannot topple the robot; the left foot stays down.
    world.hold_torso()
    sole = world.sole_pose("right")
    toe = max(x for x, _ in sole_hull("right"))
    # Touching the top front edge of the foot shell, on the toe's lateral position.
    reach = math.sqrt(BALL_RADIUS**2 - (BALL_RADIUS - FOOT_SHELL_HEIGHT) ** 2)
    ball_start = sole.position + sole.rotation @ [toe + reach + 0.002, 0.01, 0.0]
    world.place_ball(ball_start[:2])
    world.step(100)
    np.testing.assert_allclose(world.ball_position()[:2], ball_start[:2], atol=1e-4)

    stand = {name: STAND_INIT[name] for name in ("RHipPitch", "RKneePitch", "RAnklePitch")}
    back = {"RHipPitch": -0.30, "RKneePitch": 1.30, "RAnklePitch": -0.75}
    through = {"RHipPitch": -0.70, "RKneePitch": 0.80, "RAnklePitch": -0.30}
    touched: set[str] = set()
    kick_start = world.time
    top_speed = 0.0
    while world.time - kick_start < 5.0:
        t = world.time - kick_start
        if t < 0.4:
            targets = {k: ramp(stand[k], back[k], t / 0.4) for k in stand}
        elif t < 0.7:
            targets = {k: ramp(back[k], through[k], (t - 0.4) / 0.3) for k in stand}
        else:
            targets = {k: ramp(through[k], stand[k], (t - 0.8) / 0.5) for k in stand}
        world.set_targets(targets)
        touched |= world.ball_contacts()
        world.step()
        top_speed = max(top_speed, float(np.linalg.norm(world.ball_velocity())))
    travelled = world.ball_position() - ball_start
    print(f"ball: top speed {top_speed:.2f} m/s, travelled {travelled[0]:.3f} m, touched {touched}")
    assert touched & {"r_foot", "r_shin"}
    assert top_speed > 0.3
    assert travelled[0] > 0.2
    assert abs(travelled[1]) < 0.5 * travelled[0]
    assert np.linalg.norm(world.ball_velocity()) < 0.01
    assert world.ball_position()[2] == pytest.approx(BALL_RADIUS, abs=1e-3)


def test_ball_rolls_out_like_on_carpet() -> None:
    world = NaoWorld()
    world.place_ball((0.0, 1.0), velocity=(1.0, 0.0, 0.0))
    samples = []
    while world.time < 6.0:
        world.step()
        samples.append((world.time, float(np.linalg.norm(world.ball_velocity()))))
    times, speeds = np.array(samples).T
    # The ball slides first, then rolls (at 5/7 of the speed for a solid sphere).
    rolling = (times > 0.5) & (times < 1.5)
    slope, intercept = np.polyfit(times[rolling], speeds[rolling], 1)
    assert -slope == pytest.approx(SimParameters().ball_rolling_deceleration, rel=0.1)
    assert intercept == pytest.approx(5.0 / 7.0, abs=0.03)
    assert speeds[-1] < 0.01


@pytest.mark.parametrize(("restitution", "contact_time"), [(0.55, 0.010), (0.3, 0.012)])
def test_ball_rebounds_from_a_held_foot_with_the_configured_restitution(
    restitution: float, contact_time: float
) -> None:
    """A ball thrown at the foot of a robot held in the air, gravity off: the rebound ratio
    and the contact duration are the configured ones (the servo-held leg gives a little)."""
    params = SimParameters(ball_restitution=restitution, ball_contact_time=contact_time)
    world = NaoWorld(params, control_period=params.timestep)
    world.model.opt.gravity[:] = 0.0
    world.data.qpos[world.model.joint(ROOT_JOINT).qposadr[0] + 2] += 0.2  # feet in the air
    world.hold_torso()
    world.step(100)
    sole = world.sole_pose("right")
    world.place_ball(sole.position + sole.rotation @ np.array([0.25, 0.0, 0.02]), (-2.0, 0, 0))
    touching, durations, rebound = False, 0, 0.0
    while world.time < 1.0 and rebound == 0.0:
        world.step()
        now = "r_foot" in world.ball_contacts()
        durations += int(now)
        if touching and not now:
            rebound = float(world.ball_velocity()[0]) / 2.0
        touching = now
    assert rebound == pytest.approx(restitution, abs=0.05)
    assert durations * world.params.timestep == pytest.approx(contact_time, abs=0.0021)


def test_hold_torso_keeps_the_robot_in_the_air() -> None:
    world = NaoWorld()
    world.step()
    world.hold_torso()
    lifted = world.torso_pose().position
    # Fold both legs up: the feet leave the floor while the torso stays where it was held.
    for side in "LR":
        world.set_targets(
            {f"{side}HipPitch": -1.0, f"{side}KneePitch": 2.0, f"{side}AnklePitch": -1.0}
        )
    world.step(100)
    assert np.linalg.norm(world.torso_pose().position - lifted) < 0.002
    assert world.center_of_pressure() is None
    assert world.sole_pose("left").position[2] > 0.05
    world.hold_torso(False)
    world.step(100)
    assert world.center_of_pressure() is not None


def test_fallen_when_the_ankles_tip_the_robot_over() -> None:
    world = NaoWorld()
    world.step(10)
    assert not world.fallen()
    world.set_targets({"LAnklePitch": 0.5, "RAnklePitch": 0.5})
    world.step(300)
    assert world.fallen()
    assert world.torso_pose().tilt > math.radians(30.0)


def test_servo_loads_reach_one_where_a_servo_gives_its_torque_limit() -> None:
    world = NaoWorld()
    world.step(50)
    standing = world.servo_loads()
    assert len(standing) == world.model.nu
    # Standing still, the legs carry the body with a fraction of their torque.
    assert 0.0 < max(standing.values()) < 0.5
    # Ankles told 0.5 rad off (12 x the 0.04 rad saturation error): both at their limit.
    world.set_targets({"LAnklePitch": 0.5, "RAnklePitch": 0.5})
    world.step(2)
    loads = world.servo_loads()
    assert loads["LAnklePitch"] == pytest.approx(1.0) and loads["RAnklePitch"] == pytest.approx(1.0)
    assert loads["LShoulderPitch"] < 0.5


def test_targets_by_name_with_the_coupled_hip() -> None:
    world = NaoWorld()
    world.set_targets({"RHipYawPitch": -0.2})
    assert world.targets()["LHipYawPitch"] == -0.2
    assert world.targets()["RHipYawPitch"] == -0.2
    world.set_targets({"LHipYawPitch": -0.1, "RHipYawPitch": -0.1, "HeadYaw": 0.3})
    assert world.targets()["HeadYaw"] == 0.3
    with pytest.raises(ValueError):
        world.set_targets({"LHipYawPitch": -0.1, "RHipYawPitch": 0.1})
    with pytest.raises(KeyError):
        world.set_targets({"LToe": 0.0})
    world.step(50)
    positions = world.joint_positions()
    assert len(positions) == 26
    assert positions["RHipYawPitch"] == pytest.approx(positions["LHipYawPitch"], abs=1e-3)
    assert positions["HeadYaw"] == pytest.approx(0.3, abs=0.01)
    assert set(world.joint_velocities(["HeadYaw"])) == {"HeadYaw"}


def test_measurements_follow_new_targets_before_stepping() -> None:
    world = NaoWorld()
    world.step(100)
    before = world.center_of_pressure()
    world.set_targets({"LAnklePitch": STAND_INIT["LAnklePitch"] + 0.05})
    after = world.center_of_pressure()
    assert before is not None and after is not None
    # The new ankle torque moves the pressure at once, before anything has moved.
    assert abs(after.point[0] - before.point[0]) > 0.002


def test_the_floor_contacts_are_read_anew_for_every_state() -> None:
    # The contacts are read once per state and kept for the CoP and FSR queries of that state.
    watched, unwatched = NaoWorld(), NaoWorld()
    leaned = {"LAnklePitch": STAND_INIT["LAnklePitch"] + 0.05}
    for world in (watched, unwatched):
        world.step(20)
        world.set_targets(leaned)
    readings = []
    for _ in range(30):
        watched.step()
        readings.append((watched.center_of_pressure().point, watched.fsr("left")))
    unwatched.step(30)
    assert abs(readings[-1][0][0] - readings[0][0][0]) > 1e-3  # the pressure moved meanwhile
    np.testing.assert_array_equal(readings[-1][0], unwatched.center_of_pressure().point)
    np.testing.assert_array_equal(readings[-1][1], unwatched.fsr("left"))


def test_support_polygon_covers_both_soles() -> None:
    world = NaoWorld()
    world.step(10)
    polygon = world.support_polygon()
    xs, ys = polygon[:, 0], polygon[:, 1]
    assert xs.min() == pytest.approx(-0.05072, abs=1e-3)
    assert xs.max() == pytest.approx(0.09942, abs=1e-3)
    assert ys.max() == pytest.approx(0.05 + 0.05002, abs=1e-3)
    assert ys.min() == pytest.approx(-0.05 - 0.05002, abs=1e-3)


def standing_world() -> NaoWorld:
    from dmp_kick.core.kick_control import kick_stance
    from dmp_kick.sim.kick_run import stand_in_posture

    world = NaoWorld(control_period=0.012)
    stand_in_posture(world, kick_stance(), "left")
    world.step(40)
    return world


def test_the_fsrs_split_each_foot_s_load_at_its_centre_of_pressure() -> None:
    from dmp_kick.model.nao_table import FSR_POSITIONS

    world = standing_world()
    total = 0.0
    for side in ("left", "right"):
        forces = world.fsr(side)
        pressure = world.center_of_pressure(side)
        sole = world.sole_pose(side)
        local = sole.rotation.T @ (pressure.point - sole.position)
        assert np.all(forces > 0.0) and np.all(forces < 25.0)
        assert forces.sum() == pytest.approx(pressure.normal_force, rel=1e-9)
        # The sensors' moments put the centre of pressure where the contacts have it.
        cop = forces @ np.array(FSR_POSITIONS[side]) / forces.sum()
        np.testing.assert_allclose(cop, local[:2], atol=1e-9)
        total += forces.sum()
    assert total == pytest.approx(world.robot_mass * GRAVITY, rel=0.01)


def test_the_imu_reads_the_specific_force_and_the_torso_s_tilt() -> None:
    world = standing_world()
    imu = world.imu()
    np.testing.assert_allclose(imu.linear_acceleration, [0.0, 0.0, GRAVITY], atol=0.05)
    assert np.abs(imu.angular_velocity).max() < 0.01
    torso = world.torso_pose().rotation
    assert imu.pitch == pytest.approx(math.asin(-torso[2, 0]), abs=1e-12)
    # Hanging from the weld, tipped forward by 0.3 rad: gravity moves into -x of the torso.
    world.hold_torso(True)
    mocap = world.model.body_mocapid[world.model.body("torso_hold_anchor").id]
    world.data.mocap_quat[mocap] = (math.cos(0.15), 0.0, math.sin(0.15), 0.0)
    world.step(100)
    imu = world.imu()
    assert imu.pitch == pytest.approx(0.3, abs=0.01)
    assert imu.linear_acceleration[0] == pytest.approx(-GRAVITY * math.sin(0.3), abs=0.1)


def test_stiffness_scales_the_servo_gain() -> None:
    world = NaoWorld(control_period=0.012)
    world.hold_torso(True)
    world.set_targets({"LShoulderPitch": 0.0, "RShoulderPitch": 0.0})  # arms forward
    world.set_stiffness({"LShoulderPitch": 0.0, "RShoulderPitch": 1.0})
    world.step(100)
    arms = world.joint_positions(["LShoulderPitch", "RShoulderPitch"])
    # The limp arm hangs down (pitch > 0 is down); the stiff one holds within its servo's sag.
    assert arms["LShoulderPitch"] > 1.0
    assert abs(arms["RShoulderPitch"]) < 0.05
    assert world.stiffness()["LShoulderPitch"] == 0.0
    with pytest.raises(ValueError, match="must be in"):
        world.set_stiffness({"HeadYaw": 1.5})


def test_the_resting_foot_pushes_away_a_ball_placed_into_its_toe() -> None:
    # Why the planner refuses a ball nearer a sole outline than its radius (kick_geometry.
    # foot_overlap): placed 2.6 mm into the right toe the ball is pushed out and rolls off;
    # placed 0.6 mm clear of it, it stays.
    travels = []
    for ball_x in (0.1465, 0.1500):
        world = standing_world()
        world.place_ball((ball_x, -0.05))
        start = world.ball_position()[:2].copy()
        world.step(round(1.0 / world.control_period))
        travels.append(float(np.linalg.norm(world.ball_position()[:2] - start)))
    assert travels[0] > 0.02
    assert travels[1] < 0.001


@pytest.mark.parametrize("delay", [0.0, 0.02], ids=["servo", "delayed-servo"])
def test_a_step_after_a_read_is_mj_step_to_the_bit(monkeypatch, delay) -> None:
    # A read runs mj_forward; the next step reuses its position and velocity stages unless the
    # state was moved since (here once, behind the world's back).
    import mujoco

    skipped = []
    forward_skip = mujoco.mj_forwardSkip
    monkeypatch.setattr(mujoco, "mj_forwardSkip", lambda *a: skipped.append(1) or forward_skip(*a))
    read, unread = (NaoWorld(SimParameters(actuator_delay=delay)) for _ in range(2))
    for k in range(60):
        targets = {
            "LKneePitch": STAND_INIT["LKneePitch"] + 0.3 * math.sin(k / 7),
            "RAnklePitch": STAND_INIT["RAnklePitch"] + 0.1 * math.sin(k / 5),
        }
        for world in (read, unread):
            world.set_targets(targets)
        read.center_of_pressure()
        read.imu()
        if k == 30:
            for world in (read, unread):
                world.data.qvel[6] += 0.5
        for world in (read, unread):
            world.step()
    assert len(skipped) == 59
    np.testing.assert_array_equal(read.data.qpos, unread.data.qpos)
    np.testing.assert_array_equal(read.data.qvel, unread.data.qvel)
    np.testing.assert_array_equal(read.data.act, unread.data.act)


def test_the_centres_of_pressure_are_the_contacts_sums_in_contact_order() -> None:
    from dmp_kick.sim.contact import floor_contacts

    world = standing_world()
    world.place_ball((0.3, 0.0))
    world.step(20)
    world.com()  # the read's mj_forward: the contacts of this state
    model = world.model
    contacts = floor_contacts(model, world.data, model.geom(FLOOR_GEOM).id)
    bodies = model.geom_bodyid[contacts.geoms]
    parts = {
        None: model.body_rootid[bodies] == model.body(ROOT_LINK).id,
        "left": bodies == model.body(foot_link("left")).id,
        "right": bodies == model.body(foot_link("right")).id,
    }
    assert 0 < parts["left"].sum() < parts[None].sum() < len(bodies)  # the ball is on the floor
    for part, mask in parts.items():
        normal = moment_x = moment_y = 0.0
        for position, force in zip(contacts.positions[mask], contacts.forces[mask], strict=True):
            normal += force[2]
            moment_x += force[2] * position[0]
            moment_y += force[2] * position[1]
        pressure = world.center_of_pressure(part)
        assert pressure.normal_force == normal
        np.testing.assert_array_equal(pressure.point, [moment_x / normal, moment_y / normal, 0])


def test_the_fsr_split_is_the_least_squares_split_of_numpy() -> None:
    from dmp_kick.model.nao_table import FSR_POSITIONS

    world = standing_world()
    world.set_targets({"LAnklePitch": STAND_INIT["LAnklePitch"] + 0.04})
    world.step(3)
    for side in ("left", "right"):
        pressure = world.center_of_pressure(side)
        sole = world.sole_pose(side)
        local = sole.rotation.T @ (pressure.point - sole.position)
        # The minimum-norm shares with the foot's sum and centre of pressure.
        sensors = np.array(FSR_POSITIONS[side])
        basis = np.linalg.pinv(np.vstack([np.ones(len(sensors)), sensors.T]))
        shares = np.clip(basis @ [1.0, local[0], local[1]], 0.0, None)
        expected = np.minimum(pressure.normal_force * shares / shares.sum(), 25.0)
        np.testing.assert_allclose(world.fsr(side), expected, rtol=0.0, atol=1e-13)


def test_the_imu_s_specific_force_is_numpy_s_to_the_bit() -> None:
    import mujoco

    from dmp_kick.model.nao_table import ACCELEROMETER_POSITION

    world = standing_world()
    world.set_targets({"LHipRoll": 0.3, "RHipRoll": -0.3})
    world.step(8)  # moving and turning
    imu = world.imu()
    model, data = world.model, world.data
    site = model.site(TORSO_SITE).id
    velocity, acceleration = np.zeros(6), np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_SITE, site, velocity, 1)
    mujoco.mj_objectAcceleration(model, data, mujoco.mjtObj.mjOBJ_SITE, site, acceleration, 1)
    omega, alpha, lever = velocity[:3], acceleration[:3], np.array(ACCELEROMETER_POSITION)
    expected = acceleration[3:] + np.cross(alpha, lever) + np.cross(omega, np.cross(omega, lever))
    assert np.abs(omega).max() > 0.01
    np.testing.assert_array_equal(imu.linear_acceleration, expected)
    np.testing.assert_array_equal(imu.angular_velocity, omega)
