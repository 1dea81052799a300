# vfwalk (Wang et al. 2012 Table 1): walking at 1.75 m/s on the default GH2010 walker models/gh2010_walker.yaml,
# optimized from fwalk (fwalk_1.5.yaml) as in the paper's §6, every MTU parameter free (RF included),
# head-stability and upper-body orientation terms on. Command:
#   bioloco optimize models/scenarios/vfwalk_1.75.yaml --out results/opt_vfwalk_1.75 --threads 2 --max-generations 80
# seed 1, lambda 16, 63 free parameters, 12 s evaluations at a fixed 1/1200 s step, each walking sample also at
# 1/2400 s (robust_to); 80 generations = 1280 evaluations, 19 min wall on 2 cores (shared); best from generation 53:
# cost 4.746 (speed 0.011, effort 2.966, upright 0.459, head 1.309), 12 s at 1.753 m/s. The provenance block below
# is the optimizer's own.
# Check: bioloco simulate models/gh2010_walker.yaml --controller models/controllers/vfwalk_1.75.yaml --duration 20
#   -> 20 s without falling, 35.18 m at 1.759 m/s, 45 steps, stride 0.853 s, CoT 4.21 J/(kg m); with see2 1e-3
#   1.741 m/s. Scores vs walk-1.75 (14 cycles after 5 s): angles hip 0.54, knee 0.82, ankle 5.95 (offset removed
#   0.54 / 0.79 / 1.18, avg 0.84); paper vfwalk 1.31 / 3.19 / 1.69.
format: bioloco-controller/1
name: "vfwalk_1.75"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/vfwalk_1.75.yaml"
  scenario_name: "vfwalk_1.75"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/fwalk_1.5.yaml"
  seed: 1
  population_size: 16
  generation_found: 53
  generations_done: 80
  evaluations: 1280
  wall_time_s: 1143.305
  cost: 4.745568422337502
  terms:
    speed: 0.01099500786238655
    fall: 0
    effort: 2.966204064084037
    cot: 0
    upright: 0.4592862592100623
    head: 1.309083091181016
  status: "ok"
  mean_speed_mps: 1.7530269632558042
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.015959438092929053
    stance.p.TA: 0.032444663563516586
    stance.p.GAS: 0.00015679170136579496
    stance.p.VAS: 0.18479304100456048
    stance.p.HAM: 0.06266150353852701
    stance.p.GLU: 0.11964476508265931
    stance.p.HFL: 0.1226368619198831
    stance.G_SOL: 1.540224018242714
    stance.G_TA: 0.9488536502273348
    stance.H_TA: 0.7011183210251386
    stance.G_SOL_TA: 0.4946100996494849
    stance.G_GAS: 1.310355357786781
    stance.G_VAS: 1.0529202695349433
    stance.k_theta: 1.5848476752935514
    stance.theta_k_off_deg: 6.120045744748568
    stance.trunk_pd.HAM.K_per_rad: 3.0622187474716958
    stance.trunk_pd.HAM.D_s_per_rad: 0.20860320574514818
    stance.trunk_pd.GLU.K_per_rad: 1.5676965207582279
    stance.trunk_pd.GLU.D_s_per_rad: 0.22825873984029568
    stance.trunk_pd.HFL.K_per_rad: 1.9802424151751365
    stance.trunk_pd.HFL.D_s_per_rad: 0.23504584382833268
    stance.trunk_pd.HFL.target_deg: 4.6936892043452785
    stance.s.GLU: 0.2847817776383271
    stance.s.HFL: 0.33472530969285685
    stance.d_SI: 9.315268222622935
    swing.q.TA: 0.010357115808756763
    swing.q.HFL: 0.018552177623100345
    swing.q.HAM: 0.011737073839025733
    swing.G_TA: 1.4853503337127143
    swing.H_TA: 0.5214099055425649
    swing.G_HAM: 0.6334085762719048
    swing.G_GLU: 0.4855988384104528
    swing.G_HFL: 0.5950192553768163
    swing.H_HFL: 0.30519432174924993
    swing.G_HAM_HFL: 3.7639258470149732
    swing.H_HAM: 0.9014861705987909
    swing.k_Theta: 1.337151010337467
    swing.sp_pd.VAS.K_per_rad: 0.5266983789693824
    swing.sp_pd.VAS.D_s_per_rad: 0.029402266683042487
    swing.sp_pd.VAS.target_deg: 12.843814594034463
    swing.sp_pd.GLU.K_per_rad: 0.572431720124431
    swing.sp_pd.GLU.D_s_per_rad: 0.17939986516066836
    swing.sp_pd.HFL.K_per_rad: 0.8205165829277907
    swing.sp_pd.HFL.D_s_per_rad: 0.14304154987821077
    swing.theta_h0_deg: 19.995894508720855
    swing.d_SP: 0.06442439169356481
    stance.p.RF: 0.011190930994257947
    stance.s.VAS: 0.3538928974055489
    stance.s.RF: 0.003174968045284575
    swing.q.SOL: 0.008835288578086645
    swing.q.GAS: 0.03463917532706
    swing.q.VAS: 0.018685257613563315
    swing.q.RF: 0.04118081725339662
    swing.q.GLU: 0.0003205692454668575
    balance.c_d_rad_per_m: 0.376940164157094
    balance.c_v_rad_s_per_m: 0.048788264761273556
    initial_state.pelvis_vx_mps: 1.2517969368174253
    initial_state.joints_deg.hip_l: 173.6224482349795
    initial_state.joints_deg.knee_l: 170.1951570409438
    initial_state.joints_deg.ankle_l: 78.67549874520765
    initial_state.joints_deg.hip_r: 134.83257583404375
    initial_state.joints_deg.knee_r: 175.57895012452198
    initial_state.joints_deg.ankle_r: 88.53392779572634

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.015959438092929053, TA: 0.032444663563516586, GAS: 0.00015679170136579496, VAS: 0.18479304100456048, HAM: 0.06266150353852701, RF: 0.011190930994257947, GLU: 0.11964476508265931, HFL: 0.1226368619198831}
  G_SOL: 1.540224018242714
  G_TA: 0.9488536502273348
  H_TA: 0.7011183210251386
  G_SOL_TA: 0.4946100996494849
  G_GAS: 1.310355357786781
  G_VAS: 1.0529202695349433
  k_theta: 1.5848476752935514
  theta_k_off_deg: 6.120045744748568
  trunk_pd:
    HAM: {K_per_rad: 3.0622187474716958, D_s_per_rad: 0.20860320574514818, target_deg: 6}
    GLU: {K_per_rad: 1.5676965207582279, D_s_per_rad: 0.22825873984029568, target_deg: 6}
    HFL: {K_per_rad: 1.9802424151751365, D_s_per_rad: 0.23504584382833268, target_deg: 4.6936892043452785}
  s: {VAS: 0.3538928974055489, RF: 0.003174968045284575, GLU: 0.2847817776383271, HFL: 0.33472530969285685}
  d_SI: 9.315268222622935

