"""Node `lola_bridge`: executes a joint trajectory on a NAO V6 through LoLA, every 12 ms cycle.

The node is the LoLA client (``lola_socket``, a NAO's ``/tmp/robocup``): for every 896-byte state
LoLA sends it answers one command with the positions and stiffnesses of the 25 motors in LoLA's
joint order, the one HipYawPitch motor written once (``LHipYawPitch``, which the control law keeps
equal to RHipYawPitch). It publishes what the robot measures in the messages the simulator uses:
``/joint_states`` (26 joints, measured positions, RHipYawPitch = LHipYawPitch), ``/imu`` and
``/fsr/left|right`` (:mod:`dmp_kick.nodes.robot_sensors`), and announces its 12 ms control
period on ``/kick/control_period`` for the planner.

The control law is sim_bridge's, :class:`dmp_kick.core.kick_control.KickController`: a
``/kick/joint_trajectory`` is validated against the current command (refused if beyond position
or velocity limits, before anything moves), sampled on top of the held posture at each cycle's
instant, with the balance feedback on the support ankle from the torso's roll and pitch
(``Angles``). Time on the robot is LoLA's: the n-th cycle after the start is n * 12 ms into the
trajectory, whatever the wall clock did. ROS time (stamps, a trajectory's ``header.stamp``) is
the node clock at each state's arrival.

What the node adds for a real robot (msg_docs/lola_bridge.md has the rules and the status):

* Start-up, and every reconnection: the first command is the measured posture at the measured
  stiffness; the robot then moves in ``stand_time`` (slower if the velocity limits ask for it)
  to the ``initial_hold`` posture while the stiffness ramps to ``hold_stiffness``.
* Stiffness ramps linearly by 1 per ``stiffness_ramp_time``: up to ``kick_stiffness`` once a
  trajectory is accepted (the trajectory starts when the ramp is complete and its stamp has
  come), down to ``hold_stiffness`` when it is done.
* Safe hold: a missed state (none for ``state_timeout``), a malformed state (truncated or not
  the documented layout), a lost connection, or a fall (torso tilt beyond ``fall_tilt``) aborts
  the trajectory; the last command's positions hold and the stiffness ramps to
  ``hold_stiffness`` (after a fall: ``fallen_stiffness``). A malformed state or a lost
  connection also closes the socket (the stream has no framing to get back in step with); the
  node reconnects every ``reconnect_period`` and starts up again. A fall latches until then.
* A trajectory whose ``header.stamp`` is older than ``max_trajectory_age`` on arrival is stale
  and refused.
* Every command is finite, within the joint limits, and no position moves further than the
  joint's velocity limit allows in one cycle from the previous command.
"""

from __future__ import annotations

import math
import queue
import sys
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import WrenchStamped
from numpy.typing import NDArray
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Float64
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.core.kick_control import (
    BOUNDS,
    NAMES,
    NS_PER_S,
    Execution,
    KickController,
    initial_posture,
    scaled_bounds,
)
from dmp_kick.core.trajectory_follow import TrajectoryRefused
from dmp_kick.lola.connection import LinkClosed, LinkSilent, LolaConnection
from dmp_kick.lola.protocol import (
    LolaState,
    ProtocolError,
    decode_state,
    encode_command,
    from_lola_order,
    to_lola_order,
)
from dmp_kick.model.nao_table import LOLA_CYCLE, LOLA_JOINTS
from dmp_kick.model.servo import GRAVITY
from dmp_kick.nodes.bridge_common import (
    CONTROL_PERIOD_TOPIC,
    FEEDBACK_SPECS,
    Refusal,
    balance_gains,
    seconds_text,
    trajectory_values,
)
from dmp_kick.nodes.cdr import CdrError, TrajectoryArrays, decode_joint_trajectory
from dmp_kick.nodes.conversions import SUPPORT_FRAMES
from dmp_kick.nodes.fixed_cdr import joint_state_layout
from dmp_kick.nodes.parameters import ParameterError, ParameterSpec, ParameterTable, Rule
from dmp_kick.nodes.qos import LATCHED, NO_WRITER_EVENTS, RELIABLE_1000
from dmp_kick.nodes.robot_sensors import (
    FSR_TOPICS,
    IMU_TOPIC,
    fsr_message,
    imu_message,
    roll_pitch_matrix,
)
from dmp_kick.nodes.spin import run_node

Array = NDArray[np.float64]

