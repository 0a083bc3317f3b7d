"""The LoLA layout as shared/reference/nao_lola.md documents it, written out here on purpose (not
imported from dmp_kick), with an independent reader of msgpack's bytes and test-side sockets: a
fake robot that serves states packed by ``msgpack`` directly, and a proxy that injects faults."""

from __future__ import annotations

import contextlib
import os
import select
import socket
import threading
from collections.abc import Iterator

import msgpack

#: nao_lola.md section 4.
JOINT_ORDER = (
    "HeadYaw",
    "HeadPitch",
    "LShoulderPitch",
    "LShoulderRoll",
    "LElbowYaw",
    "LElbowRoll",
    "LWristYaw",
    "LHipYawPitch",
    "LHipRoll",
    "LHipPitch",
    "LKneePitch",
    "LAnklePitch",
    "LAnkleRoll",
    "RHipRoll",
    "RHipPitch",
    "RKneePitch",
    "RAnklePitch",
    "RAnkleRoll",
    "RShoulderPitch",
    "RShoulderRoll",
    "RElbowYaw",
    "RElbowRoll",
    "RWristYaw",
    "LHand",
    "RHand",
)
#: nao_lola.md section 2: key -> array length.
STATE_LENGTHS = {
    "Stiffness": 25,
    "Position": 25,
    "Temperature": 25,
    "Current": 25,
    "Battery": 4,
    "Accelerometer": 3,
    "Gyroscope": 3,
    "Angles": 2,
    "Sonar": 2,
    "FSR": 8,
    "Status": 25,
    "Touch": 14,
    "RobotConfig": 4,
}
#: nao_lola.md section 3.
COMMAND_LENGTHS = {
    "Position": 25,
    "Stiffness": 25,
    "Chest": 3,
    "LEar": 10,
    "REar": 10,
    "LEye": 24,
    "REye": 24,
    "LFoot": 3,
    "RFoot": 3,
    "Skull": 12,
    "Sonar": 2,
}
STATE_SIZE = 896


def element_kinds(data: bytes) -> dict[str, list[str]]:
    """Per key of a top-level map of arrays, the msgpack kind of every element ('float32',
    'float64', 'fixint', 'str', 'bool'), read from the bytes themselves."""
    position = 0

    def byte() -> int:
        nonlocal position
        position += 1
        return data[position - 1]

    def take(count: int) -> bytes:
        nonlocal position
        position += count
        return data[position - count : position]

    def string(marker: int) -> str:
        if 0xA0 <= marker <= 0xBF:
            return take(marker & 0x1F).decode()
        if marker == 0xD9:
            return take(byte()).decode()
        raise AssertionError(f"not a string marker: {marker:#x}")

    marker = byte()
    assert 0x80 <= marker <= 0x8F, f"not a fixmap: {marker:#x}"
    kinds: dict[str, list[str]] = {}
    for _ in range(marker & 0x0F):
        key = string(byte())
        head = byte()
        if 0x90 <= head <= 0x9F:
            count = head & 0x0F
        elif head == 0xDC:
            count = int.from_bytes(take(2), "big")
        else:
            raise AssertionError(f"{key}: not an array marker {head:#x}")
        elements = []
        for _ in range(count):
            kind = byte()
            if kind == 0xCA:
                take(4)
                elements.append("float32")
            elif kind == 0xCB:
                take(8)
                elements.append("float64")
            elif kind <= 0x7F:
                elements.append("fixint")
            elif kind in (0xC2, 0xC3):
                elements.append("bool")
            else:
                string(kind)
                elements.append("str")
        kinds[key] = elements
    assert position == len(data), f"{len(data) - position} bytes after the map"
    return kinds


def state_bytes(positions: dict[str, float], angles=(0.0, 0.0), stiffness: float = 1.0) -> bytes:
    """A documented state message packed by msgpack alone (upright: raw accelerometer z -9.81)."""
    message = {
        "Stiffness": [float(stiffness)] * 25,
        "Position": [float(positions[name]) for name in JOINT_ORDER],
        "Temperature": [35.0] * 25,
        "Current": [0.0] * 25,
        "Battery": [1.0, 0.0, 0.0, 30.0],
        "Accelerometer": [0.0, 0.0, -9.81],
        "Gyroscope": [0.0, 0.0, 0.0],
        "Angles": [float(a) for a in angles],
        "Sonar": [2.55, 2.55],
        "FSR": [0.7] * 8,
        "Status": [0] * 25,
        "Touch": [0.0] * 14,
        "RobotConfig": ["P0000000000000000000", "6.0.0", "P0000000000000000000", "6.0.0"],
    }
    data = msgpack.packb(message, use_single_float=True)
    assert len(data) == STATE_SIZE
    return data


