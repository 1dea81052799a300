# The 3D humanoid walking at 1.25 m/s, stage 6 (issue "The paper's 3D humanoid walks"): from stage 5
# (humanoid3d_walk_1.25_stage5.yaml: reflex file humanoid3d_walk_1.25_stage5_reflex.yaml, its section 4.4 values in
# humanoid3d_walk_posture_stage5.yaml) with 20 s evaluations, the length a shipped walker must walk: stage 5's best
# (12 s evaluations) falls at 10.7-16.0 s in 20 s runs. As stage 5 otherwise: robust_cost mean over three fixed
# steps, the same free parameters.
# Run: bioloco optimize models/scenarios/humanoid3d_walk_1.25_stage6.yaml --out results/opt_humanoid3d_walk_1.25_s6 --threads 2
format: bioloco-scenario/1
name: humanoid3d_walk_1.25_stage6
model: ../humanoid3d.yaml
controller: ../controllers/humanoid3d_walk_1.25_stage5_reflex.yaml
components:
  - {type: include, file: ../controllers/humanoid3d_walk_posture_stage5.yaml}

simulation:
  duration_s: 20
  integrator: fixed_see        # the default of bioloco simulate (docs/benchmarks.md)
  fixed_step_s: 8.3333333333333339e-04   # bioloco simulate's default, the double nearest 1/1200 s
  robust_to:
    - {integrator: fixed_see, fixed_step_s: 0.000833333333333333}   # 4e-16 s shorter (stage 4's main step)
    - {integrator: fixed_see, fixed_step_s: 0.000416666666666667}   # the paper's 2400 Hz
  robust_cost: mean            # every sample runs under all three; the mean of their terms counts

objective:
  target_speed_mps: 1.25
  w_speed: 100                 # per (m/s)^2 per simulated second
  w_fall: 200                  # per second lost to a fall
  w_effort: paper              # 0.004 / model mass
  w_M: 100
  w_L: 0.5                     # sagittal hip, knee, ankle limits only (paper section 5.1)
  w_R: 1                       # the section 4.4 servos and arm swing (paper section 5.1)
  w_cot: 0
  w_upright: 2                 # upper-body orientation (paper section 5), per rad^2 per s
  upright_target_deg: 3
  w_head: 0.002                # head stability (paper section 5), per (m/s^2)^2 per s
  w_heading: 100               # 3D: pelvis heading, per rad^2 per s beyond an RMS of 5 deg
  heading_tolerance_deg: 5
  w_lateral: 100               # 3D: lateral COM drift, per m^2 beyond 0.25 m
  lateral_tolerance_m: 0.25
  failure_cost: 1.0e+6

cmaes:
  population_size: 16
  max_generations: 150
  seed: 6
  sigma: 0.15
  bounds: piecewise_quadratic


