"""Index layout of the kernel's parameter and diagnostics vectors (no numba here).

The compiled dynamics (``rocketsim.flight.dynamics``) read parameters at the ``P_*``
indices and write diagnostics at the ``D_*`` indices; writers and plots read the same
indices, and a segment's kind (:data:`RIGID_BODY`, :data:`UNDER_CANOPY`), without
importing the kernel.
"""

#: How one integrator call ended (its ``status``).
STATUS_EVENT = 0           # a terminal event was reached (its row index is returned)
STATUS_T_END = 1           # the end time was reached
STATUS_MAX_STEPS = 2       # the step budget ran out
STATUS_NON_FINITE = 3      # the state or its derivative stopped being finite
STATUS_STEP_UNDERFLOW = 4  # the step size fell below the representable minimum

#: Event kinds of the integrator's event rows ``(kind, value, direction)``.
EVENT_ALTITUDE = 0           # altitude above the pad z − value
EVENT_VERTICAL_MOMENTUM = 1  # vertical momentum P_z − value
EVENT_RAIL_TRAVEL = 2        # distance travelled up the rail − value
EVENT_TIME = 3               # flight time t − value

#: ``Segment.kind`` (the integrator's ``kind``): which equations a phase is flown with.
RIGID_BODY = 6      # 6-DOF rigid body: 13 states (position, attitude quaternion, momentum, angular momentum)
UNDER_CANOPY = 3    # 3-DOF point mass under canopy: 6 states (position, momentum)

# Parameter vector layout of the 6-DOF phase.
P_AREF = 0          # reference area, m²
P_LREF = 1          # Reynolds length (rocket length), m
P_CNA = 2           # normal-force slope, 1/rad (multipliers applied)
P_XCP = 3           # centre of pressure from the nose tip, m
P_CNA_SPREAD = 4    # Σ CNa_i (x_i − x_cp)², m² (pitch damping beyond the CP term)
P_THRUST_MULT = 5   # thrust multiplier
P_T_IGNITION = 6    # flight time at which the time table's t = 0 falls, s
P_SITE_ALT = 7      # pad altitude above mean sea level, m
P_RAIL_LEN = 8      # rail length, m
P_RAIL_DIR = 9      # 9, 10, 11: unit vector up the rail
P_RAIL_ORIGIN = 12  # 12, 13, 14: position at the start of the rail
P_ON_RAIL = 15      # 1.0 while constrained to the rail
P_DRAG_MODE = 16    # rocketsim.aero.interface.DRAG_*: Cd(α, Re) table, constant, Cd(Mach), build-up Cd(Mach, Re)
P_CD_MULT = 17      # drag multiplier
P_CD_CONST = 18     # constant Cd for mode 1
P_G0 = 19           # gravity at mean sea level, m/s²
P_R_EARTH = 20      # Earth radius for g(h), m
P_NF_MODE = 21      # rocketsim.aero.interface.NF_*: CNa × Mach factor at P_XCP, or build-up CNa(M), Xcp(M) rows
P_MASS = 22         # (3-DOF) stage mass, kg
P_CROSS_CN = 23     # build-up body crossflow normal-force coefficient per sin²α (reference area)
P_CROSS_X = 24      # where it acts, m from the nose tip
N_PARAMS = 26

#: Columns of the diagnostics vector filled by :func:`evaluate6` (flight variables).
D_AXIS = 0          # 0..2 rocket axis (world)
D_VEL = 3           # 3..5 ground velocity
D_OMEGA = 6         # 6..8 angular velocity (world)
D_ACC = 9           # 9..11 linear acceleration
D_ALPHA = 15        # angle of attack at the CG, rad
D_ALPHA_CP = 16     # angle of attack at the CP, rad
D_LEVER = 17        # moment arm x_cp − x_cg, m
D_FORCE = 18        # 18..20 total force, N
D_TORQUE = 21       # 21..23 total moment, N·m
D_THRUST = 24
D_MASS = 25
D_CG = 26
D_INERTIA = 27      # 27..29 Ixx, Iyy, Izz
D_WIND = 30         # 30..32 air velocity
D_RHO = 33
D_TEMP = 34
D_MACH = 35
D_CD = 36
D_RE = 37
D_QDYN = 38
N_DIAG = 40
