# Weak vasti: bioloco's default GH2010 walker (gh2010_walker.yaml; every other line identical, a test checks it) with
# VAS at 10 % of its F0 (Wang et al. 2012 §6, "VAS weak": quadriceps avoidance; both legs [inferred: the paper does not say]).
# The controllers' force feedback is normalized by the weakened F0 (the MTU's own), as in GH2010's reflexes.
format: bioloco-model/1
name: gh2010_walker_weak_vas
source: "Geyer H, Herr H (2010) IEEE TNSRE 18(3):263-273; parameters from hmodel/nms_model_MechInit.m"

gravity_mps2: [0, -9.81, 0]          # [code] g = 9.81 m/s^2

# Masses [code]: HAT 53.5, thigh 8.5, shank 3.5, foot 1.25 kg; total 80 kg (BW = 784.8 N).
# Planar inertias about the COM [code]: HAT 3, thigh 0.15, shank 0.05, foot 0.005 kg m^2 (about z).
# [inferred] Out-of-plane moments (x, y) do not act in a planar model; they are set equal to Izz so that the
# inertia is physically valid.
bodies:
  - name: hat                        # head-arms-trunk, origin at the hip joint
    parent: ground
    mobilizer: planar                # q = (pitch about z, x, y) of the hip point
    mass_kg: 53.5                    # [code]
    com_m: [0, 0.35, 0]              # [code] CoM 0.35 m above the hip (HAT length 0.8 m)
    inertia_kgm2: [3, 3, 3]          # [code] 3 kg m^2
  - name: thigh_r
    parent: hat
    mobilizer: pin                   # hip
    mass_kg: 8.5                     # [code]
    com_m: [0, -0.2, 0]              # [code] length 0.5 m, CoM 0.30 m from the knee
    inertia_kgm2: [0.15, 0.15, 0.15] # [code]
  - name: shank_r
    parent: thigh_r
    mobilizer: pin                   # knee
    parent_frame: {position_m: [0, -0.5, 0]}   # [code] thigh length 0.5 m
    mass_kg: 3.5                     # [code]
    com_m: [0, -0.2, 0]              # [code] length 0.5 m, CoM 0.30 m from the ankle
    inertia_kgm2: [0.05, 0.05, 0.05] # [code]
  - name: foot_r
    parent: shank_r
    mobilizer: pin                   # ankle
    parent_frame: {position_m: [0, -0.5, 0]}   # [code] shank length 0.5 m
    mass_kg: 1.25                    # [code]
    # [mdl] straight foot along x, ankle on the ball-heel line: ball 0, CoM -0.14, ankle -0.16, heel -0.20 m,
    # so from the ankle: CoM +0.02, ball +0.16, heel -0.04 m.
    com_m: [0.02, 0, 0]
    inertia_kgm2: [0.005, 0.005, 0.005]   # [code]
  - name: thigh_l
    parent: hat
    mobilizer: pin
    mass_kg: 8.5
    com_m: [0, -0.2, 0]
    inertia_kgm2: [0.15, 0.15, 0.15]
  - name: shank_l
    parent: thigh_l
    mobilizer: pin
    parent_frame: {position_m: [0, -0.5, 0]}
    mass_kg: 3.5
    com_m: [0, -0.2, 0]
    inertia_kgm2: [0.05, 0.05, 0.05]
  - name: foot_l
    parent: shank_l
    mobilizer: pin
    parent_frame: {position_m: [0, -0.5, 0]}
    mass_kg: 1.25
    com_m: [0.02, 0, 0]
    inertia_kgm2: [0.005, 0.005, 0.005]

# GH2010 inner angles (Geyer & Herr 2010): 180 deg = straight hip/knee, 90 deg = neutral ankle; larger
# = hip extension, knee extension, plantarflexion. With pins about z (counter-clockwise positive seen from +z):
# q_hip = hip flexion -> phi = 180 - q; q_knee = -knee flexion -> phi = 180 + q; q_ankle = dorsiflexion ->
# phi = 90 - q (the conventions of tests/muscle/LegRig.h). Trunk pitch is positive for a forward lean (GH2010
# theta), i.e. -q. clinical_name is the OpenSim name of the raw q.
coordinates:
  - {name: trunk_pitch, body: hat, q: 0, type: rotational, offset_deg: 0, sign: -1, clinical_name: pelvis_tilt}
  - {name: pelvis_tx, body: hat, q: 1, type: translational, offset_m: 0, sign: 1, clinical_name: pelvis_tx}
  - {name: pelvis_ty, body: hat, q: 2, type: translational, offset_m: 0, sign: 1, clinical_name: pelvis_ty}
  - {name: hip_r, body: thigh_r, q: 0, type: rotational, offset_deg: 180, sign: -1, clinical_name: hip_flexion_r}
  - {name: knee_r, body: shank_r, q: 0, type: rotational, offset_deg: 180, sign: 1, clinical_name: knee_angle_r}
  - {name: ankle_r, body: foot_r, q: 0, type: rotational, offset_deg: 90, sign: -1, clinical_name: ankle_angle_r}
  - {name: hip_l, body: thigh_l, q: 0, type: rotational, offset_deg: 180, sign: -1, clinical_name: hip_flexion_l}
  - {name: knee_l, body: shank_l, q: 0, type: rotational, offset_deg: 180, sign: 1, clinical_name: knee_angle_l}
  - {name: ankle_l, body: foot_l, q: 0, type: rotational, offset_deg: 90, sign: -1, clinical_name: ankle_angle_l}

