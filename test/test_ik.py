"""Leg IK: targets reached as an independent pinocchio FK measures them, limits reported."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.ik import KickIK, hip_yaw_pitch_phasor, solve_leg_pose
from dmp_kick.core.plan import mirror_joints
from dmp_kick.model import center_of_mass, load_pinocchio_model
from dmp_kick.model.nao_table import (
    FOOT_HEIGHT,
    HIP_OFFSET_Y,
    HIP_OFFSET_Z,
    THIGH_LENGTH,
    TIBIA_LENGTH,
    joint_limits,
)


def measured(ik: KickIK, joints: np.ndarray, support: str, kick: str):
    """Pelvis, kicking sole and the torso and kicking-sole rotations in S, by pinocchio FK."""
    model = load_pinocchio_model()
    data = model.createData()
    q = pin.neutral(model)
    for name, value in zip(ik.joint_names, joints, strict=True):
        q[model.joints[model.getJointId(name)].idx_q] = value
    pin.framesForwardKinematics(model, data, q)
    torso_in_s = data.oMf[model.getFrameId(support)].inverse()
    kick_in_s = torso_in_s * data.oMf[model.getFrameId(kick)]
    pelvis = torso_in_s.translation - torso_in_s.rotation @ np.array([0.0, 0.0, HIP_OFFSET_Z])
    return pelvis, kick_in_s.translation, torso_in_s.rotation, kick_in_s.rotation


@pytest.mark.parametrize(("kick_side", "mirror"), [("right", 1.0), ("left", -1.0)])
def test_random_reachable_targets_are_reached_with_the_torso_upright(kick_side, mirror) -> None:
    rng = np.random.default_rng(3)
    count = 200
    pelvis = np.array(PELVIS_REST) + rng.uniform(
        [-0.02, -0.02, -0.015], [0.02, 0.04, 0.0], (count, 3)
    )
    foot = np.array(FOOT_REST) + rng.uniform([-0.04, -0.02, 0.0], [0.08, 0.02, 0.04], (count, 3))
    pelvis[:, 1] *= mirror
    foot[:, 1] *= mirror
    ik = KickIK(kick_side)
    solution = ik.solve(pelvis, foot)
    assert solution.report.reachable, solution.report.describe()
    support, kick = ("l_sole", "r_sole") if kick_side == "right" else ("r_sole", "l_sole")
    limits = joint_limits()
    names = list(solution.joint_names)
    for row, p, e in zip(solution.positions, pelvis, foot, strict=True):
        pelvis_fk, foot_fk, torso_rotation, foot_rotation = measured(ik, row, support, kick)
        assert np.linalg.norm(pelvis_fk - p) < 1e-4
        assert np.linalg.norm(foot_fk - e) < 1e-4
        assert np.linalg.norm(pin.log3(torso_rotation)) < 1e-3  # erect upper body
        assert np.linalg.norm(pin.log3(foot_rotation)) < 1e-3  # kicking foot flat
        assert row[names.index("LHipYawPitch")] == row[names.index("RHipYawPitch")]
        for name, value in zip(names, row, strict=True):
            assert limits[name][0] <= value <= limits[name][1]
    assert solution.report.fk_position_error < 1e-9


def test_a_target_beyond_reach_is_reported_with_the_distance() -> None:
    ik = KickIK("right")
    foot = np.array([[0.0, -0.1, 0.0], [0.35, -0.1, 0.0]])
    pelvis = np.tile(PELVIS_REST, (2, 1))
    report = ik.solve(pelvis, foot).report
    assert not report.reachable
    # Hip (0, -0.1, 0.225) to ankle (0.35, -0.1, 0.04519): 0.3935 m for a 0.2029 m leg.
    assert report.out_of_reach[0] == 0.0
    assert report.out_of_reach[1] == pytest.approx(np.hypot(0.35, 0.17981) - 0.2029, abs=1e-9)
    assert "190.6 mm beyond the leg's reach at sample 1" in report.describe()


def test_a_joint_beyond_its_limit_is_reported_not_clipped() -> None:
    ik = KickIK("right")
    # Far out to the side: the kicking leg's ankle roll must exceed its 0.398 rad limit.
    pelvis = np.array([[0.0, 0.0, 0.215]])
    foot = np.array([[0.0, -0.16, 0.02]])
    solution = ik.solve(pelvis, foot)
    report = solution.report
    assert not report.reachable
    worst = max(report.limit_violations, key=lambda v: v.excess)
    column = list(solution.joint_names).index(worst.joint)
    assert solution.positions[0, column] == worst.value  # the unclipped angle
    assert worst.value > worst.upper or worst.value < worst.lower
    assert worst.joint in report.describe()


def test_non_finite_targets_are_refused() -> None:
    with pytest.raises(ValueError, match="finite"):
        KickIK("right").solve(np.array([[0.0, np.nan, 0.2]]), np.array([FOOT_REST]))


@pytest.mark.parametrize("kick_side", ["right", "left"])
@pytest.mark.parametrize("foot_yaw", [0.0, 0.5])
def test_leg_model_com_is_the_26_joint_model_com(kick_side, foot_yaw) -> None:
    # KickIK computes COMs and FK on a model with only the legs free (arms and head fused into
    # the torso at StandInit); the whole-body COM must be the full model's, also with the
    # kicking sole turned and pitched (the torso then turns about the vertical).
    ik = KickIK(kick_side)
    sign = 1.0 if kick_side == "right" else -1.0
    rng = np.random.default_rng(7)
    pelvis = np.array(PELVIS_REST) * [1, sign, 1] + rng.uniform(-0.01, 0.01, (20, 3))
    foot = np.array(FOOT_REST) * [1, sign, 1] + rng.uniform(-0.02, 0.02, (20, 3))
    rotation = rotation_z(sign * rng.uniform(0.0, foot_yaw, 20)) @ rotation_y(
        rng.uniform(-foot_yaw, foot_yaw, 20) / 2
    )
    solution = ik.solve(pelvis, foot, rotation)
    assert (np.max(np.abs(solution.report.torso_yaw)) > 0.1) == (foot_yaw > 0.0)
    positions = solution.positions
    model = load_pinocchio_model()
    data = model.createData()
    support = "l_sole" if kick_side == "right" else "r_sole"
    expected = []
    for row in positions:
        q = ik.to_configuration(row)
        pin.framesForwardKinematics(model, data, q)
        # The full model's COM, by its own FK, from the torso frame into S.
        com = center_of_mass(model, data, q)
        sole = data.oMf[model.getFrameId(support)]
        expected.append(sole.rotation.T @ (com - sole.translation))
    np.testing.assert_allclose(ik.com_in_support_frame(positions, pelvis), expected, atol=1e-12)
    bent = positions.copy()
    bent[:, ik.joint_names.index("LShoulderPitch")] += 0.1
    with pytest.raises(ValueError, match="arms and head in StandInit"):
        ik.com_in_support_frame(bent, pelvis)


# --- The kicking sole's full pose: position, yaw and pitch (and roll within the limits). ---


def rotation_z(angle: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    return np.stack([c, -s, zero, s, c, zero, zero, zero, one], axis=-1).reshape(-1, 3, 3)


def rotation_y(angle: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    return np.stack([c, zero, s, zero, one, zero, -s, zero, c], axis=-1).reshape(-1, 3, 3)


def rotation_x(angle: np.ndarray) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    return np.stack([one, zero, zero, zero, c, -s, zero, s, c], axis=-1).reshape(-1, 3, 3)


MIRROR = np.diag([1.0, -1.0, 1.0])


def box_poses(count: int, seed: int, roll: float = 0.0):
    """Right-kick targets over the kick workspace box: pelvis (heights 0.20-0.235 m), kicking
    sole E (x -0.08..0.2, y -0.16..-0.04, z 0..0.06 m) and its rotation (yaw ±45°, pitch ±30°,
    roll ±``roll``), all in S."""
    rng = np.random.default_rng(seed)
    pelvis = rng.uniform([-0.02, -0.05, 0.20], [0.03, 0.0, 0.235], (count, 3))
    foot = rng.uniform([-0.08, -0.16, 0.0], [0.2, -0.04, 0.06], (count, 3))
    yaw = rng.uniform(-np.pi / 4, np.pi / 4, count)
    pitch = rng.uniform(-np.pi / 6, np.pi / 6, count)
    tilt = rng.uniform(-roll, roll, count)
    return pelvis, foot, rotation_z(yaw) @ rotation_y(pitch) @ rotation_x(tilt)


def reachable_samples(ik: KickIK, pelvis, foot, rotation) -> np.ndarray:
    """Indices of the samples within reach and within every joint limit as solved (not set
    onto a limit from within LIMIT_TOLERANCE: those are exact only to that)."""
    report = ik.solve(pelvis, foot, rotation, verify=False).report
    limits = joint_limits()
    lower = np.array([limits[name][0] for name in ik.joint_names])
    upper = np.array([limits[name][1] for name in ik.joint_names])
    angles = ik.joint_angles(pelvis, foot, rotation)
    inside = np.all((angles >= lower) & (angles <= upper), axis=1)
    return np.array([i for i in range(len(pelvis)) if report.out_of_reach[i] == 0.0 and inside[i]])


def rotation_error(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.linalg.norm(pin.log3(a.T @ b)))


@pytest.mark.parametrize("roll", [0.0, 0.15])
def test_random_foot_poses_are_reached_with_the_support_sole_flat_and_the_torso_erect(roll):
    ik = KickIK("right")
    pelvis, foot, rotation = box_poses(600, seed=21, roll=roll)
    keep = reachable_samples(ik, pelvis, foot, rotation)
    # About half of the box is within reach and joint limits (the rest is reported, below).
    assert len(keep) > 200
    pelvis, foot, rotation = pelvis[keep], foot[keep], rotation[keep]
    solution = ik.solve(pelvis, foot, rotation)
    report = solution.report
    assert report.reachable, report.describe()
    # The solver's own pinocchio check, over every sample.
    assert report.fk_position_error <= 1e-9
    assert report.fk_orientation_error <= 1e-9
    assert report.fk_torso_tilt <= 1e-9
    assert report.fk_torso_yaw_error <= 1e-9
    names = list(solution.joint_names)
    left, right = names.index("LHipYawPitch"), names.index("RHipYawPitch")
    np.testing.assert_array_equal(solution.positions[:, left], solution.positions[:, right])
    np.testing.assert_array_equal(solution.positions[:, right], report.hip_yaw_pitch)
    # A yawed sole needs HipYawPitch and a turned torso: they are not trivially zero.
    assert np.max(np.abs(report.torso_yaw)) > 0.3
    # An independent check on the 26-joint model: poses in the support sole's own frame.
    for i in range(0, len(keep), 10):
        pelvis_fk, foot_fk, torso_rotation, foot_rotation = measured(
            ik, solution.positions[i], "l_sole", "r_sole"
        )
        assert np.linalg.norm(pelvis_fk - pelvis[i]) <= 1e-9
        assert np.linalg.norm(foot_fk - foot[i]) <= 1e-9
        assert rotation_error(foot_rotation, rotation[i]) <= 1e-9
        # The erect torso turned by the reported yaw about S's vertical, nothing else: the
        # support sole is flat on the floor and unturned.
        expected_torso = rotation_z(np.array([report.torso_yaw[i]]))[0]
        assert rotation_error(torso_rotation, expected_torso) <= 1e-9


def test_the_turn_is_shared_by_the_hips_and_the_torso_takes_half() -> None:
    # To first order HipYawPitch θ turns each sole by θ/√2 against the torso, in mirror
    # directions, so a kicking sole yawed by φ at rest needs θ ≈ φ/√2 and a torso turned by
    # ≈ φ/2 (the module docstring's analysis).
    yaw = np.radians(np.array([-45.0, -30.0, -10.0, 10.0, 30.0, 45.0]))
    count = len(yaw)
    report = (
        KickIK("right")
        .solve(np.tile(PELVIS_REST, (count, 1)), np.tile(FOOT_REST, (count, 1)), rotation_z(yaw))
        .report
    )
    assert report.reachable
    np.testing.assert_allclose(report.torso_yaw / yaw, 0.5, atol=0.025)
    np.testing.assert_allclose(report.hip_yaw_pitch / yaw, 1 / np.sqrt(2), atol=0.025)
    # Toe out (yaw < 0 for the right foot) opens the hips (HipYawPitch < 0, as in NAO's Stand).
    assert np.all(np.sign(report.hip_yaw_pitch) == np.sign(yaw))


def test_hip_yaw_pitch_phasor_is_the_closed_form_angle_under_any_torso_yaw() -> None:
    rng = np.random.default_rng(4)
    count = 50
    for side, sign in (("left", 1.0), ("right", -1.0)):
        ankle = rng.uniform([-0.05, -0.03, -0.19], [0.08, 0.03, -0.13], (count, 3))
        ankle[:, 1] += sign * HIP_OFFSET_Y
        rotation = rotation_z(rng.uniform(-0.6, 0.6, count)) @ rotation_y(
            rng.uniform(-0.5, 0.5, count)
        )
        torso_yaw = rng.uniform(-0.4, 0.4, count)
        a = hip_yaw_pitch_phasor(ankle, rotation, side)
        phasor = a[0] + a[1] * np.cos(torso_yaw) + a[2] * np.sin(torso_yaw)
        back = rotation_z(-torso_yaw)
        hip_to_ankle = np.einsum("nij,nj->ni", back, ankle) - [0.0, sign * HIP_OFFSET_Y, 0.0]
        angles, _ = solve_leg_pose(hip_to_ankle, back @ rotation, side)
        np.testing.assert_allclose(-sign * np.angle(phasor), angles[:, 0], atol=1e-12)


def test_a_flat_unturned_sole_is_todays_feet_flat_solution_bit_for_bit() -> None:
    # Joint angles of the feet-flat solver before the pose IK (main at 92a42f9), as repr
    # round-trips them: the rest stance and a lifted, stretched kicking foot.
    today = {
        "LHipRoll": [0.0, -0.23809987453687653],
        "LHipPitch": [-0.4892448358605698, -0.5160305116979579],
        "LKneePitch": [0.9635435889388551, 1.1547193848680728],
        "LAnklePitch": [-0.47429875307828523, -0.6386888731701149],
        "LAnkleRoll": [-0.0, 0.23809987453687653],
        "RHipRoll": [0.0, -0.3810312026977674],
        "RHipPitch": [-0.4892448358605698, -1.2474014021384527],
        "RKneePitch": [0.9635435889388551, 1.3136909712006337],
        "RAnklePitch": [-0.47429875307828523, -0.06628956906218098],
        "RAnkleRoll": [-0.0, 0.3810312026977674],
    }
    pelvis = np.array([[0.0, -0.05, 0.225], [0.012, -0.01, 0.21]])
    foot = np.array([[0.0, -0.1, 0.0], [0.1, -0.11, 0.04]])
    ik = KickIK("right")
    names = list(ik.joint_names)
    flat = ik.solve(pelvis, foot)
    for name, values in today.items():
        assert flat.positions[:, names.index(name)].tolist() == values, name
    identity = ik.solve(pelvis, foot, np.tile(np.eye(3), (2, 1, 1)))
    np.testing.assert_array_equal(identity.positions, flat.positions)
    np.testing.assert_array_equal(
        ik.joint_angles(pelvis, foot, np.eye(3)[None].repeat(2, 0)), flat.positions
    )
    assert flat.report.hip_yaw_pitch.tolist() == [0.0, 0.0]
    assert flat.report.torso_yaw.tolist() == [0.0, 0.0]
    # The pose solver meets the flat one continuously: a sole turned by 1e-9 rad.
    nearly = ik.solve(pelvis, foot, rotation_z(np.full(2, 1e-9)))
    np.testing.assert_allclose(nearly.positions, flat.positions, atol=2e-9)
    assert 0.0 < np.max(np.abs(nearly.report.torso_yaw)) < 1e-9


def test_a_mirrored_turned_pose_gives_the_mirrored_joints() -> None:
    # The planner plans right kicks and mirrors the joints (plan.mirror_joints): the left
    # kick's own solution of the mirrored targets must be exactly that.
    right = KickIK("right")
    pelvis, foot, rotation = box_poses(300, seed=8)
    keep = reachable_samples(right, pelvis, foot, rotation)
    pelvis, foot, rotation = pelvis[keep], foot[keep], rotation[keep]
    solution = right.solve(pelvis, foot, rotation)
    left = KickIK("left").solve(pelvis * [1, -1, 1], foot * [1, -1, 1], MIRROR @ rotation @ MIRROR)
    names, mirrored = mirror_joints(solution.joint_names, solution.positions)
    assert names == left.joint_names
    np.testing.assert_allclose(left.positions, mirrored, atol=1e-12)
    np.testing.assert_allclose(left.report.torso_yaw, -solution.report.torso_yaw, atol=1e-12)
    assert left.report.reachable
    assert left.report.fk_position_error <= 1e-9 and left.report.fk_orientation_error <= 1e-9


def test_a_turned_pose_beyond_reach_is_reported_with_the_distance() -> None:
    ik = KickIK("right")
    pelvis = np.tile(PELVIS_REST, (2, 1))
    foot = np.array([[0.05, -0.1, 0.02], [0.35, -0.1, 0.0]])
    rotation = rotation_z(np.radians([20.0, 20.0])) @ rotation_y(np.radians([10.0, 10.0]))
    report = ik.solve(pelvis, foot, rotation).report
    assert not report.reachable
    assert report.out_of_reach[0] == 0.0
    # The kicking hip under the torso turned by the reported yaw, to the ankle above the sole.
    yaw = report.torso_yaw[1]
    hip = pelvis[1] + 0.05 * np.array([np.sin(yaw), -np.cos(yaw), 0.0])
    ankle = foot[1] + FOOT_HEIGHT * rotation[1][:, 2]
    expected = np.linalg.norm(ankle - hip) - (THIGH_LENGTH + TIBIA_LENGTH)
    assert report.out_of_reach[1] == pytest.approx(expected, abs=1e-12)
    assert f"{1000 * expected:.1f} mm beyond the leg's reach at sample 1" in report.describe()


def test_a_yaw_beyond_the_hip_yaw_pitch_range_is_reported_not_clipped() -> None:
    # Toe in by 80°: HipYawPitch 0.90 rad, beyond its 0.741 rad limit, on both legs.
    ik = KickIK("right")
    solution = ik.solve(np.array(PELVIS_REST), np.array(FOOT_REST), rotation_z(np.radians([80.0])))
    report = solution.report
    assert not report.reachable
    hips = [v for v in report.limit_violations if v.joint.endswith("HipYawPitch")]
    assert {v.joint for v in hips} == {"LHipYawPitch", "RHipYawPitch"}
    assert hips[0].value > hips[0].upper
    assert hips[0].value == report.hip_yaw_pitch[0]  # the unclipped angle
    assert "HipYawPitch = 0.903 rad" in report.describe()
    # Still exact where the joints went: FK meets the pose.
    assert report.fk_position_error <= 1e-9 and report.fk_orientation_error <= 1e-9


@pytest.mark.parametrize(
    ("rotation", "message"),
    [
        (np.diag([1.0, 1.0, 1.001]), "not a rotation at sample 0"),
        (MIRROR, "not a rotation at sample 0"),
        (np.full((3, 3), np.nan), "finite"),
        (np.eye(3)[None].repeat(2, 0), r"must be \(T, 3, 3\)"),
    ],
)
def test_a_foot_rotation_that_is_not_one_is_refused(rotation, message) -> None:
    with pytest.raises(ValueError, match=message):
        KickIK("right").solve(np.array(PELVIS_REST), np.array(FOOT_REST), rotation)


def test_com_of_targets_is_the_com_of_the_solved_posture_and_a_subclass_keeps_its_own() -> None:
    # KickIK.com (the COM correction's call) is com_in_support_frame of the solution, also
    # compiled for a posed sole, and a subclass's com_in_support_frame (the evaluation's
    # believed leg masses) is what it returns.
    ik = KickIK("right")
    rng = np.random.default_rng(3)
    pelvis = np.array(PELVIS_REST) + rng.uniform(-0.01, 0.01, (30, 3))
    foot = np.array(FOOT_REST) + rng.uniform(-0.02, 0.02, (30, 3))
    rotation = rotation_z(rng.uniform(-0.4, 0.4, 30)) @ rotation_y(rng.uniform(-0.2, 0.2, 30))
    for turned in (rotation, None):
        expected = ik.com_in_support_frame(ik.joint_angles(pelvis, foot, turned), pelvis)
        np.testing.assert_allclose(ik.com(pelvis, foot, turned), expected, rtol=0.0, atol=1e-15)

    class Heavier(KickIK):
        def com_in_support_frame(self, joint_positions: np.ndarray, pelvis: np.ndarray):
            return super().com_in_support_frame(joint_positions, pelvis) + 1.0

    heavier = Heavier("right")
    np.testing.assert_allclose(
        heavier.com(pelvis, foot, rotation), ik.com(pelvis, foot, rotation) + 1.0, atol=1e-15
    )


def test_an_angle_a_hair_beyond_its_limit_is_set_onto_it_and_one_further_refused() -> None:
    """The kicking foot moved outward until RAnkleRoll passes its upper limit by 1 mrad: the
    solve sets it onto the limit (LIMIT_TOLERANCE, 2 mrad) with no violation, the sole within
    0.1 mm of its target; 10 mrad beyond is a violation naming the joint."""
    ik = KickIK("right")
    column = list(ik.joint_names).index("RAnkleRoll")
    upper = joint_limits()["RAnkleRoll"][1]
    pelvis = np.array([PELVIS_REST])

    def foot_at(excess: float) -> np.ndarray:
        low, high = 0.0, 0.12  # outward shift of the resting sole, m
        for _ in range(60):
            middle = 0.5 * (low + high)
            foot = np.add(FOOT_REST, [0.0, -middle, 0.02])
            roll = ik.joint_angles(pelvis, foot[None])[0, column]
            low, high = (low, middle) if roll > upper + excess else (middle, high)
        return np.add(FOOT_REST, [0.0, -high, 0.02])[None]

    near = foot_at(0.001)
    assert ik.joint_angles(pelvis, near)[0, column] == pytest.approx(upper + 0.001, abs=1e-6)
    solution = ik.solve(pelvis, near)
    assert solution.report.reachable, solution.report.describe()
    assert solution.positions[0, column] == upper
    assert solution.report.fk_position_error < 1e-4
    beyond = ik.solve(pelvis, foot_at(0.01)).report
    assert not beyond.reachable
    assert "RAnkleRoll" in beyond.describe() and "0.010 rad beyond" in beyond.describe()
