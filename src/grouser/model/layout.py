"""Column layout of the Model's and Workspace's packed arrays shared by every track model (the
hull, links, wheels, sides, state layout and hull-level scratch); the segmented chain's columns are
in model/segmented.py, the massless track's in model/massless.py, the band's in model/band.py,
the soil's in model/soil.py. A column that only one track model reads lives in that model's
arrays, not here.

The kernels receive a handful of 2-D arrays with named columns instead of a tuple of ~100
arrays: Numba passes every array of a tuple through every call as ~7 machine words and
compiles each function against the whole tuple type, so a wide tuple cost ~0.5 us a call and
~1.5 s of compile time a function. Column names are module constants, which Numba folds.
"""
# Model.link (nlink, LINK_NCOL): one suspension link (arm + road wheel, or sliding wheel) per row.
LINK_TYPE = 0            # 0 revolute about the hull's y axis, 1 prismatic
LINK_PIVOT = 1           # 3: pivot (revolute) or design wheel centre (prismatic), hull frame
LINK_AXIS = 4            # 3: prismatic direction
LINK_S = 7               # 6: motion subspace about O, (w; v)
LINK_MASS = 13
LINK_COM0 = 14           # 3: centre of mass at q = 0
LINK_WHEEL0 = 17         # 3: wheel centre at q = 0
LINK_SIGN = 20           # q * sign = lift (wheel up)
LINK_K = 21              # spring per unit lift
LINK_C = 22              # damper
LINK_PRELOAD = 23        # pushes the wheel down at q = 0
LINK_LO = 24             # lift limits where the stops act
LINK_HI = 25
LINK_STOP_K = 26
LINK_STOP_C = 27
LINK_SETTLE = 28         # damping while settling
LINK_KIND = 29           # LINK_KIND_ROADWHEEL or LINK_KIND_IDLER
LINK_TABLE = 30          # idler with a hydraulic adjuster: first row of its set-point table, else -1
LINK_TABLE_N = 31        # rows of that table
LINK_NCOL = 32

ROLE_SPROCKET, ROLE_ROADWHEEL, ROLE_IDLER, ROLE_ROLLER = 0, 1, 2, 3
# Link rows that are not road wheels: the idler's arm or slide, whose "spring" is the tensioner.
LINK_KIND_ROADWHEEL, LINK_KIND_IDLER = 0.0, 1.0

# Model.wheel (nwheel, WHEEL_NCOL): the wheels of the track outline, per side front to back.
WHEEL_SIDE = 0
WHEEL_ROLE = 1            # ROLE_SPROCKET, ROLE_ROADWHEEL or ROLE_IDLER
WHEEL_LINK = 2            # link index, -1 when fixed to the hull
WHEEL_RADIUS = 3
WHEEL_C0 = 4              # 3: centre when fixed to the hull
WHEEL_ACTIVE = 7          # takes ground contact in this track model
WHEEL_NCOL = 8

# Model.side (2, SIDE_NCOL): per track.
SIDE_Y = 0               # lateral position of the track plane
SIDE_NPLANE = 1
SIDE_KAPPA = 2           # RobSim kappa per plane
SIDE_HC = 3              # Hunt-Crossley damping, s/m
SIDE_MU = 4
SIDE_S0 = 5              # friction anchor slip distance
SIDE_TAU = 6             # friction anchor damping time
SIDE_RR = 7              # rolling resistance coefficient
SIDE_REFF = 8            # track speed / sprocket speed, N p / 2 pi (spec/derived.py track_speed_radius)
SIDE_J = 9               # drive inertia about the sprocket axle
SIDE_START = 10          # first wheel row of this side
SIDE_COUNT = 11          # number of wheels
SIDE_NCOL = 12

