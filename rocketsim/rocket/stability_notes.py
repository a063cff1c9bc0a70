"""The static-margin warnings ``rocketsim info`` gives, judged on what flies (so that they
agree with the warnings of ``fly``, :mod:`rocketsim.flight.safety`).

* The configuration on the rail (the whole stack of a staged rocket) is the one whose
  margin at rail exit decides ``low_stability``: ``info`` has no flight, so it judges the
  margin at lift-off against the same ``[safety] min_static_margin``; ``unstable`` when its
  margin at lift-off or at burnout is below 0.
* A configuration that flies only after a separation is judged from the moment it flies
  alone: a stack above a separation or the top stage, when it carries a motor that burns
  there, is ``unstable`` when a margin of it is below 0 (``fly`` checks powered flight); a
  separated lower stage, or a stage without a motor, coasts and recovers: no warning (it
  never flies with the margin its loaded motor would give it).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from rocketsim.values.mission import Mission


def stability_notes(mission: Mission, reports: Sequence[Mapping[str, Any]]) -> list[list[str]]:
    """The warning lines of each configuration report (``configuration_report`` dicts, in
    :func:`rocketsim.rocket.description.mission_configurations` order: the rail's first)."""
    limit = float(mission.safety.min_static_margin)
    lower = {st.name for st in mission.stages[1:]} if mission.is_staged else set()
    out: list[list[str]] = []
    for k, cfg in enumerate(reports):
        name = cfg.get("name", "")
        lift, burn = cfg.get("static_margin_liftoff_cal"), cfg.get("static_margin_burnout_cal")
        # a staged configuration's margins in the states it flies in (rocket.flown_states)
        flown = [s["static_margin_cal"] for s in cfg.get("states") or []]
        if k > 0 and flown:
            lift, burn = flown[0], flown[-1]
        if lift is None or burn is None:
            out.append([])
            continue
        lines: list[str] = []
        margin = min(lift, burn) if not flown else min(flown)
        if k == 0:
            if margin < 0.0:
                lines.append(f"unstable: {name}: the CP is ahead of the CG (static margin {margin:.2f} cal)")
            elif lift < limit:
                lines.append(f"low_stability: {name}: static margin {lift:.2f} cal at lift-off, under "
                             f"{limit:g} cal (fly judges it at rail exit)")
        elif name not in lower and cfg.get("motors") and margin < 0.0:
            lines.append(f"unstable: {name}: the CP is ahead of the CG once it flies alone under power "
                         f"(static margin {margin:.2f} cal)")
        out.append(lines)
    return out
