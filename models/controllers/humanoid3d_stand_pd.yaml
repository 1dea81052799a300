# Quiet standing of the 3D humanoid (models/humanoid3d.yaml) held by joint PD servos alone: every joint DOF but the
# toes (a passive 30 N m/rad spring in the model) gets a servo; the 16 MTUs stay at their minimum excitation. Targets
# are the model's standing pose (inner angles: hips 180, knees 175, ankles 83 deg; all other DOFs 0, arms in the
# A-pose). Check: bioloco simulate models/humanoid3d.yaml --controller models/controllers/humanoid3d_stand_pd.yaml
# --duration 5 --out DIR. Numbers and measurements: docs/walker3d.md, "Standing".
#
# Gains start from the Wang/Dorn SIMBICON port [simbicon] (simbody/simbody Simbody/examples/ExampleSIMBICON.cpp
# @ 8141b315: kp 300, kd 2 sqrt(kp) = 34.6 by default; neck 100/20; hip flexion and adduction 1000/100, "overdamped";
# ankle inversion 30/11; torques clamped to +-kp, kept here as max_torque_Nm) and the paper's arm gains [paper §4.4:
# "spring and damper constants for all arm joints 30 Nm/rad and 3 Nms/rad, target angles 0"]. Changed:
#   - kd [numerics], so that no PD mode is faster than ~1 650 1/s at the default fixed 1/1200 s step (stable for
#     |lambda| < 2/h = 2 400 1/s): hip flexion/adduction 100 -> 40 (with 100 the light pelvis, 11 kg, pitches
#     against both hips at 3 200 1/s), ankle flexion 34.6 -> 11 (the foot + toes, 0.012 kg m^2 about the ankle,
#     3 700 1/s), ankle inversion 11 -> 3 (0.003 kg m^2 about x, 4 300 1/s);
#   - kp [inferred], so that quiet standing is statically stable: leaning the whole body by theta must cost more joint
#     and contact stiffness than gravity gives back, sum_j G_j/K_j < 1 with G_j = g * (mass above joint j) * (height of
#     its COM above j): the contact (663/3 170 = 0.21), ankles (623 N m/rad), knees (289), hips (149), back (110) and
#     neck (4). The SIMBICON gains give 0.21 + 623/600 + 289/600 + 149/2000 + 110/300 + 4/100 = 2.2 (the ankles alone
#     1.04: SIMBICON's stance ankles track a global foot target, and the paper's legs are muscle-driven) and the
#     model falls forward within 1.8-2.5 s; ankle 2000, knee 1000, back extension/bending 1000 give 0.74, and it
#     stands (COM within 2.6 cm of its start over 5 s).
format: bioloco-composition/1
name: humanoid3d_stand_pd
components:
  - type: joint_pd
    name: posture
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}  # kp [inferred] (300), kd [simbicon]
      - {coordinate: lumbar_bending, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}    # kp [inferred] (300), kd [simbicon]
      - {coordinate: lumbar_rotation, kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}     # [simbicon]
      - {coordinate: neck_extension, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}        # [simbicon]
      - {coordinate: neck_bending, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}          # [simbicon]
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}         # [simbicon]
      - {coordinate: arm_flex_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}               # [paper §4.4]
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: arm_rot_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: elbow_flex_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: arm_flex_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: arm_rot_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: elbow_flex_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
      - {coordinate: hip_r, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 180, max_torque_Nm: 1000}             # kp [simbicon], kd [numerics] (100)
      - {coordinate: hip_adduction_r, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000}     # kp [simbicon], kd [numerics] (100)
      - {coordinate: hip_rotation_r, kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}      # [simbicon]
      - {coordinate: knee_r, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 175, max_torque_Nm: 1000}          # kp [inferred] (300), kd [simbicon]
      - {coordinate: ankle_r, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 11, target_deg: 83, max_torque_Nm: 2000}            # kp [inferred] (300), kd [numerics] (34.6)
      - {coordinate: subtalar_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}               # kp [simbicon], kd [numerics] (11)
      - {coordinate: hip_l, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 180, max_torque_Nm: 1000}
      - {coordinate: hip_adduction_l, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: hip_rotation_l, kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: knee_l, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 175, max_torque_Nm: 1000}
      - {coordinate: ankle_l, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 11, target_deg: 83, max_torque_Nm: 2000}
      - {coordinate: subtalar_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30}
initial_state:
  pelvis_vx_mps: 0
  joints_deg: {hip_r: 180, knee_r: 175, ankle_r: 83, hip_l: 180, knee_l: 175, ankle_l: 83}
