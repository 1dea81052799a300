# Model: made and checked on the literal GH2010 model, now models/gh2010_walker_literal.yaml (it was called
# gh2010_walker.yaml until that name went to the non-stiff default model); simulate it there with --integrator see2.
# Optimized for 1.25 m/s: bioloco optimize from the hand-tuned walking controller gh2010_walk_balance.yaml.
# Command: bioloco optimize models/scenarios/walk_1.25_from_balance.yaml --out results/opt_walk_1.25b --threads 2
#          (stopped after 14 generations, i.e. 224 evaluations, 23.5 min wall on 2 cores; best from generation 10)
# Check:   bioloco simulate models/gh2010_walker_literal.yaml --integrator see2 --controller models/controllers/walk_1.25_optimized.yaml
#          --duration 20  ->  20 s without falling, 24.97 m at 1.249 m/s, 30 steps, CoT 3.55 J/(kg m) (see2 1e-3)
# Convergence: docs/figures/opt_walk_1.25_convergence.png; the provenance block below is the optimizer's own.
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "gh2010_walk_balance_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/walk_1.25_from_balance.yaml"
  scenario_name: "walk_1.25_from_balance"
  model: "models/gh2010_walker_literal.yaml"
  model_at_the_time: "models/gh2010_walker.yaml (the literal GH2010 model, renamed since)"
  initial_controller: "models/controllers/gh2010_walk_balance.yaml"
  seed: 1
  population_size: 16
  generation_found: 10
  generations_done: 14
  evaluations: 224
  wall_time_s: 1408.536
  cost: 1.786432783321579
  terms:
    speed: 0.0001840519803067171
    fall: 0
    effort: 1.7862487313412723
    cot: 0
  status: "ok"
  mean_speed_mps: 1.2504290127973694
  simulated_time_s: 10
  duration_s: 10
  integrator: "see2"
  accuracy: 0.001
  free:
    stance.p.SOL: 0.005446145050825626
    stance.p.TA: 0.005947811148774565
    stance.p.GAS: 0.004404766123985633
    stance.p.VAS: 0.08316953662950738
    stance.p.HAM: 0.042093640896389034
    stance.p.GLU: 0.0458020094557057
    stance.p.HFL: 0.05683584044480622
    stance.G_SOL: 1.1996018191757583
    stance.G_TA: 1.1336229219313612
    stance.H_TA: 0.7146455771752149
    stance.G_SOL_TA: 0.37177055327853903
    stance.G_GAS: 1.0954351190401639
    stance.G_VAS: 1.2070889475224147
    stance.k_theta: 2.0326670476985473
    stance.theta_k_off_deg: 9.844427666708809
    stance.trunk_pd.HAM.K_per_rad: 1.785378507763108
    stance.trunk_pd.HAM.D_s_per_rad: 0.20372486500027695
    stance.trunk_pd.GLU.K_per_rad: 1.8152138879878719
    stance.trunk_pd.GLU.D_s_per_rad: 0.20812631528289433
    stance.trunk_pd.HFL.K_per_rad: 1.9484513584962382
    stance.trunk_pd.HFL.D_s_per_rad: 0.20430967325882737
    stance.trunk_pd.HFL.target_deg: 5.641063613407071
    stance.s.GLU: 0.24024359058553865
    stance.s.HFL: 0.2537893941410321
    stance.d_SI: 9.99857462219341
    swing.q.TA: 7.664968888140833e-06
    swing.q.HFL: 0.006248353657409665
    swing.q.HAM: 0.0005145710606117588
    swing.G_TA: 1.1097481919219845
    swing.H_TA: 0.6866769941534621
    swing.G_HAM: 0.6429266005986992
    swing.G_GLU: 0.48502141326468357
    swing.G_HFL: 0.4780623623703145
    swing.H_HFL: 0.6613264403117308
    swing.G_HAM_HFL: 4.088760883749127
    swing.H_HAM: 0.8222000445074341
    swing.k_Theta: 1.1029509164218412
    swing.sp_pd.VAS.K_per_rad: 0.08281243480740592
    swing.sp_pd.VAS.D_s_per_rad: 0.007723626796801783
    swing.sp_pd.VAS.target_deg: 5.130429710979028
    swing.sp_pd.GLU.K_per_rad: 0.9837557890987343
    swing.sp_pd.GLU.D_s_per_rad: 0.19937953745562353
    swing.sp_pd.HFL.K_per_rad: 0.9924982952539361
    swing.sp_pd.HFL.D_s_per_rad: 0.20052109835235696
    swing.theta_h0_deg: 23.843250753632777
    swing.d_SP: -0.11347472159583312
    balance.c_d_rad_per_m: 0.31782781683267086
    balance.c_v_rad_s_per_m: -0.04782002805342423
    initial_state.pelvis_vx_mps: 1.3342338915979024
    initial_state.joints_deg.hip_l: 175.9674944961106
    initial_state.joints_deg.knee_l: 174.25847809572107
    initial_state.joints_deg.ankle_l: 84.22648132673555
    initial_state.joints_deg.hip_r: 140.32534063578728
    initial_state.joints_deg.knee_r: 174.25209711593465
    initial_state.joints_deg.ankle_r: 89.47818816923272

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.005446145050825626, TA: 0.005947811148774565, GAS: 0.004404766123985633, VAS: 0.08316953662950738, HAM: 0.042093640896389034, RF: 0.01, GLU: 0.0458020094557057, HFL: 0.05683584044480622}
  G_SOL: 1.1996018191757583
  G_TA: 1.1336229219313612
  H_TA: 0.7146455771752149
  G_SOL_TA: 0.37177055327853903
  G_GAS: 1.0954351190401639
  G_VAS: 1.2070889475224147
  k_theta: 2.0326670476985473
  theta_k_off_deg: 9.844427666708809
  trunk_pd:
    HAM: {K_per_rad: 1.785378507763108, D_s_per_rad: 0.20372486500027695, target_deg: 6}
    GLU: {K_per_rad: 1.8152138879878719, D_s_per_rad: 0.20812631528289433, target_deg: 6}
    HFL: {K_per_rad: 1.9484513584962382, D_s_per_rad: 0.20430967325882737, target_deg: 5.641063613407071}
  s: {VAS: 0.3, RF: 0, GLU: 0.24024359058553865, HFL: 0.2537893941410321}
  d_SI: 9.99857462219341

