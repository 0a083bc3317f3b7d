"""Simulator real-time factors: MuJoCo physics alone, and the lock-step ROS loop.

Physics only: ``NaoWorld`` in the kick stance with the servo targets held, stepped in windows
of simulated time; RTF = simulated seconds per wall second. ROS loop: the ``sim`` node
(lock-step: it advances one control period per command stamped with the current time) and the
``sim_bridge`` node (answers every ``/joint_states`` with a ``/joint_commands``, holding the
kick stance) as separate processes, as ``dmp-kick kick`` starts them; RTF = advance of
``/clock`` per wall second, read by this process.
"""

from __future__ import annotations

import cProfile
import time
from pathlib import Path

import mujoco
import numpy as np
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Int32

from dmp_kick.bench.processes import (
    BenchError,
    NodeGroup,
    bench_domain,
    cpu_seconds,
    driver_node,
    spin_for,
    spin_until,
    wait_for_nodes,
)
from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.timing import Stats, format_stats, profile_rows
from dmp_kick.nodes.conversions import time_to_ns
from dmp_kick.nodes.qos import NO_WRITER_EVENTS, RELIABLE_10, RELIABLE_1000
from dmp_kick.nodes.sim import PARAMETERS as SIM_PARAMETERS
from dmp_kick.nodes.sim import Sim, kick_stance
from dmp_kick.nodes.sim_bridge import SimBridge
from dmp_kick.sim.kick_run import stand_in_posture
from dmp_kick.sim.world import NaoWorld

PHYSICS_TARGET = 50.0
#: The sim's control period as shipped (config/sim.yaml), ns.
PERIOD_NS = round(float(SIM_PARAMETERS.defaults()["control_period"]) * 1e9)
LOCKSTEP_TARGET = 10.0
#: MuJoCo's own timers, in the order of its pipeline (mjData.timer).
STAGES = (
    ("mjTIMER_STEP", "mj_step (all)"),
    ("mjTIMER_POS_KINEMATICS", "kinematics"),
    ("mjTIMER_POS_INERTIA", "inertia"),
    ("mjTIMER_COL_BROAD", "collision, broad phase"),
    ("mjTIMER_COL_NARROW", "collision, narrow phase"),
    ("mjTIMER_POS_MAKE", "making the constraints"),
    ("mjTIMER_VELOCITY", "velocity-dependent forces"),
    ("mjTIMER_CONSTRAINT", "constraint solver"),
    ("mjTIMER_ADVANCE", "integration"),
)


def run(workdir: Path, smoke: bool) -> Section:
    section = Section("sim", "Simulator real-time factor")
    _physics(section, smoke)
    _lockstep(section, workdir, smoke)
    return section


