"""How the command line fails: one line on stderr and exit 2 for bad input (randvib's own
checks), exit 1 with one line for an internal error (a bug; ``RANDVIB_DEBUG=1`` re-raises),
130 when interrupted."""

from __future__ import annotations

import argparse
import os
import re
import sys

from .._atomic import OutputError
from ..specs import SpecError

__all__ = ["INPUT_ERRORS", "PACKAGE_DIR", "Parser", "fail", "internal_error",
           "raised_by_randvib", "raised_in_randvib", "run"]

#: randvib's package folder (frames there are randvib's code).
PACKAGE_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__))) + os.sep

#: Errors that mean "bad input" when randvib raises them: one line, exit code 2.
INPUT_ERRORS = (SpecError, OutputError, ValueError, TypeError, KeyError, OSError, MemoryError)


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit 2)."""

    def error(self, message: str):
        fail(f"{message} (see `{self.prog} --help`)")


def fail(message: str, code: int = 2):
    text = " ".join(str(message).split())
    print(f"randvib: error: {text}", file=sys.stderr)
    sys.exit(code)


def run(args) -> int:
    try:
        return args.func(args)
    except KeyboardInterrupt:
        print("randvib: interrupted", file=sys.stderr)
        return 130
    except INPUT_ERRORS as exc:
        if not raised_by_randvib(exc):
            return internal_error(exc)
        message = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        if isinstance(exc, OSError) and not isinstance(exc, OutputError) and exc.strerror:
            message = f"{exc.filename or ''}: {exc.strerror}".lstrip(": ")
        text = " ".join(str(message).split())
        print(f"randvib: error: {text}", file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: say so in one line, the traceback on request
        return internal_error(exc)


def raised_in_randvib(exc: BaseException) -> bool:
    """Whether the innermost frame of ``exc``'s traceback is randvib's code."""
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    return tb is not None and os.path.abspath(tb.tb_frame.f_code.co_filename).startswith(
        PACKAGE_DIR)


def raised_by_randvib(exc: BaseException) -> bool:
    """Whether randvib's own checks raised ``exc``: the innermost frame is randvib's code
    and, for a ValueError/TypeError/KeyError, the message names the parameter
    (``"name: ..."``, randvib's convention) — not a bug of ours that reached numpy or
    matplotlib."""
    if isinstance(exc, SpecError | OutputError):
        return True
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    if tb is None or not os.path.abspath(tb.tb_frame.f_code.co_filename).startswith(
            PACKAGE_DIR):
        return False
    if isinstance(exc, OSError | MemoryError):
        return True
    message = exc.args[0] if exc.args else ""
    return isinstance(message, str) and re.match(r"^[-\w.\[\]() ]+: ", message) is not None


def internal_error(exc: BaseException) -> int:
    if os.environ.get("RANDVIB_DEBUG"):
        raise exc
    text = " ".join(str(exc).split())
    print(f"randvib: internal error: {type(exc).__name__}: {text} (this is a bug; please "
          "report it — RANDVIB_DEBUG=1 shows the traceback)", file=sys.stderr)
    return 1
