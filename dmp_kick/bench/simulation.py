"""Simulator real-time factors: MuJoCo physics alone, and the lock-step ROS loop.

Physics only: ``NaoWorld`` in the kick stance with the servo targets held, stepped in windows
of simulated time; RTF = simulated seconds per wall second. ROS loop: the ``sim`` node
(lock-step: it advances one control period per command stamped with the current time) and the
``sim_bridge`` node (answers every ``/joint_states`` with a ``/joint_commands``, holding the
kick stance) as separate processes, as ``dmp-kick kick`` starts them; RTF = advance of
``/clock`` per wall second, read by this process.
"""

from __future__ import annotations

import contextlib
import time
from collections import Counter
from collections.abc import Iterator
from pathlib import Path

import mujoco
import numpy as np
from rclpy.executors import Executor, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Header, Int32

from dmp_kick.bench import sampling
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
from dmp_kick.bench.timing import Stats, format_stats
from dmp_kick.nodes.conversions import ns_to_time, time_to_ns
from dmp_kick.nodes.executor import CachedWaitSetExecutor
from dmp_kick.nodes.qos import NO_WRITER_EVENTS, RELIABLE_10, RELIABLE_1000
from dmp_kick.nodes.sim import PARAMETERS as SIM_PARAMETERS
from dmp_kick.nodes.sim import kick_stance
from dmp_kick.nodes.sim_bridge import COMMAND_LAYOUT, NAMES
from dmp_kick.sim.kick_run import stand_in_posture
from dmp_kick.sim.world import NaoWorld

PHYSICS_TARGET = 50.0
#: The sim's control period as shipped (config/sim.yaml), ns.
PERIOD_NS = round(float(SIM_PARAMETERS.defaults()["control_period"]) * 1e9)
LOCKSTEP_TARGET = 10.0
LOOP_NODES = ("sim", "sim_bridge")
#: py-spy samples per second; it stops a process for each sample with --native.
PROFILE_RATE = 100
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
    rounds = 2 if smoke else 30
    discovered, joint = _island_comparison(rounds)
    _comparison(
        section,
        "Island discovery (MuJoCo solves the robot and the ball apart when nothing joins"
        ' them) is off in the scene (`<flag island="disable"/>`, `model/mjcf.py`): two'
        f" worlds, one with it on, stepped in turns, {rounds} windows of 0.2 s each, wall µs per"
        " step. A kick ends the same either way (`test_kick_sim.py`).",
        ["island discovery", "min / median / p99 µs per step"],
        [("on (MuJoCo's default)", discovered), ("off (the scene)", joint)],
        1,
    )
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


def _comparison(
    section: Section, text: str, header: list[str], rows: list[tuple[str, Stats]], digits: int
) -> None:
    """A paragraph and its table of timings in µs, one row per variant."""
    section.add(text, "")
    section.table(header, [[label, format_stats(stats, "µs", digits)] for label, stats in rows])


def _island_comparison(rounds: int) -> tuple[Stats, Stats]:
    """Seconds per physics step with island discovery on, and off as the scene has it."""
    worlds = []
    for discover in (True, False):
        world = NaoWorld()
        if discover:
            world.model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
        stand_in_posture(world, kick_stance(), "left")
        world.step(20)
        worlds.append(world)
    periods = round(0.2 / worlds[0].control_period)
    steps = periods * worlds[0].physics_steps_per_period
    times: list[list[float]] = [[], []]
    for _ in range(rounds):
        for world, taken in zip(worlds, times, strict=True):
            start = time.perf_counter()
            world.step(periods)
            taken.append((time.perf_counter() - start) / steps)
    return Stats.of(times[0]), Stats.of(times[1])


