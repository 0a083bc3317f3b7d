"""The power kick's balance over a fixed sweep of balls and contact speeds, in MuJoCo.

18 balls (x 0.16, 0.1725, 0.185 m, |y| 0.03, 0.045, 0.06 m in ``base_footprint``, either foot)
x 5 contact speeds (0.45-1.45 m/s) x the pelvis methods asked for (``qp`` and ``none``): each
kick is planned with the shipped primitive at that contact speed, run by
:func:`~dmp_kick.sim.kick_run.execute_plan` and judged by
:func:`~dmp_kick.sim.kick_run.kick_outcome` (the evaluation's success rule). The plan's support
transition and the support ankle's torque feed-forward can be set, to compare settings of the
balance (docs/MODEL.md quotes a run)::

    python -m dmp_kick.report.balance_sweep --out sweep.json \\
        [--support-transition 0.4] [--feedforward 1.0] [--methods qp,none] [--processes 2]

It prints per method the kicks served, successful and refused, and the CoP share's spread; the
JSON holds one row per kick.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np

from dmp_kick.core.balance import BalanceGains
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.plan import KickPlanner, PlanOptions
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.resources import default_primitive_file
from dmp_kick.sim.kick_run import MIN_COP_SHARE, execute_plan, kick_outcome
from dmp_kick.sim.world import NaoWorld

BALLS = tuple(
    (x, side * y) for x in (0.16, 0.1725, 0.185) for y in (0.03, 0.045, 0.06) for side in (-1, 1)
)
CONTACT_SPEEDS = (0.45, 0.7, 0.95, 1.2, 1.45)  # m/s
#: s: the ball's roll after the kick that is simulated: the outcome needs its start, not its rest.
ROLL_TIME = 2.0


@dataclass(frozen=True)
class Setting:
    """What the sweep varies besides the kick: the plan's support transition (s) and the share
    of the support ankle's torque fed forward."""

    support_transition: float = PlanOptions().support_transition
    feedforward: float = BalanceGains().ankle_torque_ff


@cache
def _planner(method: str, support_transition: float) -> KickPlanner:
    options = PlanOptions(method=method, support_transition=support_transition)
    return KickPlanner(load_primitive(default_primitive_file()), options)


def run_kick(
    method: str, ball: tuple[float, float], contact_speed: float, setting: Setting
) -> dict[str, object]:
    """One kick's row: the task, then the outcome's numbers and success, or the refusal."""
    row: dict[str, object] = {"method": method, "ball": list(ball), "contact_speed": contact_speed}
    planner = _planner(method, setting.support_transition)
    try:
        plan = planner.plan([*ball, 0.05], contact_speed=contact_speed)
    except BallRefused as error:
        return row | {"refused": str(error)}
    gains = BalanceGains(ankle_torque_ff=setting.feedforward)
    record = execute_plan(NaoWorld(), plan, gains, roll_time=ROLL_TIME)
    outcome = kick_outcome(record, plan).as_dict()
    return row | {name: np.asarray(value).item() for name, value in outcome.items()}


def _run(task: tuple[str, tuple[float, float], float, Setting]) -> dict[str, object]:
    return run_kick(*task)


def summary(rows: Sequence[dict]) -> dict[str, dict[str, float]]:
    """Per method: kicks, refused, served, successful, fallen, served kicks with a CoP share
    below the rule's, and the CoP share's minimum and median over the served kicks."""
    table = {}
    for method in dict.fromkeys(row["method"] for row in rows):
        mine = [row for row in rows if row["method"] == method]
        served = [row for row in mine if "refused" not in row]
        shares = [row["cop_share_inside"] for row in served]
        table[method] = {
            "kicks": len(mine),
            "refused": len(mine) - len(served),
            "served": len(served),
            "success": sum(bool(row["success"]) for row in served),
            "fell": sum(bool(row["fell"]) for row in served),
            "cop_share_low": sum(share < MIN_COP_SHARE for share in shares),
            "cop_share_min": float(min(shares, default=np.nan)),
            "cop_share_median": float(np.median(shares)) if shares else np.nan,
        }
    return table


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, help="JSON file of the rows")
    parser.add_argument("--methods", default="qp,none")
    parser.add_argument("--support-transition", type=float, default=Setting.support_transition)
    parser.add_argument("--feedforward", type=float, default=Setting.feedforward)
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args(argv)
    setting = Setting(args.support_transition, args.feedforward)
    tasks = [
        (method, ball, speed, setting)
        for method in args.methods.split(",")
        for ball in BALLS
        for speed in CONTACT_SPEEDS
    ]
    with multiprocessing.get_context("spawn").Pool(args.processes) as pool:
        rows = pool.map(_run, tasks, chunksize=4)
    with open(args.out, "w") as stream:
        json.dump({"setting": vars(setting), "rows": rows}, stream, indent=1)
    for method, line in summary(rows).items():
        print(
            f"{method}: {line['success']}/{line['served']} served kicks successful"
            f" ({line['refused']} of {line['kicks']} refused), fell {line['fell']},"
            f" CoP share < {MIN_COP_SHARE} {line['cop_share_low']},"
            f" min {line['cop_share_min']:.3f}, median {line['cop_share_median']:.3f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
