"""Columns of the segmented track: the shoes' state, the chain's parameters (Model.chain) and
the shoes' scratch (Workspace.shoe). Constants, which Numba folds."""
# Shoe state (world frame), SHOE_NSTATE numbers per shoe from Model.layout[LAYOUT_SHOE].
SHOE_POS = 0            # 3
SHOE_QUAT = 3           # 4 (w, x, y, z)
SHOE_VEL = 7            # 3 world
SHOE_W = 10             # 3 body-frame angular velocity
SHOE_NSTATE = 13
# Shoe soil state from Model.layout[LAYOUT_SOIL_J], SHOE_SOIL_NSTATE per shoe (soil/shoe.py): the
# shear spring's stretch along the shoe's heading and across it (m), the slip since first contact
# (m).
SHOE_SOIL_NSTATE = 3

# Model.chain (2, CHAIN_NCOL): the segmented track of each side.
CHAIN_FIRST = 0           # first shoe
CHAIN_N = 1               # shoes
CHAIN_MASS = 2
CHAIN_I = 3               # 3: principal inertia, shoe frame
CHAIN_HALF_PITCH = 6      # pins at x = +-CHAIN_HALF_PITCH, z = 0 in the shoe frame
CHAIN_KB = 7              # 3: bushing translational stiffness (shoe frame)
CHAIN_CB = 10             # 3
CHAIN_KR = 13             # 3: rotational
CHAIN_CR = 16             # 3
CHAIN_THETA0 = 19         # zero-torque relative angle about the pin axis
CHAIN_PIN_FRICTION = 20
CHAIN_KW = 21             # wheel / tooth contact stiffness
CHAIN_CW = 22             # its largest damping
CHAIN_DMAX = 23           # depth of full damping (eq. 5.1)
CHAIN_GUIDE_CLEAR = 24
CHAIN_GUIDE_K = 25
CHAIN_KG = 26             # ground stiffness per point
CHAIN_CG = 27
CHAIN_MU = 28
CHAIN_GUIDE_H = 29        # guide height above the inner face
CHAIN_GUIDE_C = 30        # guide's lateral damping
CHAIN_NPT = 31            # ground points per shoe
CHAIN_PTS = 32            # 3 x 8: ground points (x, y, z) in the shoe frame
CHAIN_TEETH = 56
CHAIN_TOOTH_HALF = 57     # tooth half thickness at the pin circle
CHAIN_TOOTH_ROOT = 58     # tooth flank from this radius ...
CHAIN_TOOTH_TIP = 59      # ... to this one
CHAIN_PIN_R = 60
CHAIN_PHASE = 61          # sprocket angle of a tooth gap at sprocket angle 0
CHAIN_SPROCKET = 62       # wheel row of the sprocket
CHAIN_REACH = 63          # broad phase: shoe centre to farthest pin
CHAIN_SETTLE = 64         # mass-proportional damping rate while settling, 1/s
CHAIN_WHEEL_FIRST = 65    # wheel rows this chain meets: [CHAIN_WHEEL_FIRST, +CHAIN_WHEEL_N) of Model.chain_wheels
CHAIN_WHEEL_N = 66
CHAIN_WIDTH = 67
CHAIN_NSPAN = 68          # free spans whose tension is recorded
CHAIN_SPANS = 69          # 2 x 8: each span's mid-point (x, z), hull frame
CHAIN_RIM = 85            # sprocket rim radius for the shoes' inner face
CHAIN_PITCH_R = 86        # sprocket pin circle radius
CHAIN_KT = 87             # ground friction: tangential stiffness per point
CHAIN_CT = 88             # and its damping
CHAIN_NCOL = 89
MAX_SPANS = 8
MAX_GROUND_POINTS = 8

# Workspace.shoe (nshoe, WS_SHOE_NCOL)
WS_SHOE_R = 0               # 9: rotation matrix, row-major
WS_SHOE_F = 9               # 3: force, world
WS_SHOE_T = 12              # 3: torque, world
WS_SHOE_BUSH = 15           # 3: force of the bushing to the next shoe, this shoe's frame
WS_SHOE_TOOTH = 18          # 1: tooth force on the front pin
WS_SHOE_GROUND = 19         # 1: normal force of the ground on the shoe
WS_SHOE_WW = 20             # 3: angular velocity, world axes
WS_SHOE_SINK = 23           # 1: soft soil: sinkage of the shoe, m
WS_SHOE_CL = 24             # 1: damping on the shoe's own velocity this step, N s/m (integrated implicitly)
WS_SHOE_CR = 25             # 1: and on its own angular velocity, N m s/rad
WS_SHOE_NCOL = 26

# Workspace.chain_wheel (nwheel, WS_CWHEEL_NCOL): the wheels as the shoes meet them (world frame).
WS_CWHEEL_C = 0             # 3: centre, world
WS_CWHEEL_V = 3             # 3: velocity, world
WS_CWHEEL_F = 6             # 3: force from the shoes (and the sprocket's teeth), world
WS_CWHEEL_LO = 9            # hull-frame x range where shoes may meet the wheel (broad phase)
WS_CWHEEL_HI = 10
WS_CWHEEL_NCOL = 11
