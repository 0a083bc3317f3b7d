"""The generated NAO models: masses, kinematics and limits agree with the table and each other."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.model import (
    center_of_mass,
    export_models,
    load_mujoco_model,
    load_pinocchio_model,
    total_mass,
)
from dmp_kick.model.mjcf import (
    BALL_JOINT,
    FOOT_SHELL_HEIGHT,
    ROOT_JOINT,
    SOLE_CONTACT_INSET,
    SOLE_CONTACT_RADIUS,
    build_mjcf,
    sole_contact_points,
)
from dmp_kick.model.nao_table import (
    BALL_MASS,
    BALL_RADIUS,
    COUPLED_JOINTS,
    FOOT_HEIGHT,
    JOINTS,
    LEFT_SOLE_HULL,
    STAND_INIT,
    actuated_joint_names,
    joint,
    joint_limits,
    joint_names,
    leg_joints,
    mirror_sole_hull,
    sole_hull,
)
from dmp_kick.model.nao_table import total_mass as table_total_mass
from dmp_kick.model.servo import SimParameters
from dmp_kick.model.urdf import build_urdf

REPO = Path(__file__).resolve().parents[1]
EFFECTOR_FRAMES = ("l_sole", "r_sole", "l_gripper", "r_gripper")
V6_MASS = 5.35975  # sum of the V6 links (nao_parameters.md section 3)
FINGER_DUMMIES = 2 * 2e-6


@pytest.fixture(scope="module")
def pinocchio_model() -> pin.Model:
    return load_pinocchio_model()


@pytest.fixture(scope="module")
def mujoco_model() -> mujoco.MjModel:
    return load_mujoco_model()


def mujoco_at(model: mujoco.MjModel, q: dict[str, float]) -> mujoco.MjData:
    """MuJoCo data with the torso free joint at the identity and the joints at ``q``."""
    data = mujoco.MjData(model)
    address = model.joint(ROOT_JOINT).qposadr[0]
    data.qpos[address : address + 7] = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    for name, value in q.items():
        data.qpos[model.joint(name).qposadr[0]] = value
    mujoco.mj_kinematics(model, data)
    return data


def pinocchio_q(model: pin.Model, q: dict[str, float]) -> np.ndarray:
    vector = pin.neutral(model)
    for name, value in q.items():
        vector[model.joints[model.getJointId(name)].idx_q] = value
    return vector


def test_table_lists_26_naoqi_joints_with_25_driven() -> None:
    names = joint_names()
    assert len(names) == 26 and len(set(names)) == 26
    assert {"LHand", "RHand", "LHipYawPitch", "RHipYawPitch"} <= set(names)
    assert len(actuated_joint_names()) == 25
    assert "RHipYawPitch" not in actuated_joint_names()
    assert leg_joints("right") == (
        "RHipYawPitch",
        "RHipRoll",
        "RHipPitch",
        "RKneePitch",
        "RAnklePitch",
        "RAnkleRoll",
    )
    with pytest.raises(ValueError):
        leg_joints("middle")


def test_table_choices_from_the_parameter_document() -> None:
    assert table_total_mass() == pytest.approx(V6_MASS + FINGER_DUMMIES, abs=1e-9)
    # Right knee: the docs' own range (-5.90 .. 121.47 deg), not the URDF copy of the left knee.
    assert math.degrees(joint("RKneePitch").lower) == pytest.approx(-5.90, abs=0.01)
    assert math.degrees(joint("RKneePitch").upper) == pytest.approx(121.47, abs=0.01)
    assert joint("LKneePitch").lower == -0.0923279
    assert math.degrees(joint("LHipPitch").lower) == pytest.approx(-88.0, abs=0.01)
    for name in ("LHipYawPitch", "RHipYawPitch"):
        assert np.linalg.norm(joint(name).axis) == pytest.approx(1.0, abs=1e-15)
    assert set(STAND_INIT) == set(joint_names())


def test_sole_hull_is_convex_counter_clockwise_and_mirrors() -> None:
    hull = np.array(LEFT_SOLE_HULL)
    edges = np.roll(hull, -1, axis=0) - hull
    turns = edges[:, 0] * np.roll(edges[:, 1], -1) - edges[:, 1] * np.roll(edges[:, 0], -1)
    assert np.all(turns > 0.0)
    area = 0.5 * np.sum(hull[:, 0] * np.roll(hull[:, 1], -1) - np.roll(hull[:, 0], -1) * hull[:, 1])
    assert area == pytest.approx(11861e-6, rel=1e-3)  # 11 861 mm^2 (nao_parameters.md section 4)
    right = np.array(sole_hull("right"))
    assert sorted(map(tuple, right)) == sorted((x, -y) for x, y in LEFT_SOLE_HULL)
    assert mirror_sole_hull(sole_hull("right")) == LEFT_SOLE_HULL


def test_total_mass_in_both_models(
    pinocchio_model: pin.Model, mujoco_model: mujoco.MjModel
) -> None:
    assert total_mass(pinocchio_model) == pytest.approx(5.360, abs=0.001)
    floating = load_pinocchio_model(floating_base=True)
    assert pin.computeTotalMass(floating) == pytest.approx(5.360, abs=0.001)
    robot = mujoco_model.body_subtreemass[mujoco_model.body("torso").id]
    assert robot == pytest.approx(5.360, abs=0.001)
    assert robot == pytest.approx(total_mass(pinocchio_model), abs=1e-12)
    assert mujoco_model.body_mass[mujoco_model.body("ball").id] == pytest.approx(BALL_MASS)


def test_zero_pose_com_matches_the_parameter_document(pinocchio_model: pin.Model) -> None:
    data = pinocchio_model.createData()
    com = center_of_mass(pinocchio_model, data, pin.neutral(pinocchio_model))
    # (21.2, 0.2, -32.8) mm in the torso frame (nao_parameters.md section 3).
    np.testing.assert_allclose(com * 1000.0, [21.2, 0.2, -32.8], atol=0.06)


def test_zero_pose_soles_below_the_torso(
    pinocchio_model: pin.Model, mujoco_model: mujoco.MjModel
) -> None:
    data = pinocchio_model.createData()
    pin.framesForwardKinematics(pinocchio_model, data, pin.neutral(pinocchio_model))
    mj = mujoco_at(mujoco_model, {})
    for frame, y in (("l_sole", 0.050), ("r_sole", -0.050)):
        expected = np.array([0.0, y, -0.33309])
        pinocchio_position = data.oMf[pinocchio_model.getFrameId(frame)].translation
        np.testing.assert_allclose(pinocchio_position, expected, atol=1e-5)
        np.testing.assert_allclose(mj.site(frame).xpos, expected, atol=1e-5)


def test_effector_frames_agree_for_random_configurations(
    pinocchio_model: pin.Model, mujoco_model: mujoco.MjModel
) -> None:
    rng = np.random.default_rng(7)
    limits = joint_limits()
    pinocchio_data = pinocchio_model.createData()
    frame_ids = {f: pinocchio_model.getFrameId(f) for f in EFFECTOR_FRAMES}
    worst_position = worst_rotation = 0.0
    for _ in range(200):
        q = {name: rng.uniform(*limits[name]) for name in joint_names()}
        for follower, leader in COUPLED_JOINTS.items():
            q[follower] = q[leader]
        pin.framesForwardKinematics(
            pinocchio_model, pinocchio_data, pinocchio_q(pinocchio_model, q)
        )
        mj = mujoco_at(mujoco_model, q)
        for frame, frame_id in frame_ids.items():
            placement = pinocchio_data.oMf[frame_id]
            worst_position = max(
                worst_position, float(np.max(np.abs(placement.translation - mj.site(frame).xpos)))
            )
            worst_rotation = max(
                worst_rotation,
                float(np.max(np.abs(placement.rotation - mj.site(frame).xmat.reshape(3, 3)))),
            )
    assert worst_position < 1e-9
    assert worst_rotation < 1e-9


def test_joint_limits_in_both_models_equal_the_table(
    pinocchio_model: pin.Model, mujoco_model: mujoco.MjModel
) -> None:
    for spec in JOINTS:
        index = pinocchio_model.joints[pinocchio_model.getJointId(spec.name)].idx_q
        assert pinocchio_model.lowerPositionLimit[index] == spec.lower
        assert pinocchio_model.upperPositionLimit[index] == spec.upper
        assert pinocchio_model.velocityLimit[index] == spec.velocity
        assert pinocchio_model.effortLimit[index] == spec.effort
        mj_joint = mujoco_model.joint(spec.name)
        assert tuple(mj_joint.range) == (spec.lower, spec.upper)
        assert mj_joint.limited[0] == 1


def test_mujoco_servos_follow_the_table_and_parameters(mujoco_model: mujoco.MjModel) -> None:
    params = SimParameters()
    names = [mujoco_model.actuator(i).name for i in range(mujoco_model.nu)]
    assert sorted(names) == sorted(actuated_joint_names())
    for name in names:
        spec = joint(name)
        actuator = mujoco_model.actuator(name)
        assert mujoco_model.joint(actuator.trnid[0]).name == name
        assert tuple(actuator.ctrlrange) == (spec.lower, spec.upper)
        assert tuple(actuator.forcerange) == (-spec.effort, spec.effort)
        assert actuator.gainprm[0] == pytest.approx(spec.effort / params.saturation_error)
        assert actuator.biasprm[2] == pytest.approx(-params.kv(spec))
        assert mujoco_model.joint(name).armature[0] == pytest.approx(
            params.armature(spec), rel=1e-12
        )
    # Leg servos: kp = effort / 0.04 rad, armature = rotor inertia x ratio^2.
    assert mujoco_model.actuator("RKneePitch").gainprm[0] == pytest.approx(75.565, abs=1e-3)
    assert mujoco_model.joint("RHipRoll").armature[0] == pytest.approx(1e-7 * 201.3**2)


def test_hip_yaw_pitch_coupling(mujoco_model: mujoco.MjModel) -> None:
    coupling = mujoco_model.equality("hip_yaw_pitch_coupling")
    assert mujoco_model.joint(coupling.obj1id[0]).name == "RHipYawPitch"
    assert mujoco_model.joint(coupling.obj2id[0]).name == "LHipYawPitch"
    np.testing.assert_array_equal(coupling.data[:5], [0.0, 1.0, 0.0, 0.0, 0.0])
    assert '<mimic joint="LHipYawPitch" multiplier="1" offset="0" />' in build_urdf()


def test_stand_init_keyframe_rests_both_soles_on_the_floor(mujoco_model: mujoco.MjModel) -> None:
    data = mujoco.MjData(mujoco_model)
    mujoco.mj_resetDataKeyframe(mujoco_model, data, mujoco_model.key("stand_init").id)
    mujoco.mj_forward(mujoco_model, data)
    for frame, y in (("l_sole", 0.05), ("r_sole", -0.05)):
        np.testing.assert_allclose(data.site(frame).xpos, [0.0, y, 0.0], atol=1e-12)
        np.testing.assert_allclose(data.site(frame).xmat, np.eye(3).ravel(), atol=1e-12)
    for name, value in STAND_INIT.items():
        assert data.qpos[mujoco_model.joint(name).qposadr[0]] == pytest.approx(value, abs=1e-15)
    # StandInit heights (nao_parameters.md section 5): torso origin 320.4 mm, pitched 5.73 deg,
    # CoM 274.3 mm high and 23.4 mm ahead of the ankles.
    torso = data.site("torso")
    assert torso.xpos[2] == pytest.approx(0.3204, abs=5e-5)
    assert math.degrees(math.acos(torso.xmat[8])) == pytest.approx(5.73, abs=0.01)
    com = data.subtree_com[mujoco_model.body("torso").id]
    np.testing.assert_allclose(com[[0, 2]] * 1000.0, [23.4, 274.3], atol=0.06)
    for i in range(mujoco_model.nu):
        assert data.ctrl[i] == STAND_INIT[mujoco_model.actuator(i).name]
    ball = mujoco_model.joint(BALL_JOINT).qposadr[0]
    assert np.linalg.norm(data.qpos[ball : ball + 2]) >= 1.0  # parked out of the way


def test_sole_geometry_sits_on_the_sole_plane(mujoco_model: mujoco.MjModel) -> None:
    data = mujoco_at(mujoco_model, STAND_INIT)
    for side, prefix in (("left", "l"), ("right", "r")):
        sole = data.site(f"{prefix}_sole")
        rotation = sole.xmat.reshape(3, 3)
        shell = mujoco_model.geom(f"{prefix}_foot")
        mesh = mujoco_model.mesh(shell.dataid[0])
        vertices = mujoco_model.mesh_vert[mesh.vertadr[0] : mesh.vertadr[0] + mesh.vertnum[0]]
        geom = data.geom(f"{prefix}_foot")
        world = geom.xpos + vertices @ geom.xmat.reshape(3, 3).T
        local = (world - sole.xpos) @ rotation
        # MuJoCo stores mesh vertices in single precision: 0.1 um is its resolution here.
        assert local[:, 2].min() == pytest.approx(0.0, abs=1e-7)
        assert local[:, 2].max() == pytest.approx(FOOT_SHELL_HEIGHT, abs=1e-7)
        assert local[:, 0].max() == pytest.approx(0.09942, abs=1e-7)
        for index, vertex in enumerate(sole_contact_points(side)):
            sphere = data.geom(f"{prefix}_sole_{index}")
            lowest = (sphere.xpos - sole.xpos) @ rotation - [0.0, 0.0, SOLE_CONTACT_RADIUS]
            np.testing.assert_allclose(lowest, [*vertex, 0.0], atol=1e-12)
    assert FOOT_HEIGHT == 0.04519


def _largest_inset(points: np.ndarray, outline: np.ndarray) -> float:
    """How far the outline's vertices lie outside the convex polygon ``points``, at most."""
    edges = np.roll(points, -1, axis=0) - points
    insets = []
    for vertex in outline:
        along = np.clip(np.sum((vertex - points) * edges, axis=1) / np.sum(edges**2, axis=1), 0, 1)
        insets.append(np.min(np.linalg.norm(points + along[:, None] * edges - vertex, axis=1)))
    return float(max(insets))


