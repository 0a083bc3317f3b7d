"""The robot's own sensors on ROS, as the simulator and the LoLA bridge both publish them.

* ``/imu`` (sensor_msgs/Imu, frame ``torso``: the inertial board's axes are the torso's):
  angular velocity (rad/s) and linear acceleration (the specific force, m/s²: +9.81 in z when
  upright at rest, REP 145) of the torso's gyrometer and accelerometer, and the orientation of
  the board's roll and pitch estimate with yaw 0. Gravity cannot show yaw: its variance is π²
  (rad²); the rest of every covariance is zero ("unknown", as the message defines it).
* ``/fsr/left``, ``/fsr/right`` (geometry_msgs/WrenchStamped, frames ``l_sole``, ``r_sole``):
  the foot's four force-sensitive resistors as the wrench they exert on the sole, about the
  sole frame's origin: ``force.z`` = their sum (N), ``torque.x`` = Σ y_i F_i, ``torque.y`` =
  -Σ x_i F_i (N m), the rest 0. So the foot's centre of pressure is
  (-torque.y / force.z, torque.x / force.z) in its sole frame.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmp_kick.model.nao_table import FSR_POSITIONS, sole_frame
from dmp_kick.nodes.fixed_cdr import imu_layout, wrench_stamped_layout

Array = NDArray[np.float64]

IMU_TOPIC = "/imu"
IMU_FRAME = "torso"
FSR_TOPICS = {"left": "/fsr/left", "right": "/fsr/right"}
IMU_LAYOUT = imu_layout(IMU_FRAME)
FSR_LAYOUTS = {side: wrench_stamped_layout(sole_frame(side)) for side in FSR_TOPICS}
_ORIENTATION_COVARIANCE = np.diag([0.0, 0.0, math.pi**2]).ravel()


def roll_pitch_quaternion(roll: float, pitch: float) -> Array:
    """(x, y, z, w) of the ZYX Euler angles (yaw 0, pitch, roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    return np.array([sr * cp, cr * sp, -sr * sp, cr * cp])


def roll_pitch_matrix(roll: float, pitch: float) -> Array:
    """Rotation matrix Ry(pitch) Rx(roll): the torso orientation of a roll/pitch estimate."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    return np.array([[cp, sp * sr, sp * cr], [0.0, cr, -sr], [-sp, cp * sr, cp * cr]])


def imu_message(
    stamp_ns: int, roll: float, pitch: float, angular_velocity: ArrayLike, acceleration: ArrayLike
) -> bytes:
    """The serialised /imu message (see the module docstring)."""
    return IMU_LAYOUT.encode(
        roll_pitch_quaternion(roll, pitch),
        _ORIENTATION_COVARIANCE,
        angular_velocity,
        np.zeros(9),
        acceleration,
        np.zeros(9),
        stamp_ns=stamp_ns,
    )


#: Per foot, the sensors' (x, y), m, sole frame: one row each.
_FSR_XY = {side: np.array(FSR_POSITIONS[side]) for side in FSR_TOPICS}


def fsr_wrench(side: str, forces: ArrayLike) -> Array:
    """(6,) force and torque of one foot's four FSR forces (N, LoLA order) about its sole."""
    f = np.asarray(forces, dtype=float)
    xy = _FSR_XY[side]
    return np.array([0.0, 0.0, f.sum(), f @ xy[:, 1], -(f @ xy[:, 0]), 0.0])


def fsr_message(stamp_ns: int, side: str, forces: ArrayLike) -> bytes:
    """The serialised /fsr/<side> message."""
    return FSR_LAYOUTS[side].encode(fsr_wrench(side, forces), stamp_ns=stamp_ns)
