"""``atmosphere.png``: the day's profile at a glance (docs/atmosphere.md).

Four panels sharing one vertical axis, altitude in km above mean sea level:

1. wind speed (m/s): horizontal, plus the vertical component when the table has one;
2. the direction the wind blows FROM (degrees true, 0–360, points; calm rows, below
   :data:`CALM_MPS`, have no direction and are left out);
3. temperature (°C, with K on the top axis);
4. density (kg/m³).

The pad is a horizontal line in every panel, the ground below it shaded. The vertical range is the flight-relevant
part of the table: by default from just below the pad (4 % of the range) up to :data:`DEFAULT_TOP_M` ASL, or
to the top of the source's own data when that is lower (``source_top_m``: a weather source
ends at a few km, and the rows above it are the ISA continuation of
``rocketsim.mission.atmosphere``, marked by a dashed line when inside the range), but always
at least :data:`MIN_SPAN_M` above the pad. ``top_m`` overrides it.

The figure is a :class:`matplotlib.figure.Figure` made without pyplot (the library never shows a figure); save it
with :func:`rocketsim.output.figure_file.save_figure`.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MultipleLocator

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.output.plot_style import FONT_SIZE, PAD_COLOUR

#: Default top of the plotted range, m ASL (well above any high-power apogee but the biggest).
DEFAULT_TOP_M = 15_000.0
#: The plotted range reaches at least this far above the pad, m.
MIN_SPAN_M = 1_000.0
#: Below this horizontal speed (m/s) a row has no meaningful direction.
CALM_MPS = 0.05
#: Celsius offset.
ZERO_C_K = 273.15

_COLOURS = {"speed": "tab:blue", "vertical": "tab:purple", "direction": "tab:green",
            "temperature": "tab:red", "density": "tab:brown"}


def plot_range(table: AtmosphereTable, site_altitude: float = 0.0, top_m: float | None = None,
               source_top_m: float | None = None) -> tuple[float, float]:
    """(bottom, top) of the plotted altitude range in m ASL (see the module docstring)."""
    z = np.asarray(table.altitude_m, dtype=float)
    if top_m is None:
        top_m = DEFAULT_TOP_M if source_top_m is None else min(DEFAULT_TOP_M, source_top_m)
        top_m = max(top_m, site_altitude + MIN_SPAN_M)
    top_m = min(top_m, float(z[-1])) if z[-1] > site_altitude else float(z[-1])
    span = max(top_m - site_altitude, 1.0)
    bottom = site_altitude - 0.04 * span
    if top_m <= bottom:
        top_m = bottom + 1.0
    return bottom, top_m


def _window(table: AtmosphereTable, bottom: float, top: float) -> dict[str, np.ndarray]:
    """The table's columns between ``bottom`` and ``top``, with the two ends interpolated in
    (so lines run to the edges and the x-ranges fit the visible data only)."""
    z = np.asarray(table.altitude_m, dtype=float)
    inside = (z >= bottom) & (z <= top)
    zs = np.unique(np.concatenate([[bottom], z[inside], [top]]))
    cols = {
        name: np.interp(zs, z, np.asarray(getattr(table, name), dtype=float))
        for name in ("wind_east_mps", "wind_north_mps", "wind_up_mps", "density_kgm3", "temperature_K")
    }
    cols["altitude_m"] = zs
    cols["is_row"] = np.isin(zs, z[inside])
    return cols


def wind_from_deg(east: np.ndarray, north: np.ndarray) -> np.ndarray:
    """Bearing (degrees true, [0, 360)) the wind blows FROM, given the air's velocity."""
    return np.mod(np.degrees(np.arctan2(-np.asarray(east), -np.asarray(north))), 360.0)


