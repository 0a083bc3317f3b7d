"""The robustness study (issue 14): randomised robots, a servo delay, pushes and a moved ball.

Parts, each a set of independent kicks (:class:`~dmp_kick.sim.trial.KickTrial`) with balls drawn
uniformly over the cells of the workspace map the default 2 m straight kick is served and
planned from, :data:`BALL_MARGIN` inside their edge (:class:`BallRegion`), of either foot,
planned with the nominal planner:

* ``randomized``: every parameter of :mod:`dmp_kick.sim.randomize` drawn anew per kick (robot,
  floor, ball, and the planner's σ 5 mm ball error);
* ``delay``: the nominal robot with its servos 20 ms late, nothing else changed;
* ``moved``: the nominal robot; after the plan the ball moves by up to 3 cm (to a place inside
  the same region) at an instant at least 150 ms before the planned contact, the planner hears of
  it then, and its re-plan (``core/replan.py``) reaches the robot 50 ms later;
* ``push``: the nominal robot, an impulse on the torso at a random instant of single support,
  front, back, outward and inward (sideways away from / towards the kicking leg). Per method
  and direction a bisection over the impulse finds the largest one that the robot survives
  (does not fall) in ≥ 95 % of ``push_trials`` kicks; every level uses the same balls and
  instants (common random numbers), so the survival share falls with the impulse.

Sample ``i`` of a part comes from ``SeedSequence(seed, spawn_key=(part, i))`` (randomize.py), so
the table of a seed is the same whatever ran it: a process pool on this machine
(:class:`PoolBackend`, the default) or a Ray cluster (:class:`RayBackend`). Ray rather than
Dask.distributed: the kicks need a stateful worker (a MuJoCo world and planners built once, ~2 s,
then ~0.5 s per kick), which Ray's actors are by design, with an ``ActorPool`` that streams
results as they finish; Dask's workers are stateless task runners (state would hide in worker
plugins or globals), and Ray starts a local cluster in one call (``ray.init``), which the test
needs. The engine only schedules: every kick is run by :func:`run_task` either way.

Results stream to a JSON-lines file as they finish (a header line with the study's settings,
then one line per kick: its key, the trial as run, the row); a run told to resume a file with
the same seed (and push range) runs only the kicks that are not in it yet: after an
interruption, or to extend a smaller study (the bisection replays its decisions from the
recorded rows). ``dmp-kick rerun FILE INDEX`` reruns one recorded kick.
"""

from __future__ import annotations

import dataclasses
import json
import math
import multiprocessing
import os
import time
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import numpy as np
from scipy.stats import beta

from dmp_kick.core.cart_table import ComModel
from dmp_kick.core.com_calibration import calibrated_com_model
from dmp_kick.core.kick_geometry import foot_overlap
from dmp_kick.core.plan import KickPlanner, PlanOptions
from dmp_kick.core.primitive import KickPrimitive
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.core.replan import Replanner
from dmp_kick.core.workspace_map import WorkspaceMap
from dmp_kick.kick_data import load_kick_data
from dmp_kick.model.nao_table import leg_joints
from dmp_kick.progress import progress_bar
from dmp_kick.resources import default_primitive_file
from dmp_kick.sim import kick_run
from dmp_kick.sim.randomize import (
    NOMINAL,
    RANGES,
    RandomizedWorld,
    RobotSample,
    draw_robot,
    sample_rng,
)
from dmp_kick.sim.trial import PUSH_DIRECTIONS, BallMove, KickTrial, Push, run_trial
from dmp_kick.sim.workspace import kick_places

PARTS = ("randomized", "delay", "moved", "push")
_STREAM = {part: i + 1 for i, part in enumerate(PARTS)}
#: The servo delay of the ``delay`` part (s).
DELAY = 0.020
#: The largest ball move (m), the least time between the move and the planned contact (s).
MOVE_DISTANCE = 0.03
MOVE_LEAD = 0.15
#: A push level counts as survived when at least this share of its kicks did not fall.
SURVIVAL_SHARE = 0.95
#: One-sided confidence of the success rates' lower bounds.
CONFIDENCE = 0.95
STREAM_FORMAT = 3
#: Kicks of each part run before the pushes (the rest after them).
EARLY_KICKS = 150
#: m: how far inside the edge of the straight kick's served region the balls lie. A robot
#: walks up to a ball to put it in its kick region with its perception error in mind: 2σ of
#: the planner's ball error inside the edge, the ball it is told of lies beyond one edge of
#: the served region with 2.3 % at most.
BALL_MARGIN = 2.0 * RANGES.ball_noise


@dataclass(frozen=True)
class StudyConfig:
    """How many kicks of each part, with which methods; ``seed`` draws every sample."""

    seed: int = 1
    randomized: int = 2000
    delay: int = 150
    moved: int = 150
    push_trials: int = 20
    push_steps: int = 3
    push_max: float = 2.0  # N s: the bisection's upper end
    methods: tuple[str, ...] = ("qp",)  # randomized and delay
    moved_methods: tuple[str, ...] = ("qp",)
    push_methods: tuple[str, ...] = ("qp", "none")

    def to_dict(self) -> dict[str, Any]:
        return {
            k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(self).items()
        }

    @property
    def all_methods(self) -> tuple[str, ...]:
        seen = (*self.methods, *self.moved_methods, *self.push_methods)
        return tuple(dict.fromkeys(seen))


#: The full study (docs/robustness/ROBUSTNESS.md) and the small one of ``make eval``.
FULL_STUDY = StudyConfig()
EVAL_STUDY = StudyConfig(
    randomized=200,
    delay=40,
    moved=40,
    push_trials=10,
    push_steps=3,
    methods=("qp",),
    push_methods=("qp",),
)


