# ~50 t high-speed tracked vehicle (K1-class main battle tank layout) of Kim et al., "Real-time
# simulation of a high speed multibody tracked vehicle" (seed 000).
# From the paper: about 50 t; per side a sprocket, 6 road wheels on road wheel arms, 3 support
# rollers, an idler on an idler arm pushed by a tension adjuster (Fig. 6), 76 track links;
# pre-tension about 10 % of the vehicle weight (discussion of Figs. 15-16). The paper gives no other
# number, so everything else is representative (grouser's choice, documented here; the sprocket at
# the rear and the idler at the front as on the K1) and chosen to be self-consistent:
#   * mass: 41,066 kg hull + 2 x 4,467 kg running gear and track = 50,000 kg;
#   * track: 76 links of pitch 0.175 m = 13.30 m per side; the loop below measures 13.304 m
#     (grouser.spec.derived.belt_geometry), 12-tooth sprocket of pitch radius 0.175/(2 sin 15 deg);
#   * torsion bars: 4.0e4 N m/rad at a 0.40 m lever = 250 kN/m per wheel, 12 wheels under ~45.3 t
#     sprung mass: body bounce 1.29 Hz; damping ratio ~0.3;
#   * preload 1.5e4 N m = the ~37 kN static spring load per wheel times the 0.40 m lever, so the
#     static arm angle is ~0 (design position = ride position): a heave-pitch estimate on the wheel
#     rates gives +0.02 rad at wheel 1 to -0.03 rad at wheel 6 (+ lifts the wheel); the track
#     tension pulling up on wheels 1 and 6 (ramps at 31 and 30 deg) adds ~0.25 rad there. All
#     inside the travel -0.35..+0.70 rad;
#   * tension adjuster: spring 2e6 N/m along the idler arm's tangent, preload 2.8e5 N at the arm's
#     design angle. The chain closes at its pitch with the arm 0.038 rad in; the preload then
#     stretches its 76 bushings (2.5e7 N/m) until the belt's pull on the idler (1.89 T) balances
#     the spring: the arm swings out to -0.234 rad (inside its +-0.3 rad travel) and the spring
#     pushes with ~93 kN, so the parked chain settles at ~49 kN = 10 % of 50 t x g, Kim et al.'s
#     pre-tension (segmented, planar: 49.1 kN; the closed form of track/segmented/build.py
#     static_geometry: 49.8 kN). The earlier preload, 9.3e4 N, gave 10 % at the design angle
#     with the chain's stretch left out and settled at ~20 kN.
# The real K1 has hydropneumatic units on wheels 1, 2 and 6; seed 000's models use springs and
# dampers on all arms, and so does this file.
# Frame ISO 8855 (x forward, y left, z up), origin at the sprocket axle; road wheel 1 is the front one.
name: hsv50
description: ~50 t high-speed tracked vehicle (seed 000), rear sprocket, 6 road wheels on torsion-bar arms, 3 support rollers, front idler on an arm with a spring tension adjuster, 76 links
source: Kim et al. (seed 000) for the topology, link count, ~50 t and 10 % pre-tension; all other numbers representative (see the header)
hull:
  # Representative: 50,000 kg total less the running gear; cg a little ahead of the road wheel
  # span's middle (x = 2.82) and ~1.1 m above the ground; inertia of a uniform 7.5 x 3.6 x 2.3 m box.
  mass: 41066.0
  cg: [2.90, 0.0, 0.35]
  inertia: [62460.0, 210600.0, 236900.0]
