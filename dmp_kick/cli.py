"""The ``dmp-kick`` command line: one entry point, one subcommand per job."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path


class CommandError(Exception):
    """A user-facing failure: printed as one line, exit status 2."""


def _export_model(args: argparse.Namespace) -> int:
    from dmp_kick.model import export_models

    for path in export_models(Path(args.directory)):
        print(path)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dmp-kick",
        description="NAO kick from one demonstration: DMP foot, ZMP pelvis, IK, MuJoCo.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    export = commands.add_parser(
        "export-model", help="write the generated nao.urdf and nao.xml (MJCF scene) into DIR"
    )
    export.add_argument("directory", metavar="DIR")
    export.set_defaults(handler=_export_model)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handler: Callable[[argparse.Namespace], int] = args.handler
    try:
        return handler(args)
    except CommandError as error:
        print(f"dmp-kick {args.command}: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
