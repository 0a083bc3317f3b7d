"""Reliability: bad input, faults and load; nothing crashes, nothing unsafe reaches the robot.

docs/RELIABILITY.md lists every case with its rule and its test. The cases other test files
already cover are referenced there; this file holds the rest: the planner node under a flood of
good and bad ball poses (latency, latest wins, no backlog) and a hypothesis test over DDS, the
planner killed with SIGKILL and restarted next to a learner process, every invalid parameter
value of every node, a simulator divergence forced from outside, the recorder killed with
SIGKILL and its bag recovered, and all nodes under the recorder at 1 kHz for minutes of
simulated time. Node processes are started as ``dmp-kick kick`` starts them
(``python -m dmp_kick.nodes.<name> --ros-args --params-file config/<name>.yaml``).
"""

from __future__ import annotations

import itertools
import math
import os
import signal
import struct
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import yaml
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader
from nav_msgs.msg import Path as PathMsg
from rclpy.duration import Duration as RclpyDuration
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from ros_helpers import get_remote, ros_context, set_remote, spinning, wait_for
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64MultiArray, String
from std_srvs.srv import Trigger
from test_primitive import two_dimensional
from trajectory_msgs.msg import JointTrajectory

from dmp_kick.bag.demonstration import read_demonstration_bag
from dmp_kick.bag.io import BagError, serialize, typestore
from dmp_kick.bag.reader import BagReader
from dmp_kick.bag.recover import recover_bag
from dmp_kick.bag.writer import BagWriter
from dmp_kick.bench.message_objects import path_arrays
from dmp_kick.core.kick_geometry import Workspace
from dmp_kick.core.plan import PlanOptions, plan_kick
from dmp_kick.core.primitive import KickPrimitive, learn_primitive
from dmp_kick.core.primitive_io import load_primitive
from dmp_kick.kick_data import load_kick_data
from dmp_kick.model.nao_table import joint, joint_limits, joint_names
from dmp_kick.nodes.conversions import (
    duration_to_seconds,
    ns_to_time,
    time_to_ns,
)
from dmp_kick.nodes.parameters import (
    CONFIG_DIR,
    ParameterError,
    ParameterSpec,
    ParameterTable,
    node_tables,
)
from dmp_kick.nodes.qos import RELIABLE_10, RELIABLE_LATEST
from dmp_kick.nodes.sim import kick_stance
from dmp_kick.resources import default_primitive_file, demonstration_bag

NAMES = joint_names()
LIMITS = joint_limits()
STANCE = kick_stance()
GOOD_BALL = (0.17, -0.05)
MS = 1_000_000
# Deep reader queues: the probe must not be the one that loses messages.
DEEP = QoSProfile(depth=10_000, reliability=ReliabilityPolicy.RELIABLE)
DEEP_LATCHED = QoSProfile(
    depth=10_000,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)


# --- node processes -------------------------------------------------------------------------


class NodeProcesses:
    """Node processes started as ``dmp-kick kick`` starts them, their output in ``logs``.

    Stopped at the end with SIGINT (and SIGKILL for one that hangs); ``stop`` reports the exit
    codes and no process may leave a Python traceback in its log.
    """

    def __init__(self, logs: Path) -> None:
        self.logs = logs
        logs.mkdir(parents=True, exist_ok=True)
        self.running: dict[str, subprocess.Popen] = {}
        self._started: dict[str, int] = {}

    def start(self, name: str, *parameters: str) -> subprocess.Popen:
        args = [sys.executable, "-m", f"dmp_kick.nodes.{name}", "--ros-args"]
        args += ["--params-file", str(CONFIG_DIR / f"{name}.yaml")]
        for parameter in parameters:
            args += ["-p", parameter]
        self._started[name] = self._started.get(name, 0) + 1
        log = self.log(name, self._started[name])
        with log.open("w") as handle:
            process = subprocess.Popen(args, stdout=handle, stderr=subprocess.STDOUT)
        self.running[name] = process
        return process

    def log(self, name: str, run: int | None = None) -> Path:
        return self.logs / f"{name}.{run or self._started[name]}.log"

    def text(self, name: str) -> str:
        return self.log(name).read_text(errors="replace")

    def check_alive(self) -> None:
        for name, process in self.running.items():
            if process.poll() is not None:
                tail = self.text(name).strip().splitlines()[-8:]
                raise AssertionError(f"{name} exited with {process.returncode}: {tail}")

    def kill(self, name: str) -> int:
        process = self.running.pop(name)
        process.send_signal(signal.SIGKILL)
        return process.wait(timeout=10)

    def stop(self) -> dict[str, int]:
        for process in self.running.values():
            if process.poll() is None:
                process.send_signal(signal.SIGINT)
        codes = {}
        for name, process in self.running.items():
            try:
                codes[name] = process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                codes[name] = process.wait()
        self.running.clear()
        return codes


@pytest.fixture
def processes(tmp_path) -> Iterator[NodeProcesses]:
    group = NodeProcesses(tmp_path / "logs")
    try:
        yield group
    finally:
        group.stop()
    for log in group.logs.glob("*.log"):
        assert "Traceback" not in log.read_text(errors="replace"), log


