# "min torque" (Wang et al. 2012 Table 1, §6.2): nwalk's task at 1.25 m/s with the effort's J_M replaced by the mean
# squared sagittal muscle torques (w_M 5, the paper's), from walk_1.25_default.yaml. Made by:
#   bioloco optimize models/scenarios/mintorque_1.25.yaml --out DIR --threads 2 --max-generations 60
# seed 1, 60 generations (best from generation 18), 960 evaluations, 4 550 s wall on the shared 2-core machine
# (it ran at low priority next to other work); cost 3.31846, 20 s check: bioloco simulate models/gh2010_walker.yaml
# --controller models/controllers/mintorque_1.25.yaml --duration 20 --out DIR (docs/table1.md).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/mintorque_1.25.yaml"
  scenario_name: "mintorque_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 18
  generations_done: 60
  evaluations: 960
  wall_time_s: 4549.587
  cost: 3.3184613074075813
  terms:
    speed: 0.07337442188742382
    fall: 0
    effort: 2.5694072885077377
    cot: 0
    upright: 0.24283988318537245
    head: 0.43283971382704745
  status: "ok"
  mean_speed_mps: 1.242180450679684
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.002903834747613589
    stance.p.TA: 0.030558849735055692
    stance.p.GAS: 0.01199477978569876
    stance.p.VAS: 0.09829063679362372
    stance.p.HAM: 0.07347650745323464
    stance.p.GLU: 0.0861379695747558
    stance.p.HFL: 0.05631091260712265
    stance.G_SOL: 1.1914168986046663
    stance.G_TA: 1.2634106150319904
    stance.H_TA: 0.7060080504058621
    stance.G_SOL_TA: 0.36604165857109305
    stance.G_GAS: 1.0740512607053445
    stance.G_VAS: 1.110180327504439
    stance.k_theta: 2.115237591379728
    stance.theta_k_off_deg: 5.67363714666051
    stance.trunk_pd.HAM.K_per_rad: 2.0886764354075296
    stance.trunk_pd.HAM.D_s_per_rad: 0.2356425013934743
    stance.trunk_pd.GLU.K_per_rad: 2.1244419526851974
    stance.trunk_pd.GLU.D_s_per_rad: 0.23177234320170273
    stance.trunk_pd.HFL.K_per_rad: 2.0455871596922166
    stance.trunk_pd.HFL.D_s_per_rad: 0.20995681765448748
    stance.trunk_pd.HFL.target_deg: 5.380466805636664
    stance.s.GLU: 0.2526508835622975
    stance.s.HFL: 0.2662925925800451
    stance.d_SI: 9.556488837586455
    swing.q.TA: 0.018944776072977614
    swing.q.HFL: 0.004637922760732497
    swing.q.HAM: 0.003213682820949701
    swing.G_TA: 1.1487926834402482
    swing.H_TA: 0.6376044625725319
    swing.G_HAM: 0.6106283452689475
    swing.G_GLU: 0.3662633649169117
    swing.G_HFL: 0.5353494215912178
    swing.H_HFL: 0.4834239244285514
    swing.G_HAM_HFL: 3.851491100046983
    swing.H_HAM: 0.9443660044596589
    swing.k_Theta: 1.1422368019918803
    swing.sp_pd.VAS.K_per_rad: 0.06817925552559737
    swing.sp_pd.VAS.D_s_per_rad: 0.0210921101380253
    swing.sp_pd.VAS.target_deg: 2.8759770127768096
    swing.sp_pd.GLU.K_per_rad: 1.1363048065852863
    swing.sp_pd.GLU.D_s_per_rad: 0.2018704860320738
    swing.sp_pd.HFL.K_per_rad: 1.044604273685982
    swing.sp_pd.HFL.D_s_per_rad: 0.21213583337272474
    swing.theta_h0_deg: 25.9282517470023
    swing.d_SP: 0.01610169593029042
    stance.p.RF: 0.007879667541240783
    stance.s.VAS: 0.28221344009787813
    stance.s.RF: 0.0032641018458676543
    swing.q.SOL: 0.002715447772769191
    swing.q.GAS: 0.014557753029493675
    swing.q.VAS: 0.011265610654254212
    swing.q.RF: 0.002833904322956224
    swing.q.GLU: 0.009864733558532707
    balance.c_d_rad_per_m: 0.3764492377497447
    balance.c_v_rad_s_per_m: -0.015063536848005162
    initial_state.pelvis_vx_mps: 1.3198209200240532
    initial_state.joints_deg.hip_l: 177.3624113577822
    initial_state.joints_deg.knee_l: 173.9596966581172
    initial_state.joints_deg.ankle_l: 81.86622792949265
    initial_state.joints_deg.hip_r: 138.567119904377
    initial_state.joints_deg.knee_r: 174.99897613369745
    initial_state.joints_deg.ankle_r: 87.76240197654622

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.002903834747613589, TA: 0.030558849735055692, GAS: 0.01199477978569876, VAS: 0.09829063679362372, HAM: 0.07347650745323464, RF: 0.007879667541240783, GLU: 0.0861379695747558, HFL: 0.05631091260712265}
  G_SOL: 1.1914168986046663
  G_TA: 1.2634106150319904
  H_TA: 0.7060080504058621
  G_SOL_TA: 0.36604165857109305
  G_GAS: 1.0740512607053445
  G_VAS: 1.110180327504439
  k_theta: 2.115237591379728
  theta_k_off_deg: 5.67363714666051
  trunk_pd:
    HAM: {K_per_rad: 2.0886764354075296, D_s_per_rad: 0.2356425013934743, target_deg: 6}
    GLU: {K_per_rad: 2.1244419526851974, D_s_per_rad: 0.23177234320170273, target_deg: 6}
    HFL: {K_per_rad: 2.0455871596922166, D_s_per_rad: 0.20995681765448748, target_deg: 5.380466805636664}
  s: {VAS: 0.28221344009787813, RF: 0.0032641018458676543, GLU: 0.2526508835622975, HFL: 0.2662925925800451}
  d_SI: 9.556488837586455

swing:
  q: {SOL: 0.002715447772769191, TA: 0.018944776072977614, GAS: 0.014557753029493675, VAS: 0.011265610654254212, HAM: 0.003213682820949701, RF: 0.002833904322956224, GLU: 0.009864733558532707, HFL: 0.004637922760732497}
  G_TA: 1.1487926834402482
  H_TA: 0.6376044625725319
  G_HAM: 0.6106283452689475
  G_GLU: 0.3662633649169117
  G_HFL: 0.5353494215912178
  H_HFL: 0.4834239244285514
  G_HAM_HFL: 3.851491100046983
  H_HAM: 0.9443660044596589
  k_Theta: 1.1422368019918803
  sp_pd:
    VAS: {K_per_rad: 0.06817925552559737, D_s_per_rad: 0.0210921101380253, target_deg: 2.8759770127768096}
    GLU: {K_per_rad: 1.1363048065852863, D_s_per_rad: 0.2018704860320738}
    HFL: {K_per_rad: 1.044604273685982, D_s_per_rad: 0.21213583337272474}
  theta_h0_deg: 25.9282517470023
  d_SP: 0.01610169593029042

balance:
  c_d_rad_per_m: 0.3764492377497447
  c_v_rad_s_per_m: -0.015063536848005162
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3198209200240532
  joints_deg: {ankle_l: 81.86622792949265, ankle_r: 87.76240197654622, hip_l: 177.3624113577822, hip_r: 138.567119904377, knee_l: 173.9596966581172, knee_r: 174.99897613369745}
