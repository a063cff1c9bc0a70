"""``rocketsim info``'s document: the design figures of every configuration that flies, and
its files (``aero.csv``, ``aero.png`` and the toolbox's INTAB1–3 per configuration).

:func:`design_report` builds the document ``--json`` prints (the mission, its design
warnings, per configuration :func:`rocketsim.rocket.description.configuration_report`
with the build-up's aerodynamic curve and the stability warnings);
:func:`write_design_files` writes the files into a folder the caller has claimed and adds
the toolbox tables and the files written to the document. Units are those of the
configuration report: m from the nose tip, kg, per radian.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rocketsim.values.mission import Mission


@dataclass
class DesignReport:
    """The ``document`` (JSON-ready) and, for the files, each configuration with its
    build-up tables, in the document's order."""

    mission: Mission
    document: dict[str, Any]
    flown: list[tuple[Any, Any]] = field(default_factory=list)  # (Configuration, build-up tables)


def design_report(mission: Mission) -> DesignReport:
    """The design figures of ``mission`` (loaded with its motor optional: a design without a
    motor is reported dry, ``motor_given`` false)."""
    from rocketsim.mission.plausibility import cp_warnings
    from rocketsim.rocket.description import (aero_curve, buildup_tables, configuration_report, configuration_spans,
                                              mission_configurations)
    from rocketsim.rocket.stability_notes import stability_notes

    configs = mission_configurations(mission)
    # the design's own warnings (motor_overhang, suspect_input, …), as fly reports them
    design = list(mission.notes) + cp_warnings(configs)
    document: dict[str, Any] = {"mission": mission.name, "configurations": [],
                                "warnings": [w.as_dict() for w in design]}
    if not any(stage.motors for stage in mission.stages):
        document["motor_given"] = False
    report = DesignReport(mission, document)
    for config, span in zip(configs, configuration_spans(mission)):
        entry = configuration_report(config, span)
        tables = buildup_tables(config)
        entry["aero"] = aero_curve(tables)
        document["configurations"].append(entry)
        report.flown.append((config, tables))
    # judged on what flies (the stack on the rail; each stage once alone), as fly does
    for entry, lines in zip(document["configurations"], stability_notes(mission, document["configurations"])):
        entry["warnings"] = lines
    return report


def write_design_files(report: DesignReport, folder: str | os.PathLike[str]) -> list[Path]:
    """Write each configuration's aero.csv, aero.png and INTAB1–3 CSVs into ``folder``
    (:func:`rocketsim.output.aero_files.write_configuration_files`); adds the toolbox tables
    to each configuration's entry and ``files`` to the document. Returns the paths written."""
    from rocketsim.output.aero_files import write_configuration_files
    from rocketsim.rocket.description import toolbox_tables

    written: list[Path] = []
    several = len(report.flown) > 1
    for (config, tables), entry in zip(report.flown, report.document["configurations"]):
        toolbox = toolbox_tables(config)
        entry.update(toolbox)
        written += write_configuration_files(Path(folder), config.name, entry["aero"], toolbox,
                                             f"{report.mission.name} — {config.name}", tables.reference_diameter,
                                             several=several)
    report.document["files"] = [str(p) for p in written]
    return written
