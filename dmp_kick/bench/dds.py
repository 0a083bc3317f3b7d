"""End-to-end planning over DDS: ball pose published → joint trajectory received.

The ``planner`` and ``ik`` nodes run as their own processes with their ``config/*.yaml``,
started as ``dmp-kick kick`` starts them (the planner on simulated time), nothing overridden.
The balls are random requests over what the shipped kick serves (``planning.served_requests``:
the workspace map's grid, either foot; every other one with a random rest point on
``/kick/target``), each planned once in this process first so that every one sent is a ball the
planner plans (a refused one would bring no trajectory back). The very first ball after the
nodes are up is the first request, reported in a row of its own. The benchmark's node owns
``/clock``: before each ball it advances the clock by 10 s, so the planner's "a kick is running"
guard never refuses the next ball and no wall-clock pause is needed. The latency is from just
before ``publish`` of the ball pose to the arrival of the ``/kick/joint_trajectory`` carrying
the planner's stamp, decoded to arrays in the callback as sim_bridge decodes it.

The profile comes from a replica in this process: the same ``Planner`` and ``IKNode`` classes
on one executor with the benchmark's node, so that cProfile sees every Python call of the path
(messages still travel through DDS, over loopback).
"""

from __future__ import annotations

import cProfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Path as PathMessage
from numpy.typing import NDArray
from rclpy.executors import SingleThreadedExecutor
from rclpy.logging import LoggingSeverity
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.serialization import deserialize_message, serialize_message
from rosgraph_msgs.msg import Clock
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.bench.message_objects import path_arrays, path_message, trajectory_message
from dmp_kick.bench.planning import served_requests, shipped_kicks
from dmp_kick.bench.processes import (
    BenchError,
    NodeGroup,
    bench_domain,
    driver_node,
    spin_for,
    spin_until,
    wait_for_nodes,
)
from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import Stats, format_stats, full_collections, profile_rows, repeat
from dmp_kick.core.plan import KickUnreachable
from dmp_kick.nodes.cdr import (
    decode_joint_trajectory,
    decode_path,
    encode_joint_trajectory,
    encode_path,
)
from dmp_kick.nodes.conversions import ns_to_time
from dmp_kick.nodes.ik import IKNode
from dmp_kick.nodes.planner import TARGET_TOPIC, Planner
from dmp_kick.nodes.qos import LATCHED, RELIABLE_10, RELIABLE_LATEST

Array = NDArray[np.float64]
#: A ball (base_footprint, m) and its rest point, or None for a straight default kick.
Request = tuple[Array, Array | None]

P99_TARGET = 0.020  # s
SEED = 20261219
CLOCK_STEP_NS = 10_000_000_000
#: Wall seconds between this process seeing the topics matched and the first request: the two
#: node processes may still be discovering each other, and a path the planner publishes before
#: its writer has matched the ik node's reader reaches it only once it has (latched).
DISCOVERY_SETTLE = 3.0
#: Wall time between a clock tick and the ball, so that the planner has the new time first.
CLOCK_SETTLE = 0.03  # s


@dataclass
class Samples:
    latency: list[float] = field(default_factory=list)  # s, ball publish → trajectory callback
    planning: list[float] = field(default_factory=list)  # s, the plan inside the planner


