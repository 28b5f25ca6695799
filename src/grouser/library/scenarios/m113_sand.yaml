# The acceleration run of Madsen, Heyn & Negrut 2010 (TR-2010-01), sections 5.4-5.5: the M113 on
# the nominal dry sand of its Table 2 (library soil dry_sand), the sprocket speed ramped to
# 270 deg/s in 1 s and held, 5 s; the paper reports the forward velocity (Fig. 24) and the force
# of one shoe's bushing (Fig. 29). Massless track (the sinkage, tractive effort and motion
# resistance channels); for the bushing force run it with the segmented track:
#   grouser run m113_sand --track-model segmented --dt "0.25 ms" -o out/sand_segmented
#   grouser plot out/sand_segmented/result.h5 chassis.vel.x left.shoe20.bushing.force
name: m113_sand
description: >-
  M113, massless track, dry sand (Madsen et al. 2010, Table 2) on flat ground: sprocket speed
  ramped to 270 deg/s in 1 s and held, 5 s; the soft-soil acceleration run of seed 002 (Madsen,
  Heyn & Negrut 2010, sections 5.4-5.5)
vehicle: m113
track_model: massless
terrain: {type: plane, soil: dry_sand}
driver: {type: sprocket_speed, left: 270 deg/s, right: 270 deg/s, ramp: 1 s}
duration: 5 s
step: 5 ms
output_step: 5 ms
