# A 10 kg box on a free (6-DOF, quaternion) root with a contact point at each bottom corner: the free-root test
# model of tests/simulation/test_free_root.cpp. No muscles, no legs; the GH2010 contact law of the default
# walker (per point k_gy = 10 000 N/m, so the static penetration is m g / (4 k) = 2.45 mm).
format: bioloco-model/1
name: free_box
gravity_mps2: [0, -9.81, 0]
bodies:
  - {name: box, parent: ground, mobilizer: free, mass_kg: 10, com_m: [0, 0, 0], inertia_kgm2: [0.1, 0.2, 0.15]}
coordinates:
  - {name: box_tx, body: box, q: 4, type: translational, sign: 1}
  - {name: box_ty, body: box, q: 5, type: translational, sign: 1}
  - {name: box_tz, body: box, q: 6, type: translational, sign: 1}
contact:
  model: gh2010
  vertical_stiffness_N_per_m: 10000
  vertical_max_velocity_mps: 3.0
  horizontal_stiffness_N_per_m: 5000
  horizontal_max_velocity_mps: 0.3
  stick_friction_coefficient: 0.9
  slide_friction_coefficient: 0.8
  stick_velocity_mps: 0.01
  points:
    - {name: c1, body: box, position_m: [0.2, -0.1, 0.15]}
    - {name: c2, body: box, position_m: [0.2, -0.1, -0.15]}
    - {name: c3, body: box, position_m: [-0.2, -0.1, 0.15]}
    - {name: c4, body: box, position_m: [-0.2, -0.1, -0.15]}