def test_sole_contact_points_are_hull_vertices_within_the_inset_none_spare() -> None:
    for side in ("left", "right"):
        hull = np.array(sole_hull(side))
        points = np.array(sole_contact_points(side))
        assert len(points) == 10
        # A subset of the hull's vertices, in the hull's (counter-clockwise) order.
        indices = [sole_hull(side).index(tuple(p)) for p in points]
        assert indices == sorted(indices)
        assert _largest_inset(points, hull) == pytest.approx(0.00281, abs=1e-5)
        # Not one of them can go without leaving a vertex of the outline beyond the inset.
        for drop in range(len(points)):
            assert _largest_inset(np.delete(points, drop, axis=0), hull) > SOLE_CONTACT_INSET
    mirrored = [(x, -y) for x, y in sole_contact_points("left")]
    assert sorted(mirrored) == sorted(sole_contact_points("right"))


def test_ball_and_scene_options(mujoco_model: mujoco.MjModel) -> None:
    ball = mujoco_model.geom("ball")
    assert ball.size[0] == BALL_RADIUS
    assert ball.condim[0] == 6
    # 0.3 m/s^2 rolling deceleration: mu = a r (1 + 2/5) / g.
    assert ball.friction[2] == pytest.approx(0.3 * 0.05 * 1.4 / 9.81)
    assert mujoco_model.opt.timestep == 0.002
    assert mujoco_model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert mujoco_model.vis.global_.offwidth == 1280
    assert mujoco_model.vis.global_.offheight == 960
    assert mujoco_model.camera("kick_cam").id >= 0
    for site in ("torso", *EFFECTOR_FRAMES):
        assert mujoco_model.site(site).id >= 0


