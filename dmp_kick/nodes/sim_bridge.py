"""Node `sim_bridge`: executes a joint trajectory on the robot, in the simulator's time.

For every ``/joint_states`` message stamped t the node publishes one ``/joint_commands`` message
stamped t with all 26 joints: that answer is what lets the lock-step simulation advance. A state
stamped like the previous one (the simulator republishing while it waits) gets the same command
again, unchanged.

* Holding (no trajectory running): the last command, unchanged; before the first trajectory the
  kick stance (``initial_hold`` = kick_stance) or the first measured posture (``measured``).
* Executing a ``/kick/joint_trajectory``: the control law of
  :class:`dmp_kick.core.kick_control.KickController` (shared with ``lola_bridge``): the trajectory
  sampled at t - t_start on top of the held posture (joints it does not list keep their command),
  plus the balance feedback of :mod:`dmp_kick.core.balance` on the support ankle, clamped to the
  joint limits. t_start is the
  stamp of the first state after the trajectory arrived, or its ``header.stamp`` if that is
  later (a future stamp schedules the start; until then the posture holds). The support side is
  ``header.frame_id``: ``l_sole`` or ``r_sole``, the support sole frame of the plan; an empty
  frame means no support foot, no feedback. The feedback needs the torso pose of the same
  instant, so while executing the command for t waits for ``/sim/torso_pose`` stamped t.
  Feedback gains apply from the next trajectory on.
* Validation (:mod:`dmp_kick.core.trajectory_follow`): NaN, unknown or repeated joint names, no
  points, times that do not increase, velocities beyond ``velocity_limit_factor`` times the
  limits, another frame_id -> refused, nothing executed, the posture keeps holding. Positions
  beyond a joint limit -> clamped and reported. A trajectory arriving while one is executing (or
  scheduled) is refused.
* Once t - t_start reaches the last point the trajectory is done and its last command holds.
* No ``/joint_states`` for ``state_timeout`` wall seconds while executing: the last command,
  which was valid, holds (nothing is published without a state) and a WARN status says so. If
  the next state is the very next control period (lock-step: the simulation waited too), the
  trajectory goes on, so a stall under CPU load changes nothing in a lock-step run; if sim time
  passed meanwhile (realtime), resuming would jump: the trajectory is aborted and the last
  command holds.

``/sim_bridge/status`` (diagnostic_msgs/DiagnosticStatus) reports every ``status_period`` of sim
time and on every event: values ``state`` (idle, executing, done, refused, aborted),
``trajectory_id`` (count of trajectories received), ``trajectory_stamp``, ``support_side``,
``t_start``, ``duration``, ``sim_time``, ``tracking_error_max`` (max |commanded - measured| over
the joints and the last trajectory, rad) and ``tracking_error_joint``,
``tracking_error_period`` (the same over the last status period) and ``clamped_joints``. See
msg_docs/sim_bridge.md.
"""

from __future__ import annotations

import sys
import time
from typing import Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from numpy.typing import NDArray
from rclpy.clock import Clock, ClockType
from rclpy.constants import S_TO_NS
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.core.kick_control import (
    INDEX,
    NAMES,
    Execution,
    KickController,
    initial_posture,
    scaled_bounds,
)
from dmp_kick.core.trajectory_follow import TrajectoryRefused
from dmp_kick.nodes.bridge_common import (
    CONTROL_PERIOD_TOPIC,
    FEEDBACK_SPECS,
    Refusal,
    balance_gains,
    seconds_text,
    trajectory_values,
)
from dmp_kick.nodes.cdr import CdrError, TrajectoryArrays, decode_joint_trajectory
from dmp_kick.nodes.conversions import SUPPORT_FRAMES, pose_problem, time_to_ns
from dmp_kick.nodes.fixed_cdr import joint_state_layout
from dmp_kick.nodes.parameters import ParameterError, ParameterSpec, ParameterTable
from dmp_kick.nodes.qos import LATCHED, NO_WRITER_EVENTS, RELIABLE_10, RELIABLE_1000
from dmp_kick.nodes.spin import run_node

