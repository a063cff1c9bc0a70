"""``report.html``: one self-contained page for the range-safety officer.

A single HTML file with no scripts and nothing fetched: the figures are embedded as
``data:`` URIs, the style sheet is inline and uses the reader's own sans-serif font, so it
opens offline in any browser and prints on one or two A4 pages (``@media print``). It
shows, in order: the mission's name and its file's SHA-256, the warnings (first, and
prominent), the results table, the Monte Carlo dispersion or the delivery's rail setting
when the command has one, the events, the rocket (length, diameter, lift-off mass, CG, CP,
static margin, motors, canopies of each configuration that flies), the launch settings,
the atmosphere, and the run's figures.

Numbers come from the command's summary dict (the one written to ``summary.json``)
through :mod:`rocketsim.output.result_rows`, so the page and the JSON cannot disagree;
each results cell carries its summary key and exact value as ``data-key`` /
``data-value`` attributes. The rocket's figures are :func:`rocketsim.rocket.description.
configuration_report` (what ``rocketsim info`` shows).

The page is rendered with jinja2 with autoescaping on: a mission name (user text) such as
``<script>…</script>`` appears as text. Pure functions: :func:`report_context` gathers
plain data, :func:`render_report` turns it into HTML; :func:`write_report` writes it
atomically. Nothing is printed.
"""

from __future__ import annotations

import base64
import os
from collections.abc import Iterable, Mapping, Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from rocketsim.filehash import file_sha256
from rocketsim.values.stage_roles import ToolboxRole, is_lone_stage, toolbox_role
from rocketsim.output.result_rows import (
    ResultTable,
    delivery_table,
    ellipse_label,
    flight_table,
    lookup,
    monte_table,
    motor_text,
    rocket_table,
    site_altitude_known,
    uncertainty_rows,
    warning_items,
    warning_share_table,
)
from rocketsim.output.units import IMPERIAL, MISSING, SI, is_number, plain_text, quantity_text

TEMPLATE_DIR = Path(__file__).with_name("templates")
TEMPLATE = "report.html.j2"

#: Caption of each figure file a command writes.
FIGURE_CAPTIONS: dict[str, str] = {
    "flight.png": "Altitude, speed, acceleration and static margin against time",
    "trajectory.png": "Flight path (m east, north and up from the pad)",
    "landing.png": "Landing dispersion and ellipses",
    "apogee.png": "Apogee histogram with the 5, 50 and 95 % marks",
}


def data_uri(data: bytes, mime: str = "image/png") -> str:
    """``data:`` URI of ``data`` (RFC 2397, base64)."""
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def _figure_entries(figures: Iterable[str | os.PathLike[str]]) -> list[dict[str, str]]:
    out = []
    for path in figures:
        p = Path(path)
        if p.is_file():
            out.append({"name": p.name, "caption": FIGURE_CAPTIONS.get(p.name, p.stem.replace("_", " ")),
                        "uri": data_uri(p.read_bytes())})
    return out


def _len(v: Any, units: str) -> str:
    return quantity_text(v, "length", units, 3, 2)


def _launch_rows(mission, summary: Mapping[str, Any], units: str) -> list[tuple[str, str]]:
    launch = mission.launch
    site = launch.site
    dec = summary.get("declination_deg", launch.declination)
    bea = summary.get("bearing_deg", launch.bearing)
    rows = [
        ("rail length", quantity_text(launch.rail_length, "length", units, 2, 1)),
        ("rail declination from vertical", plain_text(dec, "°", 2)),
        ("rail bearing (clockwise from true north)", plain_text(bea, "°", 1)),
    ]
    if site.latitude is not None and site.longitude is not None:
        rows.append(("site", f"{site.latitude:.5f}° N, {site.longitude:.5f}° E"))
    else:
        rows.append(("site", "no latitude and longitude given"))
    rows.append(("pad altitude above mean sea level", quantity_text(site.altitude, "length", units, 1, 0)))
    return rows


def _atmosphere_rows(mission, table_label: str | None) -> list[tuple[str, str]]:
    spec = mission.atmosphere
    rows = [("source", spec.source)]
    if spec.file is not None:
        rows.append(("file", Path(spec.file).name))
    if spec.files:
        files = spec.files.values() if isinstance(spec.files, Mapping) else spec.files
        rows.append(("files", ", ".join(Path(f).name for f in files)))
    rows.append(("time", spec.time.isoformat() if spec.time is not None else "— (not time-dependent)"))
    if spec.wind is not None:
        rows.append(("constant wind added", f"{spec.wind.speed:g} m/s from {spec.wind.from_deg:03.0f}°"))
    if table_label and table_label != spec.source:
        rows.append(("table", table_label))
    return rows