@dataclass(frozen=True)
class Task:
    key: str
    part: str
    index: int
    trial: KickTrial


# --- sampling -------------------------------------------------------------------------------


@dataclass(frozen=True)
class BallRegion:
    """Where the study's balls lie (m, right-kick frame; a left kick's mirrored): the cells of
    the workspace map that serve the straight kick and from whose centre the default 2 m kick
    the study asks for is planned (the map serves a cell at the distances whose kicks plan from
    there), kept only where every place within ``margin`` of the cell is such a cell too (an
    erosion by ``margin``), each cell a ``spacing`` rectangle around its centre; a ball is
    drawn ``margin`` clear of the resting feet too (:meth:`draw`)."""

    centres: tuple[tuple[float, float], ...]
    spacing: tuple[float, float]
    margin: float = 0.0

    def __post_init__(self) -> None:
        if not self.centres:
            raise ValueError("the ball region is empty: the workspace map serves no ball there")

    @classmethod
    def from_places(
        cls, workspace_map: WorkspaceMap, places: np.ndarray, margin: float
    ) -> BallRegion:
        """The region of ``places`` (cell centres of the map's grid, m, right-kick frame:
        ``sim.workspace.kick_places``) eroded by ``margin`` (m)."""
        xs, ys = np.asarray(workspace_map.xs), np.asarray(workspace_map.ys)
        served = np.zeros((len(xs), len(ys)), dtype=bool)
        for x, y in places:
            served[int(np.argmin(np.abs(xs - x))), int(np.argmin(np.abs(ys - y)))] = True
        spacing = (float(xs[1] - xs[0]), float(ys[1] - ys[0]))
        # A cell grown by the margin reaches this many neighbours each way (the grid's
        # outside is not served).
        reach = [math.ceil(margin / step - 1e-9) for step in spacing]
        padded = np.pad(served, [(r, r) for r in reach], constant_values=False)
        kept = np.ones_like(served)
        for dx in range(-reach[0], reach[0] + 1):
            for dy in range(-reach[1], reach[1] + 1):
                kept &= padded[
                    reach[0] + dx : reach[0] + dx + served.shape[0],
                    reach[1] + dy : reach[1] + dy + served.shape[1],
                ]
        centres = tuple((float(xs[i]), float(ys[j])) for i, j in np.argwhere(kept))
        return cls(centres, spacing, margin)

    @property
    def area(self) -> float:
        """m² of one foot's region: of its cells, the share of a 1 mm lattice :meth:`draw` keeps."""
        steps = [max(1, round(s / 1e-3)) for s in self.spacing]
        offsets = [
            ((np.arange(n) + 0.5) / n - 0.5) * s for n, s in zip(steps, self.spacing, strict=True)
        ]
        kept = sum(
            self.clear_of_feet((x + dx, y + dy))
            for x, y in self.centres
            for dx in offsets[0]
            for dy in offsets[1]
        )
        return kept / (steps[0] * steps[1]) * self.spacing[0] * self.spacing[1]

    def contains(self, ball_right: tuple[float, float]) -> bool:
        """Whether a (right-kick frame) place lies in a cell of the region."""
        return any(
            abs(ball_right[0] - x) <= 0.5 * self.spacing[0]
            and abs(ball_right[1] - y) <= 0.5 * self.spacing[1]
            for x, y in self.centres
        )

    def draw(self, rng: np.random.Generator) -> tuple[float, float]:
        """A ball uniformly over the region of the right foot or its left mirror (either with
        probability ½); a place less than ``margin`` clear of a resting foot (a cell at the toe)
        is drawn again: the map's cells do not follow the toe's outline, and a ball the
        planner is told lies in the toe is refused (20 of the 68 failures of the study of
        6b63f7c, drawn clear of the toe by less than the ball error)."""
        while True:
            x, y = self.centres[int(rng.integers(len(self.centres)))]
            x += float(rng.uniform(-0.5, 0.5)) * self.spacing[0]
            y += float(rng.uniform(-0.5, 0.5)) * self.spacing[1]
            if self.clear_of_feet((x, y)):
                break
        return (float(x), float(y) if rng.integers(2) == 0 else float(-y))

    def clear_of_feet(self, ball_right: tuple[float, float]) -> bool:
        """Whether a (right-kick frame) place lies ``margin`` clear of both resting feet."""
        return foot_overlap(np.array(ball_right), "right", self.margin) is None

    def to_dict(self) -> dict[str, Any]:
        return {
            "centres": [list(c) for c in self.centres],
            "spacing": list(self.spacing),
            "margin": self.margin,
        }


def draw_move(
    rng: np.random.Generator, region: BallRegion, contact_time: float
) -> tuple[tuple[float, float], BallMove]:
    """A ball and its move of ≤ ``MOVE_DISTANCE`` to a place in the same region, at an instant
    uniform in [0, contact − ``MOVE_LEAD``]."""
    ball = region.draw(rng)
    sign = 1.0 if ball[1] < 0.0 else -1.0  # the right region in y < 0
    while True:
        distance = MOVE_DISTANCE * math.sqrt(rng.uniform())  # uniform over the disc
        heading = rng.uniform(-math.pi, math.pi)
        offset = (distance * math.cos(heading), distance * math.sin(heading))
        moved = (ball[0] + offset[0], sign * (ball[1] + offset[1]))
        if region.contains(moved) and region.clear_of_feet(moved):
            break
    instant = rng.uniform(0.0, contact_time - MOVE_LEAD)
    return ball, BallMove((float(offset[0]), float(offset[1])), float(instant))


