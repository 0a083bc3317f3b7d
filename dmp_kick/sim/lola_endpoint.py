"""A LoLA endpoint served by the MuJoCo NAO (no ROS): the robot's socket protocol, byte for byte.

:class:`LolaEndpoint` listens on a Unix stream socket (``/tmp/robocup`` on a robot) and runs the
world in LoLA's 12 ms cycles (:data:`~dmp_kick.model.nao_table.LOLA_CYCLE`, 6 physics steps of
2 ms). Every cycle it sends the connected client one 896-byte state
(:func:`~dmp_kick.lola.protocol.encode_state`) measured from the world, then takes the client's
command and simulates the cycle under it:

* ``Position`` and ``Stiffness`` per joint, LoLA order; ``LHipYawPitch`` drives the one hip
  yaw-pitch motor. A stiffness scales the servo's gains (:meth:`NaoWorld.set_stiffness`): 1 is the
  model's servo, 0 a limp joint. Targets beyond a joint limit are clamped by the servo's range.
  Other keys (LEDs, sonars) are read and ignored; a client may omit them.
* No command in time: the previous targets and stiffnesses hold. What the real LoLA does then is
  not documented (nao_lola.md, "Not found"); holding is the stand-in's choice. A map whose
  ``Position`` or ``Stiffness`` breaks the layout is rejected (logged) the same way, and still
  answers its cycle in lock-step. Bytes that do not parse as msgpack put the stream out of step:
  the client is disconnected.
* Pacing: ``speed`` cycles per 12 ms of wall time (1: real time, the robot's; 0: unpaced). A
  command counts for the cycle if it arrives before the next cycle is due, so on a busy machine a
  late client misses cycles as it would on the robot. ``lockstep`` instead waits for each command
  (no cycle without one, and no time passes without a client): a run is then reproducible.
* One client at a time: a second connection is closed at once (LoLA has one client, nao_lola.md
  section 1). The world runs on between clients with the last command, except in lock-step.

State values the model has no physics for are constants: temperature 35 °C, current 0 A, all
statuses 0 (normal), battery full (charge 1.0, status 0, current 0 A, 30 °C), sonars 2.55 m (no
echo), touch 0. ``Accelerometer`` carries the raw sign (about -9.81 in z when upright: B-Human and
HULKs both negate LoLA's reading, nao_lola.md section 5), ``Gyroscope`` the torso rates,
``Angles`` the torso's roll and pitch (ZYX Euler angles), ``FSR`` the sensors' forces in kg (the
unit B-Human and the nao_lola docs give).
"""

from __future__ import annotations

import contextlib
import logging
import os
import select
import socket
import threading
import time
from collections.abc import Callable
from typing import Any

import msgpack
import numpy as np

from dmp_kick.lola.protocol import (
    ROBOT_CONFIG,
    LolaCommand,
    LolaState,
    ProtocolError,
    decode_command,
    encode_state,
    from_lola_order,
    to_lola_order,
)
from dmp_kick.model.nao_table import COUPLED_JOINTS, LOLA_CYCLE, LOLA_JOINTS
from dmp_kick.model.servo import GRAVITY
from dmp_kick.sim.world import NaoWorld

_TEMPERATURE = 35.0  # °C
_BATTERY = (1.0, 0.0, 0.0, 30.0)  # charge, status, current A, temperature °C
_SONAR_NO_ECHO = 2.55  # m
_IDLE_WAIT = 0.05  # s, wall: how often the loop looks for a client when it has none


def world_state(world: NaoWorld) -> LolaState:
    """The LoLA state of the world now (see the module docstring for the constants)."""
    imu = world.imu()
    stiffness = world.stiffness()
    positions = world.joint_positions()
    fsr = np.concatenate([world.fsr("left"), world.fsr("right")]) / GRAVITY
    return LolaState(
        stiffness=to_lola_order(stiffness),
        position=to_lola_order(positions),
        temperature=np.full(len(LOLA_JOINTS), _TEMPERATURE),
        current=np.zeros(len(LOLA_JOINTS)),
        battery=np.array(_BATTERY),
        accelerometer=-imu.linear_acceleration,
        gyroscope=imu.angular_velocity,
        angles=np.array([imu.roll, imu.pitch]),
        sonar=np.full(2, _SONAR_NO_ECHO),
        fsr=fsr,
        status=(0,) * len(LOLA_JOINTS),
        touch=np.zeros(14),
        robot_config=ROBOT_CONFIG,
    )


def apply_command(world: NaoWorld, command: LolaCommand) -> None:
    """Positions and stiffnesses of a command on the world's servos."""
    targets = from_lola_order(command.position)
    stiffness = from_lola_order(command.stiffness)
    for follower in COUPLED_JOINTS:
        del targets[follower], stiffness[follower]
    world.set_targets(targets)
    world.set_stiffness(stiffness)


