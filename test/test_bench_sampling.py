"""The lock-step profile's sampler: py-spy's raw stacks are read, sorted and summed as documented.

The last test samples a real process (MuJoCo stepping the NAO scene) with py-spy.
"""

from __future__ import annotations

import subprocess
import sys
import time
from collections import Counter

import pytest

from dmp_kick.bench import sampling
from dmp_kick.bench.processes import BenchError

SPIN = "CachedWaitSetExecutor.spin_once (dmp_kick/nodes/executor.py:150)"
ADVANCE = "Sim._advance (dmp_kick/nodes/sim.py:408)"
RAW = "\n".join(
    [
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};{ADVANCE};mj_step (mujoco/libmujoco.so.4.0.1) 30",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};{ADVANCE};"
        "Publisher.publish (rclpy/publisher.py:72);rcl_publish_serialized_message (librcl.so);"
        "sem_post (libc.so.6) 20",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};rcl_wait (librcl.so);"
        "pthread_cond_timedwait (libc.so.6);0x7f02fcca3f16 (libc.so.6) 25",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};Executor._take_subscription"
        " (rclpy/executors.py:396);sensor_msgs__msg__joint_state__convert_to_py (libx.so) 5",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};{ADVANCE};"
        "NaoWorld.joint_arrays (dmp_kick/sim/world.py:200);malloc (libc.so.6) 10",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};"
        "ExitStack.__exit__ (contextlib.py:586);0x7f02fcca0000 (libc.so.6) 8",
        f"main (dmp_kick/nodes/sim.py:467);{SPIN};"
        "Executor._wait_for_ready_callbacks (rclpy/executors.py:601) 2",
        "threading_main (threading.py:1) 0",
        "",
    ]
)


def test_raw_stacks_are_counted_and_asleep_samples_dropped():
    stacks = sampling.parse_raw(RAW)
    assert sum(stacks.values()) == 100
    busy = sampling.busy(stacks)
    assert sum(busy.values()) == 75  # the 25 samples in pthread_cond_timedwait are sleep


def test_each_sample_goes_to_the_deepest_frame_that_names_a_category():
    shares = sampling.shares(sampling.busy(sampling.parse_raw(RAW)))
    assert list(shares) == list(sampling.CATEGORIES)
    assert shares == pytest.approx(
        {
            "MuJoCo": 30 / 75,
            "DDS write (`rcl_publish`)": 20 / 75,
            "DDS take and message conversion": 5 / 75,
            "rclpy wait set (`rcl_wait`)": 0.0,
            # malloc under NaoWorld.joint_arrays counts to the Python that called it.
            "dmp_kick's Python (and the numpy it calls)": 10 / 75,
            # contextlib's frame has no category; the executor's above it has, and counts with
            # rclpy's Python although it is dmp_kick's.
            "the executor and rclpy's node (Python)": 10 / 75,
            "other": 0.0,
        }
    )


def test_leaf_functions_merge_lines_and_skip_unnamed_frames():
    leaves = dict(sampling.leaf_functions(sampling.parse_raw(RAW), 10))
    assert leaves["mj_step (mujoco/libmujoco.so.4.0.1)"] == pytest.approx(0.30)
    # The bare address is named by its caller.
    assert leaves["pthread_cond_timedwait (libc.so.6)"] == pytest.approx(0.25)
    assert leaves["ExitStack.__exit__ (contextlib.py)"] == pytest.approx(0.08)
    assert not any(name.startswith("0x") for name in leaves)


def test_bad_output_is_refused_by_line():
    with pytest.raises(ValueError, match="line 2 of the py-spy output is not 'stack count'"):
        sampling.parse_raw("a;b 3\na;b three\n")
    with pytest.raises(ValueError, match="no samples"):
        sampling.shares(Counter())


STEPPING = """
import time
from dmp_kick.sim.world import NaoWorld
world = NaoWorld()
print("ready", flush=True)
end = time.monotonic() + 30.0
while time.monotonic() < end:
    world.step(10)
"""


def test_a_real_process_stepping_mujoco_is_mostly_mujoco(tmp_path):
    child = subprocess.Popen(
        [sys.executable, "-c", STEPPING],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        assert child.stdout is not None and child.stdout.readline().strip() == "ready"
        time.sleep(0.2)
        try:
            stacks = sampling.record({"stepper": child.pid}, 1.0, 100, tmp_path)
        except BenchError as error:
            if "ermission" in str(error) or "not permitted" in str(error):
                pytest.skip(f"py-spy may not read other processes here: {error}")
            raise
    finally:
        child.kill()
        child.wait()
    busy = sampling.busy(stacks["stepper"])
    assert sum(busy.values()) >= 50
    assert sampling.shares(busy)["MuJoCo"] > 0.7
