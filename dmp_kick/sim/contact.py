"""Contact forces with a flat floor and the centre of pressure they make (pure functions)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from dmp_kick.core.compiled import kernel

# As a plain int: comparing with the pybind11 enum itself costs more than the forces.
ELLIPTIC = int(mujoco.mjtCone.mjCONE_ELLIPTIC)


@dataclass(frozen=True)
class FloorContacts:
    """The active contacts with the floor: the other geom of each, where, and the force the
    floor applies (world frame), one row per contact."""

    geoms: np.ndarray  # (K,) int
    positions: np.ndarray  # (K, 3)
    forces: np.ndarray  # (K, 3)


def floor_contacts(model: mujoco.MjModel, data: mujoco.MjData, floor_geom: int) -> FloorContacts:
    """Active floor contacts of the current ``data`` (call after ``mj_forward``).

    With elliptic cones a contact's force in its own frame is its first constraint rows
    (normal, then the two tangential directions): what ``mj_contactForce`` copies out one
    contact at a time, read here for all contacts at once. Pyramidal cones mix the normal and
    friction into every row and are refused.
    """
    if model.opt.cone != ELLIPTIC:
        raise ValueError(
            "floor_contacts reads elliptic-cone contact forces; the model is pyramidal"
        )
    contact = data.contact
    geoms, positions, forces = _floor_contact_rows(
        *(contact.geom, contact.exclude, contact.efc_address, contact.dim),
        *(contact.frame, contact.pos, data.efc_force, floor_geom),
    )
    return FloorContacts(geoms=geoms, positions=positions, forces=forces)


@kernel
def _floor_contact_rows(
    geom: np.ndarray,
    exclude: np.ndarray,
    efc_address: np.ndarray,
    dim: np.ndarray,
    frame: np.ndarray,
    pos: np.ndarray,
    efc_force: np.ndarray,
    floor_geom: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The floor's contacts: the other geom, the position and the floor's force on it (world).

    Compiled: in numpy the dozen small array operations of a read took 66 µs, and the simulator
    reads the contacts every control period. The force is the contact frame's rows weighted by
    the contact's force in that frame, summed in the row order of ``np.einsum``; the force acts
    on geom[1] along +normal.
    """
    on_floor = (exclude == 0) & (efc_address >= 0)
    for k in range(geom.shape[0]):
        on_floor[k] &= geom[k, 0] == floor_geom or geom[k, 1] == floor_geom
    count = int(np.sum(on_floor))
    geoms = np.empty(count, dtype=np.int32)
    positions = np.empty((count, 3))
    forces = np.empty((count, 3))
    for row, k in enumerate(np.flatnonzero(on_floor)):
        address = efc_address[k]
        normal = efc_force[address]
        # A frictionless contact (condim 1) has the normal row alone.
        first = efc_force[address + 1] if dim[k] >= 3 else 0.0
        second = efc_force[address + 2] if dim[k] >= 3 else 0.0
        floor_is_second = geom[k, 1] == floor_geom
        for i in range(3):
            on_second = frame[k, i] * normal + frame[k, 3 + i] * first + frame[k, 6 + i] * second
            forces[row, i] = -on_second if floor_is_second else on_second
            positions[row, i] = pos[k, i]
        geoms[row] = geom[k, 0] if floor_is_second else geom[k, 1]
    return geoms, positions, forces


#: The parts :func:`pressure_sums` sums over, in its rows' order.
PRESSURE_PARTS = (None, "left", "right")


def pressure_sums(
    contacts: FloorContacts,
    is_robot_geom: np.ndarray,
    geom_body: np.ndarray,
    foot_bodies: tuple[int, int],
) -> np.ndarray:
    """(3,4): for the whole robot, its left and its right foot (:data:`PRESSURE_PARTS`), the
    sums (Σ f_z, Σ f_z x, Σ f_z y, count) over their floor contacts, the CoP's numerator and
    denominator; ``is_robot_geom`` and ``geom_body`` per geom of the model, ``foot_bodies``
    the (left, right) foot bodies."""
    return _pressure_sums(
        contacts.positions, contacts.forces, contacts.geoms, is_robot_geom, geom_body, foot_bodies
    )


@kernel
def _pressure_sums(
    positions: np.ndarray,
    forces: np.ndarray,
    geoms: np.ndarray,
    is_robot_geom: np.ndarray,
    geom_body: np.ndarray,
    foot_bodies: tuple[int, int],
) -> np.ndarray:
    """:func:`pressure_sums`, each part summed in contact order. Compiled: the simulator asks
    for all three every control period, and numpy's masks for them cost more than the sums."""
    sums = np.zeros((3, 4))
    for k in range(len(geoms)):
        geom = geoms[k]
        body = geom_body[geom]
        force = forces[k, 2]
        for part in range(3):
            if is_robot_geom[geom] if part == 0 else body == foot_bodies[part - 1]:
                sums[part, 0] += force
                sums[part, 1] += force * positions[k, 0]
                sums[part, 2] += force * positions[k, 1]
                sums[part, 3] += 1.0
    return sums
