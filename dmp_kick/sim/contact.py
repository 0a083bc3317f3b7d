"""Contact forces with a flat floor and the centre of pressure they make (pure functions)."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np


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
    """Active floor contacts of the current ``data`` (call after ``mj_forward``)."""
    contact = data.contact
    geoms = contact.geom.reshape(-1, 2)
    active = np.flatnonzero(
        (contact.exclude == 0) & (contact.efc_address >= 0) & np.any(geoms == floor_geom, axis=1)
    )
    local = np.empty((len(active), 3))
    wrench = np.zeros(6)
    for row, index in enumerate(active):
        mujoco.mj_contactForce(model, data, int(index), wrench)
        local[row] = wrench[:3]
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
