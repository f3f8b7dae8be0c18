"""Baselines a performance-minded engineer would write, each checked against randvib.

Every baseline module computes the same numbers as randvib by an independent route (its own
linear algebra on the model matrices) and is checked equal to randvib to ``rtol = 1e-9``
before it is timed (:func:`baselines.common.check_close`).
"""
