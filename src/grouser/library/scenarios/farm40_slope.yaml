# The farming vehicle paper (seed 003, section 3.1): a forward run with a given sprocket speed law
# that starts on level ground and then meets a 20 degree slope; the slip i = 1 - v/v_t rises on
# the slope (the paper's v_t, eq. 9, is omega (r_sprocket + s_track); grouser's is the track's
# own speed, omega N p / (2 pi): report/seed003.py converts). Here the road is a profile:
# level to x = 6 m, then 20 deg (rise tan 20 deg = 0.36397 per metre) for 12 m, then level again.
name: farm40_slope
description: >-
  farm40, massless track: sprocket speed ramped to 4 rad/s in 1 s, level ground then a 20 deg
  slope (profile), 20 s; the flat-then-slope slip case of seed 003 (farming vehicle paper,
  section 3.1)
vehicle: farm40
track_model: massless
terrain:
  type: profile
  # (x, z) m: level, 20 deg up from x = 6 m to x = 18 m (12 m * tan 20 deg = 4.3676 m), level.
  points: [[-20.0, 0.0], [6.0, 0.0], [18.0, 4.3676], [40.0, 4.3676]]
driver: {type: sprocket_speed, left: 4 rad/s, right: 4 rad/s, ramp: 1 s}
duration: 20 s
step: 2 ms
output_step: 10 ms
