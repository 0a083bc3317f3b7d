"""The LoLA messages on the wire against nao_lola.md's layout, read with ``msgpack`` and a byte
walker of the test's own (lola_helpers), never with dmp_kick's codec: the endpoint's states and
how it applies commands, and the bridge's commands."""

from __future__ import annotations

import socket
import threading
from collections import Counter

import msgpack
import numpy as np
import pytest
from lola_helpers import (
    COMMAND_LENGTHS,
    JOINT_ORDER,
    STATE_LENGTHS,
    STATE_SIZE,
    FakeLola,
    element_kinds,
    state_bytes,
)
from rclpy.parameter import Parameter
from ros_helpers import ros_context, spinning, wait_for

from dmp_kick.core.kick_control import kick_stance
from dmp_kick.model.nao_table import joint_limits
from dmp_kick.nodes.lola_bridge import LolaBridge
from dmp_kick.sim.kick_run import stand_in_posture
from dmp_kick.sim.lola_endpoint import LolaEndpoint
from dmp_kick.sim.world import NaoWorld

LIMITS = joint_limits()
# Positions no two joints share, inside every joint's limits: a permuted order shows.
DISTINCT = {
    name: LIMITS[name][0] + (LIMITS[name][1] - LIMITS[name][0]) * (0.2 + 0.6 * i / 25)
    for i, name in enumerate(JOINT_ORDER)
}
DISTINCT["RHipYawPitch"] = DISTINCT["LHipYawPitch"]


def receive_state(client: socket.socket) -> bytes:
    data = b""
    while len(data) < STATE_SIZE:
        chunk = client.recv(STATE_SIZE - len(data))
        assert chunk, "the endpoint closed the connection"
        data += chunk
    return data


@pytest.fixture
def endpoint(tmp_path):
    world = NaoWorld(control_period=0.012)
    stand_in_posture(world, kick_stance(), "left")
    world.step(25)  # 0.3 s to settle on the floor
    path = str(tmp_path / "robocup")
    served = LolaEndpoint(world, path, speed=0.0, lockstep=True)
    stop = threading.Event()
    thread = threading.Thread(target=served.run, args=(stop,), daemon=True)
    thread.start()
    client = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    client.connect(path)
    client.settimeout(5.0)
    yield served, client
    client.close()
    stop.set()
    thread.join(timeout=5)


def test_the_endpoint_state_has_the_documented_keys_lengths_and_encoding(endpoint):
    served, client = endpoint
    data = receive_state(client)
    assert len(data) == STATE_SIZE
    state = msgpack.unpackb(data, raw=False)
    assert {key: len(value) for key, value in state.items()} == STATE_LENGTHS
    kinds = element_kinds(data)
    for key, elements in kinds.items():
        expected = {"Status": "fixint", "RobotConfig": "str"}.get(key, "float32")
        assert Counter(elements) == {expected: STATE_LENGTHS[key]}, key
    assert all(0 <= s <= 3 for s in state["Status"])
    assert [len(s) for s in state["RobotConfig"]] == [20, 5, 20, 5]
    # Standing upright at rest: the raw accelerometer reads about -g in z (nao_lola.md 5),
    # the angles are near 0 and the eight FSRs carry the robot's weight (kg).
    assert state["Accelerometer"][2] == pytest.approx(-9.81, abs=0.05)
    assert np.abs(state["Angles"]).max() < 0.01
    assert sum(state["FSR"]) == pytest.approx(served.world.robot_mass, rel=0.01)
    assert state["Stiffness"] == [1.0] * 25


def test_the_endpoint_sends_positions_in_lola_joint_order(endpoint):
    served, client = endpoint
    with served.lock:
        served.world.hold_torso(True)
        for name, value in DISTINCT.items():
            served.world.data.qpos[served.world.model.joint(name).qposadr[0]] = value
        served.world.set_targets({})  # the state is read anew from the changed qpos
    receive_state(client)  # the state sent before the change, if the loop had one ready
    expected = [DISTINCT[name] for name in JOINT_ORDER]
    # The servos hold the joints where they were put, the torso held in the air.
    client.sendall(msgpack.packb({"Position": expected, "Stiffness": [1.0] * 25}))
    positions = np.array(msgpack.unpackb(receive_state(client))["Position"])
    # (A leg that meets the floor moves by a few centiradians.)
    assert np.abs(positions - expected).max() < 0.05
    # Each slot is nearest to its own joint's value: no two slots swapped.
    nearest = np.argmin(np.abs(positions[:, None] - np.array(expected)[None, :]), axis=1)
    assert nearest.tolist() == list(range(25))


