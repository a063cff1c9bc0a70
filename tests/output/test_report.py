"""report.html: parsed with the standard library's HTML parser, its numbers are
summary.json's, its warnings come first, every image is embedded, nothing is fetched, and
user text (a mission called ``<script>alert(1)</script>``) stays text."""

from __future__ import annotations

import base64
import json
import math
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.flight.fly import fly
from rocketsim.flight.summary import flight_summary
from rocketsim.mission.loader import load_mission
from rocketsim.output.report import render_report, report_context
from rocketsim.output.result_rows import lookup
from rocketsim.output.run_files import run_files, run_jobs

MISSIONS = ("clv2s1_k660", "clv2s1_l730", "camdart", "blackstreak")
PNG = b"\x89PNG\r\n\x1a\n"


class Page(HTMLParser):
    """Everything the tests look at: tags, attributes, text, the results cells."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.tags: list[tuple[str, dict[str, str]]] = []
        self.text: list[str] = []
        self.cells: list[tuple[str, str, str]] = []  # data-key, data-value, shown text
        self._cell: tuple[str, str] | None = None
        self._cell_text: list[str] = []
        self.section_order: list[str] = []
        self._in_h2 = False

    def handle_starttag(self, tag, attrs):
        a = {k: v or "" for k, v in attrs}
        self.tags.append((tag, a))
        if tag == "td" and "data-key" in a:
            self._cell, self._cell_text = (a["data-key"], a.get("data-value", "")), []
        if tag == "h2":
            self._in_h2 = True

    def handle_endtag(self, tag):
        if tag == "td" and self._cell is not None:
            self.cells.append((*self._cell, "".join(self._cell_text).strip()))
            self._cell = None
        if tag == "h2":
            self._in_h2 = False

    def handle_data(self, data):
        self.text.append(data)
        if self._cell is not None:
            self._cell_text.append(data)
        if self._in_h2 and data.strip():
            self.section_order.append(data.strip())

    @property
    def all_text(self) -> str:
        return " ".join(self.text)


def parse(html: str) -> Page:
    page = Page()
    page.feed(html)
    page.close()
    return page


def _first_number(text: str) -> float:
    m = re.match(r"-?[\d,]+(?:\.\d+)?", text)
    assert m, text
    return float(m.group(0).replace(",", ""))


def _decimals(text: str) -> int:
    m = re.match(r"-?[\d,]+(?:\.(\d+))?", text)
    return len(m.group(1) or "") if m else 0


def _fly_outputs(repo: Path, name: str, folder: Path, units: str = "si"):
    """What ``rocketsim fly`` writes of ours, without the CLI: summary.json, trajectory.png
    (stand-in: flight.png copied, the 3-D plot is not under test here), flight.png, report."""
    mission = load_mission(repo / "missions" / f"{name}.toml")
    result = fly(mission)
    summary = flight_summary(result)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "summary.json").write_text(json.dumps(summary, indent=2))
    files = run_files("fly", result, summary, mission, folder, units=units, other_figures=())
    run_jobs(files.figures, files.report)
    return mission, result, json.loads((folder / "summary.json").read_text()), (folder / "report.html").read_text()


@pytest.fixture(scope="module")
def reports(repo: Path, tmp_path_factory) -> dict:
    out = {}
    for name in MISSIONS:
        out[name] = _fly_outputs(repo, name, tmp_path_factory.mktemp(name))
    return out


@pytest.mark.parametrize("name", MISSIONS)
def test_numbers_are_summary_json(reports, name) -> None:
    """Every results cell names its summary key; its value is summary.json's exactly, and the
    number shown is that value rounded to the digits shown."""
    _, _, summary, html = reports[name]
    page = parse(html)
    assert len(page.cells) >= 14
    for key, value, shown in page.cells:
        expected = lookup(summary, key)
        if expected is None or isinstance(expected, (dict, list)):
            assert value == "" and (shown == "—" or expected is not None), (key, value, shown)
            continue
        assert value == repr(expected), key
        if isinstance(expected, (int, float)) and not isinstance(expected, bool):
            number = _first_number(shown)
            assert abs(number - expected) <= 0.5 * 10 ** -_decimals(shown) + 1e-9, (key, shown, expected)
    keys = {k for k, _, _ in page.cells}
    prefix = "" if "stages" not in summary else f"stages.{next(iter(summary['stages']))}."
    for must in ("apogee.altitude_m", "landing.distance_m", "max_speed_mps", "rail_exit.speed_mps"):
        assert prefix + must in keys


@pytest.mark.parametrize("name", MISSIONS)
def test_self_contained(reports, name) -> None:
    """No script, no external style sheet or font, every <img> a data: URI holding a PNG,
    and no network address anywhere in the page's attributes or style."""
    _, _, summary, html = reports[name]
    page = parse(html)
    tags = [t for t, _ in page.tags]
    assert "script" not in tags and "link" not in tags and "iframe" not in tags and "object" not in tags
    images = [a for t, a in page.tags if t == "img"]
    assert len(images) >= 1
    for a in images:
        assert a["src"].startswith("data:image/png;base64,")
        assert base64.b64decode(a["src"].split(",", 1)[1])[:8] == PNG
    for _, attrs in page.tags:
        for k, v in attrs.items():
            if k in ("src", "href", "action", "poster", "data"):
                assert v.startswith("data:") or v.startswith("#"), (k, v[:60])
    style = html[html.index("<style>"):html.index("</style>")]
    assert "url(" not in style and "@import" not in style and "@font-face" not in style
    assert not re.search(r"(?i)\b(?:https?|ftp|wss?):", html.replace("data:image/png;base64,", ""))
    assert re.search(r"@media print", style) and "size: A4" in style


