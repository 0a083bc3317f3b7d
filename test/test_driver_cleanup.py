"""A ``dmp-kick kick`` that is stopped midway cleans up after itself: Ctrl-C stops every node,
closes the bag and exits 130 with one line; a SIGKILL of the driver, which leaves it no chance
to, still leaves no node process behind."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from dmp_kick.bag.reader import BagReader
from dmp_kick.kick_session import Session, SessionOptions
from dmp_kick.session_node import _wait

DMP_KICK = Path(sys.executable).with_name("dmp-kick")
NODE_PROCESSES = 8  # recorder, viz, sim, sim_bridge, ik, planner, learner, player


def start_kick(out: Path) -> subprocess.Popen:
    """The driver in a process group of its own, as a shell runs a foreground job."""
    return subprocess.Popen(
        [str(DMP_KICK), "kick", "--out", str(out), "--no-figures", "--no-video"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def wait_for_step(driver: subprocess.Popen, step: str, timeout: float = 180.0) -> list[str]:
    """Progress lines up to the one that starts with ``step``."""
    lines: list[str] = []
    deadline = time.monotonic() + timeout
    while not (lines and lines[-1].startswith(step)):
        assert time.monotonic() < deadline, f"no {step} in {lines}"
        line = driver.stderr.readline()
        assert line, f"the driver ended before {step}: {lines}"
        lines.append(line.rstrip("\n"))
    return lines


def children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except FileNotFoundError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def module(pid: int) -> str:
    """The node module a ``python -m`` process runs."""
    argv = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
    return argv[argv.index(b"-m") + 1].decode()


def running(pid: int) -> bool:
    """Alive and not a zombie (an exited child that its new parent has not reaped yet)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except FileNotFoundError:
        return False
    return state != "Z"


def test_ctrl_c_stops_every_node_closes_the_bag_and_exits_130(tmp_path: Path) -> None:
    driver = start_kick(tmp_path / "run")
    try:
        before = wait_for_step(driver, "[3/7]")
        nodes = children(driver.pid)
        assert len(nodes) == NODE_PROCESSES
        # What a terminal does on Ctrl-C: SIGINT to every process of the foreground group.
        os.killpg(driver.pid, signal.SIGINT)
        stdout, stderr = driver.communicate(timeout=60)
    finally:
        if driver.poll() is None:
            os.killpg(driver.pid, signal.SIGKILL)
    assert driver.returncode == 130
    assert stdout == ""
    after = stderr.splitlines()
    assert "Traceback" not in stderr
    # Perhaps the step under way when the signal came, then the one line.
    assert len(after) <= 2 and all(line.startswith("[") for line in after[:-1]), after
    assert after[-1] == (
        "dmp-kick kick: interrupted (SIGINT): every node stopped, the bag closed: "
        f"{tmp_path / 'run' / 'bag'}"
    ), before + after
    assert not [pid for pid in nodes if running(pid)]
    with BagReader(tmp_path / "run" / "bag", topics=["/joint_states"]) as bag:
        assert bag.topics["/joint_states"].count > 0
    logs = (tmp_path / "run" / "logs").glob("*.log")
    assert not [log.name for log in logs if "Traceback" in log.read_text()]


def test_every_node_exits_within_2_s_of_a_sigkill_of_the_driver(tmp_path: Path) -> None:
    driver = start_kick(tmp_path / "run")
    nodes: list[int] = []
    try:
        wait_for_step(driver, "[3/7]")  # every node is up and spinning
        nodes = children(driver.pid)
        assert len(nodes) == NODE_PROCESSES
        names = {pid: module(pid) for pid in nodes}
        driver.kill()
        driver.wait()
        killed = time.monotonic()
        while [pid for pid in nodes if running(pid)] and time.monotonic() - killed < 2.0:
            time.sleep(0.02)
        left = [pid for pid in nodes if running(pid)]
    finally:
        for pid in (pid for pid in nodes if running(pid)):
            os.kill(pid, signal.SIGKILL)
    assert not left, f"still running 2 s after the driver's SIGKILL: {[names[pid] for pid in left]}"
    # They stopped cleanly (SIGTERM from the kernel): the recorder closed its bag.
    with BagReader(tmp_path / "run" / "bag", topics=["/joint_states"]) as bag:
        assert bag.topics["/joint_states"].count > 0


class GlitchingExecutor:
    """An executor whose every spin fails as the PyPI rclpy wheels' message conversion does,
    after ``good`` spins that do nothing (the glitch is not reproducible on demand)."""

    def __init__(self, good: int = 0) -> None:
        self.good, self.spins = good, 0

    def spin_once(self, timeout_sec: float) -> None:
        self.spins += 1
        if self.spins > self.good:
            raise RuntimeError("Unable to convert call argument '0' to Python object")


def test_a_signal_lost_in_rclpy_s_message_conversion_still_stops_the_session(tmp_path) -> None:
    session = Session(SessionOptions(out=tmp_path), env={})
    # Without a signal a conversion glitch is a lost message: the wait goes on.
    executor = GlitchingExecutor()
    with pytest.raises(Exception, match="timed out after 0 s waiting for nothing"):
        _wait(executor, session, lambda: False, 0.3, "nothing")
    assert executor.spins >= 3
    # The handler's stop raised inside the conversion comes out as the glitch: it is raised
    # again, as the signal it was.
    with pytest.raises(BaseException) as stop:
        session.on_signal(signal.SIGINT, None)
    executor = GlitchingExecutor(good=2)
    with pytest.raises(type(stop.value)) as again:
        _wait(executor, session, lambda: False, 60.0, "nothing")
    assert again.value.signum == signal.SIGINT and executor.spins == 3
