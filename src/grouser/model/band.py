"""Columns of the band track's arrays (track/band/forces.py): the belt's loop of circles per side,
its rest length and stretch stiffness, and the top run's sag as a table of its tension."""
# Model.band (2, BAND_NCOL): one row per side; BAND_N = 0 where a side has no band.
BAND_N = 0             # circles in the loop
BAND_ORIENT = 1        # +1: the loop runs counter-clockwise in the hull's x-z plane (x forward, z up); -1: clockwise
BAND_REST = 2          # rest length of the loop, m
BAND_K = 3             # stretch stiffness: tension per unit strain, N
BAND_TAU = 4           # Kelvin-Voigt time constant of the stretch, s (bushing damping / stiffness)
BAND_MPRIME = 5        # the belt's mass per metre, kg/m (its centripetal load round the wraps)
BAND_LNT0 = 6          # first ln T of the sag table, ln N
BAND_DLNT = 7          # its spacing in ln T
BAND_NSAG = 8          # rows of the sag table
BAND_LNT_START = 9     # ln of the static tension: where the tension's Newton iteration starts
BAND_NCOL = 10

# Model.band_circle (2, MAX_CIRCLES, BANDC_NCOL): the loop's circles in wrap order.
BANDC_ROW = 0          # wheel row (Model.wheel) whose centre it is, -1 for a roller fixed in the hull
BANDC_X = 1            # 2: roller centre, hull frame (x, z)
BANDC_Z = 2
BANDC_R = 3            # radius of the pins' circle round it, m
BANDC_PITCHES = 4      # links round it when its wrap is a polygon of links (partial): pins at 2 pi / n; 0: smooth
BANDC_TRAVEL = 5       # pin angle per radian of sprocket: 1 on the sprocket, r_eff / r on the idler
BANDC_NCOL = 6
MAX_CIRCLES = 20

# Workspace.band (2, MAX_CIRCLES, WS_BAND_NCOL): the spans from circle i to i + 1 this step.
WS_BAND_DX = 0         # 2: unit direction
WS_BAND_DZ = 1
WS_BAND_L = 2          # length
WS_BAND_CX = 3         # 2: circle i's centre, hull frame
WS_BAND_CZ = 4
WS_BAND_TURN = 5       # the angle the belt turns through round circle i (signed), rad
WS_BAND_SPARE = 6
WS_BAND_VX = 7         # 2: circle i's velocity relative to the hull, hull frame
WS_BAND_VZ = 8
WS_BAND_NX = 9         # 2: the span's outward unit normal
WS_BAND_NZ = 10
WS_BAND_NCOL = 11

# Workspace.band_side (2, WS_BANDSIDE_NCOL): per side.
WS_BANDSIDE_T = 0      # the band's tension, N (its stretch's and its damping's)
WS_BANDSIDE_LENGTH = 1  # the loop's length round the circles, m
WS_BANDSIDE_SAG = 2    # the top run's sag: how much longer it is than straight, m
WS_BANDSIDE_NCOL = 3
