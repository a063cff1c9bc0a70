"""Write a Monte Carlo's files (DESIGN §3): ``summary.json``, ``trajectory.png``,
``landing.png``, ``apogee.png`` and, when the site has latitude and longitude,
``landing.kml``. Every file is written atomically; ``runs.csv`` is the runner's.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from rocketsim.mission.model import Mission
from rocketsim.monte.figures import apogee_figure, landing_figure, trajectory_figure
from rocketsim.monte.kml import landing_kml
from rocketsim.monte.runner import MonteRuns
from rocketsim.monte.statistics import leg_statistics, monte_summary
from rocketsim.output.atomic import atomic_write_text, save_figure


def write_monte_outputs(runs: MonteRuns, mission: Mission, out_dir: str | Path,
                        model: dict[str, Any] | None = None, plots: bool = True) -> tuple[dict[str, Any], list[Path]]:
    """Write the summary and figures into ``out_dir``; returns (summary, paths written)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summary = monte_summary(runs, mission.name, model)
    written = [atomic_write_text(out / "summary.json", json.dumps(summary, indent=2, allow_nan=False) + "\n")]
    stats = {leg: leg_statistics(runs, leg) for leg in runs.legs}
    if plots:
        n_failed = summary["n_failed"]
        written.append(save_figure(trajectory_figure(runs.nominal, stats), out / "trajectory.png"))
        written.append(save_figure(landing_figure(stats, mission.name, len(runs.rows), n_failed), out / "landing.png"))
        written.append(save_figure(apogee_figure(stats, mission.name), out / "apogee.png"))
    site = mission.launch.site
    if site.latitude is not None and site.longitude is not None:
        written.append(atomic_write_text(out / "landing.kml", landing_kml(stats, site.latitude, site.longitude, mission.name)))
    return summary, written
