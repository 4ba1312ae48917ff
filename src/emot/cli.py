"""`emot ...`: a thin command line over the public API."""

from __future__ import annotations

import argparse
import errno
import os
import sys
import warnings
from typing import NoReturn

from emot.commands import evaluate_commands, evolve_commands, export_commands, gep_commands
from emot.errors import EmotError, EmotNote


class _Parser(argparse.ArgumentParser):
    """Bad flags as every other bad input: one line on stderr, exit 2 (argparse's own
    error prints the whole usage block first)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"emot: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="emot", description="Evolve the motion of physically simulated characters "
        "with Gene Expression Programming.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    evolve_commands.add_parsers(sub)
    export_commands.add_parsers(sub)
    evaluate_commands.add_parsers(sub)
    gep_commands.add_parsers(sub)
    return parser


_EXPRESS_VALUE_OPTIONS = {"--head", "--genes", "--link", "--at"}
_FLAGS = {"--json", "-h", "--help"}


def _protect_chromosome(argv: list[str]) -> list[str]:
    """Let `emot gep express -b*ab ...` work: a chromosome may begin with '-'.

    argparse takes such a token for an option, so the first token after `gep express` that is
    neither an option nor an option's value is moved behind `--`.
    """
    if argv[:2] != ["gep", "express"] or "--" in argv:
        return argv
    rest, expects_value = argv[2:], False
    for k, token in enumerate(rest):
        if expects_value:
            expects_value = False
        elif token in _EXPRESS_VALUE_OPTIONS:
            expects_value = True
        elif token.split("=")[0] in _EXPRESS_VALUE_OPTIONS or token in _FLAGS:
            continue
        else:
            return argv[:2] + rest[:k] + rest[k + 1:] + ["--", token]
    return argv


FULL = (errno.ENOSPC, errno.EFBIG, errno.EDQUOT)  # out of space or over a size limit
MESSAGE_LIMIT = 280  # characters: a message names the place, it does not repeat the input


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.filename is not None and exc.strerror:
        text = f"{exc.filename}: {exc.strerror}"
        if exc.errno in FULL:
            text += (" (is the disk full? free some space and run the command again: "
                     "`emot resume RUN` continues a run from its last checkpoint and "
                     "writes what it lacks)")
    else:
        text = " ".join(str(exc).split())
    return text if len(text) <= MESSAGE_LIMIT else text[:MESSAGE_LIMIT - 1] + "…"


def _show(message, category, filename, lineno, file=None, line=None) -> None:
    """Notes (EmotNote) as one line; any other warning as Python shows it."""
    if issubclass(category, EmotNote):
        print(f"emot: note: {message}", file=sys.stderr)
    else:
        print(warnings.formatwarning(message, category, filename, lineno, line),
              file=sys.stderr, end="")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser.parse_args(_protect_chromosome(argv))
    with warnings.catch_warnings():
        warnings.showwarning = _show
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    try:
        return int(args.handler(args) or 0)
    # Bad input (and what the file system refused) is one line and exit 2; any other
    # exception is a bug in emot, so it keeps its traceback (exit 1) to be reported.
    except (EmotError, OSError) as exc:
        if os.environ.get("EMOT_DEBUG"):
            raise
        print(f"emot: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("emot: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
