"""Node `learner`, in-process with real DDS: learning from the player's replay and from bags,
the latched primitive, the stream cutting rules, and bad input refused with the node still up."""

import subprocess
import sys
import time
from pathlib import Path
from typing import TypeVar

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rclpy.context import Context
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.publisher import Publisher
from ros_helpers import StatusProbe, ros_context, set_remote, spinning, wait_for
from std_msgs.msg import String

from dmp_kick.bag.demonstration import (
    FOOT_TOPIC,
    PELVIS_TOPIC,
    pose_message,
    read_demonstration_bag,
    write_demonstration_bag,
)
from dmp_kick.bag.io import serialize, typestore
from dmp_kick.bag.writer import BagWriter
from dmp_kick.core.demonstration import KickDemonstration, make_demonstration
from dmp_kick.core.primitive import (
    DemonstrationError,
    KickPrimitive,
    LearningOptions,
    learn_primitive,
    segment_kick,
)
from dmp_kick.core.primitive_io import primitive_from_yaml, primitive_to_yaml
from dmp_kick.nodes.conversions import ns_to_time
from dmp_kick.nodes.learner import PARAMETERS, Learner, StreamSegmenter
from dmp_kick.nodes.parameters import CONFIG_DIR, ParameterError
from dmp_kick.nodes.player import Player
from dmp_kick.nodes.qos import LATCHED, RELIABLE_100
from dmp_kick.resources import demonstration_bag

NodeT = TypeVar("NodeT", bound=Node)
INSTEP, QUICK = demonstration_bag("instep"), demonstration_bag("quick")
START_NS = 1_700_000_000_000_000_000
PERIOD_NS = 5_000_000


class Ros:
    """A test's own context and the nodes made in it, destroyed at teardown even when the test
    fails: a node left alive would keep its latched topics visible to the next test."""

    def __init__(self, context: Context) -> None:
        self.context = context
        self.nodes: list[Node] = []

    def keep(self, node: NodeT) -> NodeT:
        self.nodes.append(node)
        return node


@pytest.fixture
def ros():
    with ros_context() as context:
        made = Ros(context)
        try:
            yield made
        finally:
            for node in reversed(made.nodes):
                node.destroy_node()


class Probe:
    """A planner-like listener: the primitives on /learner/primitive and /learner/status."""

    def __init__(self, ros: Ros, name: str = "probe") -> None:
        self.node = ros.keep(Node(name, context=ros.context))
        self.primitives: list[str] = []
        self.node.create_subscription(String, "/learner/primitive", self._on_primitive, LATCHED)
        self.status = StatusProbe(self.node, "/learner/status")
        self.client = AsyncParameterClient(self.node, "learner")

    def _on_primitive(self, msg: String) -> None:
        self.primitives.append(msg.data)

    def statuses(self, state: str) -> list[tuple[bytes, str, dict[str, str]]]:
        return [entry for entry in self.status.history if entry[2]["state"] == state]

    def next_status(self, action, what: str, timeout: float = 10.0):
        """Run ``action`` and return the first status published after it."""
        seen = len(self.status.history)
        action()
        wait_for(lambda: len(self.status.history) > seen, timeout, what)
        return self.status.history[seen]


def make_learner(ros: Ros, **overrides) -> Learner:
    learner = Learner(
        context=ros.context,
        parameter_overrides=[Parameter(name, value=value) for name, value in overrides.items()],
    )
    return ros.keep(learner)


def reproduction_rms(primitive: KickPrimitive, bag: Path) -> tuple[float, float]:
    """RMS (m) of the primitive's rollouts against the recorded foot and pelvis in the kick span."""
    times, foot, pelvis, _ = read_demonstration_bag(bag)
    seg = segment_kick(times, foot, pelvis, LearningOptions())
    strike = primitive.foot_strike.rollout(
        times=times[seg.start : seg.contact + 1] - times[seg.start]
    )
    retract = primitive.foot_retract.rollout(
        times=times[seg.contact : seg.end + 1] - times[seg.contact],
        start=strike.position[-1],
        initial_velocity=strike.velocity[-1],
    )
    rolled = np.vstack([strike.position, retract.position[1:]])
    span = slice(seg.start, seg.end + 1)
    pelvis_rolled = primitive.pelvis.rollout(times=times[span] - times[seg.start]).position

    def rms(a: np.ndarray, b: np.ndarray) -> float:
        return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))

    return rms(rolled, foot[span]), rms(pelvis_rolled, pelvis[span])


