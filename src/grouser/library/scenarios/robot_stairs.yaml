# The small tracked robot of the RobSim paper ("Real-time model for simulation of tracked
# vehicles", seed 001) climbing a flight of stairs on the massless track model (its penetration-
# area force with factitious irregularities between the wheels). Stairs of rise 0.17 m and run
# 0.28 m, the size the robot's geometry is laid out for (library/vehicles/robot.yaml).
name: robot_stairs
description: >-
  robot, massless track: climbs 6 stairs of rise 0.17 m and run 0.28 m at a sprocket speed of
  3 rad/s (about 0.3 m/s), 14 s; the stairs scene of seed 001 (RobSim, Fig. 2)
vehicle: robot
track_model: massless
terrain: {type: stairs, start: 0.6 m, rise: 0.17 m, run: 0.28 m, steps: 6, landing: 3 m}
driver: {type: sprocket_speed, left: 3 rad/s, right: 3 rad/s, ramp: 0.5 s}
duration: 14 s
step: 1 ms
output_step: 10 ms
