# VAS weak, continuation (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with VAS at 30 % of its
# F0, from the 40 % controller (weak_vas_0.4_1.25.yaml). Made by:
#   bioloco optimize models/scenarios/weak_vas_0.3_1.25.yaml --out DIR --threads 2
# seed 1, 60 generations (best from generation 32), 960 evaluations, 800 s wall (shared machine); cost 3.081, 1.248 m/s.
# The direct steps 40 % -> 25 % (40 generations: falls at 4.5 s), -> 20 % and -> 10 % found
# no walker; this is the start of the next step toward the paper's 10 %.
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_vas_0.3_1.25.yaml"
  scenario_name: "weak_vas_0.3_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/weak_vas_0.4_1.25.yaml"
  seed: 1
  population_size: 16
  generation_found: 32
  generations_done: 60
  evaluations: 960
  wall_time_s: 799.517
  cost: 3.0813865666884523
  terms:
    speed: 0.005608743354974398
    fall: 0
    effort: 2.1471257533608448
    cot: 0
    upright: 0.4632914668631286
    head: 0.46536060310950444
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2478380673470684
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    VAS: 0.3
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.008871172850185662
    stance.p.TA: 0.06746350896222826
    stance.p.GAS: 5.107328142720316e-06
    stance.p.VAS: 0.15742112258170762
    stance.p.HAM: 0.042733320381584894
    stance.p.GLU: 0.1140335433421148
    stance.p.HFL: 0.09647633981104228
    stance.G_SOL: 1.0803695241298947
    stance.G_TA: 1.2039134506697713
    stance.H_TA: 0.698584372976565
    stance.G_SOL_TA: 0.36080390063513296
    stance.G_GAS: 0.9845096276803054
    stance.G_VAS: 1.3261766909715218
    stance.k_theta: 1.7790915213632097
    stance.theta_k_off_deg: 8.604933061444266
    stance.trunk_pd.HAM.K_per_rad: 2.1152988555480907
    stance.trunk_pd.HAM.D_s_per_rad: 0.22592062935082877
    stance.trunk_pd.GLU.K_per_rad: 2.039323821931401
    stance.trunk_pd.GLU.D_s_per_rad: 0.2327904054930845
    stance.trunk_pd.HFL.K_per_rad: 1.4972497871178059
    stance.trunk_pd.HFL.D_s_per_rad: 0.21436020624392707
    stance.trunk_pd.HFL.target_deg: 3.1086039596264627
    stance.s.GLU: 0.30808293746527554
    stance.s.HFL: 0.24894647927095803
    stance.d_SI: 9.524289380825051
    swing.q.TA: 0.00699294459156635
    swing.q.HFL: 0.00521080506213167
    swing.q.HAM: 0.010067492666402519
    swing.G_TA: 1.177901879181368
    swing.H_TA: 0.6978334679413635
    swing.G_HAM: 0.49491162345197376
    swing.G_GLU: 0.35336094622130987
    swing.G_HFL: 0.617002375508604
    swing.H_HFL: 0.46682920701586017
    swing.G_HAM_HFL: 3.7424919780249524
    swing.H_HAM: 0.8397933265749413
    swing.k_Theta: 1.1494919985636491
    swing.sp_pd.VAS.K_per_rad: 0.03226072503462625
    swing.sp_pd.VAS.D_s_per_rad: 0.07848966025312441
    swing.sp_pd.VAS.target_deg: 5.592579283578976
    swing.sp_pd.GLU.K_per_rad: 0.8096749811542385
    swing.sp_pd.GLU.D_s_per_rad: 0.14694604646394552
    swing.sp_pd.HFL.K_per_rad: 1.2921938407063693
    swing.sp_pd.HFL.D_s_per_rad: 0.24405254642404012
    swing.theta_h0_deg: 25.696757673228674
    swing.d_SP: -0.0957996047149158
    stance.p.RF: 0.04204895312191255
    stance.s.VAS: 0.41268191386762576
    stance.s.RF: 0.060345055015257595
    swing.q.SOL: 2.3359969712661438e-05
    swing.q.GAS: 0.00039283384514865113
    swing.q.VAS: 0.013081471298936703
    swing.q.RF: 0.02205217395864008
    swing.q.GLU: 0.0019138503874535223
    balance.c_d_rad_per_m: 0.2972861329082654
    balance.c_v_rad_s_per_m: 0.10346799113389202
    initial_state.pelvis_vx_mps: 1.3943508810609797
    initial_state.joints_deg.hip_l: 179.68447537034373
    initial_state.joints_deg.knee_l: 180.334803068662
    initial_state.joints_deg.ankle_l: 83.54762429558556
    initial_state.joints_deg.hip_r: 143.1482681400906
    initial_state.joints_deg.knee_r: 174.64215302053603
    initial_state.joints_deg.ankle_r: 84.97446294050846

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.008871172850185662, TA: 0.06746350896222826, GAS: 5.107328142720316e-06, VAS: 0.15742112258170762, HAM: 0.042733320381584894, RF: 0.04204895312191255, GLU: 0.1140335433421148, HFL: 0.09647633981104228}
  G_SOL: 1.0803695241298947
  G_TA: 1.2039134506697713
  H_TA: 0.698584372976565
  G_SOL_TA: 0.36080390063513296
  G_GAS: 0.9845096276803054
  G_VAS: 1.3261766909715218
  k_theta: 1.7790915213632097
  theta_k_off_deg: 8.604933061444266
  trunk_pd:
    HAM: {K_per_rad: 2.1152988555480907, D_s_per_rad: 0.22592062935082877, target_deg: 6}
    GLU: {K_per_rad: 2.039323821931401, D_s_per_rad: 0.2327904054930845, target_deg: 6}
    HFL: {K_per_rad: 1.4972497871178059, D_s_per_rad: 0.21436020624392707, target_deg: 3.1086039596264627}
  s: {VAS: 0.41268191386762576, RF: 0.060345055015257595, GLU: 0.30808293746527554, HFL: 0.24894647927095803}
  d_SI: 9.524289380825051

swing:
  q: {SOL: 2.3359969712661438e-05, TA: 0.00699294459156635, GAS: 0.00039283384514865113, VAS: 0.013081471298936703, HAM: 0.010067492666402519, RF: 0.02205217395864008, GLU: 0.0019138503874535223, HFL: 0.00521080506213167}
  G_TA: 1.177901879181368
  H_TA: 0.6978334679413635
  G_HAM: 0.49491162345197376
  G_GLU: 0.35336094622130987
  G_HFL: 0.617002375508604
  H_HFL: 0.46682920701586017
  G_HAM_HFL: 3.7424919780249524
  H_HAM: 0.8397933265749413
  k_Theta: 1.1494919985636491
  sp_pd:
    VAS: {K_per_rad: 0.03226072503462625, D_s_per_rad: 0.07848966025312441, target_deg: 5.592579283578976}
    GLU: {K_per_rad: 0.8096749811542385, D_s_per_rad: 0.14694604646394552}
    HFL: {K_per_rad: 1.2921938407063693, D_s_per_rad: 0.24405254642404012}
  theta_h0_deg: 25.696757673228674
  d_SP: -0.0957996047149158

balance:
  c_d_rad_per_m: 0.2972861329082654
  c_v_rad_s_per_m: 0.10346799113389202
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3943508810609797
  joints_deg: {ankle_l: 83.54762429558556, ankle_r: 84.97446294050846, hip_l: 179.68447537034373, hip_r: 143.1482681400906, knee_l: 180.334803068662, knee_r: 174.64215302053603}
