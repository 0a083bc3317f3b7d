"""One table of parameter specs per node: declared, validated and guarded in one place.

A node module defines ``PARAMETERS = ParameterTable(node=..., specs=(...), rules=(...))`` and
calls ``PARAMETERS.declare(self)`` in its constructor. That

* declares every parameter with a full ``ParameterDescriptor`` (type, description, range,
  read-only, and the other constraints spelled out in ``additional_constraints``),
* validates the values the node starts with (defaults overridden by ``--params-file`` or ``-p``)
  and raises :class:`ParameterError` naming each bad parameter and the reason, so the node
  refuses to start,
* registers an on-set callback that rejects a bad runtime change with
  ``SetParametersResult(successful=False, reason=...)``, which keeps the old value.

The defaults in ``config/<node>.yaml`` are generated from the table
(``python -m dmp_kick.nodes.parameters``), and :func:`config_problems` (run by the tests for
every file in ``config/``) fails when a file and its table disagree: the specs are the single
source of truth.
"""

from __future__ import annotations

import argparse
import array
import importlib
import json
import math
import pkgutil
import sys
import textwrap
from collections.abc import Callable, Collection, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import yaml
from rcl_interfaces.msg import (
    FloatingPointRange,
    IntegerRange,
    ParameterDescriptor,
    SetParametersResult,
)
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException
from rclpy.node import Node
from rclpy.parameter import Parameter

Scalar = bool | int | float | str
Value = Scalar | list[bool] | list[int] | list[float] | list[str]
T = TypeVar("T")

# The source tree's config folder: the files there are generated from, and checked against,
# the tables (an installed package gets copies under share/dmp_kick/config).
CONFIG_DIR = Path(__file__).resolve().parents[2] / "config"
NODES_PACKAGE = "dmp_kick.nodes"

_SCALAR_TYPES: dict[type, Parameter.Type] = {
    bool: Parameter.Type.BOOL,
    int: Parameter.Type.INTEGER,
    float: Parameter.Type.DOUBLE,
    str: Parameter.Type.STRING,
}
_ARRAY_TYPES: dict[type, Parameter.Type] = {
    bool: Parameter.Type.BOOL_ARRAY,
    int: Parameter.Type.INTEGER_ARRAY,
    float: Parameter.Type.DOUBLE_ARRAY,
    str: Parameter.Type.STRING_ARRAY,
}


class ParameterError(ValueError):
    """A node's parameters are invalid at start-up; the message names each one and why."""

    def __init__(self, node: str, problems: Iterable[str]) -> None:
        self.node = node
        self.problems = list(problems)
        lines = "\n".join(f"  - {p}" for p in self.problems)
        super().__init__(f"node '{node}' refuses to start, invalid parameters:\n{lines}")


@dataclass(frozen=True)
class Validator:
    """A check of one parameter's value: ``predicate(value)`` must be true, else ``reason``."""

    predicate: Callable[[Any], bool]
    reason: str


@dataclass(frozen=True)
class Rule:
    """A check across parameters: ``predicate(*values of names)`` must be true, else ``reason``."""

    names: tuple[str, ...]
    predicate: Callable[..., bool]
    reason: str

    def holds(self, values: Mapping[str, Value]) -> bool:
        return bool(self.predicate(*(values[name] for name in self.names)))


def _topic_names(names: list[str]) -> bool:
    return all(n.startswith("/") for n in names) and len(set(names)) == len(names)


# For a string-array parameter holding topic names, as bags and the graph spell them.
TOPIC_NAMES = Validator(_topic_names, "absolute topic names, each listed once")


