"""The progress helper: a bar on a terminal, silence anywhere else."""

from __future__ import annotations

import io

from dmp_kick.progress import progress, progress_bar


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_bar_is_drawn_on_a_terminal_and_counts_every_item() -> None:
    terminal = Terminal()
    assert list(progress(range(3), "kicks", stream=terminal)) == [0, 1, 2]
    assert "kicks" in terminal.getvalue()
    assert "3/3" in terminal.getvalue()


def test_nothing_is_written_where_the_stream_is_not_a_terminal() -> None:
    log = io.StringIO()
    assert list(progress(iter("abc"), "kicks", stream=log)) == ["a", "b", "c"]
    with progress_bar(5, "bench", stream=log) as bar:
        bar.update(5)
        assert bar.disable
    assert log.getvalue() == ""
