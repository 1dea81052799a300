# "min act" (Wang et al. 2012 Table 1, §6.2): nwalk's task at 1.25 m/s with the effort's J_M replaced by the mean
# squared MTU activation (w_M 60000, the paper's), from walk_1.25_default.yaml. Made by:
#   bioloco optimize models/scenarios/minact_1.25.yaml --out DIR --threads 2 --max-generations 60
# seed 1, 60 generations (best from generation 24), 960 evaluations, 632 s wall on the 2-core machine; cost
# 2.31132, 1.255 m/s. 20 s check: bioloco simulate models/gh2010_walker.yaml --controller
# models/controllers/minact_1.25.yaml --duration 20 --out DIR (docs/table1.md).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/minact_1.25.yaml"
  scenario_name: "minact_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 24
  generations_done: 60
  evaluations: 960
  wall_time_s: 632.437
  cost: 2.311321810138011
  terms:
    speed: 0.029431089340316796
    fall: 0
    effort: 1.507909860312463
    cot: 0
    upright: 0.30547623750958963
    head: 0.4685046229756413
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2549523638581588
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.010318532306867583
    stance.p.TA: 0.023794290108675793
    stance.p.GAS: 0.0027332932528138353
    stance.p.VAS: 0.09906836687878212
    stance.p.HAM: 0.061221951268203734
    stance.p.GLU: 0.07034255946859402
    stance.p.HFL: 0.047129763738233
    stance.G_SOL: 1.0829773863698984
    stance.G_TA: 1.2645997886237565
    stance.H_TA: 0.7719475371104076
    stance.G_SOL_TA: 0.43691904011587845
    stance.G_GAS: 1.1083617876719123
    stance.G_VAS: 1.202552324034525
    stance.k_theta: 2.0214484380649083
    stance.theta_k_off_deg: 8.849277218069247
    stance.trunk_pd.HAM.K_per_rad: 1.9949367742500235
    stance.trunk_pd.HAM.D_s_per_rad: 0.22548722042379812
    stance.trunk_pd.GLU.K_per_rad: 2.017383384196285
    stance.trunk_pd.GLU.D_s_per_rad: 0.2316183616164502
    stance.trunk_pd.HFL.K_per_rad: 1.9671125066324986
    stance.trunk_pd.HFL.D_s_per_rad: 0.2285487458415548
    stance.trunk_pd.HFL.target_deg: 5.859362893662306
    stance.s.GLU: 0.26493419542168783
    stance.s.HFL: 0.24091875447303332
    stance.d_SI: 9.706010087010599
    swing.q.TA: 0.013092717597516774
    swing.q.HFL: 0.006977071549954586
    swing.q.HAM: 0.0073375083601690885
    swing.G_TA: 1.2307763660059714
    swing.H_TA: 0.6373549007538456
    swing.G_HAM: 0.5591165368702666
    swing.G_GLU: 0.4652523675164189
    swing.G_HFL: 0.5883019571045269
    swing.H_HFL: 0.4214922231281031
    swing.G_HAM_HFL: 3.882307398727638
    swing.H_HAM: 0.9931873713783043
    swing.k_Theta: 1.1812627349152434
    swing.sp_pd.VAS.K_per_rad: 0.04698405392516928
    swing.sp_pd.VAS.D_s_per_rad: 0.016721167914897302
    swing.sp_pd.VAS.target_deg: 7.451577216199037
    swing.sp_pd.GLU.K_per_rad: 1.1285516693814752
    swing.sp_pd.GLU.D_s_per_rad: 0.18428076338533253
    swing.sp_pd.HFL.K_per_rad: 0.9666876864297754
    swing.sp_pd.HFL.D_s_per_rad: 0.21000005035738117
    swing.theta_h0_deg: 27.550931032324275
    swing.d_SP: -0.04603095059499114
    stance.p.RF: 0.0008536637186760069
    stance.s.VAS: 0.29351863766543274
    stance.s.RF: 0.010899271424907854
    swing.q.SOL: 0.003789486776663049
    swing.q.GAS: 0.0178068267210348
    swing.q.VAS: 0.01731033567585616
    swing.q.RF: 0.006021473453920601
    swing.q.GLU: 0.010652346966906758
    balance.c_d_rad_per_m: 0.4245417441653684
    balance.c_v_rad_s_per_m: -0.0924093345979504
    initial_state.pelvis_vx_mps: 1.248722646152936
    initial_state.joints_deg.hip_l: 178.23573601227213
    initial_state.joints_deg.knee_l: 173.37575384009145
    initial_state.joints_deg.ankle_l: 80.88815854369915
    initial_state.joints_deg.hip_r: 138.78581363920463
    initial_state.joints_deg.knee_r: 174.89183831007247
    initial_state.joints_deg.ankle_r: 84.97288648097648

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.010318532306867583, TA: 0.023794290108675793, GAS: 0.0027332932528138353, VAS: 0.09906836687878212, HAM: 0.061221951268203734, RF: 0.0008536637186760069, GLU: 0.07034255946859402, HFL: 0.047129763738233}
  G_SOL: 1.0829773863698984
  G_TA: 1.2645997886237565
  H_TA: 0.7719475371104076
  G_SOL_TA: 0.43691904011587845
  G_GAS: 1.1083617876719123
  G_VAS: 1.202552324034525
  k_theta: 2.0214484380649083
  theta_k_off_deg: 8.849277218069247
  trunk_pd:
    HAM: {K_per_rad: 1.9949367742500235, D_s_per_rad: 0.22548722042379812, target_deg: 6}
    GLU: {K_per_rad: 2.017383384196285, D_s_per_rad: 0.2316183616164502, target_deg: 6}
    HFL: {K_per_rad: 1.9671125066324986, D_s_per_rad: 0.2285487458415548, target_deg: 5.859362893662306}
  s: {VAS: 0.29351863766543274, RF: 0.010899271424907854, GLU: 0.26493419542168783, HFL: 0.24091875447303332}
  d_SI: 9.706010087010599

swing:
  q: {SOL: 0.003789486776663049, TA: 0.013092717597516774, GAS: 0.0178068267210348, VAS: 0.01731033567585616, HAM: 0.0073375083601690885, RF: 0.006021473453920601, GLU: 0.010652346966906758, HFL: 0.006977071549954586}
  G_TA: 1.2307763660059714
  H_TA: 0.6373549007538456
  G_HAM: 0.5591165368702666
  G_GLU: 0.4652523675164189
  G_HFL: 0.5883019571045269
  H_HFL: 0.4214922231281031
  G_HAM_HFL: 3.882307398727638
  H_HAM: 0.9931873713783043
  k_Theta: 1.1812627349152434
  sp_pd:
    VAS: {K_per_rad: 0.04698405392516928, D_s_per_rad: 0.016721167914897302, target_deg: 7.451577216199037}
    GLU: {K_per_rad: 1.1285516693814752, D_s_per_rad: 0.18428076338533253}
    HFL: {K_per_rad: 0.9666876864297754, D_s_per_rad: 0.21000005035738117}
  theta_h0_deg: 27.550931032324275
  d_SP: -0.04603095059499114

balance:
  c_d_rad_per_m: 0.4245417441653684
  c_v_rad_s_per_m: -0.0924093345979504
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.248722646152936
  joints_deg: {ankle_l: 80.88815854369915, ankle_r: 84.97288648097648, hip_l: 178.23573601227213, hip_r: 138.78581363920463, knee_l: 173.37575384009145, knee_r: 174.89183831007247}
