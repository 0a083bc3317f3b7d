"""Floor contact forces read for all contacts at once equal MuJoCo's per-contact mj_contactForce."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from dmp_kick.sim.contact import floor_contacts
from dmp_kick.sim.world import FLOOR_GEOM, NaoWorld


def contact_force_one_by_one(model, data, floor_geom):
    """(geom, position, force on that geom) of every floor contact, with mj_contactForce."""
    rows = []
    wrench = np.zeros(6)
    for index in range(data.ncon):
        contact = data.contact[index]
        if contact.exclude != 0 or contact.efc_address < 0 or floor_geom not in contact.geom:
            continue
        mujoco.mj_contactForce(model, data, index, wrench)
        force = contact.frame.reshape(3, 3).T @ wrench[:3]  # on geom[1]
        if contact.geom[1] == floor_geom:
            rows.append((contact.geom[0], contact.pos.copy(), -force))
        else:
            rows.append((contact.geom[1], contact.pos.copy(), force))
    return rows


def test_forces_of_the_standing_robot_and_the_ball_equal_mj_contact_force():
    world = NaoWorld()
    world.place_ball((0.3, 0.0))
    world.step(50)
    floor = world.model.geom(FLOOR_GEOM).id
    contacts = floor_contacts(world.model, world.data, floor)
    expected = contact_force_one_by_one(world.model, world.data, floor)
    # The soles' contacts (condim 3) and the ball's (condim 6) are all there, under load.
    assert len(expected) == len(contacts.geoms) >= 11
    dims = {int(world.data.contact[i].dim) for i in range(world.data.ncon)}
    assert {3, 6} <= dims
    np.testing.assert_array_equal(contacts.geoms, [g for g, _, _ in expected])
    np.testing.assert_array_equal(contacts.positions, [p for _, p, _ in expected])
    np.testing.assert_allclose(contacts.forces, [f for _, _, f in expected], rtol=0, atol=1e-12)
    weight = (world.model.body_subtreemass[0]) * 9.81
    assert abs(contacts.forces[:, 2].sum() - weight) < 0.02 * weight


def test_pyramidal_cones_are_refused_by_name():
    world = NaoWorld()
    world.model.opt.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    with pytest.raises(ValueError, match="elliptic"):
        floor_contacts(world.model, world.data, world.model.geom(FLOOR_GEOM).id)


def test_nothing_on_the_floor_reads_no_contacts():
    world = NaoWorld()
    world.data.qpos[2] += 1.0  # the free root joint's z: the robot a metre up
    world.place_ball((0.3, 0.0, 1.0))
    world.hold_torso()
    world.step(2)
    contacts = floor_contacts(world.model, world.data, world.model.geom(FLOOR_GEOM).id)
    assert contacts.geoms.shape == (0,) and contacts.geoms.dtype == np.int32
    assert contacts.positions.shape == contacts.forces.shape == (0, 3)
    assert world.center_of_pressure() is None