@pytest.mark.parametrize("name", MISSIONS)
def test_header_names_the_mission_and_its_file_hash(reports, name, repo) -> None:
    import hashlib

    mission, _, summary, html = reports[name]
    page = parse(html)
    sha = hashlib.sha256((repo / "missions" / f"{name}.toml").read_bytes()).hexdigest()
    assert sha in page.all_text
    assert mission.name in page.all_text
    for motor in summary.get("motors") or []:  # entries {designation, stage, count, delay_s, optimum_delay_s}
        assert motor["designation"] in page.all_text


def test_warnings_first_and_prominent(reports) -> None:
    """CamDart's main opens fast (a warning, docs/safety.md): the page says so before the results."""
    _, _, summary, html = reports["camdart"]
    messages = [w["message"] if isinstance(w, dict) else w for w in summary["warnings"]]
    assert messages, "the shipped CamDart flight is expected to carry a warning"
    page = parse(html)
    for m in messages:
        assert m in page.all_text
    assert page.section_order[0].startswith("⚠ Warnings")
    assert page.section_order.index("Results") > 0
    warn_box = [a for t, a in page.tags if a.get("class") == "warnings"]
    assert warn_box and warn_box[0].get("id") == "warnings"


def test_no_warnings_says_so(reports) -> None:
    _, _, summary, html = reports["clv2s1_k660"]
    if summary["warnings"]:
        pytest.skip("this flight carries warnings")
    assert "No warnings." in parse(html).all_text


def test_old_style_string_warnings_are_shown(reports) -> None:
    mission, result, summary, _ = reports["clv2s1_k660"]
    legacy = {**summary, "warnings": ["the main parachute never opens <b>really</b>"]}
    html = render_report(report_context("fly", legacy, mission))
    assert "the main parachute never opens <b>really</b>" in parse(html).all_text
    assert "<b>really</b>" not in html  # escaped, not markup


