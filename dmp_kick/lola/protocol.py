"""LoLA's two messages, encoded and decoded with msgpack (shared/reference/nao_lola.md).

The robot (LoLA, the server) sends one **state** map per 12 ms cycle, 13 keys, always 896 bytes:
every number float32 except ``Status`` (integers) and ``RobotConfig`` (strings). The client
answers with one **command** map: ``Position`` and ``Stiffness`` of the 25 joints in LoLA's order
(:data:`dmp_kick.model.nao_table.LOLA_JOINTS`), and the LEDs and sonars. Both sides here write
the documented layout with every key, in the key order of the Webots stand-in (the sources do not
document one); a decoder looks keys up by name and refuses, naming the problem, a message that is
not a map, lacks a key, has an array of another length or a non-finite number.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import msgpack
import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.model.nao_table import LOLA_JOINTS

Array = NDArray[np.float64]

#: Bytes of every state message (nao_lola.md section 1: all clients read exactly this).
STATE_SIZE = 896
#: Bytes of a command with all 11 keys, float32 numbers and bool sonars (nao_lola.md section 1).
COMMAND_SIZE = 786
JOINT_COUNT = len(LOLA_JOINTS)

#: State keys and array lengths, in the order written (nao_lola.md section 2).
STATE_LAYOUT: tuple[tuple[str, int], ...] = (
    ("Stiffness", JOINT_COUNT),
    ("Position", JOINT_COUNT),
    ("Temperature", JOINT_COUNT),
    ("Current", JOINT_COUNT),
    ("Battery", 4),
    ("Accelerometer", 3),
    ("Gyroscope", 3),
    ("Angles", 2),
    ("Sonar", 2),
    ("FSR", 8),
    ("Status", JOINT_COUNT),
    ("Touch", 14),
    ("RobotConfig", 4),
)
#: Command keys and array lengths (nao_lola.md section 3).
COMMAND_LAYOUT: tuple[tuple[str, int], ...] = (
    ("Position", JOINT_COUNT),
    ("Stiffness", JOINT_COUNT),
    ("Chest", 3),
    ("LEar", 10),
    ("REar", 10),
    ("LEye", 24),
    ("REye", 24),
    ("LFoot", 3),
    ("RFoot", 3),
    ("Skull", 12),
    ("Sonar", 2),
)
#: The stand-in robot's RobotConfig: body ID, body version, head ID, head version (20 and 5
#: characters, as a V6's).
ROBOT_CONFIG = ("P0000000000000000000", "6.0.0", "P0000000000000000000", "6.0.0")
#: LEDs a command shows: dark, the chest green (a running motion program).
_LEDS = {"Chest": (0.0, 1.0, 0.0)}


class ProtocolError(ValueError):
    """A LoLA message that breaks the documented layout; the text names what."""


@dataclass(frozen=True)
class LolaState:
    """One state message. Joint arrays (25,) in LoLA order; see the module docstring."""

    stiffness: Array
    position: Array
    temperature: Array
    current: Array
    battery: Array  # charge 0..1, status, current A, temperature (B-Human's order)
    accelerometer: Array  # m/s², raw sign: about -9.81 in z when upright (nao_lola.md section 5)
    gyroscope: Array  # rad/s
    angles: Array  # torso roll (x), pitch (y), rad
    sonar: Array  # m
    fsr: Array  # kg, left FL FR RL RR, then right
    status: tuple[int, ...]  # temperature status per joint, 0..3
    touch: Array
    robot_config: tuple[str, ...]


@dataclass(frozen=True)
class LolaCommand:
    """The joint part of one command: positions (rad) and stiffnesses (0..1), LoLA order."""

    position: Array
    stiffness: Array


def _floats(values: ArrayLike, length: int, key: str) -> list[float]:
    array = np.asarray(values, dtype=float).ravel()
    if array.size != length:
        raise ProtocolError(f"{key} needs {length} values, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ProtocolError(f"{key} holds a non-finite value")
    # Python floats: msgpack packs them as float32 with use_single_float (numpy floats it cannot).
    return [float(v) for v in array]


def _pack(message: Mapping[str, object]) -> bytes:
    return msgpack.packb(message, use_single_float=True)


def encode_state(state: LolaState) -> bytes:
    """The 896 bytes of a state message."""
    values = {
        "Stiffness": state.stiffness,
        "Position": state.position,
        "Temperature": state.temperature,
        "Current": state.current,
        "Battery": state.battery,
        "Accelerometer": state.accelerometer,
        "Gyroscope": state.gyroscope,
        "Angles": state.angles,
        "Sonar": state.sonar,
        "FSR": state.fsr,
        "Touch": state.touch,
    }
    message: dict[str, object] = {}
    for key, length in STATE_LAYOUT:
        if key == "Status":
            status = [int(s) for s in state.status]
            if len(status) != length or not all(0 <= s <= 3 for s in status):
                raise ProtocolError(f"Status needs {length} integers 0..3, got {state.status}")
            message[key] = status
        elif key == "RobotConfig":
            message[key] = [str(s) for s in state.robot_config]
        else:
            message[key] = _floats(values[key], length, key)
    data = _pack(message)
    if len(data) != STATE_SIZE:
        raise ProtocolError(f"a state message is {STATE_SIZE} bytes, this one {len(data)}")
    return data


def encode_command(position: ArrayLike, stiffness: ArrayLike) -> bytes:
    """A command with every key: joints as given (LoLA order), LEDs as _LEDS, sonars on."""
    message: dict[str, object] = {}
    for key, length in COMMAND_LAYOUT:
        if key == "Position":
            message[key] = _floats(position, length, key)
        elif key == "Stiffness":
            values = _floats(stiffness, length, key)
            if not all(0.0 <= v <= 1.0 for v in values):
                raise ProtocolError("Stiffness values must lie in [0, 1]")
            message[key] = values
        elif key == "Sonar":
            message[key] = [True, True]
        else:
            message[key] = _floats(_LEDS.get(key, np.zeros(length)), length, key)
    return _pack(message)


def _unpack_map(data: bytes, what: str) -> dict[str, object]:
    try:
        message = msgpack.unpackb(data, raw=False, strict_map_key=True)
    except (ValueError, msgpack.ExtraData, msgpack.FormatError, msgpack.StackError) as error:
        raise ProtocolError(f"{what} is not one msgpack object: {error}") from error
    if not isinstance(message, dict):
        raise ProtocolError(f"{what} is a {type(message).__name__}, not a map")
    return message


def _array(message: Mapping[str, object], key: str, length: int, what: str) -> Sequence:
    if key not in message:
        raise ProtocolError(f"{what} has no key {key!r}")
    value = message[key]
    if not isinstance(value, list) or len(value) != length:
        size = len(value) if isinstance(value, list) else type(value).__name__
        raise ProtocolError(f"{what} key {key!r} must be an array of {length}, got {size}")
    return value


def _numbers(message: Mapping[str, object], key: str, length: int, what: str) -> Array:
    values = _array(message, key, length, what)
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        raise ProtocolError(f"{what} key {key!r} holds a value that is not a number")
    array = np.array(values, dtype=float)
    if not np.all(np.isfinite(array)):
        raise ProtocolError(f"{what} key {key!r} holds a non-finite number")
    return array


def decode_state(data: bytes) -> LolaState:
    """The state in ``data`` (one message); :class:`ProtocolError` if it breaks the layout."""
    message = _unpack_map(data, "the state")
    numbers = {
        key: _numbers(message, key, length, "the state")
        for key, length in STATE_LAYOUT
        if key not in ("Status", "RobotConfig")
    }
    status = _array(message, "Status", JOINT_COUNT, "the state")
    if not all(isinstance(s, int) and not isinstance(s, bool) for s in status):
        raise ProtocolError("the state key 'Status' holds a value that is not an integer")
    config = _array(message, "RobotConfig", 4, "the state")
    if not all(isinstance(c, str) for c in config):
        raise ProtocolError("the state key 'RobotConfig' holds a value that is not a string")
    return LolaState(
        stiffness=numbers["Stiffness"],
        position=numbers["Position"],
        temperature=numbers["Temperature"],
        current=numbers["Current"],
        battery=numbers["Battery"],
        accelerometer=numbers["Accelerometer"],
        gyroscope=numbers["Gyroscope"],
        angles=numbers["Angles"],
        sonar=numbers["Sonar"],
        fsr=numbers["FSR"],
        status=tuple(status),
        touch=numbers["Touch"],
        robot_config=tuple(config),
    )


def decode_command(message: Mapping[str, object]) -> LolaCommand:
    """The joint part of a command map (other keys may be absent, as clients omit some);
    :class:`ProtocolError` if ``Position`` or ``Stiffness`` breaks the layout."""
    position = _numbers(message, "Position", JOINT_COUNT, "the command")
    stiffness = _numbers(message, "Stiffness", JOINT_COUNT, "the command")
    if np.any((stiffness < 0.0) | (stiffness > 1.0)):
        raise ProtocolError("the command key 'Stiffness' holds a value outside [0, 1]")
    return LolaCommand(position, stiffness)


def to_lola_order(values: Mapping[str, float]) -> Array:
    """(25,) in LoLA order from values by joint name (RHipYawPitch has no slot)."""
    return np.array([values[name] for name in LOLA_JOINTS], dtype=float)


def from_lola_order(values: ArrayLike) -> dict[str, float]:
    """Values by joint name from a (25,) LoLA array, RHipYawPitch = LHipYawPitch (one motor)."""
    by_name = dict(zip(LOLA_JOINTS, (float(v) for v in np.asarray(values)), strict=True))
    by_name["RHipYawPitch"] = by_name["LHipYawPitch"]
    return by_name
