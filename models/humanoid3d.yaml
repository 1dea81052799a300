# The paper's 3D humanoid (Wang, Hamner, Delp & Koltun 2012, §3): 30 joint DOFs on a free pelvis, 70 kg, 16 GH2010
# MTUs on the sagittal hip, knee and ankle, GH2010 soft limits there, heel/ball/toe contact spheres, a 30 N m/rad toe
# spring. The paper's own segment table is in its unavailable supplement; this is bioloco's reconstruction
# (docs/walker3d.md): the topology, upper body and arms of the Wang/Dorn Simbody humanoid (very likely Wang et al.
# 2010's model) with the lower body of Hamner et al. 2010, as the paper describes ("from the original model, we
# adjust the lower-body joint locations and mass distributions to better match human data [Hamner et al. 2010]").
#
# Sources:
#   [wang]   the Wang/Dorn humanoid, simbody/simbody Simbody/examples/ExampleSIMBICON.cpp @ 8141b315 (Apache-2.0;
#            "originally written by Jack Wang and Tim Dorn"): masses, COMs, inertias, joint locations, stops;
#   [hamner] Hamner, Seth & Delp 2010, opensim-org/opensim-models @ 20a888b9
#            Models/Hamner/FullBodyModel_Hamner2010_v2_0.osim (75.1646 kg; lower body as gait2392), masses and
#            inertias scaled by 70/75.1646 = 0.931289 so that the body is 70 kg, lengths kept;
#   [scone]  contact spheres of SCONE's H1922 model, tgeijten/scone-core
#            scenarios/Benchmarks/230119.H1922v7b3.D20/H1922v7b3.hfd (spheres on Hamner's calcaneus);
#   [gh2010] Geyer & Herr 2010 (muscles, soft limits, contact law), as in models/gh2010_walker.yaml;
#   [paper]  Wang et al. 2012; [inferred] computed or chosen here, with the reason; [numerics] changed from the
#            published value so that the equations are not stiff at the default 1/1200 s step (docs/walker3d.md).
#
# Frames: x forward, y up, z to the right; the zero pose has every body frame parallel to Ground [wang]. Right
# side shown first; the left side is its mirror image (z negated, and Ixz, Iyz of every inertia), with mirrored
# mobilizer frames so that every left coordinate has the same anatomical meaning as the right one [wang].
# Mobilizer frames relabel the axes as the Wang/Dorn model does: a gimbal or universal turns about frame X, then
# Y, then Z (body-fixed), so
#   rotation_xyz_deg [-90, 0, -90] (Wang's Rzxy):   frame X, Y, Z = body  z,  x,  y  (flexion, adduction, rotation)
#   rotation_xyz_deg [ 90, 0,  90] (Wang's Rzmxmy): frame X, Y, Z = body  z, -x, -y  (the left side's mirror)
#   rotation_xyz_deg [0, -90, 0]   (right elbow):   frame X, Y    = body  z,  y      (flexion, pro/supination)
#   rotation_xyz_deg [0, 90, 180]  (left elbow):    frame X, Y    = body  z, -y
# and a pin turns about z (sagittal). Body origins are at the proximal joint (the pelvis: Hamner's pelvis origin;
# the trunk: its COM, as in [wang]). Format: docs/model_format.md.
format: bioloco-model/1
name: humanoid3d
source: "Wang JM, Hamner SR, Delp SL, Koltun V (2012) ACM TOG 31(4):25; body from the Wang/Dorn Simbody humanoid and Hamner et al. (2010) J Biomech 43:2709"

gravity_mps2: [0, -9.81, 0]          # [gh2010] g = 9.81 m/s^2 (the muscle and contact constants' g; Hamner 9.80665)

