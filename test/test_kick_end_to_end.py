"""End to end: every node its own process, a ball pose in, a kick in MuJoCo, a bag out; through
sim_bridge and through lola_bridge and the simulator's LoLA socket."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from dmp_kick.kick_session import SessionOptions, run_session


def session(out: Path, bridge: str = "sim") -> dict:
    options = SessionOptions(
        out=out, figures=False, video=False, progress=io.StringIO(), bridge=bridge
    )
    return run_session(options)


def decoded(bag: str, topics: list[str]) -> dict[str, list]:
    """The messages of ``topics`` in a run's bag, decoded by the mcap reader (not dmp_kick)."""
    messages: dict[str, list] = {topic: [] for topic in topics}
    with open(next(Path(bag).glob("*.mcap")), "rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for _, channel, _, message in reader.iter_decoded_messages(topics=topics):
            messages[channel.topic].append(message)
    return messages


def knot_spacing(trajectory) -> float:
    """The time between the points of a JointTrajectory, s (all equal)."""
    times = np.array(
        [p.time_from_start.sec + 1e-9 * p.time_from_start.nanosec for p in trajectory.points]
    )
    spacing = np.diff(times)
    assert np.ptp(spacing) < 1e-9
    return float(spacing[0])


@pytest.fixture(scope="module")
def first_run(recorded_kick: dict) -> dict:
    return recorded_kick


def test_a_published_ball_pose_produces_a_kick_in_which_the_ball_moves(first_run: dict) -> None:
    assert first_run["kick_side"] == "right"
    assert not first_run["fell"]
    assert first_run["kick_distance_m"] > 0.3
    assert first_run["foot_ball_error_mm"] < 15.0
    # The bag holds the whole run and an independent reader decodes it.
    with open(next(Path(first_run["bag"]).glob("*.mcap")), "rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        counts: dict[str, int] = {}
        for _, channel, _, _ in reader.iter_decoded_messages(
            topics=["/joint_states", "/kick/joint_trajectory", "/ball_pose", "/learner/primitive"]
        ):
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
    assert counts["/ball_pose"] == 1
    assert counts["/kick/joint_trajectory"] == 1
    assert counts["/learner/primitive"] >= 1
    # 100 Hz lock-step states over a kick of more than two seconds.
    assert counts["/joint_states"] > 200


def test_two_lockstep_runs_give_the_same_ball_travel(first_run: dict, tmp_path: Path) -> None:
    second = session(tmp_path / "again")
    assert second["kick_distance_m"] == pytest.approx(first_run["kick_distance_m"], abs=0.001), (
        f"first {first_run}, second {second}"
    )
    assert second["min_zmp_margin_mm"] == pytest.approx(first_run["min_zmp_margin_mm"], abs=0.1)


@pytest.fixture(scope="module")
def lola_run(tmp_path_factory: pytest.TempPathFactory) -> dict:
    return session(tmp_path_factory.mktemp("kick") / "lola", bridge="lola")


def test_through_lola_the_kick_has_the_outcome_it_has_through_sim_bridge(
    first_run: dict, lola_run: dict
) -> None:
    print({k: lola_run[k] for k in ("kick_distance_m", "foot_ball_error_mm", "zmp_share_inside")})
    assert lola_run["bridge"] == "lola_bridge" and first_run["bridge"] == "sim_bridge"
    assert lola_run["success"] and first_run["success"]
    assert not lola_run["fell"]
    assert lola_run["kick_distance_m"] > 0.3
    assert lola_run["foot_ball_error_mm"] < 15.0


def test_the_planner_plans_at_the_executing_bridge_s_cycle(first_run: dict, lola_run: dict) -> None:
    topics = ["/kick/joint_trajectory", "/kick/control_period"]
    sim, lola = decoded(first_run["bag"], topics), decoded(lola_run["bag"], topics)
    assert [m.data for m in sim["/kick/control_period"]] == [0.01]
    assert [m.data for m in lola["/kick/control_period"]] == [0.012]
    assert knot_spacing(sim["/kick/joint_trajectory"][0]) == pytest.approx(0.010, abs=1e-9)
    assert knot_spacing(lola["/kick/joint_trajectory"][0]) == pytest.approx(0.012, abs=1e-9)


def test_the_lola_run_s_bag_holds_the_robot_s_sensors_and_the_bridge_s_status(
    lola_run: dict,
) -> None:
    topics = ["/joint_states", "/imu", "/fsr/left", "/fsr/right", "/lola_bridge/status"]
    messages = decoded(lola_run["bag"], topics)
    # LoLA's 83 Hz over a kick of more than two seconds, each sensor once a cycle.
    assert len(messages["/joint_states"]) > 2.3 / 0.012
    # (The recorder starts and stops recording each topic at its own instant.)
    counts = [len(messages[t]) for t in ("/joint_states", "/imu", "/fsr/left", "/fsr/right")]
    assert max(counts) - min(counts) <= 2, counts
    assert all(len(m.name) == 26 and len(m.position) == 26 for m in messages["/joint_states"])
    # Standing before the kick (cycles 40-80, after the sim's first settling): the accelerometer
    # reads +g up and the FSRs carry the robot.
    standing = range(40, 80)
    up = np.median([messages["/imu"][i].linear_acceleration.z for i in standing])
    assert up == pytest.approx(9.81, abs=0.2)
    weight = np.median(
        [
            messages["/fsr/left"][i].wrench.force.z + messages["/fsr/right"][i].wrench.force.z
            for i in standing
        ]
    )
    assert weight == pytest.approx(5.36 * 9.81, rel=0.05)
    states = [
        {kv.key: kv.value for kv in m.values}["state"] for m in messages["/lola_bridge/status"]
    ]
    assert "executing" in states and "done" in states and "safe_hold" not in states