def test_parameters_reach_the_mjcf() -> None:
    slow = load_mujoco_model(SimParameters(timestep=0.001, actuator_delay=0.02))
    assert slow.opt.timestep == 0.001
    knee = slow.actuator("LKneePitch").id
    assert slow.actuator_delay[knee] == pytest.approx(0.02)
    assert slow.actuator_history[knee][0] * slow.opt.timestep >= 0.02


def test_committed_models_equal_the_generator_output(tmp_path: Path) -> None:
    assert (REPO / "models" / "nao.urdf").read_text(encoding="utf-8") == build_urdf()
    assert (REPO / "models" / "nao.xml").read_text(encoding="utf-8") == build_mjcf()
    written = export_models(tmp_path / "out")
    assert [p.name for p in written] == ["nao.urdf", "nao.xml"]
    assert written[1].read_text(encoding="utf-8") == build_mjcf()


def _urdf_visuals() -> dict[str, list[tuple[str, np.ndarray, np.ndarray, dict[str, str]]]]:
    """link -> [(geometry, xyz, z axis of the origin, geometry attributes)]."""
    import xml.etree.ElementTree as ET

    visuals: dict[str, list] = {}
    for link in ET.fromstring(build_urdf()).iter("link"):
        for visual in link.iter("visual"):
            origin = visual.find("origin")
            roll, pitch, yaw = (float(v) for v in origin.get("rpy").split())
            rotation = pin.rpy.rpyToMatrix(roll, pitch, yaw)
            geometry = next(iter(visual.find("geometry")))
            xyz = np.array([float(v) for v in origin.get("xyz").split()])
            visuals.setdefault(link.get("name"), []).append(
                (geometry.tag, xyz, rotation[:, 2], dict(geometry.attrib))
            )
    return visuals