def test_script_in_the_mission_name_stays_text(repo: Path, tmp_path: Path) -> None:
    evil = "<script>alert(1)</script>"
    text = (repo / "missions" / "clv2s1_k660.toml").read_text().replace(
        'name = "CLV2 single stage, Cesaroni K660"', f'name = "{evil}"', 1)
    mission_file = tmp_path / "evil.toml"
    mission_file.write_text(text)
    mission = load_mission(mission_file)
    assert mission.name == evil
    result = fly(mission)
    summary = flight_summary(result)
    files = run_files("fly", result, summary, mission, tmp_path, other_figures=())
    run_jobs(files.figures, files.report)
    html = (tmp_path / "report.html").read_text()
    page = parse(html)
    assert "script" not in [t for t, _ in page.tags]
    assert evil in page.all_text  # shown as text …
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html  # … because it was escaped


def test_imperial_units_beside_si(repo: Path, tmp_path: Path) -> None:
    """Apogee in ft above the pad and above mean sea level (CAA permissions are in ft AMSL):
    metres / 0.3048; lift-off mass in lb: kg / 0.45359237."""
    _, result, summary, html = _fly_outputs(repo, "clv2s1_k660", tmp_path, units="imperial")
    page = parse(html)
    cells = {k: shown for k, _, shown in page.cells}
    for key in ("apogee.altitude_m", "apogee.altitude_asl_m"):
        ft = float(re.search(r"\(([\d,]+) ft\)", cells[key]).group(1).replace(",", ""))
        assert ft == pytest.approx(lookup(summary, key) / 0.3048, abs=0.5)
    mass = result.legs[0].config.timetable.mass_kg[0]
    assert f"({mass / 0.45359237:.2f} lb)" in page.all_text


def test_monte_report_has_the_ellipses_and_the_exceedance(prepared, model, tmp_path: Path) -> None:
    """Each ellipse with the probability a 2-D Gaussian holds inside it, 1 − exp(−k²/2):
    39.3 % (1σ), 86.5 % (2σ), 95 %; and the fraction landing outside a 300 m circle."""
    from rocketsim.monte.accumulate import SafeArea
    from rocketsim.monte.files import write_monte_outputs
    from rocketsim.monte.runner import run_monte_carlo

    runs = run_monte_carlo(prepared, model, n=12, seed=3, runs_csv=tmp_path / "runs.csv", jobs=1)
    summary, written = write_monte_outputs(runs, prepared.mission, tmp_path, model.as_dict(),
                                           area=SafeArea.circle(300.0))
    files = run_files("monte", runs.nominal, summary, prepared.mission, tmp_path,
                      other_figures=[p.name for p in written if p.suffix == ".png"])
    run_jobs(files.figures, files.report)
    html = (tmp_path / "report.html").read_text()
    page = parse(html)
    text = page.all_text
    cells = {k: (v, shown) for k, v, shown in page.cells}
    for i, k in enumerate((1.0, 2.0, math.sqrt(-2.0 * math.log(0.05)))):
        value, shown = cells[f"ellipses.{i}.probability"]
        assert float(value) == pytest.approx(1.0 - math.exp(-k * k / 2.0), rel=1e-12)
        assert shown == f"{100 * (1 - math.exp(-k * k / 2)):.1f} %"  # 39.3 %, 86.5 %, 95.0 %
    assert "1σ ellipse" in text and "2σ ellipse" in text and "95 % ellipse" in text
    assert "landings outside radius 300 m" in text
    assert cells["apogee.mean_m"][0] == repr(summary["apogee"]["mean_m"])
    assert len([a for t, a in page.tags if t == "img"]) == 4  # flight, trajectory, landing, apogee


def test_delivery_report_has_the_rail_setting(reports, repo: Path) -> None:
    mission, _, summary, _ = reports["clv2s1_k660"]
    delivered = {**summary, "declination_deg": 4.25, "bearing_deg": 200.5, "iterations": 4,
                 "miss_distance_m": 3.2, "target": {"x_m": -100.0, "y_m": -250.0}}
    page = parse(render_report(report_context("deliver", delivered, mission)))
    cells = {k: shown for k, _, shown in page.cells}
    assert cells["declination_deg"] == "4.25°" and cells["bearing_deg"] == "200.5°"
    assert cells["miss_distance_m"] == "3.2 m" and cells["iterations"] == "4"
    assert [h for h in page.section_order if not h.startswith("⚠")][0] == "Rail setting"  # first after warnings


