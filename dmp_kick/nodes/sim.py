"""Node `sim`: the MuJoCo NAO on a floor with a ball (``NaoWorld``), driven over ROS.

Every control period the node publishes, all stamped with the simulation time: first
``/joint_states`` (26 joints: position, velocity, effort), the message a controller answers, and
``/sim/torso_pose``, then ``/clock`` and the ball, centre of pressure, centre of mass and fall flag
on ``/sim/...``, and the robot's IMU and foot sensors on ``/imu`` and ``/fsr/left|right``
(:mod:`dmp_kick.nodes.robot_sensors`). Position targets arrive on ``/joint_commands``.

Modes (parameter ``mode``):

* ``lockstep``: physics advances one control period only when the command stamped with the
  current simulation time has arrived, so a run is the same under any CPU load. Commands stamped
  earlier are stale and ignored; later ones are out of turn and ignored with a warning. While no
  command comes, the state is published again every ``republish_period`` wall seconds (same
  stamp), so a controller that starts late, or missed a message to discovery, picks up.
  ``max_real_time_factor`` caps how fast it may run: real time by default, as a simulator a
  user starts by hand is expected to run (0: as fast as the controller answers).
* ``realtime``: physics advances on a wall-clock timer with the latest valid command.
* ``lola``: the robot is served over the NAO's LoLA socket protocol instead, in LoLA's 12 ms
  cycles (:class:`dmp_kick.sim.lola_endpoint.LolaEndpoint`, ``dmp-kick lola-sim``), for
  ``lola_bridge``; the joints are then published as the simulation's truth on
  ``/sim/joint_states``, and ``/imu`` and ``/fsr/*`` come from the bridge.

Commands: every name must be a NAO joint, listed once, with a finite position (a subset of the
joints is fine: the others keep their targets). A bad command is rejected with a log line naming
the problem and the previous targets are kept; in lock-step it still counts as the answer for its
instant, so time goes on. Targets beyond a joint limit are clamped by the servo's control range.
The coupled HipYawPitch pair takes either name; both must then agree. With ``actuation_delay``
a command takes effect that much later (a FIFO of control periods; the kick stance fills it).

``/sim/fallen`` latches: true from the first period in which the torso's up axis leans more than
30 deg, or in which the physics diverged (a non-finite or huge state, or a MuJoCo warning), until
the next ``/sim/reset``. A divergence is logged and the world put back into the kick stance at
once, so the published state is always finite. ``/sim/reset`` (std_srvs/Trigger) puts the robot
into the kick stance: ``KickIK('right')`` at the rest pelvis and foot positions, both soles flat,
left support sole at y = 0.05, the ball parked aside; the simulation time continues. ``/sim/zmp``
is not published in a period in which nothing of the robot loads the floor (no pressure, no
centre of pressure). See msg_docs/sim.md.
"""

from __future__ import annotations

import collections
import math
import sys
import threading
import time
from collections.abc import Mapping, Sequence
from typing import Any

import mujoco
import numpy as np
from geometry_msgs.msg import PointStamped, PoseStamped, WrenchStamped
from rclpy.clock import Clock, ClockType
from rclpy.constants import S_TO_NS
from rclpy.node import Node
from rclpy.publisher import Publisher
from rosgraph_msgs.msg import Clock as ClockMessage
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from dmp_kick.core.compiled import kernel
from dmp_kick.core.kick_control import kick_stance
from dmp_kick.model.mjcf import BALL_JOINT
from dmp_kick.model.nao_table import COUPLED_JOINTS, LOLA_CYCLE, joint_names
from dmp_kick.model.servo import DEFAULT_SIM_PARAMETERS, SimParameters
from dmp_kick.nodes.cdr import CdrError, decode_joint_positions, decode_stamp
from dmp_kick.nodes.fixed_cdr import (
    BOOL_LAYOUT,
    CLOCK_LAYOUT,
    joint_state_layout,
    point_stamped_layout,
    pose_stamped_layout,
)
from dmp_kick.nodes.parameters import ParameterError, ParameterSpec, ParameterTable, Rule
from dmp_kick.nodes.qos import NO_WRITER_EVENTS, RELIABLE_10, RELIABLE_1000
from dmp_kick.nodes.robot_sensors import FSR_TOPICS, IMU_TOPIC, fsr_message, imu_message
from dmp_kick.nodes.spin import run_node
from dmp_kick.sim.kick_run import stand_in_posture
from dmp_kick.sim.lola_endpoint import LolaEndpoint
from dmp_kick.sim.world import COUPLING_TOLERANCE, NaoWorld

