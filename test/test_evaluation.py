"""``dmp-kick eval --quick``: it runs, and its table agrees with its raw numbers and the rule."""

import dataclasses
import json
import math

import numpy as np
import pytest

from dmp_kick.cli import main
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.kick_geometry import Workspace, foot_overlap
from dmp_kick.core.pelvis import METHODS as PELVIS_METHODS
from dmp_kick.report import evaluation
from dmp_kick.sim.kick_run import KickOutcome
from dmp_kick.sim.workspace import mapped_direction

OUTCOME_FIELDS = [f.name for f in dataclasses.fields(KickOutcome)]


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    """One quick evaluation through the CLI (2 worker processes): (out dir, JSON, markdown)."""
    out = tmp_path_factory.mktemp("eval")
    assert main(["eval", "--quick", "--out", str(out)]) == 0
    data = json.loads((out / "evaluation.json").read_text(encoding="utf-8"))
    return out, data, (out / "EVALUATION.md").read_text(encoding="utf-8")


def table_after(markdown, heading):
    """Rows (lists of cells) of the first markdown table after ``heading``."""
    lines = markdown.splitlines()
    start = lines.index(heading)
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("|"):
            rows.append([cell.strip() for cell in line.strip("|").split(" | ")])
        elif rows:
            break
    return rows[0], rows[2:]  # header, body (the separator row dropped)


def measured_outcome(row):
    values = dict(row["outcome"])
    # JSON has no infinity: an undefined margin (no single-support sample) is stored as null.
    if values["min_cop_margin"] is None:
        values["min_cop_margin"] = math.inf
    return KickOutcome(**{name: values[name] for name in OUTCOME_FIELDS})


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_quick_run_writes_the_report_and_figures(quick):
    out, data, markdown = quick
    meta = data["meta"]
    assert meta["quick"] and meta["workers"] == 2
    assert meta["command"].startswith("dmp-kick eval --quick")
    for key in ("date", "commit", "machine", "runtime_s"):
        assert meta[key]
    assert meta["machine"]["cpu"] and meta["machine"]["logical_cores"] >= 1
    assert meta["commit"] in markdown and meta["command"] in markdown
    for relative in data["figures"]["files"].values():
        image = out / relative
        assert image.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert f"]({relative})" in markdown
    balls = [tuple(b) for b in data["balls"]]
    assert balls == [tuple(b) for b in evaluation.FIGURE_BALLS]
    assert len(data["kicks"]) == len(balls) * len(evaluation.METHODS)
    assert len(data["robustness"]) == len(balls) * len(evaluation.ROBUSTNESS)


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_every_success_flag_is_the_rule_applied_to_the_reported_numbers(quick):
    _, data, _ = quick
    for row in data["kicks"] + data["robustness"]:
        if row["planned"]:
            assert row["success"] == measured_outcome(row).success, row
            assert row["reason"] == ""
        else:
            assert row["success"] is False and row["outcome"] is None
            assert row["reason"], row


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_per_method_success_rate_equals_the_count_in_the_table(quick):
    _, data, markdown = quick
    header, body = table_after(markdown, evaluation.KICK_TABLE_HEADING)
    method, success = header.index("method"), header.index("success")
    assert len(body) == len(data["kicks"])
    rate_header, summary = table_after(markdown, evaluation.RATE_TABLE_HEADING)
    rates = {cells[0]: cells[rate_header.index("success")] for cells in summary}
    for name in evaluation.METHODS:
        rows = [cells for cells in body if cells[method] == name]
        table_count = sum(cells[success] == "yes" for cells in rows)
        json_count = sum(r["success"] for r in data["kicks"] if r["method"] == name)
        assert table_count == json_count == data["method_rates"][name]["success"]
        assert rates[name].startswith(f"{table_count}/{len(rows)} ")


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_robustness_rates_equal_the_rows(quick):
    _, data, _ = quick
    for condition in evaluation.ROBUSTNESS:
        rows = [r for r in data["robustness"] if r["condition"] == condition.name]
        entry = data["condition_rates"][condition.name]
        assert entry["kicks"] == len(rows)
        assert entry["success"] == sum(r["success"] for r in rows)
        assert entry["refused"] == sum(not r["planned"] for r in rows)


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_demonstration_summary_counts_its_balls(quick):
    _, data, _ = quick
    assert [d["style"] for d in data["demonstrations"]] == list(evaluation.DEMONSTRATION_STYLES)
    for demo in data["demonstrations"]:
        rows, summary = demo["balls"], demo["summary"]
        tolerance = evaluation.ZMP_OUTSIDE_TOLERANCE
        outside = [
            r for r in rows if r["none"]["planned"] and r["none"]["zmp_violation"] > tolerance
        ]
        assert summary["demo_outside"] == len(outside)
        assert summary["qp_inside_where_demo_outside"] == sum(
            r["qp"]["planned"] and r["qp"]["zmp_violation"] <= tolerance for r in outside
        )


