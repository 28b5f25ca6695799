"""Column layout of the Model's and Workspace's packed arrays.

The kernels receive a handful of 2-D arrays with named columns instead of a tuple of ~100
arrays: Numba passes every array of a tuple through every call as ~7 machine words and
compiles each function against the whole tuple type, so a wide tuple cost ~0.5 us a call and
~1.5 s of compile time a function. Column names are module constants, which Numba folds.
"""
# Model.link (nlink, NLINK): one suspension link (arm + road wheel, or sliding wheel) per row.
L_TYPE = 0            # 0 revolute about the hull's y axis, 1 prismatic
L_PIVOT = 1           # 3: pivot (revolute) or design wheel centre (prismatic), hull frame
L_AXIS = 4            # 3: prismatic direction
L_S = 7               # 6: motion subspace about O, (w; v)
L_MASS = 13
L_COM0 = 14           # 3: centre of mass at q = 0
L_WHEEL0 = 17         # 3: wheel centre at q = 0
L_SIGN = 20           # q * sign = lift (wheel up)
L_K = 21              # spring per unit lift
L_C = 22              # damper
L_PRELOAD = 23        # pushes the wheel down at q = 0
L_LO = 24             # lift limits where the stops act
L_HI = 25
L_STOP_K = 26
L_STOP_C = 27
L_SETTLE = 28         # damping while settling
L_KIND = 29           # L_KIND_ROADWHEEL or L_KIND_IDLER
L_TABLE = 30          # idler with a hydraulic adjuster: first row of its set-point table, else -1
L_TABLE_N = 31        # rows of that table
NLINK = 32

ROLE_SPROCKET, ROLE_ROADWHEEL, ROLE_IDLER, ROLE_ROLLER = 0, 1, 2, 3
# Link rows that are not road wheels: the idler's arm or slide, whose "spring" is the tensioner.
L_KIND_ROADWHEEL, L_KIND_IDLER = 0.0, 1.0

# Model.wheel (nwheel, NWHEEL): the wheels of the track outline, per side front to back.
W_SIDE = 0
W_ROLE = 1            # ROLE_SPROCKET, ROLE_ROADWHEEL or ROLE_IDLER
W_LINK = 2            # link index, -1 when fixed to the hull
W_RADIUS = 3
W_C0 = 4              # 3: centre when fixed to the hull
W_ACTIVE = 7          # takes ground contact in this track model
W_PULL = 8            # 2: (x, z) static pull of the track's pre-tension on the wheel, hull frame (massless)
NWHEEL = 10

# Model.side (2, NSIDE): per track.
S_Y = 0               # lateral position of the track plane
S_NPLANE = 1
S_KAPPA = 2           # RobSim kappa per plane
S_HC = 3              # Hunt-Crossley damping, s/m
S_MU = 4
S_S0 = 5              # friction anchor slip distance
S_TAU = 6             # friction anchor damping time
S_RR = 7              # rolling resistance coefficient
S_REFF = 8            # track speed / sprocket speed, N p / 2 pi (spec/derived.py track_speed_radius)
S_J = 9               # drive inertia about the sprocket axle
S_START = 10          # first wheel row of this side
S_COUNT = 11          # number of wheels
S_SOIL_U0 = 12        # soft soil: hull x of the first node of the track's bottom run
S_WIDTH = 13          # track width (Bekker's b on soil)
NSIDE = 14