def part_trial(
    config: StudyConfig,
    part: str,
    index: int,
    actuators: tuple[str, ...],
    contact_time: float,
    region: BallRegion,
) -> KickTrial:
    """Sample ``index`` of ``part`` (its method ``"?"``, set per task)."""
    rng = sample_rng(config.seed, _STREAM[part], index)
    if part == "randomized":
        ball = region.draw(rng)
        return KickTrial(ball, "?", draw_robot(rng, actuators))
    if part == "delay":
        return KickTrial(region.draw(rng), "?", RobotSample(delay=DELAY))
    if part == "moved":
        ball, move = draw_move(rng, region, contact_time)
        return KickTrial(ball, "?", NOMINAL, move=move)
    raise ValueError(f"no independent samples in part {part!r}")


def push_trial(
    config: StudyConfig,
    direction: str,
    index: int,
    impulse: float,
    method: str,
    region: BallRegion,
) -> KickTrial:
    """Kick ``index`` of a push level: its ball and instant are the same at every impulse."""
    rng = np.random.default_rng(
        np.random.SeedSequence(
            config.seed, spawn_key=(_STREAM["push"], PUSH_DIRECTIONS.index(direction), index)
        )
    )
    ball = region.draw(rng)
    return KickTrial(ball, method, NOMINAL, push=Push(direction, impulse, float(rng.uniform())))


def independent_tasks(
    config: StudyConfig, actuators: tuple[str, ...], contact_time: float, region: BallRegion
) -> list[Task]:
    tasks = []
    for part, count, methods in (
        ("randomized", config.randomized, config.methods),
        ("delay", config.delay, config.methods),
        ("moved", config.moved, config.moved_methods),
    ):
        for index in range(count):
            trial = part_trial(config, part, index, actuators, contact_time, region)
            for method in methods:
                key = f"{part}:{method}:{index}"
                tasks.append(Task(key, part, index, dataclasses.replace(trial, method=method)))
    return tasks


def push_key(direction: str, method: str, impulse: float, index: int) -> str:
    return f"push:{direction}:{method}:{impulse:.6f}:{index}"


# --- running one task -----------------------------------------------------------------------


class KickWorker:
    """What a worker builds once (primitive, calibration, planners per method, the world) and
    the kicks it then runs (:meth:`run`)."""

    def __init__(self, setup: Mapping[str, Any]) -> None:
        self.primitive = KickPrimitive.from_dict(setup["primitive"])
        # The shipped calibration and workspace map, as the planner node plans with them.
        data = load_kick_data(self.primitive)
        com_model = ComModel(**setup["com_model"])
        self.planners = {
            m: KickPlanner(
                self.primitive,
                PlanOptions(method=m),
                calibration=data.calibration,
                workspace_map=data.workspace_map,
                com_model=com_model,
            )
            for m in setup["methods"]
        }
        self.replanners = {m: Replanner(p) for m, p in self.planners.items()}
        self.world = RandomizedWorld()
        self.world.apply(NOMINAL)
        self._stand_com = self.world.com()
        self._mass = self.world.robot_mass

    def run(self, task: Task) -> tuple[str, dict[str, Any]]:
        started = time.perf_counter()
        trial = task.trial
        world = self.world
        world.apply(trial.robot)
        shift, mass = world.com() - self._stand_com, world.robot_mass / self._mass - 1.0
        row = run_trial(
            trial, self.world, self.planners[trial.method], self.replanners[trial.method]
        )
        return task.key, {
            "key": task.key,
            "part": task.part,
            "index": task.index,
            "trial": trial.to_dict(),
            "features": features(trial, world.actuators, shift, mass),
            **row,
            "wall_time": time.perf_counter() - started,
        }


_worker: dict[str, KickWorker] = {}


def _init_pool_worker(setup: Mapping[str, Any]) -> None:
    _worker["kicks"] = KickWorker(setup)


def _run_pool_task(task: Task) -> tuple[str, dict[str, Any]]:
    return _worker["kicks"].run(task)


def worker_setup(methods: Sequence[str]) -> dict[str, Any]:
    """The plain data every worker is built from (the shipped primitive, the COM model)."""
    primitive = load_primitive(default_primitive_file())
    return {
        "primitive": primitive.to_dict(),
        "com_model": dataclasses.asdict(calibrated_com_model()[0]),
        "methods": list(methods),
    }


class PoolBackend:
    """A local ``spawn`` process pool (no parent thread or GL state inherited)."""

    name = "process pool"

    def __init__(self, workers: int, setup: Mapping[str, Any]) -> None:
        self.workers = workers
        self._pool = None
        if workers > 1:
            context = multiprocessing.get_context("spawn")
            self._pool = context.Pool(workers, _init_pool_worker, (setup,))
        else:
            _init_pool_worker(setup)

    def run(self, tasks: Sequence[Task]) -> Iterator[tuple[str, dict[str, Any]]]:
        if self._pool is None:
            return map(_run_pool_task, tasks)
        return self._pool.imap_unordered(_run_pool_task, tasks)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool.join()


class RayBackend:
    """Kicks on a Ray cluster: ``workers`` actors, each a :class:`KickWorker`, fed by an
    ``ActorPool``. ``address``: a running cluster's (``auto``, ``ray://host:10001``, or
    ``host:6379``), or ``local`` to start one on this machine with ``workers`` CPUs."""

    name = "Ray"

    def __init__(self, address: str, workers: int, setup: Mapping[str, Any]) -> None:
        import ray
        from ray.util import ActorPool

        self._ray = ray
        self._started = not ray.is_initialized()
        if self._started:
            options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if address == "local":
                ray.init(num_cpus=workers, **options)
            else:
                ray.init(address=address, **options)
        actor = ray.remote(num_cpus=1)(KickWorker)
        self.workers = workers
        self._actors = [actor.remote(setup) for _ in range(workers)]
        self._pool = ActorPool(self._actors)

    def run(self, tasks: Sequence[Task]) -> Iterator[tuple[str, dict[str, Any]]]:
        return self._pool.map_unordered(lambda worker, task: worker.run.remote(task), tasks)

    def close(self) -> None:
        for actor in self._actors:
            self._ray.kill(actor)
        if self._started:
            self._ray.shutdown()


