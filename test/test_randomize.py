"""Randomised robots: a sample changes exactly the model fields it says, by its values, and
nothing else; samples come from their seed alone; a sample recorded whole is the same robot."""

from __future__ import annotations

import dataclasses
import json
import math

import mujoco
import numpy as np
import pytest

from dmp_kick.model import load_mujoco_model
from dmp_kick.model.nao_table import BALL_MASS, BALL_RADIUS, joint_names
from dmp_kick.model.servo import SimParameters
from dmp_kick.sim.randomize import (
    LINK_NAMES,
    MAX_DELAY,
    NOMINAL,
    RANGES,
    RandomizedWorld,
    RobotSample,
    draw_robot,
    sample_rng,
    tilted_gravity,
)
from dmp_kick.sim.world import NaoWorld

# What mj_setConst derives from masses and COM offsets (and from the ball's size: its
# bounding volume), besides the fields a sample writes.
DERIVED = {
    "body_subtreemass",
    "body_invweight0",
    "dof_invweight0",
    "actuator_acc0",
    "body_sameframe",
    "dof_M0",
    "dof_length",
    "cam_poscom0",
    "light_poscom0",
    "bvh_aabb",
}


@pytest.fixture(scope="module")
def world() -> RandomizedWorld:
    return RandomizedWorld()


@pytest.fixture(scope="module")
def reference() -> mujoco.MjModel:
    """The scene compiled with a 30 ms control history and no delay: the nominal robot."""
    model = load_mujoco_model(SimParameters(actuator_delay=MAX_DELAY))
    model.actuator_delay[:] = 0.0
    return model


def changed(model: mujoco.MjModel, reference: mujoco.MjModel) -> set[str]:
    """Names of the model's array fields (and ``opt.gravity``) that differ from reference's."""
    names = set()
    for name in dir(model):
        value = getattr(model, name, None)
        if name.startswith("_") or not isinstance(value, np.ndarray):
            continue
        if not np.array_equal(value, getattr(reference, name)):
            names.add(name)
    if not np.array_equal(model.opt.gravity, reference.opt.gravity):
        names.add("opt.gravity")
    return names


@pytest.fixture(scope="module")
def sample(world) -> RobotSample:
    return draw_robot(sample_rng(7, 1, 3), world.actuators)


def test_the_nominal_sample_is_the_built_scene(world, reference) -> None:
    world.apply(NOMINAL)
    assert changed(world.model, reference) == set()


@pytest.mark.parametrize(
    ("names", "fields"),
    [
        (("delay",), {"actuator_delay"}),
        (("kp_scale", "kv_scale"), {"actuator_gainprm", "actuator_biasprm"}),
        (("joint_friction",), {"dof_frictionloss", "dof_damping"}),
        (("floor_friction",), {"geom_friction"}),
        (("floor_tilt",), {"opt.gravity"}),
        (("ball_noise",), set()),  # the planner's error: nothing in the simulated world
    ],
)
def test_each_parameter_changes_its_fields_alone(world, reference, sample, names, fields) -> None:
    world.apply(sample.with_only(*names))
    assert changed(world.model, reference) == fields
    world.apply(NOMINAL)


def test_masses_and_com_offsets_change_the_links_by_their_values(world, reference, sample):
    world.apply(sample.with_only("mass_scale", "com_offset"))
    assert changed(world.model, reference) - DERIVED == {"body_mass", "body_inertia", "body_ipos"}
    model = world.model
    links = [model.body(n).id for n in LINK_NAMES]
    others = np.setdiff1d(np.arange(model.nbody), links)
    scale = np.array([sample.mass_scale[n] for n in LINK_NAMES])
    np.testing.assert_allclose(model.body_mass[links], reference.body_mass[links] * scale)
    np.testing.assert_allclose(
        model.body_inertia[links], reference.body_inertia[links] * scale[:, None]
    )
    offsets = np.array([sample.com_offset[n] for n in LINK_NAMES])
    np.testing.assert_allclose(model.body_ipos[links], reference.body_ipos[links] + offsets)
    assert np.array_equal(model.body_mass[others], reference.body_mass[others])
    assert world.robot_mass == pytest.approx(float(np.sum(reference.body_mass[links] * scale)))
    world.apply(NOMINAL)


def test_the_servo_fields_hold_the_sample_s_values(world, reference, sample) -> None:
    world.apply(sample)
    model = world.model
    kp = np.array([sample.kp_scale[n] for n in world.actuators])
    kv = np.array([sample.kv_scale[n] for n in world.actuators])
    np.testing.assert_allclose(model.actuator_gainprm[:, 0], reference.actuator_gainprm[:, 0] * kp)
    np.testing.assert_allclose(model.actuator_biasprm[:, 1], reference.actuator_biasprm[:, 1] * kp)
    np.testing.assert_allclose(model.actuator_biasprm[:, 2], reference.actuator_biasprm[:, 2] * kv)
    assert np.all(model.actuator_delay == sample.delay)
    dofs = [model.joint(n).dofadr[0] for n in joint_names()]
    np.testing.assert_allclose(
        model.dof_frictionloss[dofs], reference.dof_frictionloss[dofs] * sample.joint_friction
    )
    np.testing.assert_allclose(
        model.dof_damping[dofs], reference.dof_damping[dofs] * sample.joint_friction
    )
    # A full stiffness is the sample's gain, not the table's.
    assert world.stiffness()["RKneePitch"] == pytest.approx(1.0)
    world.apply(NOMINAL)


