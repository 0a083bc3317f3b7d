"""Recorder throughput: the largest JointState rate it records for a minute without a loss.

For each rate a fresh ``recorder`` process (its ``config/recorder.yaml``, recording only the
benchmark topic into a new bag) and a ``dmp_kick.bench.publisher`` process run on a domain of
their own. Once the publisher's messages are all acknowledged and the recorder has taken them
(its ``~/status`` count), the recorder is stopped with SIGINT and the bag's message count is the
verdict: recorded = sent is zero loss. The search goes up the rates and stops at the first
loss, or where the single publisher process can no longer keep the rate (then the recorder's
limit lies above what this machine can offer it).
"""

from __future__ import annotations

import json
import select
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from diagnostic_msgs.msg import DiagnosticStatus

from dmp_kick.bag.reader import BagReader
from dmp_kick.bench.processes import (
    BenchError,
    NodeGroup,
    bench_domain,
    cpu_seconds,
    driver_node,
    spin_until,
)
from dmp_kick.bench.report import Check, Section
from dmp_kick.nodes.recorder import STATUS_QOS

TOPIC = "/bench/joint_states"
RATES = (1000, 2000, 5000, 10000, 20000)  # Hz
DURATION = 60.0  # s
#: The publisher counts as keeping the rate when it reaches this share of it.
RATE_TOLERANCE = 0.98


@dataclass(frozen=True)
class RateResult:
    rate: float
    sent: int
    recorded: int
    achieved: float  # Hz the publisher reached
    recorder_cpu: float  # share of one core while the messages flowed
    publisher_cpu: float

    @property
    def lost(self) -> int:
        return self.sent - self.recorded

    @property
    def publisher_kept_up(self) -> bool:
        return self.achieved >= RATE_TOLERANCE * self.rate


def _line(stream: IO[str], timeout: float, what: str) -> str:
    ready, _, _ = select.select([stream], [], [], timeout)
    if not ready:
        raise BenchError(f"timed out after {timeout:g} s waiting for the publisher to {what}")
    return stream.readline().strip()


def _one_rate(workdir: Path, rate: float, duration: float, group_index: int) -> RateResult:
    folder = workdir / f"rate_{rate:g}"
    group = NodeGroup(folder, bench_domain(10 + group_index))
    bag = folder / "bag"
    publisher: subprocess.Popen[str] | None = None
    counts: list[int] = [0]

    def on_status(msg: DiagnosticStatus) -> None:
        values = {kv.key: kv.value for kv in msg.values}
        counts[0] = int(values.get(f"count {TOPIC}", 0))

    try:
        recorder = group.start("recorder", f"bag_path:={bag}", f"topics:=['{TOPIC}']")
        command = [sys.executable, "-m", "dmp_kick.bench.publisher", "--topic", TOPIC]
        command += ["--rate", repr(float(rate)), "--duration", repr(duration)]
        publisher = subprocess.Popen(
            command,
            env=group.env,
            stdout=subprocess.PIPE,
            text=True,
        )
        assert publisher.stdout is not None
        with driver_node("bench_recorder_probe", group.domain) as (node, executor):
            node.create_subscription(DiagnosticStatus, "/recorder/status", on_status, STATUS_QOS)
            if (line := _line(publisher.stdout, 90.0, "start")) != "started":
                raise BenchError(f"the publisher did not start: {line}")
            cpu_start, wall_start = cpu_seconds(recorder), time.perf_counter()
            result: dict[str, Any] = json.loads(_line(publisher.stdout, duration + 120.0, "finish"))
            recorder_cpu = (cpu_seconds(recorder) - cpu_start) / (time.perf_counter() - wall_start)
            group.check_alive()
            if "error" in result:
                raise BenchError(f"the publisher failed: {result['error']}")
            # Stopping the recorder before it took every message would lose them on purpose.
            progress = (time.monotonic(), counts[0])

            def settled() -> bool:
                nonlocal progress
                if counts[0] != progress[1]:
                    progress = (time.monotonic(), counts[0])
                return counts[0] >= result["sent"] or time.monotonic() - progress[0] > 5.0

            spin_until(executor, settled, duration + 120.0, "the recorder to take the messages")
        group.stop("recorder", timeout=120.0)
    finally:
        if publisher is not None and publisher.poll() is None:
            publisher.terminate()
            publisher.wait(timeout=10)
        group.stop()
    with BagReader(bag, allow_empty=True) as reader:
        topics = reader.topics
        recorded = topics[TOPIC].count if TOPIC in topics else 0
    return RateResult(
        rate=rate,
        sent=int(result["sent"]),
        recorded=recorded,
        achieved=result["sent"] / max(result["elapsed"], 1e-9),
        recorder_cpu=recorder_cpu,
        publisher_cpu=result["cpu"] / max(result["elapsed"], 1e-9),
    )


