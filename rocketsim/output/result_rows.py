"""The results tables that the console and ``report.html`` show, built from summary dicts.

Both read the numbers from the command's ``summary.json`` content (for ``fly``,
:func:`rocketsim.flight.summary.flight_summary`; for ``monte``,
:func:`rocketsim.monte.statistics.summary_from`; ``deliver`` adds its keys), through the
functions here, so the console, the report and the JSON can never disagree. Every cell
keeps the summary key path it shows and the exact value, so a test (or a script reading the
report) can check one against the other.

Tables are plain data (no rich, no HTML): the CLI renders them with rich, the report with
its template.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from rocketsim.output.units import IMPERIAL, MISSING, SI, is_number, plain_text, quantity_text
from rocketsim.values.mission import Site
from rocketsim.values.stage_roles import is_lone_stage


@dataclass(frozen=True)
class Cell:
    """One shown value: its text, and the summary key path and value it came from."""

    text: str
    key: str = ""
    value: Any = None


@dataclass(frozen=True)
class Row:
    label: str
    cells: tuple[Cell, ...]


@dataclass(frozen=True)
class ResultTable:
    """Column headings (the first is the row labels') and rows."""

    columns: tuple[str, ...]
    rows: tuple[Row, ...]


def site_altitude_known(site: Site) -> bool:
    """Whether the mission says where the pad is (coordinates, or an altitude other than
    the default 0 m), so that an apogee above mean sea level is worth showing."""
    return site.latitude is not None or float(site.altitude) != 0.0


def lookup(summary: Mapping[str, Any], key: str) -> Any:
    """The value at a dotted key path (``stages.upper.apogee.altitude_m``, list items by
    index: ``ellipses.1.semi_major_m``), or None where the path does not exist."""
    node: Any = summary
    for part in key.split("."):
        if isinstance(node, Mapping):
            node = node.get(part)
        elif isinstance(node, (list, tuple)) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return None
        if node is None:
            return None
    return node


def _columns(summary: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(heading, key prefix) per column: the flight, or each stage of a staged one."""
    stages = summary.get("stages")
    if isinstance(stages, Mapping) and stages:
        return [(str(s.get("name", leg)) if isinstance(s, Mapping) else str(leg), f"stages.{leg}.")
                for leg, s in stages.items()]
    return [("flight", "")]


def _table(summary: Mapping[str, Any], specs: list[tuple[str, str, Callable[[Any], str]]],
           first: str = "result") -> ResultTable:
    columns = _columns(summary)
    rows = []
    for label, key, show in specs:
        cells = []
        for _, prefix in columns:
            path = prefix + key
            value = lookup(summary, path)
            cells.append(Cell(show(value), path, value))
        rows.append(Row(label, tuple(cells)))
    return ResultTable((first, *(name for name, _ in columns)), tuple(rows))


def _q(quantity: str, digits: int, units: str, imperial_digits: int | None = None) -> Callable[[Any], str]:
    return lambda v: quantity_text(v, quantity, units, digits, imperial_digits)


def _p(unit: str, digits: int) -> Callable[[Any], str]:
    return lambda v: plain_text(v, unit, digits)


def _pad_above_sea_level(summary: Mapping[str, Any]) -> bool:
    """True when the summary's apogee above mean sea level differs from the one above the
    pad (the pad is not at sea level)."""
    first = _columns(summary)[0][1]
    asl, agl = lookup(summary, first + "apogee.altitude_asl_m"), lookup(summary, first + "apogee.altitude_m")
    return is_number(asl) and is_number(agl) and abs(asl - agl) > 0.005


def motor_text(entry: Mapping[str, Any]) -> str:
    """``2 × AeroTech N2000W, 14 s delay`` from a summary ``motors[]`` entry."""
    name = str(entry.get("designation", ""))
    count = entry.get("count", 1)
    text = f"{count} × {name}" if is_number(count) and count > 1 else name
    if entry.get("plugged"):
        return text + ", plugged"
    delay = entry.get("delay_s")
    return text + (f", {plain_text(delay, 's', 1)} delay" if is_number(delay) else "")


def _motor_rows(summary: Mapping[str, Any]) -> list[Row]:
    """The motors row (each motor with its chosen delay) and the optimum-delay row, one
    cell per column: a stage's own motors, or all of them in a single-stage flight."""
    motors = [(i, m) for i, m in enumerate(summary.get("motors") or []) if isinstance(m, Mapping)]
    if not motors:
        return []
    cells, optimum = [], []
    for name, prefix in _columns(summary):
        own = [(i, m) for i, m in motors if not prefix or m.get("stage") == name]
        cells.append(Cell("; ".join(motor_text(m) for _, m in own) or MISSING, "motors", [m for _, m in own]))
        text = "; ".join(plain_text(m.get("optimum_delay_s"), "s", 1) for _, m in own) or MISSING
        if len(own) == 1:  # one motor: the cell is that entry's number
            i, m = own[0]
            optimum.append(Cell(text, f"motors.{i}.optimum_delay_s", m.get("optimum_delay_s")))
        else:
            optimum.append(Cell(text, "motors", [m.get("optimum_delay_s") for _, m in own]))
    label = "motors" if len(motors) > 1 else "motor"
    return [Row(label, tuple(cells)), Row("optimum delay", tuple(optimum))]


def _lat_lon_text(landing: Any) -> str:
    if not isinstance(landing, Mapping) or not is_number(landing.get("lat_deg")) or not is_number(landing.get("lon_deg")):
        return MISSING
    lat, lon = landing["lat_deg"], landing["lon_deg"]
    return f"{abs(lat):.5f}° {'N' if lat >= 0 else 'S'}, {abs(lon):.5f}° {'E' if lon >= 0 else 'W'}"


def flight_table(summary: Mapping[str, Any], units: str = SI, site_known: bool = True) -> ResultTable:
    """The results of one flight (one column, or one per stage). The apogee above mean sea
    level is shown whenever the pad is not at sea level, and in imperial units whenever
    ``site_known`` (the pad's altitude was given: CAA permissions are in ft AMSL)."""
    staged = len(_columns(summary)) > 1 or bool(summary.get("stages"))
    specs = [
        ("apogee above the pad", "apogee.altitude_m", _q("length", 1, units, 0)),
    ]
    if (units == IMPERIAL and site_known) or _pad_above_sea_level(summary):
        specs.append(("apogee above mean sea level", "apogee.altitude_asl_m", _q("length", 1, units, 0)))
    specs += [
        ("time to apogee", "apogee.time_s", _p("s", 2)),
        ("thrust-to-weight at lift-off", "thrust_to_weight", _p("", 1)),
        ("max speed", "max_speed_mps", _q("speed", 1, units)),
        ("max Mach", "max_mach", _p("", 3)),
        ("max acceleration", "max_acceleration_mps2", _q("acceleration", 1, units)),
        ("rail-exit speed", "rail_exit.speed_mps", _q("speed", 1, units)),
        ("static margin at rail exit", "rail_exit.static_margin_cal", _p("cal", 2)),
        ("static margin at lift-off", "static_margin_cal", _p("cal", 2)),
        ("static margin at burnout", "static_margin_burnout_cal", _p("cal", 2)),
    ]
    if staged:
        specs.append(("static margin flying alone", "static_margin_alone_cal", _p("cal", 2)))
    specs += [
        ("landing distance", "landing.distance_m", _q("length", 1, units, 0)),
        ("landing bearing", "landing.bearing_deg", _p("°", 1)),
    ]
    first = _columns(summary)[0][1]
    if is_number(lookup(summary, first + "landing.lat_deg")):
        specs.append(("landing point", "landing", _lat_lon_text))
    specs += [
        ("landing speed", "landing.speed_mps", _q("speed", 1, units)),
        ("drogue descent rate", "descent_rate_mps.drogue", _q("speed", 1, units)),
        ("main descent rate", "descent_rate_mps.main", _q("speed", 1, units)),
        ("flight time", "landing.time_s", _p("s", 1)),
    ]
    table = _table(summary, specs)
    return ResultTable(table.columns, table.rows + tuple(_motor_rows(summary)))


def _ellipse_text(units: str) -> Callable[[Any], str]:
    def show(e: Any) -> str:
        if not isinstance(e, Mapping) or not is_number(e.get("semi_major_m")):
            return MISSING
        a = quantity_text(e["semi_major_m"], "length", units, 0)
        b = quantity_text(e["semi_minor_m"], "length", units, 0)
        return f"{a} × {b}, major axis toward {plain_text(e.get('orientation_deg'), '°', 0)}"
    return show


def ellipse_label(e: Mapping[str, Any]) -> str:
    """``1σ ellipse (39.3 % of landings)`` from a summary ``ellipses[]`` entry."""
    p = e.get("probability")
    sigma = e.get("sigma")
    pct = f"{100 * p:.1f} %" if is_number(p) else MISSING
    if is_number(p) and abs(p - 0.95) < 1e-9:
        return f"95 % ellipse ({pct} of landings)"
    return f"{sigma:g}σ ellipse ({pct} of landings)" if is_number(sigma) else f"ellipse ({pct})"


def monte_table(summary: Mapping[str, Any], units: str = SI, ellipses: bool = True) -> ResultTable:
    """Apogee spread, landing mean, each ellipse with the probability it holds (unless
    ``ellipses`` is False: the report shows them in a table of their own), the largest
    landing distance and (with a safe area) the fraction landing outside it."""
    specs: list[tuple[str, str, Callable[[Any], str]]] = [
        ("apogee mean", "apogee.mean_m", _q("length", 1, units, 0)),
        ("apogee standard deviation", "apogee.std_m", _q("length", 1, units, 0)),
        ("highest apogee", "apogee.max_m", _q("length", 1, units, 0)),
        ("apogee 5th percentile", "apogee.p5_m", _q("length", 1, units, 0)),
        ("apogee median", "apogee.p50_m", _q("length", 1, units, 0)),
        ("apogee 95th percentile", "apogee.p95_m", _q("length", 1, units, 0)),
        ("landing mean east of the pad", "landing.mean_x_m", _q("length", 1, units, 0)),
        ("landing mean north of the pad", "landing.mean_y_m", _q("length", 1, units, 0)),
        ("largest landing distance", "landing.max_distance_m", _q("length", 1, units, 0)),
    ]
    first = _columns(summary)[0][1]
    for k, e in enumerate((lookup(summary, first + "ellipses") or summary.get("ellipses") or []) if ellipses else []):
        if isinstance(e, Mapping):
            specs.append((ellipse_label(e), f"ellipses.{k}", _ellipse_text(units)))
    found = [lookup(summary, prefix + "exceedance") for _, prefix in _columns(summary)]
    found = [e for e in found if isinstance(e, Mapping)]
    if found:
        area = (found[0].get("area") or {}).get("label") or "the safe area"
        specs.append((f"landings outside {area}", "exceedance", exceedance_text))
    return _table(summary, specs, first="Monte Carlo")


def warning_share_table(summary: Mapping[str, Any]) -> ResultTable:
    """Per warning code, the runs that raised it and their share of every run flown
    (summary ``warning_counts``: ``{code: {runs, share}}``); no rows when no run warned."""
    rows = []
    for code, entry in (summary.get("warning_counts") or {}).items():
        if not isinstance(entry, Mapping):
            continue
        runs, share = entry.get("runs"), entry.get("share")
        rows.append(Row(str(code), (
            Cell(f"{runs:,} of {summary.get('n_runs', 0):,}" if is_number(runs) else MISSING,
                 f"warning_counts.{code}.runs", runs),
            Cell(plain_text(100 * share, "%", 1) if is_number(share) else MISSING, f"warning_counts.{code}.share", share),
        )))
    return ResultTable(("warning in the runs", "runs", "share"), tuple(rows))


#: How the report names each uncertainty of summary.json's ``uncertainty`` (the model's
#: settings: standard deviations unless said otherwise).
UNCERTAINTY_LABELS: dict[str, tuple[str, str]] = {
    "cd_mult": ("drag multiplier (CD mult), σ", ""),
    "cn_mult": ("normal-force slope multiplier (CN mult), σ", ""),
    "cp_mult": ("static-margin arm multiplier (CP mult), σ", ""),
    "cdd_mult": ("main canopy Cd·S multiplier (CDD mult), σ", ""),
    "cdp_mult": ("other canopies' Cd·S multiplier (CDP mult), σ", ""),
    "thrust": ("thrust multiplier, σ (truncated at ±1σ)", ""),
    "declination": ("rail declination, σ (truncated at ±1σ)", "°"),
    "ignition_failure": ("probability an air-started motor fails to light", ""),
    "ejection_failure": ("probability a stage's ejection charge fails", ""),
    "wind_scale": ("wind perturbation scale (× the covariance's)", ""),
    "wind_sd_at_pad_mps": ("wind perturbation σ at the pad, each of east and north", "m/s"),
}


def uncertainty_rows(model: Mapping[str, Any] | None) -> list[tuple[str, str]]:
    """(setting, value) rows of the Monte Carlo's uncertainty model (summary
    ``uncertainty``), in :data:`UNCERTAINTY_LABELS` order; the wind mean as "zero" or its
    15 weights."""
    if not isinstance(model, Mapping):
        return []
    rows = []
    for key, (label, unit) in UNCERTAINTY_LABELS.items():
        if key in model:
            rows.append((label, plain_text(model[key], unit, 3 if key != "declination" else 2)))
    mu = model.get("wind_mu")
    if isinstance(mu, (list, tuple)):
        text = "zero (no mean wind added)" if not any(mu) else ", ".join(f"{float(v):.3g}" for v in mu)
        rows.append(("wind Gaussian-process mean weights (MU)", text))
    return rows


def exceedance_text(e: Any) -> str:
    """``0.6 % (3 of 500; 95 % CI 0.2–1.7 %, Wilson)``."""
    if not isinstance(e, Mapping) or not is_number(e.get("fraction")):
        return MISSING
    lo, hi = (e.get("ci95") or [None, None])[:2]
    ci = f"; 95 % CI {100 * lo:.3g}–{100 * hi:.3g} %, Wilson" if is_number(lo) and is_number(hi) else ""
    return f"{100 * e['fraction']:.3g} % ({e.get('n_outside', 0):,} of {e.get('n_landed', 0):,}{ci})"


def delivery_table(summary: Mapping[str, Any], units: str = SI) -> ResultTable:
    """The rail setting ``deliver`` found, and how close it lands to the target."""
    specs = [
        ("rail declination from vertical", "declination_deg", _p("°", 2)),
        ("rail bearing", "bearing_deg", _p("°", 1)),
        ("target east of the pad", "target.x_m", _q("length", 1, units, 0)),
        ("target north of the pad", "target.y_m", _q("length", 1, units, 0)),
        ("miss distance", "miss_distance_m", _q("length", 1, units, 0)),
        ("flights tried", "iterations", lambda v: str(v) if is_number(v) else MISSING),
    ]
    rows = []
    for label, key, show in specs:
        value = lookup(summary, key)
        rows.append(Row(label, (Cell(show(value), key, value),)))
    return ResultTable(("rail setting", "value"), tuple(rows))


def _len(v: Any, units: str) -> str:
    return quantity_text(v, "length", units, 3, 2)


def _rocket_rows(cfg: Mapping[str, Any], units: str) -> list[tuple[str, str]]:
    """(quantity, text) rows of one configuration's ``configuration_report``."""
    rows = [
        ("length", _len(cfg.get("length_m"), units)),
        ("reference diameter", quantity_text(cfg.get("reference_diameter_m"), "short_length", units, 4, 2)),
    ]
    states = cfg.get("states")
    if states:  # a staged rocket: the states each configuration really flies in
        rows += [
            ("states flown", " / ".join(s["label"] if s["state"] == "liftoff" else
                                        f"{s['label']} {plain_text(s.get('time_s'), 's', 2)}" for s in states)),
            ("mass", " / ".join(quantity_text(s.get("mass_kg"), "mass", units, 3, 2) for s in states)),
            ("CG from the nose tip", " / ".join(_len(s.get("cg_m"), units) for s in states)),
            ("CP from the nose tip", _len(cfg.get("cp_m"), units)),
            ("static margin", " / ".join(plain_text(s.get("static_margin_cal"), "cal", 2) for s in states)),
        ]
    else:
        rows += [
            ("lift-off mass", quantity_text(cfg.get("mass_liftoff_kg"), "mass", units, 3, 2)),
            ("CG from the nose tip, lift-off / burnout",
             f"{_len(cfg.get('cg_liftoff_m'), units)} / {_len(cfg.get('cg_burnout_m'), units)}"),
            ("CP from the nose tip", _len(cfg.get("cp_m"), units)),
            ("static margin, lift-off / burnout",
             f"{plain_text(cfg.get('static_margin_liftoff_cal'), '', 2)} / "
             f"{plain_text(cfg.get('static_margin_burnout_cal'), 'cal', 2)}"),
        ]
    motors = cfg.get("motors") or ([cfg["motor"]] if cfg.get("motor") else [])
    texts = []
    for m in motors:
        text = " ".join(str(m.get(k, "")) for k in ("manufacturer", "code")).strip()
        text += (f": {quantity_text(m.get('total_impulse_ns'), 'impulse', units, 0)}, "
                 f"{plain_text(m.get('burn_time_s'), 's', 2)} burn")
        if is_number(m.get("position_m")):
            text += f", at {_len(m['position_m'], units)}"
        texts.append(text)
    rows.append(("motors" if len(texts) > 1 else "motor", "; ".join(texts) or "none"))
    chutes = [f"{c.get('role', 'canopy')} {quantity_text(c.get('cd_s_m2'), 'area', units, 3, 2)}"
              for c in cfg.get("parachutes") or []]
    rows.append(("canopies, Cd·S", ", ".join(chutes) or "none"))
    return rows


def rocket_table(configurations: Sequence[Mapping[str, Any]], units: str = SI) -> ResultTable:
    """The rocket as ``rocketsim info`` describes it (its ``configuration_report`` dicts):
    length, diameter, lift-off mass, CG, CP, static margin, motors and canopies, a column
    per configuration that flies (the stacks, then each stage); a staged rocket's
    configurations in the states they fly in (``states``: the stack on the rail and at
    burnout, each separated one at separation and at its own burnout), never at a
    "lift-off" it does not make."""
    names = ["rocket" if is_lone_stage(c.get("name")) else str(c.get("name", "")) for c in configurations]
    columns = [dict(_rocket_rows(c, units)) for c in configurations]
    labels = [label for label, _ in _rocket_rows(configurations[0], units)] if configurations else []
    rows = tuple(Row(label, tuple(Cell(col.get(label, MISSING)) for col in columns)) for label in labels)
    return ResultTable(("configuration", *names), rows)


def warning_items(summary: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(code, message) of each of the summary's warnings: docs/outputs.md gives them as
    ``{code, message}``; older summaries as plain strings (code empty)."""
    out = []
    for w in summary.get("warnings") or []:
        if isinstance(w, Mapping):
            out.append((str(w.get("code", "") or ""), str(w.get("message", "") or "")))
        else:
            out.append(("", str(w)))
    return out
