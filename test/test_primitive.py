"""Kick primitive learning (segmentation, averaging, refusals) and its YAML file format."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from dmp_kick.bag.demonstration import read_demonstration_bag
from dmp_kick.core.demonstration import make_demonstration
from dmp_kick.core.primitive import (
    DemonstrationError,
    KickPrimitive,
    LearningOptions,
    learn_primitive,
    segment_kick,
)
from dmp_kick.core.primitive_io import (
    load_primitive,
    primitive_from_yaml,
    primitive_to_yaml,
    save_primitive,
)
from dmp_kick.resources import default_primitive_file, demonstration_bag

OPTIONS = LearningOptions()


@pytest.fixture(scope="module")
def instep():
    demo = make_demonstration("instep")
    return demo.times, demo.foot, demo.pelvis


@pytest.fixture(scope="module")
def quick():
    demo = make_demonstration("quick")
    return demo.times, demo.foot, demo.pelvis


@pytest.fixture(scope="module")
def primitive(instep):
    return learn_primitive([instep])


def rollout_kick(primitive: KickPrimitive, strike_times, retract_times):
    """Foot strike then retraction from the strike's end state, as the planner chains them."""
    strike = primitive.foot_strike.rollout(times=strike_times)
    retract = primitive.foot_retract.rollout(
        times=retract_times, start=strike.position[-1], initial_velocity=strike.velocity[-1]
    )
    return np.vstack([strike.position, retract.position[1:]])


def rms(a, b) -> float:
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


def test_instep_segments_at_the_designed_instants(instep):
    times, foot, pelvis = instep
    seg = segment_kick(times, foot, pelvis, OPTIONS)
    # The pelvis leaves rest at 0.10 s (quintic to 0.60 s over 39.6 mm); its speed passes
    # 5 mm/s at 0.123 s, the 0.125 s sample, minus 0.05 s of padding: 0.075 s. Contact is the
    # middle of the 1.05–1.45 s forward swing; the pelvis is back at rest at 2.35 s, its last
    # moving sample is 2.330 s, plus the padding: 2.380 s.
    assert (seg.start, seg.contact, seg.end) == (15, 250, 476)
    assert times[[seg.start, seg.contact, seg.end]] == pytest.approx([0.075, 1.250, 2.380])


def test_quick_segments_at_the_designed_instants(quick):
    times, foot, pelvis = quick
    seg = segment_kick(times, foot, pelvis, OPTIONS)
    # Pelvis starts at 0.05 s; the forward swing is 0.82–1.15 s; the pelvis rests from 1.95 s.
    assert (seg.start, seg.contact, seg.end) == (5, 197, 396)
    assert times[[seg.start, seg.contact, seg.end]] == pytest.approx([0.025, 0.985, 1.980])


def test_primitive_reproduces_its_demonstration(instep, primitive):
    times, foot, pelvis = instep
    seg = segment_kick(times, foot, pelvis, OPTIONS)
    assert primitive.demonstrations == 1
    assert primitive.contact_time == pytest.approx(1.175)
    assert primitive.duration == pytest.approx(2.305)
    np.testing.assert_allclose(primitive.contact_position, foot[seg.contact], atol=1e-15)
    span = times[seg.start : seg.end + 1] - times[seg.start]
    strike = times[seg.start : seg.contact + 1] - times[seg.start]
    retract = times[seg.contact : seg.end + 1] - times[seg.contact]
    foot_rms = rms(rollout_kick(primitive, strike, retract), foot[seg.start : seg.end + 1])
    pelvis_rms = rms(primitive.pelvis.rollout(times=span).position, pelvis[seg.start : seg.end + 1])
    # Measured 0.044 mm and 0.004 mm.
    assert foot_rms < 1e-4
    assert pelvis_rms < 1e-5


