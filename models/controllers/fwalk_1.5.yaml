# fwalk (Wang et al. 2012 Table 1): walking at 1.5 m/s on the default GH2010 walker models/gh2010_walker.yaml,
# optimized from nwalk (walk_1.25_default.yaml) as in the paper's §6, every MTU parameter free (RF included),
# head-stability and upper-body orientation terms on. Command:
#   bioloco optimize models/scenarios/fwalk_1.5.yaml --out results/opt_fwalk_1.5 --threads 2 --max-generations 80
# seed 1, lambda 16, 63 free parameters, 12 s evaluations at a fixed 1/1200 s step, each walking sample also at
# 1/2400 s (robust_to); 80 generations = 1280 evaluations, 23 min wall on 2 cores (shared); best from generation 74:
# cost 3.629 (speed 0.021, effort 2.457, upright 0.340, head 0.811), 12 s at 1.496 m/s. The provenance block below
# is the optimizer's own.
# Check: bioloco simulate models/gh2010_walker.yaml --controller models/controllers/fwalk_1.5.yaml --duration 20
#   -> 20 s without falling, 30.11 m at 1.506 m/s, 40 steps, stride 1.024 s, CoT 4.10 J/(kg m); with see2 1e-3
#   1.499 m/s. Scores vs walk-1.5 (14 cycles after 5 s): angles hip 0.89, knee 1.48, ankle 6.78 (offset removed
#   0.39 / 0.91 / 0.92, avg 0.74); paper fwalk 0.79 / 2.53 / 1.28.
format: bioloco-controller/1
name: "fwalk_1.5"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/fwalk_1.5.yaml"
  scenario_name: "fwalk_1.5"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 74
  generations_done: 80
  evaluations: 1280
  wall_time_s: 1385.181
  cost: 3.629418669299109
  terms:
    speed: 0.0210163403753285
    fall: 0
    effort: 2.456912025121812
    cot: 0
    upright: 0.34024554307821275
    head: 0.8112447607237552
  status: "ok"
  mean_speed_mps: 1.4958150726434691
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.0027006620571127077
    stance.p.TA: 0.037049139909678
    stance.p.GAS: 0.0015833148349280507
    stance.p.VAS: 0.15345183880720198
    stance.p.HAM: 0.055300314269566365
    stance.p.GLU: 0.12562915296593502
    stance.p.HFL: 0.07424708848634134
    stance.G_SOL: 1.3263306736465137
    stance.G_TA: 1.1009923005239985
    stance.H_TA: 0.66126446361562
    stance.G_SOL_TA: 0.438886291659636
    stance.G_GAS: 1.1876763685571594
    stance.G_VAS: 0.8687688880601858
    stance.k_theta: 1.532730805096939
    stance.theta_k_off_deg: 6.2214543090535885
    stance.trunk_pd.HAM.K_per_rad: 2.2617567046233265
    stance.trunk_pd.HAM.D_s_per_rad: 0.22646285878260997
    stance.trunk_pd.GLU.K_per_rad: 1.8542640135081627
    stance.trunk_pd.GLU.D_s_per_rad: 0.211919943563741
    stance.trunk_pd.HFL.K_per_rad: 2.0650249916265953
    stance.trunk_pd.HFL.D_s_per_rad: 0.24949927206055847
    stance.trunk_pd.HFL.target_deg: 5.068583816269443
    stance.s.GLU: 0.2874343463148875
    stance.s.HFL: 0.29064675685378877
    stance.d_SI: 9.553652145387792
    swing.q.TA: 0.020940586766268893
    swing.q.HFL: 0.008940940003955225
    swing.q.HAM: 0.022913454415199666
    swing.G_TA: 1.2147556717331713
    swing.H_TA: 0.6192491407853828
    swing.G_HAM: 0.5195426983549123
    swing.G_GLU: 0.36579250309681605
    swing.G_HFL: 0.6650754241623733
    swing.H_HFL: 0.30756303866612317
    swing.G_HAM_HFL: 3.9532693228615443
    swing.H_HAM: 0.8899491961063107
    swing.k_Theta: 1.280734621675204
    swing.sp_pd.VAS.K_per_rad: 0.30774281282597526
    swing.sp_pd.VAS.D_s_per_rad: 0.024632195091903848
    swing.sp_pd.VAS.target_deg: 8.026733255659718
    swing.sp_pd.GLU.K_per_rad: 0.8906946804721055
    swing.sp_pd.GLU.D_s_per_rad: 0.2051147885726805
    swing.sp_pd.HFL.K_per_rad: 1.074301419163975
    swing.sp_pd.HFL.D_s_per_rad: 0.17296690217268762
    swing.theta_h0_deg: 26.807873701201256
    swing.d_SP: -0.05822937783622004
    stance.p.RF: 0.011568171462203097
    stance.s.VAS: 0.32145024517466264
    stance.s.RF: 0.017568236371396952
    swing.q.SOL: 0.008660861521608464
    swing.q.GAS: 0.027373304634797056
    swing.q.VAS: 0.005181978338951111
    swing.q.RF: 0.020095185581655024
    swing.q.GLU: 0.0056428304506643415
    balance.c_d_rad_per_m: 0.3603149353194138
    balance.c_v_rad_s_per_m: 0.021118500975686617
    initial_state.pelvis_vx_mps: 1.3156434774119943
    initial_state.joints_deg.hip_l: 175.29789099985578
    initial_state.joints_deg.knee_l: 169.45480582429306
    initial_state.joints_deg.ankle_l: 79.30793276180104
    initial_state.joints_deg.hip_r: 139.86008503243826
    initial_state.joints_deg.knee_r: 180.11398595010246
    initial_state.joints_deg.ankle_r: 85.15248583450443

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.0027006620571127077, TA: 0.037049139909678, GAS: 0.0015833148349280507, VAS: 0.15345183880720198, HAM: 0.055300314269566365, RF: 0.011568171462203097, GLU: 0.12562915296593502, HFL: 0.07424708848634134}
  G_SOL: 1.3263306736465137
  G_TA: 1.1009923005239985
  H_TA: 0.66126446361562
  G_SOL_TA: 0.438886291659636
  G_GAS: 1.1876763685571594
  G_VAS: 0.8687688880601858
  k_theta: 1.532730805096939
  theta_k_off_deg: 6.2214543090535885
  trunk_pd:
    HAM: {K_per_rad: 2.2617567046233265, D_s_per_rad: 0.22646285878260997, target_deg: 6}
    GLU: {K_per_rad: 1.8542640135081627, D_s_per_rad: 0.211919943563741, target_deg: 6}
    HFL: {K_per_rad: 2.0650249916265953, D_s_per_rad: 0.24949927206055847, target_deg: 5.068583816269443}
  s: {VAS: 0.32145024517466264, RF: 0.017568236371396952, GLU: 0.2874343463148875, HFL: 0.29064675685378877}
  d_SI: 9.553652145387792