SUPPORT_SIDES = {frame: side for side, frame in SUPPORT_FRAMES.items()} | {"": "none"}
CYCLE_NS = round(LOLA_CYCLE * NS_PER_S)
JOINT_STATE_LAYOUT = joint_state_layout(NAMES, positions_only=True)
#: Per LoLA joint: the largest move of one cycle at the joint's velocity limit, rad.
CYCLE_STEP = np.array([BOUNDS[n].velocity for n in LOLA_JOINTS]) * LOLA_CYCLE
LOLA_LOWER = np.array([BOUNDS[n].lower for n in LOLA_JOINTS])
LOLA_UPPER = np.array([BOUNDS[n].upper for n in LOLA_JOINTS])
#: The start-up motion moves no joint faster than this share of its velocity limit.
STAND_SPEED_SHARE = 0.25
STAND_NUMBER = 0  # the start-up motion's trajectory number (received trajectories count from 1)

PARAMETERS = ParameterTable(
    node="lola_bridge",
    specs=(
        ParameterSpec(
            "lola_socket",
            "/tmp/robocup",
            "LoLA's Unix socket (a NAO V6's is /tmp/robocup).",
            read_only=True,
        ),
        ParameterSpec(
            "state_timeout",
            0.05,
            "Wall seconds without a LoLA state after which the robot goes into the safe hold.",
            range=(0.015, 10.0),
        ),
        ParameterSpec(
            "reconnect_period",
            0.5,
            "Wall seconds between attempts to connect to LoLA.",
            range=(0.01, 60.0),
        ),
        ParameterSpec(
            "status_period",
            0.1,
            "Robot seconds between periodic /lola_bridge/status messages (events come at once).",
            range=(0.012, 10.0),
        ),
        ParameterSpec(
            "initial_hold",
            "kick_stance",
            "Posture the robot moves to after connecting: the kick stance, or the measured one.",
            choices=("kick_stance", "measured"),
            read_only=True,
        ),
        ParameterSpec(
            "stand_time",
            1.0,
            "Seconds of the move to the initial posture after connecting (longer if a joint"
            " would move faster than a quarter of its velocity limit).",
            range=(0.0, 30.0),
        ),
        ParameterSpec(
            "hold_stiffness",
            0.7,
            "Stiffness of every joint while holding (0: limp, 1: full).",
            range=(0.0, 1.0),
        ),
        ParameterSpec(
            "kick_stiffness",
            1.0,
            "Stiffness of every joint while a trajectory executes.",
            range=(0.0, 1.0),
        ),
        ParameterSpec(
            "fallen_stiffness",
            0.1,
            "Stiffness of every joint after a detected fall.",
            range=(0.0, 1.0),
        ),
        ParameterSpec(
            "stiffness_ramp_time",
            0.2,
            "Seconds a stiffness takes to change by 1 (ramps before and after a trajectory).",
            range=(0.012, 5.0),
        ),
        ParameterSpec(
            "fall_tilt",
            0.5,
            "Torso tilt from upright (from LoLA's Angles) beyond which the robot has fallen, rad.",
            range=(0.05, 1.5),
        ),
        ParameterSpec(
            "max_trajectory_age",
            0.2,
            "A trajectory whose header.stamp is older than this when it arrives is stale and"
            " refused, s.",
            range=(0.0, 10.0),
        ),
        ParameterSpec(
            "velocity_limit_factor",
            1.0,
            "A trajectory may move a joint at up to this multiple of its velocity limit (the V6"
            " datasheet no-load speed); faster trajectories are refused.",
            range=(0.1, 1.0),
        ),
        *FEEDBACK_SPECS,
    ),
    rules=(
        Rule(
            ("hold_stiffness", "kick_stiffness"),
            lambda hold, kick: hold <= kick,
            "hold_stiffness must not exceed kick_stiffness",
        ),
    ),
)


@dataclass
class Inbound:
    """A trajectory as it arrived: its number, the ROS time of arrival, its arrays or why not."""

    number: int
    arrival_ns: int
    message: TrajectoryArrays | None
    problem: str = ""