# Masses (kg): pelvis 10.9678, thigh 8.66230, shank 3.45276, foot 1.25724, toes 0.201717 [hamner] x 0.931289;
# head 4.3405, upper arm 2.0710, lower arm 1.1067, hand 0.3407 [wang]; trunk 20.506866 = 70 - all others [inferred]
# (Wang's trunk is 19.7337 kg; its inertia is scaled by 20.506866/19.7337 = 1.03918). Total 70.000 kg [paper].
# Central bodies (trunk, head) get Ixz = Iyz = 0 [inferred]: a body on the plane of symmetry must have them; Wang's
# values (trunk 0.00066, -0.00057; head -0.00010, 0.00019) are below 0.3 % of its moments.
bodies:
  - name: pelvis                     # root; origin at Hamner's pelvis origin (sacrum level, 6.61 cm above the hips)
    parent: ground
    mobilizer: free                  # quaternion + translation (q4, q5, q6 = pelvis_tx, _ty, _tz)
    mass_kg: 10.9678                 # [hamner] 11.777 x 0.931289
    com_m: [-0.0707, 0, 0]           # [hamner]
    inertia_kgm2: [0.095737, 0.081115, 0.053922]   # [hamner] (0.1028, 0.0871, 0.0579) x 0.931289
  - name: trunk                      # torso + neck base, origin at its COM [wang]
    parent: pelvis
    mobilizer: gimbal                # back: lumbar extension (z), bending (x), rotation (y)
    parent_frame: {position_m: [-0.1007, 0.0815, 0], rotation_xyz_deg: [-90, 0, -90]}   # [hamner] back joint
    # [wang] trunk side (-0.01936, -0.22048, 0); y lengthened to -0.28816 [inferred] so that Wang's upper body keeps
    # its heights above the ground (trunk origin 1.3236 m in the zero pose, shoulders 1.403 m, head top ~1.77 m):
    # Hamner's legs and pelvis put the back joint 6.77 cm lower than Wang's (1.0354 vs 1.1032 m), and on Wang's
    # 19.7 kg trunk that made the standing COM 0.52 x 1.80 m with a 1.70 m stature (docs/walker3d.md, "Heights").
    child_frame: {position_m: [-0.01936, -0.28816, 0], rotation_xyz_deg: [-90, 0, -90]}
    mass_kg: 20.506866               # [inferred] the rest of 70 kg
    com_m: [0, 0, 0]                 # [wang]
    inertia_kgm2: [0.369605, 0.233327, 0.292561, 0.048571, 0, 0]   # [wang] (0.35567, 0.22453, 0.28153, Ixy 0.04674) x 1.03918
  - name: head
    parent: trunk
    mobilizer: gimbal                # neck: extension (z), bending (x), rotation (y) [wang]
    parent_frame: {position_m: [0.01014, 0.22271, 0], rotation_xyz_deg: [-90, 0, -90]}    # [wang]
    child_frame: {rotation_xyz_deg: [-90, 0, -90]}
    mass_kg: 4.3405                  # [wang]
    com_m: [0.0415, 0.0859, 0]       # [wang]
    inertia_kgm2: [0.02058, 0.01601, 0.02556, -0.00455, 0, 0]      # [wang]
  - name: upper_arm_r
    parent: trunk
    mobilizer: gimbal                # shoulder: flexion (z), adduction (x), rotation (y) [wang]
    parent_frame: {position_m: [-0.02392, 0.07931, 0.16471], rotation_xyz_deg: [-90, 0, -90]}   # [wang]
    child_frame: {rotation_xyz_deg: [-90, 0, -90]}
    mass_kg: 2.0710                  # [wang]
    com_m: [0.0033, -0.0781, 0.0656] # [wang] (A-pose: the elbow is 11.8 cm lateral of the shoulder at q = 0)
    inertia_kgm2: [0.01408, 0.00360, 0.01377]                      # [wang]
  - name: lower_arm_r
    parent: upper_arm_r
    mobilizer: universal             # elbow: flexion (z), pro/supination (y) [wang]
    parent_frame: {position_m: [0.03349, -0.23909, 0.11772], rotation_xyz_deg: [0, -90, 0]}     # [wang]
    child_frame: {rotation_xyz_deg: [0, -90, 0]}
    mass_kg: 1.1067                  # [wang]
    com_m: [0.0317, -0.0894, 0.0172] # [wang]
    inertia_kgm2: [0.00385, 0.00170, 0.00482, 0.00155, -0.00008, 0.00008]   # [wang]
  - name: hand_r
    parent: lower_arm_r
    mobilizer: weld                  # wrist [wang]
    parent_frame: {position_m: [0.11061, -0.23216, 0.01461]}      # [wang]
    mass_kg: 0.3407                  # [wang]
    com_m: [0.0317, -0.0416, -0.0089]                              # [wang]
    inertia_kgm2: [0.00029, 0.00026, 0.00033, 0.00006, 0.00005, -0.00004]   # [wang]
  - name: upper_arm_l
    parent: trunk
    mobilizer: gimbal
    parent_frame: {position_m: [-0.02392, 0.07931, -0.16471], rotation_xyz_deg: [90, 0, 90]}
    child_frame: {rotation_xyz_deg: [90, 0, 90]}
    mass_kg: 2.0710
    com_m: [0.0033, -0.0781, -0.0656]
    inertia_kgm2: [0.01408, 0.00360, 0.01377]
  - name: lower_arm_l
    parent: upper_arm_l
    mobilizer: universal
    parent_frame: {position_m: [0.03349, -0.23909, -0.11772], rotation_xyz_deg: [0, 90, 180]}
    child_frame: {rotation_xyz_deg: [0, 90, 180]}
    mass_kg: 1.1067
    com_m: [0.0317, -0.0894, -0.0172]
    inertia_kgm2: [0.00385, 0.00170, 0.00482, 0.00155, 0.00008, -0.00008]
  - name: hand_l
    parent: lower_arm_l
    mobilizer: weld
    parent_frame: {position_m: [0.11061, -0.23216, -0.01461]}
    mass_kg: 0.3407
    com_m: [0.0317, -0.0416, 0.0089]
    inertia_kgm2: [0.00029, 0.00026, 0.00033, 0.00006, -0.00005, 0.00004]
  - name: thigh_r
    parent: pelvis
    mobilizer: gimbal                # hip: flexion (z), adduction (x), rotation (y) [wang, hamner]
    parent_frame: {position_m: [-0.0707, -0.0661, 0.0835], rotation_xyz_deg: [-90, 0, -90]}    # [hamner] hip_r
    child_frame: {rotation_xyz_deg: [-90, 0, -90]}
    mass_kg: 8.66230                 # [hamner] 9.3014 x 0.931289
    com_m: [0, -0.17, 0]             # [hamner]
    inertia_kgm2: [0.124700, 0.032688, 0.131498]                   # [hamner] (0.1339, 0.0351, 0.1412) x 0.931289
  - name: shank_r
    parent: thigh_r
    mobilizer: pin                   # knee, about z
    # [hamner] knee_r translation splines at 0 deg (-0.0041, -0.3959); the knee's sliding (y -0.399 at 30 deg
    # flexion) is dropped: a fixed pin [inferred].
    parent_frame: {position_m: [-0.0041, -0.3959, 0]}
    mass_kg: 3.45276                 # [hamner] 3.7075 x 0.931289
    com_m: [0, -0.1867, 0]           # [hamner]
    inertia_kgm2: [0.046937, 0.004750, 0.047589]                   # [hamner] (0.0504, 0.0051, 0.0511) x 0.931289
  - name: foot_r                     # Hamner's talus + calcaneus as one body, origin at the ankle
    parent: shank_r
    mobilizer: universal             # ankle: dorsiflexion (z), inversion (x) [wang]; Hamner's oblique ankle and
                                     # subtalar axes become body axes, the subtalar joint merged [inferred]
    parent_frame: {position_m: [0, -0.43, 0], rotation_xyz_deg: [-90, 0, -90]}    # [hamner] ankle_r
    child_frame: {rotation_xyz_deg: [-90, 0, -90]}
    mass_kg: 1.25724                 # [hamner] (talus 0.1 + calcn 1.25) x 0.931289
    # [inferred] mass-weighted COM of talus (at the ankle) and calcn (calcn origin (-0.04877, -0.04195, 0.00792)
    # from the ankle [hamner] + its COM (0.1, 0.03, 0))
    com_m: [0.047435, -0.011065, 0.007333]
    # [inferred] talus (0.001, 0.001, 0.001) and calcn (0.0014, 0.0039, 0.0041) [hamner] about the combined COM
    # (parallel axes), x 0.931289
    inertia_kgm2: [0.0022528, 0.0047950, 0.0049882, 0.0000528, -0.0000350, 0.0000082]
  - name: toes_r
    parent: foot_r
    mobilizer: pin                   # MTP, about z (Hamner's oblique MTP axis becomes z [inferred])
    # [hamner] calcn origin + mtp_r location (0.1788, -0.002, 0.00108) = (0.13003, -0.04395, 0.00900) from the ankle
    parent_frame: {position_m: [0.13003, -0.04395, 0.00900]}
    mass_kg: 0.201717                # [hamner] 0.2166 x 0.931289 (Wang's 0.2 kg toes have an "artificially large"
                                     # 0.087 kg m^2 inertia)
    com_m: [0.0346, 0.006, -0.0175]  # [hamner]
    # [hamner] (0.0001, 0.0011, 0.001) x 0.931289, each rounded up in its last digit so that Ixx + Izz >= Iyy
    # still holds (Hamner's moments meet the triangle inequality with equality)
    inertia_kgm2: [0.000093130, 0.00102442, 0.000931290]
  - name: thigh_l
    parent: pelvis
    mobilizer: gimbal
    parent_frame: {position_m: [-0.0707, -0.0661, -0.0835], rotation_xyz_deg: [90, 0, 90]}
    child_frame: {rotation_xyz_deg: [90, 0, 90]}
    mass_kg: 8.66230
    com_m: [0, -0.17, 0]
    inertia_kgm2: [0.124700, 0.032688, 0.131498]
  - name: shank_l
    parent: thigh_l
    mobilizer: pin
    parent_frame: {position_m: [-0.0041, -0.3959, 0]}
    mass_kg: 3.45276
    com_m: [0, -0.1867, 0]
    inertia_kgm2: [0.046937, 0.004750, 0.047589]
  - name: foot_l
    parent: shank_l
    mobilizer: universal
    parent_frame: {position_m: [0, -0.43, 0], rotation_xyz_deg: [90, 0, 90]}
    child_frame: {rotation_xyz_deg: [90, 0, 90]}
    mass_kg: 1.25724
    com_m: [0.047435, -0.011065, -0.007333]
    inertia_kgm2: [0.0022528, 0.0047950, 0.0049882, 0.0000528, 0.0000350, -0.0000082]
  - name: toes_l
    parent: foot_l
    mobilizer: pin
    parent_frame: {position_m: [0.13003, -0.04395, -0.00900]}
    mass_kg: 0.201717
    com_m: [0.0346, 0.006, 0.0175]
    inertia_kgm2: [0.000093130, 0.00102442, 0.000931290]