def atmosphere_figure(table: AtmosphereTable, site_altitude: float = 0.0, top_m: float | None = None, *,
                      source_top_m: float | None = None, title: str | None = None) -> Figure:
    """The four-panel profile figure of ``table`` (module docstring). ``site_altitude`` is
    the pad in m ASL; ``top_m`` the top of the plotted range (m ASL, default: see
    :func:`plot_range`); ``source_top_m`` where the source's own data ends; ``title``
    defaults to the table's source."""
    bottom, top = plot_range(table, site_altitude, top_m, source_top_m)
    top = top + 0.02 * (top - bottom)  # a margin, so markers on the top row are not cut in half
    w = _window(table, max(bottom, float(table.altitude_m[0])), min(top, float(table.altitude_m[-1])))
    km = w["altitude_m"] / 1000.0
    speed = np.hypot(w["wind_east_mps"], w["wind_north_mps"])

    fig = Figure(figsize=(12.0, 6.0), layout="constrained")
    axes = fig.subplots(1, 4, sharey=True)
    ax_speed, ax_dir, ax_temp, ax_rho = axes

    ax_speed.plot(speed, km, color=_COLOURS["speed"], lw=1.6, label="horizontal")
    if np.any(np.abs(w["wind_up_mps"]) > 1e-9):
        ax_speed.plot(w["wind_up_mps"], km, color=_COLOURS["vertical"], lw=1.2, ls="--", label="vertical (up +)")
        ax_speed.axvline(0.0, color="0.8", lw=0.8, zorder=0)
        ax_speed.legend(fontsize=FONT_SIZE - 1, loc="best")
    else:
        ax_speed.set_xlim(left=0.0)
    ax_speed.set_xlim(right=max(1.0, float(np.nanmax(speed)) * 1.08))
    ax_speed.set_xlabel("wind speed (m/s)", fontsize=FONT_SIZE)

    windy = (speed >= CALM_MPS) & w["is_row"]  # the table's own rows only, no interpolated ends
    if np.any(windy):
        ax_dir.plot(wind_from_deg(w["wind_east_mps"], w["wind_north_mps"])[windy], km[windy], ls="none",
                    marker="o", ms=3.5, color=_COLOURS["direction"])
    else:
        ax_dir.text(0.5, 0.5, "calm: no wind", transform=ax_dir.transAxes, ha="center", va="center",
                    fontsize=FONT_SIZE, color="0.4")
    ax_dir.set_xlim(-10.0, 370.0)
    ax_dir.set_xticks([0, 90, 180, 270, 360], ["0\nN", "90\nE", "180\nS", "270\nW", "360\nN"])
    ax_dir.xaxis.set_minor_locator(MultipleLocator(45))
    ax_dir.set_xlabel("wind from (° true)", fontsize=FONT_SIZE)

    t_c = w["temperature_K"] - ZERO_C_K
    ax_temp.plot(t_c, km, color=_COLOURS["temperature"], lw=1.6)
    ax_temp.set_xlabel("temperature (°C)", fontsize=FONT_SIZE)
    kelvin = ax_temp.secondary_xaxis("top", functions=(lambda c: c + ZERO_C_K, lambda k: k - ZERO_C_K))
    kelvin.set_xlabel("temperature (K)", fontsize=FONT_SIZE)
    kelvin.tick_params(labelsize=FONT_SIZE - 1)

    ax_rho.plot(w["density_kgm3"], km, color=_COLOURS["density"], lw=1.6)
    ax_rho.set_xlabel("density (kg/m³)", fontsize=FONT_SIZE)

    pad_km = site_altitude / 1000.0
    source_in_range = source_top_m is not None and bottom < source_top_m < top
    for ax in axes:
        ax.grid(True, color="0.9", lw=0.7)
        ax.tick_params(labelsize=FONT_SIZE - 1)
        if bottom <= site_altitude <= top:
            ax.axhline(pad_km, color=PAD_COLOUR, lw=1.0)
            ax.axhspan(bottom / 1000.0, pad_km, color="0.92", zorder=0, lw=0)
        if source_in_range:
            ax.axhline(source_top_m / 1000.0, color="0.45", lw=0.9, ls="--")
    ax_speed.set_ylim(bottom / 1000.0, top / 1000.0)
    ax_speed.set_ylabel("altitude (km above mean sea level)", fontsize=FONT_SIZE)
    if bottom <= site_altitude <= top:
        ax_speed.annotate(f"pad {site_altitude:.0f} m", xy=(0.98, pad_km), xycoords=("axes fraction", "data"),
                          xytext=(0, 3), textcoords="offset points", fontsize=FONT_SIZE - 1, ha="right",
                          va="bottom")
    if source_in_range:
        ax_rho.annotate("source data end; ISA-based above", xy=(0.98, source_top_m / 1000.0),
                        xycoords=("axes fraction", "data"), xytext=(0, -3), textcoords="offset points",
                        fontsize=FONT_SIZE - 1, ha="right", va="top", color="0.3",
                        bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.0})

    east, north, _, _, _ = table.sample(site_altitude)
    pad_speed = float(np.hypot(east, north))
    heading = title if title is not None else (table.source or "atmosphere")
    at_pad = (f"wind at the pad: {pad_speed:.1f} m/s from {float(wind_from_deg(east, north)):.0f}°"
              if pad_speed >= CALM_MPS else "calm at the pad")
    fig.suptitle(f"{heading}\n{at_pad}", fontsize=FONT_SIZE + 1)
    return fig
