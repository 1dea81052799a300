# HAM weak, continuation stage 1 of 2 (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with HAM
# at 50 % of its F0, from nwalk (walk_1.25_default.yaml, which falls at 1.3 s there). Made by:
#   bioloco optimize models/scenarios/weak_ham_0.5_1.25.yaml --out DIR --threads 2
# seed 1, 40 generations (best from generation 23), 640 evaluations, 306 s wall; cost 3.00598, 1.250 m/s.
# It is the start of stage 2 (weak_ham_1.25.yaml: HAM at 25 %, the paper's).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_ham_0.5_1.25.yaml"
  scenario_name: "weak_ham_0.5_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 23
  generations_done: 40
  evaluations: 640
  wall_time_s: 305.937
  cost: 3.0059812039707317
  terms:
    speed: 8.097650185491757e-05
    fall: 0
    effort: 1.9529499360210503
    cot: 0
    upright: 0.6027658286158231
    head: 0.4501844628320037
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.250259769933234
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    HAM: 0.5
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.0027849588690707448
    stance.p.TA: 0.033305320749185796
    stance.p.GAS: 0.006171200448277227
    stance.p.VAS: 0.09549961552174507
    stance.p.HAM: 0.08303868269975123
    stance.p.GLU: 0.08952514556204842
    stance.p.HFL: 0.08364988356424827
    stance.G_SOL: 1.0704769849409816
    stance.G_TA: 1.0980261441009713
    stance.H_TA: 0.7298952898236805
    stance.G_SOL_TA: 0.43246153155287315
    stance.G_GAS: 1.2352274510896517
    stance.G_VAS: 1.072737687319275
    stance.k_theta: 2.1224552418900755
    stance.theta_k_off_deg: 6.842631845326942
    stance.trunk_pd.HAM.K_per_rad: 2.3461162708767147
    stance.trunk_pd.HAM.D_s_per_rad: 0.23802000507799284
    stance.trunk_pd.GLU.K_per_rad: 2.258821887617426
    stance.trunk_pd.GLU.D_s_per_rad: 0.2391899580373246
    stance.trunk_pd.HFL.K_per_rad: 1.74106439818463
    stance.trunk_pd.HFL.D_s_per_rad: 0.21659501983055576
    stance.trunk_pd.HFL.target_deg: 4.193516682749405
    stance.s.GLU: 0.2717455148741052
    stance.s.HFL: 0.28885462544156426
    stance.d_SI: 9.556913984955061
    swing.q.TA: 0.01143506626852785
    swing.q.HFL: 0.009084937064920839
    swing.q.HAM: 0.016551184972975717
    swing.G_TA: 1.0733395201467737
    swing.H_TA: 0.672106104473974
    swing.G_HAM: 0.525379495483786
    swing.G_GLU: 0.4965631564354325
    swing.G_HFL: 0.48346620564596
    swing.H_HFL: 0.5426601921923876
    swing.G_HAM_HFL: 3.8441143523281105
    swing.H_HAM: 0.9200110643421119
    swing.k_Theta: 1.107403682263756
    swing.sp_pd.VAS.K_per_rad: 0.05594697888872798
    swing.sp_pd.VAS.D_s_per_rad: 1.0724049939667135e-05
    swing.sp_pd.VAS.target_deg: 5.727451186687378
    swing.sp_pd.GLU.K_per_rad: 1.1859670943452718
    swing.sp_pd.GLU.D_s_per_rad: 0.18645929757527568
    swing.sp_pd.HFL.K_per_rad: 1.0359426504054379
    swing.sp_pd.HFL.D_s_per_rad: 0.21505859070057382
    swing.theta_h0_deg: 27.44978179307446
    swing.d_SP: -0.07960658064921565
    stance.p.RF: 0.007406024657675954
    stance.s.VAS: 0.2823272775199842
    stance.s.RF: 0.002285944122036196
    swing.q.SOL: 0.011409917603146063
    swing.q.GAS: 0.012795568915011138
    swing.q.VAS: 0.0027943394631379124
    swing.q.RF: 0.001723219458636481
    swing.q.GLU: 0.0009028654489234046
    balance.c_d_rad_per_m: 0.3282121687401487
    balance.c_v_rad_s_per_m: 0.04363562217499119
    initial_state.pelvis_vx_mps: 1.2710461050831154
    initial_state.joints_deg.hip_l: 178.12089497704633
    initial_state.joints_deg.knee_l: 174.9552503347888
    initial_state.joints_deg.ankle_l: 79.42151008128938
    initial_state.joints_deg.hip_r: 137.90209537885082
    initial_state.joints_deg.knee_r: 174.29884933403076
    initial_state.joints_deg.ankle_r: 84.54452184268402

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.0027849588690707448, TA: 0.033305320749185796, GAS: 0.006171200448277227, VAS: 0.09549961552174507, HAM: 0.08303868269975123, RF: 0.007406024657675954, GLU: 0.08952514556204842, HFL: 0.08364988356424827}
  G_SOL: 1.0704769849409816
  G_TA: 1.0980261441009713
  H_TA: 0.7298952898236805
  G_SOL_TA: 0.43246153155287315
  G_GAS: 1.2352274510896517
  G_VAS: 1.072737687319275
  k_theta: 2.1224552418900755
  theta_k_off_deg: 6.842631845326942
  trunk_pd:
    HAM: {K_per_rad: 2.3461162708767147, D_s_per_rad: 0.23802000507799284, target_deg: 6}
    GLU: {K_per_rad: 2.258821887617426, D_s_per_rad: 0.2391899580373246, target_deg: 6}
    HFL: {K_per_rad: 1.74106439818463, D_s_per_rad: 0.21659501983055576, target_deg: 4.193516682749405}
  s: {VAS: 0.2823272775199842, RF: 0.002285944122036196, GLU: 0.2717455148741052, HFL: 0.28885462544156426}
  d_SI: 9.556913984955061

swing:
  q: {SOL: 0.011409917603146063, TA: 0.01143506626852785, GAS: 0.012795568915011138, VAS: 0.0027943394631379124, HAM: 0.016551184972975717, RF: 0.001723219458636481, GLU: 0.0009028654489234046, HFL: 0.009084937064920839}
  G_TA: 1.0733395201467737
  H_TA: 0.672106104473974
  G_HAM: 0.525379495483786
  G_GLU: 0.4965631564354325
  G_HFL: 0.48346620564596
  H_HFL: 0.5426601921923876
  G_HAM_HFL: 3.8441143523281105
  H_HAM: 0.9200110643421119
  k_Theta: 1.107403682263756
  sp_pd:
    VAS: {K_per_rad: 0.05594697888872798, D_s_per_rad: 1.0724049939667135e-05, target_deg: 5.727451186687378}
    GLU: {K_per_rad: 1.1859670943452718, D_s_per_rad: 0.18645929757527568}
    HFL: {K_per_rad: 1.0359426504054379, D_s_per_rad: 0.21505859070057382}
  theta_h0_deg: 27.44978179307446
  d_SP: -0.07960658064921565

balance:
  c_d_rad_per_m: 0.3282121687401487
  c_v_rad_s_per_m: 0.04363562217499119
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2710461050831154
  joints_deg: {ankle_l: 79.42151008128938, ankle_r: 84.54452184268402, hip_l: 178.12089497704633, hip_r: 137.90209537885082, knee_l: 174.9552503347888, knee_r: 174.29884933403076}