def test_two_mirrored_demonstrations_average_to_the_middle(instep, primitive):
    times, foot, pelvis = instep
    offset = np.array([0.004, -0.003, 0.002])
    # Same timing, opposite offsets: the mean kick is the instep kick itself, sample for sample.
    averaged = learn_primitive(
        [(times, foot + offset, pelvis - offset), (times, foot - offset, pelvis + offset)]
    )
    assert averaged.demonstrations == 2
    assert averaged.contact_time == pytest.approx(primitive.contact_time, abs=1e-12)
    assert averaged.duration == pytest.approx(primitive.duration, abs=1e-12)
    grid = np.arange(204) * 0.005
    for part in ("foot_strike", "foot_retract", "pelvis"):
        mine, reference = getattr(averaged, part), getattr(primitive, part)
        np.testing.assert_allclose(mine.start, reference.start, atol=1e-12)
        np.testing.assert_allclose(mine.goal, reference.goal, atol=1e-12)
        np.testing.assert_allclose(
            mine.rollout(times=grid).position, reference.rollout(times=grid).position, atol=1e-9
        )


def test_two_kicks_average_timing_and_poses(instep, quick):
    averaged = learn_primitive([instep, quick])
    (ti, fi, pi), (tq, fq, pq) = instep, quick
    si, sq = segment_kick(ti, fi, pi, OPTIONS), segment_kick(tq, fq, pq, OPTIONS)
    # Mean segment durations: strikes 1.175 s and 0.960 s, retractions 1.130 s and 0.995 s.
    assert averaged.contact_time == pytest.approx((1.175 + 0.960) / 2)
    assert averaged.foot_retract.duration == pytest.approx((1.130 + 0.995) / 2)
    assert averaged.duration == pytest.approx(2.13)
    # The mean kick passes through the mean of the start, contact and end poses.
    np.testing.assert_allclose(
        averaged.foot_strike.start, (fi[si.start] + fq[sq.start]) / 2, atol=1e-12
    )
    np.testing.assert_allclose(
        averaged.contact_position, (fi[si.contact] + fq[sq.contact]) / 2, atol=1e-12
    )
    np.testing.assert_allclose(
        averaged.foot_retract.goal, (fi[si.end] + fq[sq.end]) / 2, atol=1e-12
    )
    np.testing.assert_allclose(averaged.pelvis.goal, (pi[si.end] + pq[sq.end]) / 2, atol=1e-12)
    assert averaged.demonstrations == 2


def modified(demo, *, times=None, foot=None, pelvis=None):
    t, f, p = (np.array(a, dtype=float) for a in demo)
    return (
        t if times is None else times,
        f if foot is None else foot,
        p if pelvis is None else pelvis,
    )


def early_strike_demo():
    """100 Hz, the forward swing right after the start: the strike gets too few samples.

    The foot first moves at sample 5 (0.05 s), so with the padding the kick starts at sample 0;
    the fastest forward instant is sample 13 (0.13 s): 14 strike samples."""
    times = np.arange(100) * 0.01
    u = np.clip((times - 0.05) / 0.15, 0.0, 1.0)
    x = 0.1 * u**3 * (10 - 15 * u + 6 * u**2)
    back = np.clip((times - 0.2) / 0.6, 0.0, 1.0)
    x -= 0.1 * back**3 * (10 - 15 * back + 6 * back**2)
    foot = np.column_stack([x, np.full(100, -0.1), np.zeros(100)])
    return times, foot, np.tile([0.0, -0.05, 0.225], (100, 1))


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (
            lambda d: tuple(a[:50] for a in d),
            "demonstration has 50 samples; at least 60 needed",
        ),
        (
            lambda d: tuple(np.delete(a, range(100, 150), axis=0) for a in d),
            "demonstration has a gap of 0.255 s after 0.495 s (median step 0.0050 s)",
        ),
        (
            lambda d: modified(d, times=np.where(np.arange(len(d[0])) == 100, 0.495, d[0])),
            "timestamps must increase strictly; sample 100 at 0.495000 s does not follow "
            "0.495000 s",
        ),
        (
            lambda d: modified(d, times=d[0][np.r_[0:100, 101, 100, 102 : len(d[0])]]),
            "timestamps must increase strictly; sample 101 at 0.500000 s does not follow "
            "0.505000 s",
        ),
        (
            lambda d: modified(
                d, foot=np.where(np.arange(len(d[0]))[:, None] == 200, np.nan, d[1])
            ),
            "demonstration contains NaN or infinite values",
        ),
        (
            lambda d: modified(
                d, pelvis=np.where(np.arange(len(d[0]))[:, None] == 7, np.inf, d[2])
            ),
            "demonstration contains NaN or infinite values",
        ),
        (
            lambda d: modified(
                d, foot=np.tile(d[1][0], (len(d[0]), 1)), pelvis=np.tile(d[2][0], (len(d[0]), 1))
            ),
            "demonstration never moves (no kick found)",
        ),
        (
            lambda d: modified(d, foot=d[1] * [0.0, 1.0, 1.0]),
            "the kicking foot never moves forward (no strike found)",
        ),
        (
            lambda d: early_strike_demo(),
            "kick strike has only 14 samples; at least 20 needed",
        ),
        (
            lambda d: (d[0], d[1][:, :2], d[2]),
            "expected times (T,), foot (T,3), pelvis (T,3); got (481,), (481, 2), (481, 3)",
        ),
    ],
    ids=[
        "too-short",
        "gap",
        "duplicated-stamp",
        "reversed-stamps",
        "nan-foot",
        "inf-pelvis",
        "still",
        "never-forward",
        "short-strike",
        "shape",
    ],
)
def test_bad_demonstrations_are_refused_with_the_reason(instep, make, message):
    with pytest.raises(DemonstrationError) as error:
        learn_primitive([make(instep)])
    assert message in str(error.value)


