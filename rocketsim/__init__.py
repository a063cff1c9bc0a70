"""rocketsim: 6-DOF flight and parachute recovery of high-power rockets.

Frames (defined once, in :mod:`rocketsim.flight.frames`): world x east, y north, z up in
metres from the pad; body axis z toward the nose; quaternions scalar first, body→world.
"""

__version__ = "0.1.0"
