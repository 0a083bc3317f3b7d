"""Idle CPU of every node at its default settings: nothing commanded, the robot standing.

The nodes of ``dmp-kick kick`` and the player start as separate processes with their
``config/*.yaml`` and no override, as a user starts them by hand: the sim in lock-step under its
default real-time cap (``max_real_time_factor`` 1), sim_bridge holding the stance with a command
for every state, the recorder recording every topic (its default; into the benchmark's folder
rather than the working directory), nothing asked of the others. Once the simulation clock moves
and the start-up is over (the planner's warm-up plan among it), each process's CPU seconds
(``/proc/<pid>/stat``) over a window of wall time give its share of one core; the simulation
clock's advance over the same window shows the robot stood in real time.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

from dmp_kick.bench.processes import (
    BenchError,
    NodeGroup,
    bench_domain,
    cpu_seconds,
    driver_node,
    spin_for,
    wait_for_nodes,
)
from dmp_kick.bench.report import Check, Section
from dmp_kick.bench.simulation import PERIOD_NS, clock_sample
from dmp_kick.kick_session import NODES

#: The robot's loop, allowed more than the rest: it simulates and answers 100 periods a second.
LOOP_NODES = ("sim", "sim_bridge")
LOOP_TARGET = 0.15  # share of one core, each
OTHER_TARGET = 0.02
IDLE_NODES = (*NODES, "player")
#: Wall seconds left to the start-up once the clock moves: the planner plans once for nothing
#: (0.2-0.3 s), the ik node builds its models.
SETTLE_SECONDS = 3.0
#: The references beside the nodes: processes that only take one 100 Hz stream with an empty
#: callback, one spun by the nodes' executor, one by rclpy's. What the first costs, any node that
#: takes such a stream pays.
PROBE_TOPIC = "/sim/ball_pose"
PROBE_EXECUTORS = {
    "cached": "dmp_kick.nodes.executor.CachedWaitSetExecutor",
    "rclpy": "rclpy.executors.SingleThreadedExecutor",
}
PROBE_SCRIPT = f"""
import importlib, sys
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.node import Node
from dmp_kick.nodes.qos import RELIABLE_100
module, _, name = sys.argv[1].rpartition(".")
rclpy.init()
node = Node("idle_probe_" + name.lower(), start_parameter_services=False)
node.create_subscription(PoseStamped, "{PROBE_TOPIC}", lambda message: None, RELIABLE_100)
executor = getattr(importlib.import_module(module), name)()
executor.add_node(node)
while rclpy.ok():
    executor.spin_once(timeout_sec=0.1)
