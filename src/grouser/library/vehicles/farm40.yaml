# Small rubber-tracked multipurpose farming vehicle of "Multibody simulation of a small size farming
# tracked vehicle" (seed 003).
# From the paper: per side a sprocket, an idler and idle (road) wheels on an oscillating arm pinned
# to the main body (Fig. 4a), a rubber track of 40 links (section 2.1), and a tensioner that pushes
# the idler's pivot body along a translational joint with a constant 5100 N (Fig. 5); no support
# rollers are mentioned. Its v_t = omega (r_sprocket + s_track) (eq. 9) would take the sprocket
# radius and the track thickness below; the track runs at omega N p / (2 pi) = omega 0.191 m.
# The paper gives no masses or dimensions, so these are representative
# (grouser's choice) for a ~1.5 t small farm crawler, and self-consistent:
#   * mass: 1,030 kg main body + 2 x 235 kg running gear and track = 1,500 kg;
#   * track: 40 links of pitch 0.10 m = 4.00 m per side; the loop below measures 4.000 m
#     (grouser.spec.derived.belt_geometry); 12-tooth sprocket of pitch radius 0.10/(2 sin 15 deg);
#   * idle wheels: the schema has no multi-wheel bogie, so each wheel gets its own oscillating
#     (trailing) arm with a rubber torsion element: 1.3e3 N m/rad at a 0.15 m lever = 58 kN/m per
#     wheel, 8 wheels under ~1.29 t sprung mass: body bounce ~3 Hz; preload 2.4e2 N m = the
#     ~1.58 kN static load per wheel times the lever, so the static arm angle is ~0 (heave-pitch
#     estimate within +-0.005 rad; the track tension pulling up on wheels 1 and 4, ramps at 15 and
#     9 deg, adds 0.08 and 0.05 rad), inside the travel -0.3..+0.4 rad;
#   * tension: 5100 N on the idler carrier (seed 003) against the belt's pull on the 164 deg idler
#     wrap (1.966 T along the slider) gives a track tension of ~2.6 kN.
# Seed 003 Table 1 bushings between links, kept here for the segmented model (paper frame, z the
# pin axis): translational 1e4 N/mm = 1.0e7 N/m on x, y, z; rotational 1e4 N mm/deg = 573 N m/rad
# on x and y, 200 N mm/deg = 11.46 N m/rad on z (the rubber track's bending stiffness). Its
# link-wheel contact: 100 N/mm, 5.0 N s/mm damping, low friction.
# Frame ISO 8855 (x forward, y left, z up), origin at the sprocket axle; road wheel 1 is the front one.
name: farm40
description: ~1.5 t small rubber-tracked farming vehicle (seed 003), rear sprocket, 4 idle wheels on oscillating arms, front idler on a slider with a constant 5100 N tensioner, 40 links
source: seed 003 for the topology, 40 links and the 5100 N tensioning force (bushings of Table 1 in the comments); all other numbers representative (see the header)
hull:
  # Representative: cg above the middle of the wheel span (x = 0.735) and ~0.55 m above the
  # ground; inertia of a uniform 2.0 x 1.1 x 0.8 m box.
  mass: 1030.0
  cg: [0.75, 0.0, 0.25]
  inertia: [158.8, 398.3, 447.2]
tracks:
  left:
    # Representative: 0.80 m gauge.
    y: 0.40
    sprocket:
      position: [0.0, 0.0]
      radius: 0.19319          # 0.10 / (2 sin 15 deg): 12 teeth on a 0.10 m pitch
      teeth: 12
      mass: 25.0               # representative (sprocket with hydraulic motor hub)
      inertia: [0.30, 0.47, 0.30]
    idler:
      position: [1.423, 0.0]  # x set so the belt matches 40 links
      radius: 0.17
      width: 0.12
      mass: 18.0
      inertia: [0.16, 0.26, 0.16]
      # Seed 003 Fig. 5: the idler turns on a pivot body that slides on the chassis, pushed forward.
      mount: {type: slider, direction: [1.0, 0.0], carrier_mass: 8.0, travel: [-0.05, 0.05]}
      tensioner: {type: constant_force, force: 5100.0, damping: 1.0e3}
    roadwheels:
      # Representative: idle wheels r = 0.10 m on each side of the link's central guide rail,
      # 0.29 m apart, bottoms 4.7 cm below the sprocket's and 7 cm below the idler's; trailing
      # arms with pivots 0.15 m ahead of and 0.06 m above each wheel centre, rubber torsion
      # 1.3e3 N m/rad, hysteresis damping 20 N m s/rad (damping ratio ~0.15), preload 2.4e2 N m.
      - &rw1
        position: [1.17, -0.14]
        radius: 0.10
        width: 0.08
        mass: 7.0
        inertia: [0.021, 0.035, 0.021]
        suspension: &arm {type: torsion_arm, pivot: [1.32, -0.08], stiffness: 1.3e3, damping: 20.0,
                          preload: 2.4e2, mass: 4.0, inertia: [0.002, 0.009, 0.009], travel: [-0.3, 0.4]}
      - {<<: *rw1, position: [0.88, -0.14], suspension: {<<: *arm, pivot: [1.03, -0.08]}}
      - {<<: *rw1, position: [0.59, -0.14], suspension: {<<: *arm, pivot: [0.74, -0.08]}}
      - {<<: *rw1, position: [0.30, -0.14], suspension: {<<: *arm, pivot: [0.45, -0.08]}}
    support_rollers: []
    track:
      width: 0.30              # representative rubber track width
      thickness: 0.06          # representative (carcass with lugs)
      pitch: 0.10              # representative
      shoes: 40                # seed 003
      shoe_mass: 3.5           # representative: 140 kg of rubber track per side
      shoe_inertia: [0.0273, 0.0040, 0.0292]   # 0.10 x 0.30 x 0.06 m plate of 3.5 kg
      massless:
        # Representative: kappa = 3.0e6 Pa puts ~1 cm of penetration under the ~1.8 kN wheel load
        # (RobSim eq. 3, R = 0.10 m); 2 planes at the track's edges (RobSim Fig. 11).
        stiffness: 3.0e6
        damping: 0.5
        planes: 2
        friction: 0.8
        stiction_displacement: 0.01
        rolling_resistance: 0.03
      segmented:
        # Seed 003 Table 1: translational stiffness 1e4 N/mm in every direction (the derived
        # default, sized for 10 % of the weight, stretched the bottom run 3 % under the 5100 N
        # slider and the vehicle ran that much faster than its chain). Its twisting stiffness
        # (1e4 N mm/deg = 573 N m/rad) threw the chain off in a pivot turn on these 3.5 kg
        # links, so twisting and yawing keep the derived 8.3e3 N m/rad; about the pin, the
        # rubber band's bending stiffness of Table 1 (200 N mm/deg).
        bushing_stiffness: [1.0e7, 1.0e7, 1.0e7]
        rotational_stiffness: [8.3e3, 11.46, 8.3e3]
  right: mirror
