"""The ``saf3r`` command. Each subcommand is a module in :mod:`saf3r_adapters.cli.commands` defining
``NAME``, ``HELP``, ``add_arguments(parser)`` and ``run(args) -> int``."""
from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys

from saf3r_adapters.cli import commands as cli_commands
from saf3r_adapters.core.errors import Saf3rError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="saf3r", description="Head-wise sparse global attention for F3R models.")
    sub = parser.add_subparsers(dest="command", required=True)
    for info in sorted(pkgutil.iter_modules(cli_commands.__path__), key=lambda i: i.name):
        module = importlib.import_module(f"{cli_commands.__name__}.{info.name}")
        command = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_run=module.run)
    return parser


EXIT_BAD_INPUT = 2
EXIT_FAILED = 1
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as shells report a Ctrl-C
EXIT_BROKEN_PIPE = 141  # 128 + SIGPIPE
TRACEBACK_VARIABLE = "SAF3R_TRACEBACK"


def one_line(message: str) -> str:
    """``message`` with its line breaks (PyYAML's, a library's) joined by spaces."""
    return " ".join(part.strip() for part in message.splitlines() if part.strip())


def main(argv: list[str] | None = None) -> int:
    """Run one subcommand. Every way it can end that is not success is one line on stderr: bad input (a
    :class:`Saf3rError`, exit 2), Ctrl-C (exit 130) or an unexpected failure (exit 1; ``SAF3R_TRACEBACK=1`` re-raises
    it with its traceback). Writing commands leave their target as it was in each case (:mod:`.outputs`)."""
    args = build_parser().parse_args(argv)
    prefix = f"saf3r {args.command}"
    args._argv = list(sys.argv[1:] if argv is None else argv)  # for commands that re-launch themselves (run --nproc)
    try:
        return args._run(args)
    except Saf3rError as exc:
        print(f"{prefix}: error: {one_line(str(exc))}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"{prefix}: interrupted (outputs left as they were)", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # stdout closed by the reader (`saf3r inspect p.yaml | head`): not a failure to report
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error when Python flushes it
        return EXIT_BROKEN_PIPE
    except Exception as exc:
        if os.environ.get(TRACEBACK_VARIABLE, "") not in ("", "0"):
            raise
        message = one_line(str(exc)) or "(no message)"
        print(f"{prefix}: failed: {type(exc).__name__}: {message} (set {TRACEBACK_VARIABLE}=1 for the traceback)",
              file=sys.stderr)
        return EXIT_FAILED
