"""MJCF scene (floor, NAO H25 V6, SPL ball), generated from :mod:`dmp_kick.model.nao_table`.

Bodies, inertials, joint axes and limits come from the same table as the URDF, so the two models
have the same kinematics and masses. Names:

* bodies: the table's link names (root ``torso`` with the free joint ``root``), ``ball``;
* joints: the 26 NAOqi joint names, plus the free joints ``root`` and ``ball``;
* actuators: position servos named after the 25 independently driven joints; the equality
  ``hip_yaw_pitch_coupling`` makes RHipYawPitch follow LHipYawPitch (one motor on the robot);
* sites: ``torso``, ``l_sole``, ``r_sole``, ``l_gripper``, ``r_gripper``;
* collision geoms: ``floor``; ``ball``; ``l_foot``/``r_foot``, the convex sole outline extruded
  ``FOOT_SHELL_HEIGHT`` up from the sole plane, whose front is what hits the ball;
  ``l_sole_<i>``/``r_sole_<i>``, small spheres touching the sole plane at the sole-hull vertices
  of ``sole_contact_points``, which carry the floor contact; capsules ``l_thigh``, ``r_thigh``,
  ``l_shin``, ``r_shin``; the rest of the body is visual only;
* equality ``torso_hold`` (inactive): welds the torso site to the site of the same name on the
  mocap body ``torso_hold_anchor``, to hold the robot in the air or in place;
* keyframe ``stand_init``: StandInit with both soles flat on the floor, midway between the soles
  at the world origin, the ball out of the way at ``BALL_PARK_POSITION``;
* camera ``kick_cam``: a side-front view of the kicking (right) foot.

Collision filtering: the two legs collide with the floor, the ball and each other, never with
themselves (adjacent links always touch), so a kick that swings one leg across the other is
caught; the floor meets the feet only through the sole spheres. Bits: 1 floor and ball, 2 left
leg, 4 right leg, 8 sole contact points.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import mujoco
import numpy as np

from dmp_kick.model.nao_table import (
    BALL_MASS,
    BALL_RADIUS,
    COUPLED_JOINTS,
    FRAMES,
    JOINTS,
    LINKS,
    ROOT_LINK,
    STAND_INIT,
    ZERO_POSE_SOLE_DEPTH,
    JointSpec,
    LinkSpec,
    sole_hull,
)
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.model.shapes import (
    FOOT_SHELL_HEIGHT,
    SHELL_RGBA,
    Box,
    Capsule,
    SoleShell,
    Sphere,
    link_shapes,
)
from dmp_kick.model.urdf import format_numbers

MODEL_NAME = "nao_h25_v6_scene"
ROOT_JOINT = "root"
BALL_BODY = "ball"
BALL_JOINT = "ball"
FLOOR_GEOM = "floor"
TORSO_SITE = "torso"
TORSO_HOLD = "torso_hold"
TORSO_HOLD_ANCHOR = "torso_hold_anchor"
HIP_COUPLING = "hip_yaw_pitch_coupling"
STAND_INIT_KEY = "stand_init"
#: Decimals of the keyframe's free-joint pose (m, quaternion): 1e-12 is far below any tolerance.
KEYFRAME_DECIMALS = 12
KICK_CAMERA = "kick_cam"

# Far enough to the side that the ball never touches a standing robot.
BALL_PARK_POSITION = (0.0, 1.0, BALL_RADIUS)
# Foam SPL ball: a solid sphere.
BALL_INERTIA = 0.4 * BALL_MASS * BALL_RADIUS**2
# MuJoCo's default torsional and rolling friction for the floor; the ball's own rolling friction
# wins because MuJoCo takes the larger coefficient of a contact pair.
FLOOR_TORSIONAL_FRICTION = 0.005
FLOOR_ROLLING_FRICTION = 0.0001
# Sliding friction of the foot shell on the foam ball: the value the foot-ball contact had when
# MuJoCo mixed it from the two geoms (the larger of ball and foot, both 1.0), now fixed so that a
# randomised floor friction does not change the kick.
FOOT_BALL_FRICTION = 1.0

# Collision bits (contype/conaffinity).
CONTACT_WORLD = 1
CONTACT_LEFT_LEG = 2
CONTACT_RIGHT_LEG = 4
CONTACT_SOLE = 8
# Radius of the sole contact points; their lowest points lie on the sole plane.
SOLE_CONTACT_RADIUS = 0.002
# The sole contact points are sole-hull vertices, none of which can be dropped, whose polygon
# keeps every vertex of the hull within this distance: 10 of the 15, the polygon at most 2.8 mm
# inside the outline at the rounded toe and heel corners, 2.3 % less area. Each contact is three
# constraint rows that the solver pays at every step, so a third fewer makes the physics step
# that much cheaper (docs/BENCHMARKS.md), while the planner's 15 mm ZMP margin keeps far from
# the corners.
SOLE_CONTACT_INSET = 0.004

KICK_CAMERA_POSITION = np.array([0.95, -1.00, 0.45])
KICK_CAMERA_TARGET = np.array([0.15, -0.02, 0.20])

_LEG_GEOM_PREFIX = {"L": "l", "R": "r"}


def _outside_distance(point: np.ndarray, polygon: np.ndarray) -> float:
    """Distance from ``point`` (on or outside the convex ``polygon``) to the polygon."""
    starts, ends = polygon, np.roll(polygon, -1, axis=0)
    edges = ends - starts
    along = np.clip(np.einsum("ij,ij->i", point - starts, edges) / np.sum(edges**2, axis=1), 0, 1)
    return float(np.min(np.linalg.norm(starts + along[:, None] * edges - point, axis=1)))


def sole_contact_points(side: str) -> tuple[tuple[float, float], ...]:
    """The sole-hull vertices that carry the floor contact (see ``SOLE_CONTACT_INSET``).

    Greedy: drop the vertex whose removal moves the polygon least, while every hull vertex stays
    within ``SOLE_CONTACT_INSET`` of what is left. Counter-clockwise, in the sole frame, m.
    """
    hull = np.array(sole_hull(side))
    kept = list(range(len(hull)))
    while len(kept) > 3:
        insets = []
        for drop in kept:
            rest = hull[[i for i in kept if i != drop]]
            insets.append(max(_outside_distance(vertex, rest) for vertex in hull))
        best = int(np.argmin(insets))
        if insets[best] > SOLE_CONTACT_INSET:
            break
        kept.pop(best)
    return tuple((float(hull[i, 0]), float(hull[i, 1])) for i in kept)


def _numbers(values: object) -> str:
    return format_numbers(np.asarray(values, dtype=float).ravel())


def _add_inertial(body: ET.Element, spec: LinkSpec) -> None:
    ET.SubElement(
        body,
        "inertial",
        pos=_numbers(spec.com),
        mass=_numbers([spec.mass]),
        fullinertia=_numbers(spec.inertia),
    )


def _add_joint(body: ET.Element, spec: JointSpec, params: SimParameters) -> None:
    ET.SubElement(
        body,
        "joint",
        name=spec.name,
        type="hinge",
        pos="0 0 0",
        axis=_numbers(spec.axis),
        range=_numbers([spec.lower, spec.upper]),
        armature=_numbers([params.armature(spec)]),
        damping=_numbers([params.joint_damping]),
        frictionloss=_numbers([params.frictionloss]),
    )


def _leg_collision(side: str, params: SimParameters, *, with_floor: bool) -> dict[str, str]:
    own, other = (
        (CONTACT_LEFT_LEG, CONTACT_RIGHT_LEG)
        if side == "L"
        else (CONTACT_RIGHT_LEG, CONTACT_LEFT_LEG)
    )
    return {
        "contype": str(own),
        "conaffinity": str((CONTACT_WORLD if with_floor else 0) | other),
        "condim": "3",
        "friction": _numbers([params.floor_friction, FLOOR_TORSIONAL_FRICTION, 0.0]),
        "group": "0",
    }


def _geometry(shape: Box | Sphere | Capsule) -> dict[str, str]:
    if isinstance(shape, Box):
        return {"type": "box", "pos": _numbers(shape.center), "size": _numbers(shape.half_size)}
    if isinstance(shape, Sphere):
        return {"type": "sphere", "pos": _numbers(shape.center), "size": _numbers([shape.radius])}
    return {
        "type": "capsule",
        "size": _numbers([shape.radius]),
        "fromto": _numbers([*shape.start, *shape.end]),
    }


def _add_link_geoms(body: ET.Element, link_name: str, params: SimParameters) -> None:
    """The link's shapes: collision for the legs (they kick and can collide), visual elsewhere."""
    side, part = link_name[0], link_name[1:]
    for shape in link_shapes(link_name):
        if isinstance(shape, SoleShell):
            _add_foot(body, side, shape, params)
        elif part in ("Thigh", "Tibia"):
            ET.SubElement(
                body,
                "geom",
                name=f"{_LEG_GEOM_PREFIX[side]}_{'thigh' if part == 'Thigh' else 'shin'}",
                **_geometry(shape),
                material="nao_shell",
                **_leg_collision(side, params, with_floor=True),
            )
        else:
            ET.SubElement(
                body,
                "geom",
                contype="0",
                conaffinity="0",
                group="1",
                material="nao_shell",
                **_geometry(shape),
            )


