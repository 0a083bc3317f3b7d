"""Reference plans for test_plan_reference.py: balls, targets and what the planner made of them.

The cases are random balls over the whole workspace (both feet, seed ``SEED``) for every kick
type the planner serves: the power primitive with and without a target (through a distance
calibration) and at its demonstrated contact speed (without one: some balls are refused), the
instep and the quick primitive (learned from the shipped demonstrations, no calibration). The
primitives and the calibration are copies kept here, so the reference pins the planner, not the
shipped data. Regenerate it only where a change of the plans is meant (and say so in the
commit)::

    python test/plan_reference.py

Each case keeps the plan's joint angles, pelvis, ZMP, its momentum correction and its bounds, or
the refusal's message.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np

from dmp_kick.core.distance import load_calibration
from dmp_kick.core.kick_geometry import BallRefused, Workspace
from dmp_kick.core.plan import KickPlan, KickPlanner, PlanOptions
from dmp_kick.core.primitive_io import load_primitive

DIRECTORY = Path(__file__).resolve().parent / "data" / "plan_reference"
REFERENCE = DIRECTORY / "plans.npz"
SEED = 20261217
#: (kick, primitive file, with a calibration, with targets, balls)
KICKS = (
    ("power", "power.yaml", True, False, 5),
    ("power_target", "power.yaml", True, True, 5),
    ("instep", "instep.yaml", False, False, 3),
    ("quick", "quick.yaml", False, False, 3),
    ("power_demonstrated", "power.yaml", False, False, 3),
)
#: The workspace box the balls are drawn from and planned in (the default box of the day).
BOX = Workspace(x_min=0.16, x_max=0.20, y_min=-0.06, y_max=-0.025)
#: What a plan is compared by.
FIELDS = ("joint_positions", "pelvis", "zmp", "zmp_correction", "zmp_lower", "zmp_upper")


@dataclasses.dataclass(frozen=True)
class Case:
    kick: str
    ball: tuple[float, float, float]
    target: tuple[float, float] | None


def options() -> PlanOptions:
    """The options the reference was made with: the defaults of the day, each field given."""
    stored = json.loads((DIRECTORY / "options.json").read_text())
    return PlanOptions(**stored, workspace=BOX)


def cases() -> list[Case]:
    """The balls (and targets) of every kick, drawn from ``SEED``."""
    rng = np.random.default_rng(SEED)
    workspace = BOX
    drawn = []
    for kick, _, _, targeted, count in KICKS:
        for _ in range(count):
            x = float(rng.uniform(workspace.x_min, workspace.x_max))
            y = float(rng.uniform(workspace.y_min, workspace.y_max) * rng.choice([-1.0, 1.0]))
            target = None
            if targeted:
                distance = float(rng.uniform(1.0, 3.0))
                direction = float(rng.uniform(-0.6, 0.6))
                target = (x + distance * np.cos(direction), y + distance * np.sin(direction))
            drawn.append(Case(kick, (x, y, 0.05), target))
    return drawn


def planners() -> dict[str, KickPlanner]:
    """One planner per kick type, from the copies in ``DIRECTORY``."""
    calibration = load_calibration(DIRECTORY / "calibration.yaml")
    built = {}
    for kick, file, calibrated, _, _ in KICKS:
        primitive = load_primitive(DIRECTORY / file)
        built[kick] = KickPlanner(
            primitive, options(), calibration=calibration if calibrated else None
        )
    return built


def plan_case(planner: KickPlanner, case: Case) -> KickPlan | str:
    """The plan of ``case``, or the message of its refusal."""
    try:
        return planner.plan(np.array(case.ball), case.target)
    except BallRefused as error:
        return f"{type(error).__name__}: {error}"


def main() -> None:
    (DIRECTORY / "options.json").write_text(
        json.dumps(
            {
                field.name: getattr(PlanOptions(), field.name)
                for field in dataclasses.fields(PlanOptions)
                if field.name != "workspace"
            },
            indent=1,
        )
        + "\n"
    )
    built = planners()
    arrays: dict[str, np.ndarray] = {}
    for index, case in enumerate(cases()):
        result = plan_case(built[case.kick], case)
        if isinstance(result, str):
            arrays[f"{index}/refused"] = np.array(result)
            print(index, case.kick, result[:100])
            continue
        for name in FIELDS:
            arrays[f"{index}/{name}"] = getattr(result, name)
        print(index, case.kick, "planned", result.kick_side)
    np.savez_compressed(REFERENCE, **arrays)


if __name__ == "__main__":
    main()
