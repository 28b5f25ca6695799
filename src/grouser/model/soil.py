"""Columns of the soil arrays: the soil parameter row (Model.soil, packed by soil/params.py),
the grid's lattice (Model.soil_grid), its window and its cells' memory (soil/grid.py)."""
# soil params (SOIL_NCOL,): one soil.
SOIL_KC = 0              # Bekker cohesive modulus k_c, N/m^(n+1)
SOIL_KPHI = 1            # Bekker frictional modulus k_phi, N/m^(n+2)
SOIL_N = 2               # Bekker sinkage exponent n
SOIL_C = 3               # cohesion c, Pa
SOIL_TANPHI = 4          # tan(phi), phi the angle of internal shearing resistance
SOIL_K = 5               # Janosi-Hanamoto shear deformation modulus K, m
SOIL_K0 = 6              # unloading slope at z_u = 0, N/m^3
SOIL_AU = 7              # growth of the unloading slope with z_u, N/m^4
SOIL_NCOL = 8

# grid (SOILGRID_NCOL,) float: the lattice.
SOILGRID_X0 = 0              # world x of global cell (0, 0)'s low corner, m
SOILGRID_Y0 = 1
SOILGRID_DX = 2              # cell size along x, m
SOILGRID_DY = 3
SOILGRID_NCOL = 4

# window (SOILWIN_NCOL,) int64: which cells are held.
SOILWIN_NX = 0
SOILWIN_NY = 1
SOILWIN_I0 = 2              # global index of the window's first cell along x
SOILWIN_J0 = 3
SOILWIN_NCOL = 4

# cells (nx * ny, SOILCELL_NCOL) float: the memory.
SOILCELL_ZU = 0              # deepest sinkage reached, m (0: virgin)
SOILCELL_ZS = 1              # depth of the current surface below the undisturbed one, m
SOILCELL_ZUN = 2             # z_u ** n (Bekker's exponent), m^n
SOILCELL_NCOL = 3
