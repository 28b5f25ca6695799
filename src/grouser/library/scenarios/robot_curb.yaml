# The small tracked robot (library robot) against a 0.20 m curb, 2.2 road wheel diameters: the
# vertical obstacle of the RobSim paper (section 3.1, Fig. 3), where the track, not the wheels,
# lets the robot climb.
name: robot_curb
description: >-
  robot, massless track, a 0.20 m curb 0.4 m ahead: 3 rad/s, 10 s; the vertical obstacle of seed 001 (RobSim, section 3.1, Fig. 3)
vehicle: robot
track_model: massless
terrain: {type: step, start: 0.4 m, height: 0.20 m}
driver: {type: sprocket_speed, left: 3 rad/s, right: 3 rad/s, ramp: 0.5 s}
duration: 10 s
step: 1 ms
output_step: 10 ms
