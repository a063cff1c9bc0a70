"""The whole output folder of a delivery, as ``rocketsim deliver`` writes it, in one call.

The final rail setting's flight is written like ``rocketsim fly``'s (the CSV tables,
``summary.json``, ``trajectory.png`` with the target marked), with the delivery's keys
added to ``summary.json`` (:func:`delivery_keys`, the target), then ``flight.png`` and
``report.html`` (:mod:`rocketsim.output.run_files`); docs/outputs.md lists the files.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from rocketsim.deliver.solver import DeliveryResult
from rocketsim.output.flight_files import write_flight_outputs
from rocketsim.output.run_files import run_files, run_jobs
from rocketsim.output.units import SI
from rocketsim.values.mission import Mission


def delivery_keys(result: DeliveryResult) -> dict[str, Any]:
    """The keys a delivery adds to ``summary.json``: the rail setting (degrees from the
    vertical, degrees clockwise from north), the flights it took and the miss (m)."""
    return {
        "declination_deg": round(result.declination_deg, 4),
        "bearing_deg": round(result.bearing_deg, 4),
        "iterations": result.iterations,
        "miss_distance_m": round(result.miss_distance_m, 3),
    }


def write_delivery_files(result: DeliveryResult, folder: str | os.PathLike[str],
                         target: tuple[float, float]) -> list[Path]:
    """Write the final flight's files (like ``fly``) with the delivery keys and the target
    (m east, north of the pad) in summary.json; returns the paths written, summary.json last."""
    extra = {**delivery_keys(result), "target": {"x_m": round(target[0], 3), "y_m": round(target[1], 3)}}
    written = write_flight_outputs(result.flight, folder, target=target, summary_extra=extra)
    summary = Path(folder) / "summary.json"
    return [p for p in written if Path(p) != summary] + [summary]


def write_deliver_outputs(result: DeliveryResult, mission: Mission, folder: str | os.PathLike[str],
                          target: tuple[float, float], *, units: str = SI) -> tuple[dict[str, Any], list[Path]]:
    """Write every file of ``rocketsim deliver`` for ``result`` (the search's outcome for
    ``mission`` and ``target``, m east, north of the pad) into ``folder``; returns (the
    summary dict, as summary.json holds it, the paths written). ``units``: report.html's."""
    written = write_delivery_files(result, folder, target)
    # Read back from the file, so that the report, the console and summary.json show the
    # same rounded numbers.
    summary = json.loads(written[-1].read_text(encoding="utf-8"))
    extra = run_files("deliver", result.flight, summary, mission, folder, units=units)
    run_jobs(extra.figures, extra.report)
    return summary, [*written, *extra.paths]
