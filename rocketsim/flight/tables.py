"""Compiled look-ups into the precomputed tables the dynamics read (numba, ``cache=True``).

All tables are plain float64 arrays whose first column is the abscissa, strictly
increasing; look-ups interpolate linearly and hold the first/last row outside the range
(manual §4: "INTAB1 … held constant outside the table").
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def segment(table: np.ndarray, x: float) -> int:
    """Index i with table[i, 0] <= x < table[i+1, 0]; -1 before the table, n-1 after it."""
    n = table.shape[0]
    if x < table[0, 0]:
        return -1
    if x >= table[n - 1, 0]:
        return n - 1
    # First guess as if the rows were evenly spaced (the atmosphere's 100 m grid is, so
    # this is the row at once there); its neighbours, then bisection, otherwise. The row
    # satisfying the bracket is unique, so the answer is the bisection's.
    g = int((x - table[0, 0]) / (table[n - 1, 0] - table[0, 0]) * (n - 1))
    g = min(max(g, 0), n - 2)
    if table[g, 0] <= x:
        if x < table[g + 1, 0]:
            return g
        if g + 2 <= n - 1 and x < table[g + 2, 0]:
            return g + 1
        lo, hi = g + 1, n - 1
    else:
        if g >= 1 and table[g - 1, 0] <= x:
            return g - 1
        lo, hi = 0, g
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if table[mid, 0] <= x:
            lo = mid
        else:
            hi = mid
    return lo


@njit(cache=True, error_model="numpy")
def atmosphere_at(atmos: np.ndarray, altitude: float) -> tuple:
    """(wind east, north, up, density, temperature) at ``altitude`` from the (n, 6)
    atmosphere table: one search, linear between rows, held outside the table."""
    n = atmos.shape[0]
    i = segment(atmos, altitude)
    if i < 0 or i >= n - 1:
        k = 0 if i < 0 else n - 1
        return atmos[k, 1], atmos[k, 2], atmos[k, 3], atmos[k, 4], atmos[k, 5]
    w = (altitude - atmos[i, 0]) / (atmos[i + 1, 0] - atmos[i, 0])
    return (
        atmos[i, 1] + w * (atmos[i + 1, 1] - atmos[i, 1]),
        atmos[i, 2] + w * (atmos[i + 1, 2] - atmos[i, 2]),
        atmos[i, 3] + w * (atmos[i + 1, 3] - atmos[i, 3]),
        atmos[i, 4] + w * (atmos[i + 1, 4] - atmos[i, 4]),
        atmos[i, 5] + w * (atmos[i + 1, 5] - atmos[i, 5]),
    )


@njit(cache=True, error_model="numpy")
def interp_column(table: np.ndarray, x: float, column: int) -> float:
    """Column ``column`` of ``table`` at ``x`` (linear, held outside)."""
    n = table.shape[0]
    i = segment(table, x)
    if i < 0:
        return table[0, column]
    if i >= n - 1:
        return table[n - 1, column]
    w = (x - table[i, 0]) / (table[i + 1, 0] - table[i, 0])
    return table[i, column] + w * (table[i + 1, column] - table[i, column])


@njit(cache=True, error_model="numpy")
def _bracket(axis: np.ndarray, x: float) -> tuple:
    n = axis.shape[0]
    if x <= axis[0]:
        return 0, 0.0
    if x >= axis[n - 1]:
        return n - 2, 1.0
    # As in ``segment``: the evenly spaced guess (the log10 Re axes are), then bisection.
    g = min(max(int((x - axis[0]) / (axis[n - 1] - axis[0]) * (n - 1)), 0), n - 2)
    if axis[g] <= x < axis[g + 1]:
        return g, (x - axis[g]) / (axis[g + 1] - axis[g])
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if axis[mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, (x - axis[lo]) / (axis[lo + 1] - axis[lo])


@njit(cache=True, error_model="numpy")
def zero_and_alpha(x_axis: np.ndarray, y_axis: np.ndarray, grid: np.ndarray, x: float, y: float) -> tuple:
    """(grid at (x_axis[0], y), grid at (x, y)): the drag table's zero-α and α values at
    one Reynolds number, sharing the Reynolds search (bilinear, clamped at the edges)."""
    if y_axis.shape[0] > 1:
        j, v = _bracket(y_axis, y)
        j1 = j + 1
    else:
        j, v, j1 = 0, 0.0, 0
    first = (1.0 - v) * grid[0, j] + v * grid[0, j1]
    if x_axis.shape[0] == 1:
        return first, first
    i, u = _bracket(x_axis, x)
    at_x = (1.0 - u) * ((1.0 - v) * grid[i, j] + v * grid[i, j1]) + u * ((1.0 - v) * grid[i + 1, j] + v * grid[i + 1, j1])
    return first, at_x


@njit(cache=True, error_model="numpy")
def row_weights(rows: np.ndarray, x: float) -> tuple:
    """(i, u) with x between rows[i, 0] and rows[i + 1, 0] at fraction u, clamped: one
    search shared by every column and plane read at x (the build-up's Mach)."""
    n = rows.shape[0]
    if x <= rows[0, 0]:
        return 0, 0.0
    if x >= rows[n - 1, 0]:
        return n - 2, 1.0
    i = segment(rows, x)
    return i, (x - rows[i, 0]) / (rows[i + 1, 0] - rows[i, 0])


@njit(cache=True, inline="always")
def lerp_row(rows: np.ndarray, i: int, u: float, column: int) -> float:
    """Column ``column`` between rows i and i + 1 at fraction u."""
    return rows[i, column] + u * (rows[i + 1, column] - rows[i, column])


@njit(cache=True, error_model="numpy")
def bilinear_at(cube: np.ndarray, plane: int, i: int, u: float, y_axis: np.ndarray, y: float) -> float:
    """``cube[plane]`` at the x weights (i, u) of :func:`row_weights` and at y (clamped)."""
    j, v = _bracket(y_axis, y)
    g = cube[plane]
    return (1.0 - u) * ((1.0 - v) * g[i, j] + v * g[i, j + 1]) + u * ((1.0 - v) * g[i + 1, j] + v * g[i + 1, j + 1])