def test_the_floor_friction_is_the_scene_built_with_it(world, sample) -> None:
    world.apply(sample.with_only("floor_friction"))
    built = load_mujoco_model(SimParameters(floor_friction=sample.floor_friction))
    assert np.array_equal(world.model.geom_friction, built.geom_friction)
    world.apply(NOMINAL)


def test_the_ball_is_the_sample_s_and_rests_at_its_radius(world, reference, sample) -> None:
    world.apply(sample.with_only("ball_mass", "ball_radius"))
    model = world.model
    ball = model.body("ball").id
    geom = model.geom("ball").id
    assert changed(model, reference) - DERIVED == {
        "body_mass",
        "body_inertia",
        "geom_size",
        "geom_rbound",
        "geom_aabb",
    }
    assert model.body_mass[ball] == sample.ball_mass
    np.testing.assert_allclose(
        model.body_inertia[ball], 0.4 * sample.ball_mass * sample.ball_radius**2
    )
    assert model.geom_size[geom, 0] == model.geom_rbound[geom] == sample.ball_radius
    # SPL ball (rule book 100 mm, 44 g; the sources' spread): ±1 mm, ±1 g.
    assert abs(2 * sample.ball_radius - 2 * BALL_RADIUS) <= 0.001
    assert abs(sample.ball_mass - BALL_MASS) <= 0.001
    world.place_ball(world.ball_resting(np.array([0.3, 0.3])))
    world.step(20)
    sunk = sample.ball_radius - world.ball_position()[2]
    world.apply(NOMINAL)
    world.place_ball(world.ball_resting(np.array([0.3, 0.3])))
    world.step(20)
    # It rests on the floor as the nominal ball does (the soft contact sinks it by ~0.4 mm).
    assert sunk == pytest.approx(BALL_RADIUS - world.ball_position()[2], abs=5e-5)


def test_a_sample_leaves_nothing_behind(world, reference, sample) -> None:
    world.apply(sample)
    world.apply(NOMINAL)
    assert changed(world.model, reference) == set()


def test_a_delay_set_in_the_compiled_model_is_the_one_built_in(world) -> None:
    built = NaoWorld(SimParameters(actuator_delay=0.02))
    world.apply(RobotSample(delay=0.02))
    for each in (built, world):
        each.reset()
        each.set_targets({"RKneePitch": each.targets()["RKneePitch"] + 0.3})
        each.step(30)
    assert np.array_equal(built.data.qpos, world.data.qpos)
    world.apply(NOMINAL)


def test_a_delayed_servo_starts_on_the_targets_it_held(world) -> None:
    """After a reset the control history holds the stand's targets, not zeros: a 30 ms late
    robot stands as the undelayed one does."""
    plain = NaoWorld()
    world.apply(RobotSample(delay=MAX_DELAY))
    for each in (plain, world):
        each.reset()
        each.step(10)
    assert np.max(np.abs(plain.data.qpos - world.data.qpos)) < 1e-6
    world.apply(NOMINAL)


def test_the_tilted_floor_is_sensed_against_gravity(world) -> None:
    world.apply(NOMINAL)
    level = world.imu()
    tilt = math.radians(1.0)
    world.apply(RobotSample(floor_tilt=(0.0, tilt)))
    np.testing.assert_allclose(
        world.model.opt.gravity, [9.81 * math.sin(tilt), 0.0, -9.81 * math.cos(tilt)], atol=1e-12
    )
    # The robot stands as on a level floor, which is turned by 1° about y: its IMU reads 1°
    # more pitch (the floor rises towards -x: upright on it leans forward), no more roll.
    tilted = world.imu()
    assert tilted.pitch - level.pitch == pytest.approx(tilt, abs=1e-9)
    assert tilted.roll == pytest.approx(level.roll, abs=1e-9)
    np.testing.assert_allclose(tilted_gravity((0.0, 0.0)), [0.0, 0.0, -9.81])
    world.apply(NOMINAL)


def test_samples_come_from_their_seed_alone_and_stay_in_range(world) -> None:
    first = draw_robot(sample_rng(5, 1, 42), world.actuators)
    assert first == draw_robot(sample_rng(5, 1, 42), world.actuators)
    assert first != draw_robot(sample_rng(5, 1, 43), world.actuators)
    assert first != draw_robot(sample_rng(6, 1, 42), world.actuators)
    for index in range(50):
        robot = draw_robot(sample_rng(5, 1, index), world.actuators)
        assert all(abs(v - 1) <= RANGES.mass for v in robot.mass_scale.values())
        assert all(max(map(abs, v)) <= RANGES.com_offset for v in robot.com_offset.values())
        assert all(abs(v - 1) <= RANGES.gain for v in robot.kp_scale.values())
        assert 0.0 <= robot.delay <= 0.030
        assert 0.5 <= robot.joint_friction <= 2.0
        assert 0.6 <= robot.floor_friction <= 1.2
        assert robot.tilt <= math.radians(1.0) + 1e-12
        assert 0.099 <= 2 * robot.ball_radius <= 0.101 and 0.043 <= robot.ball_mass <= 0.045


def test_a_sample_written_out_is_the_same_robot(world, sample) -> None:
    again = RobotSample.from_dict(json.loads(json.dumps(sample.to_dict())))
    assert again == sample
    with pytest.raises(ValueError, match="unknown robot sample fields"):
        RobotSample.from_dict({"mass": 1.0})
    with pytest.raises(ValueError, match="servo delay"):
        RobotSample(delay=0.05)
    with pytest.raises(ValueError, match="unknown links"):
        world.apply(dataclasses.replace(NOMINAL, mass_scale={"Tail": 1.1}))
