# Pivot (counter-rotation) turn of the M113 on flat rigid ground: equal and opposite sprocket
# speeds, as in the counter-rotation case of the farming vehicle paper (seed 003, section 3.2),
# which turns 360 deg about a point near the centre of mass. Right track forward, left back: the
# hull turns left (positive yaw, ISO 8855). The tracks slide sideways under the road wheels, so the
# yaw rate (~0.30 rad/s) is well below the no-slip 2 v_t / B = 0.47 rad/s; 22 s make a full turn.
name: m113_pivot
description: >-
  M113, massless track, flat rigid ground: pivot turn with counter-rotating sprockets (left -90,
  right +90 deg/s after a 1 s ramp), a full 360 deg turn in 22 s; the counter-rotation case of
  seed 003 (farming vehicle paper, section 3.2)
vehicle: m113
track_model: massless
terrain: {type: plane}
driver: {type: sprocket_speed, left: -90 deg/s, right: 90 deg/s, ramp: 1 s}
duration: 22 s
step: 1 ms
output_step: 10 ms
