"""The workspace map: where a ball is served in which direction, why not elsewhere, which foot
kicks it; the shipped map holds for the shipped kick and a served ball is kicked as asked."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmp_kick.core.distance import load_calibration
from dmp_kick.core.kick_geometry import BallRefused
from dmp_kick.core.plan import KickPlanner, KickUnreachable, PlanOptions
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.workspace_map import (
    WorkspaceMap,
    WorkspaceMapError,
    load_workspace_map,
    save_workspace_map,
)
from dmp_kick.kick_data import KickData
from dmp_kick.model.nao_table import BALL_RADIUS
from dmp_kick.resources import (
    default_calibration_file,
    default_primitive_file,
    default_workspace_file,
)
from dmp_kick.sim.kick_run import MAX_FOOT_BALL_ERROR, KickOutcome, execute_plan, kick_outcome
from dmp_kick.sim.workspace import CellRun, cell_code, kick_code, kick_places, whole_cells
from dmp_kick.sim.world import NaoWorld

PRIMITIVE = load_primitive(default_primitive_file())
CALIBRATION = load_calibration(default_calibration_file())
SHIPPED = load_workspace_map(default_workspace_file())


def small_map(**changes) -> WorkspaceMap:
    """3 x 4 places (x 0.15..0.17, y -0.06..-0.03), directions -20, 0, +20 degrees."""
    fields = dict(
        xs=(0.15, 0.16, 0.17),
        ys=(-0.06, -0.05, -0.04, -0.03),
        directions=tuple(math.radians(d) for d in (-20, 0, 20)),
        codes=(
            ("ffoo", "oooo", "oool"),
            ("oooo", "oooo", "oooo"),
            ("oooo", "oooa", "oooo"),
        ),
        strike=(0.0,),
        direction_law=(0.0, 1.0, 0.0, 0.0),
    )
    return WorkspaceMap(**(fields | changes))


def test_a_ball_is_served_where_both_directions_around_it_are():
    workspace = small_map()
    assert workspace.refusal((0.16, -0.05), math.radians(10)) is None
    # Nearest cell (0.17, -0.03): served at 0 and +20°, not at -20° (joint limits).
    assert workspace.refusal((0.168, -0.032), math.radians(5)) is None
    why = workspace.refusal((0.168, -0.032), math.radians(-5))
    assert "out of reach of the kicking leg" in why and "-20°" in why
    # The -20° cell of (0.15, -0.06) fell in simulation.
    assert "fell" in workspace.refusal((0.15, -0.06), math.radians(-20))
    assert "off its direction" in workspace.refusal((0.16, -0.03), math.radians(20))


def test_outside_the_grid_and_the_directions_is_refused_by_name():
    workspace = small_map()
    assert "outside the mapped x 0.150..0.170" in workspace.refusal((0.2, -0.05), 0.0)
    assert "outside the mapped -20°..+20°" in workspace.refusal((0.16, -0.05), math.radians(30))


def test_areas_count_the_served_cells():
    workspace = small_map()
    assert workspace.cell_area == pytest.approx(1e-4)
    assert workspace.served_area(0) == pytest.approx(9e-4)
    assert workspace.served_area(1) == pytest.approx(12e-4)
    assert workspace.served_anywhere_area() == pytest.approx(12e-4)
    assert len(workspace.served_places(2)) == 11


def test_a_map_file_round_trips_and_bad_ones_are_refused(tmp_path):
    workspace = small_map()
    path = save_workspace_map(workspace, tmp_path / "map.yaml")
    assert load_workspace_map(path) == workspace
    with pytest.raises(WorkspaceMapError, match="unknown cell codes"):
        small_map(codes=(("ffoo", "oooo", "oooX"), ("oooo",) * 3, ("oooo",) * 3))
    with pytest.raises(WorkspaceMapError, match="3 directions × 3 x rows of 4 y cells"):
        small_map(codes=(("ffoo",),) * 3)
    with pytest.raises(WorkspaceMapError, match="does not exist"):
        load_workspace_map(tmp_path / "missing.yaml")


def test_the_shipped_map_holds_for_the_shipped_kick_and_says_why_not_for_another():
    assert SHIPPED.holds_for(PRIMITIVE, CALIBRATION) is None
    assert "none holds" in SHIPPED.holds_for(PRIMITIVE, None)
    other = small_map()
    assert "another kick primitive" in other.holds_for(PRIMITIVE, CALIBRATION)


def test_the_shipped_map_serves_a_wider_region_than_the_old_box():
    """Issue 13: the hand-set box was 4 x 3.5 = 14 cm² per foot; the measured region is wider
    straight ahead and serves turned kicks both ways."""
    straight = SHIPPED.directions.index(0.0)
    assert 1e4 * SHIPPED.served_area(straight) > 20.0
    assert 1e4 * SHIPPED.served_anywhere_area() > 40.0
    for degrees in (-20, 20):
        index = int(np.argmin(np.abs(np.degrees(SHIPPED.directions) - degrees)))
        assert SHIPPED.served_area(index) > 0.0


def outcome(**changes) -> KickOutcome:
    """A kick that meets every rule of the evaluation's success."""
    fields = dict(
        fell=False,
        foot_ball_error=0.004,
        ball_travel=1.0,
        ball_direction=0.0,
        min_cop_margin=0.009,
        cop_share_inside=1.0,
        max_sole_tilt=math.radians(0.4),
        single_support_samples=60,
        servo_saturation=0.0,
        saturated_servo="",
    )
    return KickOutcome(**(fields | changes))