@dataclass(frozen=True)
class ParameterSpec:
    """One parameter: its default, what it means and which values it accepts.

    ``range`` is inclusive (as ROS descriptor ranges are) and allowed for int and float
    scalars; use a ``validator`` for strict bounds. ``item_type`` is needed only when the
    default is an empty list, whose element type cannot be inferred.
    """

    name: str
    default: Value
    description: str
    range: tuple[float, float] | None = None
    step: float = 0
    choices: tuple[Scalar, ...] = ()
    validator: Validator | None = None
    read_only: bool = False
    item_type: type | None = None
    ptype: Parameter.Type = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "ptype", self._infer_type())
        if self.range is not None:
            if self.ptype not in (Parameter.Type.INTEGER, Parameter.Type.DOUBLE):
                raise ValueError(f"{self.name}: a range needs an int or float parameter")
            if not self.range[0] <= self.range[1]:
                raise ValueError(f"{self.name}: range {self.range} is empty")
        if problem := self.problem(self.default):
            raise ValueError(f"{self.name}: the default is invalid: {problem}")

    def _infer_type(self) -> Parameter.Type:
        default = self.default
        if isinstance(default, list):
            kinds = {type(v) for v in default}
            if self.item_type is not None:
                kinds.add(self.item_type)
            if len(kinds) != 1 or (kind := kinds.pop()) not in _ARRAY_TYPES:
                raise ValueError(
                    f"{self.name}: a list default needs items of one type of bool/int/float/str"
                    " (give item_type for an empty list)"
                )
            return _ARRAY_TYPES[kind]
        if type(default) not in _SCALAR_TYPES:
            raise ValueError(f"{self.name}: unsupported default type {type(default).__name__}")
        return _SCALAR_TYPES[type(default)]

    @property
    def is_array(self) -> bool:
        return self.ptype in _ARRAY_TYPES.values()

    def problem(self, value: object) -> str | None:
        """Why ``value`` is not acceptable for this parameter, or None if it is."""
        if not _has_type(value, self.ptype):
            return f"expected {self.ptype.name.lower()}, got {value!r}"
        if self.range is not None and isinstance(value, int | float):
            low, high = self.range
            # Edges pass with the closeness tolerance rclpy applies to descriptor ranges.
            at_edge = math.isclose(value, low) or math.isclose(value, high)
            if not (low <= value <= high or at_edge):
                return f"out of range [{low}, {high}]"
        if self.choices and value not in self.choices:
            return f"must be one of {', '.join(map(str, self.choices))}"
        if self.validator is not None and not self.validator.predicate(value):
            return self.validator.reason
        return None

    def constraints(self) -> str:
        """The constraints in words, for the descriptor and the generated YAML."""
        parts = []
        if self.range is not None:
            parts.append(f"range [{self.range[0]}, {self.range[1]}]")
        if self.choices:
            parts.append(f"one of: {', '.join(map(str, self.choices))}")
        if self.validator is not None:
            parts.append(self.validator.reason)
        if self.read_only:
            parts.append("read-only")
        return "; ".join(parts)

    def descriptor(self, rules: Iterable[Rule] = ()) -> ParameterDescriptor:
        descriptor = ParameterDescriptor(
            name=self.name,
            type=self.ptype.value,
            description=self.description,
            additional_constraints="; ".join(
                [c for c in [self.constraints()] if c] + [r.reason for r in rules]
            ),
            read_only=self.read_only,
        )
        if self.range is not None and self.ptype == Parameter.Type.DOUBLE:
            descriptor.floating_point_range = [
                FloatingPointRange(
                    from_value=float(self.range[0]),
                    to_value=float(self.range[1]),
                    step=float(self.step),
                )
            ]
        elif self.range is not None:
            descriptor.integer_range = [
                IntegerRange(
                    from_value=int(self.range[0]), to_value=int(self.range[1]), step=int(self.step)
                )
            ]
        return descriptor


def _has_type(value: object, ptype: Parameter.Type) -> bool:
    # bool is an int in Python but not in ROS, so exact type matches only.
    if isinstance(value, list):
        kind = next((k for k, t in _ARRAY_TYPES.items() if t == ptype), None)
        return kind is not None and all(type(v) is kind for v in value)
    kind = next((k for k, t in _SCALAR_TYPES.items() if t == ptype), None)
    return kind is not None and type(value) is kind


def _plain(value: Any) -> Any:
    # rclpy hands arrays back as array.array or tuples depending on where they came from.
    if isinstance(value, array.array | tuple):
        return list(value)
    return value


