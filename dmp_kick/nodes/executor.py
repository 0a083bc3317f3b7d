"""The executor of every dmp_kick node process: rclpy's single-threaded one less its wake cost.

rclpy's ``SingleThreadedExecutor`` rebuilds its wait set from every entity of every node at each
wake (filtering each through its callback group, entering each handle, building a new rcl wait
set and a timeout timer), wraps every ready callback in a ``Task`` of three coroutines, and
triggers its own guard condition twice per callback, which makes the next wait return at once
for a second rebuild. A node fed a 100 Hz stream spends most of its idle CPU there
(docs/BENCHMARKS.md, "Idle CPU"). :class:`CachedWaitSetExecutor` keeps the entity lists, the
entered handles and the rcl wait set from one wake to the next and rebuilds them only when the
executor's guard condition fired (rclpy triggers it whenever a node gains or loses an entity, and
on ``add_node``, ``remove_node`` and ``wake``); each wake then refills the wait set, waits, and
runs every ready callback directly: timers, subscriptions, guard conditions and services in
rclpy's order, then the waitables. The QoS-event handlers, two per publisher and subscription by
default, join the wait every :data:`EVENT_PERIOD` s rather than at every wake: an incompatible
peer is still reported, within that period.

What it serves is what the node processes use: subscriptions, timers, services, guard conditions
and waitables with plain (not ``async``) callbacks. Service clients, their futures and tasks stay
with rclpy's executors (the drivers and tests spin those); a node with a client, an ``async``
callback or a ``create_task`` is refused with a ``TypeError`` that names it. A callback that
raises ends ``spin_once`` with its exception as rclpy's does; messages of the same wake not yet
taken stay queued in DDS and come at the next wake.
"""

from __future__ import annotations

import inspect
import time
from collections.abc import Callable
from contextlib import ExitStack
from typing import Any

from rclpy.context import Context
from rclpy.event_handler import EventHandler
from rclpy.exceptions import InvalidHandle
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.subscription import Subscription
from rclpy.utilities import timeout_sec_to_nsec
from rclpy.waitable import NumberOfEntities, Waitable

#: Seconds between two waits that include the QoS-event handlers (spin_once).
EVENT_PERIOD = 0.1