def run(workdir: Path, smoke: bool) -> Section:
    count = 2 if smoke else 201
    requests, samples_per_kick = _requests(count, SEED)
    group = NodeGroup(workdir, bench_domain(1))
    try:
        group.start("planner")
        group.start("ik")
        with driver_node("bench_end_to_end", group.domain) as (node, executor):
            wait_for_nodes(node, executor, ["planner", "ik"], group)
            loop = BallLoop(node, executor, group)
            spin_for(executor, 0.5 if smoke else DISCOVERY_SETTLE)
            with full_collections(freeze=True) as pauses:
                first = loop.run(requests[:1])
                samples = loop.run(requests[1:])
            # The same once more with this process's heap as it is, for the difference.
            with full_collections(freeze=False) as unfrozen_pauses:
                unfrozen = loop.run(requests[1:])
    finally:
        group.stop()
    profile_rows, replica = _profiled_replica(requests[1 : 3 if smoke else 51])
    conversions = _conversion_rows(samples_per_kick, 1 if smoke else 200)

    total = Stats.of(samples.latency)
    inside = Stats.of(samples.planning)
    rest = Stats.of([a - b for a, b in zip(samples.latency, samples.planning, strict=True)])
    targeted = sum(target is not None for _, target in requests[1:])
    section = Section("dds", "End-to-end planning over DDS")
    section.add(
        "`planner` and `ik` as separate processes with their `config/*.yaml`, as `dmp-kick"
        f" kick` starts them, nothing overridden; {len(requests) - 1} random requests (seed"
        f" {SEED}) over what the shipped kick serves (`served_requests`: balls over the"
        f" workspace map's grid, either foot; {targeted} of them with a random rest point sent"
        " on `/kick/target` just before the ball, the others straight at `default_distance`),"
        " each planned once in this process first so that none is refused, after the first"
        f" request of the started nodes (its own row, sent {DISCOVERY_SETTLE:g} s after this"
        " process saw the nodes' topics matched: sent at once, it can find the planner's path"
        " writers not yet matched with the ik node's readers, the two processes still"
        " discovering each other, and the latched paths then arrive only once they are). The"
        " path: ball pose → planner (`plan`,"
        " then `nav_msgs/Path` messages of the foot, pelvis and ZMP, the bounds and a status)"
        " → ik (re-solves the legs from the two paths with the pinocchio check, builds a"
        " 26-joint `JointTrajectory`) → this process.",
        "",
    )
    section.table(
        ["part", "wall ms"],
        [
            ["ball pose → joint trajectory received", format_stats(total)],
            ["of which the plan inside the planner (its status)", format_stats(inside)],
            ["the rest: messages, DDS, the ik node", format_stats(rest)],
            [
                "the first request after the nodes started: ball pose → joint trajectory",
                f"{1e3 * first.latency[0]:.2f} (of which the plan {1e3 * first.planning[0]:.2f})",
            ],
            ["the same path with both nodes in this process", format_stats(replica)],
        ],
    )
    section.add(
        "This process holds the objects of every benchmark before this one: around the timed"
        " balls its heap is frozen (`gc.freeze`), so that a full collection of it, which is"
        " this benchmark's own cost and no part of the path, does not land in the latency."
        " The nodes run as they are. The same balls once more with this process's heap"
        " unfrozen:",
        "",
    )
    section.table(
        ["this process's heap", "ball pose → joint trajectory (wall ms)", "full collections"],
        [
            [label, format_stats(Stats.of(run.latency)), _pauses(found)]
            for label, run, found in (
                ("frozen (the measurement)", samples, pauses),
                ("unfrozen", unfrozen, unfrozen_pauses),
            )
        ],
    )
    section.add(
        f"What one message of the plan costs, {samples_per_kick} samples (in-process, wall ms,"
        " min / median / p99): the planner, the ik node and sim_bridge write and read the CDR"
        " bytes with numpy (`dmp_kick/nodes/cdr.py`), where rclpy would build, serialise and"
        " deserialise one"
        " Python object per sample (`dmp_kick/bench/message_objects.py`, how the nodes did it"
        " before; the CDR bytes are tested to be the same messages):",
        "",
    )
    section.table(["step", "rclpy message objects", "numpy CDR"], conversions)
    section.add(
        "Profile of the in-process replica (cProfile, per ball, functions with the most own"
        " time; cProfile's overhead inflates the numbers, the ranking is what counts):",
        "",
    )
    section.table(["function (own time)", "calls", "own ms", "cumulative ms"], profile_rows)
    section.add(
        "Reading: the planning is most of the path; the rest is the ik node solving the legs"
        " again with the pinocchio check, and the executors (taking, waking, dispatching) in"
        " three processes: the nodes' `CachedWaitSetExecutor`, this replica's rclpy one (its"
        " `_wait_for_ready_callbacks` above). The message table above is what the numpy"
        " CDR took off the path: the planner builds three paths, the ik node reads two and"
        f" builds one trajectory, and its reader (sim_bridge, here this process) decodes its"
        f" {samples_per_kick} points (the first request's kick) to arrays instead of as many"
        " `JointTrajectoryPoint`"
        " objects."
    )
    section.checks.append(
        Check(
            f"end-to-end over DDS, random served requests (seed {SEED})",
            f"median {1e3 * total.median:.1f} ms, p99 {1e3 * total.p99:.1f} ms; the first"
            f" request {1e3 * first.latency[0]:.1f} ms",
            "p99 ≤ 20 ms",
            total.p99 <= P99_TARGET,
        )
    )
    return section