def test_workspace_grid_spans_both_boxes():
    workspace = Workspace()
    balls = np.array(evaluation.workspace_grid(workspace, 5))
    assert len(balls) == 50
    right, left = balls[:25], balls[25:]
    np.testing.assert_allclose(left, right * [1.0, -1.0])
    assert right[:, 0].min() == workspace.x_min and right[:, 0].max() == workspace.x_max
    assert right[:, 1].min() == workspace.y_min and right[:, 1].max() == workspace.y_max


def test_unscaled_leg_mass_refit_is_the_calibrated_model():
    nominal = calibrated_com_model()[0]
    refit = evaluation.leg_mass_model(1.0)
    for name, value in dataclasses.asdict(nominal).items():
        assert getattr(refit, name) == pytest.approx(value, rel=1e-9, abs=1e-12)
    heavier = evaluation.leg_mass_model(1.1)
    assert heavier.k2 > nominal.k2 and heavier.k4 > nominal.k4  # the swinging leg weighs more


def test_the_evaluation_lists_every_pelvis_method_and_refuses_an_unknown_one(tmp_path):
    assert evaluation.METHODS == PELVIS_METHODS
    with pytest.raises(ValueError, match=r"unknown method\(s\) \['lqr'\]"):
        evaluation.run_evaluation(tmp_path, quick=True, methods=["qp", "lqr"])
    assert not (tmp_path / "EVALUATION.md").exists()


def test_best_reading_has_the_most_successes_then_plans_then_least_deviation():
    def row(method, success, planned=True, deviation=0.001):
        return {
            "method": method,
            "success": success,
            "planned": planned,
            "pelvis_deviation_rms": deviation if planned else None,
        }

    rows = [row("qp", True), row("paper-start", False, planned=False)]
    assert evaluation.best_reading(rows[:1]) is None
    rows += [row("paper-nearest", True), row("paper-backward", True, deviation=0.0005)]
    assert evaluation.best_reading(rows) == "paper-backward"
    rows += [row("paper-nearest", False)]
    assert evaluation.best_reading(rows) == "paper-nearest"


@pytest.mark.slow  # the quick evaluation behind the fixture takes ~40 s
def test_the_robustness_section_is_its_study_s_numbers(quick):
    out, data, markdown = quick
    study = data["robustness_study"]
    assert "## Robustness: randomised robots, pushes, a moved ball" in markdown
    randomized = study["parts"]["randomized/qp"]
    assert randomized["kicks"] == study["config"]["randomized"] == 2
    rows = [json.loads(line) for line in (out / "robustness_eval.jsonl").open()][1:]
    assert randomized["success"] == sum(r["success"] for r in rows if r["part"] == "randomized")
    failed = [json.loads(line) for line in (out / "robustness_failures.jsonl").open()]
    # The quick study's parts have fewer kicks than the 25 failures listed per part.
    assert len(failed) == sum(not r["success"] for r in rows)
    assert set(study["pushes"]) == {f"qp/{d}" for d in ("front", "back", "outward", "inward")}


