# What `make demo` and `grouser demo` run: an M113 on the massless track crossing rough rigid
# ground at a held 15 km/h, as in the ride study of seed 000 ("Real-time simulation of a high
# speed multibody tracked vehicle", Kim et al.: Profile IV road at 15 km/h), on an ISO 8608
# class D road instead of the paper's measured profile.
name: demo
description: >-
  M113, massless track, ISO 8608 class D rough rigid road (random seed 0), from rest to a
  speed-controlled 15 km/h, 10 s; after the ride study of seed 000 (Kim et al., 15 km/h on a
  rough course)
vehicle: m113
track_model: massless
terrain: {type: iso8608, class: D, length: 80 m, width: 6 m, start: -20 m, seed: 0}
driver: {type: speed, target: 15 km/h, ramp: 2 s}
duration: 10 s
step: 2 ms
output_step: 20 ms
