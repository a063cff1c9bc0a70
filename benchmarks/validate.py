"""Validation of rocketsim's flights against real flights and OpenRocket's own simulations.

Three sets, each a table of (reference figure, rocketsim's figure, error) and its aggregate
(MAE, bias, worst, median |error|):

* **real flights, geometry only**: every flight of ``reference/flights`` (a rocketsim
  mission with the team's thrust curve, weather and drag curves) flown with the drag from
  the geometry alone (``aero.cd``, ``cd_mach`` and ``cd_mach_power_on`` removed), against
  the measured apogee (INDEX.csv ``measured_apogee_agl_m``). This measures the build-up.
* **real flights, the teams' curves**: the same missions as written; this measures the flight
  dynamics (RocketPy's apogee on the same inputs is listed for comparison).
* **OpenRocket**: every up-to-date stored simulation of the reference ``.ork`` designs,
  imported with its configuration and launch settings (as ``rocketsim import`` does) and
  flown with the build-up, against OpenRocket's stored ``maxaltitude``.

Usage: ``python benchmarks/validate.py [--reference DIR] [--out docs/validation.md]``.
The functions are importable (tests/validation/test_validation_aggregates.py calls them).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import statistics
import sys
import time
import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import tomli_w

REPO = Path(__file__).resolve().parents[1]
DEFAULT_REFERENCE = Path(os.environ.get("ROCKETSIM_REFERENCE") or REPO.parent / "shared" / "reference")
ORK_DESIGNS = (
    "simple_model_rocket", "dual_parachute_deployment", "two_stage_high_power_rocket",
    "three_stage_low_power_rocket", "clustered_motors", "parallel_booster_staging", "tube_fin_rocket",
    "rasaero_01_one_stage", "base_drag_hack_short_wide",
)
#: OpenRocket designs the project ships (with their stored simulations): OpenRocket's own
#: example with powered pods (tests/ork/test_ork_pods.py says where it comes from).
SHIPPED_ORK = (REPO / "tests" / "ork" / "data" / "pods_powered_with_recovery_deployment.ork",)
DRAG_KEYS = ("cd", "cd_mach", "cd_mach_power_on")


@dataclass(frozen=True)
class Row:
    """One case: ``reference`` and ``rocketsim`` apogees (m AGL); ``extra`` a third figure
    shown beside them (RocketPy's apogee for the real flights), or None."""

    label: str
    reference: float
    rocketsim: float
    extra: float | None = None

    @property
    def error(self) -> float:
        """Relative error of rocketsim against the reference (fraction)."""
        return self.rocketsim / self.reference - 1.0


@dataclass(frozen=True)
class Aggregate:
    """Aggregates of relative errors (fractions): mean |e|, mean e, the e of largest |e|,
    median |e|, and how many cases were above and below the reference."""

    n: int
    mae: float
    bias: float
    worst: float
    median_abs: float
    above: int
    below: int


def aggregate(errors: list[float]) -> Aggregate:
    """:class:`Aggregate` of a list of relative errors."""
    if not errors:
        return Aggregate(0, math.nan, math.nan, math.nan, math.nan, 0, 0)
    absolute = [abs(e) for e in errors]
    return Aggregate(len(errors), statistics.fmean(absolute), statistics.fmean(errors),
                     max(errors, key=abs), statistics.median(absolute),
                     sum(e > 0 for e in errors), sum(e < 0 for e in errors))


def _apogee(data: dict, source: str, base_dir: Path) -> float:
    from rocketsim.flight.fly import fly
    from rocketsim.flight.summary import flight_summary
    from rocketsim.mission.loader import parse_mission

    mission = parse_mission(tomli_w.dumps(data), source=source, base_dir=base_dir)
    return float(flight_summary(fly(mission, safety_checks=False))["apogee"]["altitude_m"])


def real_flights(reference: Path, geometry_only: bool) -> list[Row]:
    """Every real flight of ``reference/flights`` flown by rocketsim (apogee AGL)."""
    folder = reference / "flights"
    rows = []
    with open(folder / "INDEX.csv", newline="") as f:
        index = list(csv.DictReader(f))
    for entry in index:
        path = folder / entry["mission_file"]
        data = tomllib.loads(path.read_text())
        if geometry_only:
            aero = data.get("rocket", {}).get("aero", {})
            for key in DRAG_KEYS:
                aero.pop(key, None)
            if not aero:
                data["rocket"].pop("aero", None)
        apogee = _apogee(data, str(path), path.parent)
        rows.append(Row(entry["flight"], float(entry["measured_apogee_agl_m"]), apogee,
                        float(entry["rocketpy_apogee_as_run_m"])))
    return rows


def _stored(ork: Path) -> list[tuple[int, str, float]]:
    """(1-based index, status, maxaltitude) of every simulation stored in ``ork``."""
    from rocketsim.importers.ork_container import unpack

    root = ET.fromstring(unpack(ork.read_bytes(), str(ork)).data)
    out = []
    for i, sim in enumerate(root.findall("simulations/simulation")):
        flight = sim.find("flightdata")
        if flight is not None and flight.get("maxaltitude"):
            out.append((i + 1, sim.get("status") or "", float(flight.get("maxaltitude"))))
    return out


def openrocket_simulations(reference: Path, designs: tuple[str, ...] = ORK_DESIGNS,
                           shipped: tuple[Path, ...] = SHIPPED_ORK) -> list[Row]:
    """Every up-to-date stored simulation of ``designs`` (names in the reference's
    ``openrocket/``) and of the ``shipped`` design files, imported and flown by rocketsim."""
    import tempfile

    from rocketsim.importers.design import import_openrocket

    rows = []
    files = [reference / "openrocket" / f"{design}.ork" for design in designs] + list(shipped)
    with tempfile.TemporaryDirectory() as tmp:
        for ork in files:
            design = ork.stem
            for index, status, max_altitude in _stored(ork):
                if status not in ("uptodate", "loaded"):
                    continue
                result = import_openrocket(ork, simulation=index)
                if any(not m["found"] for m in result.details["motors"]):
                    continue
                data = tomllib.loads(result.toml_text)
                rows.append(Row(f"{design}-sim{index}", max_altitude, _apogee(data, f"{design}.toml", Path(tmp))))
    return rows


def _table(title: str, reference_name: str, rows: list[Row], extra_name: str | None, note: str) -> str:
    head = f"| case | {reference_name} (m) | rocketsim (m) | error |"
    rule = "|---|---|---|---|"
    if extra_name:
        head += f" {extra_name} (m) | {extra_name} error |"
        rule += "---|---|"
    lines = [f"## {title}", "", note, "", head, rule]
    for r in rows:
        line = f"| {r.label} | {r.reference:.1f} | {r.rocketsim:.1f} | {r.error:+.1%} |"
        if extra_name and r.extra is not None:
            line += f" {r.extra:.1f} | {r.extra / r.reference - 1.0:+.1%} |"
        lines.append(line)
    a = aggregate([r.error for r in rows])
    lines += ["", f"**Aggregate** ({a.n} cases): MAE {a.mae:.1%}, bias {a.bias:+.1%}, worst {a.worst:+.1%}, "
              f"median |error| {a.median_abs:.1%}; {a.above} above, {a.below} below."]
    if extra_name:
        b = aggregate([r.extra / r.reference - 1.0 for r in rows if r.extra is not None])
        lines.append(f"{extra_name} on the same inputs: MAE {b.mae:.1%}, bias {b.bias:+.1%}, worst {b.worst:+.1%}.")
    return "\n".join(lines) + "\n"


def report(reference: Path) -> str:
    """docs/validation.md's text (flies every case; a minute or two)."""
    geometry = real_flights(reference, geometry_only=True)
    curves = real_flights(reference, geometry_only=False)
    ork = openrocket_simulations(reference)
    parts = [
        "# Validation: real flights and OpenRocket\n",
        "Written by `python benchmarks/validate.py` (do not edit by hand). Error = rocketsim / "
        "reference − 1. tests/validation/test_validation_aggregates.py holds the aggregates.\n",
        _table("Real flights, drag from the geometry alone", "measured", geometry, "RocketPy",
               "The build-up's drag (`aero.cd`, `cd_mach`, `cd_mach_power_on` removed from each mission); "
               "RocketPy's column flies the team's own drag curve. A measured apogee carries a few per cent "
               "of motor-to-motor impulse spread and altimeter error."),
        _table("Real flights, the teams' drag curves", "measured", curves, "RocketPy",
               "The missions as written: the team's Cd(Mach) curves, thrust curve and weather. This "
               "checks the flight dynamics; RocketPy flew the same inputs."),
        _table("OpenRocket's stored simulations", "OpenRocket", ork, None,
               "Every up-to-date simulation stored in the reference designs and in OpenRocket's own "
               "example with powered pods (`tests/ork/data`), imported with its motor "
               "configuration and launch settings and flown with the build-up. OpenRocket flew with "
               "wind turbulence (seed not stored), so a re-run by OpenRocket differs slightly."),
    ]
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", type=Path, default=DEFAULT_REFERENCE)
    parser.add_argument("--out", type=Path, default=REPO / "docs" / "validation.md")
    args = parser.parse_args(argv)
    if not (args.reference / "flights" / "INDEX.csv").is_file():
        print(f"reference data not found at {args.reference}", file=sys.stderr)
        return 2
    start = time.perf_counter()
    text = report(args.reference)
    sys.path.insert(0, str(REPO))
    from rocketsim.atomic import atomic_write_text

    atomic_write_text(args.out, text)
    print(f"wrote {args.out} in {time.perf_counter() - start:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