tracks:
  left:
    # Representative: track centre planes 2.86 m apart (1.43 m each side).
    y: 1.43
    sprocket:
      position: [0.0, 0.0]
      radius: 0.33807          # 0.175 / (2 sin 15 deg): 12 teeth on a 0.175 m pitch
      teeth: 12
      mass: 200.0              # representative (sprocket with hub)
      inertia: [6.5, 11.4, 6.5]
    idler:
      position: [5.54, -0.08]  # x set so the belt matches 76 links (13.304 m vs 13.30 m)
      radius: 0.30
      width: 0.36
      mass: 120.0              # representative
      inertia: [3.5, 5.4, 3.5]
      # Idler arm pivot 0.40 m from the idler, normal to the belt's pull on the idler, so the
      # adjuster (acting along the arm's tangent) works straight against the pull (seed 000 Fig. 6).
      mount: {type: arm, pivot: [5.4543, 0.3107], mass: 80.0, inertia: [0.3, 1.1, 1.1], travel: [-0.3, 0.3]}
      # Representative adjuster (hydraulics neglected, as in seed 000): preload for ~10 % pre-tension
      # once the chain has stretched (see the header).
      tensioner: {type: spring, stiffness: 2.0e6, preload: 2.8e5, damping: 2.0e4}
    roadwheels:
      # Representative: dual road wheels r = 0.33 m, 0.84 m apart, centres 0.42 m below the
      # sprocket axle. Trailing arms: pivot 0.40 m ahead of and 0.20 m above each wheel centre
      # (arm 0.447 m), torsion bar 4.0e4 N m/rad, rotary damper 3.0e3 N m s/rad, preload 1.5e4 N m.
      - &rw1
        position: [4.92, -0.42]
        radius: 0.33
        width: 0.36
        mass: 110.0
        inertia: [4.2, 6.0, 4.2]
        suspension: &bar {type: torsion_arm, pivot: [5.32, -0.22], stiffness: 4.0e4, damping: 3.0e3,
                          preload: 1.5e4, mass: 150.0, inertia: [0.5, 2.5, 2.5], travel: [-0.35, 0.70]}
      - {<<: *rw1, position: [4.08, -0.42], suspension: {<<: *bar, pivot: [4.48, -0.22]}}
      - {<<: *rw1, position: [3.24, -0.42], suspension: {<<: *bar, pivot: [3.64, -0.22]}}
      - {<<: *rw1, position: [2.40, -0.42], suspension: {<<: *bar, pivot: [2.80, -0.22]}}
      - {<<: *rw1, position: [1.56, -0.42], suspension: {<<: *bar, pivot: [1.96, -0.22]}}
      - {<<: *rw1, position: [0.72, -0.42], suspension: {<<: *bar, pivot: [1.12, -0.22]}}
    support_rollers:
      # Representative: r = 0.125 m, tops 0.355 m above the sprocket axle, so the top run rests on
      # all three (they lie on the loop's hull).
      - {position: [4.35, 0.23], radius: 0.125, mass: 25.0}
      - {position: [2.95, 0.23], radius: 0.125, mass: 25.0}
      - {position: [1.55, 0.23], radius: 0.125, mass: 25.0}
    track:
      width: 0.635
      thickness: 0.09          # representative shoe height
      pitch: 0.175             # representative
      shoes: 76                # seed 000
      shoe_mass: 32.0          # representative: 2.43 t of track per side
      shoe_inertia: [1.10, 0.10, 1.15]   # 0.175 x 0.635 x 0.09 m plate of 32 kg
      massless:
        # Representative: kappa = 3.8e7 Pa puts ~1 cm of penetration under the ~41 kN wheel load
        # (RobSim eq. 3, R = 0.33 m); 2 planes at the track's edges (RobSim Fig. 11).
        stiffness: 3.8e7
        damping: 0.5
        planes: 2
        friction: 0.8
        stiction_displacement: 0.01
        rolling_resistance: 0.03
      segmented:
        # Seed 000's links turn on revolute joints: a pin (free about its axis), its joint held
        # by a stiff bushing - representative 2.5e7 N/m, 2 mm of stretch a link at the 49 kN
        # pre-tension (1 % of the pitch), which also sets the largest stable step (~0.5 ms,
        # seed 000's own step). Other values derived (build/segmented.py).
        connection: pin
        bushing_stiffness: [2.5e7, 2.5e7, 2.5e7]
  right: mirror
