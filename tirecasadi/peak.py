"""The peak pressure's derivative by Danskin's theorem (issue 21): the derivative of a maximum is q's
at its maximiser; where it is attained at several points whose derivatives differ, it has none
(tirecasadi/sensitivity.py, the paper's scheme; tirecasadi/belt_sensitivity.py, the weak-form belt)."""
from __future__ import annotations

import numpy as np


def danskin(peak, pts, rows, notes, names):
    """The peak's derivative from q's at its maximisers pts (rows: one per point, a column per
    parameter): the first's, NaN where tied maximisers' derivatives differ (more than 1e-6 of the
    largest: the peak has none there; notes say so); notes also get the points and the peak."""
    rows = np.asarray(rows, float)
    d_peak = rows[0].copy()
    if len(rows) > 1:
        spread = np.max(np.abs(rows - rows[0]), axis=0)
        kink = spread > 1e-6 * np.maximum(np.max(np.abs(rows), axis=0), 1e-300)
        d_peak[kink] = np.nan
        if kink.any():
            notes["peak_pressure"] = (f"the maximum is attained at {len(rows)} points (xi, s) = "
                                      f"{[tuple(round(float(v), 6) for v in u) for u in pts]}, whose derivatives differ in "
                                      f"{[names[k] for k in np.flatnonzero(kink)]}: the peak has no "
                                      "derivative there (NaN)")
    notes["peak_point"] = [tuple(map(float, u)) for u in pts]
    notes["peak_value"] = peak
    return d_peak
