"""The bibliography page, generated from :data:`randvib.references.REFERENCES`, and the
links from every ``[key]`` citation in a docstring to its entry."""

from __future__ import annotations

import re

_CITATION = re.compile(r"\[([A-Za-z][\w]*)\]")


def label(key: str) -> str:
    return f"ref-{key.replace('_', '-')}"


def page() -> str:
    from randvib.references import REFERENCES

    lines = ["Bibliography", "============", "",
             "Every paper and standard randvib cites, generated from",
             ":data:`randvib.references.REFERENCES`. Docstrings cite a work as",
             "\"Author (Year) [key]\"; the key links here.", ""]
    for key, text in sorted(REFERENCES.items()):
        lines += [f".. _{label(key)}:", "", f"``[{key}]``", f"   {text}", ""]
    return "\n".join(lines) + "\n"


def link_citations(app, what, name, obj, options, lines: list[str]) -> None:
    """autodoc hook: ``[sun2013]`` -> a link to the bibliography entry (known keys only;
    doctest lines are left alone)."""
    from randvib.references import REFERENCES

    def repl(match: re.Match) -> str:
        key = match.group(1)
        if key not in REFERENCES:
            return match.group(0)
        return f"[:ref:`{key} <{label(key)}>`]"

    for i, line in enumerate(lines):
        stripped = line.lstrip()
        if stripped.startswith((">>>", "...")) or ("``" in line and _inside_literal(line)):
            continue
        lines[i] = _CITATION.sub(repl, line)


def _inside_literal(line: str) -> bool:
    """True when a bracketed key sits inside a ``literal`` on this line."""
    parts = line.split("``")
    return any(_CITATION.search(p) for p in parts[1::2])
