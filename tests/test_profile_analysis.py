"""analyse_profile gathers the road functions' results unchanged (each is validated in its own
test module: test_iri, test_profile, test_measured_road); here: that it is the same numbers,
segment by segment, and that the JSON form carries them."""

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
        np.testing.assert_array_equal(res.iri[j].iri, ref.iri)
        np.testing.assert_array_equal(res.iri[j].start, ref.start)
        scan = localized_roughness(h[j], dx, threshold=3.0)
        assert [e.start for e in res.localized[j].exceedances] == \
            [e.start for e in scan.exceedances]
    np.testing.assert_array_equal(res.mri.iri, mri(h[0], h[1], dx, segment).iri)
    np.testing.assert_array_equal(res.hri.iri, hri(h[0], h[1], dx, segment).iri)
    np.testing.assert_array_equal(res.ride_number.rn, ride_number(h, dx, segment).rn)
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
