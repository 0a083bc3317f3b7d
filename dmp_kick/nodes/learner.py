"""Node `learner`: kick demonstrations in, the learned foot and pelvis primitive out.

Demonstrations come from two sources, which feed one pool of at most ``max_demonstrations``
(the most recent ones):

* the topics ``/demonstration/foot_pose`` and ``/demonstration/pelvis_pose`` (as the player
  replays a demonstration bag): foot and pelvis poses are paired by header stamp and the stream
  is cut into demonstrations by :class:`StreamSegmenter` (rest → motion → rest);
* the bags listed in ``bag_paths``, read at start-up and whenever the parameter changes; they
  replace the pool.

Each time the pool changes, one :class:`KickPrimitive` is learned from all of it (averaged as
:func:`dmp_kick.core.primitive.learn_primitive` documents), published latched on
``/learner/primitive`` as the YAML of msg_docs/primitive.md, and saved to ``output_file`` if set.
``/learner/status`` reports listening / learned / refused. Bad input (a bag that is missing,
empty, corrupt or lacks the topics, a demonstration that is too short, a pose not in
``support_sole`` or not finite) is refused with a message naming the problem; the pool and the
primitive stay as they were and the node keeps listening. See msg_docs/learner.md.
"""

from __future__ import annotations

import os
import sys
import time
from collections import deque
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from numpy.typing import NDArray
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import String

from dmp_kick.bag.demonstration import (
    FOOT_TOPIC,
    PELVIS_TOPIC,
    SUPPORT_FRAME,
    read_demonstration_bag,
)
from dmp_kick.bag.io import BagError
from dmp_kick.core.demonstration import KickDemonstration
from dmp_kick.core.primitive import (
    DemonstrationError,
    KickPrimitive,
    LearningOptions,
    learn_primitive,
    segment_kick,
)
from dmp_kick.core.primitive_io import primitive_to_yaml
from dmp_kick.nodes.conversions import pose_problem, status_message, time_to_ns
from dmp_kick.nodes.parameters import (
    ParameterError,
    ParameterSpec,
    ParameterTable,
    Rule,
    Validator,
    Value,
)
from dmp_kick.nodes.qos import LATCHED, RELIABLE_1000
from dmp_kick.nodes.spin import run_node

Array = NDArray[np.float64]

PRIMITIVE_TOPIC = "/learner/primitive"
STATUS_TOPIC = "/learner/status"
#: How often the idle timeout is checked, s (steady clock, so it works with a stopped sim clock).
IDLE_CHECK_PERIOD = 0.05
#: Unpaired poses kept per topic while waiting for their partner (5 s at 200 Hz).
PENDING_LIMIT = 1000


def _output_file_ok(path: str) -> bool:
    if not path:
        return True
    target = Path(path)
    return target.parent.is_dir() and not target.is_dir()


def _bag_paths_ok(paths: list[str]) -> bool:
    return all(paths) and len(set(paths)) == len(paths)