def matched(learner: Learner, publishers: dict[str, Publisher]) -> bool:
    """Both ends matched on both topics: the learner's readers and the writers."""
    readers = [s for s in learner.subscriptions if s.topic_name in (FOOT_TOPIC, PELVIS_TOPIC)]
    return all(s.get_publisher_count() >= 1 for s in readers) and all(
        publishers.get(t) is not None and publishers[t].get_subscription_count() >= 1
        for t in (FOOT_TOPIC, PELVIS_TOPIC)
    )


def player_publishers(player: Player) -> dict[str, Publisher]:
    return {p.topic_name: p for p in player.publishers}


def replay(player: Player, learner: Learner, bag: Path) -> None:
    """Play ``bag`` once its publishers are matched with the learner (nothing lost to discovery)."""
    player.set_parameters([Parameter("paused", value=True), Parameter("bag_path", value=str(bag))])
    wait_for(
        lambda: matched(learner, player_publishers(player)), 10, "the learner to match the player"
    )
    player.set_parameters([Parameter("paused", value=False)])


def test_learns_the_replayed_demonstration_and_a_late_subscriber_gets_it(ros):
    # The default idle_timeout of 1 s: a shorter one cut replays short when a loaded machine
    # stalled the player for longer. Rate 1: at rate 4 (1600 messages/s) a loaded two-core
    # machine lost samples to the depth-100 history (the learner then refuses the gap).
    learner = make_learner(ros)
    player = ros.keep(
        Player(context=ros.context, parameter_overrides=[Parameter("rate", value=1.0)])
    )
    probe = Probe(ros)
    with spinning(ros.context, learner, player, probe.node) as executor:
        wait_for(lambda: probe.statuses("listening"), 10, "the listening status")
        replay(player, learner, INSTEP)
        wait_for(lambda: probe.primitives, 20, "a primitive on /learner/primitive")
        _, message, values = probe.statuses("learned")[-1]
        assert values["source"] == "topics"
        assert values["demonstrations"] == "1"
        # All 481 foot/pelvis pairs, as a rule. The player catches up after a stall in a burst,
        # so a machine starved for CPU can lose a few to the depth-100 history; the gap check
        # of the learner bounds what such a loss may be.
        samples = int(values["samples"])
        assert 470 <= samples <= 481
        assert f"from 1 demonstration(s) ({samples} samples" in message

        primitive = primitive_from_yaml(probe.primitives[0], "/learner/primitive")
        foot_rms, pelvis_rms = reproduction_rms(primitive, INSTEP)
        print(
            f"reproduction via the player: foot {foot_rms * 1e3:.4f} mm, "
            f"pelvis {pelvis_rms * 1e3:.4f} mm"
        )
        assert foot_rms <= 1e-3
        assert pelvis_rms <= 1e-3
        # The replayed samples are the bag's, so the primitive is the one learned offline:
        # identical when every sample arrived, within 0.1 mm when a few were lost.
        offline = learn_primitive([read_demonstration_bag(INSTEP)])
        if samples == 481:
            assert probe.primitives[0] == primitive_to_yaml(offline)
        for part in ("foot_strike", "foot_retract", "pelvis"):
            heard, reference = getattr(primitive, part), getattr(offline, part)
            assert heard.duration == reference.duration
            difference = heard.rollout(dt=0.005).position - reference.rollout(dt=0.005).position
            assert np.max(np.abs(difference)) < 1e-4, part

        # A planner started after the primitive was published still gets it (transient local).
        late = Probe(ros, "late_planner")
        executor.add_node(late.node)
        wait_for(lambda: late.primitives, 10, "the latched primitive at a late subscriber")
        assert late.primitives == probe.primitives
        wait_for(lambda: late.status.history, 10, "the latched status at a late subscriber")
        assert late.status.values["state"] == "learned"

        # A second replay joins the pool: two demonstrations of the same kick, averaged.
        replay(player, learner, QUICK)
        wait_for(lambda: len(probe.primitives) == 2, 20, "the primitive of two demonstrations")
        counts = probe.statuses("learned")[-1][2]["samples_per_demonstration"].split(",")
        assert counts[0] == str(samples) and 390 <= int(counts[1]) <= 401
        two = primitive_from_yaml(probe.primitives[1])
        assert two.demonstrations == 2
        assert two.contact_time == pytest.approx((1.175 + 0.960) / 2)