def rss_kib(pid: int) -> int:
    """Resident set of process ``pid`` (VmRSS of /proc/<pid>/status), KiB."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError(f"no VmRSS for {pid}")


def assert_safe_trajectory(trajectory: JointTrajectory) -> None:
    """What ik publishes: all joints, finite, inside the position and velocity limits."""
    assert list(trajectory.joint_names) == list(NAMES)
    times = [duration_to_seconds(p.time_from_start) for p in trajectory.points]
    assert len(times) >= 2 and np.all(np.diff(times) > 0)
    positions = np.array([p.positions for p in trajectory.points])
    velocities = np.array([p.velocities for p in trajectory.points])
    assert np.all(np.isfinite(positions)) and np.all(np.isfinite(velocities))
    for column, name in enumerate(NAMES):
        lower, upper = LIMITS[name]
        assert lower <= positions[:, column].min() and positions[:, column].max() <= upper, name
        assert np.abs(velocities[:, column]).max() <= joint(name).velocity * (1 + 1e-9), name


def assert_safe_command(command: JointState) -> None:
    """What sim_bridge publishes: all 26 joints, finite, inside the limits, one hip motor."""
    assert list(command.name) == list(NAMES)
    posture = dict(zip(command.name, command.position, strict=True))
    for name, value in posture.items():
        assert math.isfinite(value), (name, value)
        assert LIMITS[name][0] <= value <= LIMITS[name][1], (name, value)
    assert posture["LHipYawPitch"] == posture["RHipYawPitch"]


# --- the planner node under bad input and floods ---------------------------------------------


class BallProbe:
    """Sends ball poses to the planner and pairs every answer with its pose.

    The planner's status carries ``ball_stamp_ns``, the header stamp of the pose it answers;
    every pose sent gets a stamp of its own, so answers and poses pair up one to one.
    """

    def __init__(self, node: Node) -> None:
        self.node = node
        self.publisher = node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.sent: dict[int, tuple[float, str]] = {}  # stamp -> (wall time sent, kind)
        self.answers: dict[int, tuple[float, DiagnosticStatus, dict[str, str]]] = {}
        self.statuses: list[tuple[float, DiagnosticStatus, dict[str, str]]] = []
        self.trajectories: list[JointTrajectory] = []
        self.latched: dict[str, list] = {"zmp": [], "bounds": []}
        self._lock = threading.Lock()
        node.create_subscription(DiagnosticStatus, "/planner/status", self._on_status, DEEP_LATCHED)
        node.create_subscription(
            JointTrajectory, "/kick/joint_trajectory", self.trajectories.append, DEEP_LATCHED
        )
        node.create_subscription(PathMsg, "/planner/zmp", self.latched["zmp"].append, DEEP_LATCHED)
        node.create_subscription(
            Float64MultiArray, "/planner/zmp_bounds", self.latched["bounds"].append, DEEP_LATCHED
        )

    def _on_status(self, status: DiagnosticStatus) -> None:
        now = time.monotonic()
        values = {kv.key: kv.value for kv in status.values}
        with self._lock:
            self.statuses.append((now, status, values))
            if "ball_stamp_ns" in values:
                self.answers[int(values["ball_stamp_ns"])] = (now, status, values)

    def send(
        self,
        x: float,
        y: float,
        *,
        kind: str = "good",
        frame: str = "base_footprint",
        offset: float = 0.0,
        quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
    ) -> int:
        """Publish one pose stamped now + ``offset`` s (wall clock, the planner's); its stamp."""
        stamp = time.time_ns() + round(offset * 1e9)
        with self._lock:
            # Unique stamps, also for poses sent within one clock tick.
            while stamp in self.sent:
                stamp += 1
            self.sent[stamp] = (time.monotonic(), kind)
        msg = PoseStamped()
        msg.header.frame_id = frame
        msg.header.stamp = ns_to_time(stamp)
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = x, y, 0.05
        o = msg.pose.orientation
        o.x, o.y, o.z, o.w = quaternion
        self.publisher.publish(msg)
        return stamp

    def answer(self, stamp: int, timeout: float = 20.0) -> tuple[str, str, dict[str, str]]:
        wait_for(lambda: stamp in self.answers, timeout, f"the planner's answer to ball {stamp}")
        _, status, values = self.answers[stamp]
        return values["state"], status.message, values

    def wait_until_answered(self, timeout: float = 30.0) -> None:
        """Matched is not yet ready for samples: a pose that is answered is."""
        deadline = time.monotonic() + timeout
        sent: list[int] = []
        while not any(s in self.answers for s in sent):
            assert time.monotonic() < deadline, "the planner never answered a ball pose"
            sent.append(self.send(0.5, -0.05, kind="warm-up"))
            time.sleep(0.2)

    def latency(self, stamp: int) -> float:
        return self.answers[stamp][0] - self.sent[stamp][0]


def planner_options() -> PlanOptions:
    """The options the planner process plans with: those of config/planner.yaml."""
    p = yaml.safe_load((CONFIG_DIR / "planner.yaml").read_text())["planner"]["ros__parameters"]
    return PlanOptions(
        method=p["method"],
        kick_foot=p["kick_foot"],
        dt=p["dt"],
        zmp_margin=p["zmp_margin"],
        strike_height=p["strike_height"],
        default_distance=p["default_distance"],
        max_direction=p["max_direction"],
        com_correction=p["com_correction"],
        time_scale=p["time_scale"],
        workspace=Workspace(
            p["workspace_x_min"], p["workspace_x_max"], p["workspace_y_min"], p["workspace_y_max"]
        ),
    )


def node_plan(primitive, ball: np.ndarray):
    """The plan the planner process makes of ``ball``: with the shipped distance calibration
    and workspace map where they hold for the primitive (kick_data, as the node loads them)."""
    data = load_kick_data(primitive)
    return plan_kick(
        primitive,
        ball,
        planner_options(),
        calibration=data.calibration,
        workspace_map=data.workspace_map,
    )


def wait_out_the_kick(planned: dict[str, str]) -> None:
    """Until the planner takes balls again: the kick's end (busy_margin 0), on its wall clock."""
    end = int(planned["stamp_ns"]) * 1e-9 + float(planned["duration"])
    time.sleep(max(end - time.time() + 0.05, 0.0))


def _flood(probe: BallProbe, seconds: float, rate: float, make) -> list[int]:
    """``make(i)`` -> the kwargs of pose i, sent at ``rate`` Hz on absolute deadlines."""
    stamps = []
    start = time.monotonic()
    for i in range(round(seconds * rate)):
        delay = start + i / rate - time.monotonic()
        if delay > 0:
            time.sleep(delay)
        stamps.append(probe.send(**make(i)))
    return stamps


NAN, INF = math.nan, math.inf
# kind -> (pose, a fragment of the refusal): every kind of bad ball of the issue, and what the
# planner must say about it (msg_docs/planner.md, Rules).
BAD_BALLS: dict[str, tuple[dict, str]] = {
    "nan-position": ({"x": NAN, "y": -0.05}, "ball pose position is not finite"),
    "inf-position": ({"x": 0.165, "y": INF}, "ball pose position is not finite"),
    "huge-position": ({"x": 1e9, "y": -0.05}, "out of reach: outside the mapped x"),
    "unnormalised-quaternion": (
        {"x": 0.165, "y": -0.05, "quaternion": (0.0, 0.0, 0.0, 2.0)},
        "quaternion is not normalised (|q| = 2)",
    ),
    "nan-quaternion": (
        {"x": 0.165, "y": -0.05, "quaternion": (NAN, 0.0, 0.0, 1.0)},
        "orientation is not finite",
    ),
    "wrong-frame": ({"x": 0.165, "y": -0.05, "frame": "map"}, "frame 'map' is not"),
    "empty-frame": ({"x": 0.165, "y": -0.05, "frame": ""}, "frame '' is not 'base_footprint'"),
    "stale-stamp": ({"x": 0.165, "y": -0.05, "offset": -30.0}, "ball pose stamp is 30.0"),
    "future-stamp": ({"x": 0.165, "y": -0.05, "offset": 30.0}, "s in the future (limit 1.0 s)"),
    "outside-workspace": ({"x": 0.5, "y": -0.05}, "out of reach: outside the mapped x"),
    "inside-support-foot": ({"x": 0.03, "y": -0.005}, "overlaps the support foot"),
}


def bad_primitives(primitive: KickPrimitive) -> list[tuple[str, str]]:
    """(YAML, a fragment of the refusal): the primitive defects of the issue, as they would
    arrive on /learner/primitive (test_primitive.py tests the parser on every defect)."""

    def edited(change) -> str:
        data = primitive.to_dict()
        change(data)
        return yaml.safe_dump(data, sort_keys=False)

    return [
        ("foot_strike: [unclosed", "not valid YAML"),
        ("", "a kick primitive must be a mapping"),
        (edited(lambda d: d.update(format_version=1)), "format_version 1 is not supported"),
        (edited(two_dimensional), "'foot_retract' must have 3 dimensions"),
        (
            edited(lambda d: d["pelvis"]["weights"][0].__setitem__(7, float("nan"))),
            "weights contains non-finite values",
        ),
        (edited(lambda d: d.pop("foot_strike")), "lacks 'foot_strike'"),
    ]


@pytest.fixture(scope="class")
def planner_pipeline(tmp_path_factory) -> Iterator[tuple[NodeProcesses, BallProbe]]:
    """planner and ik processes (wall clock, no busy margin) and the test's probe."""
    group = NodeProcesses(tmp_path_factory.mktemp("planner") / "logs")
    group.start("planner", "busy_margin:=0.0")
    group.start("ik")
    try:
        with ros_context() as context:
            node = Node("ball_probe", context=context)
            probe = BallProbe(node)
            with spinning(context, node):
                wait_for(
                    lambda: (
                        probe.publisher.get_subscription_count() >= 1
                        and node.count_publishers("/kick/joint_trajectory") >= 1
                        and node.count_publishers("/planner/status") >= 1
                    ),
                    60,
                    "the planner and ik processes",
                )
                probe.wait_until_answered()
                yield group, probe
                group.check_alive()
            node.destroy_node()
    finally:
        codes = group.stop()
    assert codes == {"planner": 0, "ik": 0}
    for log in group.logs.glob("*.log"):
        assert "Traceback" not in log.read_text(errors="replace"), log


class TestPlannerNode:
    """The planner (and ik) processes; one pair for the whole class."""

    def test_bad_ball_flood_each_refused_with_its_reason_promptly(self, planner_pipeline):
        group, probe = planner_pipeline
        trajectories = len(probe.trajectories)
        kinds = list(BAD_BALLS)
        stamps = _flood(
            probe,
            2.0,
            200.0,
            lambda i: BAD_BALLS[kinds[i % len(kinds)]][0] | {"kind": kinds[i % len(kinds)]},
        )
        last_sent = time.monotonic()
        # Latest wins: the last pose is always answered, whatever was dropped before it.
        probe.answer(stamps[-1], timeout=5)
        answered = [s for s in stamps if s in probe.answers]
        for stamp in answered:
            kind = probe.sent[stamp][1]
            state, message, _ = probe.answer(stamp)
            assert state == "refused", (kind, message)
            assert BAD_BALLS[kind][1] in message, (kind, message)
            assert probe.answers[stamp][1].level == DiagnosticStatus.WARN
        latencies = np.array([probe.latency(s) for s in answered])
        fifth = max(len(latencies) // 5, 1)
        first, last = np.median(latencies[:fifth]), np.median(latencies[-fifth:])
        print(
            f"bad-ball flood: {len(stamps)} poses at 200 Hz, {len(answered)} answered; latency"
            f" median {1e3 * np.median(latencies):.2f} ms, p99"
            f" {1e3 * np.percentile(latencies, 99):.2f} ms, max {1e3 * latencies.max():.2f} ms;"
            f" median first fifth {1e3 * first:.2f} ms, last fifth {1e3 * last:.2f} ms"
        )
        # A refusal takes well under a period, so most poses are answered (those dropped were
        # overtaken by a newer one while the planner was off the CPU: latest wins), promptly,
        # and the delay does not grow over the flood (no queue builds up anywhere).
        assert len(answered) >= 0.5 * len(stamps)
        assert np.median(latencies) < 0.02
        assert np.percentile(latencies, 99) < 0.25
        assert last < first + 0.01
        # Answers come in the order the poses were sent: nothing old is handled late.
        order = sorted(answered, key=lambda s: probe.answers[s][0])
        assert order == sorted(answered, key=lambda s: probe.sent[s][0])
        # And no backlog to drain after the flood: the subscription keeps the latest pose alone,
        # so a planner held off the CPU at the end (one 0.34 s stall in a full suite run) leaves
        # at most that one pose to answer late; a queue would leave many.
        time.sleep(0.3)
        late = [s for s in answered if probe.answers[s][0] > last_sent + 0.25]
        assert len(late) <= 1, [probe.answers[s][0] - last_sent for s in late]
        assert len(probe.trajectories) == trajectories  # nothing planned, nothing to execute
        group.check_alive()

    def test_good_ball_flood_plans_once_and_the_latest_pose_wins(self, planner_pipeline):
        group, probe = planner_pipeline
        trajectories_before = len(probe.trajectories)
        statuses_before = len(probe.statuses)
        # Good balls, each a little different, 200 per second for 1.5 s: the first is planned,
        # the others arrive while it is planned (dropped but the latest) and while it runs. They
        # differ by less than replan_min_shift (5 mm): a ball that moved farther during the kick
        # is a re-plan (test_replan.py).
        stamps = _flood(probe, 1.5, 200.0, lambda i: {"x": 0.165 + 0.002 * (i % 3), "y": -0.05})
        last_sent = time.monotonic()
        probe.answer(stamps[-1], timeout=5)
        answered = [s for s in stamps if s in probe.answers]
        states = [probe.answers[s][2]["state"] for s in answered]
        assert states[0] == "planned" and states.count("planned") == 1, states
        planned = answered[0]
        assert all(
            "a kick is running for another" in probe.answers[s][1].message for s in answered[1:]
        )
        # Latest wins: the pose handled after the plan is one sent right before it was taken,
        # the poses in between were dropped (depth 1), never queued.
        plan_done = probe.answers[planned][0]
        after = answered[1]
        skipped = [s for s in stamps if planned < s < after]
        planning = float(probe.answers[planned][2]["planning_time"])
        print(
            f"good-ball flood: {len(stamps)} poses, {len(answered)} answered, 1 planned in"
            f" {1e3 * planning:.1f} ms (answer after {1e3 * probe.latency(planned):.1f} ms);"
            f" {len(skipped)} poses sent meanwhile dropped, the next answered one sent"
            f" {1e3 * (plan_done - probe.sent[after][0]):.1f} ms before the plan's status arrived"
        )
        assert probe.sent[after][0] > plan_done - 0.05
        assert all(s not in probe.answers for s in skipped)
        busy = [probe.latency(s) for s in answered[1:]]
        assert np.median(busy) < 0.02
        time.sleep(0.3)
        assert max(probe.answers[s][0] for s in answered) < last_sent + 0.25
        # Exactly one trajectory, and it is safe.
        wait_for(lambda: len(probe.trajectories) > trajectories_before, 10, "the trajectory")
        time.sleep(0.2)
        (trajectory,) = probe.trajectories[trajectories_before:]
        assert time_to_ns(trajectory.header.stamp) == int(probe.answers[planned][2]["stamp_ns"])
        assert_safe_trajectory(trajectory)
        assert len(probe.statuses) - statuses_before == len(answered)
        wait_out_the_kick(probe.answers[planned][2])
        group.check_alive()

    def test_ball_on_the_support_foot_is_refused_whatever_the_workspace(self, planner_pipeline):
        group, probe = planner_pipeline
        client = AsyncParameterClient(probe.node, "planner")
        before = len(probe.trajectories)
        widened = [("workspace_x_min", 0.0), ("workspace_y_max", 0.0), ("kick_foot", "right")]
        assert client.wait_for_services(timeout_sec=10)
        configured = {name: get_remote(client, name) for name, _ in widened}
        try:
            for name, value in widened:
                assert set_remote(client, name, value).successful, name
            state, message, _ = probe.answer(probe.send(0.03, 0.0))
            assert state == "refused"
            assert "overlaps the support foot (left sole)" in message
            # kick_foot right: a ball on the left foot is the support foot's too.
            state, message, _ = probe.answer(probe.send(0.03, 0.05))
            assert state == "refused"
            assert "x=0.030 y=0.050 m overlaps the support foot (left sole)" in message
        finally:
            # Back to the configured values for the tests that follow.
            for name, value in configured.items():
                assert set_remote(client, name, value).successful, name
        assert len(probe.trajectories) == before
        group.check_alive()

    def test_bad_primitives_on_the_topic_are_refused_and_planning_goes_on(self, planner_pipeline):
        group, probe = planner_pipeline
        shipped = load_primitive(default_primitive_file())
        publisher = probe.node.create_publisher(String, "/learner/primitive", DEEP_LATCHED)
        wait_for(lambda: publisher.get_subscription_count() >= 1, 10, "the planner")
        for text, fragment in bad_primitives(shipped):
            since = len(probe.statuses)
            publisher.publish(String(data=text))

            def refusal(since: int = since) -> DiagnosticStatus | None:
                return next(
                    (x[1] for x in probe.statuses[since:] if "primitive refused" in x[1].message),
                    None,
                )

            wait_for(refusal, 10, f"the refusal of a primitive ({fragment})")
            status = refusal()
            assert status.level == DiagnosticStatus.ERROR
            assert fragment in status.message, status.message
            assert "keeping the previous one" in status.message
        # Still the shipped primitive: the next ball is planned with it.
        state, message, values = probe.answer(probe.send(*GOOD_BALL))
        assert state == "planned", message
        expected = node_plan(shipped, np.array([*GOOD_BALL, 0.05]))
        stamp = int(values["stamp_ns"])
        wait_for(
            lambda: any(time_to_ns(t.header.stamp) == stamp for t in probe.trajectories), 10, "ik"
        )
        (trajectory,) = [t for t in probe.trajectories if time_to_ns(t.header.stamp) == stamp]
        assert len(trajectory.points) == len(expected.times)
        assert_safe_trajectory(trajectory)
        wait_out_the_kick(values)
        probe.node.destroy_publisher(publisher)
        group.check_alive()

    @settings(
        max_examples=8,
        deadline=None,
        suppress_health_check=[HealthCheck.too_slow],
    )
    @given(
        x=st.one_of(st.floats(0.1, 0.25), st.sampled_from([NAN, INF, -INF])),
        y=st.one_of(st.floats(-0.12, 0.12), st.sampled_from([NAN, 1e9])),
    )
    # A right and a left kick inside the workspace always: random balls mostly miss it.
    @example(x=0.165, y=-0.05)
    @example(x=0.18, y=0.06)
    def test_planner_node_plans_safely_or_refuses(self, planner_pipeline, x, y):
        """The property of test_plan_properties.py, over DDS against the node processes."""
        group, probe = planner_pipeline
        before = len(probe.trajectories)
        bounds_before = len(probe.latched["bounds"])
        state, message, values = probe.answer(probe.send(x, y))
        if state == "refused":
            assert message.startswith("ball refused: ") and len(message) > len("ball refused: ")
            time.sleep(0.1)
            assert len(probe.trajectories) == before
        else:
            assert state == "planned", message
            stamp = int(values["stamp_ns"])
            wait_for(
                lambda: any(time_to_ns(t.header.stamp) == stamp for t in probe.trajectories),
                10,
                "ik's trajectory",
            )
            (trajectory,) = [t for t in probe.trajectories if time_to_ns(t.header.stamp) == stamp]
            assert_safe_trajectory(trajectory)
            wait_for(
                lambda: (
                    len(probe.latched["bounds"]) > bounds_before
                    and any(time_to_ns(m.header.stamp) == stamp for m in probe.latched["zmp"])
                ),
                10,
                "the plan's ZMP and bounds",
            )
            zmp = [m for m in probe.latched["zmp"] if time_to_ns(m.header.stamp) == stamp][-1]
            _, points = path_arrays(zmp)
            bounds = np.array(probe.latched["bounds"][-1].data).reshape(-1, 4)
            assert len(bounds) == len(points)
            assert np.all(np.isfinite(points)) and np.all(np.isfinite(bounds))
            tolerance = 1e-9
            assert np.all(points[:, 0] >= bounds[:, 0] - tolerance)
            assert np.all(points[:, 0] <= bounds[:, 1] + tolerance)
            assert np.all(points[:, 1] >= bounds[:, 2] - tolerance)
            assert np.all(points[:, 1] <= bounds[:, 3] + tolerance)
            wait_out_the_kick(values)
        group.check_alive()


# --- faults: the planner killed and restarted ---------------------------------------------


def test_planner_killed_and_restarted_gets_the_latched_primitive_again(processes):
    quick = learn_primitive([read_demonstration_bag(demonstration_bag("quick"))])
    ball = np.array([*GOOD_BALL, 0.05])
    expected = node_plan(quick, ball).foot
    shipped = node_plan(load_primitive(default_primitive_file()), ball).foot
    # The learner's primitive (from the quick kick) plans differently from the shipped file:
    # the foot path says which primitive the planner used.
    assert expected.shape != shipped.shape or np.abs(expected - shipped).max() > 0.01
    # Primitive file missing: reported, and the planner waits for a primitive on the topic.
    processes.start("planner", "primitive_file:=/nonexistent/kick.yaml", "busy_margin:=0.0")
    with ros_context() as context:
        node = Node("restart_probe", context=context)
        probe = BallProbe(node)
        foot: list[PathMsg] = []
        node.create_subscription(PathMsg, "/planner/foot_path", foot.append, DEEP_LATCHED)

        def wait_for_status(fragment: str, since: int) -> DiagnosticStatus:
            def found() -> DiagnosticStatus | None:
                return next(
                    (s for _, s, _ in probe.statuses[since:] if fragment in s.message), None
                )

            wait_for(found, 60, f"a planner status '{fragment}'")
            processes.check_alive()
            return found()

        def plans_with_the_learned_primitive() -> None:
            state, message, values = probe.answer(probe.send(*GOOD_BALL))
            assert state == "planned", message
            stamp = int(values["stamp_ns"])
            wait_for(
                lambda: any(time_to_ns(f.header.stamp) == stamp for f in foot), 10, "foot path"
            )
            (path,) = [f for f in foot if time_to_ns(f.header.stamp) == stamp]
            np.testing.assert_allclose(path_arrays(path)[1], expected, atol=1e-9)

        with spinning(context, node):
            refused = wait_for_status("primitive_file refused", 0)
            assert refused.level == DiagnosticStatus.ERROR
            assert "primitive file /nonexistent/kick.yaml does not exist" in refused.message
            probe.wait_until_answered()
            state, message, _ = probe.answer(probe.send(*GOOD_BALL))
            assert (state, message) == (
                "refused",
                "ball refused: no primitive loaded or received yet",
            )
            learner = processes.start("learner", f"bag_paths:=[{demonstration_bag('quick')}]")
            wait_for_status("primitive received from /learner/primitive", 0)
            plans_with_the_learned_primitive()

            assert processes.kill("planner") == -signal.SIGKILL
            since = len(probe.statuses)
            # Restarted as it normally runs: it loads the shipped file, then the learner's
            # latched primitive (sent long ago, never again) replaces it.
            processes.start("planner", "busy_margin:=0.0")
            wait_for_status("primitive received from /learner/primitive", since)
            probe.wait_until_answered()
            plans_with_the_learned_primitive()
            assert learner.poll() is None  # the same learner process throughout
        node.destroy_node()
    assert processes.stop() == {"learner": 0, "planner": 0}


# --- parameters: every invalid value of every node ----------------------------------------

# Values no generic rule can make up: one or more for every validator and every rule of every
# node (test_every_constraint_has_an_invalid_example keeps this complete).
VALIDATOR_EXAMPLES: dict[tuple[str, str], list[object]] = {
    ("learner", "bag_paths"): [[""], ["/a.mcap", "/a.mcap"]],
    ("learner", "output_file"): ["/nonexistent-directory/kick.yaml"],
    ("planner", "frame_id"): [""],
    ("player", "topics"): [["relative"], ["/a", "/a"]],
    ("recorder", "topics"): [["relative"], ["/a", "/a"]],
    ("recorder", "exclude_topics"): [["relative"]],
    ("recorder", "joint_states_topic"): ["joint_states"],
    ("recorder", "pose_frames"): [
        ["/sim/torso_pose"],
        ["sim/torso_pose=torso"],
        ["/sim/torso_pose=torso", "/sim/torso_pose=ball"],
    ],
}
RULE_EXAMPLES: dict[tuple[str, str], list[dict[str, object]]] = {
    ("learner", "bag_paths may list at most max_demonstrations bags"): [
        {"bag_paths": [f"/bag{i}" for i in range(6)]}
    ],
    ("planner", "x_min must be < x_max"): [{"workspace_x_min": 0.3}],
    ("planner", "y_min must be < y_max"): [{"workspace_y_min": -0.01}],
    ("recorder", "a topic cannot be both listed in topics and excluded"): [{"topics": ["/rosout"]}],
    ("sim", "control_period must be a whole number of physics steps (params_timestep)"): [
        {"control_period": 0.015}
    ],
    ("sim", "actuation_delay must be a whole number of control periods"): [
        {"actuation_delay": 0.015}
    ],
    ("sim", "mode lola runs LoLA's cycle: control_period must be 0.012"): [{"mode": "lola"}],
    ("sim", "lola_speed 0 (unpaced) needs lola_lockstep"): [
        {"mode": "lola", "control_period": 0.012, "lola_speed": 0.0}
    ],
    ("sim", "mode lola takes no actuation_delay"): [
        {"mode": "lola", "control_period": 0.012, "actuation_delay": 0.012}
    ],
    ("lola_bridge", "hold_stiffness must not exceed kick_stiffness"): [
        {"hold_stiffness": 0.9, "kick_stiffness": 0.8}
    ],
}


def _generic_invalid(spec: ParameterSpec) -> list[tuple[object, str]]:
    """Values of the wrong type, out of range, or not among the choices; with the reason."""
    wrong_type = 7 if spec.ptype == Parameter.Type.STRING else "seven"
    cases: list[tuple[object, str]] = [(wrong_type, "expecting type")]
    if spec.range is not None:
        low, high = spec.range
        step = 1 if spec.ptype == Parameter.Type.INTEGER else max(1.0, float(high - low))
        cases += [(low - step, "out of range"), (high + step, "out of range")]
    if spec.choices:
        cases.append(("no-such-choice", "must be one of"))
    return cases


def _invalid_cases() -> list[tuple[str, dict[str, object], str]]:
    """(node, overrides, reason fragment) for every invalid value this file knows."""
    cases = []
    for node, table in sorted(node_tables().items()):
        for spec in table.specs:
            for value, reason in _generic_invalid(spec):
                cases.append((node, {spec.name: value}, reason))
            for value in VALIDATOR_EXAMPLES.get((node, spec.name), []):
                assert spec.validator is not None
                cases.append((node, {spec.name: value}, spec.validator.reason))
        for rule in table.rules:
            for overrides in RULE_EXAMPLES.get((node, rule.reason), []):
                cases.append((node, overrides, rule.reason))
    return cases


INVALID = _invalid_cases()


def _case_id(case: tuple[str, dict[str, object], str]) -> str:
    node, overrides, _ = case
    return f"{node}-" + "-".join(f"{k}={v!r}" for k, v in overrides.items())


def test_every_constraint_has_an_invalid_example():
    for node, table in node_tables().items():
        for spec in table.specs:
            if spec.validator is not None:
                assert (node, spec.name) in VALIDATOR_EXAMPLES, (node, spec.name)
        for rule in table.rules:
            assert (node, rule.reason) in RULE_EXAMPLES, (node, rule.reason)
    assert len(INVALID) > 100


@pytest.fixture(scope="module")
def parameter_context():
    with ros_context() as context:
        yield context


@pytest.mark.parametrize("case", INVALID, ids=[_case_id(c) for c in INVALID])
def test_invalid_value_in_a_params_file_refuses_start_with_the_reason(
    parameter_context, tmp_path, case
):
    node_name, overrides, reason = case
    table: ParameterTable = node_tables()[node_name]
    # The node's own config file, with the bad value written into a copy of it.
    params = yaml.safe_load((CONFIG_DIR / f"{node_name}.yaml").read_text())
    params[node_name]["ros__parameters"].update(overrides)
    path = tmp_path / f"{node_name}.yaml"
    path.write_text(yaml.safe_dump(params))
    node = Node(
        node_name, context=parameter_context, cli_args=["--ros-args", "--params-file", str(path)]
    )
    try:
        with pytest.raises(ParameterError) as error:
            table.declare(node)
    finally:
        node.destroy_node()
    text = str(error.value)
    assert text.startswith(f"node '{node_name}' refuses to start, invalid parameters:")
    assert any(f"'{name}'" in text for name in overrides), text
    assert reason in text, text


@pytest.mark.parametrize("case", INVALID, ids=[_case_id(c) for c in INVALID])
def test_invalid_runtime_change_is_rejected_and_the_old_value_kept(parameter_context, case):
    node_name, overrides, _ = case
    table: ParameterTable = node_tables()[node_name]
    node = Node(node_name, context=parameter_context)
    try:
        params = table.declare(node)
        before = params.values()
        changes = [Parameter(name, value=value) for name, value in overrides.items()]
        result = node.set_parameters_atomically(changes)
        assert not result.successful
        assert result.reason
        assert params.values() == before
    finally:
        node.destroy_node()


def test_node_processes_refuse_bad_start_values_with_exit_code_1():
    """The main() path of the nodes whose own tests do not start a process with a bad value
    (learner, player and recorder do: test_learner.py, test_player.py, test_recorder.py)."""
    bad = {
        "sim": "control_period:=0.015",
        "sim_bridge": "feedback_limit:=0.9",
        "ik": "max_fk_error:=0.0",
        "planner": "method:=magic",
    }
    runs = {
        node: subprocess.Popen(
            [
                *(sys.executable, "-m", f"dmp_kick.nodes.{node}", "--ros-args"),
                *("--params-file", str(CONFIG_DIR / f"{node}.yaml"), "-p", value),
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for node, value in bad.items()
    }
    try:
        for node, run in runs.items():
            _, err = run.communicate(timeout=60)
            assert run.returncode == 1, (node, err)
            assert f"node '{node}' refuses to start, invalid parameters:" in err
            assert f"'{bad[node].split(':=')[0]}'" in err
            assert "Traceback" not in err
    finally:
        for run in runs.values():  # none left behind if one hangs
            run.kill()
            run.wait()


# --- faults: the simulator diverging --------------------------------------------------------


def test_simulator_divergence_forced_from_outside_is_detected_reported_and_reset(processes):
    processes.start("sim", "max_real_time_factor:=0.0")
    processes.start("sim_bridge")
    with ros_context() as context:
        node = Node("divergence_probe", context=context)
        clock: list[int] = []
        fallen: list[tuple[int, bool]] = []
        states: list[JointState] = []
        commands: list[JointState] = []
        node.create_subscription(Clock, "/clock", lambda m: clock.append(time_to_ns(m.clock)), DEEP)
        node.create_subscription(
            Bool, "/sim/fallen", lambda m: fallen.append((clock[-1] if clock else -1, m.data)), DEEP
        )
        watched = [
            node.create_subscription(JointState, "/joint_states", states.append, DEEP),
            node.create_subscription(JointState, "/joint_commands", commands.append, DEEP),
        ]
        place = node.create_publisher(PointStamped, "/sim/place_ball", RELIABLE_10)
        reset = node.create_client(Trigger, "/sim/reset")
        with spinning(context, node):
            wait_for(lambda: clock and clock[-1] >= 500 * MS, 90, "the lock-step loop")
            wait_for(lambda: place.get_subscription_count() >= 1, 10, "the sim's place_ball")
            # The loop runs several times faster than real time: this probe may match the
            # bridge's commands only after the first periods, and seeing a writer is not yet
            # being seen by it (on a loaded machine a writer sent to this reader only some
            # 150 ms of sim time after the reader had counted it). Every period is watched
            # from the tick after the first state and command this probe received.
            wait_for(lambda: all(s.get_publisher_count() >= 1 for s in watched), 10, "the probe")
            wait_for(lambda: states and commands, 10, "the first state and command")
            first = max(time_to_ns(m.header.stamp) for m in (states[0], commands[0]))
            wait_for(lambda: clock[-1] >= first + 50 * MS, 20, "periods after the first")
            watched_from = first + 10 * MS
            assert not any(flag for _, flag in fallen)
            # A ball 1e11 m away: MuJoCo finds the state unstable (bad qpos) and resets it.
            ball = PointStamped()
            ball.header.frame_id = "base_footprint"
            ball.point.x = 1e11
            place.publish(ball)
            wait_for(lambda: any(flag for _, flag in fallen), 10, "/sim/fallen after the blow-up")
            diverged = next(t for t, flag in fallen if flag)
            wait_for(lambda: clock[-1] >= diverged + 500 * MS, 20, "0.5 s after the divergence")
            # Latched until the reset, then cleared; the loop never stopped.
            assert all(flag for t, flag in fallen if t >= diverged)
            future = reset.call_async(Trigger.Request())
            wait_for(future.done, 10, "/sim/reset")
            wait_for(lambda: not fallen[-1][1], 10, "/sim/fallen cleared by the reset")
            mark = clock[-1]
            wait_for(lambda: clock[-1] >= mark + 200 * MS, 20, "the loop after the reset")
        node.destroy_node()
    log = processes.text("sim")
    assert "physics diverged" in log and "mjWARN_BADQPOS" in log, log
    ticks = sorted(set(clock))
    assert np.all(np.diff(ticks) == 10 * MS)  # time went on, period after period
    for state in states:
        values = [*state.position, *state.velocity, *state.effort]
        assert all(math.isfinite(v) for v in values)
    # The state published right after the divergence is the kick stance again.
    after = next(s for s in states if time_to_ns(s.header.stamp) >= diverged)
    error = max(abs(p - STANCE[n]) for n, p in zip(after.name, after.position, strict=True))
    assert error < 0.015
    # A command for every period watched (the last one may still have been on its way).
    command_stamps = {time_to_ns(c.header.stamp) for c in commands}
    assert {t for t in ticks[:-1] if t >= watched_from} <= command_stamps
    for command in commands:
        assert_safe_command(command)
    print(
        f"divergence at {diverged / 1e9:.2f} s of sim time: detected, world reset (stance"
        f" error {1000 * error:.1f} mrad), {len(states)} states and"
        f" {len(commands)} commands all finite and safe"
    )
    assert processes.stop() == {"sim": 0, "sim_bridge": 0}


# --- faults: the recorder killed ------------------------------------------------------------

LOAD_JOINTS = [f"Joint{j:02d}" for j in range(26)]


def load_state(i: int) -> JointState:
    """Message ``i`` of a 26-joint load stream; its header stamp is the send time."""
    msg = JointState(name=LOAD_JOINTS)
    msg.header.stamp = ns_to_time(time.time_ns())
    msg.position = [0.001 * i + j for j in range(26)]
    msg.velocity = [0.01 * j for j in range(26)]
    msg.effort = [0.1] * 26
    return msg


def padded(data: bytes) -> bytes:
    """Between processes DDS pads a CDR payload to a multiple of 4 bytes."""
    return data + b"\x00" * (-len(data) % 4)


def test_recorder_killed_leaves_a_bag_recoverable_up_to_its_last_chunk(processes, tmp_path):
    bag = tmp_path / "killed"
    recorder = processes.start(
        "recorder",
        f"bag_path:={bag}",
        "topics:=[/load/joint_states]",
        "discovery_period:=0.1",
        "status_period:=0.1",
    )
    count = 3000
    with ros_context() as context:
        node = Node("load_talker", context=context)
        publisher = node.create_publisher(JointState, "/load/joint_states", DEEP)
        written = [0]

        def on_status(status: DiagnosticStatus) -> None:
            values = {kv.key: kv.value for kv in status.values}
            written[0] = int(values["messages_written"])

        node.create_subscription(DiagnosticStatus, "/recorder/status", on_status, DEEP_LATCHED)
        sent: list[bytes] = []
        with spinning(context, node):
            wait_for(lambda: publisher.get_subscription_count() >= 1, 60, "the recorder")
            start = time.monotonic()
            for i in range(count):
                delay = start + i * 1e-3 - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                sent.append(serialize_message(load_state(i)))
                publisher.publish(sent[-1])
            wait_for(lambda: written[0] >= count, 20, "every message written")
            confirmed = written[0]
            assert processes.kill("recorder") == -signal.SIGKILL
        node.destroy_node()
    assert recorder.returncode == -signal.SIGKILL
    assert not (bag / "metadata.yaml").exists()
    with pytest.raises(BagError, match=r"without metadata\.yaml"):
        BagReader(bag)
    out = tmp_path / "recovered"
    done = subprocess.run(
        [str(Path(sys.executable).with_name("dmp-kick")), "recover-bag", str(bag), str(out)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    print(done.stdout.strip())
    with BagReader(out) as reader:
        recovered = [m.data for m in reader.messages()]
    assert recovered == [padded(d) for d in sent[: len(recovered)]]
    # Lost: only the chunk rosbags was filling (closed at 1 MiB), never a closed one.
    record = len(padded(sent[0])) + 2 + 4 + 8 + 8 + 9
    per_chunk = 2**20 // record + 1
    assert len(recovered) >= confirmed - per_chunk
    # Closed properly: any mcap reader reads the recovered bag through its summary.
    (recovered_file,) = out.glob("*.mcap")
    with recovered_file.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None and summary.statistics.message_count == len(recovered)
    print(
        f"recorder SIGKILL after {confirmed} messages written: {len(recovered)} recovered"
        f" ({confirmed - len(recovered)} lost with the open chunk, at most {per_chunk})"
    )


def test_recover_bag_keeps_complete_chunks_and_refuses_what_it_cannot_read(tmp_path):
    """recover_bag on cut copies of one closed bag: a prefix of whole chunks, or a reason."""
    string = typestore().types["std_msgs/msg/String"]
    sent = [
        serialize(string(data=f"{i:04d}" + "x" * 1000), "std_msgs/msg/String") for i in range(2500)
    ]
    with BagWriter(tmp_path / "whole") as writer:
        writer.add_topic("/chatter", "std_msgs/msg/String")
        for i, data in enumerate(sent):
            writer.write("/chatter", i, data)
    whole = (tmp_path / "whole" / "whole.mcap").read_bytes()
    complete = recover_bag(tmp_path / "whole", tmp_path / "whole_copy")
    assert complete.message_count == len(sent) and complete.problem == ""
    assert "the file was complete" in complete.describe()

    def recovered(cut: int) -> tuple[list[bytes], str]:
        source = tmp_path / f"cut{cut}.mcap"
        source.write_bytes(whole[:cut])
        result = recover_bag(source, tmp_path / f"out{cut}")
        assert result.kept_bytes <= cut
        with BagReader(tmp_path / f"out{cut}") as reader:
            return [m.data for m in reader.messages()], result.problem

    # Cut inside the second chunk: the first chunk's messages, exactly.
    first, problem = recovered(len(whole) // 2)
    assert 0 < len(first) < len(sent) and first == sent[: len(first)]
    assert problem == "the file ends inside a record (written in part)"
    # Cut in the summary after the data section: nothing is missing.
    assert recovered(len(whole) - 100) == (sent, "")
    for cut, problem in ((100, "holds no message in a complete chunk"), (0, "no mcap magic")):
        source = tmp_path / f"short{cut}.mcap"
        source.write_bytes(whole[:cut])
        with pytest.raises(BagError, match=problem):
            recover_bag(source, tmp_path / f"none{cut}")
        assert not (tmp_path / f"none{cut}").exists()
    (tmp_path / "text.mcap").write_text("not a bag")
    with pytest.raises(BagError, match="no mcap magic"):
        recover_bag(tmp_path / "text.mcap", tmp_path / "none")
    with pytest.raises(BagError, match="already exists; refusing to overwrite it"):
        recover_bag(tmp_path / "whole", tmp_path / "whole_copy")


# --- load: every node, the recorder and a 1 kHz stream, for minutes of simulated time -------

#: Simulated seconds of the load test. The issue's 5 minutes (300) take 2-3 minutes of wall
#: time on 2 cores; the default run, within the CI budget, does one minute.
LOAD_SIM_SECONDS = float(os.environ.get("DMP_KICK_LOAD_SIM_SECONDS", "60"))
#: Topics the recorder leaves out (its defaults and its own status).
UNRECORDED = {"/rosout", "/parameter_events", "/recorder/status"}
LOAD_NODES = ("recorder", "sim", "sim_bridge", "ik", "planner", "learner")


def _stamp_and_frame(data: bytes) -> tuple[int, str]:
    """(header stamp ns, frame_id) of a CDR message that starts with a std_msgs/Header."""
    sec, nanosec, length = struct.unpack_from("<iII", data, 4)
    return sec * 1_000_000_000 + nanosec, data[16 : 16 + length - 1].decode()


def _clock_ns(data: bytes) -> int:
    sec, nanosec = struct.unpack_from("<iI", data, 4)
    return sec * 1_000_000_000 + nanosec


class LoadDriver:
    """The test's side of the load run: the 1 kHz stream, the sim time, kicks and resets."""

    def __init__(self, node: Node) -> None:
        self.node = node
        self.stream = node.create_publisher(JointState, "/load/joint_states", DEEP)
        self.ball = node.create_publisher(PoseStamped, "/ball_pose", RELIABLE_LATEST)
        self.reset = node.create_client(Trigger, "/sim/reset")
        self.sim_ns = -1
        self.bridge: list[dict[str, str]] = []
        self.planner: list[dict[str, str]] = []
        self.recorder: dict[str, str] = {}
        self.sent = 0
        self.stop = threading.Event()
        node.create_subscription(DiagnosticStatus, "/sim_bridge/status", self._on_bridge, DEEP)
        node.create_subscription(
            DiagnosticStatus,
            "/planner/status",
            lambda s: self.planner.append(self._values(s)),
            DEEP_LATCHED,
        )
        node.create_subscription(
            DiagnosticStatus,
            "/recorder/status",
            lambda s: self.recorder.update(self._values(s)),
            DEEP_LATCHED,
        )

    @staticmethod
    def _values(status: DiagnosticStatus) -> dict[str, str]:
        return {kv.key: kv.value for kv in status.values} | {"_message": status.message}

    def _on_bridge(self, status: DiagnosticStatus) -> None:
        values = self._values(status)
        self.bridge.append(values)
        if values["sim_time"]:
            sec, nanosec = values["sim_time"].split(".")
            self.sim_ns = int(sec) * 1_000_000_000 + int(nanosec)

    def publish_stream(self) -> None:
        """1 kHz on absolute deadlines (late messages go at once) until told to stop; the
        frame_id is the message's number, the stamp its send time."""
        message = JointState(
            name=LOAD_JOINTS, position=[0.0] * 26, velocity=[0.0] * 26, effort=[0.0] * 26
        )
        start = time.monotonic()
        while not self.stop.is_set():
            delay = start + self.sent * 1e-3 - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            message.header.frame_id = str(self.sent)
            message.header.stamp = ns_to_time(time.time_ns())
            self.stream.publish(message)
            self.sent += 1

    def kick(self) -> None:
        """A ball pose at the sim time; the kick runs (air kick: the ball is parked aside)."""
        msg = PoseStamped()
        msg.header.frame_id = "base_footprint"
        msg.header.stamp = ns_to_time(self.sim_ns)
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (*GOOD_BALL, 0.05)
        msg.pose.orientation.w = 1.0
        self.ball.publish(msg)


@pytest.mark.slow
def test_all_nodes_under_the_recorder_at_1khz_lose_nothing_and_do_not_grow(processes, tmp_path):
    bag = tmp_path / "load"
    processes.start("recorder", f"bag_path:={bag}", "discovery_period:=0.2")
    processes.start("sim", "max_real_time_factor:=0.0")
    processes.start("sim_bridge")
    processes.start("planner", "use_sim_time:=true")
    processes.start("ik")
    processes.start("learner")
    pids = {name: processes.running[name].pid for name in LOAD_NODES}
    warm_up_ns = round(min(60.0, 0.25 * LOAD_SIM_SECONDS) * 1e9)
    end_ns = round(LOAD_SIM_SECONDS * 1e9)
    rss: dict[str, dict[str, int]] = {}
    # The recorder's resident set every fifth of the run: a trend, not just two points.
    recorder_rss: list[tuple[float, int]] = []
    kicks: list[int] = []
    with ros_context() as context:
        node = Node("load_driver", context=context)
        driver = LoadDriver(node)
        with spinning(context, node):
            wait_for(
                lambda: set(LOAD_NODES) <= set(node.get_node_names()), 90, "every node process"
            )
            wanted = {"/clock", "/joint_states", "/joint_commands", "/load/joint_states"}
            stream = threading.Thread(target=driver.publish_stream, daemon=True)
            wait_for(lambda: driver.stream.get_subscription_count() >= 1, 30, "the recorder")

            def published() -> set[str]:
                return {
                    topic
                    for topic, _ in node.get_topic_names_and_types()
                    if topic not in UNRECORDED and node.count_publishers(topic) > 0
                }

            # The recorder subscribes topic by topic as it finds them, and each new topic holds
            # up its executor for a moment (a stall of 0.3-0.5 s when the learner's came up
            # after the stream had started): the stream starts once it records every topic, so
            # that the delays measured are those of steady recording.
            wait_for(
                lambda: published() <= set(driver.recorder.get("topics", "").split(",")),
                30,
                "the recorder on every published topic",
            )
            stream.start()
            wait_for(
                lambda: wanted <= set(driver.recorder.get("topics", "").split(",")),
                30,
                "the recorder on every topic",
            )
            wall_start = time.monotonic()
            next_kick_ns = 20 * 1_000_000_000
            while driver.sim_ns < end_ns:
                processes.check_alive()
                if "warm-up" not in rss and driver.sim_ns >= warm_up_ns:
                    rss["warm-up"] = {name: rss_kib(pid) for name, pid in pids.items()}
                if driver.sim_ns >= len(recorder_rss) * end_ns / 5:
                    recorder_rss.append((driver.sim_ns * 1e-9, rss_kib(pids["recorder"])))
                if driver.sim_ns >= next_kick_ns and driver.sim_ns + 10e9 < end_ns:
                    # One kick a simulated minute, then the stance again for the next one.
                    kicks.append(len(driver.bridge))
                    driver.kick()
                    wait_for(
                        lambda: driver.bridge[-1]["state"] in ("done", "refused", "aborted"),
                        60,
                        "the kick in the simulation",
                    )
                    future = driver.reset.call_async(Trigger.Request())
                    wait_for(future.done, 10, "/sim/reset")
                    next_kick_ns += 60 * 1_000_000_000
                time.sleep(0.05)
            rss["end"] = {name: rss_kib(pid) for name, pid in pids.items()}
            wall = time.monotonic() - wall_start
            driver.stop.set()
            stream.join(timeout=10)
            sent = driver.sent
            # The recorder has taken every message it received, then the bag is closed (SIGINT).
            assert driver.stream.wait_for_all_acked(RclpyDuration(seconds=30))
            wait_for(
                lambda: driver.recorder.get("count /load/joint_states") == str(sent),
                30,
                "the recorder to take the last messages",
            )

            def taken() -> int:
                return sum(int(v) for k, v in driver.recorder.items() if k.startswith("count "))

            # The writer has caught up with what was taken by now (the sim still runs, so a
            # second of messages may be in flight): closing then has no backlog to write.
            taken_now = taken()
            wait_for(
                lambda: int(driver.recorder.get("messages_written", 0)) >= taken_now,
                60,
                "the recorder's writer to catch up",
            )
        recorder = processes.running.pop("recorder")
        recorder.send_signal(signal.SIGINT)
        try:
            code = recorder.wait(timeout=60)
        except subprocess.TimeoutExpired:
            # Its threads' stacks into its log (run_node's faulthandler), then the failure.
            recorder.send_signal(signal.SIGUSR1)
            time.sleep(1.0)
            recorder.kill()
            recorder.wait()
            raise AssertionError(
                "the recorder did not stop within 60 s of SIGINT:\n" + processes.text("recorder")
            ) from None
        assert code == 0
        node.destroy_node()
    codes = processes.stop()
    assert set(codes.values()) == {0}, codes

    # Every kick ran to its end in the simulation.
    done = [
        next(v for v in driver.bridge[k:] if v["state"] in ("done", "refused", "aborted"))
        for k in kicks
    ]
    assert kicks and all(v["state"] == "done" for v in done), done

    load_delay, clock_wall, clock_ticks = [], [], []
    joint_stamps, command_stamps, numbers = set(), [], []
    unsafe = []
    with BagReader(bag) as reader:
        counts = {name: info.count for name, info in reader.topics.items()}
        for message in reader.messages():
            if message.topic == "/load/joint_states":
                stamp, frame = _stamp_and_frame(message.data)
                numbers.append(int(frame))
                load_delay.append(message.timestamp_ns - stamp)
            elif message.topic == "/clock":
                clock_ticks.append(_clock_ns(message.data))
                clock_wall.append(message.timestamp_ns)
            elif message.topic == "/joint_states":
                joint_stamps.add(_stamp_and_frame(message.data)[0])
            elif message.topic == "/joint_commands":
                command = reader.deserialize(message)
                command_stamps.append(time_to_ns(command.header.stamp))
                try:
                    assert_safe_command(command)
                except AssertionError as error:
                    unsafe.append(str(error))
    assert unsafe == []
    # Zero lost: every message of the 1 kHz stream, in order; every simulated period.
    assert counts["/load/joint_states"] == sent
    assert numbers == list(range(sent))
    ticks = np.array(sorted(set(clock_ticks)))
    assert ticks[-1] >= end_ns
    # The recorder subscribes topic by topic as it discovers them, and stops a few simulated
    # seconds after end_ns (the sim runs on while it closes the bag): compare from the instant
    # it recorded all three topics to end_ns.
    since = int(max(ticks[0], min(joint_stamps), min(command_stamps)))
    periods = {int(t) for t in ticks if since <= t <= end_ns}
    assert periods == set(range(since, end_ns + 1, 10 * MS)), "a simulated period's clock lost"
    assert {t for t in joint_stamps if since <= t <= end_ns} == periods
    # The bridge answers every state.
    assert {t for t in command_stamps if since <= t <= end_ns} == periods

    # No latency drift: the recorder's receive delay, and the wall time per simulated window.
    windows = 5
    delay = np.array(load_delay) * 1e-9
    parts = np.array_split(delay, windows)
    medians = [float(np.median(p)) for p in parts]
    order = np.argsort(clock_ticks)
    tick_ns, wall_ns = np.array(clock_ticks)[order], np.array(clock_wall)[order]
    bounds = np.linspace(tick_ns[0], tick_ns[-1], windows + 1)
    rates = []
    for low, high in itertools.pairwise(bounds):
        inside = (tick_ns >= low) & (tick_ns <= high)
        rates.append((high - low) / (wall_ns[inside].max() - wall_ns[inside].min()))
    growth = {
        name: (rss["end"][name] - rss["warm-up"][name]) / rss["warm-up"][name] for name in pids
    }
    print(
        f"load: {LOAD_SIM_SECONDS:.0f} s of sim time in {wall:.1f} s wall"
        f" ({LOAD_SIM_SECONDS / wall:.2f}x),"
        f" {len(kicks)} kick(s); {sum(counts.values())} messages recorded, {sent} of {sent} on"
        f" /load/joint_states, {len(periods)} consecutive periods all recorded;"
        f" recorder receive delay median per fifth {[f'{1e3 * m:.2f}' for m in medians]} ms,"
        f" p99 {1e3 * np.percentile(delay, 99):.2f} ms, max {1e3 * delay.max():.1f} ms;"
        f" sim time per wall second per fifth {[f'{r:.2f}' for r in rates]};"
        " RSS warm-up -> end (MiB): "
        + ", ".join(
            f"{n} {rss['warm-up'][n] / 1024:.1f} -> {rss['end'][n] / 1024:.1f}" for n in pids
        )
        + "; recorder RSS (sim s, MiB): "
        + ", ".join(f"({t:.0f}, {kib / 1024:.1f})" for t, kib in recorder_rss)
    )
    assert medians[-1] < medians[0] + 0.005
    assert np.percentile(delay, 99) < 0.1
    assert min(rates[1:]) > 0.5 * rates[1]
    assert max(growth.values()) < 0.1, growth