# Model.layout (int): sizes and offsets into the state vector.
LAYOUT_NLINK = 0
LAYOUT_NWHEEL = 1
LAYOUT_Q = 2               # link coordinates
LAYOUT_V = 3               # hull velocity (w; v_O), body frame
LAYOUT_QD = 4              # link velocities
LAYOUT_DRIVE = 5           # sprocket angles (2) then speeds (2)
LAYOUT_CTRL = 6            # the driver's memory, CTRL_* below
LAYOUT_TIME = 7
LAYOUT_ANCHOR = 8          # friction anchors
LAYOUT_SIZE = 9
LAYOUT_NSHOE = 10          # shoes of the segmented track (0 for the other models)
LAYOUT_SHOE = 11           # shoe states, SHOE_NSTATE per shoe
LAYOUT_GANCHOR = 12        # ground friction anchors of the shoes, 2 per ground point
LAYOUT_PLANAR = 13         # 1: the planar half-vehicle (x-z motion only)
LAYOUT_SOIL = 14           # 1: soft soil on the terrain (Model.soil, Workspace.soil_cells)
LAYOUT_SOIL_J = 15         # soil shear displacements (massless: 2 per node and plane; segmented: 2 per shoe)
LAYOUT_SOIL_NODES = 16     # massless on soil: nodes along each track plane's bottom run
LAYOUT_SOIL_MOVING = 17    # 1: the soil window follows the vehicle
LAYOUT_IMPLICIT = 18       # 1: the linearly implicit step (scenario integrator: implicit; chassis/implicit.py)
LAYOUT_NCOL = 19

# The driver's memory in the state vector, from LAYOUT_CTRL (sim/drive.py): the speed
# controller's integral (m), the heading hold's integral of its error (rad s) and how far its held
# heading has turned (rad), and 1 + the path segment the path follower found nearest (0: none yet).
CTRL_SPEED_I = 0
CTRL_HEADING_I = 1
CTRL_TURNED = 2
CTRL_SEGMENT = 3

# Model.dof (3, 6): free hull DOFs in a run, while settling, and the settling damping.
DOF_RUN = 0
DOF_SETTLE = 1
DOF_DAMP = 2

# Workspace.link (nlink, WS_LINK_NCOL)
WS_LINK_COM = 0             # 3
WS_LINK_WHEEL = 3           # 3
WS_LINK_U = 6               # 6: articulated inertia times S
WS_LINK_C = 12              # 6: velocity-product acceleration
WS_LINK_D = 18
K_u = 19
WS_LINK_TAU = 20
WS_LINK_QDD = 21
WS_LINK_F = 22              # 6: external spatial force
WS_LINK_AHJ = 28            # 6: implicit step: the hull-joint column of its iteration matrix
WS_LINK_AJJ = 34            # implicit step: the joint's diagonal entry
WS_LINK_RJ = 35             # implicit step: the joint's right-hand side, then its velocity correction
WS_LINK_NCOL = 36

# Workspace.wheel (nwheel, WS_WHEEL_NCOL)
WS_WHEEL_C = 0               # 3: centre, hull frame
WS_WHEEL_V = 3               # 3: velocity (world, in hull axes)
WS_WHEEL_F = 6               # 3: normal force from the ground, hull frame
WS_WHEEL_LOAD = 9
WS_WHEEL_DELTA = 10
WS_WHEEL_KN = 11             # 3: (xx, xz, zz) the ground contact's stiffness, hull x-z, N/m (implicit step)
WS_WHEEL_CN = 14             # 3: (xx, xz, zz) its damping, N s/m
WS_WHEEL_NCOL = 17

# Workspace.side (2, WS_SIDE_NCOL)
WS_SIDE_VT = 0              # track speed
WS_SIDE_OMEGA_PREV = 1
WS_SIDE_TORQUE = 2
WS_SIDE_PULL = 3            # ground force on the track along it (front to back)
WS_SIDE_NORMAL = 4
WS_SIDE_TEETH = 5           # torque of the teeth on the sprocket about its axle (segmented)
WS_SIDE_TENSION = 6         # tensioner force (segmented)
WS_SIDE_TRACTION = 7        # soft soil: tractive effort, the soil's shear force along the heading
WS_SIDE_RESIST = 8          # soft soil: motion resistance, the soil's normal force against the heading
WS_SIDE_SINK = 9            # soft soil: mean sinkage over the loaded contact
WS_SIDE_AREA = 10           # soft soil: loaded contact area
WS_SIDE_FED = 11            # row 0 only: 1 once a driver has fed the vehicle since the phase began
WS_SIDE_NCOL = 12

