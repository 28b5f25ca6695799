# Training scene: the M113 on the hill heightmap (library terrain hill.png, a 1 m Gaussian hill
# over 30 m x 30 m, Madsen, Heyn & Negrut 2010 section 4.3.1.3), massless track at 1 ms steps
# (the console's real-time case). The driver drives straight over the crest at 3 rad/s of
# sprocket (~0.74 m/s); grouser drive hands the sprockets to the operator.
name: m113_hill_course
description: >-
  M113, massless track, hill heightmap (1 m over 30 m x 30 m): 3 rad/s over the crest, 40 s; the heightmap of seed 002 (Madsen et al. 2010, section 4.3.1.3) as a training scene
vehicle: m113
track_model: massless
terrain:
  type: heightmap
  file: hill.png            # the library's terrains/hill.png
  size: [30 m, 30 m]
  origin: [-2 m, -15 m]
  height_range: [0 m, 1 m]
driver: {type: sprocket_speed, left: 3 rad/s, right: 3 rad/s, ramp: 1 s}
duration: 40 s
step: 1 ms
output_step: 10 ms