def test_cli_fly_writes_flight_png_and_report(repo: Path, tmp_path: Path) -> None:
    """Through the CLI (and its plot helper): both files, the report embedding both figures,
    recorded as fly's results."""
    res = CliRunner().invoke(app, ["fly", str(repo / "missions" / "clv2s1_k660.toml"), "-o", str(tmp_path),
                                   "--units", "imperial"], env={"COLUMNS": "120"})
    assert res.exit_code == 0, res.output
    assert "ft)" in res.output  # the console table with feet beside metres
    assert (tmp_path / "flight.png").read_bytes()[:8] == PNG
    page = parse((tmp_path / "report.html").read_text())
    assert [a["alt"] for t, a in page.tags if t == "img"][:2] == [
        "Altitude, speed, acceleration and static margin against time", "Flight path (m east, north and up from the pad)"]
    marker = json.loads((tmp_path / ".rocketsim.json").read_text())
    assert {"flight.png", "report.html"} <= set(marker["files"])


def test_cli_units_must_be_known(repo: Path, tmp_path: Path) -> None:
    res = CliRunner().invoke(app, ["fly", str(repo / "missions" / "clv2s1_k660.toml"), "-o", str(tmp_path),
                                   "--units", "furlongs"])
    assert res.exit_code == 2
    assert "--units" in res.output and "furlongs" in res.output and "Traceback" not in res.output


def test_stack_events_belong_to_the_joined_stages(reports) -> None:
    """BlackStreak: rail exit, the booster motor's burnout and separation happen to the
    stack (they sit in both stages' paths in summary.json), the sustainer's own burnout
    and the apogees to their stage."""
    _, _, summary, html = reports["blackstreak"]
    rows = re.findall(r"<tr><td>([^<]+)</td><td>([^<]+)</td><td class=\"num\">([^<]+)</td>", html)
    by_event = {(event, time): stage for event, stage, time in rows}
    first_burnout = min((e["time_s"] for e in summary["stages"]["booster"]["events"] if e["event"] == "burnout"))
    assert by_event[("rail exit", f"{summary['rail_exit']['time_s']:.2f} s")] == "stages joined"
    assert by_event[("separation", f"{summary['separation']['time_s']:.2f} s")] == "stages joined"
    assert by_event[("burnout", f"{first_burnout:.2f} s")] == "stages joined"
    own = [e for e in summary["stages"]["sustainer"]["events"] if e["event"] == "burnout" and e["time_s"] > first_burnout]
    assert by_event[("burnout", f"{own[0]['time_s']:.2f} s")] == "sustainer"
    assert by_event[("apogee", f"{summary['stages']['booster']['apogee']['time_s']:.2f} s")] == "booster"


def _touch(path) -> None:
    """A job for the plot helper: writes one small file."""
    Path(path).write_text("made by a job\n")


def _mark_then(path, needs) -> None:
    """A job that must run after the figures: fails unless ``needs`` exists already."""
    assert Path(needs).exists()
    Path(path).write_text("after\n")


@pytest.mark.parametrize("fork", [True, False])
def test_plot_helper_runs_every_job_in_order(reports, tmp_path: Path, monkeypatch, fork: bool) -> None:
    """The forked helper draws trajectory.png and runs the ``also`` jobs beside it, then the
    ``then`` jobs; without fork (or when the helper fails) the parent does all of it."""
    import os

    from rocketsim.output import plot_worker

    if not fork:
        monkeypatch.delattr(os, "fork")
    _, result, _, _ = reports["clv2s1_k660"]
    with plot_worker.PlotWorker() as worker:
        worker.write(result, tmp_path / "trajectory.png", None,
                     also=[(_touch, (tmp_path / "a.txt",))],
                     then=[(_mark_then, (tmp_path / "b.txt", tmp_path / "a.txt"))])
    assert (tmp_path / "trajectory.png").read_bytes()[:8] == PNG
    assert (tmp_path / "a.txt").exists() and (tmp_path / "b.txt").read_text() == "after\n"


