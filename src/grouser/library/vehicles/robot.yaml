# Small tracked robot for stairs, after the RobSim paper, "Real-time model for simulation of tracked
# vehicles" (seed 001): section 3.5 and Fig. 10 describe tracked robots with many small road
# wheels on a stiff rail, modelled as wheels fixed to the hull (`rigid`), and the scenes are stairs
# and obstacles (Fig. 2). The paper gives no dimensions, so all numbers are representative
# (grouser's choice), sized for stairs of rise 0.17 m and run 0.28 m (31.3 deg, 0.328 m between
# stair noses along the slope):
#   * 7 road wheels r = 0.045 m, 0.125 m apart on the rail: 0.75 m from the first to the last
#     wheel centre, so the flat contact run spans more than two stair noses (0.656 m);
#   * a raised front sprocket and a raised rear idler make approach and departure ramps of 36 and
#     39 deg (steeper than the 31 deg stairs); the sprocket's top is 0.335 m above the road
#     wheels' bottoms, so a 0.17 m riser meets the ramp, not the hull;
#   * track: pitch 0.04 m, 74 shoes = 2.96 m per side; the loop below measures 2.959 m
#     (grouser.spec.derived.belt_geometry); 14-tooth sprocket of pitch radius 0.04/(2 sin(pi/14));
#   * mass: 60 kg hull + 2 x 9.9 kg running gear and track = 79.8 kg;
#   * tension: the spring's preload 400 N against the belt's pull on the 141 deg idler wrap
#     (1.78 T along the slider) gives a track tension of ~225 N.
# Frame ISO 8855 (x forward, y left, z up), origin at the sprocket axle; road wheel 1 is the front one.
name: robot
description: ~80 kg tracked stair-climbing robot (seed 001 Fig. 10), 7 small road wheels on a stiff rail, raised front sprocket and rear idler for approach and departure ramps, rear idler on a sprung slider
source: RobSim paper (seed 001) section 3.5 and Fig. 10 for the topology; all numbers representative, sized for 0.17 m x 0.28 m stairs (see the header)
hull:
  # Representative: cg above the middle of the rail, ~0.2 m above the ground; inertia of a
  # uniform 1.1 x 0.38 x 0.25 m box.
  mass: 60.0
  cg: [-0.575, 0.0, -0.06]
  inertia: [1.03, 6.36, 6.77]
tracks:
  left:
    # Representative: 0.38 m gauge.
    y: 0.19
    sprocket:
      position: [0.0, 0.0]
      radius: 0.089879         # 0.04 / (2 sin(pi/14)): 14 teeth on a 0.04 m pitch
      teeth: 14
      mass: 1.5
      inertia: [0.0035, 0.0061, 0.0035]
    idler:
      # z puts the idler's top level with the sprocket's; x set so the belt matches 74 shoes.
      position: [-1.156, 0.009879]
      radius: 0.08
      width: 0.12
      mass: 1.0
      inertia: [0.0019, 0.0032, 0.0019]
      mount: {type: slider, direction: [-1.0, 0.0], carrier_mass: 0.3, travel: [-0.03, 0.03]}
      tensioner: {type: spring, stiffness: 2.0e4, preload: 400.0, damping: 200.0}
    roadwheels:
      # Representative: centres 0.20 m below the sprocket axle, bottoms 0.155 m below the
      # sprocket's, on the stiff rail (RobSim Fig. 10).
      - &rw1
        position: [-0.20, -0.20]
        radius: 0.045
        width: 0.05
        mass: 0.3
        inertia: [0.00021, 0.00030, 0.00021]
        suspension: {type: rigid}
      - {<<: *rw1, position: [-0.325, -0.20]}
      - {<<: *rw1, position: [-0.45, -0.20]}
      - {<<: *rw1, position: [-0.575, -0.20]}
      - {<<: *rw1, position: [-0.70, -0.20]}
      - {<<: *rw1, position: [-0.825, -0.20]}
      - {<<: *rw1, position: [-0.95, -0.20]}
    support_rollers:
      # Representative: r = 0.025 m with tops on the level top run.
      - {position: [-0.40, 0.064879], radius: 0.025, mass: 0.1}
      - {position: [-0.75, 0.064879], radius: 0.025, mass: 0.1}
    track:
      width: 0.12
      thickness: 0.012
      pitch: 0.04
      shoes: 74
      shoe_mass: 0.065         # representative: 4.8 kg of rubber track per side
      shoe_inertia: [8.7e-5, 1.05e-5, 9.6e-5]   # 0.04 x 0.12 x 0.012 m plate
      massless:
        # Representative: kappa = 1e6 Pa puts ~3 mm of penetration under the ~56 N wheel load
        # (RobSim eq. 3, R = 0.045 m); 2 planes at the track's edges (RobSim Fig. 11).
        stiffness: 1.0e6
        # Hunt-Crossley alpha ~ 3 (1 - e) / (2 v): restitution e ~ 0.4 for rubber on a stair nose
        # at impact speeds ~0.3 m/s gives ~3 s/m (representative). At 0.5 s/m the light robot
        # chatters on the noses and loses traction.
        damping: 3.0
        planes: 2
        friction: 0.8
        stiction_displacement: 0.005
        rolling_resistance: 0.03
  right: mirror
