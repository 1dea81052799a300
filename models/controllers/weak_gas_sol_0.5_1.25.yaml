# GAS & SOL weak, continuation stage 1 of 2 (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with
# GAS and SOL at 50 % of their F0, from nwalk (walk_1.25_default.yaml). Made by:
#   bioloco optimize models/scenarios/weak_gas_sol_0.5_1.25.yaml --out DIR --threads 2
# seed 1, 40 generations (best from generation 35), 640 evaluations, 423 s wall; cost 3.2011, 1.244 m/s.
# It is the start of stage 2 (weak_gas_sol_1.25.yaml: 25 %, the paper's).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_gas_sol_0.5_1.25.yaml"
  scenario_name: "weak_gas_sol_0.5_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 35
  generations_done: 40
  evaluations: 640
  wall_time_s: 422.766
  cost: 3.2010953227953056
  terms:
    speed: 0.04081630675207809
    fall: 0
    effort: 2.041345852307373
    cot: 0
    upright: 0.44369051135670334
    head: 0.6752426523791517
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2441678829778489
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    GAS: 0.5
    SOL: 0.5
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.00668778655324005
    stance.p.TA: 0.018121217958016918
    stance.p.GAS: 0.0002138916516645019
    stance.p.VAS: 0.1443125366710934
    stance.p.HAM: 0.037708186620794865
    stance.p.GLU: 0.08543981230051906
    stance.p.HFL: 0.09137312419558426
    stance.G_SOL: 1.2539352917441127
    stance.G_TA: 0.9680462353825505
    stance.H_TA: 0.6700441733309302
    stance.G_SOL_TA: 0.42064442499422905
    stance.G_GAS: 1.2118543298704623
    stance.G_VAS: 0.9738837900523292
    stance.k_theta: 2.1963976383211925
    stance.theta_k_off_deg: 9.501968118446232
    stance.trunk_pd.HAM.K_per_rad: 2.172314377083747
    stance.trunk_pd.HAM.D_s_per_rad: 0.22103706346229038
    stance.trunk_pd.GLU.K_per_rad: 2.1693993441460924
    stance.trunk_pd.GLU.D_s_per_rad: 0.2303520728402788
    stance.trunk_pd.HFL.K_per_rad: 1.9153358045239377
    stance.trunk_pd.HFL.D_s_per_rad: 0.24052202223894306
    stance.trunk_pd.HFL.target_deg: 5.422138421734132
    stance.s.GLU: 0.23737674262162176
    stance.s.HFL: 0.27190639361355945
    stance.d_SI: 9.497831097534672
    swing.q.TA: 0.017740018763023897
    swing.q.HFL: 0.03187663591758665
    swing.q.HAM: 0.00556909514684488
    swing.G_TA: 1.3208325337420628
    swing.H_TA: 0.7465024759523142
    swing.G_HAM: 0.593342420774772
    swing.G_GLU: 0.43512713623907967
    swing.G_HFL: 0.5409007827042301
    swing.H_HFL: 0.5530092349787867
    swing.G_HAM_HFL: 4.078344426007701
    swing.H_HAM: 0.9346147995342946
    swing.k_Theta: 1.2231760864377446
    swing.sp_pd.VAS.K_per_rad: 0.056804735459627456
    swing.sp_pd.VAS.D_s_per_rad: 0.004402607064413576
    swing.sp_pd.VAS.target_deg: 7.883081896950048
    swing.sp_pd.GLU.K_per_rad: 1.242722209058139
    swing.sp_pd.GLU.D_s_per_rad: 0.23217841000027406
    swing.sp_pd.HFL.K_per_rad: 1.1772415833633774
    swing.sp_pd.HFL.D_s_per_rad: 0.19840251039053297
    swing.theta_h0_deg: 30.290766851979384
    swing.d_SP: -0.09986010935672887
    stance.p.RF: 0.015827094596430034
    stance.s.VAS: 0.3109803244626453
    stance.s.RF: 0.00029925584526838394
    swing.q.SOL: 0.03601795621807679
    swing.q.GAS: 0.03274098024527458
    swing.q.VAS: 0.011209570469119079
    swing.q.RF: 0.028795417383206443
    swing.q.GLU: 0.00331125309955018
    balance.c_d_rad_per_m: 0.4062992620289985
    balance.c_v_rad_s_per_m: -0.006152697911418998
    initial_state.pelvis_vx_mps: 1.2107380328116089
    initial_state.joints_deg.hip_l: 179.2108971654912
    initial_state.joints_deg.knee_l: 172.87090022483164
    initial_state.joints_deg.ankle_l: 83.26377855553193
    initial_state.joints_deg.hip_r: 141.02021626016597
    initial_state.joints_deg.knee_r: 171.75398648945634
    initial_state.joints_deg.ankle_r: 90.06371672434338

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.00668778655324005, TA: 0.018121217958016918, GAS: 0.0002138916516645019, VAS: 0.1443125366710934, HAM: 0.037708186620794865, RF: 0.015827094596430034, GLU: 0.08543981230051906, HFL: 0.09137312419558426}
  G_SOL: 1.2539352917441127
  G_TA: 0.9680462353825505
  H_TA: 0.6700441733309302
  G_SOL_TA: 0.42064442499422905
  G_GAS: 1.2118543298704623
  G_VAS: 0.9738837900523292
  k_theta: 2.1963976383211925
  theta_k_off_deg: 9.501968118446232
  trunk_pd:
    HAM: {K_per_rad: 2.172314377083747, D_s_per_rad: 0.22103706346229038, target_deg: 6}
    GLU: {K_per_rad: 2.1693993441460924, D_s_per_rad: 0.2303520728402788, target_deg: 6}
    HFL: {K_per_rad: 1.9153358045239377, D_s_per_rad: 0.24052202223894306, target_deg: 5.422138421734132}
  s: {VAS: 0.3109803244626453, RF: 0.00029925584526838394, GLU: 0.23737674262162176, HFL: 0.27190639361355945}
  d_SI: 9.497831097534672

swing:
  q: {SOL: 0.03601795621807679, TA: 0.017740018763023897, GAS: 0.03274098024527458, VAS: 0.011209570469119079, HAM: 0.00556909514684488, RF: 0.028795417383206443, GLU: 0.00331125309955018, HFL: 0.03187663591758665}
  G_TA: 1.3208325337420628
  H_TA: 0.7465024759523142
  G_HAM: 0.593342420774772
  G_GLU: 0.43512713623907967
  G_HFL: 0.5409007827042301
  H_HFL: 0.5530092349787867
  G_HAM_HFL: 4.078344426007701
  H_HAM: 0.9346147995342946
  k_Theta: 1.2231760864377446
  sp_pd:
    VAS: {K_per_rad: 0.056804735459627456, D_s_per_rad: 0.004402607064413576, target_deg: 7.883081896950048}
    GLU: {K_per_rad: 1.242722209058139, D_s_per_rad: 0.23217841000027406}
    HFL: {K_per_rad: 1.1772415833633774, D_s_per_rad: 0.19840251039053297}
  theta_h0_deg: 30.290766851979388
  d_SP: -0.09986010935672887

balance:
  c_d_rad_per_m: 0.4062992620289985
  c_v_rad_s_per_m: -0.006152697911418998
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2107380328116089
  joints_deg: {ankle_l: 83.26377855553193, ankle_r: 90.06371672434338, hip_l: 179.2108971654912, hip_r: 141.02021626016597, knee_l: 172.87090022483164, knee_r: 171.75398648945634}
