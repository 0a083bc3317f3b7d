"""The control law of every bridge, one control period at a time (no ROS).

A bridge (``sim_bridge`` against the simulator, ``lola_bridge`` against a NAO's LoLA) owns one
:class:`KickController` and calls it once per control period with the measured joint angles and
the torso orientation; what the bridge adds is only its transport, its clock and its status.

* Holding (no trajectory running): the last command, unchanged; before the first trajectory the
  posture given to :meth:`KickController.begin` (see :func:`initial_posture`).
* A trajectory is validated by :func:`dmp_kick.core.trajectory_follow.prepare_trajectory` against
  the current command (:meth:`KickController.accept`); it starts at the instant the bridge
  schedules (:meth:`KickController.start`).
* Executing: the trajectory sampled at t - t_start on top of the held posture (joints it does not
  list keep their command), plus the balance feedback of :mod:`dmp_kick.core.balance` on the
  support ankle, scheduled by the single-support weight that forward kinematics derives from the
  kicking foot's planned height, and the support ankle's torque feed-forward from the
  trajectory's own multibody ZMP (derived when the trajectory is accepted or re-planned); every
  command is clamped to the joint limits and keeps the coupled HipYawPitch pair equal. Once
  t - t_start reaches the last point the trajectory is done and its last command holds.
* A re-plan (a trajectory with the running one's header stamp, the planner's answer to a ball
  that moved, core/replan.py) continues the execution from its first point's instant
  (:meth:`KickController.switch`): no jump, the same feedback.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from dmp_kick.core.balance import BalanceFeedback, BalanceGains, support_schedule
from dmp_kick.core.demonstration import FOOT_REST, PELVIS_REST
from dmp_kick.core.feedback_inputs import LegKinematics
from dmp_kick.core.ik import KickIK
from dmp_kick.core.trajectory_follow import (
    FollowTrajectory,
    JointBounds,
    TrajectoryRefused,
    nao_bounds,
    prepare_trajectory,
)
from dmp_kick.model.nao_table import COUPLED_JOINTS, joint_names

Array = NDArray[np.float64]

NAMES = joint_names()
INDEX = {n: i for i, n in enumerate(NAMES)}
BOUNDS = nao_bounds()
LOWER = np.array([BOUNDS[n].lower for n in NAMES])
UPPER = np.array([BOUNDS[n].upper for n in NAMES])
COUPLED_INDEX = [(INDEX[f], INDEX[leader]) for f, leader in COUPLED_JOINTS.items()]
SUPPORT_SIDES = ("left", "right", "none")
NS_PER_S = 1_000_000_000
#: A re-plan's first point may differ from where the running trajectory is at that instant
#: by this much (rad): it must continue the motion, not jump (core/replan.py continues it
#: exactly, up to the IK's convergence).
SWITCH_TOLERANCE = 1e-3


def kick_stance() -> dict[str, float]:
    """All 26 joints of the right-kick rest stance: rest pelvis and foot, both soles flat."""
    solution = KickIK("right").solve(np.array(PELVIS_REST), np.array(FOOT_REST), verify=False)
    return {n: float(v) for n, v in zip(solution.joint_names, solution.positions[0], strict=True)}


def initial_posture(choice: str, measured: Mapping[str, float]) -> Array:
    """The posture (26,) held before the first trajectory: ``kick_stance``, or ``measured``
    (the kick stance for any joint not measured), clamped, the coupled pair equal."""
    if choice not in ("kick_stance", "measured"):
        raise ValueError(f"initial posture must be kick_stance or measured, got {choice!r}")
    stance = kick_stance()
    if choice == "measured":
        stance |= dict(measured)
    return limited(np.array([stance[n] for n in NAMES]))


def limited(command: Array) -> Array:
    """``command`` (26,) clamped to the joint limits, RHipYawPitch = LHipYawPitch."""
    command = np.clip(command, LOWER, UPPER)
    for follower, leader in COUPLED_INDEX:
        command[follower] = command[leader]
    return command


def scaled_bounds(velocity_factor: float) -> dict[str, JointBounds]:
    """The joints' bounds with the velocity limit multiplied by ``velocity_factor``."""
    return {
        n: JointBounds(b.lower, b.upper, b.velocity * velocity_factor) for n, b in BOUNDS.items()
    }


