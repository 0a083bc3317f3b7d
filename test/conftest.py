"""Test-wide isolation: every run gets its own ROS domain, discovery stays on localhost."""

import os
import random

import pytest


def pytest_configure(config: pytest.Config) -> None:
    # A domain per run (not per test) so that processes a test starts find each other,
    # while two test runs on one machine never see each other's traffic.
    os.environ["ROS_DOMAIN_ID"] = str(random.Random(os.getpid()).randint(1, 100))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def recorded_kick(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """One whole ``dmp-kick kick`` (every node its own process, the video rendered), shared by
    the tests that read its bag and video: a run costs tens of seconds."""
    import io

    from dmp_kick.kick_session import SessionOptions, run_session

    out = tmp_path_factory.mktemp("kick") / "run"
    return run_session(SessionOptions(out=out, figures=False, progress=io.StringIO()))