class LolaBridge(Node):
    """The LoLA client; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("lola_bridge", **kwargs)
        self._params = PARAMETERS.declare(self)
        self._joints = self.create_publisher(
            JointState, "/joint_states", RELIABLE_1000, event_callbacks=NO_WRITER_EVENTS
        )
        self._imu = self.create_publisher(
            Imu, IMU_TOPIC, RELIABLE_1000, event_callbacks=NO_WRITER_EVENTS
        )
        self._fsr = {
            side: self.create_publisher(
                WrenchStamped, topic, RELIABLE_1000, event_callbacks=NO_WRITER_EVENTS
            )
            for side, topic in FSR_TOPICS.items()
        }
        self._status = self.create_publisher(DiagnosticStatus, "~/status", RELIABLE_1000)
        self.create_publisher(Float64, CONTROL_PERIOD_TOPIC, LATCHED).publish(
            Float64(data=LOLA_CYCLE)
        )
        self.create_subscription(
            JointTrajectory, "/kick/joint_trajectory", self._on_trajectory, LATCHED, raw=True
        )
        # Everything below belongs to the LoLA thread, which alone runs the control law.
        self._control = KickController(LOLA_CYCLE)
        self._inbox: queue.SimpleQueue[Inbound] = queue.SimpleQueue()
        self._received = 0
        self._connections = 0
        self._robot_ns = 0  # LoLA time: cycles served since start-up, ns
        self._ros_ns = 0  # node clock at the latest state
        self._stiffness = np.zeros(len(LOLA_JOINTS))  # last commanded
        self._stiffness_target = 0.0
        self._sent: Array | None = None  # last commanded positions (LoLA order)
        self._rate_limited = 0  # commands whose step the per-cycle speed limit cut, last period
        self._fallen = False
        self._state = "disconnected"
        self._fault = ""
        self._level = DiagnosticStatus.WARN
        self._message = "not connected to LoLA yet"
        self._about: Execution | Refusal | None = None
        self._next_status_ns = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="lola", daemon=True)
        self._thread.start()

    def destroy_node(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5.0)
        super().destroy_node()

    # --- ROS side (executor thread) ---------------------------------------------------------

    def _on_trajectory(self, data: bytes) -> None:
        self._received += 1
        arrival = self.get_clock().now().nanoseconds
        try:
            self._inbox.put(Inbound(self._received, arrival, decode_joint_trajectory(data)))
        except CdrError as error:
            problem = f"not a trajectory_msgs/JointTrajectory: {error}"
            self._inbox.put(Inbound(self._received, arrival, None, problem))

    # --- LoLA side (the LoLA thread) ----------------------------------------------------------

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                connection = LolaConnection(self._params.get("lola_socket", str))
            except OSError as error:
                text = f"cannot connect to LoLA at {self._params['lola_socket']}: {error}"
                if self._message != text:
                    self._set("disconnected", DiagnosticStatus.WARN, text, log=True)
                self._stop.wait(self._params.get("reconnect_period", float))
                continue
            self._connections += 1
            try:
                self._serve(connection)
            except LinkClosed as error:
                self._safe_hold("disconnected", str(error))
            finally:
                connection.close()
            if not self._stop.is_set():
                self._set("disconnected", DiagnosticStatus.WARN, self._message)
                self._stop.wait(self._params.get("reconnect_period", float))

    def _serve(self, connection: LolaConnection) -> None:
        first = True
        while not self._stop.is_set():
            timeout = self._params.get("state_timeout", float)
            try:
                data = connection.receive(timeout)
            except LinkSilent as error:
                self._safe_hold("missed_state", str(error))
                continue
            try:
                state = decode_state(data)
            except ProtocolError as error:
                raise LinkClosed(f"a malformed LoLA state ({error}): reconnecting") from error
            self._robot_ns += CYCLE_NS
            self._ros_ns = self.get_clock().now().nanoseconds
            if first:
                self._start_up(state)
                first = False
            connection.send(self._answer(state))
            self._publish_sensors(state)

    def _start_up(self, state: LolaState) -> None:
        """First state of a connection: hold what is measured, then move to the initial hold."""
        measured = from_lola_order(state.position)
        self._control.begin(np.array([measured[n] for n in NAMES]))
        self._sent = to_lola_order(dict(zip(NAMES, self._control.hold, strict=True)))
        self._stiffness = np.clip(state.stiffness, 0.0, 1.0)
        self._stiffness_target = self._params.get("hold_stiffness", float)
        self._fallen = False
        target = initial_posture(self._params.get("initial_hold", str), measured)
        start = self._control.hold
        share = np.array([BOUNDS[n].velocity for n in NAMES]) * STAND_SPEED_SHARE
        duration = max(
            self._params.get("stand_time", float), float(np.max(np.abs(target - start) / share))
        )
        duration = max(duration, LOLA_CYCLE)
        self._control.accept(
            STAND_NUMBER,
            self._ros_ns,
            "none",
            NAMES,
            [0.0, duration],
            [start.tolist(), target.tolist()],
            [[], []],
            scaled_bounds(1.0),
            balance_gains(self._params),
        )
        self._control.start(self._robot_ns)
        self._about = None
        self._set(
            "standing",
            DiagnosticStatus.OK,
            f"connected to LoLA (connection {self._connections}): moving to the"
            f" {self._params['initial_hold']} posture in {duration:.2f} s",
            log=True,
        )

    def _answer(self, state: LolaState) -> bytes:
        """The command for this cycle (control law, stiffness ramp, the per-cycle guard)."""
        measured = from_lola_order(state.position)
        roll, pitch = (float(a) for a in state.angles)
        tilt = math.acos(math.cos(roll) * math.cos(pitch))  # of the torso's up axis, rad
        if not self._fallen and tilt > self._params.get("fall_tilt", float):
            self._fallen = True
            self._safe_hold("fall", f"the torso leans {math.degrees(tilt):.1f} deg: fallen")
        self._take_trajectories()
        execution = self._control.execution
        if execution is not None and execution.start_ns is None and self._may_start(execution):
            self._control.start(self._robot_ns)
            self._report_event(f"trajectory {execution.number} starts at {self._stamp_text()} s")
        torso = (
            roll_pitch_matrix(roll, pitch) if self._control.needs_torso(self._robot_ns) else None
        )
        command, finished = self._control.step(self._robot_ns, measured, torso)
        if finished is not None:
            self._finished(finished)
        positions = self._guarded(to_lola_order(dict(zip(NAMES, command, strict=True))))
        self._ramp_stiffness()
        if self._robot_ns >= self._next_status_ns:
            self._report()
            self._control.period_error(reset=True)
            self._rate_limited = 0
            self._next_status_ns = self._robot_ns + round(
                self._params.get("status_period", float) * NS_PER_S
            )
        return encode_command(positions, self._stiffness)

    def _guarded(self, positions: Array) -> Array:
        """Finite, within the limits, and no further from the last command than one cycle at
        each joint's velocity limit allows."""
        assert self._sent is not None
        positions = np.where(np.isfinite(positions), positions, self._sent)
        limited = np.clip(positions, self._sent - CYCLE_STEP, self._sent + CYCLE_STEP)
        if np.any(limited != positions):
            self._rate_limited += 1
        self._sent = np.clip(limited, LOLA_LOWER, LOLA_UPPER)
        return self._sent

    def _ramp_stiffness(self) -> None:
        step = LOLA_CYCLE / self._params.get("stiffness_ramp_time", float)
        target = np.full(len(LOLA_JOINTS), self._stiffness_target)
        self._stiffness = np.clip(target, self._stiffness - step, self._stiffness + step)

    def _ramped(self) -> bool:
        return bool(np.all(self._stiffness == self._stiffness_target))

    def _may_start(self, execution: Execution) -> bool:
        return self._ramped() and self._ros_ns >= execution.header_ns

    def _take_trajectories(self) -> None:
        while True:
            try:
                inbound = self._inbox.get_nowait()
            except queue.Empty:
                return
            self._accept(inbound)

    def _accept(self, inbound: Inbound) -> None:
        number, message = inbound.number, inbound.message
        if message is None:
            self._refuse(number, 0, inbound.problem)
            return
        header_ns = message.stamp_ns
        age = (inbound.arrival_ns - header_ns) / NS_PER_S
        if self._fallen:
            self._refuse(number, header_ns, "the robot has fallen (safe hold until reconnected)")
            return
        execution = self._control.execution
        if execution is not None and execution.number == STAND_NUMBER:
            self._refuse(number, header_ns, "the robot is still moving to its initial posture")
            return
        if age > (limit := self._params.get("max_trajectory_age", float)):
            self._refuse(
                number,
                header_ns,
                f"stale: its stamp is {age:.3f} s old on arrival (limit {limit} s)",
            )
            return
        support = SUPPORT_SIDES.get(message.frame_id)
        if support is None:
            self._refuse(
                number,
                header_ns,
                f"header.frame_id '{message.frame_id}' is not a support sole frame"
                " (l_sole, r_sole, or empty for no balance feedback)",
            )
            return
        try:
            execution = self._control.accept(
                number,
                header_ns,
                support,
                list(message.joint_names),
                (message.times_ns / NS_PER_S).tolist(),
                message.positions,
                message.velocities,
                scaled_bounds(self._params.get("velocity_limit_factor", float)),
                balance_gains(self._params),
                now_ns=self._robot_ns,
            )
        except TrajectoryRefused as error:
            self._refuse(number, header_ns, str(error))
            return
        self._stiffness_target = self._params.get("kick_stiffness", float)
        self._about = execution
        trajectory = execution.trajectory
        text = (
            f"trajectory {number} accepted: {len(trajectory.joint_names)} joints,"
            f" {trajectory.duration:.3f} s, support {support}; stiffness ramps to"
            f" {self._stiffness_target:g} first"
        )
        if trajectory.clamps:
            text += f"; clamped: {execution.clamped}"
        level = DiagnosticStatus.WARN if trajectory.clamps else DiagnosticStatus.OK
        self._set("executing", level, text, log=True)

    def _refuse(self, number: int, header_ns: int, reason: str) -> None:
        text = f"trajectory {number} refused: {reason}"
        self.get_logger().error(text)
        refusal = Refusal(number, header_ns)
        self._report(state="refused", level=DiagnosticStatus.ERROR, message=text, about=refusal)
        if self._control.execution is None:
            self._state, self._level, self._message = "refused", DiagnosticStatus.ERROR, text
            self._about = refusal

    def _finished(self, execution: Execution) -> None:
        self._stiffness_target = self._params.get("hold_stiffness", float)
        if execution.number == STAND_NUMBER:
            self._set("idle", DiagnosticStatus.OK, "holding the initial posture", log=True)
            return
        worst = int(np.argmax(execution.tracking))
        self._set(
            "done",
            DiagnosticStatus.OK,
            f"trajectory {execution.number} done; largest tracking error"
            f" {execution.tracking[worst]:.4f} rad ({NAMES[worst]}); stiffness ramps to"
            f" {self._stiffness_target:g}",
            log=True,
        )

    def _safe_hold(self, fault: str, reason: str) -> None:
        """Abort any trajectory; positions hold, the stiffness ramps to the hold's."""
        aborted = self._control.abort()
        self._stiffness_target = self._params.get(
            "fallen_stiffness" if self._fallen else "hold_stiffness", float
        )
        self._fault = fault
        text = f"safe hold ({fault}): {reason}"
        if aborted is not None and aborted.number != STAND_NUMBER:
            text += f"; trajectory {aborted.number} aborted"
            self._about = aborted
        self._set("safe_hold", DiagnosticStatus.ERROR, text, log=True)

    def _publish_sensors(self, state: LolaState) -> None:
        stamp = self._ros_ns
        measured = from_lola_order(state.position)
        self._joints.publish(
            JOINT_STATE_LAYOUT.encode([measured[n] for n in NAMES], stamp_ns=stamp)
        )
        roll, pitch = (float(a) for a in state.angles)
        # LoLA's raw accelerometer has the opposite sign of the specific force (nao_lola.md 5).
        self._imu.publish(imu_message(stamp, roll, pitch, state.gyroscope, -state.accelerometer))
        for side, forces in (("left", state.fsr[:4]), ("right", state.fsr[4:])):
            self._fsr[side].publish(fsr_message(stamp, side, forces * GRAVITY))

    # --- status ---------------------------------------------------------------------------

    def _stamp_text(self) -> str:
        return seconds_text(self._ros_ns)

    def _set(self, state: str, level: bytes, message: str, log: bool = False) -> None:
        self._state, self._level, self._message = state, level, message
        if state != "safe_hold" and state != "disconnected":
            self._fault = ""
        if log:
            if level == DiagnosticStatus.OK:
                self.get_logger().info(message)
            else:
                self.get_logger().warning(message)
        self._report()

    def _report_event(self, message: str) -> None:
        self._message = message
        self.get_logger().info(message)
        self._report()

    def _report(
        self,
        state: str | None = None,
        level: bytes | None = None,
        message: str | None = None,
        about: Execution | Refusal | None = None,
    ) -> None:
        values = {
            "state": state or self._state,
            "fault": self._fault,
            "connections": str(self._connections),
            "ros_time": seconds_text(self._ros_ns),
            "robot_time": seconds_text(self._robot_ns),
            "stiffness": f"{float(np.max(self._stiffness, initial=0.0)):.3g}",
            "stiffness_target": f"{self._stiffness_target:.3g}",
            "rate_limited": str(self._rate_limited),
            "tracking_error_period": f"{self._control.period_error():.6g}",
        } | trajectory_values(about or self._about)
        self._status.publish(
            DiagnosticStatus(
                level=self._level if level is None else level,
                name=self.get_fully_qualified_name(),
                message=self._message if message is None else message,
                hardware_id="lola",
                values=[KeyValue(key=k, value=v) for k, v in values.items()],
            )
        )


def main(args: list[str] | None = None) -> int:
    return run_node("lola_bridge", LolaBridge, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
