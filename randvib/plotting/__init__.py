"""Figures of randvib results, the matplotlib ``*_plot`` pattern: each function takes the
data and ``ax=`` (a new figure when None), labels its axes with units and returns what it
drew (a dict with ``"ax"`` and the artists). The report and the notebooks draw with these.

* spectra: :func:`road_psd_plot`, :func:`frf_plot`, :func:`response_psd_plot`
  (:func:`group_by_unit` puts outputs of one unit on one axes);
* ride: :func:`comfort_plot` (ISO 2631-1 Annex C bands), :func:`speed_plot`,
  :func:`wheel_bars_plot`;
* profiles: :func:`pavement_plot`, :func:`strain_plot`, :func:`profile_plot`; roughness of a
  measured profile: :func:`iri_segments_plot`, :func:`localized_roughness_plot`,
  :func:`section_psd_plot`;
* measured records: the weighted Welch PSD :func:`weighted_psd_plot` and
  :func:`running_rms_plot`.
"""

from .axes import legend_outside, log_axes, new_axes
from .profiles import pavement_plot, profile_plot, strain_plot
from .records import weighted_psd_plot
from .ride import comfort_plot, running_rms_plot, speed_plot, spread, wheel_bars_plot
from .roughness import iri_segments_plot, localized_roughness_plot, section_psd_plot
from .spectra import frf_plot, group_by_unit, response_psd_plot, road_psd_plot
from .units import axis_label, frf_unit, pretty_unit, psd_unit

__all__ = [
    "axis_label",
    "comfort_plot",
    "frf_plot",
    "frf_unit",
    "group_by_unit",
    "iri_segments_plot",
    "legend_outside",
    "localized_roughness_plot",
    "log_axes",
    "new_axes",
    "pavement_plot",
    "pretty_unit",
    "profile_plot",
    "psd_unit",
    "response_psd_plot",
    "road_psd_plot",
    "running_rms_plot",
    "section_psd_plot",
    "speed_plot",
    "spread",
    "strain_plot",
    "weighted_psd_plot",
    "wheel_bars_plot",
]
