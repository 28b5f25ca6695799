# Ride over rough ground at constant speed, after the ride study of "Real-time simulation of a high
# speed multibody tracked vehicle" (Kim et al., 15 km/h on a rough course): an ISO 8608 class D
# random road (independent left and right wheel paths, seeded) at 15 km/h held by the PI speed
# controller from a rolling start. The library's m113_iso_d runs the same case for 20 s as the
# benchmark; this one is 5 s.
name: m113_iso_d
description: >-
  M113, massless track, ISO 8608 class D rigid road (random seed 0) at a speed-controlled
  15 km/h, 5 s
vehicle: m113
track_model: massless
terrain: {type: iso8608, class: D, length: 60 m, width: 6 m, start: -20 m, seed: 0}
driver: {type: speed, target: 15 km/h}
initial: {speed: 15 km/h}
duration: 5 s
step: 5 ms
output_step: 10 ms
