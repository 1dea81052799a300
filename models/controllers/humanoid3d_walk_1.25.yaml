# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), as far as the optimization has
# come (stage 2 of models/scenarios/humanoid3d_walk_1.25.yaml; provenance in humanoid3d_walk_1.25_reflex.yaml):
# the legs' reflex controller with the §4.4 out-of-plane, upper-body and arm servos of humanoid3d_walk_posture.yaml
# at the values the optimizer found (coronal hip and SIMBICON coronal gains, transverse hip, coronal ankle and back
# stiffnesses, alpha_arm, theta_de; written by bioloco optimize as best_composition.yaml). It does NOT walk yet:
# it falls at 5.57 s with the step it was optimized with, and at 2.70 s with bioloco simulate's default, on the
# model of stages 1-2 (horizontal contact 10 BW/m); on today's model (100 BW/m, since stage 3) at 2.05 s:
#   bioloco simulate models/humanoid3d.yaml --controller models/controllers/humanoid3d_walk_1.25.yaml --duration 10 --out DIR
#   bioloco simulate ... --fixed-step 0.000833333333333333   (the optimizer's step: 5.57 s)
format: bioloco-composition/1
name: humanoid3d_walk_1.25
components:
  - {type: reflex, file: humanoid3d_walk_1.25_reflex.yaml}
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1022.4122842640693, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 950.75768057267464, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1}, kp_Nm_per_rad: 232.88549439583755, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 918.57002287723969, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.24980955841223346, c_v_rad_s_per_m: 0.27150384722335863}, leg: _r, stance: {kp_Nm_per_rad: 1026.9972164925921, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 918.57002287723969, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.24980955841223346, c_v_rad_s_per_m: 0.27150384722335863}, leg: _l, stance: {kp_Nm_per_rad: 1026.9972164925921, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, kp_Nm_per_rad: 331.51210403282403, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _r, stance: {kp_Nm_per_rad: 285.70573230352284, kd_Nms_per_rad: 34.6, target_deg: 0, global: {body: pelvis, axis: y, sign: -1}}}
      - {coordinate: hip_rotation_l, kp_Nm_per_rad: 331.51210403282403, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _l, stance: {kp_Nm_per_rad: 285.70573230352284, kd_Nms_per_rad: 34.6, target_deg: 0, global: {body: pelvis, axis: y, sign: 1}}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 27.022135288491814, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _r, stance: {kp_Nm_per_rad: 137.54662446853726, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 27.022135288491814, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _l, stance: {kp_Nm_per_rad: 137.54662446853726, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.24891549723279099
    theta_de_deg: 3.1316515762312802
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
initial_state:
  pelvis_vx_mps: 1.0402562722625919
  joints_deg: {ankle_l: 83.98651740111747, ankle_r: 90.05764330577465, hip_l: 182.47950987730115, hip_r: 127.1188049584133, knee_l: 173.54906572416652, knee_r: 165.66977459073408}
