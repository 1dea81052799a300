# The §4.4 out-of-plane, upper-body and arm control of humanoid3d_walk_1.25_stage5.yaml at its optimized values,
# as a file to include (the start of stage 6). Structure as humanoid3d_walk_posture_stage2.yaml.
format: bioloco-composition/1
name: humanoid3d_walk_posture_stage5
components:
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