swing:
  q: {SOL: 0.008835288578086645, TA: 0.010357115808756763, GAS: 0.03463917532706, VAS: 0.018685257613563315, HAM: 0.011737073839025733, RF: 0.04118081725339662, GLU: 0.0003205692454668575, HFL: 0.018552177623100345}
  G_TA: 1.4853503337127143
  H_TA: 0.5214099055425649
  G_HAM: 0.6334085762719048
  G_GLU: 0.4855988384104528
  G_HFL: 0.5950192553768163
  H_HFL: 0.30519432174924993
  G_HAM_HFL: 3.7639258470149732
  H_HAM: 0.9014861705987909
  k_Theta: 1.337151010337467
  sp_pd:
    VAS: {K_per_rad: 0.5266983789693824, D_s_per_rad: 0.029402266683042487, target_deg: 12.843814594034463}
    GLU: {K_per_rad: 0.572431720124431, D_s_per_rad: 0.17939986516066836}
    HFL: {K_per_rad: 0.8205165829277907, D_s_per_rad: 0.14304154987821077}
  theta_h0_deg: 19.995894508720855
  d_SP: 0.06442439169356481

balance:
  c_d_rad_per_m: 0.376940164157094
  c_v_rad_s_per_m: 0.048788264761273556
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2517969368174253
  joints_deg: {ankle_l: 78.67549874520765, ankle_r: 88.53392779572634, hip_l: 173.6224482349795, hip_r: 134.83257583404375, knee_l: 170.1951570409438, knee_r: 175.57895012452198}
