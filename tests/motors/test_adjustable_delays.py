"""A Cesaroni delay field of two delays is the range of an adjustable delay, not two delays.

The RASP header's delays field is "the list of available delays, separated by dashes"
(thrustcurve.org/info/raspformat.html). Cesaroni's Pro reloads carry an adjustable delay
("2437K660-17A": 17 s as sold, cut shorter with the maker's tool); most of their files list
the settings, but the K660's says only "7-17" (and its .rse "7,17"), the two ends. Checked
here against the ThrustCurve.org set and its catalogue (00INDEX.txt, the designations), and
on hand-made fields.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from rocketsim.formats.motor_delays import Delays, is_adjustable_name, parse_delays
from rocketsim.guide.rows import nearest_delay
from rocketsim.mission.loader import parse_mission
from rocketsim.motors.library import delays_of, find_motor

REPO = Path(__file__).resolve().parents[2]
CLV2 = (REPO / "missions" / "clv2s1_k660.toml").read_text()


def _eng_header(path: Path) -> list[str]:
    return next(line.split() for line in path.read_text(errors="replace").splitlines()
                if line.strip() and not line.startswith(";"))


def _catalogue(folder: Path) -> dict[str, dict[str, str]]:
    """00INDEX.txt: file name → its fields (Manufacturer, Designation, ...)."""
    out: dict[str, dict[str, str]] = {}
    for block in (folder / "00INDEX.txt").read_text(errors="replace").split("\n\n"):
        lines = block.strip().splitlines()
        if lines and lines[0].strip().endswith((".eng", ".rse")):
            out[lines[0].strip()] = {k.strip(): v.strip() for k, v in
                                     (line.split(":", 1) for line in lines[1:] if ":" in line)}
    return out


def _field(path: Path) -> str:
    if path.suffix == ".eng":
        return _eng_header(path)[3]
    match = re.search(r'delays="([^"]*)"', path.read_text(errors="replace"))
    return match.group(1) if match else ""


def test_the_k660_files_give_the_ends_of_a_17a_delay(reference: Path) -> None:
    folder = reference / "motors" / "thrustcurve.org"
    header = _eng_header(folder / "Cesaroni_K660.eng")
    assert (header[0], header[3], header[6]) == ("K660", "7-17", "CTI")
    assert _field(folder / "Cesaroni_K660.rse") == "7,17"
    assert _catalogue(folder)["Cesaroni_K660.eng"]["Designation"] == "2437K660-17A"
    for text in ("7-17", "7,17"):
        delays = parse_delays(text, header[6])
        assert delays == Delays((7.0, 17.0), adjustable=True)
        assert delays.shown() == "adjustable 7–17 s"
    # the I540's file lists its settings one by one: a list, as RASP says
    i540 = _eng_header(folder / "Cesaroni_I540.eng")
    assert parse_delays(i540[3], i540[6]) == Delays((7.0, 9.0, 11.0, 13.0, 16.0))


def test_every_two_delay_cesaroni_field_belongs_to_an_adjustable_reload(reference: Path) -> None:
    """The rule's premise, on the whole set: each Cesaroni file whose field reads as two
    delays is an "…-nA" reload whose longest delay is n; other makers' two-delay fields
    (AeroTech F20 "4-7") stay lists."""
    folder = reference / "motors" / "thrustcurve.org"
    seen = 0
    for name, meta in _catalogue(folder).items():
        if not (folder / name).is_file():
            continue
        delays = parse_delays(_field(folder / name), meta.get("Manufacturer", ""))
        if meta.get("Manufacturer", "").startswith("Cesaroni") and len(delays.seconds) == 2:
            seen += 1
            match = re.search(r"-(\d+)A$", meta["Designation"])
            assert match and float(match.group(1)) == delays.seconds[-1], (name, meta["Designation"])
            assert delays.adjustable
        elif len(delays.seconds) == 2:
            assert not delays.adjustable, name
    assert seen == 19  # of the 546 Cesaroni files in the set
    f20 = _eng_header(folder / "AeroTech_F20.eng")
    assert parse_delays(f20[3], "AeroTech") == Delays(tuple(float(t) for t in f20[3].split("-")))


def test_hand_made_fields() -> None:
    k = parse_delays("7-17", "Cesaroni")
    assert (k.allows(7), k.allows(11.5), k.allows(17), k.allows(6.9), k.allows(18)) == (True, True, True, False, False)
    assert (k.nearest(12.4), k.nearest(12.5), k.nearest(3.0), k.nearest(30.0)) == (12.0, 12.0, 7.0, 17.0)
    assert k.text() == "7-17"  # written back as the file has it
    assert parse_delays("7-17").adjustable is False  # no maker: the RASP list
    listed = parse_delays("4-7", "AeroTech")
    assert (listed.allows(5), listed.nearest(5.4), listed.nearest(5.5), listed.shown()) == (False, 4.0, 4.0, "4, 7 s")
    assert parse_delays("5-7-9-11-14", "CTI").adjustable is False
    assert parse_delays("4-7-P", "AeroTech").shown() == "4, 7 s or plugged"
    assert parse_delays("1000", "CTI").shown() == "plugged"
    assert (is_adjustable_name("Cesaroni K660-17A"), is_adjustable_name("Estes C6-5"),
            is_adjustable_name("N5800-P"), is_adjustable_name("K660")) == (True, False, False, False)


def test_the_guide_and_the_checks_read_the_k660_as_adjustable() -> None:
    k660 = find_motor("Cesaroni K660")
    assert delays_of(k660).adjustable
    # the guide's delay for an optimum of 12.3 s: 12 s inside 7-17, not 17 or 7
    assert nearest_delay(k660, 12.3) == 12.0
    assert nearest_delay(find_motor("AeroTech H128W"), 12.3) == 14.0  # listed 6, 10, 14 s

    def notes(delay: float) -> list[str]:
        text = CLV2.replace("position = 1.548 }", f"position = 1.548, delay = {delay} }}")
        return [w.message for w in parse_mission(text, "m.toml", REPO / "missions").notes if w.code == "ejection_delay"]

    assert notes(11.0) == [] and notes(7.0) == [] and notes(17.0) == []
    (message,) = notes(5.0)
    assert "5 s is outside the range" in message and "(adjustable 7–17 s)" in message


@pytest.mark.parametrize("optimum", [float("nan"), None])
def test_no_optimum_no_delay(optimum) -> None:
    assert nearest_delay(find_motor("Cesaroni K660"), optimum) is None
