"""Kick primitives as YAML files (the format of msg_docs/primitive.md)."""

from __future__ import annotations

from pathlib import Path

import yaml

from dmp_kick.core.primitive import KickPrimitive


def primitive_to_yaml(primitive: KickPrimitive) -> str:
    return yaml.safe_dump(primitive.to_dict(), sort_keys=False)


def primitive_from_yaml(text: str, source: str = "<string>") -> KickPrimitive:
    """Parse and validate; ValueError names the source and the problem."""
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise ValueError(f"{source}: not valid YAML ({error})") from error
    try:
        return KickPrimitive.from_dict(data)
    except ValueError as error:
        raise ValueError(f"{source}: {error}") from error


def load_primitive(path: Path) -> KickPrimitive:
    if not path.is_file():
        raise ValueError(f"primitive file {path} does not exist")
    return primitive_from_yaml(path.read_text(encoding="utf-8"), str(path))


def save_primitive(primitive: KickPrimitive, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(primitive_to_yaml(primitive), encoding="utf-8")
    return path
