# The stair robot on a triangle mesh: the library's bridge.obj (a floor, a 26.6 deg ramp 4 m long
# rising 2 m, and a 4 m deck slab), shifted 3.5 m back so the ramp's foot is just ahead of the
# robot's sprocket. Mesh queries go through a box tree (RobSim section 3.2); the deck is a closed
# slab, so only its upward top faces are ground. The robot drives up the ramp onto the deck and
# stops on it before the far edge: sprocket speed 10 rad/s (~1.0 m/s track speed) from 0.5 s
# to 8 s, ramped up and down over half a second.
name: robot_bridge
description: >-
  robot, massless track, mesh terrain (library bridge.obj, shifted 3.5 m back), up the
  26.6 deg ramp onto the deck, 9 s
vehicle: robot
track_model: massless
terrain: {type: mesh, file: bridge.obj, offset: [-3.5 m, 0 m, 0 m]}
driver:
  type: sprocket_speed
  left: {table: [[0, 0], [0.5, 10], [8.0, 10], [8.5, 0]]}
  right: {table: [[0, 0], [0.5, 10], [8.0, 10], [8.5, 0]]}
duration: 9 s
step: 2 ms
output_step: 10 ms