@dataclass
class Execution:
    """One accepted trajectory and what it has done so far."""

    number: int
    header_ns: int
    trajectory: FollowTrajectory
    columns: list[int]  # posture index of each trajectory joint
    base: Array  # (26,) the posture the unlisted joints hold
    support: str  # left, right or none
    feedback: BalanceFeedback | None
    support_weights: Array | None  # per trajectory point, for the feedback's schedule
    ankle_offsets: Array | None  # (N,2) per trajectory point, the support ankle's feed-forward
    clamped: str
    start_ns: int | None = None  # set by KickController.start
    switched_at: float | None = None  # s on the trajectory's axis, of the last re-plan
    tracking: Array = field(default_factory=lambda: np.zeros(len(NAMES)))

    @property
    def end_ns(self) -> int:
        assert self.start_ns is not None
        return self.start_ns + round(self.trajectory.duration * NS_PER_S)


class KickController:
    """The control law of the module docstring; times are the bridge's control instants, ns."""

    def __init__(self, period: float) -> None:
        self.period = period
        self.hold: Array | None = None  # the last command (26,), None before begin()
        self.execution: Execution | None = None
        self._legs = LegKinematics()
        self._period_error = np.zeros(len(NAMES))

    def begin(self, posture: Array) -> None:
        """Hold ``posture`` (26,) from now on; any execution is dropped."""
        self.hold = limited(np.asarray(posture, dtype=float).copy())
        self.execution = None

    def accept(
        self,
        number: int,
        header_ns: int,
        support: str,
        joint_names: Sequence[str],
        times: Sequence[float],
        positions: Sequence[Sequence[float]],
        velocities: Sequence[Sequence[float]],
        bounds: Mapping[str, JointBounds],
        gains: BalanceGains,
        now_ns: int | None = None,
    ) -> Execution:
        """Validate a trajectory against the current command and make it the execution (not yet
        started); :class:`TrajectoryRefused` names what breaks a rule.

        One with the running execution's header stamp continues it (a re-plan): see
        :meth:`switch`; ``now_ns`` is the instant of the last command."""
        assert self.hold is not None, "accept() before begin()"
        if self.execution is not None and header_ns == self.execution.header_ns:
            return self.switch(
                number, support, joint_names, times, positions, velocities, bounds, now_ns
            )
        if self.execution is not None:
            raise TrajectoryRefused(
                f"trajectory {self.execution.number} is still executing; send the next one"
                " after it is done"
            )
        if support not in SUPPORT_SIDES:
            raise TrajectoryRefused(f"support side {support!r} is not one of {SUPPORT_SIDES}")
        trajectory = prepare_trajectory(
            list(joint_names),
            times,
            positions,
            velocities,
            dict(zip(NAMES, self.hold.tolist(), strict=True)),
            bounds,
            self.period,
        )
        feedback = None
        weights = None
        offsets = None
        if support != "none":
            feedback = BalanceFeedback(support, gains, self.period)
            # The single-support weight schedules the feedback terms; it follows from the
            # kicking foot's planned height, which forward kinematics recovers from the joints.
            kick_side = "right" if support == "left" else "left"
            heights = self._legs.kick_foot_heights(
                trajectory.joint_names, trajectory.positions, kick_side
            )
            spacing = float(np.median(np.diff(trajectory.times)))
            weights = support_schedule(heights, spacing)
            offsets = self._ankle_offsets(trajectory, self.hold, support, weights, gains)
        self.execution = Execution(
            number=number,
            header_ns=header_ns,
            trajectory=trajectory,
            columns=[INDEX[n] for n in trajectory.joint_names],
            base=self.hold.copy(),
            support=support,
            feedback=feedback,
            support_weights=weights,
            ankle_offsets=offsets,
            clamped="; ".join(c.describe() for c in trajectory.clamps),
        )
        return self.execution

    def switch(
        self,
        number: int,
        support: str,
        joint_names: Sequence[str],
        times: Sequence[float],
        positions: Sequence[Sequence[float]],
        velocities: Sequence[Sequence[float]],
        bounds: Mapping[str, JointBounds],
        now_ns: int | None,
    ) -> Execution:
        """Continue the running execution with a re-planned rest (the same header stamp, times
        on the same axis, the first point at the switch instant t_s): the running trajectory
        up to t_s, the new points from there, the same feedback (its integrals carry on).

        Refused (the running execution goes on unchanged) when the support side or the joints
        differ, when t_s is not at least one control period after ``now_ns`` (the switch would
        come too late), or when the first point is more than ``SWITCH_TOLERANCE`` from where
        the running trajectory is at t_s (a jump); the new points must pass
        :func:`prepare_trajectory` from there (finite, increasing, within the speed limits).
        """
        execution = self.execution
        assert execution is not None
        if support != execution.support:
            raise TrajectoryRefused(
                f"a re-plan of trajectory {execution.number} must keep its support side"
                f" {execution.support}, got {support}"
            )
        running = execution.trajectory
        names = tuple(joint_names)
        if not times:
            raise TrajectoryRefused("the trajectory has no points")
        switch_at = float(times[0])
        started = execution.start_ns if execution.start_ns is not None else now_ns
        elapsed = 0.0 if started is None or now_ns is None else (now_ns - started) / NS_PER_S
        if switch_at < elapsed + self.period * (1.0 - 1e-9):
            raise TrajectoryRefused(
                f"the re-plan of trajectory {execution.number} switches at {switch_at:.3f} s,"
                f" but the trajectory is already at {elapsed:.3f} s: too late"
            )
        if switch_at >= running.duration:
            raise TrajectoryRefused(
                f"the re-plan switches at {switch_at:.3f} s, after trajectory"
                f" {execution.number} ends ({running.duration:.3f} s)"
            )
        present = dict(zip(running.joint_names, running.sample(switch_at), strict=True))
        if missing := [n for n in names if n not in present]:
            raise TrajectoryRefused(
                f"the re-plan names joints trajectory {execution.number} does not: {missing}"
            )
        rest = prepare_trajectory(
            list(names),
            [t - switch_at for t in times],
            positions,
            velocities,
            present,
            bounds,
            self.period,
        )
        if rest.joint_names != running.joint_names or (rest.velocities is None) != (
            running.velocities is None
        ):
            raise TrajectoryRefused(
                f"the re-plan must list the joints of trajectory {execution.number} in its"
                " order, with velocities if it had them"
            )
        jump = np.abs(rest.positions[0] - running.sample(switch_at))
        if float(np.max(jump)) > SWITCH_TOLERANCE:
            j = int(np.argmax(jump))
            raise TrajectoryRefused(
                f"the re-plan would jump {rest.joint_names[j]} by {jump[j]:.4f} rad at"
                f" {switch_at:.3f} s (more than {SWITCH_TOLERANCE} rad)"
            )
        keep = running.times < switch_at
        spliced = dataclasses.replace(
            running,
            times=np.concatenate([running.times[keep], rest.times + switch_at]),
            positions=np.vstack([running.positions[keep], rest.positions]),
            velocities=None
            if running.velocities is None
            else np.vstack([running.velocities[keep], rest.velocities]),
            clamps=running.clamps + rest.clamps,
        )
        weights = execution.support_weights
        offsets = execution.ankle_offsets
        if execution.feedback is not None:
            kick_side = "right" if execution.support == "left" else "left"
            heights = self._legs.kick_foot_heights(
                spliced.joint_names, spliced.positions, kick_side
            )
            weights = support_schedule(heights, float(np.median(np.diff(spliced.times))))
            offsets = self._ankle_offsets(
                spliced, execution.base, execution.support, weights, execution.feedback.gains
            )
        execution.number = number
        execution.trajectory = spliced
        execution.support_weights = weights
        execution.ankle_offsets = offsets
        execution.switched_at = switch_at
        execution.clamped = "; ".join(c.describe() for c in spliced.clamps)
        return execution

    def _ankle_offsets(
        self,
        trajectory: FollowTrajectory,
        base: Array,
        support: str,
        weights: Array,
        gains: BalanceGains,
    ) -> Array:
        """The support ankle's torque feed-forward (N,2) at the trajectory's points, its ZMP
        from the whole posture (``base`` for the joints it does not list). The ZMP's
        differences take the points as evenly spaced (the median spacing), as the planner
        sends them, one every control period; the offsets stay within the servo's saturation
        error whatever the spacing."""
        postures = np.tile(base, (len(trajectory.times), 1))
        postures[:, [INDEX[n] for n in trajectory.joint_names]] = trajectory.positions
        spacing = float(np.median(np.diff(trajectory.times)))
        return self._legs.ankle_feedforward(
            postures, spacing, support, weights, gains.ankle_torque_ff
        )

    def start(self, start_ns: int) -> None:
        """Schedule the accepted execution to start at ``start_ns``."""
        assert self.execution is not None and self.execution.start_ns is None
        self.execution.start_ns = start_ns

    def needs_torso(self, when: int) -> bool:
        """Whether the command for ``when`` needs the torso orientation (feedback running)."""
        execution = self.execution
        return (
            execution is not None
            and execution.feedback is not None
            and execution.start_ns is not None
            and when >= execution.start_ns
        )

    def abort(self) -> Execution | None:
        """Stop executing; the last command holds. Returns the execution that was stopped."""
        execution, self.execution = self.execution, None
        return execution

    def step(
        self, when: int, measured: Mapping[str, float], torso: Array | None
    ) -> tuple[Array, Execution | None]:
        """The command (26,) for ``when`` and the execution that finished with it, if any.

        ``measured``: joint angles by name (any subset); ``torso``: the torso's world rotation,
        needed while :meth:`needs_torso`.
        """
        assert self.hold is not None, "step() before begin()"
        execution = self.execution
        if execution is None or execution.start_ns is None or when < execution.start_ns:
            command = self.hold
        else:
            elapsed = (when - execution.start_ns) / NS_PER_S
            command = execution.base.copy()
            command[execution.columns] = execution.trajectory.sample(elapsed)
            if execution.feedback is not None:
                assert torso is not None, "the feedback needs the torso orientation"
                times = execution.trajectory.times
                weight = float(np.interp(elapsed, times, execution.support_weights))
                offsets = execution.ankle_offsets
                assert offsets is not None
                corrected = execution.feedback.apply(
                    dict(zip(NAMES, command.tolist(), strict=True)),
                    torso,
                    joint_positions=measured,
                    support_weight=weight,
                    sole_rotation=self._legs.sole_rotation(measured, torso, execution.support),
                    ankle_offset=[np.interp(elapsed, times, column) for column in offsets.T],
                )
                command = np.array([corrected[n] for n in NAMES])
            command = limited(command)
            self.hold = command
        error = np.zeros(len(NAMES))
        for name, position in measured.items():
            error[INDEX[name]] = abs(command[INDEX[name]] - position)
        self._period_error = np.maximum(self._period_error, error)
        finished = None
        if execution is not None and execution.start_ns is not None:
            if when >= execution.start_ns:
                execution.tracking = np.maximum(execution.tracking, error)
            if when >= execution.end_ns:
                self.execution, finished = None, execution
        return command, finished

    def period_error(self, reset: bool = False) -> float:
        """Max |commanded - measured| over the joints since the last reset, rad."""
        value = float(np.max(self._period_error))
        if reset:
            self._period_error = np.zeros(len(NAMES))
        return value