# Model.layout (int): sizes and offsets into the state vector.
I_NLINK = 0
I_NWHEEL = 1
I_Q = 2               # link coordinates
I_V = 3               # hull velocity (w; v_O), body frame
I_QD = 4              # link velocities
I_DRIVE = 5           # sprocket angles (2) then speeds (2)
I_CTRL = 6            # speed-controller integral
I_TIME = 7
I_ANCHOR = 8          # friction anchors
I_SIZE = 9
I_FACTITIOUS = 10
I_MAXPLANES = 11
I_MAXPATCHES = 12
I_NSHOE = 13          # shoes of the segmented track (0 for the other models)
I_SHOE = 14           # shoe states, NSHOESTATE per shoe
I_GANCHOR = 15        # ground friction anchors of the shoes, 2 per ground point
I_PLANAR = 16         # 1: the planar half-vehicle (x-z motion only)
I_SOIL = 17           # 1: soft soil on the terrain (Model.soil, Workspace.soil_cells)
I_SOIL_J = 18         # soil shear displacements (massless: 2 per node and plane; segmented: 2 per shoe)
I_SOIL_NODES = 19     # massless on soil: nodes along each track plane's bottom run
I_SOIL_MOVING = 20    # 1: the soil window follows the vehicle
NLAYOUT = 21

# Shoe state (world frame), NSHOESTATE numbers per shoe from Model.layout[I_SHOE].
SH_POS = 0            # 3
SH_QUAT = 3           # 4 (w, x, y, z)
SH_VEL = 7            # 3 world
SH_W = 10             # 3 body-frame angular velocity
NSHOESTATE = 13

# Model.chain (2, NCHAIN): the segmented track of each side.
C_FIRST = 0           # first shoe
C_N = 1               # shoes
C_MASS = 2
C_I = 3               # 3: principal inertia, shoe frame
C_HALF_PITCH = 6      # pins at x = +-C_HALF_PITCH, z = 0 in the shoe frame
C_KB = 7              # 3: bushing translational stiffness (shoe frame)
C_CB = 10             # 3
C_KR = 13             # 3: rotational
C_CR = 16             # 3
C_THETA0 = 19         # zero-torque relative angle about the pin axis
C_PIN_FRICTION = 20
C_KW = 21             # wheel / tooth contact stiffness
C_CW = 22             # its largest damping
C_DMAX = 23           # depth of full damping (eq. 5.1)
C_GUIDE_CLEAR = 24
C_GUIDE_K = 25
C_KG = 26             # ground stiffness per point
C_CG = 27
C_MU = 28
C_GUIDE_H = 29        # guide height above the inner face
C_GUIDE_C = 30        # guide's lateral damping
C_NPT = 31            # ground points per shoe
C_PTS = 32            # 3 x 8: ground points (x, y, z) in the shoe frame
C_TEETH = 56
C_TOOTH_HALF = 57     # tooth half thickness at the pin circle
C_TOOTH_ROOT = 58     # tooth flank from this radius ...
C_TOOTH_TIP = 59      # ... to this one
C_PIN_R = 60
C_PHASE = 61          # sprocket angle of a tooth gap at sprocket angle 0
C_SPROCKET = 62       # wheel row of the sprocket
C_REACH = 63          # broad phase: shoe centre to farthest pin
C_SETTLE = 64         # mass-proportional damping rate while settling, 1/s
C_WHEEL_FIRST = 65    # wheel rows this chain meets: [C_WHEEL_FIRST, +C_WHEEL_N) of Model.chain_wheels
C_WHEEL_N = 66
C_WIDTH = 67
C_NSPAN = 68          # free spans whose tension is recorded
C_SPANS = 69          # 2 x 8: each span's mid-point (x, z), hull frame
C_RIM = 85            # sprocket rim radius for the shoes' inner face
C_PITCH_R = 86        # sprocket pin circle radius
C_KT = 87             # ground friction: tangential stiffness per point
C_CT = 88             # and its damping
NCHAIN = 89
MAX_SPANS = 8
MAX_GROUND_POINTS = 8

# Workspace.shoe (nshoe, KSHOE)
Z_R = 0               # 9: rotation matrix, row-major
Z_F = 9               # 3: force, world
Z_T = 12              # 3: torque, world
Z_BUSH = 15           # 3: force of the bushing to the next shoe, this shoe's frame
Z_TOOTH = 18          # 1: tooth force on the front pin
Z_GROUND = 19         # 1: normal force of the ground on the shoe
Z_WW = 20             # 3: angular velocity, world axes
Z_SINK = 23           # 1: soft soil: sinkage of the shoe, m
Z_CL = 24             # 1: damping on the shoe's own velocity this step, N s/m (integrated implicitly)
Z_CR = 25             # 1: and on its own angular velocity, N m s/rad
KSHOE = 26

