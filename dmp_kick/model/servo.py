"""Servo, joint-friction and contact parameters of the MuJoCo scene, and why each default.

The NAO sources give no joint friction, damping, rotor inertia or servo gains
(``shared/nao/nao_parameters.md`` section 8), so these defaults are chosen, not measured:

* ``timestep`` 2 ms: MuJoCo's default; the reference notes (``shared/reference/kick_sim_bags.md``
  section 2.2) found 1 ms and 2 ms give the same NAO stand, and the servos below are stable at 2 ms.
* Position servos ``kp = effort / saturation_error`` with ``saturation_error`` 0.075 rad, so every
  servo reaches its URDF effort limit (the actuator force limit) at the same 4.3 deg error. For the
  leg motors (3.02-3.35 N m) this gives kp 40-45 N m/rad, the gain of the verified NAO MuJoCo stand
  in kick_sim_bags.md section 4 (kp 40, kv 0.5, force limit 3.3 N m).
* ``kv = kp * derivative_time``: at low frequency a position servo lags its command by about
  (kv + joint damping) / kp, so ``derivative_time`` 10 ms keeps a 1 Hz leg motion well under the
  20 ms lag budget while damping the servo; for the leg motors kv is 0.40-0.45 N m s/rad, close to
  the reference stand's 0.5.
* ``armature`` = rotor inertia x gear ratio squared, the inertia a geared motor adds at the joint.
  The gear ratios are the V6 datasheet's (S9); the rotor inertias are order-of-magnitude values for
  coreless DC motors of that diameter (22 mm class: 1 g cm^2, 16-17 mm class: 0.5 g cm^2), because
  no NAO source publishes them. That gives 1.7e-3 (pitch legs) to 4.1e-3 kg m^2 (roll legs).
* ``joint_damping`` 0.01 N m s/rad and ``frictionloss`` 0.03 N m: small gear-train losses. The
  frictionloss is the value of the Menagerie ROBOTIS OP3 model (kick_sim_bags.md section 2.2), the
  nearest small humanoid; the damping is kept small because it adds damping/kp to the servo lag.
* ``floor_friction`` 1.0: sliding friction of rubber soles on carpet; MuJoCo's default.
* ``ball_rolling_deceleration`` 0.30 m/s^2: B-Human's carpet rolling-friction model (S6, via
  nao_parameters.md section 6). It is turned into MuJoCo's rolling-friction length below.
* ``ball_restitution`` 0.55 and ``ball_contact_time`` 10 ms: the foot–ball impact. No NAO
  foot–ball coefficient of restitution is published; 0.55 is the central foot–ball value of
  human soccer (range 0.4–0.7) with an 8–12 ms contact (shared/reference/kick_power_direction.md
  section 4.3). MuJoCo has no restitution parameter, so the foot–ball contacts get a direct
  spring-damper (negative ``solref``) of that period and damping ratio; MuJoCo's own default
  contact (20 ms time constant, critically damped) kept the foam ball on the foot for 78 ms.
  ``test_world.py`` measures e of a ball thrown at a held foot.
* ``actuator_delay`` 0 s: optional servo latency (MuJoCo actuator ``delay``); the real NAO has
  about 4 motion frames of delay (kick_sim_bags.md section 1.3), useful for robustness tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from dmp_kick.model.nao_table import (
    BALL_RADIUS,
    MOTOR_16GT83210E,
    MOTOR_17N88208E,
    MOTOR_22NT82213P,
    MOTOR_22NT_Z20,
    MOTOR_DCX16S,
    JointSpec,
)

GRAVITY = 9.81

_G_CM2 = 1e-7  # kg m^2 per g cm^2

# Motor diameter class by motor type (S9 motor names: 22NT.. are 22 mm, 16../17.. are 16-17 mm).
_LARGE_MOTORS = frozenset({MOTOR_22NT82213P, MOTOR_22NT_Z20})
_SMALL_MOTORS = frozenset({MOTOR_16GT83210E, MOTOR_17N88208E, MOTOR_DCX16S})

# A solid sphere: I / (m r^2).
_SOLID_SPHERE_INERTIA_RATIO = 0.4


@dataclass(frozen=True)
class SimParameters:
    """Physics options of the MuJoCo scene. Units: s, rad, N m, m."""

    timestep: float = 0.002
    saturation_error: float = 0.04
    derivative_time: float = 0.010
    joint_damping: float = 0.01
    frictionloss: float = 0.03
    floor_friction: float = 1.0
    ball_rolling_deceleration: float = 0.30
    ball_restitution: float = 0.55
    ball_contact_time: float = 0.010
    actuator_delay: float = 0.0
    rotor_inertia_large: float = 1.0 * _G_CM2
    rotor_inertia_small: float = 0.5 * _G_CM2

    def kp(self, joint: JointSpec) -> float:
        """Position gain, N m/rad: the effort limit is reached at ``saturation_error``."""
        return joint.effort / self.saturation_error

    def kv(self, joint: JointSpec) -> float:
        """Velocity gain, N m s/rad."""
        return self.kp(joint) * self.derivative_time

    def armature(self, joint: JointSpec) -> float:
        """Reflected rotor inertia at the joint, kg m^2."""
        if joint.motor in _LARGE_MOTORS:
            rotor = self.rotor_inertia_large
        elif joint.motor in _SMALL_MOTORS:
            rotor = self.rotor_inertia_small
        else:
            raise ValueError(f"no rotor inertia for motor {joint.motor!r} of {joint.name}")
        return rotor * joint.gear_ratio**2

    @property
    def ball_rolling_friction(self) -> float:
        """MuJoCo rolling-friction coefficient (m) that decelerates a rolling ball as configured.

        A rolling-friction torque mu N on a ball rolling without slip gives the deceleration
        a = mu g / (r (1 + I / (m r^2))), so mu = a r (1 + I / (m r^2)) / g.
        """
        return (
            self.ball_rolling_deceleration
            * BALL_RADIUS
            * (1.0 + _SOLID_SPHERE_INERTIA_RATIO)
            / GRAVITY
        )

    @property
    def ball_contact_solref(self) -> tuple[float, float]:
        """MuJoCo's direct (−stiffness, −damping) contact reference of the foot–ball impact.

        A linear spring-damper per unit mass, ẍ = −k x − b ẋ, with damping ratio ζ and natural
        frequency ω0 separates after half a damped period T = π / (ω0 √(1 − ζ²)) with the
        rebound ratio e = exp(−π ζ / √(1 − ζ²)); solved for k = ω0² and b = 2 ζ ω0.
        """
        log_e = math.log(self.ball_restitution)
        zeta = -log_e / math.sqrt(math.pi**2 + log_e**2)
        omega = math.pi / (self.ball_contact_time * math.sqrt(1.0 - zeta**2))
        return -(omega**2), -2.0 * zeta * omega

    @property
    def delay_samples(self) -> int:
        """Length of the control history MuJoCo needs to look ``actuator_delay`` back."""
        return (
            math.ceil(self.actuator_delay / self.timestep - 1e-9) + 1 if self.actuator_delay else 0
        )


# The defaults as one shared immutable instance, for use as a default argument.
DEFAULT_SIM_PARAMETERS = SimParameters()