def test_learns_from_both_shipped_bags_and_saves(ros, tmp_path):
    output = tmp_path / "kick.yaml"
    learner = make_learner(
        ros, bag_paths=[str(INSTEP), str(QUICK)], output_file=str(output), max_demonstrations=2
    )
    probe = Probe(ros)
    with spinning(ros.context, learner, probe.node):
        wait_for(lambda: probe.primitives and probe.status.history, 10, "the learned primitive")
        level, message, values = probe.status.history[-1]
        assert level == DiagnosticStatus.OK
        assert values["state"] == "learned"
        assert values["demonstrations"] == "2"
        assert values["samples"] == "882"
        assert values["samples_per_demonstration"] == "481,401"
        assert message.startswith("learned a primitive from 2 demonstration(s) (882 samples;")
        assert message.endswith(f"saved to {output}")
        expected = primitive_to_yaml(
            learn_primitive([read_demonstration_bag(INSTEP), read_demonstration_bag(QUICK)])
        )
        assert probe.primitives == [expected]
        assert output.read_text() == expected

        # The most recent demonstrations win: a heard one pushes out the oldest bag (instep).
        demonstrator = Demonstrator(ros, learner)
        demo = make_demonstration("instep")
        demonstrator.publish(demo.times, demo.foot, demo.pelvis)
        wait_for(lambda: len(probe.primitives) == 2, 20, "the primitive with a heard demo")
        assert probe.statuses("learned")[-1][2]["samples_per_demonstration"] == "401,481"
        assert primitive_from_yaml(output.read_text()).demonstrations == 2


class Demonstrator:
    """Publishes demonstrations on the two topics itself, one sample period apart."""

    def __init__(self, ros: Ros, learner: Learner) -> None:
        self.node = ros.keep(Node("demonstrator", context=ros.context))
        self.learner = learner
        self.publishers = {
            t: self.node.create_publisher(PoseStamped, t, RELIABLE_100)
            for t in (FOOT_TOPIC, PELVIS_TOPIC)
        }

    def publish(self, times, foot, pelvis, frame: str = "support_sole") -> None:
        wait_for(lambda: matched(self.learner, self.publishers), 10, "the learner to match")
        previous = float(times[0])
        for t, e, p in zip(times, foot, pelvis, strict=True):
            # One sample period after the last one, never catching up after a stall: a burst
            # could overflow the depth-100 reader history while the learner's executor is slow.
            time.sleep(float(t) - previous)
            previous = float(t)
            stamp = ns_to_time(START_NS + round(float(t) * 1e9))
            for topic, position in ((FOOT_TOPIC, e), (PELVIS_TOPIC, p)):
                msg = PoseStamped()
                msg.header.stamp, msg.header.frame_id = stamp, frame
                msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = map(float, position)
                msg.pose.orientation.w = 1.0
                self.publishers[topic].publish(msg)


def write_bag(path: Path, topics: dict[str, str], messages: list[tuple[str, int, object]]) -> Path:
    with BagWriter(path) as writer:
        for topic, msgtype in topics.items():
            writer.add_topic(topic, msgtype)
        for topic, stamp, message in messages:
            writer.write(topic, stamp, serialize(message, topics[topic]))
    return path


