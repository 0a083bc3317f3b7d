"""``dmp-kick bench --smoke``: every benchmark still runs and the report has every section.

Times are not checked: CI machines are shared and the smoke sizes are tiny; the real numbers
come from ``make bench`` (docs/BENCHMARKS.md).
"""

import re
import subprocess
import sys

import pytest

SECTIONS = (
    "## Machine and run",
    "## Targets",
    "## DMP: fit and 500-step rollout vs movement_primitives",
    "## Quaternion DMP: foot orientation of one plan",
    "## Full planning in-process: ball pose → joint trajectory",
    "## IK cost per sample",
    "## ZMP QP solve time vs kick length",
    "## COM model evaluation",
    "## End-to-end planning over DDS",
    "## Simulator real-time factor",
    "## Recorder: sustained rate and CPU",
    "## Memory: peak RSS of each node during a kick",
    "## Idle CPU of every node at its default settings",
)

#: One row per target check in the Targets table (the items the issue names).
TARGET_ITEMS = (
    "DMP rollout vs mp rk4-cython",
    "DMP rollout vs mp euler-cython",
    "quaternion DMP rollout (0.7 s at 10 ms)",
    "KickPlanner.plan, power (shipped), no target, random balls",
    "KickPlanner.plan, power (shipped), random target, random balls",
    "KickPlanner.plan, instep (learned), random balls",
    "KickPlanner.plan, quick (learned), random balls",
    "KickPlanner.plan, the first request of a fresh process",
    "IK per sample",
    "ZMP QP solve",
    "COM model",
    "end-to-end over DDS",
    "simulator physics only",
    "simulator, lock-step ROS loop",
    "recorder, zero loss",
    "recorder CPU",
    "peak RSS per node",
    "idle CPU, sim and sim_bridge",
    "idle CPU, every other node",
)


@pytest.mark.slow
def test_smoke_run_writes_every_section(tmp_path) -> None:
    report = tmp_path / "BENCHMARKS.md"
    result = subprocess.run(
        [sys.executable, "-m", "dmp_kick.cli", "bench", "--smoke", "--out", str(report)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    text = report.read_text(encoding="utf-8")
    assert "**Smoke run**" in text
    headings = [line for line in text.splitlines() if line.startswith("## ")]
    assert headings == list(SECTIONS)
    speed = re.search(
        r"\| speed reference \| ([\d.]+) ms at the start, ([\d.]+) ms at the end", text
    )
    assert speed is not None and 0.0 < float(speed[1]) < 1000.0 and 0.0 < float(speed[2]) < 1000.0
    targets = text.split("## Targets", 1)[1].split("\n## ", 1)[0]
    for item in TARGET_ITEMS:
        assert f"| {item}" in targets, item
    # Every section carries numbers: at least one table under each heading.
    for body in text.split("\n## ")[1:]:
        assert "\n|---" in body, body.splitlines()[0]
    assert f"{report} written" in result.stdout
