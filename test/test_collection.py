"""collection_paused: no garbage collection starts inside the block, and it resumes after."""

from __future__ import annotations

import gc

import pytest

from dmp_kick.nodes.collection import collection_paused


class Cycle:
    """An object that only the cyclic collector can free."""

    def __init__(self) -> None:
        self.me = self


@pytest.fixture
def collections() -> list[int]:
    """Generations of the collections that start while the test runs."""
    started: list[int] = []

    def on_collection(phase: str, info: dict) -> None:
        if phase == "start":
            started.append(info["generation"])

    gc.callbacks.append(on_collection)
    yield started
    gc.callbacks.remove(on_collection)


def test_no_collection_starts_inside_and_one_follows_the_block(collections):
    threshold = gc.get_threshold()[0]
    with collection_paused():
        assert not gc.isenabled()
        garbage = [Cycle() for _ in range(20 * threshold)]
        del garbage
        assert collections == []
    assert gc.isenabled()
    for _ in range(threshold + 1):
        Cycle()
    assert collections, "no collection after the block"


def test_a_collector_switched_off_before_stays_off_and_an_error_restores_it():
    gc.disable()
    try:
        with collection_paused():
            pass
        assert not gc.isenabled()
    finally:
        gc.enable()
    with pytest.raises(RuntimeError), collection_paused():
        raise RuntimeError("planning failed")
    assert gc.isenabled()
