# Straight-line acceleration on flat rigid ground: the sprocket speed is ramped to 270 deg/s in the
# first second and then held, as in Madsen, Heyn & Negrut 2010 (TR-2010-01), section 5.5. On rigid
# ground the tracks barely slip once the ramp is over, so the hull settles at the track speed
# v_t = omega*(r_sprocket + track thickness) = 4.712 rad/s * (0.2605 + 0.06) m = 1.510 m/s
# (farming vehicle paper, eq. 9).
name: m113_flat
description: M113, massless track, flat rigid ground, sprocket speed ramped to 270 deg/s in 1 s, 3 s
vehicle: m113
track_model: massless
terrain: {type: plane}
driver: {type: sprocket_speed, left: 270 deg/s, right: 270 deg/s, ramp: 1 s}
duration: 3 s
step: 5 ms
output_step: 10 ms