def test_urdf_draws_the_shapes_mujoco_draws(mujoco_model: mujoco.MjModel) -> None:
    visuals = _urdf_visuals()
    checked = 0
    for geom in range(mujoco_model.ngeom):
        body = mujoco_model.body(mujoco_model.geom_bodyid[geom]).name
        kind = mujoco_model.geom_type[geom]
        if mujoco_model.geom_group[geom] == 3 or body in ("world", "ball"):
            continue  # sole contact points, the floor, the ball: not the robot's drawn shell
        position, size = mujoco_model.geom_pos[geom], mujoco_model.geom_size[geom]
        shapes = visuals[body]
        if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
            assert any(
                tag == "sphere"
                and np.allclose(xyz, position, atol=1e-12)
                and float(attr["radius"]) == pytest.approx(size[0])
                for tag, xyz, _, attr in shapes
            ), body
        elif kind == mujoco.mjtGeom.mjGEOM_BOX:
            assert any(
                tag == "box"
                and np.allclose(xyz, position, atol=1e-12)
                and np.allclose([float(v) for v in attr["size"].split()], 2 * size)
                for tag, xyz, _, attr in shapes
            ), body
        elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
            axis = np.zeros(9)
            mujoco.mju_quat2Mat(axis, mujoco_model.geom_quat[geom])
            along = axis.reshape(3, 3)[:, 2]
            cylinders = [
                (xyz, z, attr)
                for tag, xyz, z, attr in shapes
                if tag == "cylinder" and np.allclose(xyz, position, atol=1e-12)
            ]
            assert len(cylinders) == 1, body
            xyz, z, attr = cylinders[0]
            assert abs(float(z @ along)) == pytest.approx(1.0, abs=1e-12)
            assert float(attr["radius"]) == pytest.approx(size[0])
            assert float(attr["length"]) == pytest.approx(2 * size[1])
            ends = [xyz for tag, xyz, _, _ in shapes if tag == "sphere"]
            for end in (position + size[1] * along, position - size[1] * along):
                assert any(np.allclose(e, end, atol=1e-12) for e in ends), body
        else:
            # The foot shell (a mesh): the URDF box spans the sole outline's bounding box.
            assert kind == mujoco.mjtGeom.mjGEOM_MESH
            side = "left" if body == "LFoot" else "right"
            hull = np.array(sole_hull(side))
            (_, xyz, _, attr), *_ = shapes
            extent = [float(v) for v in attr["size"].split()]
            np.testing.assert_allclose(extent[:2], np.ptp(hull, axis=0), atol=1e-12)
            assert xyz[2] - extent[2] / 2 == pytest.approx(-FOOT_HEIGHT, abs=1e-12)
            assert extent[2] == pytest.approx(FOOT_SHELL_HEIGHT)
        checked += 1
    assert checked == 14  # torso, head, 2 x (biceps, forearm, wrist, thigh, shin, foot)