# Coordinates. clinical_name is the OpenSim (Hamner 2010) name of the raw q, in OpenSim's sign (q in rad or m).
# The sagittal hip, knee and ankle carry GH2010 inner angles for the MTUs and soft limits, with the 2D walker's
# conventions (docs/model_format.md): hip phi = 180 - flexion (q0 = hip_flexion), knee phi = 180 + q (q =
# knee_angle, negative in flexion), ankle phi = 90 - q0 (q0 = ankle_angle, dorsiflexion positive), so phi = 90 +
# plantarflexion. All other coordinates are the raw q (offset 0, sign 1), in degrees as named. The pelvis rotation
# is a quaternion (no coordinate); its translations are pelvis_tx, _ty, _tz.
coordinates:
  - {name: pelvis_tx, body: pelvis, q: 4, type: translational, sign: 1, clinical_name: pelvis_tx}
  - {name: pelvis_ty, body: pelvis, q: 5, type: translational, sign: 1, clinical_name: pelvis_ty}
  - {name: pelvis_tz, body: pelvis, q: 6, type: translational, sign: 1, clinical_name: pelvis_tz}
  - {name: lumbar_extension, body: trunk, q: 0, type: rotational, sign: 1, clinical_name: lumbar_extension}
  - {name: lumbar_bending, body: trunk, q: 1, type: rotational, sign: 1, clinical_name: lumbar_bending}
  - {name: lumbar_rotation, body: trunk, q: 2, type: rotational, sign: 1, clinical_name: lumbar_rotation}
  # Hamner's model has no neck (the head is part of its torso); names after Wang's q's.
  - {name: neck_extension, body: head, q: 0, type: rotational, sign: 1, clinical_name: neck_extension}
  - {name: neck_bending, body: head, q: 1, type: rotational, sign: 1, clinical_name: neck_bending}
  - {name: neck_rotation, body: head, q: 2, type: rotational, sign: 1, clinical_name: neck_rotation}
  - {name: arm_flex_r, body: upper_arm_r, q: 0, type: rotational, sign: 1, clinical_name: arm_flex_r}
  - {name: arm_add_r, body: upper_arm_r, q: 1, type: rotational, sign: 1, clinical_name: arm_add_r}
  - {name: arm_rot_r, body: upper_arm_r, q: 2, type: rotational, sign: 1, clinical_name: arm_rot_r}
  - {name: elbow_flex_r, body: lower_arm_r, q: 0, type: rotational, sign: 1, clinical_name: elbow_flex_r}
  - {name: pro_sup_r, body: lower_arm_r, q: 1, type: rotational, sign: 1, clinical_name: pro_sup_r}
  - {name: arm_flex_l, body: upper_arm_l, q: 0, type: rotational, sign: 1, clinical_name: arm_flex_l}
  - {name: arm_add_l, body: upper_arm_l, q: 1, type: rotational, sign: 1, clinical_name: arm_add_l}
  - {name: arm_rot_l, body: upper_arm_l, q: 2, type: rotational, sign: 1, clinical_name: arm_rot_l}
  - {name: elbow_flex_l, body: lower_arm_l, q: 0, type: rotational, sign: 1, clinical_name: elbow_flex_l}
  - {name: pro_sup_l, body: lower_arm_l, q: 1, type: rotational, sign: 1, clinical_name: pro_sup_l}
  - {name: hip_r, body: thigh_r, q: 0, type: rotational, offset_deg: 180, sign: -1, clinical_name: hip_flexion_r}
  - {name: hip_adduction_r, body: thigh_r, q: 1, type: rotational, sign: 1, clinical_name: hip_adduction_r}
  - {name: hip_rotation_r, body: thigh_r, q: 2, type: rotational, sign: 1, clinical_name: hip_rotation_r}
  - {name: knee_r, body: shank_r, q: 0, type: rotational, offset_deg: 180, sign: 1, clinical_name: knee_angle_r}
  - {name: ankle_r, body: foot_r, q: 0, type: rotational, offset_deg: 90, sign: -1, clinical_name: ankle_angle_r}
  - {name: subtalar_r, body: foot_r, q: 1, type: rotational, sign: 1, clinical_name: subtalar_angle_r}
  - {name: mtp_r, body: toes_r, q: 0, type: rotational, sign: 1, clinical_name: mtp_angle_r}
  - {name: hip_l, body: thigh_l, q: 0, type: rotational, offset_deg: 180, sign: -1, clinical_name: hip_flexion_l}
  - {name: hip_adduction_l, body: thigh_l, q: 1, type: rotational, sign: 1, clinical_name: hip_adduction_l}
  - {name: hip_rotation_l, body: thigh_l, q: 2, type: rotational, sign: 1, clinical_name: hip_rotation_l}
  - {name: knee_l, body: shank_l, q: 0, type: rotational, offset_deg: 180, sign: 1, clinical_name: knee_angle_l}
  - {name: ankle_l, body: foot_l, q: 0, type: rotational, offset_deg: 90, sign: -1, clinical_name: ankle_angle_l}
  - {name: subtalar_l, body: foot_l, q: 1, type: rotational, sign: 1, clinical_name: subtalar_angle_l}
  - {name: mtp_l, body: toes_l, q: 0, type: rotational, sign: 1, clinical_name: mtp_angle_l}