class FakeLola:
    """A LoLA server that sends the states the test gives it and collects the client's bytes."""

    def __init__(self, path: str) -> None:
        self.path = path
        self._listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._listener.bind(path)
        self._listener.listen(1)
        self.client: socket.socket | None = None
        self.unpacker = msgpack.Unpacker(raw=False)
        self.raw = bytearray()

    def accept(self, timeout: float) -> None:
        self._listener.settimeout(timeout)
        self.client, _ = self._listener.accept()

    def exchange(self, state: bytes, timeout: float = 5.0) -> dict:
        """Send one state, return the next command map the client answers."""
        assert self.client is not None
        self.client.sendall(state)
        self.client.settimeout(timeout)
        while True:
            for message in self.unpacker:
                return message
            chunk = self.client.recv(65536)
            assert chunk, "the client closed the connection"
            self.raw += chunk
            self.unpacker.feed(chunk)

    def close(self) -> None:
        if self.client is not None:
            self.client.close()
        self._listener.close()
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.path)


class FaultProxy:
    """Between a LoLA client (listening on ``path``) and an endpoint (at ``upstream``): forwards
    both ways until told to inject a fault into the states it passes on.

    Faults: ``stall`` (hold states back until ``resume()``), ``truncate`` (pass the first 500
    bytes of the next state, then hold the rest back), ``garbage`` (replace the next state by
    896 bytes that are no msgpack map), ``disconnect`` (close both connections and refuse new
    ones until ``resume()``).
    """

    def __init__(self, path: str, upstream: str) -> None:
        self.path = path
        self.upstream = upstream
        self.fault: str | None = None
        self.accepted = 0
        #: (connection number, Position, Stiffness) of every command the client sent.
        self.commands: list[tuple[int, list[float], list[float]]] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def inject(self, fault: str) -> None:
        assert fault in ("stall", "truncate", "garbage", "disconnect")
        self.fault = fault

    def resume(self) -> None:
        self.fault = None

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)

    def _listen(self) -> socket.socket:
        listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        listener.bind(self.path)
        listener.listen(1)
        return listener

    def _unlisten(self, listener: socket.socket) -> None:
        listener.close()
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self.path)

    def _run(self) -> None:
        listener: socket.socket | None = self._listen()
        while not self._stop.is_set():
            if self.fault == "disconnect":
                # The endpoint is gone: its socket file too, so connecting fails until resume().
                if listener is not None:
                    self._unlisten(listener)
                    listener = None
                self._stop.wait(0.01)
                continue
            if listener is None:
                listener = self._listen()
            readable, _, _ = select.select([listener], [], [], 0.05)
            if not readable:
                continue
            client, _ = listener.accept()
            self.accepted += 1
            with self._pair(client) as (bridge, robot):
                self._forward(bridge, robot)
        if listener is not None:
            self._unlisten(listener)

    @contextlib.contextmanager
    def _pair(self, client: socket.socket) -> Iterator[tuple[socket.socket, socket.socket]]:
        robot = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        robot.connect(self.upstream)
        try:
            yield client, robot
        finally:
            client.close()
            robot.close()

    def _forward(self, bridge: socket.socket, robot: socket.socket) -> None:
        pending = b""  # state bytes from the robot not passed on yet
        unpacker = msgpack.Unpacker(raw=False)
        while not self._stop.is_set():
            if self.fault == "disconnect":
                return
            readable, _, _ = select.select([bridge, robot], [], [], 0.01)
            if bridge in readable:
                data = bridge.recv(65536)
                if not data:
                    return
                robot.sendall(data)
                unpacker.feed(data)
                for command in unpacker:
                    self.commands.append((self.accepted, command["Position"], command["Stiffness"]))
            if robot in readable:
                data = robot.recv(65536)
                if not data:
                    return
                pending += data
            while len(pending) >= STATE_SIZE and self.fault != "stall":
                state, pending = pending[:STATE_SIZE], pending[STATE_SIZE:]
                if self.fault == "truncate":
                    bridge.sendall(state[:500])
                    self.fault = "stall"
                elif self.fault == "garbage":
                    bridge.sendall(bytes([0xC1]) * STATE_SIZE)  # 0xc1: never used by msgpack
                    self.fault = None
                else:
                    bridge.sendall(state)
