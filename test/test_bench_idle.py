"""The idle-CPU benchmark's report: a row per node, its verdicts from the targets."""

from dmp_kick.bench.idle import IDLE_NODES, LOOP_TARGET, OTHER_TARGET, idle_section

PROBES = {"cached": 0.031, "rclpy": 0.093}


def shares(loop: float, other: float) -> dict[str, float]:
    return {name: loop if name in ("sim", "sim_bridge") else other for name in IDLE_NODES}


def test_every_node_has_a_row_and_the_targets_decide_the_verdicts() -> None:
    section = idle_section(shares(LOOP_TARGET, OTHER_TARGET), 1.0, 20.0, PROBES)
    text = "\n".join(section.lines)
    for name in IDLE_NODES:
        assert f"| `{name}` |" in text
    assert [check.met for check in section.checks] == [True, True]
    assert "1.00× real time" in section.checks[0].measured
    assert "(`nodes/executor.py`'s `CachedWaitSetExecutor`): 3.1 % of a core" in text
    assert "callback): 9.3 %" in text
    over = idle_section(shares(LOOP_TARGET + 0.001, OTHER_TARGET + 0.001), 0.9, 20.0, PROBES)
    assert [check.met for check in over.checks] == [False, False]
    assert over.checks[1].measured.endswith("2.1 % of a core")