def _add_foot(body: ET.Element, side: str, shell: SoleShell, params: SimParameters) -> None:
    prefix = _LEG_GEOM_PREFIX[side]
    ET.SubElement(
        body,
        "geom",
        name=f"{prefix}_foot",
        type="mesh",
        mesh=f"{prefix}_foot_shell",
        pos=_numbers([0.0, 0.0, -shell.depth]),
        material="nao_shell",
        **_leg_collision(side, params, with_floor=False),
    )
    # MuJoCo's plane-mesh collision keeps only 4 of the shell's corners, which would shrink
    # the support polygon; small spheres at the sole hull's vertices make it the sole hull.
    for index, (x, y) in enumerate(sole_contact_points(shell.side)):
        ET.SubElement(
            body,
            "geom",
            name=f"{prefix}_sole_{index}",
            type="sphere",
            size=_numbers([SOLE_CONTACT_RADIUS]),
            pos=_numbers([x, y, SOLE_CONTACT_RADIUS - shell.depth]),
            material="nao_sole",
            contype=str(CONTACT_SOLE),
            conaffinity="0",
            condim="3",
            friction=_numbers([params.floor_friction, FLOOR_TORSIONAL_FRICTION, 0.0]),
            group="3",
        )


def _sole_shell_vertices(side: str) -> np.ndarray:
    """The sole outline hull at the sole plane and ``FOOT_SHELL_HEIGHT`` above it."""
    hull = np.array(sole_hull(side))
    bottom = np.column_stack([hull, np.zeros(len(hull))])
    top = np.column_stack([hull, np.full(len(hull), FOOT_SHELL_HEIGHT)])
    return np.vstack([bottom, top])


