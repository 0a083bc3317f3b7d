"""The shared parameter mechanism: declaration, start-up refusal, runtime guard, config files."""

import pytest
from rcl_interfaces.msg import ParameterType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from ros_helpers import get_remote, ros_context, set_remote, spinning

from dmp_kick.nodes.parameters import (
    CONFIG_DIR,
    ParameterError,
    ParameterSpec,
    ParameterTable,
    Rule,
    Validator,
    config_problems,
    node_tables,
)
from dmp_kick.nodes.parameters import main as parameters_main

TABLE = ParameterTable(
    node="demo",
    specs=(
        ParameterSpec("lower", 0.1, "Lower bound of the band.", range=(0.0, 1.0)),
        ParameterSpec("upper", 0.9, "Upper bound of the band.", range=(0.0, 1.0)),
        ParameterSpec("count", 3, "How many.", range=(1, 10)),
        ParameterSpec("mode", "fast", "How to run.", choices=("fast", "slow")),
        ParameterSpec("gain", 2.0, "Gain.", validator=Validator(lambda g: g > 0, "must be > 0")),
        ParameterSpec("tolerance", 1e-05, "A small float, rendered as 1.0e-05."),
        ParameterSpec("flag_text", "true", "A string that YAML would read as a bool unquoted."),
        ParameterSpec("frame", "base_footprint", "Frame of the output.", read_only=True),
        ParameterSpec("names", [], "Joint names; empty means all.", item_type=str),
        ParameterSpec("excluded", [], "Fixed at start-up.", item_type=str, read_only=True),
        ParameterSpec("weights", [1.0, 2.0], "Weights."),
    ),
    rules=(Rule(("lower", "upper"), lambda low, high: low < high, "lower must be below upper"),),
)


def demo_node(context, *args: str) -> Node:
    return Node("demo", context=context, cli_args=["--ros-args", *args])


@pytest.fixture
def context():
    with ros_context() as context:
        yield context


def test_bad_tables_fail_at_definition():
    ok = ParameterSpec("a", 1.0, "A.")
    with pytest.raises(ValueError, match="declared twice"):
        ParameterTable("n", (ok, ok))
    with pytest.raises(ValueError, match="default is invalid: out of range"):
        ParameterSpec("a", 5.0, "A.", range=(0.0, 1.0))
    with pytest.raises(ValueError, match="needs an int or float"):
        ParameterSpec("a", "x", "A.", range=(0.0, 1.0))
    with pytest.raises(ValueError, match="give item_type for an empty list"):
        ParameterSpec("a", [], "A.")
    with pytest.raises(ValueError, match="names unknown"):
        ParameterTable("n", (ok,), (Rule(("a", "b"), lambda a, b: True, "r"),))
    with pytest.raises(ValueError, match="the defaults break"):
        ParameterTable("n", (ok,), (Rule(("a",), lambda a: a > 2, "a must exceed 2"),))


def test_declared_with_descriptors_and_defaults(context):
    node = demo_node(context)
    params = TABLE.declare(node)
    assert params.values() == TABLE.defaults()
    lower, count, mode, frame, names = node.describe_parameters(
        ["lower", "count", "mode", "frame", "names"]
    )
    assert lower.description == "Lower bound of the band."
    assert (lower.floating_point_range[0].from_value, lower.floating_point_range[0].to_value) == (
        0.0,
        1.0,
    )
    assert "lower must be below upper" in lower.additional_constraints
    assert (count.integer_range[0].from_value, count.integer_range[0].to_value) == (1, 10)
    assert "one of: fast, slow" in mode.additional_constraints
    assert frame.read_only
    assert names.type == ParameterType.PARAMETER_STRING_ARRAY
    assert params.get("names", list) == []
    with pytest.raises(KeyError, match="no parameter 'nmaes'"):
        params["nmaes"]
    with pytest.raises(TypeError, match="not str"):
        params.get("count", str)
    node.destroy_node()


@pytest.mark.parametrize(
    ("args", "fragments"),
    [
        (["-p", "lower:=2.0"], ["'lower'", "out of range"]),
        (["-p", "count:=0"], ["'count'", "out of range"]),
        (["-p", "count:=2.5"], ["'count'", "expecting type 'INTEGER'"]),
        (["-p", "mode:=medium"], ["'mode' = 'medium'", "must be one of fast, slow"]),
        (["-p", "gain:=-1.0"], ["'gain' = -1.0", "must be > 0"]),
        (["-p", "lower:=0.95"], ["'lower' = 0.95, 'upper' = 0.9", "lower must be below upper"]),
        (["-p", "weights:=[1, 2]"], ["'weights'", "expecting type 'DOUBLE_ARRAY'"]),
        (["-p", "mode:=slow", "-p", "gain:=0.0", "-p", "count:=11"], ["'count'"]),
    ],
    ids=["range", "int-range", "type", "choices", "validator", "rule", "array-type", "several"],
)
def test_invalid_start_values_refuse_start(context, args, fragments):
    node = demo_node(context, *args)
    with pytest.raises(ParameterError) as err:
        TABLE.declare(node)
    text = str(err.value)
    assert text.startswith("node 'demo' refuses to start, invalid parameters:")
    for fragment in fragments:
        assert fragment in text
    node.destroy_node()


def test_every_bad_value_is_listed(context):
    node = demo_node(context, "-p", "mode:=medium", "-p", "gain:=0.0")
    with pytest.raises(ParameterError) as err:
        TABLE.declare(node)
    assert len(err.value.problems) == 2
    node.destroy_node()