# GH2010 ground contact, per point [code + mdl] (Geyer & Herr 2010).
contact:
  model: gh2010
  vertical_stiffness_BW_per_m: 100       # k_gy = BW/0.01 m = 78 480 N/m
  vertical_max_velocity_mps: 3.0         # v_gy,max [numerics] GH2010: 0.03
  horizontal_stiffness_BW_per_m: 10      # k_gx = BW/0.1 m = 7 848 N/m
  horizontal_max_velocity_mps: 0.3       # v_gx,max [numerics] GH2010: 0.03
  stick_friction_coefficient: 0.9        # mu_stick
  slide_friction_coefficient: 0.8        # mu_slide
  stick_velocity_mps: 0.01               # slide -> stick below |v| = 0.01 m/s
  ground_height_m: 0
  points:                                # [mdl] heel and ball of each foot, on the ball-heel line
    - {name: heel_r, body: foot_r, position_m: [-0.04, 0, 0]}
    - {name: ball_r, body: foot_r, position_m: [0.16, 0, 0]}
    - {name: heel_l, body: foot_l, position_m: [-0.04, 0, 0]}
    - {name: ball_l, body: foot_l, position_m: [0.16, 0, 0]}

# The 8 MTU types of muscles/gh2010.yaml per leg (SOL TA GAS VAS HAM GLU HFL RF; RF is Song & Geyer's, see
# that file); channels 0-7 right leg, 8-15 left leg.
muscles:
  set: muscles/gh2010.yaml
  options: {fiber_damping: 0.1}          # [numerics] GH2010: none (0)
  strength: {VAS: 0.1}                   # [experiment] F0 factor
  legs:
    - {suffix: _r, joints: {hip: hip_r, knee: knee_r, ankle: ankle_r}, foot: foot_r}
    - {suffix: _l, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}, foot: foot_l}

# What the reflex controller senses on the body (Wang et al. 2012 §4; Geyer & Herr 2010, sensors):
# the trunk lean Theta points from the hip joint centre (theta_base; GH2010: the mean hip position, which
# is this point in a planar model) to the HAT CoM; the head point is 0.7 m above the hip, twice the HAT CoM height,
# within the 0.8 m HAT [inferred]; d~ = (x_CoM - x_ankle)/leg length, leg length = thigh + shank = 0.5 + 0.5 m [code].
# Each leg's `foot` senses ground contact at its contact points (heel or ball, GH2010).
gait:
  trunk_body: hat
  theta_base: {body: hat, station_m: [0, 0, 0]}
  head_station_m: [0, 0.7, 0]
  leg_length_m: 1.0

# GH2010 soft joint limits [code + mdl] (Geyer & Herr 2010), inner angles.
soft_limits:
  stiffness_Nm_per_deg: 0.3              # k_js
  max_velocity_deg_per_s: 30             # omega_max [numerics] GH2010: 1
  limits:
    - {coordinate: ankle_r, lower_deg: 70, upper_deg: 130}
    - {coordinate: knee_r, upper_deg: 175}
    - {coordinate: hip_r, upper_deg: 230}
    - {coordinate: ankle_l, lower_deg: 70, upper_deg: 130}
    - {coordinate: knee_l, upper_deg: 175}
    - {coordinate: hip_l, upper_deg: 230}

# Quiet standing [inferred]: thighs vertical, knees at their 175 deg limit, ankles at 85 deg so that the feet
# are flat (the GH2010 stance-leg initial knee and ankle angles [code]); hip height 0.5 + 0.5 cos(5 deg)
# = 0.99810 m minus the static penetration mg/(4 k_gy) = 784.8/(4 * 78480) = 2.5 mm.
default_pose:
  trunk_pitch: 0
  pelvis_tx: 0
  pelvis_ty: 0.9956
  hip_r: 180
  knee_r: 175
  ankle_r: 85
  hip_l: 180
  knee_l: 175
  ankle_l: 85
