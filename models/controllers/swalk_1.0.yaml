# swalk (Wang et al. 2012 Table 1): walking at 1.0 m/s on the default GH2010 walker models/gh2010_walker.yaml,
# optimized from nwalk (walk_1.25_default.yaml) as in the paper's §6, every MTU parameter free (RF included),
# head-stability and upper-body orientation terms on. Command:
#   bioloco optimize models/scenarios/swalk_1.0.yaml --out results/opt_swalk_1.0 --threads 2
# seed 1, lambda 16, 63 free parameters, 12 s evaluations at a fixed 1/1200 s step, each walking sample also at
# 1/2400 s (robust_to); stopped after 52 of 150 generations (832 evaluations, 80 min wall on 2 shared cores; no
# improvement after generation 17): cost 2.178 (speed 0.072, effort 1.683, upright 0.167, head 0.257), 12 s at
# 1.008 m/s. The provenance block below is the optimizer's own.
# Check: bioloco simulate models/gh2010_walker.yaml --controller models/controllers/swalk_1.0.yaml --duration 20
#   -> 20 s without falling, 20.05 m at 1.002 m/s, 33 steps, stride 1.293 s, CoT 4.18 J/(kg m); with see2 1e-3
#   0.995 m/s. Scores vs walk-1.0 (bioloco validate ... --reference walk-1.0; 11 cycles after 5 s): angles hip 0.84,
#   knee 1.76, ankle 6.88 (offset removed 0.59 / 1.31 / 0.86, avg 0.92); paper swalk 0.41 / 1.28 / 1.41 (1.04).
format: bioloco-controller/1
name: "swalk_1.0"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/swalk_1.0.yaml"
  scenario_name: "swalk_1.0"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 17
  generations_done: 52
  evaluations: 832
  wall_time_s: 4807.745
  cost: 2.178348466619394
  terms:
    speed: 0.07237087650743049
    fall: 0
    effort: 1.682727366437733
    cot: 0
    upright: 0.16666602656822507
    head: 0.2565841971060055
  status: "ok"
  mean_speed_mps: 1.0077658910471492
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.00399009806275656
    stance.p.TA: 0.03721079522541564
    stance.p.GAS: 1.993671338909207e-06
    stance.p.VAS: 0.09217096927940274
    stance.p.HAM: 0.055485992071706035
    stance.p.GLU: 0.12649271688929675
    stance.p.HFL: 0.039635478643410216
    stance.G_SOL: 1.1014262848638554
    stance.G_TA: 1.1047874099127275
    stance.H_TA: 0.7362975205492536
    stance.G_SOL_TA: 0.42029186736656454
    stance.G_GAS: 1.2316203808331092
    stance.G_VAS: 1.144606930023892
    stance.k_theta: 2.006925264087235
    stance.theta_k_off_deg: 3.83298880349651
    stance.trunk_pd.HAM.K_per_rad: 1.833342224287496
    stance.trunk_pd.HAM.D_s_per_rad: 0.23150597421845426
    stance.trunk_pd.GLU.K_per_rad: 2.1525756564558596
    stance.trunk_pd.GLU.D_s_per_rad: 0.23870031481348242
    stance.trunk_pd.HFL.K_per_rad: 1.653619511831723
    stance.trunk_pd.HFL.D_s_per_rad: 0.21559787375793363
    stance.trunk_pd.HFL.target_deg: 5.2438420259645495
    stance.s.GLU: 0.24853896545812312
    stance.s.HFL: 0.26659573943648085
    stance.d_SI: 9.595680522677416
    swing.q.TA: 0.015170427918186544
    swing.q.HFL: 0.007375418367212809
    swing.q.HAM: 0.00991183147334619
    swing.G_TA: 1.074814230119368
    swing.H_TA: 0.6512988593959745
    swing.G_HAM: 0.5334461655918754
    swing.G_GLU: 0.401148354877657
    swing.G_HFL: 0.5491188580030504
    swing.H_HFL: 0.4666049933493102
    swing.G_HAM_HFL: 3.895107704988878
    swing.H_HAM: 0.9174255643613114
    swing.k_Theta: 1.1142883559030108
    swing.sp_pd.VAS.K_per_rad: 0.053799998238225524
    swing.sp_pd.VAS.D_s_per_rad: 0.017420362822181464
    swing.sp_pd.VAS.target_deg: 5.50620874854718
    swing.sp_pd.GLU.K_per_rad: 1.0801013384773006
    swing.sp_pd.GLU.D_s_per_rad: 0.18061895754291366
    swing.sp_pd.HFL.K_per_rad: 1.1179427582858907
    swing.sp_pd.HFL.D_s_per_rad: 0.20310706244425353
    swing.theta_h0_deg: 28.500293039645445
    swing.d_SP: -0.09296113021555819
    stance.p.RF: 0.005761635970580033
    stance.s.VAS: 0.3139887469729056
    stance.s.RF: 0.037566216785859426
    swing.q.SOL: 0.001560834490763361
    swing.q.GAS: 0.014383952908576057
    swing.q.VAS: 0.006560362519844484
    swing.q.RF: 0.01974220615305976
    swing.q.GLU: 0.008354510976103085
    balance.c_d_rad_per_m: 0.34544530608467017
    balance.c_v_rad_s_per_m: -0.05234085215626637
    initial_state.pelvis_vx_mps: 1.2370096246620141
    initial_state.joints_deg.hip_l: 178.85417709319145
    initial_state.joints_deg.knee_l: 173.81839251475805
    initial_state.joints_deg.ankle_l: 81.26562194503744
    initial_state.joints_deg.hip_r: 139.97474371883686
    initial_state.joints_deg.knee_r: 172.4767266488158
    initial_state.joints_deg.ankle_r: 85.48356620540355

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.00399009806275656, TA: 0.03721079522541564, GAS: 1.993671338909207e-06, VAS: 0.09217096927940274, HAM: 0.055485992071706035, RF: 0.005761635970580033, GLU: 0.12649271688929675, HFL: 0.039635478643410216}
  G_SOL: 1.1014262848638554
  G_TA: 1.1047874099127275
  H_TA: 0.7362975205492536
  G_SOL_TA: 0.42029186736656454
  G_GAS: 1.2316203808331092
  G_VAS: 1.144606930023892
  k_theta: 2.006925264087235
  theta_k_off_deg: 3.8329888034965105
  trunk_pd:
    HAM: {K_per_rad: 1.833342224287496, D_s_per_rad: 0.23150597421845426, target_deg: 6}
    GLU: {K_per_rad: 2.1525756564558596, D_s_per_rad: 0.23870031481348242, target_deg: 6}
    HFL: {K_per_rad: 1.653619511831723, D_s_per_rad: 0.21559787375793363, target_deg: 5.2438420259645495}
  s: {VAS: 0.3139887469729056, RF: 0.037566216785859426, GLU: 0.24853896545812312, HFL: 0.26659573943648085}
  d_SI: 9.595680522677416