def _physics(section: Section, smoke: bool) -> None:
    windows, window_seconds = (1, 0.1) if smoke else (20, 1.0)
    world = NaoWorld()
    stand_in_posture(world, kick_stance(), "left")
    periods = round(window_seconds / world.control_period)
    world.step(periods)  # settle on the floor before timing
    data = world.data
    for timer in data.timer:
        timer.duration, timer.number = 0.0, 0
    factors = []
    for _ in range(windows):
        start = time.perf_counter()
        world.step(periods)
        factors.append(window_seconds / (time.perf_counter() - start))
    stats = Stats.of(factors)
    section.add(
        f"**Physics only.** `NaoWorld` (MuJoCo {mujoco.__version__}, timestep"
        f" {world.model.opt.timestep * 1e3:g} ms, {world.physics_steps_per_period} steps per"
        f" {world.control_period * 1e3:g} ms control period) standing in the kick stance with"
        f" the targets held, {windows} windows of {window_seconds:g} s simulated time.",
        "",
    )
    section.table(
        ["", "min", "median", "p99"],
        [["real-time factor"] + [f"{v:.1f}×" for v in (stats.minimum, stats.median, stats.p99)]],
    )
    steps = max(data.timer[mujoco.mjtTimer.mjTIMER_STEP].number, 1)
    rows = []
    for name, label in STAGES:
        timer = data.timer[getattr(mujoco.mjtTimer, name)]
        rows.append([label, f"{1e6 * timer.duration / steps:.1f}"])
    section.add(
        f"Where a physics step goes (MuJoCo's own timers, mean over {steps} steps; the robot"
        f" touches the floor with {data.ncon} contacts, {data.nefc} constraint rows, solver"
        f" {mujoco.mjtSolver(world.model.opt.solver).name}, cone"
        f" {mujoco.mjtCone(world.model.opt.cone).name}, integrator"
        f" {mujoco.mjtIntegrator(world.model.opt.integrator).name}):",
        "",
    )
    section.table(["stage", "µs per step"], rows)
    budget = 1e6 * world.model.opt.timestep / PHYSICS_TARGET
    section.add(
        f"{PHYSICS_TARGET:.0f}× real time leaves {budget:.0f} µs per"
        f" {world.model.opt.timestep * 1e3:g} ms step. The time is spent inside MuJoCo"
        " (`NaoWorld.step` is a bare loop over `mj_step`), most of it in the constraint solver"
        " and in making the constraints, both growing with the constraint rows. What was done:"
        " the sole contact spheres sit at 10 of the 15 sole-hull vertices"
        " (`mjcf.sole_contact_points`; the contact polygon lies at most 2.8 mm inside the sole"
        " outline, docs/MODEL.md), a third fewer contact rows. Kept as they are, because they"
        " would change the physics more: the 2 ms timestep (the reference notes: 1-2 ms for"
        " stiff servos), the elliptic friction cone (a pyramidal one has more rows and was"
        " slower) and the joint-friction rows (one `frictionloss` row per joint).",
        "",
    )
    section.checks.append(
        Check(
            "simulator physics only",
            f"{stats.median:.1f}× real time (median)",
            f"≥ {PHYSICS_TARGET:.0f}×",
            stats.median >= PHYSICS_TARGET,
        )
    )


def _clock_sample(
    node: Node, executor: SingleThreadedExecutor, group: NodeGroup
) -> tuple[float, int]:
    """(wall time, simulation time ns) of one /clock message, from a subscription made for it
    alone: between samples nothing but sim_bridge reads what the sim publishes."""
    got: list[tuple[float, int]] = []
    subscription = node.create_subscription(
        Clock,
        "/clock",
        lambda msg: got.append((time.perf_counter(), time_to_ns(msg.clock))),
        RELIABLE_10,
    )
    try:
        spin_until(executor, lambda: bool(got), 30.0, "a /clock message", group)
    finally:
        node.destroy_subscription(subscription)
    return got[0]


def _lockstep_run(
    workdir: Path, windows: int, window_seconds: float, every_tick: bool
) -> tuple[list[float], int, dict[str, float], float]:
    """Real-time factors of ``windows`` windows of the sim/sim_bridge loop, the periods and
    each process's CPU seconds over them, and the wall time measured. With ``every_tick`` this
    process also takes every /clock message (as a recorder would) and measures from them."""
    group = NodeGroup(workdir, bench_domain(3 if every_tick else 7))
    ticks: list[tuple[float, int]] = []
    try:
        group.start("sim")
        group.start("sim_bridge")
        with driver_node("bench_lockstep", group.domain) as (node, executor):
            wait_for_nodes(node, executor, ["sim", "sim_bridge"], group)
            # Running once the clock moves; then a second to leave the start-up behind.
            first = _clock_sample(node, executor, group)
            deadline = time.monotonic() + 60.0
            while _clock_sample(node, executor, group)[1] <= first[1] + 10 * PERIOD_NS:
                if time.monotonic() > deadline:
                    raise BenchError("timed out after 60 s waiting for the lock-step loop")
            if every_tick:
                node.create_subscription(
                    Clock,
                    "/clock",
                    lambda msg: ticks.append((time.perf_counter(), time_to_ns(msg.clock))),
                    RELIABLE_10,
                )
            spin_for(executor, 1.0)
            cpu_start = {name: cpu_seconds(group.pid(name)) for name in ("sim", "sim_bridge")}
            if every_tick:
                start = len(ticks)
                spin_for(executor, windows * window_seconds)
                samples = ticks[start:]
            else:
                samples = [_clock_sample(node, executor, group)]
                for _ in range(windows):
                    spin_for(executor, window_seconds)
                    samples.append(_clock_sample(node, executor, group))
            cpu = {name: cpu_seconds(group.pid(name)) - cpu_start[name] for name in cpu_start}
            group.check_alive()
    finally:
        group.stop()
    if len(samples) < 2:
        raise RuntimeError("the simulation clock did not advance while measured")
    wall = np.array([w for w, _ in samples])
    sim = np.array([ns for _, ns in samples]) * 1e-9
    if every_tick:
        window = np.floor((wall - wall[0]) / window_seconds).astype(int)
        edges = [
            np.flatnonzero(window == k)[[0, -1]] for k in range(windows) if np.any(window == k)
        ]
    else:
        edges = [np.array([k, k + 1]) for k in range(len(samples) - 1)]
    factors = [
        float((sim[last] - sim[first]) / (wall[last] - wall[first]))
        for first, last in edges
        if last > first
    ]
    periods = round((sim[-1] - sim[0]) * 1e9 / PERIOD_NS)
    return factors, periods, cpu, float(wall[-1] - wall[0])