# Workspace.v6 (WS_V6_NROW, 6) and m6 (WS_M6_NROW, 6, 6), m3 (WS_M3_NROW, 3, 3): hull-level scratch.
WS_V6_PA = 0
WS_V6_Y = 1
WS_V6_T1 = 2
WS_V6_T2 = 3
WS_V6_T3 = 4
WS_V6_FHULL = 5
WS_V6_AHULL = 6
WS_V6_R = 7                 # implicit step: the hull's right-hand side
WS_V6_DV = 8                # implicit step: the hull's velocity correction
WS_V6_NROW = 9
WS_M6_L = 0
WS_M6_IA = 1
WS_M6_A = 2                 # implicit step: the hull block of the iteration matrix, then its Schur complement
WS_M6_NROW = 3
WS_M3_HULL = 0
WS_M3_LINK = 1
WS_M3_I = 2
WS_M3_TMP = 3
WS_M3_NROW = 4

# What the step kernel is compiled for (sim/step.py): one entry kernel per kind, each compiling
# only the force kernels its kind reaches. A compile-time constant, never a column.
KIND_RIGID = 0            # massless or wheeled on rigid ground
KIND_SOIL = 1             # massless on soft soil
KIND_SEGMENTED = 2        # segmented chain on rigid ground
KIND_SEGMENTED_SOIL = 3   # segmented chain on soft soil

# Model.drawbar (NDRAWBAR,): the drawbar's row (zeros: no drawbar; chassis/drawbar.py).
DB_ON = 0             # DB_FORCE or DB_TOW with a drawbar, 0 without
DB_HITCH = 1          # 3: hitch point, hull frame
DB_TABLE = 4          # first row of its force table in Model.tables
DB_TABLE_N = 5        # rows of that table
DB_SPEED = 6          # tow: the towing point's speed along the line of pull, m/s
DB_DAMP = 7           # tow: the coupling's damping, N s/m
DB_RAMP = 8           # tow: the time over which the towing point's speed ramps up from 0, s
NDRAWBAR = 9
DB_FORCE, DB_TOW = 1.0, 2.0

# Workspace.drawbar (KDRAWBAR,): what the step computed, for the recorder (chassis/drawbar.py).
WB_FORCE = 0
WB_POWER = 1
KDRAWBAR = 2

# Model.limit (LIMIT_NCOL,): the run's sanity limits, far beyond what the vehicle can do
# (compiler/pack.py limit_row says how each is set); sim/step.py _diverged stops a run that
# passes one. LIMIT_POS0 and LIMIT_E0 are the energy check's reference, set where a phase starts
# (sim/run.py prepare: placed, then settled).
LIMIT_HULL_SPEED = 0     # m/s, the hull reference point's speed
LIMIT_SPIN = 1           # rad/s, the hull's angular speed
LIMIT_TRACK_SPEED = 2    # m/s, each side's track speed omega r_eff
LIMIT_TORQUE = 3         # N m, an applied sprocket torque (torque driver)
LIMIT_SHOE_SPEED = 4     # m/s, a shoe's speed (segmented)
LIMIT_SHOE_SPIN = 5      # rad/s, a shoe's angular speed (segmented)
LIMIT_LINK_RATE = 6      # rad/s or m/s, a suspension or idler link's joint rate
LIMIT_UNDRIVEN = 7       # 1: no drawbar, so with no driver nothing feeds the vehicle energy
LIMIT_MASS_RATIO = 8     # the whole vehicle's mass over the hull's
LIMIT_SLACK = 9          # J/kg the hull's kinetic energy may exceed what it could have gained
LIMIT_POS0 = 10          # 3: hull reference point at the phase's start, world, m
LIMIT_E0 = 13            # J/kg: the hull's kinetic energy at the phase's start
LIMIT_CMD = 14           # m/s: the fastest drive speed the scenario's driver asks for
LIMIT_CAP = 15           # m/s: the driven limits' most, where a live input asks for more
LIMIT_NCOL = 16
# The driven limits over the fastest speed the driver asks for (a live one's too).
DRIVE_MARGIN = 10.0

# What ran away: sim/step.py run_steps' status (0: OK), sim/run.py names each.
RUNAWAY_VELOCITY = 1     # a velocity not finite (or past 1e3: the shoes, the links)
RUNAWAY_HULL_SPEED = 2
RUNAWAY_SPIN = 3
RUNAWAY_TRACK_SPEED = 4
RUNAWAY_TORQUE = 5
RUNAWAY_ENERGY = 6
RUNAWAY_SHOE = 7
RUNAWAY_LINK = 8
