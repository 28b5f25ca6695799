# Seed 000's off-line model (Kim et al., "Real-time simulation of a high speed multibody tracked
# vehicle"): the planar half of the ~50 t vehicle with its segmented track (76 links), held at
# 15 km/h over a rough road for 35 s. The paper's Profile IV course is not published; an ISO 8608
# class D road stands in for it. Channels of its Figs. 9-18: chassis.pitch, chassis.acc.z,
# left.arm1.acc.z, left.tensioner.force, left.roadwheel1..6.pos.z.
name: hsv50_ride
description: hsv50 planar half-vehicle, segmented track, 15 km/h over an ISO 8608 class D road for 35 s (seed 000's ride)
vehicle: hsv50
track_model: segmented
planar: true
terrain: {type: iso8608, class: D, length: 200 m, width: 4 m, start: -20 m, seed: 3}
driver: {type: speed, target: 15 km/h}
initial: {speed: 15 km/h}
duration: 35 s
step: 0.33 ms
output_step: 5 ms