def run(workdir: Path, smoke: bool) -> Section:
    rates, duration = ((1000,), 1.0) if smoke else (RATES, DURATION)
    results: list[RateResult] = []
    for index, rate in enumerate(rates):
        result = _one_rate(workdir, rate, duration, index)
        results.append(result)
        if result.lost or not result.publisher_kept_up:
            break
    section = Section("recorder", "Recorder: sustained rate and CPU")
    section.add(
        f"`sensor_msgs/JointState` with 25 joints (names, positions, velocities, efforts) on"
        f" `{TOPIC}`, {duration:g} s per rate, published by a separate process (reliable,"
        " keep-last 20000: the writer keeps that many for re-sending to a reader that falls"
        " behind); the recorder as shipped"
        " (`config/recorder.yaml`: mcap, keep-last 30000 per subscription) with"
        f" `topics:=['{TOPIC}']`. CPU is user + system time from `/proc/<pid>/stat` over the"
        " publishing window, as a share of one core.",
        "",
    )
    rows = []
    for r in results:
        verdict = "zero loss" if not r.lost else f"**{r.lost} lost**"
        if not r.publisher_kept_up:
            verdict += " (publisher could not keep the rate)"
        rows.append(
            [
                f"{r.rate:g}",
                f"{r.achieved:.0f}",
                str(r.sent),
                str(r.recorded),
                verdict,
                f"{100 * r.recorder_cpu:.0f} %",
                f"{100 * r.publisher_cpu:.0f} %",
            ]
        )
    section.table(
        ["rate Hz", "reached Hz", "sent", "in the bag", "result", "recorder CPU", "publisher CPU"],
        rows,
    )
    passed = [r for r in results if not r.lost and r.publisher_kept_up]
    last = results[-1]
    if passed and last.lost:
        reached = "" if last.publisher_kept_up else f", the publisher reaching {last.achieved:.0f}"
        sustained = (
            f"{passed[-1].rate:g} Hz (at {last.rate:g} Hz{reached},"
            f" {100 * last.lost / last.sent:.0f} % were lost)"
        )
    elif passed and not last.publisher_kept_up:
        sustained = (
            f"≥ {passed[-1].rate:g} Hz (one publisher process reached only"
            f" {last.achieved:.0f} Hz of {last.rate:g})"
        )
    elif passed:
        sustained = f"≥ {passed[-1].rate:g} Hz (the highest rate tried)"
    else:
        sustained = f"< {results[0].rate:g} Hz"
    section.add(f"Largest rate recorded for {duration:g} s with zero loss: {sustained}.", "")
    if last.lost:
        section.add(
            "Why it loses messages at that rate: the recorder's one executor thread takes each"
            " message from DDS in Python and hands it to the bag writer thread; when that costs"
            " more than the publishing period, the backlog outgrows the subscription's 30000"
            " (and the writer's 20000) and keep-last drops the oldest. Its CPU column shows it"
            " near one core, while the publisher and the rest of the machine share the other.",
            "",
        )
    section.checks.append(
        Check(
            f"recorder, zero loss for {duration:g} s",
            sustained,
            "none given (its queue_depth is sized for 1 kHz)",
            None,
        )
    )
    first = results[0]
    section.checks.append(
        Check(
            f"recorder CPU at {first.rate:g} Hz",
            f"{100 * first.recorder_cpu:.0f} % of one core",
            "none given",
            None,
        )
    )
    return section