def clock_sample(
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


@contextlib.contextmanager
def _running_loop(
    workdir: Path, group_number: int, bridge_parameters: tuple[str, ...] = ()
) -> Iterator[tuple[NodeGroup, Node, SingleThreadedExecutor]]:
    """``sim`` and ``sim_bridge`` (with ``-p`` overrides) running in lock-step (the clock has
    moved), and a driver node."""
    group = NodeGroup(workdir, bench_domain(group_number))
    try:
        group.start("sim", "max_real_time_factor:=0.0")  # the loop's own speed, not real time
        group.start("sim_bridge", *bridge_parameters)
        with driver_node("bench_lockstep", group.domain) as (node, executor):
            wait_for_nodes(node, executor, ["sim", "sim_bridge"], group)
            # Running once the clock moves; then a second to leave the start-up behind.
            first = clock_sample(node, executor, group)
            deadline = time.monotonic() + 60.0
            while clock_sample(node, executor, group)[1] <= first[1] + 10 * PERIOD_NS:
                if time.monotonic() > deadline:
                    raise BenchError("timed out after 60 s waiting for the lock-step loop")
            yield group, node, executor
            group.check_alive()
    finally:
        group.stop()


def _lockstep_run(
    workdir: Path,
    windows: int,
    window_seconds: float,
    every_tick: bool,
    bridge_parameters: tuple[str, ...] = (),
) -> tuple[list[float], int, dict[str, float], float]:
    """Real-time factors of ``windows`` windows of the sim/sim_bridge loop, the periods and
    each process's CPU seconds over them, and the wall time measured. With ``every_tick`` this
    process also takes every /clock message (as a recorder would) and measures from them."""
    ticks: list[tuple[float, int]] = []
    group_number = 3 if every_tick else 8 if bridge_parameters else 7
    with _running_loop(workdir, group_number, bridge_parameters) as (group, node, executor):
        if every_tick:
            node.create_subscription(
                Clock,
                "/clock",
                lambda msg: ticks.append((time.perf_counter(), time_to_ns(msg.clock))),
                RELIABLE_10,
            )
        spin_for(executor, 1.0)
        cpu_start = {name: cpu_seconds(group.pid(name)) for name in LOOP_NODES}
        if every_tick:
            start = len(ticks)
            spin_for(executor, windows * window_seconds)
            samples = ticks[start:]
        else:
            samples = [clock_sample(node, executor, group)]
            for _ in range(windows):
                spin_for(executor, window_seconds)
                samples.append(clock_sample(node, executor, group))
        cpu = {name: cpu_seconds(group.pid(name)) - cpu_start[name] for name in cpu_start}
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


def _wake_cost(with_writer_events: bool, wakes: int, cached: bool) -> Stats:
    """Wall time (s) of one executor wake that takes one message, for a node with the sim's
    ten per-period publishers, with or without their default QoS-event handlers, spun by
    rclpy's executor or (``cached``) by the nodes' own."""
    with driver_node("bench_wake", bench_domain(6)) as (node, rclpy_executor):
        executor: Executor = rclpy_executor
        if cached:
            rclpy_executor.remove_node(node)
            executor = CachedWaitSetExecutor(context=node.context)
            executor.add_node(node)
        events = {} if with_writer_events else {"event_callbacks": NO_WRITER_EVENTS}
        for topic in range(10):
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
        if cached:
            executor.shutdown()
        if len(taken) < wakes // 2:
            raise BenchError(f"the wake benchmark took {len(taken)} of {wakes} messages")
    return Stats.of(times)


def _command_conversion(repeats: int) -> tuple[Stats, Stats]:
    """Seconds to turn one command into CDR bytes: via an rclpy message, via the template."""
    positions = np.linspace(-0.5, 0.5, len(NAMES))
    stamp_ns = 12 * PERIOD_NS
    via_object, via_template = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        serialize_message(
            JointState(
                header=Header(stamp=ns_to_time(stamp_ns)),
                name=list(NAMES),
                position=positions.tolist(),
            )
        )
        middle = time.perf_counter()
        COMMAND_LAYOUT.encode(positions, stamp_ns=stamp_ns)
        via_object.append(middle - start)
        via_template.append(time.perf_counter() - middle)
    return Stats.of(via_object), Stats.of(via_template)


def _lockstep(section: Section, workdir: Path, smoke: bool) -> None:
    windows, window_seconds = (1, 0.5) if smoke else (10, 1.0)
    factors, periods, cpu, measured_wall = _lockstep_run(workdir, windows, window_seconds, False)
    watched, _, _, _ = _lockstep_run(workdir, windows, window_seconds, True)
    clocked, clocked_periods, clocked_cpu, _ = _lockstep_run(
        workdir, windows, window_seconds, False, ("use_sim_time:=true",)
    )
    stats = Stats.of(factors)
    section.add(
        f"**ROS loop, lock-step.** `sim` and `sim_bridge` as separate processes (their"
        f" `config/*.yaml`), the robot holding the kick stance; {windows} windows of"
        f" {window_seconds:g} s wall time, {periods} control periods in all. The measuring"
        " process reads the simulation time from one /clock message at each window's edge,"
        " with a subscription made for that message alone, so that it takes no share of the"
        " two cores in between. The second row is the same loop with this process taking every"
        " /clock message, as a recorder of the run would: a third reader and its executor on"
        " the same two cores. The third row is the loop with `sim_bridge` on `use_sim_time`,"
        " which subscribes it to /clock: the bridge takes its time from the state stamps, so"
        " `dmp-kick kick` starts it without (`kick_session.SIM_TIME_NODES`).",
        "",
    )
    section.table(
        ["", "min", "median", "p99"],
        [
            [label] + [f"{v:.1f}×" for v in (run.minimum, run.median, run.p99)]
            for label, run in (
                ("real-time factor", stats),
                ("with a reader of every /clock message", Stats.of(watched)),
                ("with `sim_bridge` on `use_sim_time`", Stats.of(clocked)),
            )
        ],
    )
    if periods > 0 and clocked_periods > 0:
        section.add(
            f"`sim_bridge` CPU per control period: {1e3 * cpu['sim_bridge'] / periods:.2f} ms"
            f" as started, {1e3 * clocked_cpu['sim_bridge'] / clocked_periods:.2f} ms on"
            " `use_sim_time` (`/proc/<pid>/stat`).",
            "",
        )
    wakes = 20 if smoke else 3000
    rows = [
        ("rclpy's executor, the default event handlers", _wake_cost(True, wakes, False)),
        ("rclpy's executor, none", _wake_cost(False, wakes, False)),
        ("the nodes' executor, none (the sim, the bridge)", _wake_cost(False, wakes, True)),
    ]
    _comparison(
        section,
        "One executor wake that takes one message, in a node with the sim's ten per-period"
        f" publishers (this process, {wakes} wakes, wall µs): rclpy's `SingleThreadedExecutor`"
        " rebuilds its wait set at every wake, with two QoS-event handlers per publisher by"
        " default; the nodes' `CachedWaitSetExecutor` (`nodes/executor.py`) keeps it and waits"
        " for the event handlers every 0.1 s only. The sim's and the bridge's per-period"
        " publishers have no event handlers (`NO_WRITER_EVENTS` in `nodes/qos.py`); the"
        " readers' handlers still log an incompatible QoS.",
        ["executor, publishers' event handlers", "min / median / p99 µs"],
        rows,
        0,
    )
    conversions = 20 if smoke else 3000
    as_object, as_template = _command_conversion(conversions)
    _comparison(
        section,
        "The bridge's command of each period (26 positions) from numbers to the bytes that go"
        " on the wire, on the loop's critical path: as an rclpy `JointState` (what"
        " `publish(message)` converts) and written into the fixed CDR template the bridge"
        f" publishes (`nodes/fixed_cdr.py`); {conversions} each, wall µs.",
        ["command", "min / median / p99 µs"],
        [
            ("rclpy message object, serialised", as_object),
            ("fixed template (as the bridge publishes)", as_template),
        ],
        1,
    )
    if periods > 0:
        per_period = 1e3 * measured_wall / periods
        section.add(
            f"Per 10 ms control period the loop takes {per_period:.2f} ms of wall time; the"
            f" processes' CPU per period: `sim` {1e3 * cpu['sim'] / periods:.2f} ms (of which"
            " MuJoCo: the physics-only step above times 5, and the published state's"
            " `mj_forward`, whose position and velocity stages the next step reuses),"
            f" `sim_bridge` {1e3 * cpu['sim_bridge'] / periods:.2f} ms"
            " (`/proc/<pid>/stat`). The rest is the two DDS hops of each period (state out,"
            " command back) and the wake-ups.",
            "",
        )
    _profile_section(section, workdir, smoke)
    section.add(
        "What was done for the loop: the sim publishes `/joint_states` and `/sim/torso_pose`"
        " first, so that `sim_bridge` computes the next command while the sim publishes the"
        " rest (the two processes overlap on the two cores); the sim's ten state messages"
        " and the bridge's command are written into fixed CDR templates (`nodes/fixed_cdr.py`,"
        " the conversion table above) instead of being built as rclpy objects; the floor"
        " contact forces are read for all contacts at once (`sim/contact.py`) and MuJoCo's"
        " warning counters as one array; the fall check reads one matrix entry; the per-period"
        " publishers have no QoS-event handlers (the wake table above); `sim_bridge` runs"
        " without `use_sim_time`, one /clock wake less per period (the third row of the"
        " real-time factors); MuJoCo's island discovery is off (the physics table); both"
        " processes spin `nodes/executor.py`'s `CachedWaitSetExecutor`, which keeps its wait"
        " set from wake to wake and runs the ready callbacks directly (the wake table above;"
        " rclpy's `SingleThreadedExecutor` rebuilt it twice per message: at db74274, 54 % of"
        " the bridge's busy samples); the sim reads the floor contacts once per state (the"
        " CoP and both FSRs asked for them three times), the three centres of pressure in one"
        " compiled pass, the FSR split and the IMU's specific force compiled and its IMU with"
        " the gravity's turn kept; its next step reuses the position and velocity stages of"
        " the published state's `mj_forward` (`NaoWorld.step`: the same step to the bit); it"
        " takes the bridge's commands raw (`nodes/cdr.py`, the names decoded once) and checks"
        " for divergence in one compiled pass. Tried and not kept: rclpy's experimental"
        " C++ `EventsExecutor` for both nodes (once a callback raises, every later message of"
        " that subscription is delivered one message late, which would stall a lock-step loop"
        " to one period per `republish_period`; `test_executor.py` holds the cached executor to"
        " the next wake). What is left of a period: MuJoCo's five steps are a quarter of it,"
        " the sim's ten DDS writes most of the rest; fewer needs fewer messages per period (the"
        " state in one message) or several control periods per exchange: changes of the"
        " nodes' interfaces (msg_docs/) that the per-topic recording and the kick analysis"
        " read, not made here.",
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


def _profile_section(section: Section, workdir: Path, smoke: bool) -> None:
    if smoke:
        section.add(
            "Smoke run: no py-spy profile (`test_bench_sampling.py` tests the sampler).", ""
        )
        return
    seconds = 10.0
    stacks = {name: sampling.busy(taken) for name, taken in _sampled(workdir, seconds).items()}
    split = {name: sampling.shares(stacks[name]) for name in LOOP_NODES}
    section.add(
        f"Where the time goes in each process: py-spy {sampling.PY_SPY_VERSION} sampled the"
        f" main thread of both running processes for {seconds:g} s at {PROFILE_RATE} Hz, Python"
        " and native frames, in another run of the same loop (py-spy stops a process for each"
        " native sample, which slows the loop, so this run is not timed). Shares of the busy"
        f" samples ({', '.join(f'{n} {sum(stacks[n].values())}' for n in LOOP_NODES)});"
        " `bench/sampling.py` says how a sample is put in a row:",
        "",
    )
    rows = [
        [label] + [f"{100 * split[name][label]:.1f} %" for name in LOOP_NODES]
        for label in sampling.CATEGORIES
    ]
    section.table(["", *(f"`{name}`" for name in LOOP_NODES)], rows)
    leaves = [
        [f"`{name}`", function, f"{100 * share:.1f} %"]
        for name in LOOP_NODES
        for function, share in sampling.leaf_functions(stacks[name], 6)
    ]
    section.add("The functions with the most own samples in each process:", "")
    section.table(["process", "function (library or file)", "share of busy samples"], leaves)
    sim, bridge = split["sim"], split["sim_bridge"]
    section.add(
        f"Reading: MuJoCo is {100 * sim['MuJoCo']:.0f} % of the sim's busy samples. The rest of"
        " both processes is the ROS side of a period: handing messages to DDS (the sim writes"
        f" ten per period: {100 * sim[sampling.DDS_WRITE]:.0f} %), the executor in Python"
        f" ({100 * sim[sampling.EXECUTOR]:.0f} % in the sim,"
        f" {100 * bridge[sampling.EXECUTOR]:.0f} % in the bridge, which wakes twice a period,"
        " for `/joint_states` and `/sim/torso_pose`), taking messages, and the nodes' own"
        f" Python ({100 * sim[sampling.NODE_PYTHON]:.0f} % and"
        f" {100 * bridge[sampling.NODE_PYTHON]:.0f} %: the sim applies the command, reads the"
        " state out of MuJoCo and fills its templates; the bridge follows the trajectory).",
        "",
    )


def _sampled(workdir: Path, seconds: float) -> dict[str, Counter[sampling.Stack]]:
    """py-spy samples of the running ``sim`` and ``sim_bridge`` (``bench/sampling.py``)."""
    with _running_loop(workdir, 4) as (group, _, _):
        return sampling.record(
            {name: group.pid(name) for name in LOOP_NODES}, seconds, PROFILE_RATE, workdir
        )
