"""The one parameter table of the NAO H25 V6 model; the URDF and the MJCF are generated from it.

All numbers come from ``shared/nao/nao_parameters.md``, which cites these sources (S-numbers as
there):

* S1  ros-naoqi/nao_robot, V5 URDF (offsets, axes, limits, effort, masses, CoMs, inertias).
* S2  HULKs/hulk ``webots/protos/NAO.urdf``, the official V6 URDF (the V6 head row; identical to
  S1 otherwise once its rotated frames are mapped back to torso-aligned axes).
* S3  Aldebaran "H25 - Links" (named link lengths, FootHeight 45.19 mm).
* S4  Aldebaran "H25 - Joints" (sign convention, per-side joint ranges, right knee range).
* S6  B-Human CodeRelease 2025 (sole outline, V6 masses cross-check).
* S8  qiBullet ``robot_posture.py`` (StandInit joint values).
* S9  NAO6 datasheet (motor type and gear ratio per joint, no-load speeds).
* S10 HULKs (ball radius 0.05 m, SPL ball mass 0.044 kg).

Frames: every link frame sits on the joint that moves the link and, at the zero pose, has the
torso's orientation (x forward, y left, z up), so a joint is a pure translation from its parent
joint plus an axis. CoMs are in the link frame; inertias are about the CoM (URDF convention).

Choices where the sources disagree (nao_parameters.md section 7): V6 head (0.65973 kg, S2);
FootHeight 45.19 mm; right knee with the docs' own range (-5.90 .. 121.47 deg), not the URDF copy
of the left knee; HipPitch lower limit -88 deg; hand offset z 12.31 mm on both sides; published
left/right inertia asymmetries kept. Velocity limits are the V6 datasheet no-load speeds (S9);
effort limits are the URDF efforts (S1/S2), used as the actuator force limits.

Two link names differ from the table's because the table reuses a joint name for a link, which
would make pinocchio frame look-ups ambiguous: the link moved by AnklePitch is ``LAnkle``/``RAnkle``
and the wrist-plus-hand link moved by WristYaw is ``LWrist``/``RWrist``. The LHand/RHand joints
(open ratio 0..1, not a real rotation) drive ``LFingers``/``RFingers``, a 2 mg dummy each (like
S1's 2 mg finger dummies), so that the joint exists in both simulators; the two dummies add 4 mg
to the 5.35975 kg of S2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Vector3 = tuple[float, float, float]
Inertia = tuple[float, float, float, float, float, float]
Point2 = tuple[float, float]

# Named link lengths (S3), m.
NECK_OFFSET_Z = 0.1265
SHOULDER_OFFSET_Y = 0.098
SHOULDER_OFFSET_Z = 0.100
UPPER_ARM_LENGTH = 0.105
ELBOW_OFFSET_Y = 0.015
LOWER_ARM_LENGTH = 0.05595
HAND_OFFSET_X = 0.05775
HAND_OFFSET_Z = 0.01231
HIP_OFFSET_Y = 0.050
HIP_OFFSET_Z = 0.085
THIGH_LENGTH = 0.100
TIBIA_LENGTH = 0.1029
FOOT_HEIGHT = 0.04519

# SPL ball (S10).
BALL_RADIUS = 0.05
BALL_MASS = 0.044

# Sole origin to torso origin at the zero pose, legs straight.
ZERO_POSE_SOLE_DEPTH = HIP_OFFSET_Z + THIGH_LENGTH + TIBIA_LENGTH + FOOT_HEIGHT

_INV_SQRT2 = math.sqrt(0.5)
AXIS_X: Vector3 = (1.0, 0.0, 0.0)
AXIS_Y: Vector3 = (0.0, 1.0, 0.0)
AXIS_Z: Vector3 = (0.0, 0.0, 1.0)
# The pelvis axis is inclined at 45 deg (S12 via nao_parameters.md); written exactly rather than
# as the rounded 0.707107 so that both simulators rotate about a unit vector.
AXIS_LEFT_HIP_YAW_PITCH: Vector3 = (0.0, _INV_SQRT2, -_INV_SQRT2)
AXIS_RIGHT_HIP_YAW_PITCH: Vector3 = (0.0, _INV_SQRT2, _INV_SQRT2)

# Motor types of the V6 datasheet (S9).
MOTOR_22NT82213P = "22NT82213P"
MOTOR_17N88208E = "17N88208E"
MOTOR_16GT83210E = "16GT83210E"
MOTOR_DCX16S = "DCX 16S"
MOTOR_22NT_Z20 = "22NT Z20"


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint. ``origin`` is relative to the parent joint at the zero pose (m)."""

    name: str
    parent: str
    child: str
    origin: Vector3
    axis: Vector3
    lower: float
    upper: float
    velocity: float
    effort: float
    motor: str
    gear_ratio: float


