"""The CLI and spec reference, generated from ``randvib.cli.main --help`` and from
``randvib/specs/schema.py`` (every table and key: type, unit, default, meaning)."""

from __future__ import annotations

import contextlib
import io
import re


def _help(args: list[str]) -> str:
    from randvib.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
        main([*args, "--help"])
    return out.getvalue().rstrip()


def _literal(text: str) -> list[str]:
    return ["::", ""] + [f"   {line}" if line else "" for line in text.splitlines()] + [""]


def _cell(text: str) -> str:
    text = " ".join(str(text).split())
    text = re.sub(r"(?<!`)`([^`]+)`(?!`)", r"``\1``", text)    # `cmd` is a literal here
    return text.replace("|", r"\|") if text else "–"


def _default(key) -> str:
    if key.default is None:
        return "–"
    return f"``{key.default!r}``"


def commands() -> list[str]:
    """The subcommands, read from the top-level usage line ``{report,sweep,...}``."""
    match = re.search(r"\{([\w,-]+)\}", _help([]))
    return match.group(1).split(",") if match else []


def _table(title: str, keys: dict) -> list[str]:
    lines = [f".. list-table:: ``{title}``" if title else ".. list-table:: top level",
             "   :header-rows: 1", "   :widths: 16 18 12 16 38", "",
             "   * - key", "     - type", "     - unit", "     - default", "     - meaning"]
    for name, key in keys.items():
        lines += [f"   * - ``{name}``", f"     - {_cell(key.type)}",
                  f"     - {_cell(key.unit)}", f"     - {_default(key)}",
                  f"     - {_cell(key.doc)}"]
    return [*lines, ""]


def reference_page() -> str:
    from randvib.specs.schema import DEFAULT_SPEC, SCHEMA

    lines = ["Command line and spec reference", "===============================", "",
             "Generated at build time from the command line's own ``--help`` and from",
             ":data:`randvib.specs.SCHEMA` (``randvib/specs/schema.py``; nothing here is",
             "written twice).", "",
             "The command line", "----------------", ""]
    lines += _literal("$ randvib --help\n" + _help([]))
    for command in commands():
        lines += [f"``randvib {command}``", "~" * (len(command) + 12), ""]
        lines += _literal(f"$ randvib {command} --help\n" + _help([command]))
    lines += ["Spec keys", "---------", "",
              "A spec is a TOML file. Tables are listed by their dotted path; ``road.<model>``",
              "holds the keys of one road model, ``vehicle.bodies`` etc. the keys of each entry",
              "of an array of tables. An unknown key, a key that does not apply to the chosen",
              "model, a wrong type or a bad value is refused with one line naming the file and",
              "the key (exit code 2).", ""]
    for table, keys in SCHEMA.items():
        lines += _table(table, keys)
    lines += ["The default spec", "----------------", "",
              "``randvib report`` without a spec runs this one:", "",
              ".. code-block:: toml", ""]
    lines += [f"   {line}" if line else "" for line in DEFAULT_SPEC.splitlines()] + [""]
    return "\n".join(lines) + "\n"