"""


def run(workdir: Path, smoke: bool) -> Section:
    window = 0.5 if smoke else 20.0
    group = NodeGroup(workdir, bench_domain(9))
    probes: dict[str, subprocess.Popen[bytes]] = {}
    try:
        for name in IDLE_NODES:
            extra = (f"bag_path:={workdir / 'bag'}",) if name == "recorder" else ()
            group.start(name, *extra)
        probes = {
            f"probe {kind}": subprocess.Popen(
                [sys.executable, "-c", PROBE_SCRIPT, path],
                env=group.env,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            for kind, path in PROBE_EXECUTORS.items()
        }
        with driver_node("bench_idle", group.domain) as (node, executor):
            wait_for_nodes(node, executor, list(IDLE_NODES), group, 120.0)
            first = clock_sample(node, executor, group)
            deadline = time.monotonic() + 60.0
            while clock_sample(node, executor, group)[1] <= first[1] + 10 * PERIOD_NS:
                if time.monotonic() > deadline:
                    raise BenchError("timed out after 60 s waiting for the simulation clock")
            spin_for(executor, SETTLE_SECONDS)
            start_wall, start_sim = clock_sample(node, executor, group)
            pids = {name: group.pid(name) for name in IDLE_NODES}
            pids |= {name: probe.pid for name, probe in probes.items()}
            cpu_start = {name: cpu_seconds(pid) for name, pid in pids.items()}
            # The driver sleeps rather than spins: it takes no share of the cores it measures.
            time.sleep(window)
            cpu = {name: cpu_seconds(pid) - cpu_start[name] for name, pid in pids.items()}
            end_wall, end_sim = clock_sample(node, executor, group)
        group.check_alive()
        for name, probe in probes.items():
            if probe.poll() is not None:
                raise BenchError(f"the reference {name} exited with {probe.returncode}")
    finally:
        group.stop()
        for probe in probes.values():
            probe.kill()
            probe.wait()
    wall = end_wall - start_wall
    factor = (end_sim - start_sim) * 1e-9 / wall
    shares = {name: seconds / wall for name, seconds in cpu.items()}
    probe_shares = {kind: shares.pop(f"probe {kind}") for kind in PROBE_EXECUTORS}
    return idle_section(shares, factor, wall, probe_shares)


def idle_section(
    shares: dict[str, float], factor: float, wall: float, probe_shares: dict[str, float]
) -> Section:
    section = Section("idle", "Idle CPU of every node at its default settings")
    section.add(
        "Every node of `dmp-kick kick` and the player as its own process with its"
        " `config/*.yaml` and no override, as a user starts them: the sim in lock-step at its"
        " default `max_real_time_factor` 1 (real time), sim_bridge holding the stance (a command"
        " for every state), the recorder recording every topic (its default), nothing asked of"
        " the others. Once the simulation clock moved and 3 s of start-up passed, each process's"
        f" CPU time (`/proc/<pid>/stat`) over {wall:.1f} s of wall time, as a share of one core;"
        f" the simulation ran at {factor:.2f}× real time meanwhile.",
        "",
    )
    section.table(
        ["process", "CPU, % of one core", "target"],
        [
            [
                f"`{name}`",
                f"{100 * share:.1f}",
                f"≤ {100 * (LOOP_TARGET if name in LOOP_NODES else OTHER_TARGET):.0f} %",
            ]
            for name, share in shares.items()
        ],
    )
    section.add(
        f"For reference, in the same window: a process that only takes `{PROBE_TOPIC}` (100 Hz)"
        " with an empty callback and no parameter services, spun by the nodes' executor"
        f" (`nodes/executor.py`'s `CachedWaitSetExecutor`): {100 * probe_shares['cached']:.1f} %"
        " of a core; spun by rclpy's `SingleThreadedExecutor`, which rebuilds its wait set at"
        " every wake and wakes twice per message (its own guard condition fires after every"
        f" callback): {100 * probe_shares['rclpy']:.1f} %. Every message costs a wake, a take"
        " and a conversion, and DDS's own receiving threads: a node that takes such a stream"
        " pays at least the first figure. The planner takes `/clock` (`dmp-kick kick` starts it"
        " on `use_sim_time`, for the ball poses' sim-time stamps), viz `/sim/ball_pose` and"
        " `/sim/zmp` (for its 25 Hz markers), the recorder the ten state streams it records"
        " (and derives the transforms from `/joint_states`); sim and sim_bridge run the"
        " lock-step loop at 100 periods a second (the simulator section's CPU per period).",
    )
    loop = {name: shares[name] for name in LOOP_NODES}
    others = {name: share for name, share in shares.items() if name not in LOOP_NODES}
    busiest = max(others, key=others.__getitem__)
    section.checks += [
        Check(
            "idle CPU, sim and sim_bridge (the robot standing in real time)",
            ", ".join(f"{name} {100 * share:.1f} %" for name, share in loop.items())
            + f" of a core ({factor:.2f}× real time)",
            f"≤ {100 * LOOP_TARGET:.0f} % of a core each",
            max(loop.values()) <= LOOP_TARGET,
        ),
        Check(
            "idle CPU, every other node",
            f"largest: {busiest} {100 * others[busiest]:.1f} % of a core",
            f"≤ {100 * OTHER_TARGET:.0f} % of a core each",
            max(others.values()) <= OTHER_TARGET,
        ),
    ]
    return section
