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