def _events(summary: Mapping[str, Any], units: str) -> list[dict[str, str]]:
    """Event rows (stage, event, time, altitude) from the summary's ``events`` lists. A
    staged summary lists each stage's path, so the stack's events (rail exit, the bottom
    motor's burnout, separation) appear under every stage: they are shown once, as the
    joined stages'."""
    stages = summary.get("stages")
    sources = ([(str(s.get("name", k)), s) for k, s in stages.items() if isinstance(s, Mapping)]
               if isinstance(stages, Mapping) and stages else [("", summary)])
    found: dict[tuple[str, Any], list[str]] = {}
    rows: dict[tuple[str, Any], dict[str, str]] = {}
    for stage, s in sources:
        for e in s.get("events") or []:
            if not isinstance(e, Mapping):
                continue
            key = (str(e.get("event")), e.get("time_s"))
            found.setdefault(key, []).append(stage)
            rows.setdefault(key, {"event": str(e.get("event", "")).replace("_", " "),
                                  "time": plain_text(e.get("time_s"), "s", 2),
                                  "altitude": quantity_text(e.get("altitude_m"), "length", units, 1, 0)})
    out = []
    for key, row in rows.items():
        owners = found[key]
        out.append({**row, "stage": owners[0] if len(owners) == 1 else "stages joined"})
    out.sort(key=lambda r: float(r["time"].split()[0].replace(",", "")) if r["time"] != MISSING else 1e300)
    return out


def _deployments(summary: Mapping[str, Any], units: str) -> list[dict[str, str]]:
    """Rows of the summary's ``deployments`` (docs/outputs.md): device, stage, trigger, and the
    time, altitude and speed at the trigger."""
    rows = []
    for d in summary.get("deployments") or []:
        if isinstance(d, Mapping):
            rows.append({"device": str(d.get("device", "")), "stage": str(d.get("stage", "")),
                         "event": str(d.get("event", "")), "time": plain_text(d.get("time_s"), "s", 2),
                         "altitude": quantity_text(d.get("altitude_m"), "length", units, 1, 0),
                         "airspeed": quantity_text(d.get("airspeed_mps"), "speed", units, 1),
                         "speed": quantity_text(d.get("speed_mps"), "speed", units, 1)})
    return rows


def _motor_line(m: Any) -> str:
    """``AeroTech N2000W (sustainer), 14 s delay, optimum 13.2 s`` from a ``motors[]`` entry."""
    if not isinstance(m, Mapping):
        return str(m)
    stage = m.get("stage")
    text = motor_text(m)
    if stage and not is_lone_stage(stage):
        text = text.replace(str(m.get("designation", "")), f"{m.get('designation', '')} ({stage})", 1)
    optimum = m.get("optimum_delay_s")
    return text + (f", optimum delay {plain_text(optimum, 's', 1)}" if is_number(optimum) else "")


def _ellipse_rows(summary: Mapping[str, Any], units: str) -> list[dict[str, Any]]:
    """One row per landing ellipse (per stage when staged): the probability a 2-D
    Gaussian holds inside it, its semi-axes and the major axis's bearing, each cell with
    its summary key."""
    stages = summary.get("stages")
    sources = ([(str(s.get("name", k)), f"stages.{k}.") for k, s in stages.items() if isinstance(s, Mapping)]
               if isinstance(stages, Mapping) and stages else [("", "")])
    rows = []
    for stage, prefix in sources:
        for k, e in enumerate(lookup(summary, prefix + "ellipses") or []):
            if not isinstance(e, Mapping):
                continue
            key = f"{prefix}ellipses.{k}."

            def cell(name: str, text: str) -> dict[str, str]:
                value = e.get(name)
                return {"text": text, "key": key + name, "value": "" if value is None else repr(value)}

            rows.append({"stage": stage, "label": ellipse_label(e), "cells": [
                cell("probability", plain_text(100 * e["probability"], "%", 1) if is_number(e.get("probability"))
                     else MISSING),
                cell("semi_major_m", quantity_text(e.get("semi_major_m"), "length", units, 0)),
                cell("semi_minor_m", quantity_text(e.get("semi_minor_m"), "length", units, 0)),
                cell("orientation_deg", plain_text(e.get("orientation_deg"), "°", 0)),
            ]})
    return rows


def _table_dict(table: ResultTable) -> dict[str, Any]:
    return {
        "columns": list(table.columns),
        "rows": [{"label": r.label, "cells": [{"text": c.text, "key": c.key,
                                               "value": "" if c.value is None or isinstance(c.value, (dict, list))
                                               else repr(c.value)} for c in r.cells]}
                 for r in table.rows],
    }


