"""rocketsim: 6-DOF flight and parachute recovery of high-power rockets.

Frames (defined once, in :mod:`rocketsim.flight.frames`): world x east, y north, z up in
metres from the pad; body axis z toward the nose; quaternions scalar first, body→world.

The main entry points are importable from the package itself::

    import rocketsim
    mission = rocketsim.load_mission("missions/clv2s1_k660.toml")
    result = rocketsim.fly(mission)
    print(rocketsim.flight_summary(result)["apogee"])
    summary, files = rocketsim.write_fly_outputs(result, mission, "out/clv2")  # what `rocketsim fly` writes

They load on first use, so ``import rocketsim`` (and the CLI's start-up) stays light.
The launch-angle optimiser is ``rocketsim.deliver.deliver`` (the name ``rocketsim.deliver``
is its subpackage).
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

__version__ = "0.1.0"

#: Public name → module that defines it (loaded on first access, PEP 562).
_EXPORTS: dict[str, str] = {
    "load_mission": "rocketsim.mission.loader",
    "parse_mission": "rocketsim.mission.loader",
    "fly": "rocketsim.flight.fly",
    "prepare": "rocketsim.flight.fly",
    "FlightResult": "rocketsim.flight.fly",
    "flight_summary": "rocketsim.flight.summary",
    "write_fly_outputs": "rocketsim.output.fly_folder",
    "write_monte_folder": "rocketsim.monte.files",
    "write_deliver_outputs": "rocketsim.deliver.files",
    "write_guide_outputs": "rocketsim.guide.files",
    "Perturbation": "rocketsim.flight.inputs",
    "run_monte_carlo": "rocketsim.monte.runner",
    "uncertainty_model": "rocketsim.monte.uncertainty",
    "import_rocksim": "rocketsim.importers.design",
    "InputError": "rocketsim.errors",
    "SimulationError": "rocketsim.errors",
    "DeliveryError": "rocketsim.errors",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'rocketsim' has no attribute {name!r}")