def test_the_endpoint_applies_positions_and_stiffnesses_of_a_command(endpoint):
    served, client = endpoint
    receive_state(client)
    targets = [DISTINCT[name] for name in JOINT_ORDER]
    stiffness = [0.25 + 0.5 * i / 24 for i in range(25)]
    # A client may send the LEDs in a map of their own (rUNSWift sends its sonars so).
    client.sendall(
        msgpack.packb({"Position": targets, "Stiffness": stiffness}, use_single_float=True)
        + msgpack.packb({"Sonar": [True, True]})
    )
    receive_state(client)
    with served.lock:
        applied, gains = served.world.targets(), served.world.stiffness()
    for i, name in enumerate(JOINT_ORDER):
        assert applied[name] == pytest.approx(targets[i], abs=1e-6), name
        assert gains[name] == pytest.approx(stiffness[i], abs=1e-6), name
    # One motor for both hip yaw-pitch joints: LoLA's slot 7 drives it.
    assert applied["RHipYawPitch"] == applied["LHipYawPitch"]
    assert gains["RHipYawPitch"] == gains["LHipYawPitch"]


def test_the_endpoint_keeps_the_targets_for_a_command_of_the_wrong_layout(endpoint):
    served, client = endpoint
    receive_state(client)
    with served.lock:
        before = served.world.targets()
    client.sendall(msgpack.packb({"Position": [0.3] * 24, "Stiffness": [1.0] * 25}))
    receive_state(client)
    with served.lock:
        assert served.world.targets() == before
    assert served.rejected == 1


def test_a_second_client_is_refused_while_one_is_connected(endpoint):
    served, client = endpoint
    receive_state(client)
    second = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    second.connect(served.path)
    second.settimeout(5.0)
    client.sendall(msgpack.packb({"Position": [0.0] * 25, "Stiffness": [1.0] * 25}))
    receive_state(client)  # the next cycle has looked at the new connection
    assert second.recv(STATE_SIZE) == b""
    second.close()
    assert served.clients == 1


def test_the_bridge_commands_every_documented_key_in_lola_order(tmp_path):
    """The bridge against a fake robot whose states msgpack packs from the documented layout."""
    path = str(tmp_path / "robocup")
    robot = FakeLola(path)
    measured = dict(DISTINCT)
    with ros_context() as context:
        bridge = LolaBridge(
            context=context,
            parameter_overrides=[
                Parameter("lola_socket", value=path),
                Parameter("initial_hold", value="measured"),
                Parameter("state_timeout", value=2.0),
                Parameter("stand_time", value=0.0),
            ],
        )
        try:
            with spinning(context, bridge):
                robot.accept(timeout=10.0)
                commands = [robot.exchange(state_bytes(measured, stiffness=0.5)) for _ in range(30)]
                wait_for(lambda: bridge._state == "idle", 5, "the bridge to hold")
        finally:
            bridge.destroy_node()
            robot.close()
    kinds = element_kinds(bytes(robot.raw[: len(robot.raw) // len(commands)]))
    assert len(robot.raw) == 786 * len(commands)
    for key, elements in kinds.items():
        assert Counter(elements) == {"bool" if key == "Sonar" else "float32": COMMAND_LENGTHS[key]}
    for command in commands:
        assert {key: len(value) for key, value in command.items()} == COMMAND_LENGTHS
        # It holds what it measures: every slot carries its own joint's value back.
        assert command["Position"] == pytest.approx([measured[n] for n in JOINT_ORDER], abs=1e-6)
    # The stiffness starts at the measured 0.5 and ramps to hold_stiffness 0.7 by 0.06 a cycle.
    stiffness = [c["Stiffness"][0] for c in commands]
    assert stiffness[0] == pytest.approx(0.5 + 0.06, abs=1e-6)
    assert stiffness[-1] == pytest.approx(0.7, abs=1e-6)
    assert all(len(set(c["Stiffness"])) == 1 for c in commands)
