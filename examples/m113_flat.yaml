# Straight-line acceleration on flat rigid ground: the sprocket speed is ramped to 270 deg/s in the
# first second and then held, as in Madsen, Heyn & Negrut 2010 (TR-2010-01), section 5.5. On rigid
# ground the tracks barely slip once the ramp is over, so the hull settles at the track speed
# v_t = omega N p / (2 pi) = 4.712 rad/s * 10 * 0.154 m / (2 pi) = 1.155 m/s (10 pitches a turn
# of the 10-tooth sprocket).
name: m113_flat
description: M113, massless track, flat rigid ground, sprocket speed ramped to 270 deg/s in 1 s, 3 s
vehicle: m113
track_model: massless
terrain: {type: plane}
driver: {type: sprocket_speed, left: 270 deg/s, right: 270 deg/s, ramp: 1 s}
duration: 3 s
step: 5 ms
output_step: 10 ms
