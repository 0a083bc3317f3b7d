"""What both bridges (``sim_bridge``, ``lola_bridge``) share on the ROS side: the feedback gain
parameters, the topic that announces the control period, the trajectory status values."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dmp_kick.core.balance import BalanceGains
from dmp_kick.core.kick_control import NAMES, NS_PER_S, Execution
from dmp_kick.nodes.parameters import NodeParameters, ParameterSpec

#: The executing bridge announces its control period here (std_msgs/Float64, s, latched); the
#: planner plans at that sample period, so every trajectory knot falls on a control instant.
CONTROL_PERIOD_TOPIC = "/kick/control_period"

_GAINS = BalanceGains()
#: The balance feedback's gains, parameters of every bridge (defaults: ``BalanceGains()``).
FEEDBACK_SPECS = (
    ParameterSpec(
        "feedback_pitch_p",
        _GAINS.pitch_p,
        "Support ankle pitch per torso pitch, rad/rad.",
        range=(0.0, 10.0),
    ),
    ParameterSpec(
        "feedback_pitch_d",
        _GAINS.pitch_d,
        "Support ankle pitch per torso pitch rate, rad/(rad/s).",
        range=(0.0, 1.0),
    ),
    ParameterSpec(
        "feedback_roll_p",
        _GAINS.roll_p,
        "Support ankle roll per torso roll, rad/rad.",
        range=(0.0, 10.0),
    ),
    ParameterSpec(
        "feedback_roll_d",
        _GAINS.roll_d,
        "Support ankle roll per torso roll rate, rad/(rad/s).",
        range=(0.0, 1.0),
    ),
    ParameterSpec(
        "feedback_limit",
        _GAINS.limit,
        "Largest feedback correction of either ankle joint, rad (0 turns feedback off).",
        range=(0.0, 0.5),
    ),
    ParameterSpec(
        "feedforward_ankle_torque",
        _GAINS.ankle_torque_ff,
        "Share of the support ankle's torque, from the trajectory's own ZMP, added to its"
        " targets as the servo's static error (torque / kp); 0 turns it off.",
        range=(0.0, 2.0),
    ),
)


def balance_gains(params: NodeParameters) -> BalanceGains:
    """The feedback gains of a bridge's ``feedback_*`` parameters."""
    return BalanceGains(
        pitch_p=params.get("feedback_pitch_p", float),
        pitch_d=params.get("feedback_pitch_d", float),
        roll_p=params.get("feedback_roll_p", float),
        roll_d=params.get("feedback_roll_d", float),
        limit=params.get("feedback_limit", float),
        ankle_torque_ff=params.get("feedforward_ankle_torque", float),
    )


@dataclass(frozen=True)
class Refusal:
    """A refused trajectory: its number and ``header.stamp``."""

    number: int
    header_ns: int


TRAJECTORY_KEYS = (
    "trajectory_id",
    "trajectory_stamp",
    "support_side",
    "t_start",
    "duration",
    "tracking_error_max",
    "tracking_error_joint",
    "clamped_joints",
)


def trajectory_values(about: Execution | Refusal | None) -> dict[str, str]:
    """The status values that describe one trajectory (empty strings: not known / none)."""
    values = dict.fromkeys(TRAJECTORY_KEYS, "")
    if about is None:
        return values
    values["trajectory_id"] = str(about.number)
    values["trajectory_stamp"] = seconds_text(about.header_ns)
    if isinstance(about, Execution):
        worst = int(np.argmax(about.tracking))
        values |= {
            "support_side": about.support,
            "t_start": "" if about.start_ns is None else seconds_text(about.start_ns),
            "duration": f"{about.trajectory.duration:.6g}",
            "tracking_error_max": f"{about.tracking[worst]:.6g}",
            "tracking_error_joint": NAMES[worst],
            "clamped_joints": about.clamped,
        }
    return values


def seconds_text(ns: int) -> str:
    """A stamp in seconds, exact to the nanosecond."""
    return f"{ns // NS_PER_S}.{ns % NS_PER_S:09d}"