PARAMETERS = ParameterTable(
    node="learner",
    specs=(
        ParameterSpec(
            "bag_paths",
            [],
            "Demonstration bags (rosbag2 directories or bare .mcap/.db3 files) to learn from,"
            " read at start-up and on every change; a non-empty list replaces the pool of"
            " demonstrations, an empty one leaves it as it is. If any bag is bad, the whole"
            " list is refused and the previous primitive kept.",
            item_type=str,
            validator=Validator(_bag_paths_ok, "non-empty paths, each listed once"),
        ),
        ParameterSpec(
            "max_demonstrations",
            5,
            "Most demonstrations the primitive is learned from: the most recent ones, averaged.",
            range=(1, 100),
            read_only=True,
        ),
        ParameterSpec(
            "rest_duration",
            0.3,
            "A demonstration on the topics is complete once, after the motion started, both"
            " poses have been at rest for this long (stamp time), s.",
            range=(0.1, 10.0),
        ),
        ParameterSpec(
            "idle_timeout",
            1.0,
            "A demonstration on the topics is also complete when no pose arrived for this"
            " long (wall time), s.",
            range=(0.05, 60.0),
        ),
        ParameterSpec(
            "max_duration",
            30.0,
            "A demonstration on the topics that has not come to rest after this long (stamp"
            " time) is refused, s.",
            range=(1.0, 600.0),
        ),
        ParameterSpec(
            "rest_speed",
            0.005,
            "Foot and pelvis slower than this count as at rest, both when cutting the topic"
            " stream and when segmenting a demonstration, m/s.",
            range=(0.0001, 1.0),
            read_only=True,
        ),
        ParameterSpec(
            "n_bases",
            50,
            "Gaussian basis functions per DMP dimension.",
            range=(2, 500),
            read_only=True,
        ),
        ParameterSpec(
            "output_file",
            "",
            "YAML file the learned primitive is written to (replaced atomically); empty: not"
            " saved. Setting it saves the current primitive there at once.",
            validator=Validator(
                _output_file_ok,
                "empty, or a file path whose directory exists (directories are never created)",
            ),
        ),
    ),
    rules=(
        Rule(
            ("bag_paths", "max_demonstrations"),
            lambda paths, most: len(paths) <= most,
            "bag_paths may list at most max_demonstrations bags",
        ),
    ),
)


_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


class _Sample(NamedTuple):
    stamp_ns: int
    foot: Array
    pelvis: Array
    foot_orientation: Array


class _Saved(NamedTuple):
    ok: bool
    text: str


