# The uncertainty study of Madsen, Heyn & Negrut 2010 (seed 002), sections 5.4-5.5: the M113
# half-vehicle accelerating on dry sand (sprocket speed ramped to 270 deg/s in 1 s, 5 s) on the
# nominal soil of its Table 2 and on 25 Latin-hypercube samples with every soil parameter within
# +-5 % of its nominal value. Outputs: the forward velocity (Figs. 24-27) and the force in one
# shoe's bushing (Figs. 29-31), on the segmented chain, planar (the paper's half-vehicle).
#   grouser sweep m113_sand_lhs -o out/m113_sand_lhs.h5 --plot chassis.vel.x
# `grouser report --only seed002_lhs` runs it and draws the paper's figures; until the library has
# the m113_sand scenario, the report runs a rigid-ground stand-in instead and says so.
name: m113_sand_lhs
description: >-
  M113 (segmented, planar) accelerating on dry sand, sprocket ramped to 270 deg/s in 1 s, 5 s:
  nominal dry sand of seed 002 Table 2 plus 25 Latin-hypercube samples of k_c, k_phi, n, c, phi,
  K and A_u each within [0.95, 1.05] of nominal (seed 002 section 5.4)
scenario: m113_sand
overrides:
  track_model: segmented
  planar: true
  step: 0.25 ms
  output_step: 5 ms
  duration: 5 s
  # The library soil dry_sand written out (a study patches paths inside the soil, so here it must be
  # a mapping, not the name); tests/report/test_registry.py checks it equals library/soils/dry_sand.
  terrain.soil:
    name: dry_sand
    source: Madsen et al. 2010, Table 2
    bekker: {k_c: 999.9, k_phi: 1.5284e6, n: 1.1}
    mohr_coulomb: {c: 1040.0, phi: 0.4887}
    shear_modulus: 0.010
    repetitive: {k0: 0.0, A_u: 5.030e8}
parameters:
  terrain.soil.bekker.k_c: [0.95, 1.05]           # 999.9 N/m^(n+1)
  terrain.soil.bekker.k_phi: [0.95, 1.05]         # 1.5284 MN/m^(n+2)
  terrain.soil.bekker.n: [0.95, 1.05]             # 1.1
  terrain.soil.mohr_coulomb.c: [0.95, 1.05]       # 1040 Pa
  terrain.soil.mohr_coulomb.phi: [0.95, 1.05]     # 0.4887 rad
  terrain.soil.shear_modulus: [0.95, 1.05]        # K = 10 mm
  terrain.soil.repetitive.A_u: [0.95, 1.05]       # 5.030e8 N/m^4
design: {type: lhs, samples: 25, seed: 2010, include_nominal: true}
outputs:
  envelopes: [chassis.vel.x, left.shoe20.bushing.force]
  scalars:
    final_speed: {channel: chassis.vel.x, reduce: final}
    peak_bushing_force: {channel: left.shoe20.bushing.force, reduce: max}
