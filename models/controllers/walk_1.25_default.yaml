# Optimized for 1.25 m/s on the default (non-stiff) walker models/gh2010_walker.yaml, from the hand-tuned
# gh2010_walk_balance.yaml (which falls after 1.2 s on this model). Command:
#   bioloco optimize models/scenarios/walk_1.25_default.yaml --out results/opt_walk_default --threads 2
# seed 1, lambda 16, 55 free parameters, 12 s evaluations at a fixed 1/1200 s step (semi-explicit Euler), each
# walking sample also simulated at 1/2400 s (robust_to; the worse cost counts); stopped after 71 generations =
# 1136 evaluations, 7.5 min wall on 2 cores; best from generation 68: cost 1.901 (speed 0.003, effort 1.898),
# 12 s at 1.2516 m/s.
# Check: bioloco simulate models/gh2010_walker.yaml --controller models/controllers/walk_1.25_default.yaml
#   --duration 20  ->  20 s without falling, 25.04 m at 1.252 m/s, 30 steps, CoT 3.79 J/(kg m), 30.9x real time;
#   also 20 s at 1.252-1.254 m/s with see2 1e-3 and 1e-2, rk3 1e-3 and a 1/2400 s step; 60 s at 1.251 m/s.
# Convergence: docs/figures/opt_walk_1.25_default_convergence.png; the provenance block is the optimizer's own.
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/walk_1.25_default.yaml"
  scenario_name: "walk_1.25_default"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/gh2010_walk_balance.yaml"
  seed: 1
  population_size: 16
  generation_found: 68
  generations_done: 71
  evaluations: 1136
  wall_time_s: 450.485
  cost: 1.9012192934633634
  terms:
    speed: 0.0030203467568556295
    fall: 0
    effort: 1.8981989467065077
    cot: 0
    upright: 0
    head: 0
  status: "ok"
  mean_speed_mps: 1.2515864916106658
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.0013203877736492082
    stance.p.TA: 0.02734579414487274
    stance.p.GAS: 0.0008614366493445835
    stance.p.VAS: 0.09903159003926867
    stance.p.HAM: 0.05327248509324895
    stance.p.GLU: 0.08668483342339411
    stance.p.HFL: 0.062299939251759896
    stance.G_SOL: 1.1736224135416793
    stance.G_TA: 1.184147692544003
    stance.H_TA: 0.7295880290207821
    stance.G_SOL_TA: 0.3992299560778645
    stance.G_GAS: 1.1661043332480001
    stance.G_VAS: 1.1191952006685102
    stance.k_theta: 1.944955689815005
    stance.theta_k_off_deg: 7.441761029971142
    stance.trunk_pd.HAM.K_per_rad: 2.1056474594938237
    stance.trunk_pd.HAM.D_s_per_rad: 0.23381824226929415
    stance.trunk_pd.GLU.K_per_rad: 2.130767924009198
    stance.trunk_pd.GLU.D_s_per_rad: 0.22821779670504572
    stance.trunk_pd.HFL.K_per_rad: 1.9908572299254457
    stance.trunk_pd.HFL.D_s_per_rad: 0.2393612273587498
    stance.trunk_pd.HFL.target_deg: 5.1452644763558615
    stance.s.GLU: 0.26367342591233434
    stance.s.HFL: 0.26468389183234664
    stance.d_SI: 9.598313577989678
    swing.q.TA: 0.012899141308534432
    swing.q.HFL: 0.01030227892151812
    swing.q.HAM: 0.000704707768406353
    swing.G_TA: 1.127323207356007
    swing.H_TA: 0.6633504242536028
    swing.G_HAM: 0.5570761594142919
    swing.G_GLU: 0.42768256792373016
    swing.G_HFL: 0.5718361483959788
    swing.H_HFL: 0.4861836618339983
    swing.G_HAM_HFL: 3.791657968587984
    swing.H_HAM: 0.9124254863310371
    swing.k_Theta: 1.174231302575242
    swing.sp_pd.VAS.K_per_rad: 0.021254805652369584
    swing.sp_pd.VAS.D_s_per_rad: 0.013297845080251877
    swing.sp_pd.VAS.target_deg: 5.915374100447551
    swing.sp_pd.GLU.K_per_rad: 1.1711054429692447
    swing.sp_pd.GLU.D_s_per_rad: 0.1862852945743395
    swing.sp_pd.HFL.K_per_rad: 1.0745958220120546
    swing.sp_pd.HFL.D_s_per_rad: 0.20702711257752715
    swing.theta_h0_deg: 27.609396212304215
    swing.d_SP: -0.05469121806691534
    balance.c_d_rad_per_m: 0.3589471392416729
    balance.c_v_rad_s_per_m: -0.018930677216865133
    initial_state.pelvis_vx_mps: 1.320827250989076
    initial_state.joints_deg.hip_l: 178.48688331124964
    initial_state.joints_deg.knee_l: 173.98654048498292
    initial_state.joints_deg.ankle_l: 79.7879351302838
    initial_state.joints_deg.hip_r: 139.1355813406731
    initial_state.joints_deg.knee_r: 174.32475630945882
    initial_state.joints_deg.ankle_r: 86.01802980539325

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.0013203877736492082, TA: 0.02734579414487274, GAS: 0.0008614366493445835, VAS: 0.09903159003926867, HAM: 0.05327248509324895, RF: 0.01, GLU: 0.08668483342339411, HFL: 0.062299939251759896}
  G_SOL: 1.1736224135416793
  G_TA: 1.184147692544003
  H_TA: 0.7295880290207821
  G_SOL_TA: 0.3992299560778645
  G_GAS: 1.1661043332480001
  G_VAS: 1.1191952006685102
  k_theta: 1.944955689815005
  theta_k_off_deg: 7.441761029971142
  trunk_pd:
    HAM: {K_per_rad: 2.1056474594938237, D_s_per_rad: 0.23381824226929415, target_deg: 6}
    GLU: {K_per_rad: 2.130767924009198, D_s_per_rad: 0.22821779670504572, target_deg: 6}
    HFL: {K_per_rad: 1.9908572299254457, D_s_per_rad: 0.2393612273587498, target_deg: 5.1452644763558615}
  s: {VAS: 0.3, RF: 0, GLU: 0.26367342591233434, HFL: 0.26468389183234664}
  d_SI: 9.598313577989678