class CachedWaitSetExecutor(SingleThreadedExecutor):
    """A single-threaded executor that keeps its wait set between wakes (module docstring)."""

    def __init__(self, *, context: Context | None = None) -> None:
        super().__init__(context=context)
        self._held = ExitStack()
        self._wait_set: Any = None
        self._stale = True
        # (handle, pointer, message type, raw, message only, callback) per subscription.
        self._subscriptions: list[tuple[Any, int, type, bool, bool, Callable[..., Any]]] = []
        self._timers: list[Any] = []
        self._services: list[Any] = []
        self._node_guards: list[Any] = []
        self._guards: list[Any] = []
        self._waitables: list[Waitable] = []
        self._data_waitables: list[Waitable] = []
        self._events_due = 0.0

    def _rebuild(self) -> None:
        # Cleared before the entities are read: one added from another thread meanwhile marks
        # the wait set stale again.
        self._stale = False
        nodes = list(self.get_nodes())
        entities: dict[str, list[Any]] = {
            kind: [e for node in nodes for e in getattr(node, kind)]
            for kind in ("subscriptions", "timers", "services", "guards", "waitables")
        }
        try:
            _refuse_unserved(nodes, entities)
        except TypeError:
            self._stale = True
            raise
        self._held.close()
        self._held = ExitStack()
        held = {
            kind: [e for e in found if self._hold(e.handle)]
            for kind, found in entities.items()
            if kind != "waitables"
        }
        waitables = [w for w in entities["waitables"] if self._hold(w)]
        own = [g for g in (self._guard, self._sigint_gc) if self._hold(g.handle)]
        guards = [*held["guards"], *own]
        self._held.enter_context(self._context.handle)
        counts = sum((w.get_num_entities() for w in waitables), NumberOfEntities())
        self._wait_set = _rclpy.WaitSet(
            len(held["subscriptions"]) + counts.num_subscriptions,
            len(guards) + counts.num_guard_conditions,
            len(held["timers"]) + counts.num_timers,
            counts.num_clients,
            len(held["services"]) + counts.num_services,
            counts.num_events,
            self._context.handle,
        )
        self._subscriptions = [
            (
                s.handle,
                s.handle.pointer,
                s.msg_type,
                s.raw,
                s._callback_type is Subscription.CallbackType.MessageOnly,
                s.callback,
            )
            for s in held["subscriptions"]
        ]
        self._timers = held["timers"]
        self._services = held["services"]
        self._node_guards = held["guards"]
        self._guards = guards
        self._waitables = waitables
        self._data_waitables = [w for w in waitables if not isinstance(w, EventHandler)]
        self._events_due = 0.0

    def _hold(self, handle: Any) -> bool:
        """Keep ``handle`` from being destroyed while the wait set points at it (rclpy defers
        the destruction until it is let go, at the next rebuild); False if already destroyed."""
        try:
            self._held.enter_context(handle)
        except InvalidHandle:
            return False
        return True

    def spin_once(self, timeout_sec: float | None = None) -> None:
        """Wait up to ``timeout_sec`` (forever if None) and run every callback then ready."""
        if self._is_shutdown:
            return
        if self._stale:
            self._rebuild()
        wait_set = self._wait_set
        wait_set.clear_entities()
        for subscription in self._subscriptions:
            wait_set.add_subscription(subscription[0])
        for timer in self._timers:
            wait_set.add_timer(timer.handle)
        for service in self._services:
            wait_set.add_service(service.handle)
        for guard in self._guards:
            wait_set.add_guard_condition(guard.handle)
        # QoS events (an incompatible or a matched peer) are news of the graph, not data: they
        # are waited for every EVENT_PERIOD, not at every wake. Each handler costs a Python call
        # into and out of the wait set, and the recorder has two per recorded topic.
        now = time.monotonic()
        if now >= self._events_due:
            self._events_due = now + EVENT_PERIOD
            waiting = self._waitables
        else:
            waiting = self._data_waitables
        for waitable in waiting:
            waitable.add_to_wait_set(wait_set)
        wait_set.wait(timeout_sec_to_nsec(timeout_sec))
        if self._is_shutdown:
            return
        if not self._context.ok():
            raise ExternalShutdownException()
        guards_ready = wait_set.get_ready_entities("guard_condition")
        if self._guard.handle.pointer in guards_ready:
            self._stale = True
        # Read before any callback runs: the wait set's readiness is only good until then.
        waitables_ready = [w for w in waiting if w.is_ready(wait_set)]
        if self._timers:
            ready = wait_set.get_ready_entities("timer")
            for timer in self._timers:
                # rcl may report a cancelled timer ready (rclpy checks the same).
                if timer.handle.pointer in ready and timer.handle.is_timer_ready():
                    timer.handle.call_timer()
                    timer.callback()
        ready = wait_set.get_ready_entities("subscription")
        for handle, pointer, message_type, raw, message_only, callback in self._subscriptions:
            if pointer in ready:
                taken = handle.take_message(message_type, raw)
                if taken is not None:
                    if message_only:
                        callback(taken[0])
                    else:
                        callback(*taken)
        for guard in self._node_guards:
            if guard.handle.pointer in guards_ready and guard.callback is not None:
                guard.callback()
        if self._services:
            ready = wait_set.get_ready_entities("service")
            for service in self._services:
                if service.handle.pointer in ready:
                    request, header = service.handle.service_take_request(service.srv_type.Request)
                    if header is not None:
                        response = service.callback(request, service.srv_type.Response())
                        service.send_response(response, header)
        for waitable in waitables_ready:
            # A waitable's execute is a coroutine; with a plain callback it finishes at once.
            coroutine = waitable.execute(waitable.take_data())
            try:
                coroutine.send(None)
            except StopIteration:
                continue
            coroutine.close()
            raise TypeError(f"{waitable!r} awaited: CachedWaitSetExecutor runs no async work")

    def create_task(self, callback: Any, *args: Any, **kwargs: Any) -> Any:
        raise TypeError("CachedWaitSetExecutor runs no tasks; spin them with rclpy's executors")

    def shutdown(self, timeout_sec: float | None = None) -> bool:
        # The held handles first: the node's own destruction comes next (nodes/spin.py).
        self._held.close()
        self._wait_set = None
        return super().shutdown(timeout_sec)


def _refuse_unserved(nodes: list[Any], entities: dict[str, list[Any]]) -> None:
    """TypeError naming the first service client or ``async`` callback among the entities."""
    for node in nodes:
        for client in node.clients:
            raise TypeError(
                f"node {node.get_name()!r} has a service client ({client.srv_name}): "
                "CachedWaitSetExecutor serves none; spin it with rclpy's executors"
            )
    for kind in ("subscriptions", "timers", "services", "guards"):
        for entity in entities[kind]:
            callback = getattr(entity, "callback", None)
            if callback is not None and inspect.iscoroutinefunction(callback):
                raise TypeError(
                    f"{entity!r} has an async callback: CachedWaitSetExecutor runs none"
                )