Backend = PoolBackend | RayBackend


# --- features and attribution ---------------------------------------------------------------


def features(
    trial: KickTrial, actuators: Sequence[str], com_shift: np.ndarray, mass_change: float
) -> dict[str, float]:
    """The sampled parameters of a trial as scalars for the failure attribution, in the kick's
    own terms (support and kicking leg, outward = away from the kicking leg); ``com_shift``
    (m, world) and ``mass_change`` (share): the sampled robot's whole-body COM and mass at the
    stand against the nominal robot's."""
    robot = trial.robot
    kick_side = "right" if trial.ball[1] <= 0.0 else "left"
    support_side = "left" if kick_side == "right" else "right"
    outward = 1.0 if kick_side == "right" else -1.0  # +y is away from a right kick

    def mean_scale(scales: Mapping[str, float], side: str) -> float:
        joints = [j for j in leg_joints(side) if j in actuators]
        return float(np.mean([scales.get(j, 1.0) for j in joints]))

    about_x, about_y = robot.floor_tilt
    return {
        "servo delay (ms)": 1000.0 * robot.delay,
        "joint friction (×)": robot.joint_friction,
        "floor friction": robot.floor_friction,
        # A floor turned by +a about x rises towards +y, so it runs downhill towards -y; one
        # turned by +a about y runs downhill towards +x.
        "floor downhill outward (°)": -math.degrees(about_x) * outward,
        "floor downhill forward (°)": math.degrees(about_y),
        "ball mass (g)": 1000.0 * robot.ball_mass,
        "ball diameter (mm)": 2000.0 * robot.ball_radius,
        "ball error forward (mm)": 1000.0 * robot.ball_noise[0],
        "ball error outward (mm)": 1000.0 * robot.ball_noise[1] * outward,
        "robot mass (%)": 100.0 * mass_change,
        "COM shift forward (mm)": 1000.0 * float(com_shift[0]),
        "COM shift outward (mm)": 1000.0 * float(com_shift[1]) * outward,
        "support-leg kp (×)": mean_scale(robot.kp_scale, support_side),
        "support-leg kv (×)": mean_scale(robot.kv_scale, support_side),
        "kicking-leg kp (×)": mean_scale(robot.kp_scale, kick_side),
        "kicking-leg kv (×)": mean_scale(robot.kv_scale, kick_side),
    }


# --- the stream on disk ---------------------------------------------------------------------


class ResultStream:
    """The study's JSON-lines file: a header with its settings, then one kick per line, each
    written (and flushed) as it finishes."""

    def __init__(self, path: Path, header: Mapping[str, Any], resume: bool) -> None:
        self.path = Path(path)
        self.rows: dict[str, dict[str, Any]] = {}
        wanted = dict(header)
        if resume and self.path.exists():
            lines = self.path.read_text(encoding="utf-8").splitlines()
            found = json.loads(lines[0]).get("header") if lines else None
            if found is None or found.get("settings") != wanted.get("settings"):
                raise ValueError(
                    f"{self.path} was written with other settings than these "
                    f"({found.get('settings') if found else 'no header'}); run without "
                    "--resume to start it anew"
                )
            for line in lines[1:]:
                try:
                    row = json.loads(line)
                except json.JSONDecodeError:
                    break  # the last line of an interrupted run may be cut short
                self.rows[row["key"]] = row
            self._file: TextIO = self.path.open("a", encoding="utf-8")
            # A cut last line is dropped: the kick is run again.
            self._file.seek(0, os.SEEK_END)
            self._rewrite_if_cut(lines)
        else:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._file = self.path.open("w", encoding="utf-8")
            self._write({"header": wanted})

    def _rewrite_if_cut(self, lines: list[str]) -> None:
        kept = 1 + len(self.rows)
        if kept < len(lines):
            self._file.close()
            self.path.write_text("\n".join(lines[:kept]) + "\n", encoding="utf-8")
            self._file = self.path.open("a", encoding="utf-8")

    def _write(self, record: Mapping[str, Any]) -> None:
        self._file.write(json.dumps(record, allow_nan=False, default=_plain) + "\n")
        self._file.flush()

    def add(self, row: dict[str, Any]) -> None:
        self.rows[row["key"]] = row
        self._write(row)

    def close(self) -> None:
        self._file.close()


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"not JSON: {type(value).__name__}")


def read_stream(path: Path) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The header and the rows of a study's stream (or of a file of its rows)."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    records = [json.loads(line) for line in lines if line.strip()]
    header = records[0]["header"] if records and "header" in records[0] else {}
    return header, [r for r in records if "key" in r]


# --- the study ------------------------------------------------------------------------------


@dataclass
class Study:
    """A finished study: its settings, rows (in key order) and the push bisections."""

    config: StudyConfig
    rows: list[dict[str, Any]]
    pushes: dict[str, dict[str, Any]]
    meta: dict[str, Any] = field(default_factory=dict)


