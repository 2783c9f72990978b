"""The ``saf3r`` command. Each subcommand is a module in :mod:`saf3r_adapters.cli_commands` defining
``NAME``, ``HELP``, ``add_arguments(parser)`` and ``run(args) -> int``."""
from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from . import cli_commands
from .errors import Saf3rError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="saf3r", description="Head-wise sparse global attention for F3R models.")
    sub = parser.add_subparsers(dest="command", required=True)
    for info in sorted(pkgutil.iter_modules(cli_commands.__path__), key=lambda i: i.name):
        module = importlib.import_module(f"{cli_commands.__name__}.{info.name}")
        command = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args._argv = list(sys.argv[1:] if argv is None else argv)  # for commands that re-launch themselves (run --nproc)
    try:
        return args._run(args)
    except Saf3rError as exc:
        print(f"saf3r {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
