# Training scene: the M113 on soft soil (library soil dry_sand, Madsen et al. 2010 Table 2), the
# massless track's Bekker sinkage leaving ruts in the soil grid (the console shades them). The
# driver drives straight at 3 rad/s of sprocket; grouser drive hands the sprockets to the operator.
name: m113_soft_soil
description: >-
  M113, massless track, dry sand (Madsen et al. 2010, Table 2): 3 rad/s straight, ruts in the
  soil grid, 30 s; the soft soil of seed 002 (Madsen et al. 2010) as a training scene
vehicle: m113
track_model: massless
terrain: {type: plane, soil: dry_sand}
driver: {type: sprocket_speed, left: 3 rad/s, right: 3 rad/s, ramp: 1 s}
duration: 30 s
step: 2 ms
output_step: 10 ms