def run_study(
    config: StudyConfig,
    stream_path: Path,
    *,
    workers: int = 2,
    address: str | None = None,
    resume: bool = False,
    progress_stream: TextIO | None = None,
    backend_factory: Callable[[int, Mapping[str, Any]], Backend] | None = None,
) -> Study:
    """Run (or resume) ``config`` into ``stream_path``; ``address``: a Ray cluster's (see
    :class:`RayBackend`), None: a local process pool of ``workers``."""
    started = time.perf_counter()
    primitive = load_primitive(default_primitive_file())
    # What a recorded kick depends on: a stream of the same settings but other counts is
    # resumed too (a larger study reuses the kicks of a smaller one).
    region = study_region(primitive)
    settings = {
        "seed": config.seed,
        "push_max": config.push_max,
        "format": STREAM_FORMAT,
        "ball_region": region.to_dict(),
    }
    stream = ResultStream(stream_path, {"settings": settings, "config": config.to_dict()}, resume)
    contact_time = primitive.contact_time * PlanOptions().time_scale
    actuators = _actuators()
    tasks = independent_tasks(config, actuators, contact_time, region)
    push_total = (
        4 * len(config.push_methods) * config.push_trials * (config.push_steps + 1)
        if config.push_trials
        else 0
    )
    todo = [t for t in tasks if t.key not in stream.rows]
    resumed = len(stream.rows)
    # Every part's first kicks, then the pushes, then the rest: a run cut short (a shared
    # machine, a deadline) still has all parts.
    early = [t for t in todo if t.index < EARLY_KICKS]
    late = [t for t in todo if t.index >= EARLY_KICKS]
    setup = worker_setup(config.all_methods)
    if backend_factory is not None:
        backend = backend_factory(workers, setup)
    elif address is not None:
        backend = RayBackend(address, workers, setup)
    else:
        backend = PoolBackend(workers, setup)
    try:
        with progress_bar(
            len(tasks) + push_total, "robustness kicks", "kick", progress_stream
        ) as bar:
            bar.update(min(resumed, len(tasks) + push_total))
            for _, row in backend.run(early):
                stream.add(row)
                bar.update(1)
            pushes = _push_bisections(config, stream, backend, bar, region)
            for _, row in backend.run(late):
                stream.add(row)
                bar.update(1)
    finally:
        backend.close()
        stream.close()
    rows = sorted(stream.rows.values(), key=lambda r: r["key"])
    meta = {
        "settings": settings,
        "backend": backend.name,
        "workers": workers,
        "address": address,
        "resumed_kicks": resumed,
        "ball_region_area": region.area,
        "runtime_s": time.perf_counter() - started,
        "stream": str(stream_path),
    }
    return Study(config, rows, pushes, meta)


def study_region(primitive: KickPrimitive) -> BallRegion:
    """The :class:`BallRegion` of the shipped calibration and workspace map."""
    data = load_kick_data(primitive)
    workspace_map = data.required_map()
    right_kick = KickPlanner(
        primitive,
        PlanOptions(kick_foot="right"),
        calibration=data.calibration,
        workspace_map=workspace_map,
        com_model=calibrated_com_model()[0],
    )
    places = kick_places(workspace_map, right_kick)
    return BallRegion.from_places(workspace_map, places, BALL_MARGIN)


def _actuators() -> tuple[str, ...]:
    from dmp_kick.model import load_mujoco_model

    model = load_mujoco_model()
    return tuple(model.actuator(i).name for i in range(model.nu))


def _push_bisections(
    config: StudyConfig, stream: ResultStream, backend: Backend, bar: Any, region: BallRegion
) -> dict[str, dict[str, Any]]:
    """Per method and direction: the largest impulse (a bisection over [0, push_max]) that
    ``SURVIVAL_SHARE`` of the level's kicks survive. All bisections advance one level per
    round, so a round's kicks run in parallel."""
    searches = {
        f"{method}/{direction}": {
            "method": method,
            "direction": direction,
            "survived": 0.0,  # the largest level known to be survived (0: nothing tested yet)
            "failed": None,  # the smallest level known to fail
            "levels": [],
        }
        for method in config.push_methods
        for direction in PUSH_DIRECTIONS
    }
    if not config.push_trials:
        return searches
    for step in range(config.push_steps + 1):
        levels = {}
        for name, search in searches.items():
            if step == 0:
                levels[name] = config.push_max
            else:
                high = config.push_max if search["failed"] is None else search["failed"]
                if search["failed"] is None:
                    continue  # the largest impulse tried is survived: nothing to bisect
                levels[name] = 0.5 * (search["survived"] + high)
        tasks = [
            Task(
                push_key(searches[name]["direction"], searches[name]["method"], level, i),
                "push",
                i,
                push_trial(
                    config,
                    searches[name]["direction"],
                    i,
                    level,
                    searches[name]["method"],
                    region,
                ),
            )
            for name, level in levels.items()
            for i in range(config.push_trials)
        ]
        todo = [t for t in tasks if t.key not in stream.rows]
        bar.update(len(tasks) - len(todo))
        for _, row in backend.run(todo):
            stream.add(row)
            bar.update(1)
        for name, level in levels.items():
            search = searches[name]
            keys = [
                push_key(search["direction"], search["method"], level, i)
                for i in range(config.push_trials)
            ]
            rows = [stream.rows[k] for k in keys]
            stood = sum(not _fell(r) for r in rows)
            share = stood / len(rows)
            search["levels"].append(
                {
                    "impulse": level,
                    "kicks": len(rows),
                    "stood": stood,
                    "success": sum(r["success"] for r in rows),
                }
            )
            if share >= SURVIVAL_SHARE:
                search["survived"] = max(search["survived"], level)
            else:
                search["failed"] = (
                    level if search["failed"] is None else min(search["failed"], level)
                )
    return searches


def _fell(row: Mapping[str, Any]) -> bool:
    """A kick the planner refused counts as not surviving (nothing was kicked)."""
    return row["outcome"] is None or bool(row["outcome"]["fell"])


# --- summaries ------------------------------------------------------------------------------


