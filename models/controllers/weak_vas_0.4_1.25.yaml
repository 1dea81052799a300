# VAS weak, continuation stage 1 of 2 (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with VAS at
# 40 % of its F0, from nwalk (walk_1.25_default.yaml). Made by:
#   bioloco optimize models/scenarios/weak_vas_0.4_1.25.yaml --out DIR --threads 2
# seed 1, 40 generations (best from generation 26), 640 evaluations, 190 s wall; cost 2.961, 1.248 m/s.
# It is the start of stage 2 (weak_vas_1.25.yaml: 10 %, the paper's).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_vas_0.4_1.25.yaml"
  scenario_name: "weak_vas_0.4_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 26
  generations_done: 40
  evaluations: 640
  wall_time_s: 189.609
  cost: 2.9610045681874597
  terms:
    speed: 0.0028643762161292283
    fall: 0
    effort: 2.057905515134998
    cot: 0
    upright: 0.39894824094867176
    head: 0.5012864358876603
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2484550145048876
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    VAS: 0.4
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.002496290941275906
    stance.p.TA: 0.04791135872024792
    stance.p.GAS: 0.007803075138096788
    stance.p.VAS: 0.1496057320245645
    stance.p.HAM: 0.0261957002436531
    stance.p.GLU: 0.08977682962519318
    stance.p.HFL: 0.07996883937203386
    stance.G_SOL: 1.1243552197851614
    stance.G_TA: 0.9974919259796948
    stance.H_TA: 0.7105800117517443
    stance.G_SOL_TA: 0.4306014922263971
    stance.G_GAS: 1.0918219729822272
    stance.G_VAS: 1.2225159429310748
    stance.k_theta: 1.8391607028324184
    stance.theta_k_off_deg: 9.525154507845684
    stance.trunk_pd.HAM.K_per_rad: 2.143212391877981
    stance.trunk_pd.HAM.D_s_per_rad: 0.20850418357288442
    stance.trunk_pd.GLU.K_per_rad: 2.288719916926709
    stance.trunk_pd.GLU.D_s_per_rad: 0.24320922440163315
    stance.trunk_pd.HFL.K_per_rad: 1.7097743241360115
    stance.trunk_pd.HFL.D_s_per_rad: 0.232523932367589
    stance.trunk_pd.HFL.target_deg: 3.9502900351862693
    stance.s.GLU: 0.2678769791597901
    stance.s.HFL: 0.26666752924333115
    stance.d_SI: 9.455880128341741
    swing.q.TA: 5.345073541915962e-05
    swing.q.HFL: 0.004385108039057605
    swing.q.HAM: 2.5727472048056805e-06
    swing.G_TA: 1.2401717209801602
    swing.H_TA: 0.6814059391688977
    swing.G_HAM: 0.571569574320297
    swing.G_GLU: 0.40882372286035673
    swing.G_HFL: 0.5720575038184403
    swing.H_HFL: 0.44663244350479836
    swing.G_HAM_HFL: 4.044324943524819
    swing.H_HAM: 0.8559240234447552
    swing.k_Theta: 1.1743366626772864
    swing.sp_pd.VAS.K_per_rad: 0.03803658058186436
    swing.sp_pd.VAS.D_s_per_rad: 0.051078548742518
    swing.sp_pd.VAS.target_deg: 3.2143696786053835
    swing.sp_pd.GLU.K_per_rad: 0.9009726377692215
    swing.sp_pd.GLU.D_s_per_rad: 0.17767493527282316
    swing.sp_pd.HFL.K_per_rad: 1.2296439822927436
    swing.sp_pd.HFL.D_s_per_rad: 0.20975449419998482
    swing.theta_h0_deg: 25.530753104469266
    swing.d_SP: -0.0621046296349016
    stance.p.RF: 0.03314171290548098
    stance.s.VAS: 0.3316165699965535
    stance.s.RF: 0.02778731914101604
    swing.q.SOL: 0.012238243735908911
    swing.q.GAS: 0.016842049860635214
    swing.q.VAS: 1.6663795711011065e-06
    swing.q.RF: 0.013945040191998463
    swing.q.GLU: 0.017780156066531015
    balance.c_d_rad_per_m: 0.3211976541342926
    balance.c_v_rad_s_per_m: 0.07183827405668797
    initial_state.pelvis_vx_mps: 1.305884714315483
    initial_state.joints_deg.hip_l: 179.60916693640493
    initial_state.joints_deg.knee_l: 177.4302264228945
    initial_state.joints_deg.ankle_l: 80.59687988981018
    initial_state.joints_deg.hip_r: 142.85316523834894
    initial_state.joints_deg.knee_r: 175.2914857955024
    initial_state.joints_deg.ankle_r: 85.67072770269921

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.002496290941275906, TA: 0.04791135872024792, GAS: 0.007803075138096788, VAS: 0.1496057320245645, HAM: 0.0261957002436531, RF: 0.03314171290548098, GLU: 0.08977682962519318, HFL: 0.07996883937203386}
  G_SOL: 1.1243552197851614
  G_TA: 0.9974919259796948
  H_TA: 0.7105800117517443
  G_SOL_TA: 0.4306014922263971
  G_GAS: 1.0918219729822272
  G_VAS: 1.2225159429310748
  k_theta: 1.8391607028324184
  theta_k_off_deg: 9.525154507845684
  trunk_pd:
    HAM: {K_per_rad: 2.143212391877981, D_s_per_rad: 0.20850418357288442, target_deg: 6}
    GLU: {K_per_rad: 2.288719916926709, D_s_per_rad: 0.24320922440163315, target_deg: 6}
    HFL: {K_per_rad: 1.7097743241360115, D_s_per_rad: 0.232523932367589, target_deg: 3.9502900351862698}
  s: {VAS: 0.3316165699965535, RF: 0.02778731914101604, GLU: 0.2678769791597901, HFL: 0.26666752924333115}
  d_SI: 9.455880128341741

swing:
  q: {SOL: 0.012238243735908911, TA: 5.345073541915962e-05, GAS: 0.016842049860635214, VAS: 1.6663795711011065e-06, HAM: 2.5727472048056805e-06, RF: 0.013945040191998463, GLU: 0.017780156066531015, HFL: 0.004385108039057605}
  G_TA: 1.2401717209801602
  H_TA: 0.6814059391688977
  G_HAM: 0.571569574320297
  G_GLU: 0.40882372286035673
  G_HFL: 0.5720575038184403
  H_HFL: 0.44663244350479836
  G_HAM_HFL: 4.044324943524819
  H_HAM: 0.8559240234447552
  k_Theta: 1.1743366626772864
  sp_pd:
    VAS: {K_per_rad: 0.03803658058186436, D_s_per_rad: 0.051078548742518, target_deg: 3.2143696786053835}
    GLU: {K_per_rad: 0.9009726377692215, D_s_per_rad: 0.17767493527282316}
    HFL: {K_per_rad: 1.2296439822927436, D_s_per_rad: 0.20975449419998482}
  theta_h0_deg: 25.530753104469266
  d_SP: -0.0621046296349016

balance:
  c_d_rad_per_m: 0.3211976541342926
  c_v_rad_s_per_m: 0.07183827405668797
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.305884714315483
  joints_deg: {ankle_l: 80.59687988981018, ankle_r: 85.67072770269921, hip_l: 179.60916693640493, hip_r: 142.85316523834894, knee_l: 177.4302264228945, knee_r: 175.2914857955024}
