# Training scene for the small tracked robot (library robot) after the RobSim paper's (Fig. 2):
# an urban course as a triangle mesh (robot_urban_course.obj beside this file, whose header lists
# it): a 0.10 m curb up and down, 4 stairs up and 4 down (rise 0.17 m, run 0.28 m), a 0.15 m
# vertical obstacle, a 15 deg ramp onto a 0.4 m bridge with a 0.25 m gap, a ramp down and a
# patch of rubble. The driver below drives it straight through at 3 rad/s (~0.27 m/s of track);
# grouser drive hands the sprockets to the operator.
name: robot_urban_course
description: >-
  robot, massless track, urban course (mesh): curb, 4 stairs up and down, vertical obstacle,
  ramp onto a bridge with a gap, rubble; 3 rad/s straight through, 90 s; a training scene of seed 001 (RobSim, Fig. 2)
vehicle: robot
track_model: massless
terrain: {type: mesh, file: robot_urban_course.obj}
driver: {type: sprocket_speed, left: 3 rad/s, right: 3 rad/s, ramp: 0.5 s}
duration: 90 s
step: 1 ms
output_step: 10 ms
