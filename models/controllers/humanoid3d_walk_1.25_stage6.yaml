# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), stage 6
# (models/scenarios/humanoid3d_walk_1.25_stage6.yaml: every sample run 20 s under three fixed steps, the mean cost
# counts; stopped after 74 generations, 1184 evaluations, 2150 s wall; cost 411.07): the legs' reflex controller
# humanoid3d_walk_1.25_stage6_reflex.yaml (provenance: scenario, seed, generations, evaluations, cost) with the §4.4
# out-of-plane, upper-body and arm servos at the optimized values (bioloco optimize's best_composition.yaml).
# 20 s checks (bioloco simulate models/humanoid3d.yaml --controller THIS --duration 20 [--fixed-step S]): walks the
# 20 s under all three: 0.836 m/s with simulate's default step, 0.822 m/s at 0.000833333333333333 s, 1.217 m/s at
# 1/2400 s (the paper's step).
format: bioloco-composition/1
name: humanoid3d_walk_1.25_stage6
components:
  - {type: reflex, file: humanoid3d_walk_1.25_stage6_reflex.yaml}
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1302.0093715690598, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 708.60575819768246, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1}, kp_Nm_per_rad: 224.23794869819565, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 691.72854778748979, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.22656974014696135, c_v_rad_s_per_m: 0.24543781350512714}, leg: _r, stance: {kp_Nm_per_rad: 799.03565192781548, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 691.72854778748979, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.22656974014696135, c_v_rad_s_per_m: 0.24543781350512714}, leg: _l, stance: {kp_Nm_per_rad: 799.03565192781548, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, global: {body: thigh_r, axis: y, sign: 1}, kp_Nm_per_rad: 424.59388035633475, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _r, stance: {kp_Nm_per_rad: 343.39085412421838, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: hip_rotation_l, global: {body: thigh_l, axis: y, sign: -1}, kp_Nm_per_rad: 424.59388035633475, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _l, stance: {kp_Nm_per_rad: 343.39085412421838, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 54.485690919830617, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _r, stance: {kp_Nm_per_rad: 130.62935048773218, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 54.485690919830617, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _l, stance: {kp_Nm_per_rad: 130.62935048773218, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.33897691072860614
    theta_de_deg: 0.93449467019839616
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
initial_state:
  pelvis_vx_mps: 1.011828883793843
  joints_deg: {ankle_l: 82.23273900773144, ankle_r: 91.91382284008078, hip_l: 178.51337398441865, hip_r: 133.1333633811034, knee_l: 174.3095748614874, knee_r: 169.85912654204068}
