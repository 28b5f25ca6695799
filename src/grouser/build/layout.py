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
NLINK = 29

ROLE_SPROCKET, ROLE_ROADWHEEL, ROLE_IDLER = 0, 1, 2

# Model.wheel (nwheel, NWHEEL): the wheels of the track outline, per side front to back.
W_SIDE = 0
W_ROLE = 1            # ROLE_SPROCKET, ROLE_ROADWHEEL or ROLE_IDLER
W_LINK = 2            # link index, -1 when fixed to the hull
W_RADIUS = 3
W_C0 = 4              # 3: centre when fixed to the hull
W_ACTIVE = 7          # takes ground contact in this track model
NWHEEL = 8

# Model.side (2, NSIDE): per track.
S_Y = 0               # lateral position of the track plane
S_NPLANE = 1
S_KAPPA = 2           # RobSim kappa per plane
S_HC = 3              # Hunt-Crossley damping, s/m
S_MU = 4
S_S0 = 5              # friction anchor slip distance
S_TAU = 6             # friction anchor damping time
S_RR = 7              # rolling resistance coefficient
S_REFF = 8            # sprocket radius + track thickness
S_J = 9               # drive inertia about the sprocket axle
S_START = 10          # first wheel row of this side
S_COUNT = 11          # number of wheels
NSIDE = 12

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
NLAYOUT = 13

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
KWHEEL = 18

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
KSIDE = 5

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
