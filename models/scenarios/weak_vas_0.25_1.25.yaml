# VAS weak (Wang et al. 2012 §6), continuation: 1.25 m/s on the walker with VAS F0 x 0.25 (scenario `strength:`),
# from the 30 % controller (weak_vas_0.3_1.25.yaml): the smaller step the 30 % -> 20 % search (40 generations, no
# walker: weak_vas_0.2_1.25.yaml) called for. Result (80 generations, 1280 evaluations, 1312 s): a walker,
# models/controllers/weak_vas_0.25_1.25.yaml (cost 3.123, 1.254 m/s; walks 20 s under all three fixed steps).
# Run: bioloco optimize models/scenarios/weak_vas_0.25_1.25.yaml --out results/opt_weak_vas_0.25_1.25 --threads 2
format: bioloco-scenario/1
name: weak_vas_0.25_1.25
model: ../gh2010_walker.yaml
strength: {VAS: 0.25}
controller: ../controllers/weak_vas_0.3_1.25.yaml

simulation:
  duration_s: 12
  integrator: fixed_see        # the default of bioloco simulate (docs/benchmarks.md)
  fixed_step_s: 0.000833333333333333
  robust_to:                   # a sample that walks must also walk at the paper's 2400 Hz (worst cost counts)
    - {integrator: fixed_see, fixed_step_s: 0.000416666666666667}

objective:
  target_speed_mps: 1.25
  w_speed: 100                 # per (m/s)^2 per simulated second
  w_fall: 200                 # per second lost to a fall (>= w_speed * max(v*^2, (v_max - v*)^2))
  w_effort: paper              # 0.004 / model mass
  w_M: 100
  w_L: 0.5
  w_cot: 0
  w_upright: 2                 # upper-body orientation (paper section 5), per rad^2 per s
  upright_target_deg: 3
  w_head: 0.002                # head stability (paper section 5), per (m/s^2)^2 per s
  failure_cost: 1.0e+6

cmaes:
  population_size: 16
  max_generations: 80
  seed: 1
  sigma: 0.4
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
