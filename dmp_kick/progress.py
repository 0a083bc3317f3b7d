"""Progress bars for the long commands (``dmp-kick eval``, ``dmp-kick bench``, calibrations).

One helper, so every command shows progress the same way: a tqdm bar on the stream (stderr by
default) when it is a terminal, nothing at all when it is not (a log file, a pipe, CI), where
a bar's carriage returns would only garble the output.
"""

from __future__ import annotations

import sys
from collections.abc import Iterable
from typing import TextIO, TypeVar

from tqdm import tqdm

T = TypeVar("T")


def is_terminal(stream: TextIO) -> bool:
    isatty = getattr(stream, "isatty", None)
    return bool(isatty is not None and isatty())


def progress_bar(
    total: int | None, description: str, unit: str = "it", stream: TextIO | None = None
) -> tqdm:
    """A bar of ``total`` steps (``update(n)`` advances it; use it as a context manager or
    ``close()`` it); silent unless ``stream`` (stderr by default) is a terminal."""
    stream = sys.stderr if stream is None else stream
    return tqdm(
        total=total,
        desc=description,
        unit=unit,
        file=stream,
        disable=not is_terminal(stream),
        dynamic_ncols=True,
    )


def progress(
    items: Iterable[T],
    description: str,
    total: int | None = None,
    unit: str = "it",
    stream: TextIO | None = None,
) -> Iterable[T]:
    """``items``, advancing a :func:`progress_bar` as each is taken (``total``: their number,
    by default ``len(items)`` when they have one)."""
    if total is None and hasattr(items, "__len__"):
        total = len(items)  # type: ignore[arg-type]
    with progress_bar(total, description, unit, stream) as bar:
        for item in items:
            yield item
            bar.update(1)