def test_runtime_changes_are_guarded(context):
    node = demo_node(context)
    params = TABLE.declare(node)
    seen = []
    params.on_change(seen.append)

    def set_one(name, value):
        return node.set_parameters([Parameter(name, value=value)])[0]

    rejected = [
        ("lower", 0.95, "lower must be below upper"),
        ("upper", 1.5, "out of range"),
        ("mode", "medium", "must be one of fast, slow"),
        ("gain", -3.0, "must be > 0"),
        ("frame", "odom", "read-only"),
        ("excluded", ["/x"], "read-only"),
        ("count", 4.0, "Wrong parameter type"),
    ]
    for name, value, reason in rejected:
        result = set_one(name, value)
        assert not result.successful
        assert reason in result.reason
    assert params.values() == TABLE.defaults()
    assert seen == []

    assert set_one("lower", 0.5).successful
    assert params["lower"] == 0.5
    # Both bounds move together: the rule is checked on the proposed values as a whole.
    both = node.set_parameters_atomically(
        [Parameter("lower", value=0.95), Parameter("upper", value=0.99)]
    )
    assert both.successful
    assert node.set_parameters([Parameter("names", Parameter.Type.STRING_ARRAY, ["a"])])[
        0
    ].successful
    assert seen == [{"lower": 0.5}, {"lower": 0.95, "upper": 0.99}, {"names": ["a"]}]
    node.destroy_node()


def test_runtime_rejection_through_the_parameter_service(context):
    node = demo_node(context)
    TABLE.declare(node)
    client_node = Node("demo_client", context=context)
    client = AsyncParameterClient(client_node, "demo")
    with spinning(context, node, client_node):
        result = set_remote(client, "upper", 0.05)
        assert not result.successful
        assert "lower must be below upper" in result.reason
        assert get_remote(client, "upper") == 0.9
        assert set_remote(client, "upper", 0.5).successful
        assert get_remote(client, "upper") == 0.5
    node.destroy_node()
    client_node.destroy_node()


def test_rendered_yaml_loads_through_the_ros_parser(context, tmp_path):
    path = tmp_path / "demo.yaml"
    path.write_text(TABLE.render_yaml())
    assert "tolerance: 1.0e-05" in path.read_text()
    assert config_problems(path, TABLE) == []
    node = demo_node(context, "--params-file", str(path))
    assert TABLE.declare(node).values() == TABLE.defaults()
    node.destroy_node()


def test_every_config_file_matches_its_node():
    tables = node_tables()
    paths = sorted({*CONFIG_DIR.glob("*.yaml")} | {CONFIG_DIR / f"{n}.yaml" for n in tables})
    problems = [p for path in paths for p in config_problems(path, tables.get(path.stem))]
    assert problems == []


@pytest.mark.parametrize("node_name", sorted(node_tables()))
def test_config_file_gives_the_spec_values_to_its_node(context, node_name):
    table = node_tables()[node_name]
    path = CONFIG_DIR / f"{node_name}.yaml"
    node = Node(node_name, context=context, cli_args=["--ros-args", "--params-file", str(path)])
    assert table.declare(node).values() == table.defaults()
    node.destroy_node()


@pytest.mark.parametrize(
    ("edit", "fragment"),
    [
        (("count: 3", "count: 4"), "'count' is 4, the spec's default is 3"),
        (("gain: 2.0", "gain: 2"), "'gain' is 2, the spec's default is 2.0"),
        (('flag_text: "true"', "flag_text: true"), "'flag_text' is True"),
        (('    mode: "fast"\n', ""), "'mode' is missing"),
        (("count: 3", "count: 3\n    speed: 3.0"), "'speed' is not a parameter of node 'demo'"),
        (("# How many.", "# How much."), "not as generated"),
        (("demo:", "dmeo:"), "expected `demo: ros__parameters: ...`"),
    ],
    ids=["value", "type", "quoting", "missing", "extra", "text", "node-name"],
)
def test_config_problems_names_the_disagreement(tmp_path, edit, fragment):
    text = TABLE.render_yaml()
    assert edit[0] in text
    path = tmp_path / "demo.yaml"
    path.write_text(text.replace(*edit, 1))
    problems = config_problems(path, TABLE)
    assert any(fragment in p for p in problems), problems


def test_config_problems_without_a_table_or_a_file(tmp_path):
    path = tmp_path / "ghost.yaml"
    path.write_text("ghost:\n  ros__parameters: {}\n")
    assert "no node module dmp_kick.nodes.ghost" in config_problems(path, None)[0]
    assert "missing; generate it" in config_problems(tmp_path / "demo.yaml", TABLE)[0]


def test_generator_writes_and_checks_config_files(tmp_path):
    assert parameters_main(["--config-dir", str(tmp_path)]) == 0
    assert {p.stem for p in tmp_path.glob("*.yaml")} == set(node_tables())
    assert parameters_main(["--check", "--config-dir", str(tmp_path)]) == 0
    (tmp_path / "stray.yaml").write_text("stray:\n  ros__parameters: {}\n")
    assert parameters_main(["--check", "--config-dir", str(tmp_path)]) == 1
    assert parameters_main(["--check", "--config-dir", str(tmp_path), "player"]) == 0
    (tmp_path / "player.yaml").unlink()
    assert parameters_main(["--config-dir", str(tmp_path), "player"]) == 0
    assert {p.stem for p in tmp_path.glob("*.yaml")} == {*node_tables(), "stray"}
