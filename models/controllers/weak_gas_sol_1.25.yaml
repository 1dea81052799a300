# GAS & SOL weak (Wang et al. 2012 §6), the paper's experiment: walking at 1.25 m/s on gh2010_walker_weak_gas_sol.yaml
# (GAS and SOL at 25 % of F0, both legs), by continuation from nwalk via weak_gas_sol_0.5_1.25.yaml (50 %). Made by:
#   bioloco optimize models/scenarios/weak_gas_sol_1.25.yaml --out DIR --threads 2
# seed 1, 40 generations (best from generation 29), 640 evaluations, 402 s wall; cost 4.44916, 1.237 m/s.
# Measures against nwalk: docs/table1.md, "Experiments".
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_gas_sol_1.25.yaml"
  scenario_name: "weak_gas_sol_1.25"
  model: "models/gh2010_walker_weak_gas_sol.yaml"
  initial_controller: "models/controllers/weak_gas_sol_0.5_1.25.yaml"
  seed: 1
  population_size: 16
  generation_found: 29
  generations_done: 40
  evaluations: 640
  wall_time_s: 402.117
  cost: 4.449159791970027
  terms:
    speed: 0.21645924813375594
    fall: 0
    effort: 2.4230708735686477
    cot: 0
    upright: 0.5043306576013904
    head: 1.3052990126662332
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2365693370685535
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.0034637133964217984
    stance.p.TA: 0.015948797168042345
    stance.p.GAS: 0.0006997745705063553
    stance.p.VAS: 0.1642920811595069
    stance.p.HAM: 0.039004825640187195
    stance.p.GLU: 0.07410581309269945
    stance.p.HFL: 0.09596921953463415
    stance.G_SOL: 1.27470106533932
    stance.G_TA: 0.9037769388571728
    stance.H_TA: 0.6357142639633379
    stance.G_SOL_TA: 0.40344126338183967
    stance.G_GAS: 1.169714583042909
    stance.G_VAS: 0.9094460177551493
    stance.k_theta: 2.214357292075807
    stance.theta_k_off_deg: 8.61994902859268
    stance.trunk_pd.HAM.K_per_rad: 2.186930277696242
    stance.trunk_pd.HAM.D_s_per_rad: 0.23183619965980556
    stance.trunk_pd.GLU.K_per_rad: 1.950820128413471
    stance.trunk_pd.GLU.D_s_per_rad: 0.2282167276926436
    stance.trunk_pd.HFL.K_per_rad: 1.86936437209288
    stance.trunk_pd.HFL.D_s_per_rad: 0.24705907064821866
    stance.trunk_pd.HFL.target_deg: 5.763823741767482
    stance.s.GLU: 0.23155710954506165
    stance.s.HFL: 0.27755200842609795
    stance.d_SI: 9.461635929727844
    swing.q.TA: 0.02058838544448554
    swing.q.HFL: 0.03323795469957435
    swing.q.HAM: 0.01492320732645816
    swing.G_TA: 1.2671245254963373
    swing.H_TA: 0.7661782532080964
    swing.G_HAM: 0.612602611368679
    swing.G_GLU: 0.4179472933615955
    swing.G_HFL: 0.49807454529890005
    swing.H_HFL: 0.4724729948729932
    swing.G_HAM_HFL: 4.055439510747987
    swing.H_HAM: 1.0137490989039912
    swing.k_Theta: 1.2714414116596995
    swing.sp_pd.VAS.K_per_rad: 0.02119465089208656
    swing.sp_pd.VAS.D_s_per_rad: 0.008863957420649264
    swing.sp_pd.VAS.target_deg: 7.98797120743851
    swing.sp_pd.GLU.K_per_rad: 1.3717499238979813
    swing.sp_pd.GLU.D_s_per_rad: 0.2279077494443345
    swing.sp_pd.HFL.K_per_rad: 1.2861577847689294
    swing.sp_pd.HFL.D_s_per_rad: 0.1905905632103084
    swing.theta_h0_deg: 31.650657274741985
    swing.d_SP: -0.02125944813746461
    stance.p.RF: 0.008621461042255276
    stance.s.VAS: 0.3025859051479333
    stance.s.RF: 0.0012512924316377696
    swing.q.SOL: 0.03432206669191076
    swing.q.GAS: 0.015258092630404039
    swing.q.VAS: 0.012270364752593714
    swing.q.RF: 0.022181011726379356
    swing.q.GLU: 0.0008623388834687307
    balance.c_d_rad_per_m: 0.4259315752112993
    balance.c_v_rad_s_per_m: 0.06492748264367725
    initial_state.pelvis_vx_mps: 1.2173697029707544
    initial_state.joints_deg.hip_l: 179.38746220975145
    initial_state.joints_deg.knee_l: 172.14324406371932
    initial_state.joints_deg.ankle_l: 80.71924063751045
    initial_state.joints_deg.hip_r: 141.31728242076272
    initial_state.joints_deg.knee_r: 170.8077642961646
    initial_state.joints_deg.ankle_r: 91.24948405892401

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.0034637133964217984, TA: 0.015948797168042345, GAS: 0.0006997745705063553, VAS: 0.1642920811595069, HAM: 0.039004825640187195, RF: 0.008621461042255276, GLU: 0.07410581309269945, HFL: 0.09596921953463415}
  G_SOL: 1.27470106533932
  G_TA: 0.9037769388571728
  H_TA: 0.6357142639633379
  G_SOL_TA: 0.40344126338183967
  G_GAS: 1.169714583042909
  G_VAS: 0.9094460177551493
  k_theta: 2.214357292075807
  theta_k_off_deg: 8.61994902859268
  trunk_pd:
    HAM: {K_per_rad: 2.186930277696242, D_s_per_rad: 0.23183619965980556, target_deg: 6}
    GLU: {K_per_rad: 1.950820128413471, D_s_per_rad: 0.2282167276926436, target_deg: 6}
    HFL: {K_per_rad: 1.86936437209288, D_s_per_rad: 0.24705907064821866, target_deg: 5.763823741767482}
  s: {VAS: 0.3025859051479333, RF: 0.0012512924316377696, GLU: 0.23155710954506165, HFL: 0.27755200842609795}
  d_SI: 9.461635929727844