free:
  # Stance pre-stimulations and reflex gains
  - {name: stance.p.SOL, step: 0.01, upper: 0.5}
  - {name: stance.p.TA, step: 0.01, upper: 0.5}
  - {name: stance.p.GAS, step: 0.01, upper: 0.5}
  - {name: stance.p.VAS, step: 0.02, upper: 0.5}
  - {name: stance.p.HAM, step: 0.02, upper: 0.5}
  - {name: stance.p.GLU, step: 0.02, upper: 0.5}
  - {name: stance.p.HFL, step: 0.02, upper: 0.5}
  - {name: stance.G_SOL, step: 0.1, upper: 5}
  - {name: stance.G_TA, step: 0.1, upper: 5}
  - {name: stance.H_TA, step: 0.05, lower: 0.3, upper: 1.2}
  - {name: stance.G_SOL_TA, step: 0.05, upper: 3}
  - {name: stance.G_GAS, step: 0.1, upper: 5}
  - {name: stance.G_VAS, step: 0.1, upper: 5}
  - {name: stance.k_theta, step: 0.2, upper: 10}
  - {name: stance.theta_k_off_deg, step: 2}
  - {name: stance.trunk_pd.HAM.K_per_rad, step: 0.2, upper: 10}
  - {name: stance.trunk_pd.HAM.D_s_per_rad, step: 0.02, upper: 2}
  - {name: stance.trunk_pd.GLU.K_per_rad, step: 0.2, upper: 10}
  - {name: stance.trunk_pd.GLU.D_s_per_rad, step: 0.02, upper: 2}
  - {name: stance.trunk_pd.HFL.K_per_rad, step: 0.2, upper: 10}
  - {name: stance.trunk_pd.HFL.D_s_per_rad, step: 0.02, upper: 2}
  - {name: stance.trunk_pd.HFL.target_deg, step: 1, lower: -20, upper: 30}
  - {name: stance.s.GLU, step: 0.03}
  - {name: stance.s.HFL, step: 0.03}
  - {name: stance.d_SI, step: 0.1, lower: -1, upper: 10}    # 10 = off (GH2010)
  # Swing pre-stimulations, reflex gains and stance preparation
  - {name: swing.q.TA, step: 0.01, upper: 0.5}
  - {name: swing.q.HFL, step: 0.01, upper: 0.5}
  - {name: swing.q.HAM, step: 0.01, upper: 0.5}
  - {name: swing.G_TA, step: 0.1, upper: 5}
  - {name: swing.H_TA, step: 0.05, lower: 0.3, upper: 1.2}
  - {name: swing.G_HAM, step: 0.05, upper: 3}
  - {name: swing.G_GLU, step: 0.05, upper: 3}
  - {name: swing.G_HFL, step: 0.05, upper: 3}
  - {name: swing.H_HFL, step: 0.05, lower: 0.3, upper: 1.2}
  - {name: swing.G_HAM_HFL, step: 0.2, upper: 10}
  - {name: swing.H_HAM, step: 0.05, lower: 0.3, upper: 1.2}
  - {name: swing.k_Theta, step: 0.1, upper: 5}
  - {name: swing.sp_pd.VAS.K_per_rad, step: 0.1, upper: 5}
  - {name: swing.sp_pd.VAS.D_s_per_rad, step: 0.02, upper: 1}
  - {name: swing.sp_pd.VAS.target_deg, step: 2, lower: 0, upper: 45}
  - {name: swing.sp_pd.GLU.K_per_rad, step: 0.1, upper: 5}
  - {name: swing.sp_pd.GLU.D_s_per_rad, step: 0.02, upper: 1}
  - {name: swing.sp_pd.HFL.K_per_rad, step: 0.1, upper: 5}
  - {name: swing.sp_pd.HFL.D_s_per_rad, step: 0.02, upper: 1}
  - {name: swing.theta_h0_deg, step: 2, lower: 0, upper: 60}
  - {name: swing.d_SP, step: 0.05, lower: -10, upper: 1}    # -10 = off (GH2010)
  # Table 1 campaign: every MTU parameter of the paper free (RF included; the default scenario fixed 10)
  - {name: stance.p.RF, step: 0.01, upper: 0.5}
  - {name: stance.s.VAS, step: 0.03}
  - {name: stance.s.RF, step: 0.03}
  - {name: swing.q.SOL, step: 0.01, upper: 0.5}
  - {name: swing.q.GAS, step: 0.01, upper: 0.5}
  - {name: swing.q.VAS, step: 0.01, upper: 0.5}
  - {name: swing.q.RF, step: 0.01, upper: 0.5}
  - {name: swing.q.GLU, step: 0.01, upper: 0.5}
  # Balance (SIMBICON hip target)
  - {name: balance.c_d_rad_per_m, step: 0.05, lower: -3, upper: 3}
  - {name: balance.c_v_rad_s_per_m, step: 0.05, lower: -3, upper: 3}
  # Initial state
  - {name: initial_state.pelvis_vx_mps, step: 0.05, lower: 0.5, upper: 2.5}
  - {name: initial_state.joints_deg.hip_l, step: 2, lower: 140, upper: 200}
  - {name: initial_state.joints_deg.knee_l, step: 2, lower: 140, upper: 185}
  - {name: initial_state.joints_deg.ankle_l, step: 2, lower: 60, upper: 110}
  - {name: initial_state.joints_deg.hip_r, step: 2, lower: 110, upper: 190}
  - {name: initial_state.joints_deg.knee_r, step: 2, lower: 130, upper: 185}
  - {name: initial_state.joints_deg.ankle_r, step: 2, lower: 60, upper: 110}
  # §4.4 out-of-plane and upper-body parameters (left = right)
  - name: components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m
    also: [components.out_of_plane.servos.hip_adduction_l.swing_balance.c_d_rad_per_m]
    step: 0.1
    lower: -2
    upper: 3
  - name: components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m
    also: [components.out_of_plane.servos.hip_adduction_l.swing_balance.c_v_rad_s_per_m]
    step: 0.05
    lower: -2
    upper: 3
  - name: components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad
    also: [components.out_of_plane.servos.hip_adduction_l.kp_Nm_per_rad]
    step: 100
    lower: 50
    upper: 3000
  - name: components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad
    also: [components.out_of_plane.servos.hip_adduction_l.stance.kp_Nm_per_rad]
    step: 100
    lower: 50
    upper: 3000
  - name: components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad
    also: [components.out_of_plane.servos.hip_rotation_l.kp_Nm_per_rad]
    step: 30
    lower: 5
    upper: 1000
  - name: components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad
    also: [components.out_of_plane.servos.hip_rotation_l.stance.kp_Nm_per_rad]
    step: 30
    lower: 5
    upper: 1000
  - name: components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad
    also: [components.out_of_plane.servos.subtalar_l.stance.kp_Nm_per_rad]
    step: 20
    lower: 5
    upper: 600
  - name: components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad
    also: [components.out_of_plane.servos.subtalar_l.kp_Nm_per_rad]
    step: 5
    lower: 2
    upper: 200
  - {name: components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad, step: 100, lower: 100, upper: 3000}
  - {name: components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad, step: 100, lower: 100, upper: 3000}
  - {name: components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad, step: 30, lower: 10, upper: 1000}
  - {name: components.arms.alpha_arm, step: 0.05, lower: -1.5, upper: 1.5}
  - {name: components.arms.theta_de_deg, step: 3, lower: 0, upper: 90}
