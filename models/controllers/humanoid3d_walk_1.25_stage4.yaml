# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), stage 4 (models/scenarios/humanoid3d_walk_1.25_stage4.yaml, 200 generations): the legs'
# reflex controller humanoid3d_walk_1.25_stage4_reflex.yaml (provenance: scenario, seed, generations, evaluations, cost) with the §4.4
# out-of-plane, upper-body and arm servos at the optimized values (bioloco optimize's best_composition.yaml).
format: bioloco-composition/1
name: humanoid3d_walk_1.25_stage4
components:
  - {type: reflex, file: humanoid3d_walk_1.25_stage4_reflex.yaml}
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1202.3860410024865, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 608.88328604980097, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1}, kp_Nm_per_rad: 254.50429575319953, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 842.85840754087201, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.27930071567799086, c_v_rad_s_per_m: 0.23470402351246503}, leg: _r, stance: {kp_Nm_per_rad: 904.19684488729251, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 842.85840754087201, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000, swing_balance: {c_d_rad_per_m: 0.27930071567799086, c_v_rad_s_per_m: 0.23470402351246503}, leg: _l, stance: {kp_Nm_per_rad: 904.19684488729251, kd_Nms_per_rad: 40, target_deg: 0, global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, global: {body: thigh_r, axis: y, sign: 1}, kp_Nm_per_rad: 416.57490881901907, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _r, stance: {kp_Nm_per_rad: 334.75098270375446, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: hip_rotation_l, global: {body: thigh_l, axis: y, sign: -1}, kp_Nm_per_rad: 416.57490881901907, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300, leg: _l, stance: {kp_Nm_per_rad: 334.75098270375446, kd_Nms_per_rad: 34.6, target_deg: 0, local: true}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading}, kp_Nm_per_rad: 43.589787318805307, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _r, stance: {kp_Nm_per_rad: 135.6508012180665, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading}, kp_Nm_per_rad: 43.589787318805307, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30, leg: _l, stance: {kp_Nm_per_rad: 135.6508012180665, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.3422856923018559
    theta_de_deg: 1.7243000815708174
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
initial_state:
  pelvis_vx_mps: 0.9872924972428854
  joints_deg: {ankle_l: 84.0409145186397, ankle_r: 92.93786334528167, hip_l: 180.90439226305813, hip_r: 132.40282334041353, knee_l: 173.3039660319172, knee_r: 170.9796863019052}
