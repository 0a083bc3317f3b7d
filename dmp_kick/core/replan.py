"""Re-planning a running kick for a ball that moved after the plan (issue 14).

A ball that rolls a little, or a better estimate of where it lies, changes the contact point
while the kick is already under way. :meth:`Replanner.replan` keeps everything of the running
plan up to the switch sample k and plans the rest from the plan's state there:

* the foot: the strike DMP is stepped (``DMP.stepper``) to sample k with the plan's own goal,
  which reproduces the planned foot to rounding, and from k on its goal g and goal velocity ġ
  change online. The strike is linear in (g, ġ) with one response per dimension, so three
  stepped copies (as planned, a unit goal, a unit goal velocity) give the change that meets the
  new contact position at the planned contact instant with the running contact velocity,
  exactly; the retraction then starts from the new strike's end as in ``plan_foot``. The
  sole's orientation, the kick's direction and its contact speed are kept (a 3 cm move changes
  a 2 m kick's direction by < 1°), so the orientation DMP's trajectory is the running one; the
  predicted rest point is the calibration's for that speed from the moved ball (its place
  term: a fresh plan for the moved ball would change the speed by up to ~4 % instead);
* the pelvis: the plan's pelvis method over the remaining horizon, from the plan's eq. 5
  pelvis state at k (``KickPlan.model_pelvis``, its velocity), against the ZMP bounds of the
  new foot moved by the running plan's momentum correction (one pelvis plan: the swing's
  momentum changes little for a move of a few cm), then the COM correction, as
  ``KickPlanner`` plans;
* the joints: the IK of the new part, spliced onto the running plan's joints.

So the positions are continuous at the switch (the new part starts from the running state),
the velocities as well up to the DMP's one-step discretisation, and the spliced plan must keep
every joint within its speed limit. A change is refused (:class:`ReplanRefused`, the message
says why; the running plan is then kept) when it comes too late (fewer than ``min_lead``
seconds between the switch and the contact), when the moved ball is one the planner would
refuse, asks for the other foot, or lies farther than ``max_shift`` from the planned one, or
when the re-planned kick is unreachable.
"""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.core.dmp import DMPStepper
from dmp_kick.core.kick_geometry import (
    BallRefused,
    mirror_if_left,
    strike_geometry,
    support_to_footprint,
)
from dmp_kick.core.pelvis import PelvisPlanRefused, plan_pelvis
from dmp_kick.core.plan import (
    FootPlan,
    KickPlan,
    KickPlanner,
    correct_pelvis_for_com,
    kick_zmp_bounds,
    mirror_joints,
    plan_foot,
    velocity_excess,
)
from dmp_kick.core.rotations import quaternion_to_matrix

Array = NDArray[np.float64]

#: Shortest time (s) from the switch to the planned contact that a re-plan serves: the strike
#: then still has 5 control periods to steer the foot.
DEFAULT_MIN_LEAD = 0.05
#: Farthest a ball may have moved from the planned one (m) and still be served by re-planning.
DEFAULT_MAX_SHIFT = 0.05
#: The running plan's foot must agree with the one re-computed for it (m): else the plan was
#: made with other settings than the planner's, and stepping it on would not continue it.
_SAME_PLAN_TOLERANCE = 1e-9


class ReplanRefused(ValueError):
    """A ball change the running kick cannot serve; the running plan is kept."""


