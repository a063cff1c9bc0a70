"""The commented template mission ``rocketsim init`` writes, which flies as written.

The CLV2 single-stage rocket on a Cesaroni K660 (the shipped ``missions/clv2s1_k660.toml``:
parts from the CRS design CLV2s1.xml, S. Box 2008), with a comment on every key saying
what it is, its unit and its default (docs/mission.md describes every key).
"""

from __future__ import annotations

TEMPLATE = '''\
# A rocketsim mission (every value SI: m, kg, s, N; angles in degrees).
# Written by `rocketsim init`; fly it with `rocketsim fly {name}`.
# Every key is described in docs/mission.md (key, type, unit, default, allowed values).
#
# The rocket is CLV2 single stage on a Cesaroni K660 (parts from the CRS design CLV2s1.xml,
# S. Box 2008). Positions are measured from the nose tip of the complete rocket to the
# foremost point of each part.

[mission]
name = "My rocket (CLV2 on a K660)"     # shown in tables, plots and summary.json

[launch]
rail_length = 6.0          # m, length of the launch rail (0 = no rail)
declination = 2.0          # deg from vertical (0 to 45)
bearing = 90.0             # deg clockwise from true north: the direction the rail leans
site = {{ latitude = 52.175, longitude = 0.043, altitude = 0.0 }}   # deg, deg, m above sea level (optional)

[atmosphere]
source = "isa"             # "isa" (US Standard Atmosphere 1976, still air), "table", "f214",
                           # "metoffice", "pp", "era5" or "sounding" (the last ones need file/files)
# file = "atmospheres/today.csv"          # for "table": altitude_m, wind_east_mps, wind_north_mps, wind_up_mps
#                                         # (density_kgm3 and temperature_K optional: ISA fills them)
# wind = {{ speed = 5.0, from = 270.0 }}    # optional constant wind on top of the source: m/s, deg FROM

[rocket]
finish = "regular"         # surface: "polished", "smooth", "regular", "unfinished", "rough", or a roughness in m
parts = [
  # nose cone: shape "conical", "ogive", "parabolic", "elliptical", "von_karman", "haack" or "power"
  {{ type = "nose", shape = "conical", length = 0.47, diameter = 0.075, mass = 0.025537, position = 0.0, name = "nose" }},
  # body tube: outer skin (surface = true), inner and outer diameters in m
  {{ type = "tube", surface = true, length = 1.65, inner_diameter = 0.073, outer_diameter = 0.075, mass = 0.074224, position = 0.47, name = "body tube" }},
  # fins: count, root/tip chord, sweep (of the leading edge), span and thickness in m
  {{ type = "finset", count = 3, root_chord = 0.14, tip_chord = 0.08, sweep = 0.03, span = 0.08, thickness = 0.00476, mass = 0.0161, position = 1.86, name = "fins" }},
  # boattail: a conical transition from the body diameter down to the motor tube
  {{ type = "cone_transition", surface = true, upstream_diameter = 0.075, downstream_diameter = 0.056, length = 0.035, mass = 0.01, position = 2.085, name = "boattail" }},
  # motor mount tube (inside: surface = false, no drag)
  {{ type = "tube", surface = false, length = 0.35, inner_diameter = 0.054, outer_diameter = 0.056, mass = 0.007446, position = 1.77, name = "motor mount" }},
  # point masses: electronics, recovery gear, ballast (kg at a position)
  {{ type = "point_mass", mass = 0.473499, position = 0.25, name = "nose ballast" }},
  {{ type = "point_mass", mass = 0.936699, position = 0.724, name = "recovery bay" }},
  {{ type = "point_mass", mass = 1.0, position = 1.835, name = "motor retainer" }},
  {{ type = "point_mass", mass = 0.75, position = 1.09, name = "avionics" }},
  {{ type = "point_mass", mass = 0.46, position = 1.372, name = "coupler" }},
  # parachutes: the drogue opens at apogee, the main at [recovery] main_altitude; cd and area (m²), or cd_s
  {{ type = "parachute", role = "drogue", cd = 0.6, area = 0.1447, mass = 0.0, position = 0.47, name = "drogue" }},
  {{ type = "parachute", role = "main", cd = 1.2, area = 1.766, mass = 0.0, position = 0.9, name = "main" }},
]
# the motor: a shipped motor by name (`rocketsim motors` lists them) or file = "my_motor.eng";
# position = nose tip to the motor's front end, m (here flush with the aft end: 2.120 - 0.572)
motor = {{ name = "K660", position = 1.548 }}

[recovery]
main_altitude = 300.0      # m above the pad at which the main opens

# [safety]                 # optional thresholds of the safety warnings (defaults shown)
# min_static_margin = 1.0      # cal at rail exit (low_stability)
# min_rail_exit_speed = 15.0   # m/s (low_rail_exit_speed)
# max_deployment_speed = 30.0  # m/s (fast_deployment)
# max_landing_speed = 9.0      # m/s (hard_landing)
'''


def template_text(file_name: str = "mission.toml") -> str:
    """The template mission, its first comment naming ``file_name``."""
    return TEMPLATE.format(name=file_name)
