"""Contact forces with a flat floor and the centre of pressure they make (pure functions)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

# As a plain int: comparing with the pybind11 enum itself costs more than the forces.
ELLIPTIC = int(mujoco.mjtCone.mjCONE_ELLIPTIC)


@dataclass(frozen=True)
class FloorContacts:
    """The active contacts with the floor: the other geom of each, where, and the force the
    floor applies (world frame), one row per contact."""

    geoms: np.ndarray  # (K,) int
    positions: np.ndarray  # (K, 3)
    forces: np.ndarray  # (K, 3)

    def where(self, selected: np.ndarray) -> FloorContacts:
        return FloorContacts(self.geoms[selected], self.positions[selected], self.forces[selected])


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
    geoms = contact.geom.reshape(-1, 2)
    active = np.flatnonzero(
        (contact.exclude == 0) & (contact.efc_address >= 0) & np.any(geoms == floor_geom, axis=1)
    )
    rows = contact.efc_address[active]
    local = np.zeros((len(active), 3))
    local[:, 0] = data.efc_force[rows]
    # A frictionless contact (condim 1) has the normal row alone.
    rubbing = contact.dim[active] >= 3
    local[rubbing, 1] = data.efc_force[rows[rubbing] + 1]
    local[rubbing, 2] = data.efc_force[rows[rubbing] + 2]
    # The frame's rows are the contact axes; the force acts on geom[1] along +normal.
    on_second = np.einsum("kji,kj->ki", contact.frame.reshape(-1, 3, 3)[active], local)
    floor_is_second = geoms[active, 1] == floor_geom
    return FloorContacts(
        geoms=np.where(floor_is_second, geoms[active, 0], geoms[active, 1]),
        positions=contact.pos.reshape(-1, 3)[active],
        forces=np.where(floor_is_second[:, None], -on_second, on_second),
    )


def center_of_pressure(contacts: FloorContacts) -> tuple[np.ndarray, float] | None:
    """CoP on a floor at z = 0 and the total normal force, or None without load."""
    normal = float(np.sum(contacts.forces[:, 2]))
    if len(contacts.geoms) == 0 or normal <= 0.0:
        return None
    xy = contacts.forces[:, 2] @ contacts.positions[:, :2] / normal
    return np.array([xy[0], xy[1], 0.0]), normal