def report_context(
    command: str,
    summary: Mapping[str, Any],
    mission,
    configurations: Sequence[Mapping[str, Any]] = (),
    figures: Iterable[str | os.PathLike[str]] = (),
    *,
    units: str = SI,
    extra_warnings: Iterable[str] = (),
    atmosphere_label: str | None = None,
    mission_sha256: str | None = None,
    generated: datetime | None = None,
    version: str | None = None,
) -> dict[str, Any]:
    """Everything the page shows, as plain data.

    ``command`` is ``fly``, ``monte`` or ``deliver``; ``summary`` its summary dict (for
    ``monte``, the Monte Carlo summary; pass the nominal flight's warnings as
    ``extra_warnings``); ``mission`` the loaded :class:`~rocketsim.values.mission.Mission`;
    ``configurations`` the ``configuration_report`` dict of each configuration flown;
    ``figures`` the PNG files to embed, in order. The mission file's SHA-256 is read from
    ``mission.path`` unless given.
    """
    if mission_sha256 is None:  # summary.json's own, so the two cannot disagree
        mission_sha256 = summary.get("mission_sha256") or file_sha256(mission.path)
    if version is None:
        from rocketsim import __version__ as version
    when = (generated or datetime.now(timezone.utc)).astimezone(timezone.utc)
    warnings = [{"code": code, "message": message} for code, message in warning_items(summary)]
    warnings += [{"code": "", "message": str(w)} for w in extra_warnings]
    ctx: dict[str, Any] = {
        "command": command,
        "title": str(summary.get("mission") or mission.name or "rocketsim"),
        "mission_file": Path(mission.path).name if mission.path is not None else "",
        "mission_sha256": mission_sha256 or "",
        "generated": when.strftime("%Y-%m-%d %H:%M UTC"),
        "version": version,
        "units": "SI with imperial units beside them" if units == IMPERIAL else "SI",
        "warnings": warnings,
        "motors": [_motor_line(m) for m in summary.get("motors") or []],
        "tables": [],
        "events": [],
        "deployments": _deployments(summary, units),
        "ellipses": [],
        "uncertainties": [],
        "rocket": _table_dict(rocket_table(configurations, units)) if configurations else {"columns": [], "rows": []},
        "launch": _launch_rows(mission, summary, units),
        "atmosphere": _atmosphere_rows(mission, atmosphere_label),
        # Paths only: the files are read when the page is rendered, so a context can be
        # built while the figures are still being drawn (the CLI's plot helper).
        "figure_files": [str(f) for f in figures],
    }
    site_known = site_altitude_known(mission.launch.site)
    if command == "monte":
        failed = summary.get("n_failed", 0)
        ctx["subtitle"] = (f"Monte Carlo: {summary.get('n_runs', 0):,} runs, {failed:,} failed, "
                           f"seed {summary.get('seed', MISSING)}")
        ctx["tables"].append({"title": "Dispersion", "table": _table_dict(monte_table(summary, units, ellipses=False))})
        ctx["ellipses"] = _ellipse_rows(summary, units)
        shares = warning_share_table(summary)
        if shares.rows:
            ctx["tables"].append({"title": "Warnings in the runs", "table": _table_dict(shares)})
            # The box above lists the nominal run's warnings; how often each code was raised
            # over all the runs belongs there too, or a nominal run without warnings would
            # read "No warnings" while a quarter of the runs deploy too fast.
            for row in shares.rows:
                runs, share = row.cells[0].text, row.cells[1].text
                ctx["warnings"].append({"code": row.label, "message": f"raised in {runs} runs ({share})"})
        ctx["uncertainties"] = uncertainty_rows(summary.get("uncertainty"))
        exceed = lookup(summary, "exceedance")
        if isinstance(exceed, Mapping):
            ctx["safe_area"] = str((exceed.get("area") or {}).get("label", ""))
        if failed:
            ctx["warnings"].append({"code": "failed_runs",
                                    "message": f"{failed:,} of {summary.get('n_runs', 0):,} runs failed "
                                               f"(see summary.json 'failures')"})
    else:
        ctx["subtitle"] = "flight" if command == "fly" else "delivery: the rail setting that lands on the target"
        if command == "deliver":
            ctx["tables"].append({"title": "Rail setting", "table": _table_dict(delivery_table(summary, units))})
        ctx["tables"].append({"title": "Results", "table": _table_dict(flight_table(summary, units, site_known))})
        # Deployments have their own table (device, trigger, speed): the events keep the rest.
        ctx["events"] = [e for e in _events(summary, units)
                         if not (ctx["deployments"] and e["event"].endswith(" deploy"))]
        if summary.get("abort"):
            ctx["warnings"].insert(0, {"code": "aborted", "message": f"the flight did not finish: {summary['abort']}"})
    return ctx


