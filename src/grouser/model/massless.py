"""Columns of the massless track's scratch: the terrain polyline of a track plane
(Workspace.samples) and the bottom run's nodes on soft soil (Workspace.soil_nodes)."""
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
