"""``rocketsim compare``'s work as library calls: compare, (fit), and write the outputs.

:func:`compare_flight` flies the mission, aligns it with the altimeter log at lift-off and
returns a :class:`Comparison`; with ``fit=True`` it also fits the drag
(:mod:`rocketsim.compare.fit`). :func:`comparison_summary` is ``summary.json``;
:func:`write_outputs` writes it, ``compare.png`` and (after a fit) ``<stem>-fitted.toml``
into a folder, atomically. Nothing is printed.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import rocketsim
from rocketsim.output.json_values import json_finite
from rocketsim.compare.curves import SimCurve, measured_speed, simulated_curve
from rocketsim.compare.fit import DragFit, fit_drag, fly_corrected
from rocketsim.compare.metrics import Errors, ascent_residuals, flight_errors
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.summary import flight_summary
from rocketsim.formats import flight_log_events as ev
from rocketsim.formats.flight_log_events import FlightLog
from rocketsim.values.mission import Mission
from rocketsim.atomic import atomic_write_text
from rocketsim.output.figure_file import save_figure

GLITCH_RULE = (f"Hampel identifier: |sample - median of {2 * ev.HAMPEL_HALF_WINDOW + 1} samples| > "
               f"max({ev.HAMPEL_SIGMAS:g} x 1.4826 x MAD of those residuals, {ev.GLITCH_FLOOR_FRACTION:.0%} of the "
               f"altitude span, {ev.GLITCH_FLOOR_M:g} m, the fall 1/2 g (3 dt)^2 over the half window)")


@dataclass(frozen=True, eq=False)
class Comparison:
    """A mission flown against a log: the curves, the errors, the fit (None without)."""

    mission: Mission
    log: FlightLog
    simulated: SimCurve
    errors: Errors
    flight: dict[str, Any]
    fit: DragFit | None = None
    fitted: SimCurve | None = None
    fitted_errors: Errors | None = None


def compare_flight(mission: Mission, log: FlightLog, fit: bool = False) -> Comparison:
    """Fly ``mission`` and compare it with ``log`` (and fit the drag when ``fit``)."""
    result = fly(prepare(mission))
    sim = simulated_curve(result)
    errors = flight_errors(log, sim)
    summary = flight_summary(result)
    if not fit:
        return Comparison(mission, log, sim, errors, summary)
    drag = fit_drag(mission, log, sim)
    fitted = fly_corrected(mission, drag.correction)
    return Comparison(mission, log, sim, errors, summary, drag, fitted, flight_errors(log, fitted))


def _r(x: float | None, digits: int = 3) -> float | None:
    if x is None or not math.isfinite(x):
        return None
    return round(float(x), digits)


def _errors(e: Errors) -> dict[str, Any]:
    return {"apogee_m": _r(e.apogee_error_m, 2), "apogee_pct": _r(e.apogee_error_pct, 3),
            "time_to_apogee_s": _r(e.time_to_apogee_error_s, 3), "rms_ascent_m": _r(e.rms_ascent_m, 2),
            "ascent_samples": e.ascent_samples}


def _log_block(log: FlightLog) -> dict[str, Any]:
    raw = log.raw
    tc, ac = raw.time_column, raw.altitude_column
    return {
        "file": raw.source,
        "columns": list(raw.columns),
        "time_column": {"name": tc.name, "unit": tc.unit, "unit_from": tc.unit_from},
        "altitude_column": {"name": ac.name, "unit": ac.unit, "unit_from": ac.unit_from, "datum": log.datum},
        "header_line": raw.header_line,
        "samples": int(len(raw.time_s)),
        "sample_rate_hz": _r(log.sample_rate_hz, 2),
        "liftoff_at_log_time_s": _r(log.liftoff_time_s, 3),
        "liftoff_from": log.liftoff_from,
        "starts_in_flight": log.starts_in_flight,
        "pad_altitude_m": _r(log.pad_altitude_m, 2),
        "pad_from": log.pad_from,
        "samples_set_aside": int(len(log.glitch_times_s)),
        "set_aside_times_since_liftoff_s": [_r(t, 3) for t in log.glitch_times_s[:50]],
        "glitch_rule": GLITCH_RULE,
        "rows_not_numbers": raw.unparsed_rows,
        "repeated_time_stamps": raw.duplicate_times,
    }


def comparison_summary(c: Comparison, fitted_file: Path | None = None) -> dict[str, Any]:
    """``summary.json`` of a comparison (units in the key names; times since lift-off)."""
    e = c.errors
    doc: dict[str, Any] = {
        "rocketsim_version": rocketsim.__version__,
        "mission": c.mission.name,
        "mission_file": str(c.mission.path) if c.mission.path else None,
        "log": _log_block(c.log),
        "measured": {"apogee_m": _r(e.measured_apogee_m, 2), "time_to_apogee_s": _r(e.measured_time_to_apogee_s, 3)},
        "simulated": {"apogee_m": _r(e.simulated_apogee_m, 2), "time_to_apogee_s": _r(e.simulated_time_to_apogee_s, 3),
                      "max_mach": _r(c.simulated.max_mach(), 3)},
        "errors": _errors(e),
        "fit": None,
        "warnings": list(c.flight.get("warnings", [])),
    }
    if c.fit is not None and c.fitted_errors is not None:
        f, fe = c.fit, c.fitted_errors
        corr = f.correction
        doc["fit"] = {
            "parameter": "cd",
            "model": "Cd x scale x (1 + mach_slope x (Mach - mach_ref))",
            "scale": _r(corr.scale, 5), "scale_sigma": _r(f.sigma_scale, 5),
            "scale_sigma_correlated": _r(f.sigma_scale_correlated, 5),
            "mach_slope": _r(corr.mach_slope, 5) if f.sigma_slope is not None else None,
            "mach_slope_sigma": _r(f.sigma_slope, 5), "mach_slope_sigma_correlated": _r(f.sigma_slope_correlated, 5),
            "mach_ref": _r(corr.mach_ref, 4) if f.sigma_slope is not None else None,
            "max_mach": _r(f.max_mach, 3),
            "rms_ascent_before_m": _r(f.rms_before_m, 2), "rms_ascent_after_m": _r(f.rms_after_m, 2),
            "apogee_m": _r(fe.simulated_apogee_m, 2), "time_to_apogee_s": _r(fe.simulated_time_to_apogee_s, 3),
            "errors": _errors(fe),
            "samples": f.samples, "effective_samples": _r(f.effective_samples, 1), "flights_flown": f.evaluations,
            "fitted_mission": str(fitted_file) if fitted_file is not None else None,
        }
    return doc


def _curve(sim: SimCurve, label: str):
    from rocketsim.output.compare_plot import Curve

    return Curve(sim.time_s, sim.altitude_m, sim.time_s, sim.vz_mps, sim.apogee_m, sim.apogee_time_s, label)


def figure_data(c: Comparison):
    """What compare.png shows (:class:`rocketsim.output.compare_plot.CompareFigureData`)."""
    from rocketsim.output.compare_plot import CompareFigureData, Curve

    log = c.log
    tv, vz = measured_speed(log.time_s, log.altitude_m)
    measured = Curve(log.time_s, log.altitude_m, tv, vz, log.apogee_m, log.apogee_time_s, f"measured ({log.source})")
    residuals = [("simulated", *ascent_residuals(log, c.simulated))]
    fitted = None
    if c.fit is not None and c.fitted is not None:
        corr = c.fit.correction
        fitted = _curve(c.fitted, f"fitted drag × {corr.scale:.3f}")
        residuals.append(("fitted", *ascent_residuals(log, c.fitted)))
    raw = log.raw
    notes = [f"log: {raw.time_column.name!r} (s) and {raw.altitude_column.name!r} ({raw.altitude_column.unit}, "
             f"{log.datum}), {log.sample_rate_hz:.0f} Hz"]
    if len(log.glitch_times_s):
        notes.append(f"{len(log.glitch_times_s)} sample(s) set aside as glitches")
    if log.starts_in_flight:
        notes.append("the log starts in flight: lift-off extrapolated")
    subtitle = f"{Path(str(c.mission.path)).name if c.mission.path else 'mission'} against {log.source}"
    return CompareFigureData(c.mission.name, subtitle, measured, _curve(c.simulated, "simulated"), fitted,
                             log.glitch_times_s, log.glitch_altitudes_m, tuple(residuals), tuple(notes))


def fitted_name(mission: Mission) -> str:
    """``<stem>-fitted.toml`` of the mission file."""
    stem = Path(mission.path).stem if mission.path else "mission"
    return f"{stem}-fitted.toml"


def write_outputs(c: Comparison, folder: Path) -> tuple[dict[str, Any], list[Path]]:
    """Write summary.json, compare.png and (after a fit, when the drag can carry it)
    ``<stem>-fitted.toml`` into ``folder``; returns the summary and the paths written."""
    from rocketsim.compare.fitted_mission import write_fitted_mission
    from rocketsim.output.compare_plot import compare_figure

    folder = Path(folder)
    written: list[Path] = []
    fitted_file = None
    if c.fit is not None:
        f, before, after = c.fit, c.errors, c.fitted_errors
        corr = f.correction
        header = [f"Calibrated by `rocketsim compare --fit cd` against the altimeter log {c.log.source}",
                  f"from {Path(str(c.mission.path)).name}; only the drag (aero.cd / cd_mach / cd_scale) differs, "
                  "and file paths point back to the original files.",
                  f"Drag x {corr.scale:.4f} +/- {f.sigma_scale:.4f} (1 sigma, Jacobian; "
                  f"{f.sigma_scale_correlated:.4f} allowing for correlated residuals)"
                  + (f", Mach slope {corr.mach_slope:+.4f} about Mach {corr.mach_ref:.3f}" if f.sigma_slope is not None
                     else "") + ".",
                  f"RMS altitude error over the ascent {f.rms_before_m:.1f} m before, {f.rms_after_m:.1f} m after; "
                  f"apogee {before.simulated_apogee_m:.1f} -> {after.simulated_apogee_m:.1f} m "
                  f"(measured {before.measured_apogee_m:.1f} m)."]
        fitted_file = write_fitted_mission(c.mission, corr, folder / fitted_name(c.mission), header)
        written.append(fitted_file)
    doc = comparison_summary(c, fitted_file)
    written.append(save_figure(compare_figure(figure_data(c)), folder / "compare.png"))
    written.append(atomic_write_text(folder / "summary.json", json.dumps(json_finite(doc), indent=2, allow_nan=False) + "\n"))
    return doc, written
