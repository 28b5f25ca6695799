# The benchmark ride case: the M113 on the massless track holding 15 km/h for 20 s over an ISO 8608
# class D random road (independent left and right wheel paths, seeded). Seed 000 ("Real-time
# simulation of a high speed multibody tracked vehicle", Kim et al.) drives its vehicle at a
# constant 15 km/h over a rough Profile IV course; ISO 8608 class D stands in for that profile.
name: m113_iso_d
description: >-
  M113, massless track, ISO 8608 class D rigid road (random seed 0) at a speed-controlled
  15 km/h from a rolling start, 20 s; the constant-speed rough-road ride of seed 000 (Kim et al.,
  15 km/h)
vehicle: m113
track_model: massless
terrain: {type: iso8608, class: D, length: 140 m, width: 6 m, start: -20 m, seed: 0}
driver: {type: speed, target: 15 km/h}
initial: {speed: 15 km/h}
duration: 20 s
step: 1 ms
output_step: 10 ms
