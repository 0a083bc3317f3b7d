"""End to end: every node its own process, a ball pose in, a kick in MuJoCo, a bag out."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from dmp_kick.kick_session import SessionOptions, run_session


def session(out: Path) -> dict:
    options = SessionOptions(out=out, figures=False, video=False, progress=io.StringIO())
    return run_session(options)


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
