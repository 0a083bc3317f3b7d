"""What the links look like: the shapes of the NAO, one table for the MJCF and the URDF.

The sources give masses, lengths and the sole outline, not the shell, so these primitives are
approximations that make the robot recognisable. The leg capsules and the foot shells are also
MuJoCo's collision geometry (:mod:`dmp_kick.model.mjcf` adds the collision attributes and the
sole contact points); the other shapes are drawn only. The URDF carries every shape as a
``<visual>`` (:mod:`dmp_kick.model.urdf`), so a viewer that draws a robot from
``/robot_description`` (Foxglove, RViz) shows the robot MuJoCo renders.
"""

from __future__ import annotations

from dataclasses import dataclass

from dmp_kick.model.nao_table import FOOT_HEIGHT, ROOT_LINK, Vector3

# Height of the foot shell above the sole plane. The sources give no foot shape beyond the
# outline; 35 mm ends the shell 10 mm below the ankle axis (FootHeight 45.19 mm), near the toe
# bumpers (9.9 mm above the sole), and its top front edge meets a resting ball 15 mm below the
# ball's centre, so a toe push drives the ball forward and down into the floor, not up.
FOOT_SHELL_HEIGHT = 0.035
THIGH_RADIUS = 0.030
SHIN_RADIUS = 0.025
# Capsule segments in the link frame, clear of the joints so the capsules of one leg never touch.
THIGH_SEGMENT = ((0.0, 0.0, -0.015), (0.0, 0.0, -0.080))
SHIN_SEGMENT = ((0.0, 0.0, -0.015), (0.0, 0.0, -0.085))

#: Colour of the shell (RGBA), in both models.
SHELL_RGBA = (0.92, 0.92, 0.90, 1.0)


@dataclass(frozen=True)
class Box:
    center: Vector3
    half_size: Vector3


@dataclass(frozen=True)
class Sphere:
    center: Vector3
    radius: float


@dataclass(frozen=True)
class Capsule:
    start: Vector3
    end: Vector3
    radius: float


@dataclass(frozen=True)
class SoleShell:
    """The convex sole outline of ``side`` extruded ``FOOT_SHELL_HEIGHT`` up from the sole
    plane, which lies ``depth`` below the link frame."""

    side: str
    depth: float


Shape = Box | Sphere | Capsule | SoleShell


def link_shapes(link: str) -> tuple[Shape, ...]:
    """The shapes of ``link`` (a table link name), in its frame; () for the shapeless links."""
    side, part = link[0], link[1:]
    mirror = 1.0 if side == "L" else -1.0
    if link == ROOT_LINK:
        return (Box((-0.005, 0.0, 0.025), (0.045, 0.055, 0.085)),)
    if link == "Head":
        return (Sphere((0.0, 0.0, 0.055), 0.065),)
    if part == "Biceps":
        return (Capsule((0.01, 0.0, 0.0), (0.095, 0.015 * mirror, 0.0), 0.022),)
    if part == "ForeArm":
        return (Capsule((0.005, 0.0, 0.0), (0.05, 0.0, 0.0), 0.020),)
    if part == "Wrist":
        return (Capsule((0.01, 0.0, 0.0), (0.06, 0.0, -0.008), 0.020),)
    if part == "Thigh":
        return (Capsule(*THIGH_SEGMENT, THIGH_RADIUS),)
    if part == "Tibia":
        return (Capsule(*SHIN_SEGMENT, SHIN_RADIUS),)
    if part == "Foot":
        return (SoleShell("left" if side == "L" else "right", FOOT_HEIGHT),)
    return ()
