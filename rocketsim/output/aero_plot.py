"""aero.png: the build-up's drag coefficient and centre of pressure against Mach.

Two panels sharing the Mach axis: above, Cd at α = 0 coasting (thick) and with the motor
burning (dashed) with the groups it is made of (friction, pressure, base, parasitic; the
fins' share dotted); below, the CP's distance from the nose tip with CNα on the right-hand
axis. Mach 1 is marked. The figure is returned, never shown.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from matplotlib.figure import Figure

from rocketsim.output.plot_style import FONT_SIZE, new_figure, style_axes

#: (column, label, colour, line width, line style) of the drag panel, drawn in this order.
_DRAG_LINES = (
    ("cd_friction", "friction", "tab:blue", 1.2, "-"),
    ("cd_pressure", "pressure", "tab:orange", 1.2, "-"),
    ("cd_base", "base (coasting)", "tab:green", 1.2, "-"),
    ("cd_parasitic", "parasitic", "tab:purple", 1.2, "-"),
    ("cd_fins", "fins' share", "tab:gray", 1.2, ":"),
    ("cd_power_on", "total, motor burning", "black", 1.6, "--"),
    ("cd_power_off", "total, coasting", "black", 2.4, "-"),
)


def aero_figure(curve: Mapping[str, Sequence[float]], title: str, reference_diameter_m: float) -> Figure:
    """The figure of one configuration's ``curve`` (rocketsim.rocket.description.aero_curve)."""
    fig = new_figure((7.5, 7.2))
    top, bottom = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 2], "hspace": 0.08})
    mach = list(curve["mach"])
    for column, label, colour, width, style in _DRAG_LINES:
        top.plot(mach, curve[column], color=colour, linewidth=width, linestyle=style, label=label)
    top.axvline(1.0, color="0.6", linewidth=0.8, linestyle=":", zorder=1)
    style_axes(top, None, "drag coefficient Cd (α = 0)")
    peak = max(max(curve["cd_power_off"]), max(curve["cd_power_on"]))
    top.set_ylim(0.0, 1.45 * peak)  # head room for the legend above the curves
    top.legend(fontsize=FONT_SIZE - 1, ncol=2, loc="upper right", frameon=False, bbox_to_anchor=(1.0, 0.93))
    top.set_title(title, fontsize=FONT_SIZE + 1)
    top.text(0.01, 0.97, f"on the reference area π·({reference_diameter_m * 1000:.1f} mm)²/4; "
             "Reynolds number of sea-level air", transform=top.transAxes, fontsize=FONT_SIZE - 2, color="0.35",
             va="top")

    bottom.plot(mach, curve["xcp_m"], color="tab:red", linewidth=1.8, label="CP from the nose tip")
    bottom.axvline(1.0, color="0.6", linewidth=0.8, linestyle=":", zorder=1)
    style_axes(bottom, "Mach number", "CP from the nose tip (m)")
    right = bottom.twinx()
    right.plot(mach, curve["cna_per_rad"], color="tab:cyan", linewidth=1.2, linestyle="--", label="CNα")
    right.set_ylabel("CNα (1/rad)", fontsize=FONT_SIZE)
    right.tick_params(labelsize=FONT_SIZE)
    right.set_ylim(bottom=0.0)
    lines = bottom.get_lines()[:1] + right.get_lines()
    bottom.legend(lines, [ln.get_label() for ln in lines], fontsize=FONT_SIZE - 1, loc="lower right", frameon=False)
    bottom.set_xlim(min(mach), max(mach))
    return fig
