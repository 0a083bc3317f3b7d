"""The robustness study: streamed to disk, resumed after an interruption, the same table on a
Ray cluster as on the process pool, a recorded kick rerun alone, and the numbers of its
summaries (confidence bounds, push bisection, failure attribution)."""

from __future__ import annotations

import json
from typing import ClassVar

import numpy as np
import pytest

from dmp_kick.cli import main
from dmp_kick.core.kick_geometry import foot_overlap
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.report.robustness import (
    BallRegion,
    KickWorker,
    PoolBackend,
    RayBackend,
    StudyConfig,
    Task,
    attribution,
    lower_bound,
    read_stream,
    render_markdown,
    run_study,
    summarize,
    worker_setup,
)
from dmp_kick.sim.kick_run import MAX_SOLE_TILT
from dmp_kick.sim.randomize import RobotSample
from dmp_kick.sim.trial import PUSH_DIRECTIONS, BallMove, KickTrial, Push

# Kicks only, no pushes: the parts that need no bisection.
SMALL = StudyConfig(
    seed=11, randomized=4, delay=1, moved=1, push_trials=0, methods=("qp",), push_methods=()
)


def table(rows: list[dict]) -> dict[str, tuple]:
    """What a study's table is made of, per kick: success and the measured numbers."""
    return {r["key"]: (r["success"], json.dumps(r["outcome"], sort_keys=True)) for r in rows}


class Interrupted(Exception):
    pass


class CutShort(PoolBackend):
    """The pool, interrupted (as by Ctrl-C or a killed machine) after ``after`` kicks."""

    def __init__(self, workers, setup, after: int) -> None:
        super().__init__(workers, setup)
        self.after = after

    def run(self, tasks):
        for done, result in enumerate(super().run(tasks)):
            if done == self.after:
                raise Interrupted
            yield result


@pytest.fixture(scope="module")
def straight(tmp_path_factory) -> list[dict]:
    path = tmp_path_factory.mktemp("study") / "straight.jsonl"
    return run_study(SMALL, path, workers=1).rows


def test_an_interrupted_study_resumes_and_gives_the_same_table(straight, tmp_path) -> None:
    path = tmp_path / "stream.jsonl"
    with pytest.raises(Interrupted):
        run_study(SMALL, path, workers=1, backend_factory=lambda w, s: CutShort(w, s, 3))
    header, rows = read_stream(path)
    assert len(rows) == 3 and header["settings"]["seed"] == SMALL.seed
    # Each kick was on disk as soon as it finished; the rerun runs only the other three.
    ran: list[str] = []

    class Counting(PoolBackend):
        def run(self, tasks):
            ran.extend(t.key for t in tasks)
            return super().run(tasks)

    study = run_study(SMALL, path, workers=1, resume=True, backend_factory=Counting)
    assert len(ran) == 3 and not set(ran) & {r["key"] for r in rows}
    assert study.meta["resumed_kicks"] == 3
    assert table(study.rows) == table(straight)
    # Another seed is another study: not resumed into this one.
    with pytest.raises(ValueError, match="other settings"):
        run_study(StudyConfig(seed=12, randomized=1), path, resume=True)


@pytest.mark.slow  # a local Ray cluster and 20 kicks on it, ~40 s
def test_on_a_local_ray_cluster_the_seed_gives_the_same_table(straight, tmp_path) -> None:
    config = StudyConfig(
        seed=SMALL.seed, randomized=20, delay=0, moved=0, push_trials=0, methods=("qp",),
        push_methods=(),
    )  # fmt: skip
    study = run_study(
        config,
        tmp_path / "ray.jsonl",
        workers=2,
        backend_factory=lambda w, s: RayBackend("local", w, s),
    )
    assert study.meta["backend"] == "Ray"
    assert len(study.rows) == 20
    randomized = {k: v for k, v in table(straight).items() if k.startswith("randomized")}
    assert randomized and {k: table(study.rows)[k] for k in randomized} == randomized


