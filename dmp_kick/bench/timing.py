"""Timing statistics shared by every benchmark group: repeat a call, keep min/median/p99."""

from __future__ import annotations

import contextlib
import cProfile
import gc
import pstats
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class Stats:
    """Distribution of repeated measurements (any unit; seconds unless a caller says otherwise)."""

    samples: int
    minimum: float
    median: float
    p99: float

    @classmethod
    def of(cls, values: Sequence[float]) -> Stats:
        if len(values) == 0:
            raise ValueError("no measurements")
        array = np.asarray(values, dtype=float)
        return cls(
            samples=len(array),
            minimum=float(np.min(array)),
            median=float(np.median(array)),
            p99=float(np.percentile(array, 99)),
        )

    def scaled(self, factor: float) -> Stats:
        """The same distribution in another unit (or per sample): every value times ``factor``."""
        return Stats(self.samples, self.minimum * factor, self.median * factor, self.p99 * factor)


@dataclass(frozen=True)
class Timing:
    """Wall-clock and CPU time (this thread) of the same repeated call, seconds."""

    wall: Stats
    cpu: Stats


def repeat(call: Callable[[], object], repeats: int, warmup: int = 1) -> Timing:
    """Time ``call`` ``repeats`` times after ``warmup`` untimed calls.

    Wall time is what a caller waits; the thread's CPU time leaves out the time the scheduler
    gave to other processes, which on a shared 2-core machine separates "slow code" from "busy
    machine".
    """
    for _ in range(warmup):
        call()
    wall: list[float] = []
    cpu: list[float] = []
    for _ in range(repeats):
        cpu_start = time.thread_time()
        start = time.perf_counter()
        call()
        wall.append(time.perf_counter() - start)
        cpu.append(time.thread_time() - cpu_start)
    return Timing(Stats.of(wall), Stats.of(cpu))


def format_stats(stats: Stats, unit: str = "ms", digits: int = 2) -> str:
    """``min / median / p99`` in ``unit`` (s, ms or µs)."""
    factor = {"s": 1.0, "ms": 1e3, "µs": 1e6}[unit]
    values = (stats.minimum, stats.median, stats.p99)
    return " / ".join(f"{factor * v:.{digits}f}" for v in values)


def profile_rows(
    profiler: cProfile.Profile, per: int, limit: int, skip: tuple[str, ...] = ()
) -> list[list[str]]:
    """The ``limit`` functions with the most own time: name, calls, own and cumulative ms, each
    divided by ``per`` (calls profiled); functions whose name contains one of ``skip`` are left
    out."""
    entries = sorted(pstats.Stats(profiler).stats.items(), key=lambda e: e[1][2], reverse=True)
    rows = []
    for (filename, line, function), (_, ncalls, own, cumulative, _) in entries:
        if any(word in function for word in skip):
            continue
        path = Path(filename)
        where = f" ({path.parent.name}/{path.name}:{line})" if line else ""
        rows.append(
            [
                f"`{function}`{where}",
                f"{ncalls / per:.0f}",
                f"{1e3 * own / per:.3f}",
                f"{1e3 * cumulative / per:.3f}",
            ]
        )
        if len(rows) == limit:
            break
    return rows


@contextlib.contextmanager
def full_collections(freeze: bool) -> Iterator[list[float]]:
    """The durations (s) of the full (generation 2) collections of this process within the
    block; with ``freeze``, the heap is frozen first (``gc.freeze``)."""
    pauses: list[float] = []
    started: list[float] = []

    def on_collection(phase: str, info: dict) -> None:
        if info["generation"] != 2:
            return
        if phase == "start":
            started.append(time.perf_counter())
        elif started:
            pauses.append(time.perf_counter() - started.pop())

    if freeze:
        gc.collect()
        gc.freeze()
    gc.callbacks.append(on_collection)
    try:
        yield pauses
    finally:
        gc.callbacks.remove(on_collection)
        if freeze:
            gc.unfreeze()
