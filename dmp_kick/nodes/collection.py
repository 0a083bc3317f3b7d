"""Pausing Python's cyclic garbage collector while a node answers a request."""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator


@contextlib.contextmanager
def collection_paused() -> Iterator[None]:
    """Run the block with the cyclic collector off; it resumes (if it was on) afterwards.

    A planner process holds numpy, scipy, pinocchio and rclpy: a full collection of such a heap
    takes tens of milliseconds (docs/BENCHMARKS.md), several planning cycles. Paused, no
    collection can start between the ball pose and the published plan; the garbage made inside
    is collected at the first allocation after the block, while the node waits for the next
    ball. Reference counting still frees everything without cycles at once, so memory does not
    pile up.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