def _camera_axes(position: np.ndarray, target: np.ndarray) -> np.ndarray:
    """MJCF ``xyaxes`` of a camera at ``position`` looking at ``target`` with z up."""
    forward = (target - position) / np.linalg.norm(target - position)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return np.concatenate([right, up])


def _header(root: ET.Element, params: SimParameters) -> None:
    ET.SubElement(root, "compiler", angle="radian", autolimits="true", inertiafromgeom="false")
    option = ET.SubElement(
        root,
        "option",
        timestep=_numbers([params.timestep]),
        integrator="implicitfast",
        # Elliptic cones: isotropic sole friction and exact rolling friction for the ball.
        cone="elliptic",
    )
    # The robot and the ball are two islands that the solver would solve apart; for a scene this
    # small finding them costs more than it saves (the physics benchmark measures both).
    ET.SubElement(option, "flag", island="disable")
    visual = ET.SubElement(root, "visual")
    ET.SubElement(visual, "global", offwidth="1280", offheight="960")
    ET.SubElement(visual, "quality", shadowsize="4096")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(
        asset,
        "texture",
        name="carpet",
        type="2d",
        builtin="checker",
        rgb1="0.20 0.45 0.20",
        rgb2="0.24 0.50 0.24",
        width="512",
        height="512",
    )
    ET.SubElement(asset, "material", name="carpet", texture="carpet", texrepeat="10 10")
    ET.SubElement(asset, "material", name="nao_shell", rgba=_numbers(SHELL_RGBA))
    ET.SubElement(asset, "material", name="nao_sole", rgba="0.25 0.25 0.28 1")
    ET.SubElement(asset, "material", name="ball", rgba="0.95 0.95 0.95 1")
    for side in ("left", "right"):
        ET.SubElement(
            asset,
            "mesh",
            name=f"{side[0]}_foot_shell",
            vertex=_numbers(_sole_shell_vertices(side)),
        )