def _wake_cost(with_writer_events: bool, wakes: int) -> Stats:
    """Wall time (s) of one executor wake that takes one message, for a node with the sim's
    seven per-period publishers, with or without their default QoS-event handlers."""
    with driver_node("bench_wake", bench_domain(6)) as (node, executor):
        events = {} if with_writer_events else {"event_callbacks": NO_WRITER_EVENTS}
        for topic in range(7):
            node.create_publisher(Int32, f"/bench/state_{topic}", RELIABLE_1000, **events)
        taken: list[int] = []
        node.create_subscription(Int32, "/bench/command", lambda m: taken.append(m.data), 10)
        command = node.create_publisher(Int32, "/bench/command", 10)
        spin_for(executor, 0.2)
        times = []
        for number in range(wakes):
            command.publish(Int32(data=number))
            start = time.perf_counter()
            executor.spin_once(timeout_sec=1.0)
            times.append(time.perf_counter() - start)
        if len(taken) < wakes // 2:
            raise BenchError(f"the wake benchmark took {len(taken)} of {wakes} messages")
    return Stats.of(times)


def _lockstep(section: Section, workdir: Path, smoke: bool) -> None:
    windows, window_seconds = (1, 0.5) if smoke else (10, 1.0)
    factors, periods, cpu, measured_wall = _lockstep_run(workdir, windows, window_seconds, False)
    watched, _, _, _ = _lockstep_run(workdir, windows, window_seconds, True)
    stats, watched_stats = Stats.of(factors), Stats.of(watched)
    section.add(
        f"**ROS loop, lock-step.** `sim` and `sim_bridge` as separate processes (their"
        f" `config/*.yaml`), the robot holding the kick stance; {windows} windows of"
        f" {window_seconds:g} s wall time, {periods} control periods in all. The measuring"
        " process reads the simulation time from one /clock message at each window's edge,"
        " with a subscription made for that message alone, so that it takes no share of the"
        " two cores in between. The second row is the same loop with this process taking every"
        " /clock message, as a recorder of the run would: a third reader and its executor on"
        " the same two cores.",
        "",
    )
    section.table(
        ["", "min", "median", "p99"],
        [
            ["real-time factor"] + [f"{v:.1f}×" for v in (stats.minimum, stats.median, stats.p99)],
            ["with a reader of every /clock message"]
            + [
                f"{v:.1f}×"
                for v in (watched_stats.minimum, watched_stats.median, watched_stats.p99)
            ],
        ],
    )
    wakes = 20 if smoke else 3000
    with_events, without_events = _wake_cost(True, wakes), _wake_cost(False, wakes)
    section.add(
        "One executor wake that takes one message, in a node with the sim's seven per-period"
        f" publishers (this process, {wakes} wakes, wall µs): rclpy's executor rebuilds its wait"
        " set at every wake, with two QoS-event handlers per publisher by default. The sim's"
        " and the bridge's per-period publishers have none (`NO_WRITER_EVENTS` in"
        " `nodes/qos.py`); the readers' handlers still log an incompatible QoS.",
        "",
    )
    section.table(
        ["publishers", "min / median / p99 µs"],
        [
            ["with the default event handlers", format_stats(with_events, "µs", 0)],
            ["without (as the sim and the bridge publish)", format_stats(without_events, "µs", 0)],
        ],
    )
    if periods > 0:
        per_period = 1e3 * measured_wall / periods
        section.add(
            f"Per 10 ms control period the loop takes {per_period:.2f} ms of wall time; the"
            f" processes' CPU per period: `sim` {1e3 * cpu['sim'] / periods:.2f} ms (of which"
            " MuJoCo: the physics-only step above times 5, and one `mj_forward` for the"
            f" published state), `sim_bridge` {1e3 * cpu['sim_bridge'] / periods:.2f} ms"
            " (`/proc/<pid>/stat`). The rest is the two DDS hops of each period (state out,"
            " command back) and the wake-ups.",
            "",
        )
    replica, rows = _profiled_replica(0.5 if smoke else 5.0)
    section.add(
        f"The same loop with both nodes in this process on one executor runs at {replica:.1f}×"
        " real time; its profile (cProfile, per control period, functions with the most own"
        " time; the profiler's overhead inflates the numbers, the ranking is what counts):",
        "",
    )
    section.table(["function (own time)", "calls", "own ms", "cumulative ms"], rows)
    section.add(
        "Reading: MuJoCo's five steps are a minor part of a period. The rest is rclpy around"
        " them: the executor machinery for every callback (`_wait_for_ready_callbacks` and the"
        " wait-set bookkeeping under it) and publishing and taking the seven state messages and"
        " the command of each period. What was done: the sim publishes `/joint_states` and"
        " `/sim/torso_pose` first, so that `sim_bridge` computes the next command while the sim"
        " publishes the rest of the state (the two processes overlap on the two cores); the"
        " seven state messages are written into fixed CDR templates (`nodes/fixed_cdr.py`)"
        " instead of being built as rclpy objects; the floor contact forces are read for all"
        " contacts at once (`sim/contact.py`) and MuJoCo's warning counters as one array; the"
        " fall check reads one matrix entry; the per-period publishers have no QoS-event"
        " handlers (the wake table above). What is left: 10× real time is 1 ms per period for"
        " both processes and two DDS hops, and rclpy's executor alone takes a large share of"
        " that in each process. Tried and not kept: rclpy's"
        " experimental C++ `EventsExecutor` for both nodes (faster, but once a callback raises,"
        " every later"
        " message of that subscription is delivered one message late, which would stall a"
        " lock-step loop to one period per `republish_period`). Closing the rest needs fewer"
        " messages per period (the state in one message) or several control periods per"
        " exchange: changes of the nodes' interfaces (msg_docs/) that the per-topic recording"
        " and the kick analysis read, not made here.",
        "",
    )
    section.checks.append(
        Check(
            "simulator, lock-step ROS loop",
            f"{stats.median:.1f}× real time (median)",
            f"≥ {LOCKSTEP_TARGET:.0f}×",
            stats.median >= LOCKSTEP_TARGET,
        )
    )