class Replanner:
    """Re-plans running kicks of ``planner`` (see the module docstring)."""

    def __init__(
        self,
        planner: KickPlanner,
        min_lead: float = DEFAULT_MIN_LEAD,
        max_shift: float = DEFAULT_MAX_SHIFT,
    ) -> None:
        if not (min_lead >= 0.0 and max_shift > 0.0):
            raise ValueError(f"need min_lead ≥ 0 and max_shift > 0, got {min_lead}, {max_shift}")
        self.planner = planner
        self.min_lead = min_lead
        self.max_shift = max_shift

    def replan(self, plan: KickPlan, ball_position: ArrayLike, switch: int) -> KickPlan:
        """The running ``plan`` with the samples from ``switch`` on planned for the ball at
        ``ball_position`` (base_footprint, m). Raises :class:`ReplanRefused`."""
        ball = np.asarray(ball_position, dtype=float)
        planner, options = self.planner, self.planner.options
        dt = options.dt
        lead = (plan.contact_index - switch) * dt
        if lead < self.min_lead - 1e-9:
            raise ReplanRefused(
                f"too late: the switch at {switch * dt:.2f} s is {lead * 1000:.0f} ms before "
                f"the contact, less than the {self.min_lead * 1000:.0f} ms the strike needs"
            )
        if switch < 1:
            raise ReplanRefused("the switch must come after the kick's first sample")
        shift = float(np.hypot(*(ball[:2] - plan.ball[:2])))
        if shift > self.max_shift:
            raise ReplanRefused(
                f"the ball moved {shift * 100:.1f} cm, more than the {self.max_shift * 100:.0f} "
                "cm a running kick is re-planned for"
            )
        if plan.model_pelvis is None or options.method != plan.method:
            raise ReplanRefused("the plan was not made by this planner")
        # The moved ball is checked as a new one would be (workspace, foot, target); the
        # running strike (its aim and contact speed) is kept.
        speed = plan.contact_speed
        aim = plan.aim if plan.kick_side == "right" else -plan.aim  # in S
        try:
            running = planner.request(plan.ball, plan.target)
            moved = planner.request(ball, plan.target)
        except BallRefused as error:
            raise ReplanRefused(f"the moved ball is refused: {error}") from error
        if moved.kick_side != plan.kick_side:
            raise ReplanRefused(
                f"the moved ball asks for a {moved.kick_side} kick, a {plan.kick_side} one runs"
            )
        strike = strike_geometry(
            aim, options.strike_height, options.swing_share, inward=plan.inward_strike
        )

        def foot_for(ball_in_support: Array) -> FootPlan:
            return plan_foot(
                *(planner.primitive, ball_in_support, strike, speed),
                *(dt, options.time_scale, plan.follow_through),
            )

        planned, wanted = foot_for(running.ball_in_support), foot_for(moved.ball_in_support)
        side = plan.kick_side
        if np.max(np.abs(planned.position - mirror_if_left(plan.foot, side))) > (
            _SAME_PLAN_TOLERANCE
        ):
            raise ReplanRefused("the plan was not made by this planner")
        position, velocity, acceleration = self._steered_foot(planned, wanted, switch)
        try:
            pelvis, model_pelvis, names, joints = self._rest_of_kick(
                plan, position, acceleration, planned, switch
            )
        except (PelvisPlanRefused, BallRefused) as error:
            raise ReplanRefused(f"the re-planned kick is unreachable: {error}") from error
        joint_velocities = np.gradient(joints, dt, axis=0)
        if (too_fast := velocity_excess(names, joint_velocities)) is not None:
            raise ReplanRefused(f"the re-planned kick is too fast: {too_fast.describe()}")
        rest = plan.predicted_rest
        if (model := planner.calibration) is not None:
            distance = model.rest_distance(speed, moved.place, aim)
            leaves = model.direction(aim, speed)
            resting = moved.ball_in_support + distance * np.array(
                [np.cos(leaves), np.sin(leaves), 0.0]
            )
            rest = support_to_footprint(mirror_if_left(resting, side), side)[:2]
        return dataclasses.replace(
            plan,
            ball=ball.copy(),
            contact_point=mirror_if_left(position[plan.contact_index], side),
            foot=mirror_if_left(position, side),
            foot_velocity=mirror_if_left(velocity, side),
            foot_acceleration=mirror_if_left(acceleration, side),
            pelvis=mirror_if_left(pelvis, side),
            model_pelvis=mirror_if_left(model_pelvis, side),
            joint_positions=joints,
            joint_velocities=joint_velocities,
            predicted_rest=rest,
            zmp_lower=plan.zmp_lower,
            zmp_upper=plan.zmp_upper,
        )

    def _steered_foot(
        self, planned: FootPlan, wanted: FootPlan, switch: int
    ) -> tuple[Array, Array, Array]:
        """The planned foot (S) up to ``switch``, then the strike with its goal changed to meet
        ``wanted``'s contact, and the retraction from there (module docstring)."""
        settings = planned.settings
        assert settings is not None
        primitive, dt = self.planner.primitive, self.planner.options.dt
        frame, goal = settings.frame, settings.goal
        stepper = primitive.foot_strike.stepper(
            start=settings.start,
            goal=goal.goal,
            goal_velocity=goal.goal_velocity,
            duration=settings.duration,
            forcing_scale=settings.scale,
            goal_shift=goal.goal_shift,
        )
        for _ in range(switch):
            stepper.step(dt)
        contact = planned.contact
        target = np.stack([frame @ wanted.position[contact], frame @ wanted.velocity[contact]])

        def end_state(probe: DMPStepper, goal_change: Array, velocity_change: Array) -> Array:
            probe = copy.deepcopy(probe)
            probe.step(dt, probe.goal + goal_change, probe.goal_velocity + velocity_change)
            for _ in range(contact - switch - 1):
                probe.step(dt)
            state = probe.state
            return np.stack([state.position, state.velocity])

        zero, one = np.zeros(3), np.ones(3)
        base = end_state(stepper, zero, zero)
        # Unit responses (2, 3), equal in every dimension (one K, D and phase for all).
        by_goal = end_state(stepper, one, zero) - base
        by_velocity = end_state(stepper, zero, one) - base
        change = np.empty((2, 3))
        for axis in range(3):
            response = np.column_stack([by_goal[:, axis], by_velocity[:, axis]])
            change[:, axis] = np.linalg.solve(response, target[:, axis] - base[:, axis])
        states = []
        stepper.step(dt, stepper.goal + change[0], stepper.goal_velocity + change[1])
        states.append(stepper.state)
        for _ in range(contact - switch - 1):
            states.append(stepper.step(dt))
        swing_end = states[-1]
        retract_frame = settings.retract_frame
        into_retract = retract_frame @ frame.T
        back = primitive.foot_retract.rollout(
            dt=dt,
            start=into_retract @ swing_end.position,
            goal=into_retract @ settings.start,
            duration=settings.retract_duration,
            initial_velocity=into_retract @ swing_end.velocity,
            forcing_scale=settings.retract_scale,
        )
        new = [
            np.vstack(
                [
                    np.array([getattr(s, name) for s in states]) @ frame,
                    getattr(back, name)[1:] @ retract_frame,
                ]
            )
            for name in ("position", "velocity", "acceleration")
        ]
        position = planned.position.copy()
        velocity = planned.velocity.copy()
        acceleration = planned.acceleration.copy()
        position[switch + 1 :] = new[0]
        velocity[switch + 1 :] = new[1]
        acceleration[switch + 1 :] = new[2]
        position[:, 2] = np.maximum(position[:, 2], 0.0)
        return position, velocity, acceleration

    def _rest_of_kick(
        self, plan: KickPlan, foot: Array, foot_acceleration: Array, planned: FootPlan, k: int
    ) -> tuple[Array, Array, tuple[str, ...], Array]:
        """Pelvis (T,3, S, COM-corrected), its eq. 5 plan (T,3, S) and the joints (names,
        (T,J), the plan's side) with the samples from ``k`` on planned anew for ``foot``."""
        planner, options = self.planner, self.planner.options
        side, dt = plan.kick_side, options.dt
        foot_rotation = quaternion_to_matrix(planned.orientation)
        lower, upper = kick_zmp_bounds(foot, options)
        model_pelvis = mirror_if_left(plan.model_pelvis, side)
        pelvis = mirror_if_left(plan.pelvis, side)
        pattern = mirror_if_left(plan.pelvis_pattern, side)
        start_velocity = mirror_if_left(plan.pelvis_velocity, side)[k]
        correction = mirror_if_left(plan.zmp_correction, side)[k:]
        names, joints = plan.joint_names, plan.joint_positions
        if side == "left":
            names, joints = mirror_joints(names, joints)
        rest = plan_pelvis(
            dt,
            foot[k:],
            foot_acceleration[k:],
            pattern[k:],
            plan.com_model,
            lower[k:] - correction,
            upper[k:] - correction,
            start_position=model_pelvis[k],
            start_velocity=start_velocity,
            method=options.method,
        )
        new_pelvis = rest.position
        if options.com_correction and options.method != "none":
            new_pelvis = correct_pelvis_for_com(
                planner.ik,
                new_pelvis,
                foot[k:],
                plan.com_model,
                options.com_correction_iterations,
                foot_rotation[k:],
            )
        solution = planner.ik.solve(
            new_pelvis, foot[k:], foot_rotation[k:], verify=options.verify_ik
        )
        if not solution.report.reachable:
            raise BallRefused(solution.report.describe())
        joints = np.vstack([joints[: k + 1], solution.positions[1:]])
        pelvis = np.vstack([pelvis[: k + 1], new_pelvis[1:]])
        model_pelvis = np.vstack([model_pelvis[: k + 1], rest.position[1:]])
        if side == "left":
            names, joints = mirror_joints(names, joints)
        return pelvis, model_pelvis, names, joints
