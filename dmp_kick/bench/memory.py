"""Peak memory of every node during a kick: a ``dmp-kick kick``-like session, then VmHWM.

The nodes of ``dmp-kick kick`` (sim, sim_bridge, ik, planner, learner, recorder) start as
separate processes; the player replays the shipped demonstration to the learner, the simulation
is reset, the ball placed and its pose published, and the kick runs in lock-step until
sim_bridge reports it done. Then, before any node is stopped, ``/proc/<pid>/status`` gives each
process's peak resident set (VmHWM) and its current one (VmRSS).
"""

from __future__ import annotations

from pathlib import Path

from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from dmp_kick.bench.processes import (
    NodeGroup,
    bench_domain,
    driver_node,
    memory_kib,
    spin_for,
    spin_until,
    wait_for_nodes,
)
from dmp_kick.bench.report import Check, Section
from dmp_kick.kick_session import NODES
from dmp_kick.nodes.conversions import ns_to_time
from dmp_kick.nodes.qos import LATCHED, RELIABLE_10, RELIABLE_LATEST
from dmp_kick.resources import demonstration_bag

#: Balls tried in turn until the planner plans one (base_footprint, m).
BALLS = ((0.165, -0.05), (0.18, -0.05), (0.17, -0.06))
TIMEOUT = 120.0  # wall s for each step
BRIDGE_END_STATES = ("done", "refused", "aborted")


def _kick(group: NodeGroup) -> str:
    """Run the session's steps; returns how the kick went, in words."""
    status: dict[str, dict[str, str]] = {}
    done = [False]

    def keep(topic: str, msg: DiagnosticStatus) -> None:
        status[topic] = {kv.key: kv.value for kv in msg.values} | {"_message": msg.message}

    with driver_node("bench_memory", group.domain, use_sim_time=True) as (node, executor):
        for topic in ("/planner/status", "/learner/status", "/sim_bridge/status"):
            qos = RELIABLE_10 if topic == "/sim_bridge/status" else LATCHED
            node.create_subscription(DiagnosticStatus, topic, lambda m, t=topic: keep(t, m), qos)
        node.create_subscription(
            Bool, "/player/done", lambda m: done.__setitem__(0, m.data), LATCHED
        )
        ball_pub = node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        place_pub = node.create_publisher(PointStamped, "/sim/place_ball", RELIABLE_10)
        reset = node.create_client(Trigger, "/sim/reset")
        wait_for_nodes(node, executor, list(NODES), group, TIMEOUT)

        group.start("player", f"bag_path:={demonstration_bag('instep')}")
        spin_until(executor, lambda: done[0], TIMEOUT, "the demonstration replay", group)
        # The learner learns (or refuses) once the poses have been at rest; the planner keeps
        # the shipped primitive unless a new one arrives.
        spin_for(executor, 2.0)

        spin_until(executor, reset.service_is_ready, TIMEOUT, "/sim/reset", group)
        refusals = []
        for ball_xy in BALLS:
            future = reset.call_async(Trigger.Request())
            spin_until(executor, future.done, TIMEOUT, "the simulation reset", group)
            place = PointStamped()
            place.header.frame_id = "base_footprint"
            place.point.x, place.point.y = ball_xy
            place_pub.publish(place)
            settle_ns = node.get_clock().now().nanoseconds + 300_000_000
            spin_until(
                executor,
                lambda s=settle_ns: node.get_clock().now().nanoseconds > s,
                TIMEOUT,
                "the ball to settle",
                group,
            )
            ball = PoseStamped()
            ball.header.frame_id = "base_footprint"
            ball.header.stamp = ns_to_time(node.get_clock().now().nanoseconds)
            ball.pose.position.x, ball.pose.position.y, ball.pose.position.z = (*ball_xy, 0.05)
            ball.pose.orientation.w = 1.0
            status.pop("/planner/status", None)
            ball_pub.publish(ball)
            spin_until(
                executor,
                lambda: status.get("/planner/status", {}).get("state") in ("planned", "refused"),
                TIMEOUT,
                "the plan",
                group,
            )
            if status["/planner/status"]["state"] == "planned":
                break
            refusals.append(f"{ball_xy}: {status['/planner/status']['_message']}")
        else:
            # The nodes still learned, planned and simulated; the memory they took is reported.
            return "the planner refused every ball: " + "; ".join(refusals)
        # The memory is what counts here: a trajectory that sim_bridge refuses (or aborts)
        # ends the session as well, and the report says so.
        spin_until(
            executor,
            lambda: status.get("/sim_bridge/status", {}).get("state") in BRIDGE_END_STATES,
            TIMEOUT,
            "the kick to finish in the simulation",
            group,
        )
    bridge = status["/sim_bridge/status"]
    learner = status.get("/learner/status", {}).get("_message", "no status")
    refused = f" (refused first: {'; '.join(refusals)})" if refusals else ""
    return (
        f'ball {ball_xy}{refused}; sim_bridge {bridge["state"]} ("{bridge["_message"]}");'
        f' the learner: "{learner}"'
    )


def run(workdir: Path, smoke: bool) -> Section:
    group = NodeGroup(workdir, bench_domain(5))
    try:
        group.start("recorder", f"bag_path:={workdir / 'bag'}")
        for name in NODES:
            if name != "recorder":
                # The sim as dmp-kick kick starts it: as fast as the loop goes.
                group.start(name, *(("max_real_time_factor:=0.0",) if name == "sim" else ()))
        outcome = _kick(group)
        memory = {name: memory_kib(group.pid(name)) for name in group.names()}
    finally:
        group.stop()
    section = Section("memory", "Memory: peak RSS of each node during a kick")
    section.add(
        "A `dmp-kick kick`-like session: every node as its own process with its"
        " `config/*.yaml` (the recorder recording every topic), the instep demonstration"
        " replayed by the player, the simulation reset, a ball placed and its pose published"
        " (the next of a few if the planner refuses one), the kick run in lock-step until"
        f" sim_bridge reports its end; how it went: {outcome}. Read from `/proc/<pid>/status`"
        " before any node stopped.",
        "",
    )
    rows = [
        [f"`{name}`", f"{values['VmHWM'] / 1024:.0f}", f"{values['VmRSS'] / 1024:.0f}"]
        for name, values in memory.items()
    ]
    total = sum(values["VmHWM"] for values in memory.values()) / 1024
    rows.append(["all nodes (sum of peaks)", f"{total:.0f}", ""])
    section.table(["process", "peak RSS (VmHWM) MiB", "RSS at the end MiB"], rows)
    section.add(
        "Most of each figure is shared libraries every node maps (rclpy and its DDS"
        " middleware, numpy/scipy; pinocchio and MuJoCo where used), counted once per process"
        " here; the memory the machine gives all nodes together is less than the sum."
    )
    largest = max(memory, key=lambda name: memory[name]["VmHWM"])
    section.checks.append(
        Check(
            "peak RSS per node during a kick",
            f"largest: {largest} {memory[largest]['VmHWM'] / 1024:.0f} MiB; sum {total:.0f} MiB",
            "none given",
            None,
        )
    )
    return section