@dataclass(frozen=True)
class ParameterTable:
    """All parameters of one node, and the rules that relate them."""

    node: str
    specs: tuple[ParameterSpec, ...]
    rules: tuple[Rule, ...] = ()

    def __post_init__(self) -> None:
        names = [s.name for s in self.specs]
        if duplicates := sorted({n for n in names if names.count(n) > 1}):
            raise ValueError(f"{self.node}: parameters declared twice: {duplicates}")
        for rule in self.rules:
            if unknown := [n for n in rule.names if n not in names]:
                raise ValueError(f"{self.node}: rule '{rule.reason}' names unknown {unknown}")
        if problems := self.problems(self.defaults()):
            raise ValueError(f"{self.node}: the defaults break: {problems}")

    def __getitem__(self, name: str) -> ParameterSpec:
        for spec in self.specs:
            if spec.name == name:
                return spec
        raise KeyError(name)

    def defaults(self) -> dict[str, Value]:
        return {s.name: s.default for s in self.specs}

    def problems(
        self, values: Mapping[str, Value], changed: Collection[str] | None = None
    ) -> list[str]:
        """What is wrong with ``values``: every parameter and rule if ``changed`` is None,
        else only the ``changed`` parameters and the rules that involve them."""
        problems = []
        for spec in self.specs:
            if changed is not None and spec.name not in changed:
                continue
            if (problem := spec.problem(values[spec.name])) is not None:
                problems.append(f"'{spec.name}' = {values[spec.name]!r}: {problem}")
        if problems:
            # A rule over a badly typed value would only add noise (or raise).
            return problems
        for rule in self.rules:
            if changed is not None and not set(rule.names) & set(changed):
                continue
            if not rule.holds(values):
                shown = ", ".join(f"'{n}' = {values[n]!r}" for n in rule.names)
                problems.append(f"{shown}: {rule.reason}")
        return problems

    def declare(self, node: Node) -> NodeParameters:
        """Declare every parameter on ``node``, validate, and guard later changes.

        Raises ParameterError when the values the node starts with are invalid.
        """
        return NodeParameters(node, self)

    def render_yaml(self) -> str:
        """The params file (``<node>: ros__parameters: ...``) holding the defaults."""
        lines = [
            f"# Defaults of node '{self.node}', generated from {NODES_PACKAGE}.{self.node}"
            ".PARAMETERS",
            "# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.",
            f"{self.node}:",
            "  ros__parameters:",
        ]
        for spec in self.specs:
            comment = [spec.description] + ([c] if (c := spec.constraints()) else [])
            for text in comment:
                lines += textwrap.wrap(
                    text,
                    width=100,
                    initial_indent="    # ",
                    subsequent_indent="    #   ",
                    break_on_hyphens=False,
                )
            lines.append(f"    {spec.name}: {_yaml_value(spec.default)}")
        return "\n".join(lines) + "\n"


def _yaml_value(value: Value) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"a params file cannot hold the float {value!r}")
        text = repr(value)
        # YAML 1.1 (PyYAML) reads "1e-05" as a string; "1.0e-05" is a float to every parser.
        if "e" in text and "." not in text:
            mantissa, exponent = text.split("e")
            text = f"{mantissa}.0e{exponent}"
        return text
    # JSON string syntax is YAML double-quoted syntax, and quoting keeps "true" or "1" strings.
    return json.dumps(value)


class NodeParameters:
    """The declared parameters of one node; made by :meth:`ParameterTable.declare`."""

    def __init__(self, node: Node, table: ParameterTable) -> None:
        self._node = node
        self._table = table
        self._names = frozenset(s.name for s in table.specs)
        problems = []
        for spec in table.specs:
            rules = [r for r in table.rules if spec.name in r.names]
            descriptor = spec.descriptor(rules)
            # An empty list cannot carry its element type, so such a parameter is declared by
            # type (an override still applies) and filled in below, before it turns read-only.
            initial = spec.ptype if spec.default == [] else spec.default
            descriptor.read_only = spec.read_only and not spec.is_array
            try:
                node.declare_parameter(spec.name, initial, descriptor)
            except (InvalidParameterTypeException, InvalidParameterValueException) as err:
                problems.append(f"'{spec.name}': {err}")
                continue
            if spec.is_array:
                if node.get_parameter_or(spec.name).type_ == Parameter.Type.NOT_SET:
                    # Both the empty default and a `[]` override (which the ROS YAML parser
                    # turns into "not set") mean an empty list.
                    node.set_parameters([Parameter(spec.name, spec.ptype, [])])
                # A new descriptor object: rclpy keeps (and compares with) the declared one.
                node.set_descriptor(spec.name, spec.descriptor(rules))
        if problems:
            raise ParameterError(node.get_name(), problems)
        if problems := table.problems(self.values()):
            raise ParameterError(node.get_name(), problems)
        node.add_on_set_parameters_callback(self._check_change)

    def __getitem__(self, name: str) -> Value:
        if name not in self._names:
            # Only the table's parameters, so that a typo fails loudly.
            raise KeyError(f"node '{self._table.node}' has no parameter '{name}'")
        # get_parameter_or: a scalar overridden with `[]` is declared but not set, and must
        # come out as None (reported as the wrong type), not raise.
        return _plain(self._node.get_parameter_or(name).value)

    def get(self, name: str, kind: type[T]) -> T:
        """The current value of ``name``, checked to be a ``kind`` (for type checkers)."""
        value = self[name]
        if not isinstance(value, kind):
            raise TypeError(f"parameter '{name}' is {value!r}, not {kind.__name__}")
        return value

    def values(self) -> dict[str, Value]:
        return {spec.name: self[spec.name] for spec in self._table.specs}

    def on_change(self, callback: Callable[[dict[str, Value]], None]) -> None:
        """Call ``callback(changed values)`` after a runtime change was accepted."""

        def forward(parameters: list[Parameter]) -> None:
            changed = {p.name: _plain(p.value) for p in parameters if p.name in self._names}
            if changed:
                callback(changed)

        self._node.add_post_set_parameters_callback(forward)

    def _check_change(self, parameters: list[Parameter]) -> SetParametersResult:
        changed = {p.name: _plain(p.value) for p in parameters if p.name in self._names}
        if not changed:
            return SetParametersResult(successful=True)
        problems = self._table.problems(self.values() | changed, changed=changed.keys())
        if problems:
            reason = "; ".join(problems)
            self._node.get_logger().warning(f"rejected parameter change: {reason}")
            return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True)


