# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), stage 6
# (models/scenarios/humanoid3d_walk_1.25_stage6.yaml: every sample run 20 s under three fixed steps, the mean cost
# counts; stopped after 36 generations, 576 evaluations, 1238 s wall; cost 798.97): the legs' reflex controller
# humanoid3d_walk_1.25_stage6_reflex.yaml (provenance: scenario, seed, generations, evaluations, cost) with the §4.4
# out-of-plane, upper-body and arm servos at the optimized values (bioloco optimize's best_composition.yaml).
# 20 s checks (bioloco simulate models/humanoid3d.yaml --controller THIS --duration 20 [--fixed-step S]): walks 20 s
# with simulate's default step (0.81 m/s) and at 0.000833333333333333 s (0.80 m/s); falls at 15.66 s at 1/2400 s.
format: bioloco-composition/1
name: humanoid3d_walk_1.25_stage6
components:
  - {type: reflex, file: humanoid3d_walk_1.25_stage6_reflex.yaml}
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1272.7321200404356, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 742.17875693245935, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1}, kp_Nm_per_rad: 244.47461394534099, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 696.49879972230963, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.25188216847687001, c_v_rad_s_per_m: 0.23625715019794852}, leg: _r, stance: {kp_Nm_per_rad: 837.09907809217634, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 696.49879972230963, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.25188216847687001, c_v_rad_s_per_m: 0.23625715019794852}, leg: _l, stance: {kp_Nm_per_rad: 837.09907809217634, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, global: {body: thigh_r, axis: y, sign: 1}, kp_Nm_per_rad: 414.81795866970049, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _r, stance: {kp_Nm_per_rad: 346.48879100368953, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: hip_rotation_l, global: {body: thigh_l, axis: y, sign: -1}, kp_Nm_per_rad: 414.81795866970049, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _l, stance: {kp_Nm_per_rad: 346.48879100368953, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 48.720843562570629, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _r, stance: {kp_Nm_per_rad: 125.35583937490492, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 48.720843562570629, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _l, stance: {kp_Nm_per_rad: 125.35583937490492, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.32059818895164832
    theta_de_deg: 1.5152956584365844
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
initial_state:
  pelvis_vx_mps: 1.0437412393179972
  joints_deg: {ankle_l: 81.82639047543046, ankle_r: 91.96229742697724, hip_l: 178.50442854554814, hip_r: 132.75081406686675, knee_l: 173.45222026755457, knee_r: 171.30365665027352}
