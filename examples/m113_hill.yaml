# The M113 drives over a hill given as a heightmap image: library terrain hill.png, a 33 x 33 px
# grayscale Gaussian bump (black = low, white = high; Madsen, Heyn & Negrut 2010, section 4.3.1.3),
# spread over 30 m x 30 m with heights 0..1 m, so its crest (1 m, at x = 13 m, y = 0) has slopes
# up to ~7 deg. The speed controller holds 15 km/h from a rolling start; in 6 s the hull passes
# from the foot of the hill over the crest and down the far side.
name: m113_hill
description: >-
  M113, massless track, heightmap terrain (library hill.png, 1 m high over 30 m x 30 m) at
  15 km/h, 6 s
vehicle: m113
track_model: massless
terrain:
  type: heightmap
  file: hill.png            # not beside this file, so the library's terrains/hill.png
  size: [30 m, 30 m]
  origin: [-2 m, -15 m]
  height_range: [0 m, 1 m]
driver: {type: speed, target: 15 km/h}
initial: {speed: 15 km/h}
duration: 6 s
step: 5 ms
output_step: 10 ms