def test_a_simulated_kick_earns_the_code_of_the_first_rule_it_breaks():
    assert kick_code(outcome(), math.radians(4.9)) == "o"
    assert kick_code(outcome(), math.radians(5.1)) == "a"
    assert kick_code(outcome(foot_ball_error=0.016), math.radians(9.0)) == "m"
    assert kick_code(outcome(fell=True, foot_ball_error=0.03), 0.0) == "f"
    # The 2 m kicks from the outermost -45° cells: direction and contact right, CoP 2.2 mm in
    # (two samples under the margin); one sample under it is the success rule's slack, not the
    # map's.
    assert kick_code(outcome(min_cop_margin=0.0022, cop_share_inside=0.98), 0.0) == "b"
    assert kick_code(outcome(min_cop_margin=0.0044, cop_share_inside=0.99), 0.0) == "b"
    assert kick_code(outcome(min_cop_margin=0.0051), 0.0) == "o"
    assert kick_code(outcome(max_sole_tilt=math.radians(1.5)), 0.0) == "b"
    # The map rolls the ball for a second only: a slow kick's ball is still rolling.
    assert kick_code(outcome(ball_travel=0.1), 0.0) == "o"


def run(distance: float | None, code: str) -> CellRun:
    return CellRun(0, 0, 0, (0.0, 0.0), distance, 0.9, code, False, 0.004, 0.0, 1.0, 0.009, 1.0)


def test_a_cell_is_served_only_if_every_kick_simulated_from_it_is():
    assert cell_code([run(1.0, "o"), run(2.0, "o")]) == "o"
    assert cell_code([run(1.0, "o"), run(2.0, "b")]) == "b"
    assert cell_code([run(1.0, "m"), run(2.0, "a")]) == "m"
    assert cell_code([run(None, "o")]) == "o"
    assert cell_code([run(None, "f")]) == "f"


def planner() -> KickPlanner:
    return KickPlanner(PRIMITIVE, PlanOptions(), calibration=CALIBRATION, workspace_map=SHIPPED)