Array = NDArray[np.float64]

# header.frame_id -> support side; an empty frame: no support foot, no feedback.
SUPPORT_SIDES = {frame: side for side, frame in SUPPORT_FRAMES.items()} | {"": "none"}

PARAMETERS = ParameterTable(
    node="sim_bridge",
    specs=(
        ParameterSpec(
            "control_period",
            0.01,
            "The simulator's control period, s: the feedback's rate, and the time over which a"
            " trajectory's first point at 0 s is reached.",
            range=(0.001, 0.1),
            read_only=True,
        ),
        ParameterSpec(
            "state_timeout",
            0.2,
            "Wall seconds without /joint_states after which an executing trajectory is aborted.",
            range=(0.01, 10.0),
        ),
        ParameterSpec(
            "status_period",
            0.1,
            "Sim seconds between periodic /sim_bridge/status messages (events come at once).",
            range=(0.01, 10.0),
        ),
        ParameterSpec(
            "initial_hold",
            "kick_stance",
            "Posture held before the first trajectory: the kick stance, or the positions of the"
            " first /joint_states.",
            choices=("kick_stance", "measured"),
            read_only=True,
        ),
        ParameterSpec(
            "velocity_limit_factor",
            1.0,
            "A trajectory may move a joint at up to this multiple of its velocity limit (the V6"
            " datasheet no-load speed); faster trajectories are refused. Applies from the next"
            " trajectory on.",
            range=(0.1, 10.0),
        ),
        *FEEDBACK_SPECS,
    ),
)

# The command is on the lock-step loop's critical path: written into a fixed CDR template, it
# costs a fraction of rclpy's conversion of a JointState object (docs/BENCHMARKS.md, the
# command conversion table).
COMMAND_LAYOUT = joint_state_layout(NAMES, positions_only=True)


def quaternion_matrix(x: float, y: float, z: float, w: float) -> Array:
    """Rotation matrix of a quaternion (normalised first)."""
    q = np.array([w, x, y, z]) / np.linalg.norm([w, x, y, z])
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


