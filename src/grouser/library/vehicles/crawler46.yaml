# Crawler of a large excavator, after Madsen, Heyn & Negrut 2010 (TR-2010-01, seed 002), section 8.2.
# From the report (8.2.2, Figs. 45-46): per side 5 bottom road wheels and 3 top rollers on revolute
# joints to the body (no suspension: `rigid`), a rear drive sprocket, a front idler on a revolute
# joint that also slides in the track plane with a spring taking up the slack, and 46 shoes: 14 in
# a straight line on top, 14 on the bottom and 9 in an arc at each end with 18 deg between
# adjacent shoes. The geometry is P&H-derived and "representative" in the report itself; it gives
# no dimensions or masses, so those are representative here (grouser's choice, documented):
#   * shoe pitch p = 0.25 m (representative, 600 mm shoes of a large hydraulic excavator);
#   * each end arc turns 180 deg in 10 steps of 18 deg, so the pins of an arc lie on a circle of
#     radius R = p / (2 sin 9 deg) = 0.79906 m about the sprocket or idler axle, and the straight
#     runs of 14 shoes put the axles 13 p = 3.25 m apart. Sprocket and idler have that pitch
#     radius; road wheels and top rollers sit with their rims on the bottom and top pin lines (the
#     belt path grouser.spec.derived.belt_geometry measures). The smooth loop is 2 x 3.25 + 2 pi R =
#     11.521 m against 46 p = 11.500 m (+0.18 %: the arcs are circles, not 20-gon halves);
#   * mass: 51,240 kg carbody, track frames and upper structure + 2 x 4,380 kg running gear and
#     track = 60,000 kg (a large hydraulic excavator, representative);
#   * tension: the idler spring's preload 5.9e4 N against the belt's pull on the 180 deg idler wrap
#     (2 T along the slider) gives a track tension of ~29 kN = 5 % of the weight (representative).
# Frame ISO 8855 (x forward, y left, z up), origin at the sprocket axle; road wheel 1 is the front one.
name: crawler46
description: Large excavator crawler (seed 002 section 8.2), rear sprocket, 5 road wheels and 3 top rollers fixed to the frame, front idler on a sprung slider, 46 shoes (14 straight top and bottom, 9 per end arc at 18 deg)
source: Madsen, Heyn & Negrut 2010 (seed 002) section 8.2 for the topology and the 46-shoe layout; pitch, masses and tensioner representative (see the header)
hull:
  # Representative: cg above the middle of the crawler, ~1.5 m above the ground; inertia of a
  # uniform 6.0 x 3.3 x 3.0 m box.
  mass: 51240.0
  cg: [1.625, 0.0, 0.64]
  inertia: [84930.0, 192150.0, 200220.0]
tracks:
  left:
    # Representative: 2.75 m gauge.
    y: 1.375
    sprocket:
      position: [0.0, 0.0]
      radius: 0.79906          # p / (2 sin 9 deg): 20 teeth, the 18 deg of seed 002 Fig. 46
      teeth: 20
      mass: 350.0              # representative
      inertia: [80.0, 150.0, 80.0]
    idler:
      position: [3.25, 0.0]    # 13 p ahead of the sprocket: 14 straight shoes top and bottom
      radius: 0.79906
      width: 0.30
      mass: 300.0              # representative
      inertia: [50.0, 96.0, 50.0]
      # Seed 002 8.2.2: the idler slides in the track plane; the spring pushes it forward.
      mount: {type: slider, direction: [1.0, 0.0], carrier_mass: 400.0, travel: [-0.1, 0.1]}
      tensioner: {type: spring, stiffness: 2.0e6, preload: 5.9e4, damping: 2.0e4}
    roadwheels:
      # Representative: r = 0.125 m, 0.4625 m apart, centres at z = -R + r so the rims touch the
      # bottom pin line; the end ones 0.70 m from the axles clear the sprocket and idler.
      - &rw1
        position: [2.55, -0.67406]
        radius: 0.125
        width: 0.30
        mass: 90.0
        inertia: [1.03, 0.70, 1.03]
        suspension: {type: rigid}
      - {<<: *rw1, position: [2.0875, -0.67406]}
      - {<<: *rw1, position: [1.625, -0.67406]}
      - {<<: *rw1, position: [1.1625, -0.67406]}
      - {<<: *rw1, position: [0.70, -0.67406]}
    support_rollers:
      # Representative top rollers: r = 0.10 m, centres at z = R - r on the top pin line.
      - {position: [2.35, 0.69906], radius: 0.10, mass: 40.0}
      - {position: [1.625, 0.69906], radius: 0.10, mass: 40.0}
      - {position: [0.90, 0.69906], radius: 0.10, mass: 40.0}
    track:
      width: 0.60              # representative
      thickness: 0.10          # representative shoe height with grouser
      pitch: 0.25              # representative
      shoes: 46                # seed 002 section 8.2.2
      shoe_mass: 60.0          # representative: link, shoe and pin; 2.76 t of track per side
      shoe_inertia: [1.85, 0.36, 2.11]   # 0.25 x 0.60 x 0.10 m plate of 60 kg
      massless:
        # Representative: kappa = 8.8e7 Pa puts ~1 cm of penetration under the ~59 kN wheel load
        # (RobSim eq. 3, R = 0.125 m); 2 planes at the track's edges (RobSim Fig. 11).
        stiffness: 8.8e7
        damping: 0.5
        planes: 2
        friction: 0.8
        stiction_displacement: 0.01
        rolling_resistance: 0.03
  right: mirror