swing:
  q: {SOL: 0.01, TA: 0.012899141308534432, GAS: 0.01, VAS: 0.01, HAM: 0.000704707768406353, RF: 0.01, GLU: 0.01, HFL: 0.01030227892151812}
  G_TA: 1.127323207356007
  H_TA: 0.6633504242536028
  G_HAM: 0.5570761594142919
  G_GLU: 0.42768256792373016
  G_HFL: 0.5718361483959788
  H_HFL: 0.4861836618339983
  G_HAM_HFL: 3.791657968587984
  H_HAM: 0.9124254863310371
  k_Theta: 1.174231302575242
  sp_pd:
    VAS: {K_per_rad: 0.021254805652369584, D_s_per_rad: 0.013297845080251877, target_deg: 5.915374100447551}
    GLU: {K_per_rad: 1.1711054429692447, D_s_per_rad: 0.1862852945743395}
    HFL: {K_per_rad: 1.0745958220120546, D_s_per_rad: 0.20702711257752715}
  theta_h0_deg: 27.609396212304215
  d_SP: -0.05469121806691534

balance:
  c_d_rad_per_m: 0.3589471392416729
  c_v_rad_s_per_m: -0.018930677216865133
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.320827250989076
  joints_deg: {ankle_l: 79.7879351302838, ankle_r: 86.01802980539325, hip_l: 178.48688331124964, hip_r: 139.1355813406731, knee_l: 173.98654048498292, knee_r: 174.32475630945882}