swing:
  q: {SOL: 0.01, TA: 7.664968888140833e-06, GAS: 0.01, VAS: 0.01, HAM: 0.0005145710606117588, RF: 0.01, GLU: 0.01, HFL: 0.006248353657409665}
  G_TA: 1.1097481919219845
  H_TA: 0.6866769941534621
  G_HAM: 0.6429266005986992
  G_GLU: 0.48502141326468357
  G_HFL: 0.4780623623703145
  H_HFL: 0.6613264403117308
  G_HAM_HFL: 4.088760883749127
  H_HAM: 0.8222000445074341
  k_Theta: 1.1029509164218412
  sp_pd:
    VAS: {K_per_rad: 0.08281243480740592, D_s_per_rad: 0.007723626796801783, target_deg: 5.130429710979028}
    GLU: {K_per_rad: 0.9837557890987343, D_s_per_rad: 0.19937953745562353}
    HFL: {K_per_rad: 0.9924982952539361, D_s_per_rad: 0.20052109835235696}
  theta_h0_deg: 23.843250753632777
  d_SP: -0.11347472159583312

balance:
  c_d_rad_per_m: 0.31782781683267086
  c_v_rad_s_per_m: -0.04782002805342423
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3342338915979024
  joints_deg: {ankle_l: 84.22648132673555, ankle_r: 89.47818816923272, hip_l: 175.9674944961106, hip_r: 140.32534063578728, knee_l: 174.25847809572107, knee_r: 174.25209711593465}