def test_no_demonstration_is_refused():
    with pytest.raises(DemonstrationError, match="no demonstration given"):
        learn_primitive([])


def test_one_bad_demonstration_refuses_the_average(instep):
    with pytest.raises(DemonstrationError, match="at least 60 needed"):
        learn_primitive([instep, tuple(a[:30] for a in instep)])


def assert_same_document(made, shipped, where: str = "") -> None:
    """Equal YAML documents, floats to 1e-9: the fit's least squares ends in other last bits
    on another CPU (an AMD EPYC's weights differed from an Intel Xeon's by up to 2e-10)."""
    if isinstance(made, dict):
        assert isinstance(shipped, dict) and made.keys() == shipped.keys(), where
        for key in made:
            assert_same_document(made[key], shipped[key], f"{where}/{key}")
    elif isinstance(made, list):
        assert isinstance(shipped, list) and len(made) == len(shipped), where
        for index, (a, b) in enumerate(zip(made, shipped, strict=True)):
            assert_same_document(a, b, f"{where}[{index}]")
    elif isinstance(made, float):
        assert made == pytest.approx(shipped, rel=1e-9, abs=1e-9), where
    else:
        assert made == shipped, where


def test_shipped_primitive_is_the_one_learned_from_the_shipped_bag():
    learned = learn_primitive([read_demonstration_bag(demonstration_bag("power"))])
    shipped = yaml.safe_load(default_primitive_file().read_text(encoding="utf-8"))
    assert_same_document(yaml.safe_load(primitive_to_yaml(learned)), shipped)
    with pytest.raises(AssertionError, match="/foot_strike/duration"):
        assert_same_document(
            yaml.safe_load(primitive_to_yaml(learned).replace("duration: 0.88", "duration: 0.89")),
            shipped,
        )


def test_yaml_round_trip_is_exact(instep, quick, tmp_path):
    for primitive in (learn_primitive([instep]), learn_primitive([instep, quick])):
        text = primitive_to_yaml(primitive)
        back = primitive_from_yaml(text)
        assert back.to_dict() == primitive.to_dict()
        assert primitive_to_yaml(back) == text
        grid = np.arange(300) * 0.004
        for part in ("foot_strike", "foot_retract", "pelvis"):
            mine, reference = getattr(back, part), getattr(primitive, part)
            assert np.array_equal(mine.weights, reference.weights)
            assert np.array_equal(
                mine.rollout(times=grid).position, reference.rollout(times=grid).position
            )
        for part in ("foot_strike_orientation", "foot_retract_orientation"):
            mine, reference = getattr(back, part), getattr(primitive, part)
            assert np.array_equal(
                mine.rollout(times=grid).quaternion, reference.rollout(times=grid).quaternion
            )
        path = save_primitive(primitive, tmp_path / f"kick{primitive.demonstrations}.yaml")
        assert load_primitive(path).to_dict() == primitive.to_dict()
    assert list(yaml.safe_load(text)) == [
        "format_version",
        "kind",
        "frame",
        "demonstrations",
        "foot_strike",
        "foot_retract",
        "pelvis",
        "foot_strike_orientation",
        "foot_retract_orientation",
    ]


