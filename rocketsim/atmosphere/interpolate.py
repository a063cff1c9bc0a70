"""Interpolation weights shared by the gridded weather readers (UM fields, ERA5).

* :func:`bracket`: the segment of a monotonic axis (either direction) holding a value and
  the fraction along it (bilinear interpolation in x/y or latitude/longitude);
* :func:`time_weights`: (index, weight) pairs for linear interpolation between the
  validity times either side of the launch time, refusing times outside the data;
* :func:`utc_naive`: the launch time as a naive UTC datetime (naive input is UTC).
"""

from __future__ import annotations

from datetime import datetime, timezone

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["bracket", "time_weights", "utc_naive"]


def bracket(axis: ArrayLike, value: float) -> tuple[int, float] | None:
    """(i, w) with value = axis[i] + w·(axis[i+1] − axis[i]), 0 ≤ w ≤ 1, for a strictly
    monotonic axis of at least two finite points (ascending or descending); None when the
    value is outside the axis or the axis is not such an axis."""
    a = np.asarray(axis, dtype=float)
    if a.size < 2 or not np.all(np.isfinite(a)):
        return None
    flip = a[0] > a[-1]
    b = a[::-1] if flip else a
    if not np.all(np.diff(b) > 0) or not b[0] <= value <= b[-1]:
        return None
    i = int(min(max(np.searchsorted(b, value, side="right") - 1, 0), b.size - 2))
    w = (value - b[i]) / (b[i + 1] - b[i])
    if flip:  # index in the original (descending) order
        return a.size - 2 - i, 1.0 - w
    return i, w


def time_weights(times: ArrayLike, target: float, tolerance: float = 0.0) -> list[tuple[int, float]] | None:
    """(index into ``times``, weight) pairs interpolating linearly in time at ``target``.

    ``times`` (any order, same unit as ``target`` and ``tolerance``) need not be evenly
    spaced. One pair of weight 1 when ``target`` is within ``tolerance`` of the time at or
    just before it, or at/after the last time; else the two times either side. None when
    ``target`` is more than ``tolerance`` outside the times.
    """
    t = np.asarray(times, dtype=float)
    order = np.argsort(t, kind="stable")
    s = t[order]
    if target < s[0] - tolerance or target > s[-1] + tolerance:
        return None
    k = int(np.clip(np.searchsorted(s, target, side="right") - 1, 0, s.size - 1))
    if k == s.size - 1 or abs(target - s[k]) <= tolerance:
        return [(int(order[k]), 1.0)]
    w = (target - s[k]) / (s[k + 1] - s[k])
    return [(int(order[k]), 1.0 - w), (int(order[k + 1]), w)]


def utc_naive(time: datetime) -> datetime:
    """``time`` as a naive UTC datetime (naive input is already UTC)."""
    if time.tzinfo is not None:
        time = time.astimezone(timezone.utc).replace(tzinfo=None)
    return time
