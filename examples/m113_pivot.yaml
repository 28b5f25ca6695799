# Pivot turn on flat rigid ground: equal and opposite sprocket speeds (the counter-rotation case of
# the farming vehicle paper, section 3.2). Right track forward, left back: the hull turns left
# (positive yaw, ISO 8855) about a point near its centre of mass. The tracks slide sideways under
# the road wheels, so the yaw rate is well below the no-slip 2 v_t / B: with Coulomb friction at
# the road wheels the steady rate is where the friction moments balance (see
# tests/test_examples.py, pivot_yaw_rate).
name: m113_pivot
description: >-
  M113, massless track, flat rigid ground, pivot turn with sprockets at -90 and +90 deg/s
  (1 s ramp), 5 s
vehicle: m113
track_model: massless
terrain: {type: plane}
driver: {type: sprocket_speed, left: -90 deg/s, right: 90 deg/s, ramp: 1 s}
duration: 5 s
step: 5 ms
output_step: 10 ms