def edited(primitive: KickPrimitive, change) -> str:
    data = primitive.to_dict()
    change(data)
    return yaml.safe_dump(data, sort_keys=False)


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda p: "foot_strike: [unclosed", "kick.yaml: not valid YAML"),
        (lambda p: "- a\n- b\n", "kick.yaml: a kick primitive must be a mapping, got list"),
        (lambda p: "", "kick.yaml: a kick primitive must be a mapping, got NoneType"),
        (
            lambda p: edited(p, lambda d: d.update(format_version=1)),
            "kick.yaml: kick primitive format_version 1 is not supported (expected 2)",
        ),
        (
            lambda p: edited(p, lambda d: d.pop("format_version")),
            "format_version None is not supported",
        ),
        (
            lambda p: edited(p, lambda d: d.update(kind="dmp_kick/Other")),
            "kick primitive 'kind' is 'dmp_kick/Other', not 'dmp_kick/KickPrimitive'",
        ),
        (
            lambda p: edited(p, lambda d: d.update(frame="base_footprint")),
            "kick primitive 'frame' is 'base_footprint', not 'support_sole'",
        ),
        (
            lambda p: edited(p, lambda d: d.update(demonstration=2)),
            "kick primitive has unknown key(s): demonstration",
        ),
        (lambda p: edited(p, lambda d: d.pop("pelvis")), "kick primitive lacks 'pelvis'"),
        (
            lambda p: edited(p, lambda d: d.update(demonstrations=0)),
            "'demonstrations' must be a positive integer, got 0",
        ),
        (
            lambda p: edited(p, lambda d: d.update(demonstrations=True)),
            "'demonstrations' must be a positive integer, got True",
        ),
        (
            lambda p: edited(
                p, lambda d: d["foot_strike"]["weights"][1].__setitem__(3, float("nan"))
            ),
            "kick primitive 'foot_strike': weights contains non-finite values (NaN or inf)",
        ),
        (
            lambda p: edited(p, lambda d: d["pelvis"]["weights"].pop()),
            "kick primitive 'pelvis': weights must have shape (n_dims, n_bases) = (3, 50), "
            "got (2, 50)",
        ),
        (
            lambda p: edited(p, two_dimensional),
            "kick primitive 'foot_retract' must have 3 dimensions",
        ),
        (
            lambda p: edited(p, lambda d: d["foot_retract"].update(duration=-1.0)),
            "kick primitive 'foot_retract': duration",
        ),
    ],
    ids=[
        "malformed",
        "list",
        "empty",
        "version",
        "no-version",
        "kind",
        "frame",
        "unknown-key",
        "missing-part",
        "zero-demos",
        "bool-demos",
        "nan-weight",
        "weights-shape",
        "dimension",
        "duration",
    ],
)
def test_bad_files_are_refused_with_the_reason(primitive, make, message):
    with pytest.raises(ValueError) as error:
        primitive_from_yaml(make(primitive), "kick.yaml")
    assert message in str(error.value)
    assert str(error.value).startswith("kick.yaml: ")


def two_dimensional(data: dict) -> None:
    part = data["foot_retract"]
    part["n_dims"] = 2
    for key in ("start", "goal", "initial_velocity", "final_velocity", "goal_velocity"):
        if key in part:
            part[key] = part[key][:2]
    part["weights"] = part["weights"][:2]


def test_missing_file_is_named(tmp_path):
    with pytest.raises(ValueError, match=f"primitive file {tmp_path / 'none.yaml'} does not exist"):
        load_primitive(Path(tmp_path / "none.yaml"))