# GH2010 ground contact law (Geyer & Herr 2010; hmodel/nms_model.mdl) on 12 spheres: the paper's heel and ball cylinders (foot roll)
# as sphere pairs, and a pair on the toes. Constants and the stiffness analysis: docs/walker3d.md, "Contact".
contact:
  model: gh2010
  # [gh2010] per-point constants of models/gh2010_walker.yaml, unchanged. With 6 spheres a foot is 3x stiffer
  # vertically than GH2010's 2-point foot (static penetration BW/(12 x 100 BW/m) = 0.83 mm with all 12 loaded), but
  # its pitch stiffness about the centre of pressure in standing, 1 590 N m/rad, is below the 2D foot's 2 140 N m/rad
  # about the ankle (the spheres are 0.07-0.17 m apart, GH2010's points 0.2 m); a third of it (33 BW/m) made quiet
  # standing marginal (docs/walker3d.md). Horizontally 10x GH2010's per-point stiffness [inferred]: a 3D foot must
  # also resist yaw, and at BW/0.1 m per sphere its yaw stiffness about the foot's centre (sum of k r^2) was only
  # ~260 N m/rad (heel pair alone ~9), so the stance foot spun under the transverse hip servos; at BW/0.01 m it is
  # ~2 600 N m/rad. The contact modes stay below 1 100 1/s, slower than the fastest PD mode (docs/walker3d.md).
  vertical_stiffness_BW_per_m: 100       # k_gy = BW/0.01 m = 68 670 N/m per sphere [gh2010]
  vertical_max_velocity_mps: 3.0         # v_gy,max [numerics] GH2010: 0.03 (as models/gh2010_walker.yaml)
  horizontal_stiffness_BW_per_m: 100     # k_gx = BW/0.01 m = 68 670 N/m per sphere [inferred] (GH2010: BW/0.1 m): see above
  horizontal_max_velocity_mps: 0.3       # v_gx,max [numerics] GH2010: 0.03 (as models/gh2010_walker.yaml)
  stick_friction_coefficient: 0.9        # mu_stick [gh2010]
  slide_friction_coefficient: 0.8        # mu_slide [gh2010]
  stick_velocity_mps: 0.01               # [gh2010]
  ground_height_m: 0
  # Positions from the ankle (foot) or the MTP joint (toes). Heel: [scone] heel_r, (-0.085, -0.015, -0.005) from
  # the calcn COM (calcn (0.1, 0.03, 0)) = calcn (0.015, 0.015, -0.005) = ankle + (-0.03377, -0.02695, 0.00292),
  # r 0.03, split into a pair 5 cm apart in z [inferred] (Song & Geyer's 3D heel contact width 0.05 m,
  # fluitr/Gait_simulation Model/nms_MechInit.m). Ball: [scone] toe_lat_r and toe_med_r, calcn (0.1425, 0, 0.041)
  # and (0.185, 0, -0.0275), r 0.02 (the 5th and 1st metatarsal heads: a pair already). Toes: [wang] toe-tip
  # spheres at (0.06, 0, +-0.04) from the MTP joint, with the ball radius 0.02 [inferred] (Wang: 0.015). In the
  # standing pose the lowest points of heels, balls and toes lie within 1.5 mm of each other.
  points:
    - {name: heel_lat_r, body: foot_r, position_m: [-0.03377, -0.02695, 0.02792], radius_m: 0.03}
    - {name: heel_med_r, body: foot_r, position_m: [-0.03377, -0.02695, -0.02208], radius_m: 0.03}
    - {name: ball_lat_r, body: foot_r, position_m: [0.09373, -0.04195, 0.04892], radius_m: 0.02}
    - {name: ball_med_r, body: foot_r, position_m: [0.13623, -0.04195, -0.01958], radius_m: 0.02}
    - {name: toe_lat_r, body: toes_r, position_m: [0.06, 0, 0.04], radius_m: 0.02}
    - {name: toe_med_r, body: toes_r, position_m: [0.06, 0, -0.04], radius_m: 0.02}
    - {name: heel_lat_l, body: foot_l, position_m: [-0.03377, -0.02695, -0.02792], radius_m: 0.03}
    - {name: heel_med_l, body: foot_l, position_m: [-0.03377, -0.02695, 0.02208], radius_m: 0.03}
    - {name: ball_lat_l, body: foot_l, position_m: [0.09373, -0.04195, -0.04892], radius_m: 0.02}
    - {name: ball_med_l, body: foot_l, position_m: [0.13623, -0.04195, 0.01958], radius_m: 0.02}
    - {name: toe_lat_l, body: toes_l, position_m: [0.06, 0, -0.04], radius_m: 0.02}
    - {name: toe_med_l, body: toes_l, position_m: [0.06, 0, 0.04], radius_m: 0.02}