class BallLoop:
    """Sends requests (a ball, and its rest point if any), each after a clock tick, and collects
    the trajectories that come back."""

    def __init__(
        self, node: Node, executor: SingleThreadedExecutor, group: NodeGroup | None
    ) -> None:
        self.executor = executor
        self.group = group
        self.tick = 0
        self.received: dict[int, float] = {}  # trajectory stamp → arrival (perf_counter)
        self.planned: dict[int, tuple[int, float]] = {}  # ball stamp → (plan stamp, planning s)
        self.refused: list[str] = []
        self.clock = node.create_publisher(Clock, "/clock", RELIABLE_10)
        self.ball = node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.target = node.create_publisher(PointStamped, TARGET_TOPIC, RELIABLE_LATEST)
        # Taken and decoded as sim_bridge, the trajectory's consumer, takes it.
        node.create_subscription(
            JointTrajectory, "/kick/joint_trajectory", self._on_trajectory, LATCHED, raw=True
        )
        node.create_subscription(DiagnosticStatus, "/planner/status", self._on_status, LATCHED)
        spin_until(
            executor,
            lambda: (
                node.count_subscribers("/ball_pose") > 0
                and node.count_subscribers("/clock") > 0
                and node.count_subscribers(TARGET_TOPIC) > 0
                and node.count_subscribers("/planner/pelvis_path") > 0
                and node.count_publishers("/kick/joint_trajectory") > 0
            ),
            60.0,
            "the planner and ik topics to match",
            group,
        )

    def _on_trajectory(self, data: bytes) -> None:
        trajectory = decode_joint_trajectory(data)
        self.received.setdefault(trajectory.stamp_ns, time.perf_counter())

    def _on_status(self, msg: DiagnosticStatus) -> None:
        values = {kv.key: kv.value for kv in msg.values}
        if values.get("state") == "planned":
            # The plan (and so the trajectory) is stamped with the kick's start; the status
            # names the ball pose it answers (a planner without ball_stamp_ns starts the kick
            # at the ball's stamp).
            plan_ns = int(values["stamp_ns"])
            ball_ns = int(values.get("ball_stamp_ns", plan_ns))
            self.planned[ball_ns] = (plan_ns, float(values["planning_time"]))
        elif values.get("state") == "refused":
            self.refused.append(msg.message)

    def _arrived(self, ball_ns: int) -> bool:
        """The planner answered the ball ``ball_ns`` and its joint trajectory came back."""
        return ball_ns in self.planned and self.planned[ball_ns][0] in self.received

    def run(self, requests: list[Request]) -> Samples:
        samples = Samples()
        for ball_position, target in requests:
            # Time only moves forward, so a stamp identifies one ball across runs.
            self.tick += 1
            stamp_ns = self.tick * CLOCK_STEP_NS
            self.clock.publish(Clock(clock=ns_to_time(stamp_ns)))
            if target is not None:
                point = PointStamped()
                point.header.frame_id = "base_footprint"
                point.header.stamp = ns_to_time(stamp_ns)
                point.point.x, point.point.y = (float(v) for v in target)
                self.target.publish(point)
            # The planner has the new time and the target before the ball.
            spin_for(self.executor, CLOCK_SETTLE)
            ball = PoseStamped()
            ball.header.frame_id = "base_footprint"
            ball.header.stamp = ns_to_time(stamp_ns)
            x, y, z = (float(v) for v in ball_position)
            ball.pose.position.x, ball.pose.position.y, ball.pose.position.z = x, y, z
            ball.pose.orientation.w = 1.0
            self.refused.clear()
            sent = time.perf_counter()
            self.ball.publish(ball)
            spin_until(
                self.executor,
                lambda s=stamp_ns: self._arrived(s) or bool(self.refused),
                30.0,
                "the planner's status and the joint trajectory (or a refusal)",
                self.group,
            )
            if not self._arrived(stamp_ns):
                raise BenchError(
                    f"the planner refused ball {[x, y]} (target {target}), which this process"
                    f" planned: {self.refused[-1]}"
                )
            plan_ns, planning = self.planned[stamp_ns]
            samples.latency.append(self.received[plan_ns] - sent)
            samples.planning.append(planning)
        return samples


