"""The benchmark report: sections with their target checks, the machine, and the markdown file."""

from __future__ import annotations

import datetime
import math
import os
import platform
import subprocess
import time
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

from dmp_kick.resources import share_directory

#: Distributions whose versions change the numbers.
PACKAGES = (
    "numpy",
    "scipy",
    "mujoco",
    "pin",
    "movement-primitives",
    "ros-jazzy-rclpy",
    "rosbags",
)


@dataclass(frozen=True)
class Check:
    """One measured item against its target; ``met`` is None where the issue sets no target."""

    item: str
    measured: str
    target: str
    met: bool | None

    @property
    def verdict(self) -> str:
        return {True: "met", False: "**missed**", None: "no target"}[self.met]


@dataclass
class Section:
    """One benchmark group: a title, its markdown body and its target checks."""

    key: str
    title: str
    lines: list[str] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)

    def add(self, *lines: str) -> None:
        self.lines.extend(lines)

    def table(self, header: list[str], rows: list[list[str]]) -> None:
        self.lines.extend(markdown_table(header, rows))
        self.lines.append("")


def markdown_table(header: list[str], rows: list[list[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _memory() -> str:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal:"):
                return f"{int(line.split()[1]) / 2**20:.1f} GiB"
    except OSError:
        pass
    return "unknown"


def _git(*args: str) -> str:
    try:
        result = subprocess.run(
            ["git", *args],
            cwd=share_directory(),
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        )
    except (OSError, subprocess.SubprocessError):
        return ""
    return result.stdout.strip()


def git_commit() -> str:
    commit = _git("rev-parse", "--short", "HEAD")
    if not commit:
        return "unknown (not a git checkout)"
    changed = _git("status", "--porcelain", "--untracked-files=no")
    return commit + (" (with uncommitted changes in tracked files)" if changed else "")


def load_average() -> str:
    try:
        return " / ".join(f"{v:.2f}" for v in os.getloadavg())
    except OSError:
        return "unknown"


def speed_reference_ms(repeats: int = 20) -> float:
    """Best time of a fixed pure-Python workload, ms: how fast this machine ran the interpreter
    (a shared virtual machine's speed changes from hour to hour, with no load of its own to show
    it); the same figure in two reports tells the machine's part of a difference from the
    code's."""
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        sum(range(100_000))
        best = min(best, time.perf_counter() - start)
    return 1e3 * best


def machine_rows(command: str, started: datetime.datetime) -> list[list[str]]:
    versions = []
    for name in PACKAGES:
        try:
            versions.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{name} (not installed)")
    return [
        ["machine", f"{_cpu_model()}, {os.cpu_count()} logical CPUs, {_memory()} RAM"],
        ["system", f"{platform.platform()}, Python {platform.python_version()}"],
        ["packages", ", ".join(versions)],
        ["date", started.strftime("%Y-%m-%d %H:%M UTC")],
        ["git commit", git_commit()],
        ["command", f"`{command}`"],
    ]


def write_report(
    path: Path,
    sections: list[Section],
    header_rows: list[list[str]],
    smoke: bool,
) -> None:
    lines = [
        "# Benchmarks",
        "",
        "Written by `dmp-kick bench` (`make bench`) from one full run; do not edit by hand.",
        "Times are `min / median / p99`. Wall time is what a caller waits; CPU time is the",
        "benchmark thread's own, which leaves out time the scheduler gave to other processes",
        "(the machine is shared: see the load average).",
        "",
    ]
    if smoke:
        lines += [
            "**Smoke run** (`--smoke`): one iteration each at tiny sizes, to keep the benchmarks",
            "working. These numbers mean nothing; `make bench` writes the real ones.",
            "",
        ]
    lines += ["## Machine and run", "", *markdown_table(["", ""], header_rows), ""]
    lines += ["## Targets", ""]
    rows = [
        [check.item, check.measured, check.target, check.verdict]
        for section in sections
        for check in section.checks
    ]
    lines += [*markdown_table(["item", "measured", "target", "verdict"], rows), ""]
    for section in sections:
        lines += [f"## {section.title}", "", *section.lines]
        if lines[-1] != "":
            lines.append("")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines), encoding="utf-8")
