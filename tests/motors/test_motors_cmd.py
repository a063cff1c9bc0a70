"""``rocketsim motors``: filters, --json, --quiet, --plot, bad options, broken files.

The K motors of the set are found here from the reference files' own headers with a regular
expression written for this test, not with rocketsim's readers or name parser.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from rocketsim.cli.main import app
from rocketsim.motors.library import MOTOR_PATH_ENV

ENV = {"COLUMNS": "200"}
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(autouse=True)
def _no_motor_path(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv(MOTOR_PATH_ENV, raising=False)
    monkeypatch.chdir(tmp_path)  # no ./motors folder unless a test makes one


def invoke(*args: str):
    return CliRunner().invoke(app, ["motors", *args], env=ENV)


def records(*args: str) -> list[dict]:
    result = invoke(*args, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)  # one document, alone on stdout
    assert isinstance(doc, list)
    return doc


def _header_code(path: Path) -> str:
    """The motor code a reference file states: the first word of a .eng header, or an .rse
    engine's code attribute (written here independently of rocketsim's readers)."""
    text = path.read_text(encoding="latin-1")
    if path.suffix == ".rse":
        return re.search(r"\bcode=\"([^\"]*)\"", text).group(1)
    for line in text.splitlines():
        if line.strip() and not line.lstrip().startswith(";"):
            return line.split()[0]
    return ""


def test_class_k_lists_every_k_motor_of_the_set(reference: Path, repo: Path) -> None:
    folder = reference / "motors" / "thrustcurve.org"
    # K in the name: "K660", "K1000SK", "1281-K360-WH-13A", "2245-K1075-SK-P" (impulse prefix first)
    k_files = {f"motors/thrustcurve.org/{p.name}" for p in folder.iterdir() if p.suffix in (".eng", ".rse")
               and re.match(r"^[0-9]*-?K[0-9]", _header_code(p).upper())}
    excluded = (repo / "motors" / "excluded.csv").read_text(encoding="utf-8")
    assert len(k_files) > 250
    listed = {r["reference"] for r in records("--class", "K", "--all")}
    missing = {f for f in k_files if f not in listed and f not in excluded}
    assert not missing
    chosen = records("--class", "K")
    assert len(chosen) == len({r["motor"] for r in records("--class", "K", "--all")})
    assert all(r["chosen"] and r["impulse_class"] == "K" for r in chosen)


def test_filters_combine() -> None:
    rows = records("--class", "K", "--diameter", "54", "--maker", "CTI", "--min-impulse", "2000",
                   "--max-impulse", "2500")
    assert rows and {r["manufacturer"] for r in rows} == {"Cesaroni"}
    assert all(abs(r["diameter_mm"] - 54) <= 1 and 2000 <= r["total_impulse_ns"] <= 2500 for r in rows)
    assert "Cesaroni_K660.eng" in {r["file"] for r in rows}
    assert [r["total_impulse_ns"] for r in rows] == sorted(r["total_impulse_ns"] for r in rows)


def test_pattern_matches_code_designation_and_maker() -> None:
    assert {r["file"] for r in records("K660")} == {"Cesaroni_K660.eng"}
    assert {r["file"] for r in records("2437K660-17A")} == {"Cesaroni_K660.eng"}
    assert {r["file"] for r in records("cesaroni k660")} == {"Cesaroni_K660.eng"}
    assert {r["file"] for r in records("H153")} == {"Cesaroni_244H153.eng"}
    assert records("Z*") == []


def test_all_shows_alternate_curves_told_apart() -> None:
    # the two RASP L1115 curves that looked identical, and the RockSim one
    rows = records("L1115", "--all")
    assert [(r["file"], r["chosen"]) for r in rows] == [
        ("Cesaroni_L1115-Classic.eng", False), ("Cesaroni_L1115.eng", True), ("Cesaroni_L1115_1.eng", False)]
    assert len({(r["total_impulse_ns"], r["burn_time_s"], r["points"]) for r in rows}) == 3
    table = invoke("L1115", "--all").stdout
    for file in ("Cesaroni_L1115.eng", "Cesaroni_L1115_1.eng"):
        assert file in table
    assert "alternate" in table and "chosen" in table


def test_quiet_prints_nothing() -> None:
    result = invoke("--class", "K", "--quiet")
    assert result.exit_code == 0 and result.stdout == ""


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--class", "Z"], "--class: 'Z' is not an impulse class"),
        (["--diameter", "-54"], "--diameter: must be a positive number"),
        (["--diameter", "nan"], "--diameter: must be a positive number"),
        (["--maker", "Acme"], "--maker: unknown manufacturer 'Acme'"),
        (["--min-impulse", "500", "--max-impulse", "100"], "--min-impulse (500 N·s) is above --max-impulse"),
        (["--plot", "plots"], "--plot: 967 curves of 967 motors match; narrow the search"),
    ],
)
def test_bad_options_exit_2_with_one_line(args: list[str], fragment: str) -> None:
    result = invoke(*args)
    assert result.exit_code == 2
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], result.stderr
    assert not Path("plots").exists()


def test_plot_writes_one_png_per_motor_and_an_overlay(tmp_path: Path) -> None:
    result = invoke("L1115", "--all", "--plot", "plots")
    assert result.exit_code == 0, result.output
    written = sorted(p.name for p in Path("plots").iterdir())
    assert written == ["Cesaroni_L1115-Classic.png", "Cesaroni_L1115.png", "Cesaroni_L1115_1.png", "thrust_curves.png"]
    for name in written:
        assert (Path("plots") / name).read_bytes()[:8] == PNG
    assert "wrote plots/thrust_curves.png" in result.stdout
    single = invoke("K660", "--plot", "one", "--quiet")
    assert single.exit_code == 0 and single.stdout == ""
    assert [p.name for p in Path("one").iterdir()] == ["Cesaroni_K660.png"]


def test_broken_file_in_local_motors_is_a_warning() -> None:
    Path("motors").mkdir()
    Path("motors/broken.eng").write_text("K660 54 572 0 1.0 2.0 CTI\n0.5 abc\n1 0\n", encoding="utf-8")
    Path("motors/mine.eng").write_text("ZZ99 20 100 0 0.01 0.02 Acme\n0.1 10\n0.2 0\n", encoding="utf-8")
    result = invoke("ZZ99", "--json")
    assert result.exit_code == 0
    assert [r["file"] for r in json.loads(result.stdout)] == ["mine.eng"]
    assert result.stderr.strip() == ("warning: skipped unreadable motor file motors/broken.eng: line 2: thrust must be "
                                     "a number, got 'abc'")


def test_narrow_terminal_drops_columns_not_text() -> None:
    result = CliRunner().invoke(app, ["motors", "L1115", "--all"], env={"COLUMNS": "80"})
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert max(len(line) for line in lines) <= 80
    assert "…" not in result.stdout  # no cell cut short
    words = " ".join(result.stdout.split())  # the caption wraps
    assert "Cesaroni_L1115_1.eng" in words and "not shown in this width: designation, F̄ N" in words


def test_nothing_found_gives_the_nearest_names_and_only_what_was_typed() -> None:
    # An empty search is an answer (exit 0, like an empty --json list), with suggestions.
    result = invoke("K66O")
    assert result.exit_code == 0
    assert result.stdout.startswith("no motor matches 'K66O'; did you mean ") and "Cesaroni K660" in result.stdout
    result = invoke("--diameter", "2.126")
    assert result.exit_code == 0
    assert result.stdout.strip() == "no motor matches --diameter 2.126"  # no '*' the user never typed


def test_amw_k1075_is_listed_once() -> None:
    result = invoke("*K1075*", "--json")
    rows = json.loads(result.stdout)
    assert [r["maker"] for r in rows if r["code"] == "2245-K1075-SK-P"] == ["amw"]
    result = invoke("--class", "K", "--diameter", "54", "--maker", "Cesaroni", "--json")
    codes = {r["code"] for r in json.loads(result.stdout)}
    assert codes and not codes & {"K665BB", "K535RR", "K455TT", "K701BB", "K855BB", "K1720ST", "K1250-WW"}


def test_a_relabelled_motor_is_listed_under_its_other_name() -> None:
    rows = records("Estes G40*")
    assert [(r["manufacturer"], r["code"]) for r in rows] == [("AeroTech", "G40W")]
    assert "estes:G40" in rows[0]["aliases"]