def node_tables() -> dict[str, ParameterTable]:
    """The ParameterTable of every node module in dmp_kick.nodes, by node name."""
    package = importlib.import_module(NODES_PACKAGE)
    tables = {}
    for info in pkgutil.iter_modules(package.__path__):
        module = importlib.import_module(f"{NODES_PACKAGE}.{info.name}")
        table = getattr(module, "PARAMETERS", None)
        if isinstance(table, ParameterTable):
            tables[table.node] = table
    return tables


def config_problems(path: Path, table: ParameterTable | None) -> list[str]:
    """How the params file ``path`` disagrees with its node's table (empty when it agrees)."""
    if table is None:
        return [f"{path}: no node module {NODES_PACKAGE}.{path.stem} with a PARAMETERS table"]
    if not path.is_file():
        return [f"{path}: missing; generate it with `python -m dmp_kick.nodes.parameters`"]
    text = path.read_text()
    problems = []
    loaded = yaml.safe_load(text)
    params = loaded.get(table.node, {}).get("ros__parameters") if isinstance(loaded, dict) else None
    if path.stem != table.node or not isinstance(params, dict):
        problems.append(f"{path}: expected `{table.node}: ros__parameters: ...`")
        params = {}
    for name in sorted(params.keys() - table.defaults().keys()):
        problems.append(f"{path}: '{name}' is not a parameter of node '{table.node}'")
    for spec in table.specs:
        if spec.name not in params:
            problems.append(f"{path}: '{spec.name}' is missing")
        elif not (params[spec.name] == spec.default and _has_type(params[spec.name], spec.ptype)):
            problems.append(
                f"{path}: '{spec.name}' is {params[spec.name]!r}, the spec's default is"
                f" {spec.default!r}"
            )
    if not problems and text != table.render_yaml():
        problems.append(f"{path}: not as generated; run `python -m dmp_kick.nodes.parameters`")
    return problems


def main(argv: list[str] | None = None) -> int:
    """Write (or with --check, verify) config/<node>.yaml from the nodes' parameter tables."""
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("nodes", nargs="*", help="only these nodes (default: every node)")
    parser.add_argument("--check", action="store_true", help="only report differences")
    parser.add_argument("--config-dir", type=Path, default=CONFIG_DIR)
    options = parser.parse_args(argv)
    tables = node_tables()
    if unknown := sorted(set(options.nodes) - tables.keys()):
        parser.error(f"no parameter table for {', '.join(unknown)}")
    if options.check:
        paths = {options.config_dir / f"{node}.yaml" for node in options.nodes or tables}
        if not options.nodes:
            paths |= set(options.config_dir.glob("*.yaml"))
        problems = [
            p for path in sorted(paths) for p in config_problems(path, tables.get(path.stem))
        ]
        print("\n".join(problems) or "config files agree with the parameter tables")
        return 1 if problems else 0
    for node in sorted(options.nodes or tables):
        path = options.config_dir / f"{node}.yaml"
        path.write_text(tables[node].render_yaml())
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    # Run as -m this file is __main__, a second copy of the module: the node modules' tables
    # are instances of the importable module's ParameterTable, so use that module's main.
    from dmp_kick.nodes import parameters

    sys.exit(parameters.main())
