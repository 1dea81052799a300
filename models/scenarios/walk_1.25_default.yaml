# Walking at 1.25 m/s with bioloco's default (non-stiff) GH2010 walker, models/gh2010_walker.yaml, integrated
# like the paper with a fixed step (here 1/1200 s, semi-explicit Euler: docs/benchmarks.md). CMA-ES over the
# stance and swing reflex gains and offsets, stance preparation, the SIMBICON balance gains and the initial state,
# from the hand-tuned controller gh2010_walk_balance.yaml (tuned on the literal GH2010 model, where it walks at
# 1.40 m/s; on this model it falls after 1.2 s).
# Run: bioloco optimize models/scenarios/walk_1.25_default.yaml --out results/opt_walk_default --threads 2
# Format and objective: docs/optimizer.md. Steps (sigma_i) are in the parameter's file units (degrees for _deg);
# CMA-ES searches x_i = (p_i - p0_i)/step_i from x = 0 with global sigma 1. Bounds default to the ranges the
# controller loader accepts.
format: bioloco-scenario/1
name: walk_1.25_default
model: ../gh2010_walker.yaml
controller: ../controllers/gh2010_walk_balance.yaml

simulation:
  duration_s: 12
  integrator: fixed_see        # the default of bioloco simulate (docs/benchmarks.md)
  fixed_step_s: 0.000833333333333333
  robust_to:                   # a sample that walks must also walk at the paper's 2400 Hz (worst cost counts)
    - {integrator: fixed_see, fixed_step_s: 0.000416666666666667}

objective:
  target_speed_mps: 1.25
  w_speed: 100                 # per (m/s)^2 per simulated second
  w_fall: 200                  # per second lost to a fall (>= w_speed * 1.25^2 = 156: falling never pays)
  w_effort: paper              # 0.004 / model mass
  w_M: 100
  w_L: 0.5
  w_cot: 0
  failure_cost: 1.0e+6

cmaes:
  population_size: 16
  max_generations: 400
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
