"""The bibliography: every cited key exists, every entry is cited, no pointer outside the
repository (the papers are cited themselves, never by file names)."""

import re
from pathlib import Path

import pytest

from randvib.references import REFERENCES, cite

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "randvib").rglob("*.py"))
KEY = re.compile(r"\[([a-z][a-z_]*\d{4}|iso\d+|astm_e\d+|elevendof|chrono)\]")


def _cited() -> dict[str, list[str]]:
    found: dict[str, list[str]] = {}
    for path in SOURCES:
        for key in KEY.findall(path.read_text(encoding="utf-8")):
            found.setdefault(key, []).append(path.name)
    return found


def test_every_cited_key_is_in_the_bibliography():
    unknown = {k: v for k, v in _cited().items() if k not in REFERENCES}
    assert unknown == {}


def test_every_entry_is_cited():
    assert sorted(set(REFERENCES) - set(_cited())) == []


@pytest.mark.parametrize("folder", ["randvib", "tests", "examples", "benchmarks"])
def test_no_pointer_outside_the_repository(folder):
    # (assembled from parts, so that this file does not itself point outside the repository)
    outside = [r"seed 00\d", "seed00", r"\.\./" + "shared", "DESIGN" + r"\.md", "seeds" + "/"]
    bad = re.compile("|".join(outside), re.IGNORECASE)
    hits = [f"{p.relative_to(ROOT)}:{i}" for p in sorted((ROOT / folder).rglob("*"))
            if p.suffix in (".py", ".toml", ".md") and p.name != "test_references.py"
            for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
            if bad.search(line)]
    assert hits == []


def test_cite_names_unknown_keys():
    assert cite("iso2631").startswith("ISO 2631-1:1997")
    with pytest.raises(KeyError, match="unknown reference 'nobody2000'"):
        cite("nobody2000")
