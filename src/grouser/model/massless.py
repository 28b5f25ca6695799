"""Columns of the massless track's own arrays (track/massless/, and the wheeled, band and partial
models that step through its kernels): its sizes (Model.massless), the pre-tension's pull on each
wheel (Model.massless_wheel), each side's run on soft soil (Model.massless_side), and its scratch:
the belt's spans between wheels (Workspace.span), the terrain polyline of a track plane
(Workspace.samples) and the bottom run's nodes on soft soil (Workspace.soil_nodes)."""
# Model.massless (MASSLESS_NCOL,) int.
MASSLESS_FACTITIOUS = 0    # 1: the belt between the wheels meets the ground (RobSim's factitious patches); 0: the wheels alone (wheeled)
MASSLESS_MAXPLANES = 1     # track planes a side may have (Model.plane_offset's width)
MASSLESS_MAXPATCHES = 2    # friction patches a track plane may hold (2 anchors each in the state, from LAYOUT_ANCHOR)
MASSLESS_NCOL = 3

# Model.massless_wheel (nwheel, MWHEEL_NCOL): per wheel of the outline.
MWHEEL_PULL = 0            # 2: (x, z) static pull of the track's pre-tension on the wheel, hull frame
MWHEEL_NCOL = 2

# Model.massless_side (2, MSIDE_NCOL): per track, on soft soil (zeros on rigid ground).
MSIDE_SOIL_U0 = 0          # hull x of the first node of the track's bottom run
MSIDE_WIDTH = 1            # track width (Bekker's b)
MSIDE_NCOL = 2

# Workspace.span (nwheel, WS_SPAN_NCOL): row k is the belt's straight span from wheel k to wheel
# k + 1 of a side (none from a side's last wheel), the lower common tangent of their circles
# (track/massless/forces.py _pair_lines), the same for every track plane of the side.
WS_SPAN_NX = 0              # 2: unit normal, towards the wheels, hull x-z
WS_SPAN_NZ = 1
WS_SPAN_T1X = 2             # 2: tangent point on wheel k
WS_SPAN_T1Z = 3
WS_SPAN_LX = 4              # 2: unit direction from wheel k's tangent point to wheel k + 1's
WS_SPAN_LZ = 5
WS_SPAN_LENGTH = 6          # its length, m
WS_SPAN_NCOL = 7

# Workspace.samples (WS_SAMPLE_NROW, max_samples): the terrain polyline of one track plane.
WS_SAMPLE_U = 0
WS_SAMPLE_W = 1
WS_SAMPLE_QX = 2              # 3: world points of the terrain query
WS_SAMPLE_QY = 3
WS_SAMPLE_QZ = 4
WS_SAMPLE_QH = 5              # 3: heights and slopes there
WS_SAMPLE_QGX = 6
WS_SAMPLE_QGY = 7
WS_SAMPLE_NROW = 8

# Workspace.soil_nodes (WS_NODE_NROW, max_nodes): the massless track's bottom run on soft soil, one
# track plane at a time (track/massless_soil.py).
WS_NODE_W = 0               # bottom of the run, hull z
WS_NODE_NX = 1              # 2: its unit normal (towards the wheels), hull x-z
WS_NODE_NZ = 2
WS_NODE_WHEEL = 3           # wheel row it lies under (arc), or the first wheel of its span; -1: none
WS_NODE_XI = 4              # fraction along the span (0 at the first wheel), -1 on an arc
WS_NODE_QX = 5              # 3: world point; terrain height and slopes there
WS_NODE_QY = 6
WS_NODE_QZ = 7
WS_NODE_QH = 8
WS_NODE_QGX = 9
WS_NODE_QGY = 10
WS_NODE_D = 11              # sinkage below the undisturbed surface, m (negative: above it)
WS_NODE_F = 12              # vertical soil force, N
WS_NODE_A = 13              # loaded area, m^2
WS_NODE_JL = 14             # 2: shear displacement at the node before this step's advection
WS_NODE_JT = 15
WS_NODE_NROW = 16
