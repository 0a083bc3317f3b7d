"""NAO H25 V6 model: one parameter table, generated URDF (pinocchio) and MJCF (MuJoCo).

The pinocchio model built by :func:`load_pinocchio_model` has a fixed base at the torso by default.
Pinocchio keeps the root link's inertia on the universe joint, which ``pinocchio.computeTotalMass``
and ``pinocchio.centerOfMass`` leave out; use :func:`total_mass` and :func:`center_of_mass` here,
or ``floating_base=True`` (then the torso hangs on the free-flyer joint and pinocchio's own
functions include it).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pinocchio

from dmp_kick.model.mjcf import build_mjcf
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.model.urdf import build_urdf

URDF_FILE = "nao.urdf"
MJCF_FILE = "nao.xml"


def load_pinocchio_model(floating_base: bool = False) -> pinocchio.Model:
    """Pinocchio model of the generated URDF (26 joints; RHipYawPitch is an ordinary joint)."""
    if floating_base:
        return pinocchio.buildModelFromXML(build_urdf(), pinocchio.JointModelFreeFlyer())
    return pinocchio.buildModelFromXML(build_urdf())


def total_mass(model: pinocchio.Model) -> float:
    """Mass of all bodies, including the one on the universe joint (the fixed-base torso)."""
    return float(sum(inertia.mass for inertia in model.inertias))


def center_of_mass(model: pinocchio.Model, data: pinocchio.Data, q: np.ndarray) -> np.ndarray:
    """Whole-robot CoM in the model's world frame, including a fixed-base torso."""
    moving = pinocchio.centerOfMass(model, data, q)
    moving_mass = data.mass[0]
    root = model.inertias[0]
    # The universe joint's frame is the world frame, so its inertia's lever is already in world.
    return (moving_mass * moving + root.mass * root.lever) / (moving_mass + root.mass)


def load_mujoco_model(params: SimParameters = DEFAULT_SIM_PARAMETERS) -> mujoco.MjModel:
    """Compiled MuJoCo scene (floor, NAO with a free joint, SPL ball)."""
    return mujoco.MjModel.from_xml_string(build_mjcf(params))


def export_models(directory: Path) -> list[Path]:
    """Write ``nao.urdf`` and ``nao.xml`` (default parameters) into ``directory``."""
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in ((URDF_FILE, build_urdf()), (MJCF_FILE, build_mjcf())):
        path = directory / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written