# The 8 MTU types of muscles/gh2010.yaml per leg (SOL TA GAS VAS HAM GLU HFL RF) on the sagittal inner angles, the
# same muscle file as the 2D walker [paper §3: eight MTUs per leg]; channels 0-7 right leg, 8-15 left leg.
muscles:
  set: muscles/gh2010.yaml
  options: {fiber_damping: 0.1}          # [numerics] GH2010: none (0); as models/gh2010_walker.yaml
  legs:
    - {suffix: _r, foot: foot_r, joints: {hip: hip_r, knee: knee_r, ankle: ankle_r}}
    - {suffix: _l, foot: foot_l, joints: {hip: hip_l, knee: knee_l, ankle: ankle_l}}

# What the gait controllers and measures need (docs/model_format.md, `gait:`). [inferred] The upper-body
# orientation Theta runs from the hip-joint midpoint on the pelvis (hips at [hamner] (-0.0707, -0.0661, +-0.0835))
# to the trunk's COM (its frame origin [wang]); the head point is the head's COM, the neck joint [wang]
# (0.01014, 0.22271, 0) plus the head COM offset [wang] (0.0415, 0.0859, 0), on the trunk; the leg length is the
# straight hip-ankle distance of this model (0.8259 m, tests/model/test_humanoid3d.cpp). The gait's sagittal plane
# turns with the pelvis heading (paper §4.4; SIMBICON's character frame, Yin et al. 2007).
gait:
  heading_body: pelvis
  trunk_body: trunk
  theta_base: {body: pelvis, station_m: [-0.0707, -0.0661, 0]}
  head_station_m: [0.05164, 0.30861, 0]
  leg_length_m: 0.8259