def test_a_recorded_kick_is_rerun_alone_with_the_same_outcome(straight, tmp_path, capsys):
    path = tmp_path / "one.jsonl"
    path.write_text(json.dumps(straight[0]) + "\n", encoding="utf-8")
    assert main(["rerun", str(path), straight[0]["key"], "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["reproduced"] and result["rerun"]["outcome"] == straight[0]["outcome"]
    assert main(["rerun", str(path), "no-such-kick"]) != 0
    assert "no kick 'no-such-kick' in the file (1 kicks)" in capsys.readouterr().err


def test_a_kick_on_a_sloped_floor_keeps_its_support_sole_flat_on_it() -> None:
    """A floor sloped by 0.86° and nothing else (randomised kick 112 of seed 1, its slope
    alone): with the sole levelled against gravity, not the floor, it was tipped onto its edge
    (31°) and the robot fell."""
    trial = KickTrial((0.1646, -0.0451), "qp", RobotSample(floor_tilt=(-0.00557, 0.01391)))
    _, row = KickWorker(worker_setup(["qp"])).run(Task("slope", "randomized", 0, trial))
    assert row["success"], row
    assert row["outcome"]["max_sole_tilt"] < 0.5 * MAX_SOLE_TILT


def test_the_balls_lie_inside_the_served_region_by_the_margin() -> None:
    """The cells a kick plans from (27 of a 1 cm grid, one hole) eroded by 1 cm keep those whose
    3 × 3 neighbourhood is all such cells; drawn balls lie in them, 1 cm clear of the resting
    toe too, both feet."""
    rows = ["sooooss", "soooooo", "soooxoo", "soooooo", "soooooo"]
    codes = tuple(tuple(r.replace("x", "s") for r in rows) if d == 0.0 else ("s" * 7,) * 5
                  for d in (-0.5, 0.0, 0.5))  # fmt: skip
    workspace_map = WorkspaceMap(
        xs=(0.15, 0.16, 0.17, 0.18, 0.19),
        ys=tuple(round(-0.07 + 0.01 * j, 2) for j in range(7)),
        directions=(-0.5, 0.0, 0.5),
        codes=codes,
        strike=(),
        direction_law=(),
    )
    places = np.array(
        [(x, y) for i, x in enumerate(workspace_map.xs) for j, y in enumerate(workspace_map.ys)
         if rows[i][j] == "o"]
    )  # fmt: skip
    region = BallRegion.from_places(workspace_map, places, 0.01)
    assert set(region.centres) == {(0.16, -0.05), (0.17, -0.05), (0.18, -0.05)}
    # The kicking foot's toe is 50 mm (the ball's radius) from a ball at x = 0.1492 m:
    # 10 mm more keeps x ≥ 0.1592, 4 mm of the first cell's 10 along x.
    assert region.area == pytest.approx(3e-4 - 0.4e-4)
    assert region.clear_of_feet((0.1595, -0.05)) and not region.clear_of_feet((0.158, -0.05))
    assert foot_overlap(np.array([0.158, -0.05]), "right") is None  # clear without the margin
    why = foot_overlap(np.array([0.158, -0.05]), "right", 0.01)
    assert why is not None and "less than the ball radius and 10 mm" in why
    # Not eroded: 27 cells, less the parts of those at x = 0.15 the toes reach into.
    assert BallRegion.from_places(workspace_map, places, 0.0).area == pytest.approx(25.46e-4)
    rng = np.random.default_rng(3)
    balls = [region.draw(rng) for _ in range(400)]
    assert all(region.contains((x, -abs(y))) for x, y in balls)
    assert min(x for x, _ in balls) >= 0.159
    assert 150 < sum(y > 0.0 for _, y in balls) < 250  # either foot
    assert not region.contains((0.17, -0.04))
    with pytest.raises(ValueError, match="region is empty"):
        BallRegion.from_places(workspace_map, places, 0.03)


def test_the_lower_bound_is_clopper_pearson() -> None:
    assert lower_bound(98, 100) == pytest.approx(0.93838, abs=1e-5)
    assert lower_bound(100, 100) == pytest.approx(0.05 ** (1 / 100), abs=1e-12)
    assert lower_bound(0, 10) == 0.0


def _push_row(task: Task, threshold: float) -> tuple[str, dict]:
    """A kick that falls when the push exceeds ``threshold`` (kick 0 already a little below)."""
    push = task.trial.push
    limit = threshold * (0.8 if task.index == 0 else 1.0)
    fell = push.impulse > limit
    return task.key, {
        "key": task.key, "part": "push", "index": task.index, "trial": task.trial.to_dict(),
        "outcome": {"fell": fell}, "success": not fell,
    }  # fmt: skip


class Thresholds:
    """A backend whose kicks fall beyond a known impulse per direction, to check the search."""

    name = "thresholds"
    workers = 1
    limits: ClassVar[dict[str, float]] = {
        "front": 1.3, "back": 0.6, "outward": 3.0, "inward": 0.05
    }  # fmt: skip

    def __init__(self, workers, setup) -> None:
        pass

    def run(self, tasks):
        return (_push_row(t, self.limits[t.trial.push.direction]) for t in tasks)

    def close(self) -> None:
        pass


def test_the_push_bisection_finds_the_largest_impulse_95_percent_survive(tmp_path) -> None:
    config = StudyConfig(
        seed=1, randomized=0, delay=0, moved=0, push_trials=20, push_steps=4, push_max=2.0,
        methods=("qp",), push_methods=("qp",),
    )  # fmt: skip
    study = run_study(config, tmp_path / "p.jsonl", backend_factory=Thresholds)
    found = {s["direction"]: s for s in study.pushes.values()}
    assert set(found) == set(PUSH_DIRECTIONS)
    # 19 of 20 survive up to the threshold (kick 0 falls from 0.8 of it): the largest level
    # at or below it on the 2/16 N s grid.
    assert found["front"]["survived"] == 1.25 and found["front"]["failed"] == 1.375
    assert found["back"]["survived"] == 0.5 and found["back"]["failed"] == 0.625
    assert found["outward"]["survived"] == 2.0 and found["outward"]["failed"] is None
    assert found["inward"]["survived"] == 0.0 and found["inward"]["failed"] == 0.125
    lines = "\n".join(render_markdown(study, summarize(study)))
    assert "| `qp` | front | 1.25 | 1.38 |" in lines
    assert "| side push survived (worse side) | 0.00 N·s | ≥ 0.5 N·s | **no** |" in lines


def test_the_attribution_names_the_parameter_the_failures_share() -> None:
    # 200 kicks with a delay spread evenly over 0..30 ms and a friction that does not matter:
    # the kicks with more than 29 ms fail (the top 3 %).
    rows = [
        {
            "success": 30.0 * i / 199 <= 29.0,
            "features": {"delay": 30.0 * i / 199, "friction": (i * 37) % 200 / 100},
        }
        for i in range(200)
    ]
    ranked = attribution(rows)
    failures = sum(not r["success"] for r in rows)
    assert ranked[0]["feature"] == "delay"
    assert ranked[0]["failures"] == failures == 7
    assert ranked[0]["above"] == 7 and ranked[0]["share"] == 1.0
    assert ranked[0]["lift"] == pytest.approx(10.0)
    assert ranked[1]["feature"] == "friction" and ranked[1]["lift"] < 2.0


def test_a_push_and_a_moved_ball_happen_in_the_simulated_kick() -> None:
    worker = KickWorker(worker_setup(("qp",)))
    ball = (0.17, -0.05)

    def run(name: str, trial: KickTrial) -> dict:
        return worker.run(Task(name, "test", 0, trial))[1]

    calm = run("calm", KickTrial(ball, "qp", push=Push("front", 0.0, 0.5)))
    pushed = run("pushed", KickTrial(ball, "qp", push=Push("front", 2.0, 0.5)))
    assert not calm["outcome"]["fell"] and pushed["outcome"]["fell"]
    moved = run("moved", KickTrial(ball, "qp", move=BallMove((-0.005, 0.02), 0.3)))
    assert moved["replan"] == "switched"
    # The foot reached the re-planned contact and the ball went off.
    assert moved["outcome"]["foot_ball_error"] < 0.015
    assert moved["outcome"]["ball_travel"] > 0.3