@dataclass(frozen=True)
class LinkSpec:
    """Mass (kg), CoM in the link frame (m), inertia about the CoM (kg m^2).

    ``inertia`` is (ixx, iyy, izz, ixy, ixz, iyz), the order of MuJoCo ``fullinertia``.
    """

    name: str
    mass: float
    com: Vector3
    inertia: Inertia


@dataclass(frozen=True)
class FrameSpec:
    """A fixed frame (no mass) rigidly attached to ``parent`` at ``origin`` with the link's axes."""

    name: str
    parent: str
    origin: Vector3


def _mm(x: float, y: float, z: float) -> Vector3:
    return (x / 1000.0, y / 1000.0, z / 1000.0)


# Columns: name, parent, child, origin, axis, lower, upper, velocity (S9 no-load), effort (URDF),
# motor (S9), gear ratio (S9). The tuple order is NAOqi's body joint order.
# fmt: off
JOINTS: tuple[JointSpec, ...] = (
    JointSpec("HeadYaw", "torso", "Neck", (0.0, 0.0, NECK_OFFSET_Z), AXIS_Z,
              -2.08567, 2.08567, 7.46, 1.547, MOTOR_16GT83210E, 150.27),
    JointSpec("HeadPitch", "Neck", "Head", (0.0, 0.0, 0.0), AXIS_Y,
              -0.671952, 0.514872, 6.47, 1.532, MOTOR_16GT83210E, 173.22),
    JointSpec("LShoulderPitch", "torso", "LShoulder",
              (0.0, SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z), AXIS_Y,
              -2.08567, 2.08567, 7.94, 1.329, MOTOR_DCX16S, 150.27),
    JointSpec("LShoulderRoll", "LShoulder", "LBiceps", (0.0, 0.0, 0.0), AXIS_Z,
              -0.314159, 1.32645, 6.47, 1.7835, MOTOR_16GT83210E, 173.22),
    JointSpec("LElbowYaw", "LBiceps", "LElbow", (UPPER_ARM_LENGTH, ELBOW_OFFSET_Y, 0.0), AXIS_X,
              -2.08567, 2.08567, 7.46, 1.547, MOTOR_16GT83210E, 150.27),
    JointSpec("LElbowRoll", "LElbow", "LForeArm", (0.0, 0.0, 0.0), AXIS_Z,
              -1.54462, -0.0349066, 6.47, 1.532, MOTOR_16GT83210E, 173.22),
    JointSpec("LWristYaw", "LForeArm", "LWrist", (LOWER_ARM_LENGTH, 0.0, 0.0), AXIS_X,
              -1.82387, 1.82387, 17.38, 0.4075, MOTOR_17N88208E, 50.61),
    JointSpec("LHand", "LWrist", "LFingers", (HAND_OFFSET_X, 0.0, -HAND_OFFSET_Z), AXIS_X,
              0.0, 1.0, 24.27, 0.292, MOTOR_17N88208E, 36.24),
    JointSpec("LHipYawPitch", "torso", "LPelvis", (0.0, HIP_OFFSET_Y, -HIP_OFFSET_Z),
              AXIS_LEFT_HIP_YAW_PITCH,
              -1.14529, 0.740718, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("LHipRoll", "LPelvis", "LHip", (0.0, 0.0, 0.0), AXIS_X,
              -0.379435, 0.79046, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("LHipPitch", "LHip", "LThigh", (0.0, 0.0, 0.0), AXIS_Y,
              -1.53589, 0.48398, 6.96, 3.023, MOTOR_22NT_Z20, 130.85),
    JointSpec("LKneePitch", "LThigh", "LTibia", (0.0, 0.0, -THIGH_LENGTH), AXIS_Y,
              -0.0923279, 2.11255, 6.96, 3.023, MOTOR_22NT_Z20, 130.85),
    JointSpec("LAnklePitch", "LTibia", "LAnkle", (0.0, 0.0, -TIBIA_LENGTH), AXIS_Y,
              -1.18944, 0.922581, 6.96, 3.023, MOTOR_22NT_Z20, 130.85),
    JointSpec("LAnkleRoll", "LAnkle", "LFoot", (0.0, 0.0, 0.0), AXIS_X,
              -0.397761, 0.768992, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("RHipYawPitch", "torso", "RPelvis", (0.0, -HIP_OFFSET_Y, -HIP_OFFSET_Z),
              AXIS_RIGHT_HIP_YAW_PITCH,
              -1.14529, 0.740718, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("RHipRoll", "RPelvis", "RHip", (0.0, 0.0, 0.0), AXIS_X,
              -0.79046, 0.379435, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("RHipPitch", "RHip", "RThigh", (0.0, 0.0, 0.0), AXIS_Y,
              -1.53589, 0.48398, 6.96, 3.0226, MOTOR_22NT_Z20, 130.85),
    JointSpec("RKneePitch", "RThigh", "RTibia", (0.0, 0.0, -THIGH_LENGTH), AXIS_Y,
              -0.10297, 2.12005, 6.96, 3.0226, MOTOR_22NT_Z20, 130.85),
    JointSpec("RAnklePitch", "RTibia", "RAnkle", (0.0, 0.0, -TIBIA_LENGTH), AXIS_Y,
              -1.1863, 0.932006, 6.96, 3.0226, MOTOR_22NT_Z20, 130.85),
    JointSpec("RAnkleRoll", "RAnkle", "RFoot", (0.0, 0.0, 0.0), AXIS_X,
              -0.768992, 0.397761, 4.53, 3.348, MOTOR_22NT82213P, 201.3),
    JointSpec("RShoulderPitch", "torso", "RShoulder",
              (0.0, -SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z), AXIS_Y,
              -2.08567, 2.08567, 7.94, 1.329, MOTOR_DCX16S, 150.27),
    JointSpec("RShoulderRoll", "RShoulder", "RBiceps", (0.0, 0.0, 0.0), AXIS_Z,
              -1.32645, 0.314159, 6.47, 1.783, MOTOR_16GT83210E, 173.22),
    JointSpec("RElbowYaw", "RBiceps", "RElbow", (UPPER_ARM_LENGTH, -ELBOW_OFFSET_Y, 0.0), AXIS_X,
              -2.08567, 2.08567, 7.46, 1.547, MOTOR_16GT83210E, 150.27),
    JointSpec("RElbowRoll", "RElbow", "RForeArm", (0.0, 0.0, 0.0), AXIS_Z,
              0.0349066, 1.54462, 6.47, 1.532, MOTOR_16GT83210E, 173.22),
    JointSpec("RWristYaw", "RForeArm", "RWrist", (LOWER_ARM_LENGTH, 0.0, 0.0), AXIS_X,
              -1.82387, 1.82387, 17.38, 0.4075, MOTOR_17N88208E, 50.61),
    JointSpec("RHand", "RWrist", "RFingers", (HAND_OFFSET_X, 0.0, -HAND_OFFSET_Z), AXIS_X,
              0.0, 1.0, 24.27, 0.292, MOTOR_17N88208E, 36.24),
)
# fmt: on

# One physical motor drives both pelvis joints (S9: "Pelvis: 1" DOF); the right one follows.
COUPLED_JOINTS: dict[str, str] = {"RHipYawPitch": "LHipYawPitch"}

_FINGER_MASS = 2e-6
# A 5 mm sphere of 2 mg: just enough inertia for MuJoCo to accept a moving body.
_FINGER_INERTIA = 0.4 * _FINGER_MASS * 0.005**2

# Masses, CoMs (mm in the source, converted here) and inertias about the CoM, S1 with the V6 head
# of S2, in the order the tree is listed above.
# fmt: off
LINKS: tuple[LinkSpec, ...] = (
    LinkSpec("torso", 1.04956, _mm(-4.13, 0.00, 43.42),
             (0.00308361, 0.0028835, 0.0015924, 1.43116e-05, -3.30211e-05, -2.70793e-05)),
    LinkSpec("Neck", 0.07842, _mm(-0.01, 0.00, -27.42),
             (1.60324e-05, 1.70394e-05, 5.53372e-06, 1.57e-09, 3.16276e-09, -5.295e-08)),
    LinkSpec("Head", 0.65973, _mm(1.09, 1.46, 57.19),
             (0.00077097, 0.000680374, 0.000714702, 4.76784e-06, 9.62477e-06, -1.85791e-05)),
    LinkSpec("LShoulder", 0.09304, _mm(-1.65, -26.63, 0.14),
             (1.83025e-05, 1.39005e-05, 2.01862e-05, 2.06011e-06, 1.88776e-09, -3.66592e-07)),
    LinkSpec("LBiceps", 0.15777, _mm(24.55, 5.63, 3.30),
             (8.7181e-05, 0.000274712, 0.000241812, -2.53381e-05, -1.4213e-05, 4.71439e-07)),
    LinkSpec("LElbow", 0.06483, _mm(-27.44, 0.00, -0.14),
             (5.59588e-06, 2.66179e-05, 2.76294e-05, 4.21e-09, 2.92241e-07, -1.84e-09)),
    LinkSpec("LForeArm", 0.07761, _mm(25.56, 2.81, 0.76),
             (2.46746e-05, 3.83837e-05, 3.59708e-05, 3.23152e-06, 1.58221e-06, 1.39194e-07)),
    LinkSpec("LWrist", 0.18533, _mm(34.34, -0.88, 3.08),
             (6.86477e-05, 0.000135756, 0.000133228, 1.15465e-07, -2.87254e-06, 2.67539e-06)),
    LinkSpec("LFingers", _FINGER_MASS, (0.0, 0.0, 0.0),
             (_FINGER_INERTIA, _FINGER_INERTIA, _FINGER_INERTIA, 0.0, 0.0, 0.0)),
    LinkSpec("LPelvis", 0.06981, _mm(-7.81, -11.14, 26.61),
             (2.3407e-05, 4.76355e-05, 4.97021e-05, 1.07922e-06, -1.76003e-06, 2.76058e-06)),
    LinkSpec("LHip", 0.14053, _mm(-15.49, 0.29, -5.15),
             (2.38445e-05, 6.08246e-05, 5.43691e-05, -6.53605e-07, 7.12893e-06, -2.14072e-07)),
    LinkSpec("LThigh", 0.38968, _mm(1.38, 2.21, -53.73),
             (0.000509844, 0.000465358, 0.000301098, 2.11296e-06, 5.64129e-05, -7.91029e-06)),
    LinkSpec("LTibia", 0.30142, _mm(4.53, 2.25, -49.36),
             (0.000446171, 0.000388084, 0.000185516, 3.70584e-06, -3.09008e-05, 6.01953e-06)),
    LinkSpec("LAnkle", 0.13416, _mm(0.45, 0.29, 6.85),
             (3.22034e-05, 6.7943e-05, 5.48269e-05, -8.83212e-09, 4.27549e-06, 2.84849e-07)),
    LinkSpec("LFoot", 0.17184, _mm(25.42, 3.30, -32.39),
             (8.72911e-05, 0.000353024, 0.000412846, 8.71925e-06, -2.10563e-06, 3.73459e-07)),
    LinkSpec("RPelvis", 0.06981, _mm(-7.81, 11.14, 26.61),
             (3.18766e-05, 5.18361e-05, 5.39657e-05, -1.07152e-06, -1.77295e-06, -7.00664e-06)),
    LinkSpec("RHip", 0.14053, _mm(-15.49, -0.29, -5.15),
             (2.38475e-05, 6.0824e-05, 5.43727e-05, 6.12085e-07, 7.10235e-06, 2.12392e-07)),
    LinkSpec("RThigh", 0.38968, _mm(1.38, -2.21, -53.73),
             (0.000510607, 0.0004665, 0.000301333, -2.02799e-06, 5.69893e-05, 7.09563e-06)),
    LinkSpec("RTibia", 0.30142, _mm(4.53, -2.25, -49.36),
             (0.000446921, 0.000387711, 0.000183741, -3.96872e-06, -3.94009e-05, -5.00034e-06)),
    LinkSpec("RAnkle", 0.13416, _mm(0.45, -0.29, 6.85),
             (3.22017e-05, 6.79885e-05, 5.48747e-05, 4.68321e-08, 4.28821e-06, -2.71089e-07)),
    LinkSpec("RFoot", 0.17184, _mm(25.42, -3.30, -32.39),
             (8.71513e-05, 0.000352156, 0.000412125, -8.53992e-06, -2.35184e-06, -4.81708e-07)),
    LinkSpec("RShoulder", 0.09304, _mm(-1.65, 26.63, 0.14),
             (1.83025e-05, 1.39005e-05, 2.01862e-05, -2.06011e-06, 1.88776e-09, 3.66592e-07)),
    LinkSpec("RBiceps", 0.15777, _mm(24.55, -5.63, 3.30),
             (0.000103401, 0.00027077, 0.000254529, 5.48849e-05, -1.32643e-05, 9.16707e-06)),
    LinkSpec("RElbow", 0.06483, _mm(-27.44, 0.00, -0.14),
             (5.59588e-06, 2.66179e-05, 2.76294e-05, 4.21e-09, 2.92241e-07, -1.84e-09)),
    LinkSpec("RForeArm", 0.07761, _mm(25.56, -2.81, 0.76),
             (2.47331e-05, 3.84719e-05, 3.59319e-05, -3.2418e-06, 9.06451e-07, -1.38804e-07)),
    LinkSpec("RWrist", 0.18533, _mm(34.34, 0.88, 3.08),
             (6.86477e-05, 0.000135756, 0.000133228, 1.13165e-05, -2.87254e-06, 3.68003e-06)),
    LinkSpec("RFingers", _FINGER_MASS, (0.0, 0.0, 0.0),
             (_FINGER_INERTIA, _FINGER_INERTIA, _FINGER_INERTIA, 0.0, 0.0, 0.0)),
)
# fmt: on

# Sole frames (S3 FootHeight) and hand effectors (S3 HandOffsetX/Z).
FRAMES: tuple[FrameSpec, ...] = (
    FrameSpec("l_sole", "LFoot", (0.0, 0.0, -FOOT_HEIGHT)),
    FrameSpec("r_sole", "RFoot", (0.0, 0.0, -FOOT_HEIGHT)),
    FrameSpec("l_gripper", "LWrist", (HAND_OFFSET_X, 0.0, -HAND_OFFSET_Z)),
    FrameSpec("r_gripper", "RWrist", (HAND_OFFSET_X, 0.0, -HAND_OFFSET_Z)),
)

ROOT_LINK = "torso"

# Convex hull of the B-Human 2025 left sole outline (S6), m, sole frame, counter-clockwise.
# fmt: off
LEFT_SOLE_HULL: tuple[Point2, ...] = tuple(
    (x / 1000.0, y / 1000.0)
    for x, y in (
        (-50.72, -21.38), (-42.62, -30.60), (-32.97, -34.35), (57.70, -38.77), (73.95, -37.29),
        (87.65, -31.48), (96.87, -18.80), (99.42, -10.15), (98.99, 8.69), (94.00, 24.18),
        (84.54, 36.10), (65.68, 46.15), (49.91, 48.18), (-31.25, 50.02), (-49.05, 37.60),
    )
)
# fmt: on

# qiBullet StandInit (S8); right side mirrored (roll and yaw negate, pitch does not).
STAND_INIT: dict[str, float] = {
    "HeadYaw": 0.0,
    "HeadPitch": 0.0,
    "LShoulderPitch": 1.40,
    "LShoulderRoll": 0.30,
    "LElbowYaw": -1.39,
    "LElbowRoll": -1.01,
    "LWristYaw": 0.0,
    "LHand": 0.25,
    "LHipYawPitch": 0.0,
    "LHipRoll": 0.0,
    "LHipPitch": -0.45,
    "LKneePitch": 0.70,
    "LAnklePitch": -0.35,
    "LAnkleRoll": 0.0,
    "RHipYawPitch": 0.0,
    "RHipRoll": 0.0,
    "RHipPitch": -0.45,
    "RKneePitch": 0.70,
    "RAnklePitch": -0.35,
    "RAnkleRoll": 0.0,
    "RShoulderPitch": 1.40,
    "RShoulderRoll": -0.30,
    "RElbowYaw": 1.39,
    "RElbowRoll": 1.01,
    "RWristYaw": 0.0,
    "RHand": 0.25,
}

_SIDE_PREFIX = {"left": "L", "right": "R"}
_LEG_JOINT_SUFFIXES = ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")
_JOINTS_BY_NAME = {j.name: j for j in JOINTS}
_LINKS_BY_NAME = {link.name: link for link in LINKS}


def _prefix(side: str) -> str:
    try:
        return _SIDE_PREFIX[side]
    except KeyError:
        raise ValueError(f"side must be 'left' or 'right', got {side!r}") from None


def joint_names() -> tuple[str, ...]:
    """All 26 NAOqi joint names in NAOqi body order."""
    return tuple(j.name for j in JOINTS)


def actuated_joint_names() -> tuple[str, ...]:
    """The 25 independently driven joints: every joint except the coupled RHipYawPitch."""
    return tuple(j.name for j in JOINTS if j.name not in COUPLED_JOINTS)


def leg_joints(side: str) -> tuple[str, ...]:
    """Leg joints of ``side`` ('left' or 'right') from the hip to the ankle."""
    prefix = _prefix(side)
    return tuple(prefix + suffix for suffix in _LEG_JOINT_SUFFIXES)


def joint(name: str) -> JointSpec:
    return _JOINTS_BY_NAME[name]


def link(name: str) -> LinkSpec:
    return _LINKS_BY_NAME[name]


def joint_limits() -> dict[str, tuple[float, float]]:
    """Position limits (lower, upper) in rad (LHand/RHand: open ratio) by joint name."""
    return {j.name: (j.lower, j.upper) for j in JOINTS}


def total_mass() -> float:
    return math.fsum(link.mass for link in LINKS)


def foot_link(side: str) -> str:
    return _prefix(side) + "Foot"


def sole_frame(side: str) -> str:
    return _prefix(side).lower() + "_sole"


def mirror_sole_hull(hull: tuple[Point2, ...]) -> tuple[Point2, ...]:
    """Mirror a sole hull to the other foot (y negated), keeping the counter-clockwise order."""
    return tuple((x, -y) for x, y in reversed(hull))


def sole_hull(side: str) -> tuple[Point2, ...]:
    """Convex sole outline of ``side`` in its sole frame, m, counter-clockwise."""
    return LEFT_SOLE_HULL if _prefix(side) == "L" else mirror_sole_hull(LEFT_SOLE_HULL)


# --- Sensors (nao_parameters.md section 1c and the FSR table of section 4; S1, S2) -----------

#: Accelerometer and gyrometer positions in the torso frame, m (their axes are the torso's).
ACCELEROMETER_POSITION: Vector3 = _mm(-8.0, 6.06, 27.0)
GYROMETER_POSITION: Vector3 = _mm(-8.0, 6.0, 29.0)
#: The four force-sensitive resistors under each foot, (x, y) in the foot (AnkleRoll) frame, m,
#: in LoLA's order: front-left, front-right, rear-left, rear-right. All sit 45.11 mm below the
#: ankle, 0.08 mm above the sole plane: (x, y) are also their positions in the sole frame.
FSR_POSITIONS: dict[str, tuple[Point2, ...]] = {
    "left": ((0.07025, 0.0299), (0.07025, -0.0231), (-0.03025, 0.0299), (-0.02965, -0.0191)),
    "right": ((0.07025, 0.0231), (0.07025, -0.0299), (-0.03025, 0.0191), (-0.02965, -0.0299)),
}
#: N, the V6 datasheet's FSR range (S9).
FSR_RANGE = 25.0

# --- LoLA, the V6's RoboCup interface (shared/reference/nao_lola.md) -------------------------

#: s: LoLA's real-time cycle, 83 Hz (nao_lola.md section 1).
LOLA_CYCLE = 0.012
#: Joint order of every 25-element LoLA array (nao_lola.md section 4): no RHipYawPitch (one motor
#: with LHipYawPitch), the hands after RWristYaw.
LOLA_JOINTS: tuple[str, ...] = (
    "HeadYaw",
    "HeadPitch",
    "LShoulderPitch",
    "LShoulderRoll",
    "LElbowYaw",
    "LElbowRoll",
    "LWristYaw",
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
    "RHipRoll",
    "RHipPitch",
    "RKneePitch",
    "RAnklePitch",
    "RAnkleRoll",
    "RShoulderPitch",
    "RShoulderRoll",
    "RElbowYaw",
    "RElbowRoll",
    "RWristYaw",
    "LHand",
    "RHand",
)