# Soft joint limits, GH2010's law (Geyer & Herr 2010; hmodel/nms_model.mdl). The sagittal hip, knee and ankle get GH2010's limits
# (inner angles) and stiffness [paper §3, gh2010]. The other DOFs get Wang's stops [wang] (degrees of the raw q, so
# the same anatomical range on both sides) with a per-limit stiffness [inferred]: the static load torque the limit
# holds at 10 deg past its bound, capped so that its damping k*dphi/omega_max stays below 1 200 1/s on the distal
# inertia at 10 deg past (stable at h = 1/1200 s). Numbers: docs/walker3d.md, "Soft limits".
soft_limits:
  stiffness_Nm_per_deg: 0.3              # k_js [gh2010]
  max_velocity_deg_per_s: 30             # omega_max [numerics] GH2010: 1 (as models/gh2010_walker.yaml)
  limits:
    - {coordinate: ankle_r, lower_deg: 70, upper_deg: 130}      # [gh2010]
    - {coordinate: knee_r, upper_deg: 175}                      # [gh2010]
    - {coordinate: hip_r, upper_deg: 230}                       # [gh2010]
    - {coordinate: ankle_l, lower_deg: 70, upper_deg: 130}
    - {coordinate: knee_l, upper_deg: 175}
    - {coordinate: hip_l, upper_deg: 230}
    # Back: Wang's pelvis-in-trunk stops (tilt -5..10, list -5..5, rotation -15..15) seen from the pelvis
    # (tilt inverted); 100 N m load (31.9 kg above it, COM ~0.32 m up) -> 10 N m/deg.
    - {coordinate: lumbar_extension, lower_deg: -10, upper_deg: 5, stiffness_Nm_per_deg: 10}
    - {coordinate: lumbar_bending, lower_deg: -5, upper_deg: 5, stiffness_Nm_per_deg: 10}
    - {coordinate: lumbar_rotation, lower_deg: -15, upper_deg: 15, stiffness_Nm_per_deg: 10}
    # Neck: head 4.34 kg, COM 0.095 m from the joint: 4 N m -> 0.4 N m/deg.
    - {coordinate: neck_extension, lower_deg: -80, upper_deg: 50, stiffness_Nm_per_deg: 0.4}
    - {coordinate: neck_bending, lower_deg: -60, upper_deg: 50, stiffness_Nm_per_deg: 0.4}
    - {coordinate: neck_rotation, lower_deg: -80, upper_deg: 80, stiffness_Nm_per_deg: 0.4}
    # Shoulder: arm 3.5 kg, COM ~0.25 m out: 8.6 N m -> 1 N m/deg.
    - {coordinate: arm_flex_r, lower_deg: -80, upper_deg: 160, stiffness_Nm_per_deg: 1}
    - {coordinate: arm_add_r, lower_deg: -45, upper_deg: 45, stiffness_Nm_per_deg: 1}
    - {coordinate: arm_rot_r, lower_deg: -20, upper_deg: 20, stiffness_Nm_per_deg: 1}
    - {coordinate: arm_flex_l, lower_deg: -80, upper_deg: 160, stiffness_Nm_per_deg: 1}
    - {coordinate: arm_add_l, lower_deg: -45, upper_deg: 45, stiffness_Nm_per_deg: 1}
    - {coordinate: arm_rot_l, lower_deg: -20, upper_deg: 20, stiffness_Nm_per_deg: 1}
    # Elbow: forearm + hand 1.45 kg, COM ~0.13 m out: 1.8 N m -> 0.2 N m/deg.
    - {coordinate: elbow_flex_r, lower_deg: 0, upper_deg: 120, stiffness_Nm_per_deg: 0.2}
    - {coordinate: pro_sup_r, lower_deg: -90, upper_deg: 40, stiffness_Nm_per_deg: 0.2}
    - {coordinate: elbow_flex_l, lower_deg: 0, upper_deg: 120, stiffness_Nm_per_deg: 0.2}
    - {coordinate: pro_sup_l, lower_deg: -90, upper_deg: 40, stiffness_Nm_per_deg: 0.2}
    # Hip adduction: single stance, 56 kg above the hip at half the hip width 0.0835 m: 46 N m -> 5 N m/deg.
    # Hip rotation: Wang's stops as published (-120..20, internal positive); capped by the leg's 0.05 kg m^2 about
    # its long axis -> 3 N m/deg.
    - {coordinate: hip_adduction_r, lower_deg: -20, upper_deg: 20, stiffness_Nm_per_deg: 5}
    - {coordinate: hip_rotation_r, lower_deg: -120, upper_deg: 20, stiffness_Nm_per_deg: 3}
    - {coordinate: hip_adduction_l, lower_deg: -20, upper_deg: 20, stiffness_Nm_per_deg: 5}
    - {coordinate: hip_rotation_l, lower_deg: -120, upper_deg: 20, stiffness_Nm_per_deg: 3}
    # Ankle inversion (subtalar): Wang's -2..35; capped by the foot's 0.003 kg m^2 about x -> 0.15 N m/deg.
    - {coordinate: subtalar_r, lower_deg: -2, upper_deg: 35, stiffness_Nm_per_deg: 0.15}
    - {coordinate: subtalar_l, lower_deg: -2, upper_deg: 35, stiffness_Nm_per_deg: 0.15}

# The toe joint is a spring [paper §4.4]: "spring constant of 30 Nm/rad, target angle 0, and no damping".
joint_springs:
  - {coordinate: mtp_r, stiffness_Nm_per_rad: 30, target_deg: 0}
  - {coordinate: mtp_l, stiffness_Nm_per_rad: 30, target_deg: 0}

# Quiet standing [inferred]: hips straight (180), knees at their 175 deg GH2010 limit (the 2D walker's stance knee),
# ankles at 83 deg (7 deg dorsiflexion) so that the foot is tilted 2 deg toes-up, which puts the heel and ball
# spheres on the floor together (at zero ankle angle the heel spheres' lowest points are 5 mm above the balls');
# arms in Wang's A-pose (all 0). pelvis_ty: the pelvis origin 0.9486 m above the lowest sphere point, minus the
# ~1 mm static penetration (a simulation's initial state places the root along the up axis anyway).
default_pose:
  pelvis_tx: 0
  pelvis_ty: 0.948
  pelvis_tz: 0
  hip_r: 180
  knee_r: 175
  ankle_r: 83
  hip_l: 180
  knee_l: 175
  ankle_l: 83
