# The 3D humanoid's out-of-plane and upper-body control while walking (Wang et al. 2012 §4.4): joint PD servos
# with two states switched at foot strike on every DOF the 16 leg MTUs do not drive (the toes are a passive
# 30 N m/rad spring in the model), and arm swing. Included by the 3D walking controllers and scenarios
# (`{type: include, file: humanoid3d_walk_posture.yaml}`), next to a `reflex` component for the legs.
#   - global targets [paper §4.4]: coronal ankle -> foot roll; coronal stance hip -> pelvis roll; coronal swing
#     hip -> the thigh's roll with SIMBICON's balance law (theta_d0 = 0 + c_d d + c_v v in the coronal plane);
#     coronal back -> torso roll ("the global orientation of the torso instead of the local joint angle"); neck ->
#     head pitch and roll (keeps the head upright); transverse stance hip -> pelvis heading; transverse back ->
#     torso heading. Roll and pitch are measured in the pelvis heading frame (the model's gait: heading_body).
#   - arms [paper §4.4]: kp 30 N m/rad, kd 3 N m s/rad, target 0, except the sagittal and transverse shoulder and
#     the elbow (arm_swing: theta_s = alpha_arm (theta_h^same - theta_h^other) + beta theta_de, phi_s = gamma
#     theta_de, elbow theta_de).
# Gains [simbicon] = the Wang/Dorn port (simbody/simbody Simbody/examples/ExampleSIMBICON.cpp @ 8141b315): kp 300,
# kd 2 sqrt(kp) = 34.6; neck 100/20; hip adduction 1000/100; ankle inversion 30/11; c_d 0.5 rad/m, c_v 0.2 rad s/m.
# Changed [numerics] as for quiet standing (humanoid3d_stand_pd.yaml, docs/walker3d.md "Stiffness"): hip kd 40,
# ankle inversion kd 3, so no PD mode is faster than the fixed 1/1200 s step allows; back extension and bending kp
# 1000 [inferred] (static stability of the upper body, docs/walker3d.md "Standing"). Stance foot roll kp 120, kd 3
# [marelli: "coronal foot 120, 10" in stance; kd capped by numerics]. beta = -13/48, gamma = -13/96, alpha_arm
# -0.25 and theta_de 10 deg [marelli, unverified; alpha's sign: ArmSwing.h] until optimized. The signs of the
# global servos are checked by tests/control/test_out_of_plane_control.cpp.
format: bioloco-composition/1
name: humanoid3d_walk_posture
components:
  - type: joint_pd
    name: out_of_plane
    servos:
      - {coordinate: lumbar_extension, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_bending, global: {body: trunk, axis: x, sign: 1, frame: heading},
         kp_Nm_per_rad: 1000, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 1000}
      - {coordinate: lumbar_rotation, global: {body: trunk, axis: y, sign: 1},
         kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300}
      - {coordinate: neck_extension, global: {body: head, axis: z, sign: 1, frame: heading},
         kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_bending, global: {body: head, axis: x, sign: 1, frame: heading},
         kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: neck_rotation, kp_Nm_per_rad: 100, kd_Nms_per_rad: 20, target_deg: 0, max_torque_Nm: 100}
      - {coordinate: arm_add_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_r, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: arm_add_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: pro_sup_l, kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0}
      - {coordinate: hip_adduction_r, global: {body: thigh_r, axis: x, sign: 1, frame: heading},
         kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000,
         swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}, leg: _r,
         stance: {kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0,
                  global: {body: pelvis, axis: x, sign: -1, frame: heading}}}
      - {coordinate: hip_adduction_l, global: {body: thigh_l, axis: x, sign: -1, frame: heading},
         kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0, max_torque_Nm: 1000,
         swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}, leg: _l,
         stance: {kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0,
                  global: {body: pelvis, axis: x, sign: 1, frame: heading}}}
      - {coordinate: hip_rotation_r, kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300,
         leg: _r, stance: {kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0,
                           global: {body: pelvis, axis: y, sign: -1}}}
      - {coordinate: hip_rotation_l, kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0, max_torque_Nm: 300,
         leg: _l, stance: {kp_Nm_per_rad: 300, kd_Nms_per_rad: 34.6, target_deg: 0,
                           global: {body: pelvis, axis: y, sign: 1}}}
      - {coordinate: subtalar_r, global: {body: foot_r, axis: x, sign: 1, frame: heading},
         kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30,
         leg: _r, stance: {kp_Nm_per_rad: 120, kd_Nms_per_rad: 3, target_deg: 0}}
      - {coordinate: subtalar_l, global: {body: foot_l, axis: x, sign: -1, frame: heading},
         kp_Nm_per_rad: 30, kd_Nms_per_rad: 3, target_deg: 0, max_torque_Nm: 30,
         leg: _l, stance: {kp_Nm_per_rad: 120, kd_Nms_per_rad: 3, target_deg: 0}}
  - type: arm_swing
    name: arms
    alpha_arm: -0.25
    theta_de_deg: 10
    beta: -0.2708333
    gamma: -0.1354167
    kp_Nm_per_rad: 30
    kd_Nms_per_rad: 3
    arms:
      - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
      - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