def _robot(worldbody: ET.Element, params: SimParameters) -> None:
    links = {spec.name: spec for spec in LINKS}
    torso = ET.SubElement(
        worldbody, "body", name=ROOT_LINK, pos=_numbers([0.0, 0.0, ZERO_POSE_SOLE_DEPTH])
    )
    ET.SubElement(torso, "freejoint", name=ROOT_JOINT)
    bodies = {ROOT_LINK: torso}
    _add_inertial(torso, links[ROOT_LINK])
    _add_link_geoms(torso, ROOT_LINK, params)
    ET.SubElement(torso, "site", name=TORSO_SITE, size="0.01")
    for spec in JOINTS:
        body = ET.SubElement(
            bodies[spec.parent], "body", name=spec.child, pos=_numbers(spec.origin)
        )
        bodies[spec.child] = body
        _add_inertial(body, links[spec.child])
        _add_joint(body, spec, params)
        _add_link_geoms(body, spec.child, params)
    for frame in FRAMES:
        ET.SubElement(
            bodies[frame.parent], "site", name=frame.name, pos=_numbers(frame.origin), size="0.005"
        )


def _ball(worldbody: ET.Element, params: SimParameters) -> None:
    ball = ET.SubElement(worldbody, "body", name=BALL_BODY, pos=_numbers(BALL_PARK_POSITION))
    ET.SubElement(ball, "freejoint", name=BALL_JOINT)
    ET.SubElement(
        ball,
        "inertial",
        pos="0 0 0",
        mass=_numbers([BALL_MASS]),
        diaginertia=_numbers([BALL_INERTIA] * 3),
    )
    ET.SubElement(
        ball,
        "geom",
        name=BALL_BODY,
        type="sphere",
        size=_numbers([BALL_RADIUS]),
        material="ball",
        contype=str(CONTACT_WORLD),
        conaffinity=str(CONTACT_WORLD | CONTACT_LEFT_LEG | CONTACT_RIGHT_LEG),
        # condim 6 adds the rolling friction that slows the ball like carpet does.
        condim="6",
        friction=_numbers(
            [params.floor_friction, FLOOR_TORSIONAL_FRICTION, params.ball_rolling_friction]
        ),
    )


def _floor(worldbody: ET.Element, params: SimParameters) -> None:
    ET.SubElement(
        worldbody,
        "geom",
        name=FLOOR_GEOM,
        type="plane",
        size="5 5 0.05",
        material="carpet",
        contype=str(CONTACT_WORLD),
        conaffinity=str(CONTACT_WORLD | CONTACT_SOLE),
        condim="3",
        friction=_numbers(
            [params.floor_friction, FLOOR_TORSIONAL_FRICTION, FLOOR_ROLLING_FRICTION]
        ),
    )


def _world(root: ET.Element, params: SimParameters) -> None:
    worldbody = ET.SubElement(root, "worldbody")
    ET.SubElement(
        worldbody,
        "light",
        name="key_light",
        pos="0.6 -0.8 2.0",
        dir="-0.3 0.4 -1",
        directional="false",
        castshadow="true",
        cutoff="60",
        diffuse="0.8 0.8 0.8",
    )
    ET.SubElement(
        worldbody,
        "light",
        name="fill_light",
        pos="-1 1 2",
        dir="0.5 -0.5 -1",
        castshadow="false",
        diffuse="0.3 0.3 0.3",
    )
    _floor(worldbody, params)
    ET.SubElement(
        worldbody,
        "camera",
        name=KICK_CAMERA,
        pos=_numbers(KICK_CAMERA_POSITION),
        xyaxes=_numbers(_camera_axes(KICK_CAMERA_POSITION, KICK_CAMERA_TARGET)),
        fovy="45",
    )
    # A mocap body, because MuJoCo never moves sites of the world body after compiling.
    anchor = ET.SubElement(worldbody, "body", name=TORSO_HOLD_ANCHOR, mocap="true")
    ET.SubElement(anchor, "site", name=TORSO_HOLD_ANCHOR, size="0.005", group="5")
    _robot(worldbody, params)
    _ball(worldbody, params)


def _foot_ball_contacts(root: ET.Element, params: SimParameters) -> None:
    """The feet meet the ball through explicit pairs with the impact's restitution (servo.py)."""
    contact = ET.SubElement(root, "contact")
    for side in ("l", "r"):
        ET.SubElement(
            contact,
            "pair",
            name=f"{side}_foot_ball",
            geom1=f"{side}_foot",
            geom2=BALL_BODY,
            condim="3",
            friction=_numbers([FOOT_BALL_FRICTION, FOOT_BALL_FRICTION, 0.005, 0.0001, 0.0001]),
            solref=_numbers(params.ball_contact_solref),
        )


