"""Node `lola_bridge` against the MuJoCo NAO's LoLA endpoint, through a proxy of the test's own
that stalls, truncates, garbles or cuts the link (lola_helpers.FaultProxy): the safe hold and
its status for each fault, the reconnection, and what every command on the wire obeys."""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from lola_helpers import JOINT_ORDER, FaultProxy
from rclpy.node import Node
from rclpy.parameter import Parameter
from ros_helpers import LATCHED, ros_context, spinning, wait_for
from std_msgs.msg import Float64, Header
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from dmp_kick.core.kick_control import kick_stance
from dmp_kick.model.nao_table import JOINTS
from dmp_kick.nodes.conversions import ns_to_time, seconds_to_duration
from dmp_kick.nodes.lola_bridge import LolaBridge
from dmp_kick.nodes.qos import RELIABLE_1000
from dmp_kick.sim.kick_run import stand_in_posture
from dmp_kick.sim.lola_endpoint import LolaEndpoint
from dmp_kick.sim.world import NaoWorld

SPEED = {j.name: j.velocity for j in JOINTS}  # rad/s, the datasheet's no-load speeds
#: The largest move of one 12 ms cycle per LoLA slot, with float32's rounding on the wire.
CYCLE_STEP = np.array([SPEED[n] * 0.012 for n in JOINT_ORDER]) + 1e-6
STANCE = kick_stance()


class Rig:
    """The endpoint (lock-step, real time), the proxy, the bridge and a probe node."""

    def __init__(self, tmp_path, context) -> None:
        self.world = NaoWorld(control_period=0.012)
        stand_in_posture(self.world, STANCE, "left")
        self.world.step(25)
        robot_path, proxy_path = str(tmp_path / "robocup"), str(tmp_path / "proxy")
        self.endpoint = LolaEndpoint(self.world, robot_path, speed=1.0, lockstep=True)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self.endpoint.run, args=(self._stop,), daemon=True)
        self._thread.start()
        self.proxy = FaultProxy(proxy_path, robot_path)
        self.bridge = LolaBridge(
            context=context,
            parameter_overrides=[
                Parameter("lola_socket", value=proxy_path),
                Parameter("state_timeout", value=0.3),
                Parameter("reconnect_period", value=0.1),
                Parameter("stand_time", value=0.2),
            ],
        )
        self.probe = Node("probe", context=context)
        self.status: list[DiagnosticStatus] = []
        self.probe.create_subscription(
            DiagnosticStatus, "/lola_bridge/status", self.status.append, RELIABLE_1000
        )
        self.periods: list[float] = []
        self.probe.create_subscription(
            Float64, "/kick/control_period", lambda m: self.periods.append(m.data), LATCHED
        )
        self.trajectory = self.probe.create_publisher(
            JointTrajectory, "/kick/joint_trajectory", LATCHED
        )
        self.sent = 0  # trajectories published: the bridge numbers them the same way

    def close(self) -> None:
        self.bridge.destroy_node()
        self.probe.destroy_node()
        self.proxy.close()
        self._stop.set()
        self._thread.join(timeout=5)

    def values(self, status: DiagnosticStatus) -> dict[str, str]:
        return {kv.key: kv.value for kv in status.values} | {"message": status.message}

    def latest(self) -> dict[str, str]:
        return self.values(self.status[-1])

    def wait_state(
        self, *states: str, timeout: float = 10.0, since: int = 0, about: str | None = None
    ) -> dict[str, str]:
        """The first status from index ``since`` in one of ``states`` (and about trajectory
        number ``about``, as its status writes it)."""

        def found() -> dict[str, str] | None:
            for status in self.status[since:]:
                values = self.values(status)
                if values["state"] in states and about in (None, values["trajectory_id"]):
                    return values
            return None

        wait_for(lambda: found() is not None, timeout, f"lola_bridge state {states}")
        return found()

    def send_head_motion(self, yaw: float, duration: float = 1.5) -> int:
        """HeadYaw to ``yaw`` over ``duration`` s from now, no support foot; returns the index
        of the first status after it."""
        message = JointTrajectory(
            header=Header(stamp=ns_to_time(self.bridge.get_clock().now().nanoseconds)),
            joint_names=["HeadYaw"],
            points=[
                JointTrajectoryPoint(positions=[yaw], time_from_start=seconds_to_duration(duration))
            ],
        )
        return self.publish(message)

    def publish(self, message: JointTrajectory) -> int:
        """Send a trajectory; the index of the first status after it (its number: ``sent``)."""
        since = len(self.status)
        self.sent += 1
        self.trajectory.publish(message)
        return since


@pytest.fixture(scope="module")
def rig(tmp_path_factory):
    with ros_context() as context:
        rig = Rig(tmp_path_factory.mktemp("lola"), context)
        try:
            with spinning(context, rig.bridge, rig.probe):
                rig.wait_state("idle", timeout=30)
                yield rig
        finally:
            rig.close()


def assert_commands_safe(rig: Rig) -> None:
    """Every command so far: finite, stiffness in [0, 1], and within a connection no position
    step beyond one cycle at the joint's velocity limit."""
    previous: tuple[int, np.ndarray] | None = None
    for connection, position, stiffness in list(rig.proxy.commands):
        position = np.array(position)
        assert np.all(np.isfinite(position)) and np.all(np.isfinite(stiffness))
        assert all(0.0 <= s <= 1.0 for s in stiffness)
        if previous is not None and previous[0] == connection:
            assert np.all(np.abs(position - previous[1]) <= CYCLE_STEP)
        previous = (connection, position)


def yaw_slot() -> int:
    return JOINT_ORDER.index("HeadYaw")


