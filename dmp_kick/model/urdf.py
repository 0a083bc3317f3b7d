"""URDF of the NAO H25 V6, generated from :mod:`dmp_kick.model.nao_table`.

Fixed base with root link ``torso``; 26 revolute joints (RHipYawPitch carries a ``<mimic>`` of
LHipYawPitch, which parsers that ignore mimic tags, such as pinocchio by default, keep as an
ordinary joint); massless fixed frames ``l_sole``, ``r_sole``, ``l_gripper``, ``r_gripper``.
No meshes: the model stays free of third-party geometry. The ``<visual>`` shapes are those of
:mod:`dmp_kick.model.shapes` (MuJoCo draws the same): URDF has no capsule, so a capsule is a
cylinder with a sphere at each end, and a foot shell is the box around the sole outline.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable

import numpy as np

from dmp_kick.model.nao_table import (
    COUPLED_JOINTS,
    FRAMES,
    JOINTS,
    LINKS,
    LinkSpec,
    Vector3,
    sole_hull,
)
from dmp_kick.model.shapes import (
    FOOT_SHELL_HEIGHT,
    SHELL_RGBA,
    Box,
    Capsule,
    Shape,
    SoleShell,
    Sphere,
    link_shapes,
)

ROBOT_NAME = "nao_h25_v6"
SHELL_MATERIAL = "nao_shell"


def format_numbers(values: Iterable[float]) -> str:
    """Space-separated shortest round-trip decimals, so both generators emit identical numbers."""
    # Adding 0.0 turns -0.0 (from mirrored zeros) into 0.0.
    return " ".join(repr(float(v) + 0.0) for v in values)


def _inertial(parent: ET.Element, spec: LinkSpec) -> None:
    inertial = ET.SubElement(parent, "inertial")
    ET.SubElement(inertial, "origin", xyz=format_numbers(spec.com), rpy="0 0 0")
    ET.SubElement(inertial, "mass", value=format_numbers([spec.mass]))
    ixx, iyy, izz, ixy, ixz, iyz = spec.inertia
    ET.SubElement(
        inertial,
        "inertia",
        ixx=format_numbers([ixx]),
        ixy=format_numbers([ixy]),
        ixz=format_numbers([ixz]),
        iyy=format_numbers([iyy]),
        iyz=format_numbers([iyz]),
        izz=format_numbers([izz]),
    )


def _visual(
    link: ET.Element, geometry: str, center: Vector3, rpy: Vector3 = (0, 0, 0), **size: str
) -> None:
    visual = ET.SubElement(link, "visual")
    ET.SubElement(visual, "origin", xyz=format_numbers(center), rpy=format_numbers(rpy))
    ET.SubElement(ET.SubElement(visual, "geometry"), geometry, **size)
    ET.SubElement(visual, "material", name=SHELL_MATERIAL)


def _add_visuals(link: ET.Element, shape: Shape) -> None:
    if isinstance(shape, Box):
        size = format_numbers(2.0 * np.asarray(shape.half_size))
        _visual(link, "box", shape.center, size=size)
    elif isinstance(shape, Sphere):
        _visual(link, "sphere", shape.center, radius=format_numbers([shape.radius]))
    elif isinstance(shape, Capsule):
        start, end = np.asarray(shape.start), np.asarray(shape.end)
        axis = end - start
        # A URDF cylinder lies along its z axis: pitch it, then yaw it, onto the segment.
        rpy = (0.0, math.atan2(math.hypot(axis[0], axis[1]), axis[2]), math.atan2(axis[1], axis[0]))
        radius = format_numbers([shape.radius])
        length = format_numbers([float(np.linalg.norm(axis))])
        _visual(link, "cylinder", tuple(0.5 * (start + end)), rpy, radius=radius, length=length)
        for point in (shape.start, shape.end):
            _visual(link, "sphere", point, radius=radius)
    elif isinstance(shape, SoleShell):
        hull = np.array(sole_hull(shape.side))
        low, high = hull.min(axis=0), hull.max(axis=0)
        center = (*(0.5 * (low + high)), 0.5 * FOOT_SHELL_HEIGHT - shape.depth)
        _visual(link, "box", center, size=format_numbers([*(high - low), FOOT_SHELL_HEIGHT]))


def build_urdf() -> str:
    """The robot as a URDF document (str)."""
    robot = ET.Element("robot", name=ROBOT_NAME)
    material = ET.SubElement(robot, "material", name=SHELL_MATERIAL)
    ET.SubElement(material, "color", rgba=format_numbers(SHELL_RGBA))
    for spec in LINKS:
        link = ET.SubElement(robot, "link", name=spec.name)
        _inertial(link, spec)
        for shape in link_shapes(spec.name):
            _add_visuals(link, shape)
    for spec in JOINTS:
        joint = ET.SubElement(robot, "joint", name=spec.name, type="revolute")
        ET.SubElement(joint, "parent", link=spec.parent)
        ET.SubElement(joint, "child", link=spec.child)
        ET.SubElement(joint, "origin", xyz=format_numbers(spec.origin), rpy="0 0 0")
        ET.SubElement(joint, "axis", xyz=format_numbers(spec.axis))
        ET.SubElement(
            joint,
            "limit",
            lower=format_numbers([spec.lower]),
            upper=format_numbers([spec.upper]),
            effort=format_numbers([spec.effort]),
            velocity=format_numbers([spec.velocity]),
        )
        if spec.name in COUPLED_JOINTS:
            ET.SubElement(
                joint, "mimic", joint=COUPLED_JOINTS[spec.name], multiplier="1", offset="0"
            )
    for frame in FRAMES:
        ET.SubElement(robot, "link", name=frame.name)
        joint = ET.SubElement(robot, "joint", name=f"{frame.name}_joint", type="fixed")
        ET.SubElement(joint, "parent", link=frame.parent)
        ET.SubElement(joint, "child", link=frame.name)
        ET.SubElement(joint, "origin", xyz=format_numbers(frame.origin), rpy="0 0 0")
    ET.indent(robot)
    header = (
        '<?xml version="1.0"?>\n'
        "<!-- Generated by dmp_kick.model.urdf.build_urdf from dmp_kick/model/nao_table.py;"
        " do not edit. -->\n"
    )
    return header + ET.tostring(robot, encoding="unicode") + "\n"
