# Straight-line acceleration of the M113 on flat rigid ground: the sprocket speed is ramped to
# 270 deg/s in the first second and held, as in Madsen, Heyn & Negrut 2010 (TR-2010-01), section
# 5.5 (there on soft soil; here on rigid ground, so the hull speed settles at the no-slip track
# speed omega N p / (2 pi) = 4.712 rad/s * 0.2451 m = 1.155 m/s).
name: m113_flat
description: >-
  M113, massless track, flat rigid ground: sprocket speed ramped to 270 deg/s in 1 s and held for
  5 s; the acceleration run of seed 002 (Madsen, Heyn & Negrut 2010, section 5.5) on rigid ground
vehicle: m113
track_model: massless
terrain: {type: plane}
driver: {type: sprocket_speed, left: 270 deg/s, right: 270 deg/s, ramp: 1 s}
duration: 5 s
step: 1 ms
output_step: 5 ms