FRAME = "base_footprint"
# Divergence thresholds, far beyond anything the NAO does (its joints are limited to 25 rad/s,
# a kicked ball leaves at a few m/s), far below the values of a blown-up integration.
MAX_SPEED = 1.0e3  # rad/s or m/s, any degree of freedom
MAX_ACCELERATION = 1.0e7  # rad/s² or m/s²

_SIM = DEFAULT_SIM_PARAMETERS


def _is_multiple(value: float, unit: float) -> bool:
    steps = round(value / unit)
    return math.isclose(steps * unit, value, rel_tol=1e-9, abs_tol=1e-12)


PARAMETERS = ParameterTable(
    node="sim",
    specs=(
        ParameterSpec(
            "mode",
            "lockstep",
            "lockstep: advance one control period per command stamped with the current sim"
            " time (reproducible); realtime: advance with the wall clock, latest command wins;"
            " lola: serve the robot's LoLA socket protocol (lola_socket) in its 12 ms cycles"
            " instead of /joint_commands.",
            choices=("lockstep", "realtime", "lola"),
            read_only=True,
        ),
        ParameterSpec(
            "control_period",
            0.01,
            "Seconds of simulation per command and per published state.",
            range=(0.001, 0.1),
            read_only=True,
        ),
        ParameterSpec(
            "republish_period",
            0.1,
            "Lock-step: wall seconds without a command after which the current state and clock"
            " are published again (same stamp).",
            range=(0.01, 10.0),
            read_only=True,
        ),
        ParameterSpec(
            "max_real_time_factor",
            1.0,
            "Lock-step: at most this many simulated seconds per wall second (the node waits"
            " before advancing); 0: as fast as the controller answers. 1 (real time): a robot"
            " standing idle costs a fraction of a core; dmp-kick kick and bench ask for 0.",
            range=(0.0, 1000.0),
            read_only=True,
        ),
        ParameterSpec(
            "lola_socket",
            "/tmp/robocup",
            "Mode lola: the Unix socket path LoLA serves (a NAO's is /tmp/robocup).",
            read_only=True,
        ),
        ParameterSpec(
            "lola_speed",
            1.0,
            "Mode lola: LoLA cycles run at this multiple of real time (1: the robot's); 0:"
            " unpaced, with lola_lockstep.",
            range=(0.0, 100.0),
            read_only=True,
        ),
        ParameterSpec(
            "lola_lockstep",
            False,
            "Mode lola: every cycle waits for the client's command (reproducible runs) instead"
            " of holding the previous one when it comes late, as the robot does.",
            read_only=True,
        ),
        ParameterSpec(
            "actuation_delay",
            0.0,
            "Seconds between a command's instant and the instant it takes effect (robustness"
            " tests).",
            range=(0.0, 1.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_timestep",
            _SIM.timestep,
            "MuJoCo physics step, s.",
            range=(1.0e-4, 0.01),
            read_only=True,
        ),
        ParameterSpec(
            "params_saturation_error",
            _SIM.saturation_error,
            "Servo position error at which a servo reaches its effort limit (kp = effort /"
            " this), rad.",
            range=(0.005, 1.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_derivative_time",
            _SIM.derivative_time,
            "Servo velocity gain over position gain (kv = kp * this), s.",
            range=(0.0, 0.1),
            read_only=True,
        ),
        ParameterSpec(
            "params_joint_damping",
            _SIM.joint_damping,
            "Viscous damping of every joint, N m s/rad.",
            range=(0.0, 1.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_frictionloss",
            _SIM.frictionloss,
            "Dry friction of every joint, N m.",
            range=(0.0, 1.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_floor_friction",
            _SIM.floor_friction,
            "Sliding friction coefficient between the floor and everything on it.",
            range=(0.05, 5.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_ball_rolling_deceleration",
            _SIM.ball_rolling_deceleration,
            "Deceleration of a ball rolling on the floor, m/s².",
            range=(0.0, 5.0),
            read_only=True,
        ),
        ParameterSpec(
            "params_ball_restitution",
            _SIM.ball_restitution,
            "Coefficient of restitution of the foot-ball impact.",
            range=(0.05, 0.95),
            read_only=True,
        ),
        ParameterSpec(
            "params_ball_contact_time",
            _SIM.ball_contact_time,
            "Duration of the foot-ball impact, s (at least five physics steps).",
            range=(0.002, 0.05),
            read_only=True,
        ),
    ),
    rules=(
        Rule(
            ("control_period", "params_timestep"),
            _is_multiple,
            "control_period must be a whole number of physics steps (params_timestep)",
        ),
        Rule(
            ("mode", "control_period"),
            lambda mode, period: mode != "lola" or math.isclose(period, LOLA_CYCLE),
            f"mode lola runs LoLA's cycle: control_period must be {LOLA_CYCLE}",
        ),
        Rule(
            ("mode", "lola_speed", "lola_lockstep"),
            lambda mode, speed, lockstep: mode != "lola" or speed > 0.0 or lockstep,
            "lola_speed 0 (unpaced) needs lola_lockstep",
        ),
        Rule(
            ("mode", "actuation_delay"),
            lambda mode, delay: mode != "lola" or delay == 0.0,
            "mode lola takes no actuation_delay",
        ),
        Rule(
            ("actuation_delay", "control_period"),
            _is_multiple,
            "actuation_delay must be a whole number of control periods",
        ),
    ),
)


@kernel
def _finite_extreme(values: np.ndarray) -> tuple[bool, float]:
    """Whether every value is finite, and the largest |value| (of the finite ones): the
    divergence check of every control period in one pass (numpy's four took 25 µs)."""
    worst = 0.0
    for value in values:
        if not math.isfinite(value):
            return False, math.nan
        worst = max(worst, abs(value))
    return True, worst


class CommandRejected(ValueError):
    """A /joint_commands message that cannot be applied; the message says why."""


def merged_targets(
    targets: Mapping[str, float], names: Sequence[str], positions: Sequence[float]
) -> dict[str, float]:
    """``targets`` (all 26 joints) updated by a command's joint ``names`` and ``positions``, the
    coupled pair kept equal."""
    names = list(names)
    if not names:
        raise CommandRejected("it names no joints")
    if len(positions) != len(names):
        raise CommandRejected(f"{len(positions)} positions for {len(names)} joint names")
    if unknown := [n for n in names if n not in targets]:
        raise CommandRejected(f"unknown joint names {unknown}")
    if len(set(names)) != len(names):
        duplicates = sorted({n for n in names if names.count(n) > 1})
        raise CommandRejected(f"joints listed twice: {duplicates}")
    given = dict(zip(names, map(float, positions), strict=True))
    if bad := {n: p for n, p in given.items() if not math.isfinite(p)}:
        raise CommandRejected(f"non-finite positions {bad}")
    merged = dict(targets) | given
    for follower, leader in COUPLED_JOINTS.items():
        if follower in given and leader in given:
            if abs(given[follower] - given[leader]) > COUPLING_TOLERANCE:
                raise CommandRejected(
                    f"{follower}={given[follower]} and {leader}={given[leader]} share one motor"
                )
        elif follower in given:
            merged[leader] = given[follower]
        else:
            merged[follower] = merged[leader]
    return merged


class Sim(Node):
    """The simulated robot; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("sim", **kwargs)
        self._params = PARAMETERS.declare(self)
        p = self._params
        physics = SimParameters(
            timestep=p.get("params_timestep", float),
            saturation_error=p.get("params_saturation_error", float),
            derivative_time=p.get("params_derivative_time", float),
            joint_damping=p.get("params_joint_damping", float),
            frictionloss=p.get("params_frictionloss", float),
            floor_friction=p.get("params_floor_friction", float),
            ball_rolling_deceleration=p.get("params_ball_rolling_deceleration", float),
            ball_restitution=p.get("params_ball_restitution", float),
            ball_contact_time=p.get("params_ball_contact_time", float),
        )
        control_period = p.get("control_period", float)
        self._world = NaoWorld(physics, control_period)
        self._period_ns = round(control_period * S_TO_NS)
        self._delay_periods = round(p.get("actuation_delay", float) / control_period)
        self._lockstep = p.get("mode", str) == "lockstep"
        self._lola = p.get("mode", str) == "lola"
        factor = p.get("max_real_time_factor", float)
        self._min_wall_period = control_period / factor if factor > 0.0 else 0.0
        self._next_advance = 0.0
        model = self._world.model
        self._ball_qpos = model.joint(BALL_JOINT).qposadr[0]
        # Effort of each joint: the force of the servo that drives it (one for the coupled pair).
        actuator = {model.actuator(i).name: i for i in range(model.nu)}
        self._effort_index = np.array([actuator[COUPLED_JOINTS.get(n, n)] for n in joint_names()])
        self._joint_state = joint_state_layout(joint_names())
        self._pose = pose_stamped_layout(FRAME)
        self._point = point_stamped_layout(FRAME)
        self._stance = kick_stance()
        self._time_ns = 0
        self._targets: dict[str, float] = {}
        self._pending: collections.deque[dict[str, float]] = collections.deque()
        self._latest: dict[str, float] = {}
        self._fallen = False
        self._warnings = np.zeros(0, dtype=int)

        self._pub_clock = self._state_publisher(ClockMessage, "/clock")
        self._pub_torso = self._state_publisher(PoseStamped, "/sim/torso_pose")
        self._pub_ball = self._state_publisher(PoseStamped, "/sim/ball_pose")
        self._pub_zmp = self._state_publisher(PointStamped, "/sim/zmp")
        self._pub_com = self._state_publisher(PointStamped, "/sim/com")
        self._pub_fallen = self._state_publisher(Bool, "/sim/fallen")
        # In mode lola the robot's own sensors reach ROS through lola_bridge; this node then
        # publishes the joints as the simulation's truth, beside the torso and the ball.
        self._pub_joints = self._state_publisher(
            JointState, "/sim/joint_states" if self._lola else "/joint_states"
        )
        if not self._lola:
            self._pub_imu = self._state_publisher(Imu, IMU_TOPIC)
            self._pub_fsr = {
                side: self._state_publisher(WrenchStamped, topic)
                for side, topic in FSR_TOPICS.items()
            }
            # Raw: rclpy's JointState object, 26 name strings and three arrays, took a share of
            # a lock-step period to build; the names' bytes repeat and are decoded once.
            self.create_subscription(
                JointState, "/joint_commands", self._on_command, RELIABLE_10, raw=True
            )
            self._command_names: tuple[bytes, tuple[str, ...]] | None = None
        self.create_subscription(PointStamped, "/sim/place_ball", self._on_place_ball, RELIABLE_10)
        self.create_service(Trigger, "/sim/reset", self._on_reset)

        # Mode lola: the endpoint's thread steps the world, ROS callbacks reset it in between.
        self._world_lock = threading.Lock()
        self._reset_world()
        # Wall-clock timers: the node is the clock source, its own ROS time is not sim time.
        wall = Clock(clock_type=ClockType.STEADY_TIME)
        self._stop = threading.Event()
        self._endpoint_thread: threading.Thread | None = None
        if self._lockstep:
            self._republish = self.create_timer(
                p.get("republish_period", float), self._publish_state, clock=wall
            )
        elif self._lola:
            endpoint = LolaEndpoint(
                self._world,
                p.get("lola_socket", str),
                speed=p.get("lola_speed", float),
                lockstep=p.get("lola_lockstep", bool),
                lock=self._world_lock,
                on_cycle=self._after_step,
                logger=self.get_logger(),
            )
            self._endpoint_thread = threading.Thread(
                target=endpoint.run, args=(self._stop,), name="lola_endpoint", daemon=True
            )
            self.get_logger().info(f"serving LoLA on {p['lola_socket']}")
        else:
            self.create_timer(control_period, self._on_realtime_tick, clock=wall)
        self.get_logger().info(
            f"{p['mode']} simulation, control period {control_period} s, actuation delay"
            f" {self._delay_periods} period(s)"
        )
        self._publish_state()
        if self._endpoint_thread is not None:
            self._endpoint_thread.start()

    def destroy_node(self) -> None:
        if self._endpoint_thread is not None:
            self._stop.set()
            self._endpoint_thread.join(timeout=5.0)
        super().destroy_node()

    def _state_publisher(self, message_type: type, topic: str) -> Publisher:
        """A publisher of a per-period state stream (msg_docs/sim.md: reliable/1000)."""
        return self.create_publisher(
            message_type, topic, RELIABLE_1000, event_callbacks=NO_WRITER_EVENTS
        )

    @property
    def world(self) -> NaoWorld:
        return self._world

    @property
    def time_ns(self) -> int:
        """Simulation time, ns: a whole number of control periods since start-up."""
        return self._time_ns

    # --- inputs ---------------------------------------------------------------------------

    def _on_command(self, data: bytes) -> None:
        try:
            when = decode_stamp(data)
        except CdrError as err:
            self.get_logger().error(f"ignored /joint_commands: {err}")
            return
        if self._lockstep and when != self._time_ns:
            if when > self._time_ns:
                self.get_logger().warning(
                    f"ignored /joint_commands stamped {when / S_TO_NS:.3f} s: the simulation is"
                    f" at {self._time_ns / S_TO_NS:.3f} s",
                    throttle_duration_sec=1.0,
                )
            # Earlier stamps are answers to a republished state, already applied.
            return
        try:
            _, names, positions, self._command_names = decode_joint_positions(
                data, self._command_names
            )
            targets = merged_targets(self._targets, names, positions)
        except (CdrError, CommandRejected) as err:
            self.get_logger().error(
                f"rejected /joint_commands stamped {when / S_TO_NS:.3f} s: {err};"
                " keeping the previous targets"
            )
            targets = self._targets
        if self._lockstep:
            self._pace()
            self._advance(targets)
        else:
            self._latest = targets

    def _pace(self) -> None:
        """Lock-step under ``max_real_time_factor``: wait until the next period is due."""
        if self._min_wall_period == 0.0:
            return
        now = time.monotonic()
        if now < self._next_advance:
            time.sleep(self._next_advance - now)
            now = self._next_advance
        self._next_advance = now + self._min_wall_period

    def _on_realtime_tick(self) -> None:
        self._advance(self._latest)

    def _on_place_ball(self, point: PointStamped) -> None:
        x, y = point.point.x, point.point.y
        if point.header.frame_id not in ("", FRAME):
            self.get_logger().error(
                f"ignored /sim/place_ball in frame '{point.header.frame_id}': expected {FRAME}"
            )
            return
        if not (math.isfinite(x) and math.isfinite(y)):
            self.get_logger().error(f"ignored /sim/place_ball at non-finite ({x}, {y})")
            return
        with self._world_lock:
            self._world.place_ball((x, y))
        self.get_logger().info(f"ball placed at ({x:.3f}, {y:.3f})")

    def _on_reset(self, _request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        with self._world_lock:
            self._reset_world()
        if self._lockstep:
            self._publish_state()
        response.success = True
        response.message = f"kick stance at {self._time_ns / S_TO_NS:.3f} s"
        self.get_logger().info(response.message)
        return response

    # --- physics --------------------------------------------------------------------------

    def _reset_world(self) -> None:
        stand_in_posture(self._world, self._stance, "left")
        self._targets = dict(self._stance)
        self._latest = self._targets
        # Commands of the delay window were meant for the old posture: the stance replaces them.
        self._pending = collections.deque([self._stance] * self._delay_periods)
        self._fallen = False
        self._warnings = self._warning_counts()

    def _advance(self, targets: dict[str, float]) -> None:
        """Apply the targets due now, simulate one control period, publish the new state."""
        self._targets = targets
        self._pending.append(targets)
        due = self._pending.popleft()
        self._world.set_targets({n: v for n, v in due.items() if n not in COUPLED_JOINTS})
        self._world.step()
        self._after_step()

    def _after_step(self) -> None:
        """After a simulated control period: the time, the checks, the new state published."""
        self._time_ns += self._period_ns
        if (problem := self._divergence()) is not None:
            self.get_logger().error(
                f"physics diverged at {self._time_ns / S_TO_NS:.3f} s ({problem}): the robot is"
                " put back into the kick stance and /sim/fallen stays true until /sim/reset"
            )
            self._reset_world()
            self._fallen = True
        elif not self._fallen and self._world.fallen():
            self._fallen = True
            self.get_logger().warning(f"the robot fell at {self._time_ns / S_TO_NS:.3f} s")
        self._publish_state()

    def _warning_counts(self) -> np.ndarray:
        return self._world.data.warning.number.copy()

    def _divergence(self) -> str | None:
        data = self._world.data
        counts = self._warning_counts()
        # Comparing first is the cheap common case: no warning since the last period.
        if not np.array_equal(counts, self._warnings):
            raised = np.flatnonzero(counts > self._warnings)
            self._warnings = counts
            if raised.size:
                names = ", ".join(mujoco.mjtWarning(int(i)).name for i in raised)
                return "MuJoCo warning " + names
        for label, values, limit in (
            ("qpos", data.qpos, math.inf),
            ("qvel", data.qvel, MAX_SPEED),
            ("qacc", data.qacc, MAX_ACCELERATION),
        ):
            finite, worst = _finite_extreme(values)
            if not finite:
                return f"non-finite {label}"
            if worst > limit:
                return f"|{label}| reached {worst:.3g}"
        return None

    # --- outputs --------------------------------------------------------------------------

    def _publish_state(self) -> None:
        world = self._world
        stamp = self._time_ns
        torso = world.torso_pose()  # also brings the derived quantities up to date
        positions, velocities = world.joint_arrays()
        effort = world.data.actuator_force[self._effort_index]
        # The bytes come from fixed templates (fixed_cdr.py): building rclpy message objects
        # took a large share of a lock-step period. What sim_bridge answers goes out first: in
        # lock-step it computes the next command while this process publishes the rest.
        self._pub_joints.publish(
            self._joint_state.encode(positions, velocities, effort, stamp_ns=stamp)
        )
        self._pub_torso.publish(
            self._pose.encode(_pose_values(torso.position, torso.quaternion), stamp_ns=stamp)
        )
        self._pub_clock.publish(CLOCK_LAYOUT.encode(stamp_ns=stamp))
        ball = world.data.qpos[self._ball_qpos : self._ball_qpos + 7]  # x y z, then w x y z
        self._pub_ball.publish(self._pose.encode(_pose_values(ball[:3], ball[3:]), stamp_ns=stamp))
        pressure = world.center_of_pressure()
        if pressure is not None:
            self._pub_zmp.publish(self._point.encode(pressure.point, stamp_ns=stamp))
        self._pub_com.publish(self._point.encode(world.com(), stamp_ns=stamp))
        self._pub_fallen.publish(BOOL_LAYOUT.encode([self._fallen]))
        if not self._lola:
            imu = world.imu()
            self._pub_imu.publish(
                imu_message(
                    stamp, imu.roll, imu.pitch, imu.angular_velocity, imu.linear_acceleration
                )
            )
            for side, publisher in self._pub_fsr.items():
                publisher.publish(fsr_message(stamp, side, world.fsr(side)))
        if self._lockstep:
            # The republish countdown starts again from every publication.
            self._republish.reset()


def _pose_values(position: np.ndarray, wxyz: np.ndarray) -> np.ndarray:
    """The seven numbers of a ``geometry_msgs/Pose``: x y z, then the quaternion x y z w."""
    return np.concatenate([position, wxyz[1:], wxyz[:1]])


def main(args: list[str] | None = None) -> int:
    return run_node("sim", Sim, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
