# HAM weak (Wang et al. 2012 §6), the paper's experiment: walking at 1.25 m/s on gh2010_walker_weak_ham.yaml (HAM at
# 25 % of F0, both legs), reached by continuation from nwalk: weak_ham_0.5_1.25.yaml (50 %), weak_ham_0.35_1.25.yaml
# (35 %), then this stage. Made by: bioloco optimize models/scenarios/weak_ham_1.25.yaml --out DIR --threads 2
# --max-generations 60; seed 1, 60 generations, 960 evaluations (wall time in the provenance). Measures against
# nwalk: docs/table1.md, "Experiments".
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_ham_1.25.yaml"
  scenario_name: "weak_ham_1.25"
  model: "models/gh2010_walker_weak_ham.yaml"
  initial_controller: "models/controllers/weak_ham_0.35_1.25.yaml"
  seed: 1
  population_size: 16
  generation_found: 12
  generations_done: 60
  evaluations: 960
  wall_time_s: 491.888
  cost: 3.0279909182454237
  terms:
    speed: 0.05109213995416921
    fall: 0
    effort: 1.8782848863206245
    cot: 0
    upright: 0.675099883418957
    head: 0.4235140085516733
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2434749112423553
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.008829043319329821
    stance.p.TA: 0.040639989902997095
    stance.p.GAS: 0.0015641911371059138
    stance.p.VAS: 0.06279283063118883
    stance.p.HAM: 0.10743634615578233
    stance.p.GLU: 0.13180180373080883
    stance.p.HFL: 0.05262652537741709
    stance.G_SOL: 1.110624973595896
    stance.G_TA: 1.0214497506883589
    stance.H_TA: 0.6416001062857831
    stance.G_SOL_TA: 0.3569470489614353
    stance.G_GAS: 1.1707367387927448
    stance.G_VAS: 1.0478842772059416
    stance.k_theta: 2.1426602431605497
    stance.theta_k_off_deg: 2.3998873533232667
    stance.trunk_pd.HAM.K_per_rad: 2.5414558234201396
    stance.trunk_pd.HAM.D_s_per_rad: 0.2614879546439845
    stance.trunk_pd.GLU.K_per_rad: 2.0618930576279384
    stance.trunk_pd.GLU.D_s_per_rad: 0.26174945652098885
    stance.trunk_pd.HFL.K_per_rad: 1.6186521882432832
    stance.trunk_pd.HFL.D_s_per_rad: 0.23776192385672262
    stance.trunk_pd.HFL.target_deg: 2.1950767970642056
    stance.s.GLU: 0.2413880239340071
    stance.s.HFL: 0.33657263708241697
    stance.d_SI: 9.820899414160266
    swing.q.TA: 0.013181711870657151
    swing.q.HFL: 0.011722661128872252
    swing.q.HAM: 0.034347716760484044
    swing.G_TA: 1.2155971575757283
    swing.H_TA: 0.6186458546748627
    swing.G_HAM: 0.5056319006773742
    swing.G_GLU: 0.4848723442437588
    swing.G_HFL: 0.4574636545629598
    swing.H_HFL: 0.5990093000144078
    swing.G_HAM_HFL: 3.9999624052939313
    swing.H_HAM: 0.8991553611615001
    swing.k_Theta: 1.1965626411141765
    swing.sp_pd.VAS.K_per_rad: 0.0748381247281088
    swing.sp_pd.VAS.D_s_per_rad: 0.006204912443662414
    swing.sp_pd.VAS.target_deg: 3.8161040971038784
    swing.sp_pd.GLU.K_per_rad: 1.115359006558436
    swing.sp_pd.GLU.D_s_per_rad: 0.16572714965850047
    swing.sp_pd.HFL.K_per_rad: 1.050033609822512
    swing.sp_pd.HFL.D_s_per_rad: 0.22789602084188937
    swing.theta_h0_deg: 28.201365479217024
    swing.d_SP: -0.0015792247932430114
    stance.p.RF: 0.01859323168561931
    stance.s.VAS: 0.2615420955261588
    stance.s.RF: 0.038333193856841696
    swing.q.SOL: 0.0017803464836025937
    swing.q.GAS: 0.020980932973662016
    swing.q.VAS: 0.0017488375241808147
    swing.q.RF: 0.006594377857816405
    swing.q.GLU: 0.006095916991665485
    balance.c_d_rad_per_m: 0.24133788648263135
    balance.c_v_rad_s_per_m: 0.03459367352504595
    initial_state.pelvis_vx_mps: 1.2456203668487715
    initial_state.joints_deg.hip_l: 178.77459478518853
    initial_state.joints_deg.knee_l: 177.68333892573088
    initial_state.joints_deg.ankle_l: 84.57311024224256
    initial_state.joints_deg.hip_r: 136.30304230986457
    initial_state.joints_deg.knee_r: 173.23691931847873
    initial_state.joints_deg.ankle_r: 79.65596283866196

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.008829043319329821, TA: 0.040639989902997095, GAS: 0.0015641911371059138, VAS: 0.06279283063118883, HAM: 0.10743634615578233, RF: 0.01859323168561931, GLU: 0.13180180373080883, HFL: 0.05262652537741709}
  G_SOL: 1.110624973595896
  G_TA: 1.0214497506883589
  H_TA: 0.6416001062857831
  G_SOL_TA: 0.3569470489614353
  G_GAS: 1.1707367387927448
  G_VAS: 1.0478842772059416
  k_theta: 2.1426602431605497
  theta_k_off_deg: 2.3998873533232667
  trunk_pd:
    HAM: {K_per_rad: 2.5414558234201396, D_s_per_rad: 0.2614879546439845, target_deg: 6}
    GLU: {K_per_rad: 2.0618930576279384, D_s_per_rad: 0.26174945652098885, target_deg: 6}
    HFL: {K_per_rad: 1.6186521882432832, D_s_per_rad: 0.23776192385672262, target_deg: 2.1950767970642056}
  s: {VAS: 0.2615420955261588, RF: 0.038333193856841696, GLU: 0.2413880239340071, HFL: 0.33657263708241697}
  d_SI: 9.820899414160266

swing:
  q: {SOL: 0.0017803464836025937, TA: 0.013181711870657151, GAS: 0.020980932973662016, VAS: 0.0017488375241808147, HAM: 0.034347716760484044, RF: 0.006594377857816405, GLU: 0.006095916991665485, HFL: 0.011722661128872252}
  G_TA: 1.2155971575757283
  H_TA: 0.6186458546748627
  G_HAM: 0.5056319006773742
  G_GLU: 0.4848723442437588
  G_HFL: 0.4574636545629598
  H_HFL: 0.5990093000144078
  G_HAM_HFL: 3.9999624052939313
  H_HAM: 0.8991553611615001
  k_Theta: 1.1965626411141765
  sp_pd:
    VAS: {K_per_rad: 0.0748381247281088, D_s_per_rad: 0.006204912443662414, target_deg: 3.816104097103878}
    GLU: {K_per_rad: 1.115359006558436, D_s_per_rad: 0.16572714965850047}
    HFL: {K_per_rad: 1.050033609822512, D_s_per_rad: 0.22789602084188937}
  theta_h0_deg: 28.201365479217024
  d_SP: -0.0015792247932430114

balance:
  c_d_rad_per_m: 0.24133788648263135
  c_v_rad_s_per_m: 0.03459367352504595
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2456203668487715
  joints_deg: {ankle_l: 84.57311024224256, ankle_r: 79.65596283866196, hip_l: 178.77459478518853, hip_r: 136.30304230986457, knee_l: 177.68333892573088, knee_r: 173.23691931847873}
