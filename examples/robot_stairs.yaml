# The small tracked robot of the RobSim paper ("Real-time model for simulation of tracked
# vehicles") climbing stairs on the massless track model (penetration-area forces, factitious
# irregularities between the wheels): 3 steps of rise 0.17 m and run 0.28 m, the size the robot
# is laid out for (library/vehicles/robot.yaml), from x = 0.3 m, ahead of its sprocket. At ~0.5 m/s
# the robot should be up on the landing, level, well before the end of the run, its centre of
# mass 3 * 0.17 m = 0.51 m higher than at the start.
name: robot_stairs
description: >-
  robot, massless track, 3 stairs of rise 0.17 m and run 0.28 m at a sprocket speed of
  5 rad/s (~0.5 m/s), 8 s
vehicle: robot
track_model: massless
terrain: {type: stairs, start: 0.3 m, rise: 0.17 m, run: 0.28 m, steps: 3, landing: 3 m}
driver: {type: sprocket_speed, left: 5 rad/s, right: 5 rad/s, ramp: 0.5 s}
duration: 8 s
step: 2 ms
output_step: 10 ms
