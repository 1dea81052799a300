# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), stage 5
# (models/scenarios/humanoid3d_walk_1.25_stage5.yaml: every sample run under three fixed steps, the mean cost counts;
# 150 generations, 2400 evaluations, 5714 s wall; cost 285.17): the legs' reflex controller
# humanoid3d_walk_1.25_stage5_reflex.yaml (provenance: scenario, seed, generations, evaluations, cost) with the §4.4
# out-of-plane, upper-body and arm servos at the optimized values (bioloco optimize's best_composition.yaml).
# 20 s checks (bioloco simulate models/humanoid3d.yaml --controller THIS --duration 20 [--fixed-step S]): falls at
# 14.23 s with simulate's default step (0.88 m/s), 10.72 s at 0.000833333333333333, 15.97 s at 1/2400 s (1.01 m/s).
format: bioloco-composition/1
name: humanoid3d_walk_1.25_stage5
components:
  - {type: reflex, file: humanoid3d_walk_1.25_stage5_reflex.yaml}
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1273.71087248036, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 758.01990943199553, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1}, kp_Nm_per_rad: 236.63431873213247, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 694.61545849856077, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.2532865666805032, c_v_rad_s_per_m: 0.23827372561865828}, leg: _r, stance: {kp_Nm_per_rad: 859.20639823104227, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 694.61545849856077, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.2532865666805032, c_v_rad_s_per_m: 0.23827372561865828}, leg: _l, stance: {kp_Nm_per_rad: 859.20639823104227, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, global: {body: thigh_r, axis: y, sign: 1}, kp_Nm_per_rad: 421.03418870532101, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _r, stance: {kp_Nm_per_rad: 351.30378489364227, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: hip_rotation_l, global: {body: thigh_l, axis: y, sign: -1}, kp_Nm_per_rad: 421.03418870532101, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _l, stance: {kp_Nm_per_rad: 351.30378489364227, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 48.382530419291619, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _r, stance: {kp_Nm_per_rad: 132.18025451891643, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 48.382530419291619, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _l, stance: {kp_Nm_per_rad: 132.18025451891643, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.30623172898332102
    theta_de_deg: 0.81471932228925548
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
initial_state:
  pelvis_vx_mps: 1.0382468724842069
  joints_deg: {ankle_l: 82.77921786118814, ankle_r: 91.8384543375502, hip_l: 179.19606281036658, hip_r: 133.0185829777619, knee_l: 172.59363797434096, knee_r: 171.15393252868847}
