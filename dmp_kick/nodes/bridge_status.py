"""The status values both bridges (``sim_bridge``, ``lola_bridge``) report about a trajectory."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dmp_kick.core.kick_control import NAMES, NS_PER_S, Execution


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
