# Quiet standing of the default GH2010 walker (models/gh2010_walker.yaml) held by joint PD servos alone: a
# controller composed only from a file (no reflexes; the 16 MTUs stay at their minimum excitation). Targets are the
# model's standing pose (inner angles: hips 180, knees 175, ankles 85 deg). Gains: the ankle must carry the whole
# body's gravitational stiffness m g h ~ 80 * 9.81 * 1.0 = 785 N m/rad (both ankles), the hips the HAT's
# 53.5 * 9.81 * 0.35 = 184 N m/rad; chosen 4-5x larger.
# Check: bioloco simulate models/gh2010_walker.yaml --controller models/controllers/stand_pd.yaml --duration 5
format: bioloco-composition/1
name: stand_pd
components:
  - type: joint_pd
    name: posture
    servos:
      - {coordinate: hip_r, kp_Nm_per_rad: 800, kd_Nms_per_rad: 40, target_deg: 180}
      - {coordinate: hip_l, kp_Nm_per_rad: 800, kd_Nms_per_rad: 40, target_deg: 180}
      - {coordinate: knee_r, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 20, target_deg: 175}
      - {coordinate: knee_l, kp_Nm_per_rad: 1000, kd_Nms_per_rad: 20, target_deg: 175}
      - {coordinate: ankle_r, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 5, target_deg: 85}
      - {coordinate: ankle_l, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 5, target_deg: 85}
initial_state:
  pelvis_vx_mps: 0
  joints_deg: {hip_r: 180, knee_r: 175, ankle_r: 85, hip_l: 180, knee_l: 175, ankle_l: 85}