def _profiled_replica(seconds: float) -> tuple[float, list[list[str]]]:
    """``Sim`` and ``SimBridge`` on this process's executor: RTF and cProfile rows per period."""
    with driver_node("bench_lockstep_replica", bench_domain(4)) as (node, executor):
        sim = Sim(context=node.context)
        bridge = SimBridge(
            context=node.context, parameter_overrides=[Parameter("use_sim_time", value=True)]
        )
        for replica in (sim, bridge):
            executor.add_node(replica)
        try:
            spin_until(executor, lambda: sim.time_ns > 0.5e9, 60.0, "the replica to run")
            start_ns, start = sim.time_ns, time.perf_counter()
            spin_for(executor, seconds)
            factor = (sim.time_ns - start_ns) * 1e-9 / (time.perf_counter() - start)
            start_ns = sim.time_ns
            profiler = cProfile.Profile()
            profiler.enable()
            spin_for(executor, seconds)
            profiler.disable()
            advanced = (sim.time_ns - start_ns) * 1e-9
        finally:
            sim.destroy_node()
            bridge.destroy_node()
    periods = max(round(advanced * 1e9 / PERIOD_NS), 1)
    # rclpy's wait is the executor idling between messages, not work.
    rows = profile_rows(profiler, periods, 14, skip=("_rclpy_pybind11.wait",))
    return factor, rows
