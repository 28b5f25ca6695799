# The acceleration run of Madsen, Heyn & Negrut 2010 (TR-2010-01), sections 5.4-5.5, on soft soil:
# the M113 on the nominal dry sand of its Table 2 (library soil dry_sand: Bekker k_c 999.9,
# k_phi 1.5284e6, n 1.1; c 1040 Pa, phi 0.4887 rad, K 10 mm; repetitive loading A_u 5.03e8),
# sprocket speed ramped to 270 deg/s in 1 s and held, 5 s. Massless track by default; the
# segmented chain (shoe bushing forces, as the paper's Fig. 29) with --track-model segmented
# and a step the build allows for it (--dt "0.25 ms").
name: m113_sand
description: M113 on dry sand, sprocket speed ramped to 270 deg/s in 1 s, 5 s (seed 002 section 5.5)
vehicle: m113
track_model: massless
terrain: {type: plane, soil: dry_sand}
driver: {type: sprocket_speed, left: 270 deg/s, right: 270 deg/s, ramp: 1 s}
duration: 5 s
step: 5 ms
output_step: 10 ms
