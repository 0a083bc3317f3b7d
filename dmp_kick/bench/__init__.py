"""``dmp-kick bench``: the benchmarks of docs/BENCHMARKS.md, one module per group.

* ``dmp_compare``: DMP fit and rollout against movement_primitives, same process.
* ``quaternion_dmp``: the foot orientation DMP's fit, rollouts and endpoint goal of one plan.
* ``planning``: ``plan_kick`` per method, IK per sample, ZMP QP vs kick length, COM model.
* ``dds``: ball pose → joint trajectory over DDS with planner and ik as processes.
* ``simulation``: physics-only and lock-step ROS real-time factors.
* ``recorder``: the largest zero-loss JointState rate for a minute, and the recorder's CPU.
* ``memory``: peak RSS of every node during a kick.
* ``idle``: CPU of every node at its default settings, nothing commanded.

In-process work runs on one thread: BLAS is limited to one thread (threadpoolctl), since
OpenBLAS's worker threads, competing for a loaded 2-core machine, turned a 1.7 ms fit into
tens of ms. Node processes run as ``dmp-kick kick`` runs them. ``smoke`` runs every benchmark
once at tiny sizes (seconds per group), which only checks that they still work.
"""

from __future__ import annotations

import datetime
import os
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from dmp_kick.bench.processes import BenchError
from dmp_kick.bench.report import (
    Section,
    load_average,
    machine_rows,
    speed_reference_ms,
    write_report,
)
from dmp_kick.progress import progress_bar

__all__ = ["BenchError", "BenchOptions", "run_benchmarks"]


@dataclass(frozen=True)
class BenchOptions:
    out: Path = Path("docs/BENCHMARKS.md")
    smoke: bool = False
    command: str = "dmp-kick bench"
    progress: TextIO = sys.stderr


def run_benchmarks(options: BenchOptions) -> list[Section]:
    """Run every group, write the report to ``options.out``; returns the sections."""
    from threadpoolctl import threadpool_info, threadpool_limits

    from dmp_kick.bench import (
        dds,
        dmp_compare,
        idle,
        memory,
        planning,
        quaternion_dmp,
        recorder,
        simulation,
    )

    started = datetime.datetime.now(datetime.UTC)
    clock = time.monotonic()
    load_at_start = load_average()
    speed_at_start = speed_reference_ms()
    # The benchmark's own ROS nodes find the node processes on this machine only.
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    workdir = Path(tempfile.mkdtemp(prefix="dmp-kick-bench-"))
    groups = (
        ("DMP vs movement_primitives", lambda: [dmp_compare.run(options.smoke)]),
        ("quaternion DMP", lambda: [quaternion_dmp.run(options.smoke)]),
        ("planning, IK, ZMP QP, COM model", lambda: planning.run(options.smoke)),
        ("end-to-end over DDS", lambda: [dds.run(workdir / "dds", options.smoke)]),
        ("simulator", lambda: [simulation.run(workdir / "sim", options.smoke)]),
        ("recorder", lambda: [recorder.run(workdir / "recorder", options.smoke)]),
        ("memory during a kick", lambda: [memory.run(workdir / "memory", options.smoke)]),
        ("idle CPU", lambda: [idle.run(workdir / "idle", options.smoke)]),
    )
    sections: list[Section] = []
    with threadpool_limits(limits=1):
        blas = ", ".join(
            f"{pool['internal_api']} {pool['version']} ({pool.get('architecture', '?')})"
            for pool in threadpool_info()
            if pool["user_api"] == "blas"
        )
        with progress_bar(len(groups), "bench", "group", options.progress) as bar:
            for index, (label, group) in enumerate(groups, start=1):
                bar.set_postfix_str(label)
                if bar.disable:  # not a terminal: a line per group for the log
                    print(
                        f"[bench {index}/{len(groups)}] {label}", file=options.progress, flush=True
                    )
                try:
                    sections.extend(group())
                except Exception as error:
                    raise BenchError(
                        f"{label}: {error} (node logs and bags kept in {workdir})"
                    ) from error
                bar.update(1)
    rows = machine_rows(options.command, started)
    rows += [
        ["BLAS", f"{blas}; 1 thread for the in-process benchmarks"],
        ["load average (1/5/15 min)", f"{load_at_start} at the start, {load_average()} at the end"],
        [
            "speed reference",
            f"{speed_at_start:.2f} ms at the start, {speed_reference_ms():.2f} ms at the end"
            " (best of 20: `sum(range(100000))` in pure Python; lower is faster)",
        ],
        ["run time", f"{time.monotonic() - clock:.0f} s"],
    ]
    write_report(options.out, sections, rows, options.smoke)
    shutil.rmtree(workdir, ignore_errors=True)
    return sections