class StreamSegmenter:
    """Pairs foot and pelvis poses by header stamp and cuts the paired stream into demonstrations.

    Rules (msg_docs/learner.md):

    * a sample moves when the foot or the pelvis is faster than ``rest_speed`` since the
      previous sample; before the first moving sample only the last ``rest_duration`` of rest
      is kept (enough rest padding for :func:`segment_kick`, and a bounded buffer);
    * after motion, the demonstration is complete when a sample arrives ``rest_duration`` or
      more after the last moving one (that sample starts what follows), when :meth:`idle` is
      called, or when a topic's stamp fails to increase (a replay started over);
    * a pose with a ``problem`` refuses the demonstration it belongs to: its samples are dropped,
      and so is everything up to the next idle or restart, so it is reported once;
    * motion that has not come to rest after ``max_duration`` is refused the same way.

    :meth:`add` and :meth:`idle` return a completed demonstration or None, and raise
    DemonstrationError when a demonstration is refused.
    """

    def __init__(self, rest_speed: float, rest_duration: float, max_duration: float) -> None:
        self.rest_speed = rest_speed
        self.rest_duration = rest_duration
        self.max_duration = max_duration
        # Per topic: stamp -> (position, orientation w x y z) of a pose awaiting its partner.
        self._pending: dict[str, dict[int, tuple[Array, Array]]] = {
            FOOT_TOPIC: {},
            PELVIS_TOPIC: {},
        }
        self._last_stamp: dict[str, int] = {}
        self._samples: deque[_Sample] = deque()
        self._last_motion_ns: int | None = None
        # The samples follow a completed demonstration: rest there is its tail, not a failed kick.
        self._tail = False
        self._refused = False

    @property
    def buffered(self) -> int:
        """Paired samples of the demonstration being collected."""
        return len(self._samples)

    def add(
        self,
        topic: str,
        stamp_ns: int,
        position: Array,
        problem: str | None = None,
        orientation: Array = _IDENTITY,
    ) -> KickDemonstration | None:
        done = None
        last = self._last_stamp.get(topic)
        if last is not None and stamp_ns <= last:
            done = self._restart()
            self._tail = self._tail or done is not None
        self._last_stamp[topic] = stamp_ns
        if self._refused:
            return done
        if problem is not None:
            self._refuse()
            raise DemonstrationError(problem)
        other = self._pending[PELVIS_TOPIC if topic == FOOT_TOPIC else FOOT_TOPIC]
        partner = other.pop(stamp_ns, None)
        if partner is None:
            pending = self._pending[topic]
            pending[stamp_ns] = (position, orientation)
            if len(pending) > PENDING_LIMIT:
                del pending[next(iter(pending))]
            return done
        # Streams arrive in stamp order, so an older unpaired pose will never find its partner.
        for poses in self._pending.values():
            for stale in [s for s in poses if s < stamp_ns]:
                del poses[stale]
        own = (position, orientation)
        (foot, foot_orientation), (pelvis, _) = (
            (own, partner) if topic == FOOT_TOPIC else (partner, own)
        )
        # A restart leaves the buffer empty, so this sample cannot complete a second demonstration.
        finished = self._append(_Sample(stamp_ns, foot, pelvis, foot_orientation))
        return finished if finished is not None else done

    def idle(self) -> KickDemonstration | None:
        """No pose arrived for a while: finish what was collected and start afresh."""
        count, moved = len(self._samples), self._last_motion_ns is not None
        quiet_tail, refused = self._tail, self._refused
        unpaired = {topic: len(poses) for topic, poses in self._pending.items()}
        done = self._restart()
        self._tail = False
        if moved or refused or quiet_tail:
            return done
        if count:
            raise DemonstrationError(
                f"{count} paired samples arrived but neither pose ever moved faster than "
                f"{self.rest_speed} m/s: no kick in them"
            )
        if any(unpaired.values()):
            raise DemonstrationError(
                f"{unpaired[FOOT_TOPIC]} foot and {unpaired[PELVIS_TOPIC]} pelvis poses arrived "
                "but no two share a header stamp: nothing to pair"
            )
        return None

    def _append(self, sample: _Sample) -> KickDemonstration | None:
        moving = False
        if self._samples:
            previous = self._samples[-1]
            dt = (sample.stamp_ns - previous.stamp_ns) * 1e-9
            step = max(
                float(np.linalg.norm(sample.foot - previous.foot)),
                float(np.linalg.norm(sample.pelvis - previous.pelvis)),
            )
            moving = step > self.rest_speed * dt
        rest_ns = round(self.rest_duration * 1e9)
        if self._last_motion_ns is not None and sample.stamp_ns - self._last_motion_ns >= rest_ns:
            # Rested long enough: the kick ends before this sample, which may come after a pause
            # and belongs to what follows (a quiet tail, or the next kick).
            done = self._finish()
            self._tail = True
            self._samples.append(sample)
            return done
        self._samples.append(sample)
        if moving:
            self._last_motion_ns = sample.stamp_ns
        if self._last_motion_ns is None:
            while sample.stamp_ns - self._samples[0].stamp_ns > rest_ns:
                self._samples.popleft()
            return None
        span = (sample.stamp_ns - self._samples[0].stamp_ns) * 1e-9
        if span > self.max_duration:
            self._refuse()
            raise DemonstrationError(
                f"the demonstration has lasted {span:.1f} s without {self.rest_duration} s of "
                f"rest (max_duration {self.max_duration} s)"
            )
        return None

    def _finish(self) -> KickDemonstration | None:
        """The collected samples as a demonstration if they moved; the buffer is emptied."""
        samples, moved = list(self._samples), self._last_motion_ns is not None
        self._samples.clear()
        self._last_motion_ns = None
        if not moved:
            return None
        stamps = np.array([s.stamp_ns for s in samples], dtype=np.int64)
        return KickDemonstration(
            (stamps - stamps[0]) * 1e-9,
            np.array([s.foot for s in samples]),
            np.array([s.pelvis for s in samples]),
            np.array([s.foot_orientation for s in samples]),
        )

    def _restart(self) -> KickDemonstration | None:
        done = None if self._refused else self._finish()
        self._samples.clear()
        self._last_motion_ns = None
        for poses in self._pending.values():
            poses.clear()
        self._last_stamp.clear()
        self._refused = False
        return done

    def _refuse(self) -> None:
        self._samples.clear()
        self._last_motion_ns = None
        for poses in self._pending.values():
            poses.clear()
        self._tail = False
        self._refused = True