def _only_in(pid, path) -> None:
    """A job that fails anywhere but in process ``pid``."""
    import os

    if os.getpid() != pid:
        raise RuntimeError("not here")
    Path(path).write_text("here\n")


def test_plot_helper_does_not_wait_for_end_of_file(tmp_path: Path) -> None:
    """monte forks its workers after the helper: they inherit the pipe's write end, so the
    helper reads a length-prefixed payload rather than waiting for end-of-file."""
    import os
    import signal

    from rocketsim.output import plot_worker

    with plot_worker.PlotWorker(preload=()) as worker:
        holder = os.fork()  # stands for a Monte Carlo worker still alive
        if holder == 0:
            import time

            time.sleep(60)
            os._exit(0)
        try:
            import time

            start = time.monotonic()
            done = worker.run(first=[(_touch, (tmp_path / "a.txt",))], also=[(_touch, (tmp_path / "b.txt",))],
                              then=[(_mark_then, (tmp_path / "c.txt", tmp_path / "a.txt"))])
            waited = time.monotonic() - start
        finally:
            os.kill(holder, signal.SIGKILL)
            os.waitpid(holder, 0)
    assert done  # the helper ran them, not this process
    assert waited < 30.0  # not held until the holder's 60 s are up
    assert all((tmp_path / n).exists() for n in ("a.txt", "b.txt", "c.txt"))


def test_plot_helper_that_fails_leaves_the_work_to_the_parent(tmp_path: Path) -> None:
    """A job failing in the helper is run again here, where its error would show."""
    import os

    from rocketsim.output import plot_worker

    with plot_worker.PlotWorker(preload=()) as worker:
        done = worker.run(first=[(_only_in, (os.getpid(), tmp_path / "a.txt"))])
    assert not done and (tmp_path / "a.txt").read_text() == "here\n"


def test_page_rendered_ahead_of_its_figures_is_the_same_page(reports, tmp_path: Path) -> None:
    """fly renders report.html while the figures are drawn and embeds them after: the
    page is byte for byte the one rendered with the figures at hand."""
    from rocketsim.output.report import embed_figures

    mission, result, summary, _ = reports["clv2s1_k660"]
    for name in ("flight.png", "trajectory.png"):
        (tmp_path / name).write_bytes(PNG + name.encode())
    context = report_context("fly", summary, mission, figures=[tmp_path / "flight.png", tmp_path / "trajectory.png"],
                             generated=None)
    ahead = render_report(context, placeholders=True)
    assert "data:image/png;base64," not in ahead  # nothing read yet
    assert embed_figures(ahead, context["figure_files"]) == render_report(context)


def test_the_compiled_template_cache_renders_the_same_page(monkeypatch, tmp_path, repo) -> None:
    """The report's template is compiled once into an on-disk cache (jinja2's bytecode
    cache); a page rendered from the cache is the page compiled afresh, and a folder that
    cannot hold the cache leaves the template compiled each time."""
    from rocketsim.output import report

    mission = load_mission(repo / "missions" / "clv2s1_k660.toml")
    result = fly(mission)
    context = run_files("fly", result, flight_summary(result), mission, tmp_path).context
    monkeypatch.setattr(report, "TEMPLATE_DIR", tmp_path / "templates")
    (tmp_path / "templates").mkdir()
    (tmp_path / "templates" / report.TEMPLATE).write_text((Path(report.__file__).parent / "templates" / report.TEMPLATE).read_text())
    fresh = render_report(context, placeholders=True)  # compiled, and written to the cache
    assert list((tmp_path / "templates" / "__pycache__").iterdir()), "no compiled template was cached"
    assert render_report(context, placeholders=True) == fresh  # loaded from the cache
    monkeypatch.setattr(report.os, "access", lambda *a: False)
    assert report._template_cache(__import__("jinja2")) is None
    assert render_report(context, placeholders=True) == fresh