def lower_bound(successes: int, kicks: int, confidence: float = CONFIDENCE) -> float:
    """One-sided Clopper-Pearson lower confidence bound of a success rate."""
    if kicks == 0 or successes == 0:
        return 0.0
    return float(beta.ppf(1.0 - confidence, successes, kicks - successes + 1))


def misses(row: Mapping[str, Any]) -> list[str]:
    """The parts of the success rule a kick missed (``KickOutcome.success``)."""
    outcome = row["outcome"]
    if outcome is None:
        return ["refused"]
    missed = []
    if outcome["fell"]:
        missed.append("fell")
    if outcome["foot_ball_error"] > kick_run.MAX_FOOT_BALL_ERROR:
        missed.append("foot-ball")
    if outcome["ball_travel"] < kick_run.MIN_BALL_TRAVEL:
        missed.append("travel")
    if outcome["max_sole_tilt"] >= kick_run.MAX_SOLE_TILT:
        missed.append("sole tilt")
    if outcome["cop_share_inside"] < kick_run.MIN_COP_SHARE:
        missed.append("CoP share")
    return missed


MISS_KINDS = ("refused", "fell", "foot-ball", "travel", "sole tilt", "CoP share")


def rate_summary(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    kicks = len(rows)
    success = sum(bool(r["success"]) for r in rows)
    counts = {kind: 0 for kind in MISS_KINDS}
    for row in rows:
        if not row["success"]:
            for kind in misses(row):
                counts[kind] += 1
    stood = sum(not _fell(r) for r in rows)
    return {
        "kicks": kicks,
        "success": success,
        "rate": success / kicks if kicks else 0.0,
        "lower_bound": lower_bound(success, kicks),
        "stood": stood,
        "stood_lower_bound": lower_bound(stood, kicks),
        "misses": counts,
        "median_cop_share": _median(
            r["outcome"]["cop_share_inside"] for r in rows if r["outcome"] is not None
        ),
    }


def _median(values: Iterable[float]) -> float | None:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.median(finite)) if finite else None


#: Central share of a feature's values that counts as its typical range.
TYPICAL_SHARE = 0.90