swing:
  q: {SOL: 0.008660861521608464, TA: 0.020940586766268893, GAS: 0.027373304634797056, VAS: 0.005181978338951111, HAM: 0.022913454415199666, RF: 0.020095185581655024, GLU: 0.0056428304506643415, HFL: 0.008940940003955225}
  G_TA: 1.2147556717331713
  H_TA: 0.6192491407853828
  G_HAM: 0.5195426983549123
  G_GLU: 0.36579250309681605
  G_HFL: 0.6650754241623733
  H_HFL: 0.30756303866612317
  G_HAM_HFL: 3.9532693228615443
  H_HAM: 0.8899491961063107
  k_Theta: 1.280734621675204
  sp_pd:
    VAS: {K_per_rad: 0.30774281282597526, D_s_per_rad: 0.024632195091903848, target_deg: 8.026733255659718}
    GLU: {K_per_rad: 0.8906946804721055, D_s_per_rad: 0.2051147885726805}
    HFL: {K_per_rad: 1.074301419163975, D_s_per_rad: 0.17296690217268762}
  theta_h0_deg: 26.807873701201256
  d_SP: -0.05822937783622004

balance:
  c_d_rad_per_m: 0.3603149353194138
  c_v_rad_s_per_m: 0.021118500975686617
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3156434774119943
  joints_deg: {ankle_l: 79.30793276180104, ankle_r: 85.15248583450443, hip_l: 175.29789099985578, hip_r: 139.86008503243826, knee_l: 169.45480582429306, knee_r: 180.11398595010246}