class SimBridge(Node):
    """Trajectory execution against the simulator; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("sim_bridge", **kwargs)
        self._params = PARAMETERS.declare(self)
        self._period = self._params.get("control_period", float)
        self._commands = self.create_publisher(
            JointState, "/joint_commands", RELIABLE_1000, event_callbacks=NO_WRITER_EVENTS
        )
        self._status = self.create_publisher(DiagnosticStatus, "~/status", RELIABLE_1000)
        # Taken as bytes and decoded with numpy (cdr.py): rclpy builds a Python object per
        # point, 1.3 ms for the shipped kick (docs/BENCHMARKS.md), all before the kick starts.
        self.create_subscription(
            JointTrajectory, "/kick/joint_trajectory", self._on_trajectory, LATCHED, raw=True
        )
        self.create_subscription(JointState, "/joint_states", self._on_joint_states, RELIABLE_10)
        self.create_subscription(PoseStamped, "/sim/torso_pose", self._on_torso, RELIABLE_10)
        self.create_publisher(Float64, CONTROL_PERIOD_TOPIC, LATCHED).publish(
            Float64(data=self._period)
        )

        # The control law, shared with lola_bridge; hold is None before the first state.
        self._control = KickController(self._period)
        self._about: Execution | Refusal | None = None  # the trajectory the status is about
        self._unvalidated: tuple[int, TrajectoryArrays] | None = None  # came before any state
        self._received = 0
        self._state = "idle"
        self._level = DiagnosticStatus.OK
        self._message = "waiting for /joint_states"
        self._last_ns: int | None = None
        self._last_command: bytes | None = None
        self._torso: tuple[int, Array] | None = None
        self._waiting: tuple[int, dict[str, float]] | None = None  # a state waiting for its torso
        self._next_status_ns = 0
        self._last_state_wall: float | None = None
        self._stalled = False  # executing, and no state for state_timeout
        wall = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(0.02, self._watch_state, clock=wall)
        self._report()

    # --- inputs ---------------------------------------------------------------------------

    def _on_trajectory(self, data: bytes) -> None:
        self._received += 1
        try:
            message = decode_joint_trajectory(data)
        except CdrError as error:
            self._refuse(self._received, 0, f"not a trajectory_msgs/JointTrajectory: {error}")
            return
        if self._control.hold is None:
            # The motion from the current command is part of the validation: wait for a state.
            self._unvalidated = (self._received, message)
            text = f"trajectory {self._received} received, waits for the first /joint_states"
            self.get_logger().info(text)
            self._report_event(text)
            return
        self._accept(self._received, message)

    def _on_torso(self, message: PoseStamped) -> None:
        when = time_to_ns(message.header.stamp)
        if (problem := pose_problem(message)) is not None:
            # Feedback from a broken orientation could only command nonsense: stop executing.
            self._torso = None
            self._abort(f"/sim/torso_pose at {seconds_text(when)} s is unusable: {problem}")
        else:
            q = message.pose.orientation
            self._torso = (when, quaternion_matrix(q.x, q.y, q.z, q.w))
        if self._waiting is not None and self._waiting[0] == when:
            waiting, self._waiting = self._waiting, None
            self._answer(*waiting)

    def _on_joint_states(self, message: JointState) -> None:
        when = time_to_ns(message.header.stamp)
        self._last_state_wall = time.monotonic()
        if self._last_ns is not None and when == self._last_ns:
            if self._last_command is not None:
                self._commands.publish(self._last_command)
            return
        if self._stalled and self._last_ns is not None and when > self._last_ns:
            self._resume(when)
        if self._last_ns is not None and when < self._last_ns:
            self.get_logger().warning(
                f"/joint_states went back in time from {self._last_ns / S_TO_NS:.3f} s to"
                f" {when / S_TO_NS:.3f} s (simulator restarted?)"
            )
            self._abort("the simulation time went back")
            self._next_status_ns = when
        measured = {
            n: float(p)
            for n, p in zip(message.name, message.position, strict=False)
            if n in INDEX and np.isfinite(p)
        }
        if self._control.hold is None:
            self._control.begin(initial_posture(self._params.get("initial_hold", str), measured))
            self._message = "holding"
            if self._unvalidated is not None:
                number, trajectory = self._unvalidated
                self._unvalidated = None
                self._accept(number, trajectory)
        execution = self._control.execution
        if execution is not None and execution.start_ns is None:
            self._control.start(max(execution.header_ns, when))
            self._report_event(
                f"trajectory {execution.number} starts at {seconds_text(execution.start_ns)}"
            )
        if self._control.needs_torso(when) and (self._torso is None or self._torso[0] != when):
            self._waiting = (when, measured)
            return
        self._waiting = None
        self._answer(when, measured)

    def _watch_state(self) -> None:
        if self._control.execution is None or self._last_state_wall is None or self._stalled:
            return
        silence = time.monotonic() - self._last_state_wall
        if silence > self._params.get("state_timeout", float):
            # Nothing is published without a state, so the robot keeps the last command.
            self._stalled = True
            text = f"no /joint_states for {silence:.2f} s while executing: holding the last command"
            self.get_logger().warning(text)
            self._report(level=DiagnosticStatus.WARN, message=text)

    def _resume(self, when: int) -> None:
        """After a stall: go on if no sim time passed meanwhile (lock-step), else abort."""
        self._stalled = False
        assert self._last_ns is not None
        gap = when - self._last_ns
        if gap == round(self._period * S_TO_NS):
            self._report_event(
                f"/joint_states back at {seconds_text(when)} s, no period missed: resuming"
            )
        else:
            self._abort(
                f"/joint_states came back {gap / S_TO_NS:.3f} s of sim time after the last one"
                " (the robot went on unobserved)"
            )

    # --- execution ------------------------------------------------------------------------

    def _accept(self, number: int, message: TrajectoryArrays) -> None:
        header_ns = message.stamp_ns
        support = SUPPORT_SIDES.get(message.frame_id)
        if support is None and self._control.execution is None:
            self._refuse(
                number,
                header_ns,
                f"header.frame_id '{message.frame_id}' is not a support sole frame"
                " (l_sole, r_sole, or empty for no balance feedback)",
            )
            return
        running = self._control.execution
        continued = running.number if running and running.header_ns == header_ns else None
        try:
            execution = self._control.accept(
                number,
                header_ns,
                # (With a bad frame the bridge is executing: the controller says so first.)
                support or "none",
                list(message.joint_names),
                (message.times_ns / S_TO_NS).tolist(),
                message.positions,
                message.velocities,
                scaled_bounds(self._params.get("velocity_limit_factor", float)),
                balance_gains(self._params),
                now_ns=self._last_ns,
            )
        except TrajectoryRefused as err:
            self._refuse(number, header_ns, str(err))
            return
        trajectory = execution.trajectory
        self._about = execution
        self._state = "executing"
        self._level = DiagnosticStatus.WARN if trajectory.clamps else DiagnosticStatus.OK
        text = (
            f"trajectory {number} accepted: {len(trajectory.joint_names)} joints,"
            f" {trajectory.duration:.3f} s, support {support}"
        )
        if continued is not None:
            text = (
                f"trajectory {number} continues trajectory {continued} from"
                f" {execution.switched_at:.3f} s (re-plan)"
            )
        if trajectory.clamps:
            text += f"; clamped: {execution.clamped}"
            self.get_logger().warning(text)
        else:
            self.get_logger().info(text)
        self._report_event(text)

    def _refuse(self, number: int, header_ns: int, reason: str) -> None:
        text = f"trajectory {number} refused: {reason}"
        self.get_logger().error(text)
        refusal = Refusal(number, header_ns)
        self._report(state="refused", level=DiagnosticStatus.ERROR, message=text, about=refusal)
        if self._control.execution is None:
            # Refusing leaves the bridge idle; a refusal during a run leaves the run's state.
            self._state, self._level, self._message = "refused", DiagnosticStatus.ERROR, text
            self._about = refusal

    def _abort(self, reason: str) -> None:
        self._stalled = False
        execution = self._control.abort()
        if execution is None:
            return
        text = f"trajectory {execution.number} aborted: {reason}; holding the last command"
        self.get_logger().warning(text)
        self._state, self._level, self._message = "aborted", DiagnosticStatus.WARN, text
        self._report()

    def _answer(self, when: int, measured: dict[str, float]) -> None:
        """Publish the command for ``when`` and account for its tracking error."""
        torso = self._torso[1] if self._control.needs_torso(when) and self._torso else None
        command, finished = self._control.step(when, measured, torso)
        if finished is not None:
            self._finish(finished)
        self._last_command = COMMAND_LAYOUT.encode(command, stamp_ns=when)
        self._commands.publish(self._last_command)
        self._last_ns = when
        if when >= self._next_status_ns:
            self._report()
            self._control.period_error(reset=True)
            period_ns = round(self._params.get("status_period", float) * S_TO_NS)
            self._next_status_ns = when + period_ns

    def _finish(self, execution: Execution) -> None:
        worst = int(np.argmax(execution.tracking))
        text = (
            f"trajectory {execution.number} done; largest tracking error"
            f" {execution.tracking[worst]:.4f} rad ({NAMES[worst]})"
        )
        self.get_logger().info(text)
        self._state, self._message = "done", text
        self._report()

    # --- status ---------------------------------------------------------------------------

    def _report_event(self, message: str) -> None:
        self._message = message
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
            "sim_time": seconds_text(self._last_ns) if self._last_ns is not None else "",
            "tracking_error_period": f"{self._control.period_error():.6g}",
        } | trajectory_values(about or self._about)
        self._status.publish(
            DiagnosticStatus(
                level=self._level if level is None else level,
                name=self.get_fully_qualified_name(),
                message=self._message if message is None else message,
                hardware_id="sim",
                values=[KeyValue(key=k, value=v) for k, v in values.items()],
            )
        )


def main(args: list[str] | None = None) -> int:
    return run_node("sim_bridge", SimBridge, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