def test_a_trajectory_runs_with_stiffness_ramped_up_before_and_down_after(rig):
    assert rig.periods == [0.012]
    since = rig.send_head_motion(0.4, duration=0.6)
    rig.wait_state("done", since=since, about=str(rig.sent))
    started = next(i for i, s in enumerate(rig.status[since:], since) if "starts at" in s.message)
    # It started only once the stiffness had reached kick_stiffness (0.7 -> 1.0: 0.06 s).
    assert rig.values(rig.status[started])["stiffness"] == "1"
    # (The status of the last cycle goes out before that cycle's command.)
    wait_for(lambda: rig.proxy.commands[-1][1][yaw_slot()] > 0.399, 2, "the last command")
    assert max(c[1][yaw_slot()] for c in rig.proxy.commands) == pytest.approx(0.4, abs=1e-6)
    # And afterwards it comes back down to hold_stiffness.
    wait_for(lambda: rig.latest()["stiffness"] == "0.7", 5, "the stiffness to ramp down")
    assert_commands_safe(rig)


def test_a_trajectory_beyond_the_speed_limit_is_refused_before_it_starts(rig):
    before = len(rig.proxy.commands)
    since = rig.send_head_motion(-1.5, duration=0.1)  # 19 rad/s, HeadYaw manages 7.46
    refused = rig.wait_state("refused", since=since, about=str(rig.sent))
    assert "beyond its velocity limit" in refused["message"]
    time.sleep(0.2)
    yaws = [c[1][yaw_slot()] for c in rig.proxy.commands[before:]]
    assert len(yaws) > 5 and yaws == pytest.approx([0.4] * len(yaws), abs=1e-6)


def test_a_stale_trajectory_is_refused(rig):
    message = JointTrajectory(
        header=Header(stamp=ns_to_time(rig.bridge.get_clock().now().nanoseconds - 10**9)),
        joint_names=["HeadYaw"],
        points=[JointTrajectoryPoint(positions=[0.0], time_from_start=seconds_to_duration(1.0))],
    )
    since = rig.publish(message)
    refused = rig.wait_state("refused", since=since, about=str(rig.sent))
    assert "stale" in refused["message"]


def interrupted_motion(rig: Rig, fault: str) -> tuple[dict[str, str], int]:
    """A head motion, the fault injected half-way: the safe-hold status and the number of
    commands sent before the fault."""
    since = rig.send_head_motion(0.0 if rig.latest()["state"] == "done" else 0.4)
    wait_for(
        lambda: any("starts at" in s.message for s in rig.status[since:]), 5, "the motion to start"
    )
    time.sleep(0.4)
    before, injected = len(rig.proxy.commands), len(rig.status)
    rig.proxy.inject(fault)
    return rig.wait_state("safe_hold", since=injected), before


def test_a_stalled_endpoint_holds_the_last_command_and_goes_on_when_it_returns(rig):
    connections = int(rig.latest()["connections"])
    hold, before = interrupted_motion(rig, "stall")
    assert hold["fault"] == "missed_state"
    assert "no LoLA state for 0.300 s" in hold["message"] and "aborted" in hold["message"]
    last = rig.proxy.commands[before - 1][1]
    rig.proxy.resume()
    wait_for(lambda: len(rig.proxy.commands) > before + 10, 5, "cycles after the stall")
    # The same connection goes on; the positions hold where the motion was cut.
    assert int(rig.latest()["connections"]) == connections
    for _, position, _ in rig.proxy.commands[before:]:
        assert position == pytest.approx(last, abs=1e-6)
    assert_commands_safe(rig)


@pytest.mark.parametrize(
    ("fault", "reason"),
    [
        ("truncate", ("a truncated LoLA state: 500 of 896 bytes",)),
        ("garbage", ("a malformed LoLA state",)),
        # The bridge finds out reading (end of stream) or writing (broken pipe).
        ("disconnect", ("LoLA closed the connection", "LoLA socket error")),
    ],
)
def test_a_broken_link_holds_then_reconnects_and_stands_again(rig, fault, reason):
    connections = int(rig.latest()["connections"])
    hold, _ = interrupted_motion(rig, fault)
    assert hold["fault"] == "disconnected"
    assert any(text in hold["message"] for text in reason), hold["message"]
    assert "aborted" in hold["message"]
    since = len(rig.status)
    if fault != "garbage":
        time.sleep(0.5)
        rig.proxy.resume()
    idle = rig.wait_state("idle", since=since)
    assert int(idle["connections"]) == connections + 1
    # After reconnecting, the robot moved back into the kick stance.
    stance = np.array([STANCE[n] for n in JOINT_ORDER])
    wait_for(
        lambda: np.abs(np.array(rig.proxy.commands[-1][1]) - stance).max() < 1e-6,
        2,
        "the kick stance commanded",
    )
    assert_commands_safe(rig)


def test_a_fall_holds_with_low_stiffness_until_reconnected(rig):
    since = len(rig.status)
    with rig.endpoint.lock:
        # A push: the whole robot turns forward at 12 rad/s (8 rad/s it still survives).
        root = rig.world.model.joint("root").dofadr[0]
        rig.world.data.qvel[root + 4] = 12.0
    hold = rig.wait_state("safe_hold", since=since)
    assert hold["fault"] == "fall"
    wait_for(lambda: rig.latest()["stiffness"] == "0.1", 5, "the stiffness to ramp down")
    refused_at = rig.send_head_motion(0.2)
    refused = rig.wait_state("refused", since=refused_at, about=str(rig.sent))
    assert "has fallen" in refused["message"]
    assert_commands_safe(rig)
    angle = math.degrees(math.acos(rig.world.data.site_xmat[rig.world.model.site("torso").id, 8]))
    assert angle > 25.0