def test_region_balls_span_the_served_cells_of_each_foot_unseen():
    """25 balls per foot over a region: each in (the nearest cell of) a served place, no two
    in one cell while cells remain, the left foot's drawn apart and mirrored, one seed one
    draw."""
    from dmp_kick.core.workspace_map import load_workspace_map
    from dmp_kick.resources import default_workspace_file

    workspace = load_workspace_map(default_workspace_file())
    straight = int(np.argmin(np.abs(workspace.directions)))
    places = workspace.served_places(straight)
    cell = (0.01, 0.01)
    balls = np.array(evaluation.region_balls(places, cell, 25, seed=3))
    assert balls.shape == (50, 2)
    right, left = balls[:25], balls[25:] * [1.0, -1.0]
    for group in (right, left):
        nearest = np.round(group / 0.01) * 0.01
        served = {tuple(np.round(p, 3)) for p in places}
        assert all(tuple(np.round(n, 3)) in served for n in nearest)
        assert len({tuple(np.round(n, 3)) for n in nearest}) == 25
        # Spanning: the picks reach both ends of the region in x and y (one cell of slack).
        assert group[:, 0].min() < places[:, 0].min() + 0.01
        assert group[:, 0].max() > places[:, 0].max() - 0.01
        assert group[:, 1].min() < places[:, 1].min() + 0.01
        assert group[:, 1].max() > places[:, 1].max() - 0.01
    assert not np.allclose(right, left)  # drawn apart, not mirrors
    assert evaluation.region_balls(places, cell, 25, seed=3) == [tuple(b) for b in balls]
    # None lies in a resting foot, the toe cells' included (x 0.15: up to 4.9 mm nearer).
    assert all(foot_overlap(ball, "right") is None for ball in np.vstack([right, left]))


def test_a_region_ball_drawn_into_the_toe_moves_ahead_until_it_clears_it():
    toe_cell = np.array([[0.15, -0.05]])
    drawn = [evaluation.region_balls(toe_cell, (0.01, 0.01), 1, seed)[0] for seed in range(40)]
    assert all(foot_overlap(np.array(ball), "right") is None for ball in drawn)
    # The toe (99.4 mm ahead) plus the ball radius: about 0.149 m. Offsets reach 0.1451 m, and
    # each of those balls stops within its 0.5 mm step of the toe's edge.
    moved = [(x, y) for x, y in drawn if foot_overlap(np.array([x - 0.0005, y]), "right")]
    assert len(moved) >= 5
    assert all(0.1485 < x < 0.1500 for x, _ in moved)


def test_the_direction_section_counts_its_requests(quick):
    _, data, markdown = quick
    from dmp_kick.core.workspace_map import load_workspace_map
    from dmp_kick.resources import default_workspace_file

    workspace = load_workspace_map(default_workspace_file())
    rows = data["directions"]
    drawn = data["meta"]["workspace"]["direction_balls"]
    groups = [(d, r) for d in evaluation.DIRECTION_DEGREES for r in evaluation.DIRECTION_DISTANCES]
    assert list(drawn) == [f"{d:+d} {r:g}" for d, r in groups]
    methods = len(evaluation.DIRECTION_METHODS)
    assert len(rows) == methods * sum(len(b) for feet in drawn.values() for b in feet.values())
    # Each group's requests are kicked, by the foot it was drawn for, from the balls drawn
    # where the map serves that direction (a left kick's mirrored: right-kick frame).
    for (degrees, distance), feet in zip(groups, drawn.values(), strict=True):
        for foot, balls in feet.items():
            mirror = 1 if foot == "right" else -1
            index = mapped_direction(workspace, degrees * mirror)
            for x, y in balls:
                assert workspace.code(index, (x, mirror * y)) == "o"
            asked = [
                r
                for r in rows
                if math.isclose(r["requested_direction"], math.radians(degrees))
                and r["requested_distance"] == distance
                and r["kick_side"] == foot
            ]
            assert sorted({(r["ball_x"], r["ball_y"]) for r in asked}) == sorted(map(tuple, balls))
    header, body = table_after(markdown, evaluation.DIRECTION_METHOD_HEADING)
    assert [r[0] for r in body] == list(evaluation.DIRECTION_METHODS)
    for row in body:
        group = [r for r in rows if r["method"] == row[0]]
        kicked = [r for r in group if r["outcome"] is not None]
        assert int(row[header.index("requests")]) == len(group)
        assert int(row[header.index("kicked")]) == len(kicked)
    # A served request that was kicked left within its direction error as reported.
    for r in (r for r in rows if r["outcome"] is not None):
        measured = r["outcome"]["ball_direction"]
        assert math.remainder(measured - r["requested_direction"], math.tau) == pytest.approx(
            r["direction_error"]
        )