swing:
  q: {SOL: 0.001560834490763361, TA: 0.015170427918186544, GAS: 0.014383952908576057, VAS: 0.006560362519844484, HAM: 0.00991183147334619, RF: 0.01974220615305976, GLU: 0.008354510976103085, HFL: 0.007375418367212809}
  G_TA: 1.074814230119368
  H_TA: 0.6512988593959745
  G_HAM: 0.5334461655918754
  G_GLU: 0.401148354877657
  G_HFL: 0.5491188580030504
  H_HFL: 0.4666049933493102
  G_HAM_HFL: 3.895107704988878
  H_HAM: 0.9174255643613114
  k_Theta: 1.1142883559030108
  sp_pd:
    VAS: {K_per_rad: 0.053799998238225524, D_s_per_rad: 0.017420362822181464, target_deg: 5.50620874854718}
    GLU: {K_per_rad: 1.0801013384773006, D_s_per_rad: 0.18061895754291366}
    HFL: {K_per_rad: 1.1179427582858907, D_s_per_rad: 0.20310706244425353}
  theta_h0_deg: 28.500293039645445
  d_SP: -0.09296113021555819

balance:
  c_d_rad_per_m: 0.34544530608467017
  c_v_rad_s_per_m: -0.05234085215626637
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2370096246620141
  joints_deg: {ankle_l: 81.26562194503744, ankle_r: 85.48356620540355, hip_l: 178.85417709319145, hip_r: 139.97474371883686, knee_l: 173.81839251475805, knee_r: 172.4767266488158}