class LolaEndpoint:
    """The world behind a LoLA socket; see the module docstring.

    ``lock`` guards the world: the loop holds it while it measures and steps, so that another
    thread (a ROS node resetting the robot) may use the world between cycles. ``on_cycle`` is
    called after every simulated cycle, with the lock held. ``logger``: anything with ``info``,
    ``warning`` and ``error`` methods taking a string (a Python or an rclpy logger).
    """

    def __init__(
        self,
        world: NaoWorld,
        path: str,
        speed: float = 1.0,
        lockstep: bool = False,
        lock: threading.Lock | None = None,
        on_cycle: Callable[[], None] | None = None,
        logger: Any = None,
    ) -> None:
        if world.control_period != LOLA_CYCLE:
            raise ValueError(f"a LoLA world runs {LOLA_CYCLE} s cycles, not {world.control_period}")
        if speed < 0.0 or (speed == 0.0 and not lockstep):
            raise ValueError("speed must be > 0, or 0 (unpaced) with lockstep")
        self.world = world
        self.path = path
        self.speed = speed
        self.lockstep = lockstep
        self.lock = lock or threading.Lock()
        self._on_cycle = on_cycle
        self._log = logger or logging.getLogger("dmp_kick.lola_endpoint")
        self.cycles = 0
        self.clients = 0  # connections served so far
        self.missed = 0  # cycles without a command from a connected client
        self.rejected = 0  # commands refused for their layout
        self._client: socket.socket | None = None
        self._unpacker = msgpack.Unpacker(raw=False)
        self._listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        with contextlib.suppress(FileNotFoundError):
            os.unlink(path)  # a socket file left by an earlier run
        self._listener.bind(path)
        self._listener.listen(2)
        self._listener.setblocking(False)

    def run(self, stop: threading.Event) -> None:
        """Serve cycles until ``stop`` is set; then close the sockets and remove the file."""
        due = time.monotonic()
        try:
            while not stop.is_set():
                self._accept()
                if self._client is None and self.lockstep:
                    select.select([self._listener], [], [], _IDLE_WAIT)
                    due = time.monotonic()
                    continue
                with self.lock:
                    state = encode_state(world_state(self.world))
                self._send(state)
                if self.speed > 0.0:
                    due += LOLA_CYCLE / self.speed
                command = self._command(None if self.lockstep else due, stop)
                with self.lock:
                    if command is not None:
                        apply_command(self.world, command)
                    self.world.step()
                    self.cycles += 1
                    if self._on_cycle is not None:
                        self._on_cycle()
                if self.speed > 0.0:
                    late = time.monotonic() - due
                    if late < 0.0:
                        time.sleep(-late)
                    elif late > LOLA_CYCLE:
                        due = time.monotonic()  # fell behind: do not try to catch up
        finally:
            self._drop_client("the endpoint stops")
            self._listener.close()
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self.path)

    def _accept(self) -> None:
        while True:
            try:
                connection, _ = self._listener.accept()
            except BlockingIOError:
                return
            if self._client is not None:
                self._log.warning("a second LoLA client was refused: one client at a time")
                connection.close()
                continue
            connection.setblocking(True)
            self._client = connection
            self._unpacker = msgpack.Unpacker(raw=False)
            self.clients += 1
            self._log.info(f"LoLA client {self.clients} connected")

    def _send(self, state: bytes) -> None:
        if self._client is None:
            return
        try:
            self._client.sendall(state)
        except OSError as error:
            self._drop_client(f"sending failed: {error}")

    def _drop_client(self, why: str) -> None:
        if self._client is not None:
            self._log.info(f"LoLA client {self.clients} disconnected: {why}")
            self._client.close()
            self._client = None

    def _command(self, deadline: float | None, stop: threading.Event) -> LolaCommand | None:
        """The client's command for this cycle (the last complete map if it sent several),
        waiting until ``deadline`` (monotonic s), or, with None, until one comes."""
        while self._client is not None and not stop.is_set():
            answered, command = self._parsed()
            if answered:
                return command  # None for a rejected one: it answers the cycle all the same
            if self._client is None:
                return None
            wait = _IDLE_WAIT if deadline is None else deadline - time.monotonic()
            if wait <= 0.0:
                self.missed += 1
                return None
            readable, _, _ = select.select([self._client], [], [], wait)
            if not readable:
                continue
            try:
                data = self._client.recv(65536)
            except OSError as error:
                self._drop_client(f"receiving failed: {error}")
                return None
            if not data:
                self._drop_client("the client closed the connection")
                return None
            self._unpacker.feed(data)
        return None

    def _parsed(self) -> tuple[bool, LolaCommand | None]:
        """Whether a joint command came among the complete maps received so far, and the last
        valid one (None: all were rejected)."""
        answered, command = False, None
        try:
            for message in self._unpacker:
                if not isinstance(message, dict):
                    answered = True
                    self.rejected += 1
                    kind = type(message).__name__
                    self._log.error(f"LoLA command rejected: a {kind}, not a map")
                    continue
                if "Position" not in message and "Stiffness" not in message:
                    continue  # LEDs or sonars alone (rUNSWift sends its sonars in a second map)
                answered = True
                try:
                    command = decode_command(message)
                except ProtocolError as error:
                    self.rejected += 1
                    self._log.error(f"LoLA command rejected, previous targets kept: {error}")
        except (ValueError, msgpack.ExtraData, msgpack.FormatError, msgpack.StackError) as error:
            self._drop_client(f"bytes that are not msgpack ({error})")
        return answered, command