def test_kick_places_of_whole_cells_plan_from_their_corners_too():
    """A ball lies anywhere in its cell: the evaluation's places may ask every corner. From
    (0.17, -0.04) the +20° 1 m kick plans from the centre, but 4.9 mm farther out the kicking
    ankle's roll leaves its range. From (0.16, -0.03) the straight 1 m kick plans from every
    corner: 4.9 mm nearer the support foot the sole meets the ball off its edge's middle."""
    workspace = small_map(
        codes=(("oooo",) * 3,) * 3,
        strike=SHIPPED.strike,
        direction_law=CALIBRATION.direction_coefficients,
    )
    planner = KickPlanner(
        PRIMITIVE,
        PlanOptions(kick_foot="right"),
        calibration=CALIBRATION,
        workspace_map=workspace,
    )
    turn = math.radians(20.0)
    planned = kick_places(workspace, planner, 20.0, (1.0,))
    centres = {tuple(p) for p in planned.round(3)}
    whole = {tuple(p) for p in whole_cells(workspace, planner, planned, 20.0, (1.0,)).round(3)}
    assert (0.17, -0.04) in centres and (0.17, -0.04) not in whole
    assert whole < centres
    corner = np.array([0.17 + 0.0049, -0.04 - 0.0049, BALL_RADIUS])
    with pytest.raises(KickUnreachable, match="RAnkleRoll"):
        planner.plan(corner, corner[:2] + np.array([math.cos(turn), math.sin(turn)]))
    straight = kick_places(workspace, planner, 0.0, (1.0,))
    assert (0.16, -0.03) in {tuple(p) for p in whole_cells(workspace, planner, straight).round(3)}
    inner = np.array([0.16, -0.0251, BALL_RADIUS])
    assert planner.plan(inner, inner[:2] + np.array([1.0, 0.0])).inward_strike


def test_a_ball_outside_the_map_is_refused_with_its_reason():
    with pytest.raises(BallRefused, match=r"would hit the support foot|out of reach|not served"):
        planner().plan(np.array([0.20, 0.0, BALL_RADIUS]))
    with pytest.raises(BallRefused, match="outside the mapped x"):
        planner().plan(np.array([0.40, -0.05, BALL_RADIUS]))


def test_an_inward_kick_between_the_feet_takes_the_foot_that_serves_it():
    """A ball just left of the middle sent 30° to the left: the right foot kicks it inward when
    the map serves that and not the left foot's outward kick."""
    index = int(np.argmin(np.abs(np.degrees(SHIPPED.directions) - 30)))
    places = SHIPPED.served_places(index)
    inward = places[places[:, 1] > 0.0]
    assert len(inward), "the shipped map serves no right-foot inward kick of a ball at y > 0"
    x, y = inward[0]
    ball = np.array([x, y, BALL_RADIUS])
    target = ball[:2] + 1.0 * np.array([math.cos(math.radians(30)), math.sin(math.radians(30))])
    left_serves = SHIPPED.refusal((x, -y), math.radians(-30)) is None
    plan = planner().plan(ball, target)
    assert plan.kick_side == ("left" if left_serves else "right")


def test_a_served_ball_is_kicked_as_asked_in_the_simulator():
    """One served cell 20° inward of a right kick, far from the straight box: it stands,
    meets the ball and sends it within 5° of the direction asked."""
    index = int(np.argmin(np.abs(np.degrees(SHIPPED.directions) - 20)))
    places = SHIPPED.served_places(index)
    x, y = places[np.argmax(places[:, 1])]  # the nearest the support foot
    ball = np.array([x, y, BALL_RADIUS])
    heading = SHIPPED.directions[index]
    target = ball[:2] + 1.5 * np.array([math.cos(heading), math.sin(heading)])
    plan = planner().plan(ball, target)
    outcome = kick_outcome(execute_plan(NaoWorld(), plan, roll_time=1.0), plan)
    assert not outcome.fell
    assert outcome.foot_ball_error <= MAX_FOOT_BALL_ERROR
    assert abs(math.degrees(outcome.ball_direction - heading)) <= 5.0


def test_a_command_that_needs_the_map_says_why_it_has_none() -> None:
    data = KickData(None, None, ["no workspace map (file missing)"])
    with pytest.raises(
        ValueError, match=r"no workspace map \(file missing\): run dmp-kick workspace"
    ):
        data.required_map()