def bad_bags(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    """name -> (bag, the fragment its refusal must contain)."""
    pose = "geometry_msgs/msg/PoseStamped"
    both = {FOOT_TOPIC: pose, PELVIS_TOPIC: pose}
    demo = make_demonstration("instep")
    at = demo.foot[0]
    empty = write_bag(tmp_path / "empty", both, [])
    chatter = write_bag(
        tmp_path / "chatter",
        {"/chatter": "std_msgs/msg/String"},
        [("/chatter", 1, typestore().types["std_msgs/msg/String"](data="hi"))],
    )
    corrupt = tmp_path / "corrupt.mcap"
    corrupt.write_bytes((INSTEP / "instep.mcap").read_bytes()[:50_000])
    short = write_demonstration_bag(
        tmp_path / "short", KickDemonstration(demo.times[:40], demo.foot[:40], demo.pelvis[:40])
    )
    framed = write_bag(
        tmp_path / "framed",
        both,
        [(t, START_NS, pose_message(START_NS, at, frame_id="map")) for t in both],
    )
    nan_foot = demo.foot.copy()
    nan_foot[200] = np.nan
    nan = write_demonstration_bag(
        tmp_path / "nan", KickDemonstration(demo.times, nan_foot, demo.pelvis)
    )
    return {
        "missing": (tmp_path / "nowhere", f"bag {tmp_path / 'nowhere'}: does not exist"),
        "empty": (empty, f"bag {empty}: holds no messages on {FOOT_TOPIC}, {PELVIS_TOPIC}"),
        "no-topics": (
            chatter,
            f"bag {chatter}: has no topic {FOOT_TOPIC}, {PELVIS_TOPIC} (it holds /chatter)",
        ),
        "corrupt": (corrupt, f"bag {corrupt}: is not a readable bag"),
        "too-short": (short, f"bag {short}: demonstration has 40 samples; at least 60 needed"),
        "frame": (framed, f"bag {framed}: {FOOT_TOPIC} has a pose in frame 'map'"),
        "nan": (nan, f"bag {nan}: demonstration contains NaN or infinite values"),
    }


def test_bad_bags_are_refused_and_the_node_answers_a_good_one(ros, tmp_path):
    bags = bad_bags(tmp_path)
    missing, missing_fragment = bags["missing"]
    learner = make_learner(ros, bag_paths=[str(missing)])
    probe = Probe(ros)
    with spinning(ros.context, learner, probe.node):
        wait_for(lambda: probe.status.history, 10, "the start-up status")
        level, message, values = probe.status.history[0]
        assert (level, values["state"], values["source"]) == (
            DiagnosticStatus.ERROR,
            "refused",
            "bag_paths",
        )
        assert missing_fragment in message
        assert message.endswith("; no primitive yet")
        for name, (bag, fragment) in bags.items():
            level, message, values = probe.next_status(
                lambda bag=bag: set_remote(probe.client, "bag_paths", [str(bag)]), name
            )
            assert values["state"] == "refused", name
            assert level == DiagnosticStatus.ERROR
            assert message.startswith("bag_paths refused: ")
            assert fragment in message, (name, message)
        assert probe.primitives == []

        level, message, values = probe.next_status(
            lambda: set_remote(probe.client, "bag_paths", [str(INSTEP)]), "the good bag"
        )
        assert (values["state"], values["demonstrations"]) == ("learned", "1")
        wait_for(lambda: probe.primitives, 10, "the primitive of the good bag")

        # One bad bag in a list refuses the whole list; the previous primitive stays.
        bad, fragment = bags["too-short"]
        level, message, values = probe.next_status(
            lambda: set_remote(probe.client, "bag_paths", [str(QUICK), str(bad)]), "a mixed list"
        )
        assert values["state"] == "refused"
        assert fragment in message
        assert message.endswith("; keeping the previous primitive")
        assert values["demonstrations"] == "1"
        time.sleep(0.2)
        assert len(probe.primitives) == 1


def test_bad_parameters_are_rejected_with_the_reason(ros, tmp_path):
    learner = make_learner(ros, max_demonstrations=2)
    probe = Probe(ros)
    with spinning(ros.context, learner, probe.node):
        result = set_remote(probe.client, "output_file", str(tmp_path / "absent" / "kick.yaml"))
        assert not result.successful
        assert "directory exists (directories are never created)" in result.reason
        assert str(tmp_path / "absent" / "kick.yaml") in result.reason
        result = set_remote(probe.client, "bag_paths", [str(INSTEP), str(QUICK), str(INSTEP)])
        assert not result.successful
        assert "each listed once" in result.reason
        result = set_remote(probe.client, "bag_paths", [str(INSTEP), str(QUICK), str(tmp_path)])
        assert not result.successful
        assert "bag_paths may list at most max_demonstrations bags" in result.reason
        assert not set_remote(probe.client, "n_bases", 20).successful  # read-only

        # Setting output_file saves the current primitive there at once.
        assert set_remote(probe.client, "bag_paths", [str(QUICK)]).successful
        wait_for(lambda: probe.primitives, 10, "the primitive of the quick bag")
        output = tmp_path / "quick.yaml"
        _, message, _ = probe.next_status(
            lambda: set_remote(probe.client, "output_file", str(output)), "the save"
        )
        assert message == f"primitive saved to {output}"
        assert output.read_text() == probe.primitives[-1]
    with pytest.raises(ParameterError, match=r"'output_file'.*directory exists"):
        make_learner(ros, output_file=str(tmp_path / "absent" / "kick.yaml"))


def test_bad_poses_on_the_topics_are_refused_and_learning_goes_on(ros):
    learner = make_learner(ros)
    probe = Probe(ros)
    demonstrator = Demonstrator(ros, learner)
    publish = demonstrator.publish
    demo = make_demonstration("instep")
    # Each case starts its stamps over at the first sample, which ends the previous (refused)
    # demonstration: no case waits for the idle timeout except the one it triggers.
    start = demo.times[:80]

    def refused_after(send, what: str) -> str:
        seen = len(probe.statuses("refused"))
        send()
        wait_for(lambda: len(probe.statuses("refused")) > seen, 10, what)
        time.sleep(0.2)
        assert len(probe.statuses("refused")) == seen + 1, "a demonstration is refused once"
        return probe.statuses("refused")[-1][1]

    with spinning(ros.context, learner, probe.node):
        wait_for(lambda: probe.status.history, 10, "the listening status")
        message = refused_after(
            lambda: publish(start, demo.foot[:80], demo.pelvis[:80], frame="map"),
            "the wrong frame",
        )
        assert message.startswith(
            f"demonstration refused: pose on {FOOT_TOPIC} stamped 1700000000.000 s"
        )
        assert "frame 'map', not 'support_sole'" in message

        nan_pelvis = demo.pelvis.copy()
        nan_pelvis[5] = np.nan
        message = refused_after(
            lambda: publish(start, demo.foot[:80], nan_pelvis[:80]),
            "the NaN pose",
        )
        assert f"pose on {PELVIS_TOPIC} stamped 1700000000.025 s: position is not finite" in message

        # 30 samples of the swing: moving, but far too short; cut when the topics go idle.
        swing = slice(200, 230)
        message = refused_after(
            lambda: publish(start[:30], demo.foot[swing], demo.pelvis[swing]),
            "the too-short demonstration",
        )
        assert message == (
            "demonstration refused: demonstration has 30 samples; at least 60 needed; "
            "no primitive yet"
        )
        assert probe.statuses("refused")[-1][2]["samples"] == "30"

        # The node is still listening: a whole demonstration is learned.
        publish(demo.times, demo.foot, demo.pelvis)
        wait_for(lambda: probe.primitives, 10, "the primitive after the refusals")
        # Times as the stamps carry them (whole nanoseconds).
        stamps = np.array([round(t * 1e9) for t in demo.times])
        heard = ((stamps - stamps[0]) * 1e-9, demo.foot, demo.pelvis)
        assert probe.primitives[0] == primitive_to_yaml(learn_primitive([heard]))


def feed(
    segmenter: StreamSegmenter, times, foot, pelvis, start_ns: int = START_NS, pelvis_first=False
):
    """Pairs in stamp order; the completed demonstrations that came out."""
    done = []
    for t, e, p in zip(times, foot, pelvis, strict=True):
        stamp = start_ns + round(float(t) * 1e9)
        order = (
            [(PELVIS_TOPIC, p), (FOOT_TOPIC, e)]
            if pelvis_first
            else [(FOOT_TOPIC, e), (PELVIS_TOPIC, p)]
        )
        for topic, position in order:
            if (demo := segmenter.add(topic, stamp, np.asarray(position))) is not None:
                done.append(demo)
    return done


def segmenter() -> StreamSegmenter:
    return StreamSegmenter(rest_speed=0.005, rest_duration=0.3, max_duration=30.0)


def test_stream_cut_at_rest_keeps_the_whole_kick():
    demo = make_demonstration("instep")
    # The shipped kicks end 0.05 s after the motion; give this one 0.5 s of rest at the end.
    times = np.arange(len(demo.times) + 100) * 0.005
    foot = np.vstack([demo.foot, np.tile(demo.foot[-1], (100, 1))])
    pelvis = np.vstack([demo.pelvis, np.tile(demo.pelvis[-1], (100, 1))])
    cutter = segmenter()
    (cut,) = feed(cutter, times, foot, pelvis, pelvis_first=True)
    # The last sample that moved (faster than 5 mm/s since the one before) is the pelvis at
    # 2.335 s; the one at 2.335 + 0.3 s ends the kick and starts its tail: 527 samples kept.
    # Motion started at 0.13 s, within rest_duration of the start: nothing leading is trimmed.
    assert len(cut.times) == 527
    np.testing.assert_allclose(cut.times, times[:527], atol=1e-12)
    assert np.array_equal(cut.foot, foot[:527])
    assert np.array_equal(cut.pelvis, pelvis[:527])
    # The rest after it is the cut's tail: dropped quietly at idle.
    assert cutter.buffered == len(times) - 527
    assert cutter.idle() is None
    assert cutter.buffered == 0


def test_stream_of_two_kicks_gives_two_demonstrations():
    instep, quick = make_demonstration("instep"), make_demonstration("quick")
    cutter = segmenter()
    # Each shipped kick rests only 0.05 s at its end: too short to end it by itself.
    assert feed(cutter, instep.times, instep.foot, instep.pelvis) == []
    # The quick kick 0.5 s after the instep kick ended: its first sample ends the instep one.
    (first,) = feed(
        cutter, quick.times, quick.foot, quick.pelvis, start_ns=START_NS + 2_900_000_000
    )
    assert len(first.times) == 481
    second = cutter.idle()
    assert second is not None and len(second.times) == 401
    assert np.array_equal(second.pelvis, quick.pelvis)


def test_stream_restart_ends_the_demonstration():
    demo = make_demonstration("instep")
    cutter = segmenter()
    assert feed(cutter, demo.times, demo.foot, demo.pelvis) == []
    # The player looping (or a new replay): the stamps start over and end the kick at once.
    again = feed(cutter, demo.times[:1], demo.foot[:1], demo.pelvis[:1])
    assert len(again) == 1 and len(again[0].times) == 481


def test_stream_refusals():
    demo = make_demonstration("instep")
    cutter = segmenter()
    with pytest.raises(DemonstrationError, match="frame 'map'"):
        cutter.add(FOOT_TOPIC, START_NS, demo.foot[0], "frame 'map'")
    # The rest of that demonstration is dropped quietly, and the next one is heard after idle.
    assert feed(cutter, demo.times[1:], demo.foot[1:], demo.pelvis[1:]) == []
    assert cutter.idle() is None
    assert feed(cutter, demo.times, demo.foot, demo.pelvis) == []
    assert len(cutter.idle().times) == 481

    still = segmenter()
    feed(still, demo.times[:50], np.tile(demo.foot[0], (50, 1)), np.tile(demo.pelvis[0], (50, 1)))
    with pytest.raises(DemonstrationError, match=r"neither pose ever moved faster than 0\.005 m/s"):
        still.idle()

    unpaired = segmenter()
    for k in range(5):
        unpaired.add(FOOT_TOPIC, START_NS + k * PERIOD_NS, demo.foot[k])
        unpaired.add(PELVIS_TOPIC, START_NS + k * PERIOD_NS + 1, demo.pelvis[k])
    with pytest.raises(DemonstrationError, match="5 foot and 5 pelvis poses arrived but no two"):
        unpaired.idle()

    endless = StreamSegmenter(rest_speed=0.005, rest_duration=0.3, max_duration=1.0)
    swing = np.column_stack([0.05 * np.sin(np.arange(400) * 0.05), np.zeros((400, 2))])
    with pytest.raises(DemonstrationError, match=r"lasted 1\.0 s without 0\.3 s of rest"):
        feed(endless, np.arange(400) * 0.005, swing, np.zeros((400, 3)))


def test_config_file_gives_the_defaults(ros):
    path = CONFIG_DIR / "learner.yaml"
    node = Learner(context=ros.context, cli_args=["--ros-args", "--params-file", str(path)])
    ros.keep(node)
    for name, default in PARAMETERS.defaults().items():
        value = node.get_parameter(name).value
        assert (list(value) if isinstance(default, list) else value) == default, name


def test_node_process_refuses_to_start_with_a_bad_value():
    learner = Path(sys.executable).with_name("learner")
    done = subprocess.run(
        [str(learner), "--ros-args", "-p", "max_demonstrations:=0"],
        capture_output=True,
        text=True,
        timeout=30,
        check=False,
    )
    assert done.returncode == 1
    assert "node 'learner' refuses to start" in done.stderr
    assert "'max_demonstrations'" in done.stderr