swing:
  q: {SOL: 0.03432206669191076, TA: 0.02058838544448554, GAS: 0.015258092630404039, VAS: 0.012270364752593714, HAM: 0.01492320732645816, RF: 0.022181011726379356, GLU: 0.0008623388834687307, HFL: 0.03323795469957435}
  G_TA: 1.2671245254963373
  H_TA: 0.7661782532080964
  G_HAM: 0.612602611368679
  G_GLU: 0.4179472933615955
  G_HFL: 0.49807454529890005
  H_HFL: 0.4724729948729932
  G_HAM_HFL: 4.055439510747987
  H_HAM: 1.0137490989039912
  k_Theta: 1.2714414116596995
  sp_pd:
    VAS: {K_per_rad: 0.02119465089208656, D_s_per_rad: 0.008863957420649264, target_deg: 7.987971207438509}
    GLU: {K_per_rad: 1.3717499238979813, D_s_per_rad: 0.2279077494443345}
    HFL: {K_per_rad: 1.2861577847689294, D_s_per_rad: 0.1905905632103084}
  theta_h0_deg: 31.650657274741985
  d_SP: -0.02125944813746461

balance:
  c_d_rad_per_m: 0.4259315752112993
  c_v_rad_s_per_m: 0.06492748264367725
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2173697029707544
  joints_deg: {ankle_l: 80.71924063751045, ankle_r: 91.24948405892401, hip_l: 179.38746220975145, hip_r: 141.31728242076272, knee_l: 172.14324406371932, knee_r: 170.8077642961646}
