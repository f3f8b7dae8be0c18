"""``randvib profile``: the numbers of the API, the output folder's safety, one-line errors,
and the page in a real browser."""

import csv
import json
import re

import numpy as np
import pytest
from headless import probe_images, screenshot

from randvib.cli import main
from randvib.road import (
    ISO8608,
    Isotropic,
    analyse_profile,
    read_profile_csv,
    synthesize,
    write_erd,
    write_profile_csv,
)


@pytest.fixture(scope="module")
def profile_file(tmp_path_factory):
    folder = tmp_path_factory.mktemp("profile")
    prof = synthesize(ISO8608("C", n_min=0.011, n_max=2.83), 330.0, 0.05, rng=4,
                      tracks=(0.8, -0.8), coherence=Isotropic())
    path = folder / "road.csv"
    write_profile_csv(path, prof)
    write_erd(folder / "road.erd", prof)
    return path


@pytest.fixture(scope="module")
def report_dir(profile_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("out") / "rep"
    assert main(["profile", str(profile_file), "-o", str(out), "-q"]) == 0
    return out


def exit_code(args):
    """The exit code of ``randvib ARGS`` (argparse's errors exit, the rest return)."""
    try:
        return main(args)
    except SystemExit as exc:
        return exc.code


def test_json_equals_the_api(profile_file, capsys):
    assert main(["profile", str(profile_file), "--segment", "80", "--json"]) == 0
    data = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    api = analyse_profile(read_profile_csv(profile_file), 80.0)
    for j, track in enumerate(api.tracks):
        np.testing.assert_allclose(data["iri"][track]["iri_m_per_km"], api.iri[j].iri,
                                   rtol=1e-15)
    np.testing.assert_allclose(data["hri"]["iri_m_per_km"], api.hri.iri, rtol=1e-15)
    assert data["segment_length_m"] == 80.0


def test_erd_and_csv_give_the_same_indices(profile_file, capsys):
    main(["profile", str(profile_file), "--json"])
    from_csv = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    main(["profile", str(profile_file.with_suffix(".erd")), "--json"])
    from_erd = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    a = np.concatenate([from_csv["iri"][t]["iri_m_per_km"] for t in from_csv["tracks"]])
    b = np.concatenate([from_erd["iri"][t]["iri_m_per_km"] for t in from_erd["tracks"]])
    np.testing.assert_allclose(a, b, rtol=1e-4)       # files store heights rounded


def test_folder_holds_the_files_and_the_csv_is_the_json(report_dir):
    assert sorted(p.name for p in report_dir.iterdir() if not p.name.startswith(".")) == \
        ["iri_segments.csv", "profile.html", "profile.json"]
    data = json.loads((report_dir / "profile.json").read_text())
    rows = list(csv.DictReader(open(report_dir / "iri_segments.csv")))
    first = data["tracks"][0]
    np.testing.assert_array_equal([float(r[f"iri_{first}_m_per_km"]) for r in rows],
                                  data["iri"][first]["iri_m_per_km"])
    html = (report_dir / "profile.html").read_text()
    assert "IRI per 100 m segment" in html and "ISO 8608 class" in html and "<script" not in html


def test_a_folder_randvib_did_not_write_is_refused(profile_file, tmp_path, capsys):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep")
    assert exit_code(["profile", str(profile_file), "-o", str(tmp_path / "mine")]) == 2
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep"
    assert sorted(p.name for p in (tmp_path / "mine").iterdir()) == ["notes.txt"]


@pytest.mark.parametrize("args,match", [
    (["missing.csv"], "FILE: cannot read missing.csv"),
    (["{bad}"], "FILE: .*cannot read 'x' as a number"),
    (["{good}", "--segment", "0"], "--segment: must be a finite number > 0"),
    (["{good}", "--threshold", "nan"], "--threshold"),
    (["{good}", "--template", "t.html"], "--template: only with -o"),
])
def test_bad_input_is_one_line_exit_2(args, match, tmp_path, profile_file, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("distance [m],h [mm]\n0,1\n0.1,x\n")
    args = [a.format(bad=bad, good=profile_file) for a in args]
    assert exit_code(["profile", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert re.search(match, err)


def test_units_missing_from_a_csv_are_given_on_the_command_line(profile_file, tmp_path,
                                                                 capsys):
    """The reader's advice names the CLI option (it used to give only the Python keyword),
    and ``--distance-units`` gives the same numbers as a header that states the unit."""
    text = profile_file.read_text().splitlines()
    bare = tmp_path / "bare.csv"
    bare.write_text("\n".join(["distance,left [mm],right [mm]", *text[1:]]) + "\n")
    assert exit_code(["profile", str(bare), "--json"]) == 2
    assert "(randvib profile: --distance-units m)" in capsys.readouterr().err
    assert main(["profile", str(bare), "--distance-units", "m", "--json"]) == 0
    given = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert main(["profile", str(profile_file), "--json"]) == 0
    stated = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert given["iri"] == stated["iri"]
    assert exit_code(["profile", str(profile_file.with_suffix(".erd")), "--distance-units",
                      "m"]) == 2
    assert "--distance-units: an ERD file states its distance unit" in capsys.readouterr().err


def test_profile_page_renders_in_a_real_browser(report_dir, tmp_path):
    page = report_dir / "profile.html"
    img = screenshot(page, tmp_path / "page.png", tmp_path / "p1", size="1200,2600")
    assert img[..., :3].std() > 0.05
    total, loaded, widths, dom = probe_images(page, tmp_path / "probe.html", tmp_path / "p2")
    assert total == 4 and loaded == 4                  # elevation, IRI, localized, PSD
    assert min(widths) >= 0.9 * 72 * 7.5
    assert "IRI per 100 m segment" in dom