def _constraints_and_actuators(root: ET.Element, params: SimParameters) -> None:
    # The stiffest time constant MuJoCo allows without its safety clamp (2 timesteps).
    solref = _numbers([2.0 * params.timestep, 1.0])
    equality = ET.SubElement(root, "equality")
    for follower, leader in COUPLED_JOINTS.items():
        ET.SubElement(
            equality,
            "joint",
            name=HIP_COUPLING,
            joint1=follower,
            joint2=leader,
            polycoef="0 1 0 0 0",
            solref=solref,
        )
    ET.SubElement(
        equality,
        "weld",
        name=TORSO_HOLD,
        site1=TORSO_SITE,
        site2=TORSO_HOLD_ANCHOR,
        active="false",
        solref=solref,
    )
    actuator = ET.SubElement(root, "actuator")
    for spec in JOINTS:
        if spec.name in COUPLED_JOINTS:
            continue
        attributes = {
            "name": spec.name,
            "joint": spec.name,
            "kp": _numbers([params.kp(spec)]),
            "kv": _numbers([params.kv(spec)]),
            "ctrlrange": _numbers([spec.lower, spec.upper]),
            "forcerange": _numbers([-spec.effort, spec.effort]),
        }
        if params.delay_samples:
            attributes["nsample"] = str(params.delay_samples)
            attributes["delay"] = _numbers([params.actuator_delay])
        ET.SubElement(actuator, "position", **attributes)


def _stand_init_keyframe(root: ET.Element) -> None:
    """Add ``stand_init``: StandInit with the free joint placed so both soles rest on the floor."""
    model = mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))
    data = mujoco.MjData(model)
    qpos = model.qpos0.copy()
    for name, angle in STAND_INIT.items():
        qpos[model.joint(name).qposadr[0]] = angle
    root_address = model.joint(ROOT_JOINT).qposadr[0]
    qpos[root_address : root_address + 7] = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    # StandInit is left-right symmetric, so both soles share one orientation in the torso frame.
    sole_rotation = data.site("l_sole").xmat.reshape(3, 3)
    sole_midpoint = 0.5 * (data.site("l_sole").xpos + data.site("r_sole").xpos)
    torso_rotation = sole_rotation.T
    torso_position = -torso_rotation @ sole_midpoint
    torso_quaternion = np.zeros(4)
    mujoco.mju_mat2Quat(torso_quaternion, torso_rotation.ravel())
    # The last bits of the kinematics differ between CPUs (an AMD EPYC and an Intel Xeon here
    # differed in the 16th digit): rounded, the generated file is the same on every machine.
    qpos[root_address : root_address + 3] = np.round(torso_position, KEYFRAME_DECIMALS)
    qpos[root_address + 3 : root_address + 7] = np.round(torso_quaternion, KEYFRAME_DECIMALS)
    ctrl = [STAND_INIT[model.actuator(i).name] for i in range(model.nu)]
    keyframe = ET.SubElement(root, "keyframe")
    ET.SubElement(keyframe, "key", name=STAND_INIT_KEY, qpos=_numbers(qpos), ctrl=_numbers(ctrl))


def build_ball_mjcf(params: SimParameters = DEFAULT_SIM_PARAMETERS) -> str:
    """The floor and the ball alone, with the scene's options and their contact: the ball's
    roll once it has left the robot (``NaoWorld.roll_ball_alone``)."""
    root = ET.Element("mujoco", model=f"{MODEL_NAME}_ball")
    _header(root, params)
    worldbody = ET.SubElement(root, "worldbody")
    _floor(worldbody, params)
    _ball(worldbody, params)
    ET.indent(root)
    return ET.tostring(root, encoding="unicode") + "\n"


def build_mjcf(params: SimParameters = DEFAULT_SIM_PARAMETERS) -> str:
    """The MuJoCo scene as an MJCF document (str)."""
    root = ET.Element("mujoco", model=MODEL_NAME)
    _header(root, params)
    _world(root, params)
    _foot_ball_contacts(root, params)
    _constraints_and_actuators(root, params)
    _stand_init_keyframe(root)
    ET.indent(root)
    header = (
        "<!-- Generated by dmp_kick.model.mjcf.build_mjcf from dmp_kick/model/nao_table.py"
        " and dmp_kick/model/servo.py; do not edit. -->\n"
    )
    return header + ET.tostring(root, encoding="unicode") + "\n"
