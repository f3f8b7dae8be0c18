"""analyse_profile gathers the road functions' results (each validated in its own test module:
test_iri, test_profile, test_measured_road): it runs them on the profile's own positions (the
irregular-sampling path), which must agree with the regular path to 1e-10 and move with the
chainage; the JSON form carries the numbers."""

import json

import numpy as np
import pytest

import randvib as rv
from randvib.road import (
    ISO8608,
    Isotropic,
    analyse_profile,
    hri,
    iri,
    localized_roughness,
    mri,
    ride_number,
    section_psd,
    synthesize,
)


@pytest.fixture(scope="module")
def two_tracks():
    return synthesize(ISO8608("C", n_min=0.011, n_max=2.83), 430.0, 0.05, rng=11,
                      tracks=(0.8, -0.8), coherence=Isotropic())


@pytest.mark.parametrize("segment", [100.0, 160.9, 50.0])
def test_the_indices_are_those_of_the_road_functions(two_tracks, segment):
    h, dx = two_tracks.heights, two_tracks.dx
    res = analyse_profile(two_tracks, segment, threshold=3.0)
    for j in range(2):
        ref = iri(h[j], dx, segment)
        np.testing.assert_allclose(res.iri[j].iri, ref.iri, rtol=1e-10)
        np.testing.assert_allclose(res.iri[j].start, ref.start, rtol=1e-12)
        scan = localized_roughness(h[j], dx, threshold=3.0)
        assert [e.start for e in res.localized[j].exceedances] == \
            [e.start for e in scan.exceedances]
    np.testing.assert_allclose(res.mri.iri, mri(h[0], h[1], dx, segment).iri, rtol=1e-10)
    np.testing.assert_allclose(res.hri.iri, hri(h[0], h[1], dx, segment).iri, rtol=1e-10)
    np.testing.assert_allclose(res.ride_number.rn, ride_number(h, dx, segment).rn, rtol=1e-10)
    # MRI is the mean of the tracks' IRI, segment by segment
    np.testing.assert_allclose(res.mri.iri, 0.5 * (res.iri[0].iri + res.iri[1].iri),
                               rtol=1e-12)


def test_short_segments_keep_100_m_psd_sections(two_tracks):
    res = analyse_profile(two_tracks, 5.0)
    ref = section_psd(two_tracks.heights[0], two_tracks.dx, 100.0)
    assert [s.start for s in res.sections[0]] == [s.start for s in ref] == [0.0, 100.0, 200.0,
                                                                            300.0]
    np.testing.assert_array_equal(res.sections[0][1].psd, ref[1].psd)
    assert res.sections[0][0].iso.n_band[0] < 0.35


def test_a_profile_shorter_than_a_section_is_one_section():
    prof = synthesize(ISO8608("B", n_min=0.011, n_max=2.83), 60.0, 0.05, rng=5)
    res = analyse_profile(prof, 20.0)
    assert len(res.sections[0]) == 1
    np.testing.assert_array_equal(res.sections[0][0].psd,
                                  section_psd(prof.heights[0], prof.dx)[0].psd)


def test_json_form_round_trips(two_tracks):
    res = analyse_profile(two_tracks, 100.0)
    data = json.loads(json.dumps(res.to_dict(), allow_nan=False))
    assert data["tracks"] == list(res.tracks)
    np.testing.assert_array_equal(data["iri"][res.tracks[0]]["iri_m_per_km"], res.iri[0].iri)
    assert data["hri"]["overall_m_per_km"] == res.hri.overall
    assert [s["iso_class"] for s in data["sections"][res.tracks[1]]] == \
        [s.iso.road_class for s in res.sections[1]]


def test_one_track_has_no_mri():
    prof = synthesize(ISO8608("B", n_min=0.011, n_max=2.83), 250.0, 0.1, rng=2)
    res = analyse_profile(prof, 100.0)
    assert res.mri is None and res.hri is None and len(res.iri) == 1
    assert res.tracks == ("track 1",)


@pytest.mark.parametrize("kwargs,match", [
    (dict(segment_length=0.0), "segment_length"),
    (dict(segment_length=100.0, threshold=-1.0), "threshold"),
    (dict(segment_length=100.0, base_length=float("nan")), "base_length"),
])
def test_bad_arguments_are_named(two_tracks, kwargs, match):
    with pytest.raises(ValueError, match=match):
        analyse_profile(two_tracks, **kwargs)


def test_not_a_profile_is_refused():
    with pytest.raises(TypeError, match="profile"):
        analyse_profile(np.zeros(100))
    assert rv.road.DEFAULT_THRESHOLD == 2.5


def test_positions_are_the_profile_s_own():
    """A profile measured from chainage 1000 m: the same indices, every position shifted."""
    prof = synthesize(ISO8608("C", n_min=0.011, n_max=2.83), 400.0, 0.05, rng=3,
                      tracks=(0.8, -0.8), coherence=Isotropic())
    shifted = rv.road.Profile(prof.x + 1000.0, prof.heights, track_y=prof.track_y)
    a, b = analyse_profile(prof, 100.0, threshold=3.0), analyse_profile(shifted, 100.0,
                                                                        threshold=3.0)
    for sa, sb in [(a.iri[0], b.iri[0]), (a.mri, b.mri), (a.hri, b.hri)]:
        np.testing.assert_allclose(sb.iri, sa.iri, rtol=1e-9)
        np.testing.assert_allclose(sb.start, sa.start + 1000.0, rtol=1e-12)
    np.testing.assert_allclose(b.ride_number.rn, a.ride_number.rn, rtol=1e-9)
    np.testing.assert_allclose(b.ride_number.start, a.ride_number.start + 1000.0)
    np.testing.assert_allclose([e.start for e in b.localized[0].exceedances],
                               [e.start + 1000.0 for e in a.localized[0].exceedances])
    np.testing.assert_allclose([s.start for s in b.sections[0]],
                               [s.start + 1000.0 for s in a.sections[0]], rtol=1e-9)


@pytest.mark.parametrize("kwargs,match", [(dict(section_length=-5.0), "section_length"),
                                          (dict(section_length=float("nan")), "section_length")])
def test_bad_section_length_is_named(two_tracks, kwargs, match):
    with pytest.raises(ValueError, match=match):
        analyse_profile(two_tracks, 100.0, **kwargs)


def test_a_flat_profile_is_refused_with_a_reason():
    flat = rv.road.Profile(np.arange(0.0, 100.0, 0.1), np.zeros(1000))
    with pytest.raises(ValueError, match="flat profile"):
        analyse_profile(flat, 50.0)