def attribution(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Per feature: its typical range (the central ``TYPICAL_SHARE`` of all kicks' values),
    how many failures lie outside it (low / high), and that share against the share of all
    kicks outside it (≈ 1 − TYPICAL_SHARE); sorted by that ratio, the likeliest cause first."""
    failures = [r for r in rows if not r["success"]]
    if not rows:
        return []
    names = list(rows[0]["features"])
    tail = 100.0 * (1.0 - TYPICAL_SHARE) / 2.0
    result = []
    for name in names:
        values = np.array([r["features"][name] for r in rows])
        low, high = np.percentile(values, [tail, 100.0 - tail])
        failed = np.array([r["features"][name] for r in failures])
        below, above = int(np.sum(failed < low)), int(np.sum(failed > high))
        everyone = float(np.mean((values < low) | (values > high)))
        share = (below + above) / len(failures) if failures else 0.0
        result.append(
            {
                "feature": name,
                "low": float(low),
                "high": float(high),
                "failures": len(failures),
                "below": below,
                "above": above,
                "share": share,
                "share_all": everyone,
                "lift": share / everyone if everyone else 0.0,
            }
        )
    return sorted(result, key=lambda e: -e["lift"])


def outside_typical(row: Mapping[str, Any], ranges: Sequence[Mapping[str, Any]]) -> list[str]:
    """The features of one kick outside their typical range, as 'name low|high'."""
    found = []
    for entry in ranges:
        value = row["features"][entry["feature"]]
        if value < entry["low"]:
            found.append(f"{entry['feature']} {value:.3g} (low)")
        elif value > entry["high"]:
            found.append(f"{entry['feature']} {value:.3g} (high)")
    return found


def summarize(study: Study) -> dict[str, Any]:
    """Rates per part and method, the push results, the moved-ball re-plans and the failure
    attribution of the randomised part."""
    rows = study.rows
    parts: dict[str, dict[str, Any]] = {}
    for part in ("randomized", "delay", "moved"):
        for method in study.config.all_methods:
            mine = [r for r in rows if r["part"] == part and r["trial"]["method"] == method]
            if mine:
                parts[f"{part}/{method}"] = rate_summary(mine) | {"part": part, "method": method}
    moved = [r for r in rows if r["part"] == "moved"]
    replans: dict[str, int] = {}
    for row in moved:
        verdict = row.get("replan", "not reached (refused before the move)")
        key = (
            verdict
            if not verdict.startswith("refused")
            else verdict.split(":")[0]
            + ": "
            + (verdict.split(":", 2)[1].strip() if ":" in verdict else "")
        )
        replans[key] = replans.get(key, 0) + 1
    randomized = {
        method: [r for r in rows if r["part"] == "randomized" and r["trial"]["method"] == method]
        for method in study.config.methods
    }
    return {
        "parts": parts,
        "pushes": study.pushes,
        "replans": replans,
        "attribution": {m: attribution(r) for m, r in randomized.items() if r},
    }


# --- markdown -------------------------------------------------------------------------------

PART_TITLES = {
    "randomized": "randomised robot, floor and ball; σ 5 mm ball error",
    "delay": f"nominal robot, servos {DELAY * 1000:.0f} ms late",
    "moved": f"ball moved ≤ {MOVE_DISTANCE * 100:.0f} cm, ≥ {MOVE_LEAD * 1000:.0f} ms before "
    "contact",
}


def _pct(value: float) -> str:
    return f"{100.0 * value:.1f} %"


def _table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(c.replace("|", "\\|") for c in row) + " |" for row in rows]
    return lines


def survived_impulse(search: Mapping[str, Any]) -> float:
    return float(search["survived"])


def targets(summary: Mapping[str, Any]) -> list[tuple[str, str, str, bool | None]]:
    """Issue 14's targets for ``qp``: (target, measured, needed, met; None: not measured)."""
    parts = summary["parts"]
    found: list[tuple[str, str, str, bool | None]] = []
    randomized = parts.get("randomized/qp")
    if randomized:
        found.append(
            (
                "randomised: success",
                f"{_pct(randomized['rate'])} ({randomized['success']}/{randomized['kicks']})",
                "≥ 98 %",
                randomized["rate"] >= 0.98,
            )
        )
        found.append(
            (
                "randomised: 95 % lower confidence bound",
                _pct(randomized["lower_bound"]),
                "≥ 95 %",
                randomized["lower_bound"] >= 0.95,
            )
        )
    if delay := parts.get("delay/qp"):
        found.append(
            (
                f"{DELAY * 1000:.0f} ms servo delay alone",
                f"{_pct(delay['rate'])} ({delay['success']}/{delay['kicks']})",
                "≥ 98 %",
                delay["rate"] >= 0.98,
            )
        )
    sides = [summary["pushes"].get(f"qp/{d}") for d in ("outward", "inward")]
    if all(s is not None and s["levels"] for s in sides):
        worst = min(survived_impulse(s) for s in sides if s is not None)
        found.append(
            ("side push survived (worse side)", f"{worst:.2f} N·s", "≥ 0.5 N·s", worst >= 0.5)
        )
    if moved := parts.get("moved/qp"):
        found.append(
            (
                "moved ball",
                f"{_pct(moved['rate'])} ({moved['success']}/{moved['kicks']})",
                "≥ 95 %",
                moved["rate"] >= 0.95,
            )
        )
    return found


def render_markdown(
    study: Study, summary: Mapping[str, Any], heading: str = "##", failures_file: str | None = None
) -> list[str]:
    """The study's section: targets, rates, pushes, re-plans, attribution, failures."""
    config, meta = study.config, study.meta
    sub = heading + "#"
    lines = [
        f"{heading} Robustness: randomised robots, pushes, a moved ball",
        "",
        f"Seed {config.seed}; {config.randomized} randomised kicks, {config.delay} with the "
        f"servo delay alone, {config.moved} with a moved ball, pushes with {config.push_trials} "
        f"kicks per impulse level ({config.push_steps} bisection steps over 0..{config.push_max:g}"
        f" N·s); ran on a {meta.get('backend', '?')} of {meta.get('workers', '?')} workers in "
        f"{meta.get('runtime_s', 0.0):.0f} s"
        + (f" (resumed after {meta['resumed_kicks']} kicks)" if meta.get("resumed_kicks") else "")
        + ". Balls uniform over the region of the workspace map (data/workspace) that serves "
        "the straight kick and from whose cells' centres the default 2 m kick is planned, "
        f"{1000.0 * BALL_MARGIN:.0f} mm inside its edge and as far clear of the "
        "resting feet (2σ of the ball error: a robot puts the ball it walks up to inside its "
        "kick region with its perception error in mind; "
        f"{1e4 * meta.get('ball_region_area', 0.0):.0f} cm² per foot), of either foot, "
        "each asked for the default 2 m straight kick, planned with the planner's nominal model "
        "(`KickPlanner`), run in MuJoCo (`execute_plan`, 2 s after the kick) with the success "
        "rule of the grid (dmp_kick/report/robustness.py, dmp_kick/sim/randomize.py, "
        "dmp_kick/sim/trial.py say what each part changes). Lower bound: one-sided 95 % "
        "Clopper-Pearson.",
        "",
        f"{sub} Targets (issue 14, method `qp`)",
        "",
    ]
    lines += _table(
        ["target", "measured", "needed", "met"],
        (
            [name, measured, needed, "–" if met is None else ("yes" if met else "**no**")]
            for name, measured, needed, met in targets(summary)
        ),
    )
    lines += ["", f"{sub} Success per part and method", ""]
    lines += _table(
        [
            "part",
            "method",
            "kicks",
            "success",
            "95 % lower bound",
            "stood (no fall) / lower bound",
            *(f"missed: {k}" for k in MISS_KINDS),
            "median CoP share",
        ],
        (
            [
                PART_TITLES[entry["part"]],
                f"`{entry['method']}`",
                str(entry["kicks"]),
                f"{entry['success']} ({_pct(entry['rate'])})",
                _pct(entry["lower_bound"]),
                f"{_pct(entry['stood'] / entry['kicks'])} / {_pct(entry['stood_lower_bound'])}",
                *(str(entry["misses"][k]) for k in MISS_KINDS),
                "–"
                if entry["median_cop_share"] is None
                else f"{100 * entry['median_cop_share']:.1f} %",
            ]
            for entry in summary["parts"].values()
        ),
    )
    lines += [
        "",
        "A failed kick can miss several parts of the rule; refused: the planner refused the "
        "ball it was told.",
        "",
        f"{sub} Pushes: the largest impulse survived in ≥ {100 * SURVIVAL_SHARE:.0f} % of kicks",
        "",
        "An impulse on the torso (its force over one 10 ms control period, at the torso's COM) "
        "at a uniformly random instant of single support; survived: the robot did not fall "
        "(torso tilt < 30° until 2 s after the kick). Levels tried: impulse (N·s) stood/kicks.",
        "",
    ]
    lines += _table(
        ["method", "direction", "largest survived (N·s)", "first failing (N·s)", "levels tried"],
        (
            [
                f"`{s['method']}`",
                s["direction"],
                f"{survived_impulse(s):.2f}"
                + (" (all tried)" if s["failed"] is None and s["levels"] else ""),
                "–" if s["failed"] is None else f"{s['failed']:.2f}",
                ", ".join(
                    f"{lv['impulse']:.2f}: {lv['stood']}/{lv['kicks']}"
                    for lv in sorted(s["levels"], key=lambda lv: lv["impulse"])
                ),
            ]
            for s in summary["pushes"].values()
            if s["levels"]
        ),
    )
    if summary["replans"]:
        lines += [
            "",
            f"{sub} Moved ball: what the re-plan did",
            "",
            "The planner hears of the move when it happens and its re-plan (core/replan.py) "
            "reaches the robot 50 ms later; a change it refuses leaves the running kick as it "
            "was.",
            "",
        ]
        lines += _table(
            ["re-plan", "kicks"],
            ([k, str(v)] for k, v in sorted(summary["replans"].items(), key=lambda kv: -kv[1])),
        )
    for method, ranges in summary["attribution"].items():
        failures = ranges[0]["failures"] if ranges else 0
        lines += [
            "",
            f"{sub} Which sampled parameters the failures share (randomised, `{method}`, "
            f"{failures} failures)",
            "",
            f"Typical range: the central {100 * TYPICAL_SHARE:.0f} % of all randomised kicks' "
            "values; a feature that causes failures has a larger share of them outside it "
            f"than the {100 * (1 - TYPICAL_SHARE):.0f} % of all kicks (lift = failures' share "
            "/ all kicks' share).",
            "",
        ]
        lines += _table(
            ["parameter", "typical range", "failures below / above", "failures outside", "lift"],
            (
                [
                    e["feature"],
                    f"{e['low']:.3g} .. {e['high']:.3g}",
                    f"{e['below']} / {e['above']}",
                    _pct(e["share"]),
                    f"{e['lift']:.1f}",
                ]
                for e in ranges
            ),
        )
        failed = [
            r for r in study.rows if r["part"] == "randomized" and r["trial"]["method"] == method
        ]
        failed = [r for r in failed if not r["success"]]
        if failed:
            lines += [
                "",
                f"Failures (first 25 of {len(failed)}): the parameters outside their "
                "typical range, and what the rule missed.",
                "",
            ]
            lines += _table(
                ["kick", "ball (m)", "missed", "outside the typical range"],
                (
                    [
                        f"`{r['key']}`",
                        f"({r['trial']['ball'][0]:.3f}, {r['trial']['ball'][1]:.3f})",
                        ", ".join(misses(r)),
                        "; ".join(outside_typical(r, ranges)) or "none",
                    ]
                    for r in failed[:25]
                ),
            )
    if failures_file:
        lines += [
            "",
            f"The failed kicks listed (the first {FAILURES_LISTED} of each part and method) are in "
            f"`{failures_file}` with their whole samples, every kick in the study's stream; rerun "
            f"one alone with `dmp-kick rerun {failures_file} KEY` (KEY as above).",
        ]
    return lines


# --- rerunning one recorded kick ------------------------------------------------------------


def find_row(rows: Sequence[Mapping[str, Any]], which: str) -> Mapping[str, Any]:
    """A recorded kick by its key or by its 0-based position among the file's kicks."""
    for row in rows:
        if row["key"] == which:
            return row
    if which.isdigit() and int(which) < len(rows):
        return rows[int(which)]
    raise ValueError(f"no kick {which!r} in the file ({len(rows)} kicks)")


def rerun(row: Mapping[str, Any]) -> dict[str, Any]:
    """Run one recorded kick again, alone, in this process; the new row."""
    trial = KickTrial.from_dict(row["trial"])
    worker = KickWorker(worker_setup([trial.method]))
    _, again = worker.run(Task(row["key"], row["part"], row["index"], trial))
    return again


#: Failed kicks per part and method written out whole (the ones the report lists); every kick
#: is in the study's stream, and its seed draws it again.
FAILURES_LISTED = 25


def listed_failures(rows: Sequence[Mapping[str, Any]]) -> list[Mapping[str, Any]]:
    """The first ``FAILURES_LISTED`` failed kicks (by key) of each part and method."""
    counts: dict[tuple[str, str], int] = {}
    listed = []
    for row in sorted(rows, key=lambda r: r["key"]):
        group = (row["part"], row["trial"]["method"])
        if not row["success"] and counts.get(group, 0) < FAILURES_LISTED:
            counts[group] = counts.get(group, 0) + 1
            listed.append(row)
    return listed


def write_study(study: Study, out_dir: Path, title: str, command: str) -> dict[str, Any]:
    """``ROBUSTNESS.md`` (the section under a title, with run facts), ``summary.json`` and
    ``failures.jsonl`` (the failed kicks it lists, whole, for ``dmp-kick rerun``) in
    ``out_dir``."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = summarize(study)
    with (out_dir / "failures.jsonl").open("w", encoding="utf-8") as file:
        file.write(json.dumps({"header": {"settings": study.meta.get("settings")}}) + "\n")
        for row in listed_failures(study.rows):
            file.write(json.dumps(row, allow_nan=False, default=_plain) + "\n")
    meta = study.meta
    lines = [
        f"# {title}",
        "",
        f"Written by `{command}` from its own runs; do not edit by hand.",
        "",
        f"- Date: {meta.get('date', '?')}",
        f"- Commit: `{meta.get('commit', '?')}`",
        f"- Machine: {meta.get('machine', '?')}",
        f"- Seed: {study.config.seed}; kicks: {len(study.rows)}",
        "",
    ]
    lines += render_markdown(study, summary, "##", "failures.jsonl")
    (out_dir / "ROBUSTNESS.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (out_dir / "summary.json").write_text(
        json.dumps({"meta": meta, "config": study.config.to_dict(), **summary}, indent=1) + "\n",
        encoding="utf-8",
    )
    return summary