# Model.dof (3, 6): free hull DOFs in a run, while settling, and the settling damping.
D_RUN = 0
D_SETTLE = 1
D_DAMP = 2

# Workspace.link (nlink, KLINK)
K_COM = 0             # 3
K_WHEEL = 3           # 3
K_U = 6               # 6: articulated inertia times S
K_C = 12              # 6: velocity-product acceleration
K_D = 18
K_u = 19
K_TAU = 20
K_QDD = 21
K_F = 22              # 6: external spatial force
KLINK = 28

# Workspace.wheel (nwheel, KWHEEL)
X_C = 0               # 3: centre, hull frame
X_V = 3               # 3: velocity (world, in hull axes)
X_F = 6               # 3: normal force from the ground, hull frame
X_LOAD = 9
X_DELTA = 10
X_PAIR = 11           # 7: lower common tangent to the next wheel (nx, nz, t1x, t1z, lx, lz, span)
X_CW = 18             # 3: centre, world (segmented)
X_VW = 21             # 3: velocity, world
X_FW = 24             # 3: force from the shoes, world
X_SINK = 27           # soft soil: sinkage under the wheel (massless), m
X_LO = 28             # segmented: hull-frame x range where shoes may meet the wheel (broad phase)
X_HI = 29
KWHEEL = 30

# Workspace.samples (KSAMP, max_samples): the terrain polyline of one track plane.
P_U = 0
P_W = 1
P_QX = 2              # 3: world points of the terrain query
P_QY = 3
P_QZ = 4
P_QH = 5              # 3: heights and slopes there
P_QGX = 6
P_QGY = 7
KSAMP = 8

# Workspace.side (2, KSIDE)
Y_VT = 0              # track speed
Y_OMEGA_PREV = 1
Y_TORQUE = 2
Y_PULL = 3            # ground force on the track along it (front to back)
Y_NORMAL = 4
Y_TEETH = 5           # torque of the teeth on the sprocket about its axle (segmented)
Y_TENSION = 6         # tensioner force (segmented)
Y_TRACTION = 7        # soft soil: tractive effort, the soil's shear force along the heading
Y_RESIST = 8          # soft soil: motion resistance, the soil's normal force against the heading
Y_SINK = 9            # soft soil: mean sinkage over the loaded contact
Y_AREA = 10           # soft soil: loaded contact area
KSIDE = 11

# Workspace.v6 (KV6, 6) and m6 (KM6, 6, 6), m3 (KM3, 3, 3): hull-level scratch.
V_PA = 0
V_Y = 1
V_T1 = 2
V_T2 = 3
V_T3 = 4
V_FHULL = 5
V_AHULL = 6
KV6 = 7
M_L = 0
M_IA = 1
KM6 = 2
R_HULL = 0
R_LINK = 1
R_I = 2
R_TMP = 3
KM3 = 4

# Workspace.soil_nodes (KNODE, max_nodes): the massless track's bottom run on soft soil, one
# track plane at a time (track/massless_soil.py).
N_W = 0               # bottom of the run, hull z
N_NX = 1              # 2: its unit normal (towards the wheels), hull x-z
N_NZ = 2
N_WHEEL = 3           # wheel row it lies under (arc), or the first wheel of its span; -1: none
N_XI = 4              # fraction along the span (0 at the first wheel), -1 on an arc
N_QX = 5              # 3: world point; terrain height and slopes there
N_QY = 6
N_QZ = 7
N_QH = 8
N_QGX = 9
N_QGY = 10
N_D = 11              # sinkage below the undisturbed surface, m (negative: above it)
N_F = 12              # vertical soil force, N
N_A = 13              # loaded area, m^2
N_JL = 14             # 2: shear displacement at the node before this step's advection
N_JT = 15
KNODE = 16
