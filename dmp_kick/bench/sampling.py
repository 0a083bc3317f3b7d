"""py-spy samples of running node processes, summed by where the time goes.

py-spy reads another process's stacks from outside, Python and native frames alike
(``--native``), so the nodes run unchanged, without instrumentation. py-spy leaves out most
samples of a thread asleep in the kernel, not all: a sample inside one of :data:`ASLEEP` is
dropped here too, so what is left is the thread's busy time. Each busy sample is put in one
category: the deepest native frame that names a known library decides (MuJoCo, rcl's publish,
take and wait calls); otherwise the deepest Python frame of ``dmp_kick`` or ``rclpy`` does (numpy
and other C code count to the Python code that called them).
"""

from __future__ import annotations

import subprocess
import sys
from collections import Counter
from collections.abc import Mapping, Sequence
from importlib.metadata import version
from pathlib import Path

from dmp_kick.bench.processes import BenchError

PY_SPY = Path(sys.executable).with_name("py-spy")
PY_SPY_VERSION = version("py-spy")

Stack = tuple[str, ...]

#: Native frames of a thread that sleeps until it is woken.
ASLEEP = ("pthread_cond_timedwait", "pthread_cond_wait", "epoll_wait", "nanosleep", "poll (")
DDS_WRITE = "DDS write (`rcl_publish`)"
EXECUTOR = "the executor and rclpy's node (Python)"
NODE_PYTHON = "dmp_kick's Python (and the numpy it calls)"
#: (category, substrings of a native frame that put a sample in it), deepest frame first.
NATIVE_CATEGORIES: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("MuJoCo", ("libmujoco",)),
    (DDS_WRITE, ("rcl_publish",)),
    ("DDS take and message conversion", ("rcl_take", "convert_to_py", "convert_from_py")),
    ("rclpy wait set (`rcl_wait`)", ("rcl_wait",)),
)
#: (category, path part of a Python frame), for samples no native category claims.
#: The first category whose path part a frame holds names it: the executor the node processes
#: spin (``nodes/executor.py``) counts with rclpy's Python, not with the nodes' own.
PYTHON_CATEGORIES: tuple[tuple[str, str], ...] = (
    (EXECUTOR, "dmp_kick/nodes/executor.py"),
    (NODE_PYTHON, "dmp_kick/"),
    (EXECUTOR, "rclpy/"),
)
OTHER = "other"
CATEGORIES = (
    *(label for label, _ in NATIVE_CATEGORIES),
    *dict.fromkeys(label for label, _ in PYTHON_CATEGORIES),
    OTHER,
)


def parse_raw(text: str) -> Counter[Stack]:
    """py-spy's ``--format raw`` (one ``root;...;leaf count`` line per distinct stack)."""
    stacks: Counter[Stack] = Counter()
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        stack, _, count = line.rpartition(" ")
        if not stack or not count.isdigit():
            raise ValueError(f"line {number} of the py-spy output is not 'stack count': {line!r}")
        stacks[tuple(stack.split(";"))] += int(count)
    return stacks


def busy(stacks: Counter[Stack]) -> Counter[Stack]:
    """The samples of ``stacks`` that are not asleep in one of :data:`ASLEEP`."""
    return Counter(
        {
            stack: count
            for stack, count in stacks.items()
            if not any(marker in frame for frame in stack for marker in ASLEEP)
        }
    )


def category(stack: Sequence[str]) -> str:
    """The category of one sampled stack (root first), see the module docstring."""
    for frame in reversed(stack):
        for label, markers in NATIVE_CATEGORIES:
            if any(marker in frame for marker in markers):
                return label
    for frame in reversed(stack):
        if ".py:" not in frame:
            continue
        for label, part in PYTHON_CATEGORIES:
            if part in frame:
                return label
    return OTHER


def shares(stacks: Counter[Stack]) -> dict[str, float]:
    """Fraction of the samples in each of :data:`CATEGORIES`."""
    total = sum(stacks.values())
    if total == 0:
        raise ValueError("no samples")
    counts: Counter[str] = Counter()
    for stack, count in stacks.items():
        counts[category(stack)] += count
    return {label: counts[label] / total for label in CATEGORIES}


def leaf_functions(stacks: Counter[Stack], limit: int) -> list[tuple[str, float]]:
    """The ``limit`` functions with the most own samples (line numbers merged), with shares."""
    total = sum(stacks.values())
    own: Counter[str] = Counter()
    for stack, count in stacks.items():
        # Unnamed frames (a bare address in a stripped library) name nothing: their caller does.
        leaf = next((frame for frame in reversed(stack) if not frame.startswith("0x")), "?")
        own[leaf.split(":")[0] + ")" if ".py:" in leaf else leaf] += count
    return [(name, count / total) for name, count in own.most_common(limit)]


def record(
    pids: Mapping[str, int], seconds: float, rate: int, workdir: Path
) -> dict[str, Counter[Stack]]:
    """Sample every process of ``pids`` ({name: pid}) at once for ``seconds``."""
    if not PY_SPY.exists():
        raise BenchError(f"py-spy is not installed next to {sys.executable} (requirements.txt)")
    runs = {}
    for name, pid in pids.items():
        output = workdir / f"py-spy-{name}.txt"
        command = [str(PY_SPY), "record", "--pid", str(pid), "--duration", f"{seconds:g}"]
        command += ["--rate", str(rate), "--native", "--format", "raw", "--output", str(output)]
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        runs[name] = (process, output)
    stacks = {}
    for name, (process, output) in runs.items():
        log, _ = process.communicate(timeout=seconds + 60.0)
        if process.returncode != 0 or not output.exists():
            text = log.decode(errors="replace").strip()
            raise BenchError(f"py-spy could not sample {name} (exit {process.returncode}): {text}")
        stacks[name] = parse_raw(output.read_text())
    return stacks