def _pauses(pauses: list[float]) -> str:
    if not pauses:
        return "none"
    return f"{len(pauses)}, the longest {1e3 * max(pauses):.1f} ms"


def _conversion_rows(samples: int, repeats: int) -> list[list[str]]:
    """Build/serialise and deserialise a plan's Path and JointTrajectory both ways."""
    rng = np.random.default_rng(0)
    times = np.arange(samples) * 0.01
    points = rng.normal(size=(samples, 3))
    stamps = np.round(times * 1e9).astype(np.int64)
    names = [f"joint_{i}" for i in range(26)]
    positions, velocities = rng.normal(size=(2, samples, 26))
    path_bytes = encode_path("l_sole", 0, stamps, points)
    trajectory_bytes = encode_joint_trajectory("l_sole", 0, names, times, positions, velocities)

    def objects_path() -> bytes:
        return serialize_message(path_message("l_sole", 0, times, points))

    def objects_trajectory() -> bytes:
        message = trajectory_message("l_sole", 0, names, times, positions, velocities)
        return serialize_message(message)

    pairs = [
        (
            "nav_msgs/Path: build and serialise (planner)",
            objects_path,
            lambda: encode_path("l_sole", 0, stamps, points),
        ),
        (
            "nav_msgs/Path: deserialise to arrays (ik)",
            lambda: path_arrays(deserialize_message(path_bytes, PathMessage)),
            lambda: decode_path(path_bytes),
        ),
        (
            "JointTrajectory, 26 joints: build and serialise (ik)",
            objects_trajectory,
            lambda: encode_joint_trajectory("l_sole", 0, names, times, positions, velocities),
        ),
        (
            "JointTrajectory: deserialise to arrays (sim_bridge, this process)",
            lambda: deserialize_message(trajectory_bytes, JointTrajectory),
            lambda: decode_joint_trajectory(trajectory_bytes),
        ),
    ]
    return [
        [
            step,
            format_stats(repeat(objects, repeats).wall),
            format_stats(repeat(numpy_cdr, repeats).wall, digits=3),
        ]
        for step, objects, numpy_cdr in pairs
    ]


def _requests(count: int, seed: int) -> tuple[list[Request], int]:
    """``count`` random served requests of the shipped kick as the planner node loads it,
    every other one with a target, that this process plans (``served_requests`` draws what
    ``KickPlanner.request`` accepts; a plan can still be refused at its end, for a joint's
    speed); and the samples of the first one's kick."""
    kicks = shipped_kicks()  # the targeted one only where the calibration holds
    planner = kicks[0].planner()
    rng = np.random.default_rng(seed)
    requests: list[Request] = []
    samples = 0
    while len(requests) < count:
        targeted = kicks[len(requests) % len(kicks)].targeted
        ((ball, target),) = served_requests(1, planner, rng, targeted)
        try:
            plan = planner.plan(ball, target)
        except KickUnreachable:
            continue
        samples = samples or len(plan.times)
        requests.append((ball, target))
    return requests, samples


def _profiled_replica(requests: list[Request]) -> tuple[list[list[str]], Stats]:
    """Planner and IKNode in this process: cProfile rows per request, and the latencies."""
    with driver_node("bench_replica", bench_domain(2)) as (node, executor):
        overrides = [Parameter("use_sim_time", value=True)]
        planner = Planner(context=node.context, parameter_overrides=overrides)
        ik = IKNode(context=node.context)
        executor.add_node(planner)
        executor.add_node(ik)
        for replica in (planner, ik):
            # Their per-ball log lines would flood the benchmark's output.
            replica.get_logger().set_level(LoggingSeverity.WARN)
        try:
            loop = BallLoop(node, executor, None)
            # Timed first without the profiler (whose overhead would be in the latency), after
            # two warm-up requests for the first messages of every topic; then profiled.
            loop.run(requests[:2])
            samples = loop.run(requests)
            profiler = cProfile.Profile()
            profiler.enable()
            loop.run(requests)
            profiler.disable()
        finally:
            planner.destroy_node()
            ik.destroy_node()
    # rclpy's wait is the executor idling (mostly the clock settling time), not work.
    rows = profile_rows(profiler, len(requests), 14, skip=("_rclpy_pybind11.wait",))
    return rows, Stats.of(samples.latency)