class Learner(Node):
    """Learns the kick primitive; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("learner", **kwargs)
        self._params = PARAMETERS.declare(self)
        self._options = LearningOptions(
            n_bases=self._params.get("n_bases", int),
            rest_speed=self._params.get("rest_speed", float),
        )
        self._pool: list[KickDemonstration] = []
        self._primitive: KickPrimitive | None = None
        self._yaml = ""
        self._segmenter = StreamSegmenter(
            self._options.rest_speed,
            self._params.get("rest_duration", float),
            self._params.get("max_duration", float),
        )
        self._last_arrival: float | None = None
        self._primitive_pub = self.create_publisher(String, PRIMITIVE_TOPIC, LATCHED)
        self._status_pub = self.create_publisher(DiagnosticStatus, STATUS_TOPIC, LATCHED)
        for topic in (FOOT_TOPIC, PELVIS_TOPIC):
            self.create_subscription(
                PoseStamped,
                topic,
                lambda msg, topic=topic: self._on_pose(topic, msg),
                RELIABLE_1000,
            )
        self.create_timer(
            IDLE_CHECK_PERIOD, self._check_idle, clock=Clock(clock_type=ClockType.STEADY_TIME)
        )
        self._params.on_change(self._on_change)
        bags = self._params.get("bag_paths", list)
        if bags:
            self._learn_bags(bags)
        else:
            self._report(
                "listening", f"listening on {FOOT_TOPIC} and {PELVIS_TOPIC}", DiagnosticStatus.OK
            )

    def _on_pose(self, topic: str, msg: PoseStamped) -> None:
        self._last_arrival = time.monotonic()
        stamp = time_to_ns(msg.header.stamp)
        problem = None
        if msg.header.frame_id != SUPPORT_FRAME:
            problem = f"frame '{msg.header.frame_id}', not '{SUPPORT_FRAME}'"
        elif (bad := pose_problem(msg)) is not None:
            problem = bad
        if problem is not None:
            problem = f"pose on {topic} stamped {stamp * 1e-9:.3f} s: {problem}"
        p, q = msg.pose.position, msg.pose.orientation
        try:
            done = self._segmenter.add(
                topic,
                stamp,
                np.array([p.x, p.y, p.z]),
                problem,
                orientation=np.array([q.w, q.x, q.y, q.z]),
            )
        except DemonstrationError as error:
            self._refuse("topics", f"demonstration refused: {error}")
            return
        if done is not None:
            self._learn_heard(done)

    def _check_idle(self) -> None:
        if self._last_arrival is None:
            return
        if time.monotonic() - self._last_arrival < self._params.get("idle_timeout", float):
            return
        self._last_arrival = None
        try:
            done = self._segmenter.idle()
        except DemonstrationError as error:
            self._refuse("topics", f"demonstration refused: {error}")
            return
        if done is not None:
            self._learn_heard(done)

    def _learn_heard(self, demo: KickDemonstration) -> None:
        try:
            # Alone first, so the message is about this demonstration, not the pool.
            segment_kick(demo.times, demo.foot, demo.pelvis, self._options)
        except DemonstrationError as error:
            self._refuse("topics", f"demonstration refused: {error}", len(demo.times))
            return
        most = self._params.get("max_demonstrations", int)
        self._learn([*self._pool, demo][-most:], "topics")

    def _learn_bags(self, paths: list[str]) -> None:
        demos, problems = [], []
        for path in paths:
            try:
                demo = read_demonstration_bag(Path(path))
                segment_kick(demo.times, demo.foot, demo.pelvis, self._options)
            except BagError as error:
                problems.append(str(error))
            except DemonstrationError as error:
                problems.append(f"bag {path}: {error}")
            else:
                demos.append(demo)
        if problems:
            self._refuse("bag_paths", "bag_paths refused: " + "; ".join(problems))
            return
        self._learn(demos, "bag_paths")

    def _learn(self, demos: list[KickDemonstration], source: str) -> None:
        try:
            primitive = learn_primitive(demos, self._options)
        except ValueError as error:
            self._refuse(source, f"learning failed: {error}", sum(len(d.times) for d in demos))
            return
        self._pool, self._primitive = demos, primitive
        self._yaml = primitive_to_yaml(primitive)
        self._primitive_pub.publish(String(data=self._yaml))
        text = (
            f"learned a primitive from {primitive.demonstrations} demonstration(s) "
            f"({sum(len(d.times) for d in demos)} samples; contact at "
            f"{primitive.contact_time:.3f} s, kick {primitive.duration:.3f} s)"
        )
        level = DiagnosticStatus.OK
        if (saved := self._save()) is not None:
            level = DiagnosticStatus.OK if saved.ok else DiagnosticStatus.WARN
            text = f"{text}; {saved.text}"
        self._report("learned", text, level, source)

    def _save(self) -> _Saved | None:
        """Write the current primitive to output_file; None when there is nothing to do."""
        output = self._params.get("output_file", str)
        if not output or self._primitive is None:
            return None
        path = Path(output)
        # The parameter check saw the directory, but it may have gone since.
        if not path.parent.is_dir():
            return _Saved(False, f"not saved: directory {path.parent} does not exist")
        # Written beside the target and renamed over it, so a reader never sees half a file.
        partial = path.with_name(f".{path.name}.partial")
        try:
            partial.write_text(self._yaml, encoding="utf-8")
            os.replace(partial, path)
        except OSError as error:
            partial.unlink(missing_ok=True)
            return _Saved(False, f"not saved to {path}: {error}")
        return _Saved(True, f"saved to {path}")

    def _refuse(self, source: str, problem: str, samples: int = 0) -> None:
        kept = "keeping the previous primitive" if self._primitive else "no primitive yet"
        self._report("refused", f"{problem}; {kept}", DiagnosticStatus.ERROR, source, samples)

    def _report(
        self, state: str, text: str, level: bytes, source: str = "", samples: int | None = None
    ) -> None:
        # Two call sites: rclpy refuses one call site logging at changing severities.
        if level == DiagnosticStatus.OK:
            self.get_logger().info(text)
        else:
            self.get_logger().warning(text)
        demonstrations = self._primitive.demonstrations if self._primitive else 0
        values = {
            "state": state,
            "source": source,
            "demonstrations": demonstrations,
            "samples": sum(len(d.times) for d in self._pool) if samples is None else samples,
            "samples_per_demonstration": ",".join(str(len(d.times)) for d in self._pool),
        }
        if self._primitive is not None:
            values["contact_time"] = f"{self._primitive.contact_time:.6f}"
            values["duration"] = f"{self._primitive.duration:.6f}"
        self._status_pub.publish(status_message(self.get_name(), level, text, values))

    def _on_change(self, changed: dict[str, Value]) -> None:
        segmenter = self._segmenter
        segmenter.rest_duration = self._params.get("rest_duration", float)
        segmenter.max_duration = self._params.get("max_duration", float)
        bags = changed.get("bag_paths")
        if isinstance(bags, list) and bags:
            self._learn_bags(bags)
        elif "output_file" in changed and (saved := self._save()) is not None:
            level = DiagnosticStatus.OK if saved.ok else DiagnosticStatus.WARN
            self._report("learned", f"primitive {saved.text}", level, "output_file")


def main(args: list[str] | None = None) -> int:
    return run_node("learner", Learner, (ParameterError,), args)


if __name__ == "__main__":
    sys.exit(main())