#: Stands where a figure's data URI goes in a page rendered ahead of its figures.
_SLOT = "rocketsim-figure-slot-{}"


def _template_cache(jinja2):
    """jinja2's on-disk cache of the compiled template, in the templates' ``__pycache__``
    as Python keeps its own bytecode (compiling the template costs a ``fly`` about 70 ms;
    loading it, a millisecond). jinja2 keys it by the template's source, so an edited
    template is compiled afresh. None (compile each time) where that folder cannot be
    written."""
    folder = TEMPLATE_DIR / "__pycache__"
    try:
        folder.mkdir(exist_ok=True)
    except OSError:
        return None
    return jinja2.FileSystemBytecodeCache(str(folder)) if os.access(folder, os.W_OK) else None


def render_report(context: Mapping[str, Any], placeholders: bool = False) -> str:
    """The HTML page of a :func:`report_context` (jinja2, autoescaping on). The figure
    files it lists are read now and embedded (a missing one is left out), or, with
    ``placeholders``, not read: each gets a slot that :func:`embed_figures` fills later (the
    page can then be rendered while the figures are still being drawn)."""
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATE_DIR)), autoescape=True,
                             undefined=jinja2.StrictUndefined, trim_blocks=True, lstrip_blocks=True,
                             bytecode_cache=_template_cache(jinja2))
    page = {k: v for k, v in context.items() if k != "figure_files"}
    files = context.get("figure_files", ())
    if placeholders:
        page["figures"] = [{"name": Path(f).name, "caption": FIGURE_CAPTIONS.get(Path(f).name, Path(f).stem),
                            "uri": _SLOT.format(i)} for i, f in enumerate(files)]
    else:
        page["figures"] = _figure_entries(files)
    # The first figure spans the page; the others share a row (two or three across).
    page["figure_columns"] = min(3, max(2, len(page["figures"]) - 1))
    return env.get_template(TEMPLATE).render(**page)


def embed_figures(page: str, figure_files: Iterable[str | os.PathLike[str]]) -> str:
    """Fill the slots of a page rendered with ``placeholders``: each file's bytes as a
    ``data:`` URI (a file that is missing leaves an empty image)."""
    for i, f in enumerate(figure_files):
        p = Path(f)
        uri = data_uri(p.read_bytes()) if p.is_file() else "data:image/png;base64,"
        page = page.replace(_SLOT.format(i), uri, 1)
    return page


def write_report(path: str | os.PathLike[str], context: Mapping[str, Any], page: str | None = None) -> Path:
    """Write the page of ``context`` to ``path`` atomically; ``page``: one rendered ahead
    with placeholders, whose figures are embedded now."""
    from rocketsim.atomic import atomic_write_text

    html = render_report(context) if page is None else embed_figures(page, context.get("figure_files", ()))
    return atomic_write_text(path, html)


def configuration_reports(result) -> list[dict[str, Any]]:
    """``configuration_report`` of each configuration a FlightResult flew (each once,
    in flight order); a staged flight's in the states each flew in, timed by the flight
    itself (the stack from the rail to its separation, each separated one from the start of
    its own leg)."""
    from rocketsim.rocket.description import configuration_report

    spans = _flown_spans(result) if result.is_staged else {}
    seen: set[int] = set()
    out = []
    for leg in result.legs:
        if id(leg.config) in seen:
            continue
        seen.add(id(leg.config))
        report = configuration_report(leg.config, spans.get(id(leg)))
        if toolbox_role(leg.name) is ToolboxRole.JOINED:
            report = {**report, "name": "stages joined (at lift-off)"}
        out.append(report)
    return out


def _flown_spans(result) -> dict[int, Any]:
    """The flown :class:`~rocketsim.rocket.flown_states.FlightSpan` of each leg (by id): its
    first and last flight times; a stack's end names its bottom stage (the lowest stage
    whose own leg follows it)."""
    from rocketsim.rocket.flown_states import FlightSpan

    bottom: dict[int, str] = {}
    for name in result.stage_names:  # top first: the last one found is the bottom stage
        path = result.stage_path(name)
        if len(path) > 1:
            bottom[id(path[-2])] = name
    spans = {}
    for i, leg in enumerate(result.legs):
        if not leg.segments:
            continue
        start, end = float(leg.segments[0].t[0]), float(leg.segments[-1].t[-1])
        stack = id(leg) in bottom
        spans[id(leg)] = FlightSpan(0.0 if i == 0 else start, end if stack else None, i == 0, bottom.get(id(leg), ""))
    return spans
