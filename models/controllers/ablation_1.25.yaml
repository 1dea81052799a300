# Ablation (Wang et al. 2012 §6): walking at 1.25 m/s without activation dynamics (gh2010_walker_no_activation_dynamics.yaml,
# a = u) and with zero neural delays (delays_s all 0), from nwalk. Made by:
#   bioloco optimize models/scenarios/ablation_1.25.yaml --out DIR --threads 2 --max-generations 60
# stopped by hand after 37 generations (best from generation 12), 592 evaluations, 705 s wall; cost 2.46659,
# 1.245 m/s. Measures against nwalk: docs/table1.md, "Experiments".
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/ablation_1.25.yaml"
  scenario_name: "ablation_1.25"
  model: "models/gh2010_walker_no_activation_dynamics.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 12
  generations_done: 37
  evaluations: 592
  wall_time_s: 704.691
  cost: 2.466589450023273
  terms:
    speed: 0.032382374482086196
    fall: 0
    effort: 1.789794928526018
    cot: 0
    upright: 0.26608147440340324
    head: 0.37833067261176556
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2448052611164366
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.006552111548990149
    stance.p.TA: 0.01605701788740298
    stance.p.GAS: 0.003991392824105366
    stance.p.VAS: 0.10102505059429605
    stance.p.HAM: 0.05738205011806356
    stance.p.GLU: 0.10761763478448352
    stance.p.HFL: 0.05276947607100681
    stance.G_SOL: 1.1014625083255751
    stance.G_TA: 1.1684741772904348
    stance.H_TA: 0.7030284463309618
    stance.G_SOL_TA: 0.3745312254158681
    stance.G_GAS: 1.0841939167135801
    stance.G_VAS: 1.1320399982849916
    stance.k_theta: 2.0792226392883473
    stance.theta_k_off_deg: 8.93288020729217
    stance.trunk_pd.HAM.K_per_rad: 2.1228267908784417
    stance.trunk_pd.HAM.D_s_per_rad: 0.23894117434720494
    stance.trunk_pd.GLU.K_per_rad: 2.081939192100986
    stance.trunk_pd.GLU.D_s_per_rad: 0.22901929541799224
    stance.trunk_pd.HFL.K_per_rad: 1.968989421270307
    stance.trunk_pd.HFL.D_s_per_rad: 0.24665696817709104
    stance.trunk_pd.HFL.target_deg: 5.552216658200771
    stance.s.GLU: 0.2434504092103629
    stance.s.HFL: 0.2809544333179821
    stance.d_SI: 9.641113149803251
    swing.q.TA: 0.02551562600022926
    swing.q.HFL: 0.011576591194403196
    swing.q.HAM: 0.00608262636364828
    swing.G_TA: 1.2146258222935222
    swing.H_TA: 0.6337396649015489
    swing.G_HAM: 0.5672955696593756
    swing.G_GLU: 0.4132744332744942
    swing.G_HFL: 0.6211768123936683
    swing.H_HFL: 0.48864712116336895
    swing.G_HAM_HFL: 3.8138997885385093
    swing.H_HAM: 0.9063863417534567
    swing.k_Theta: 1.2159698185787557
    swing.sp_pd.VAS.K_per_rad: 0.019576690334815544
    swing.sp_pd.VAS.D_s_per_rad: 0.012428613848741239
    swing.sp_pd.VAS.target_deg: 8.049910910699696
    swing.sp_pd.GLU.K_per_rad: 1.2481155591728146
    swing.sp_pd.GLU.D_s_per_rad: 0.19018303452188007
    swing.sp_pd.HFL.K_per_rad: 1.1105498864267396
    swing.sp_pd.HFL.D_s_per_rad: 0.18389533796899102
    swing.theta_h0_deg: 27.433022002519188
    swing.d_SP: 8.090174762520608e-05
    stance.p.RF: 0.014407505064876619
    stance.s.VAS: 0.28501186226439845
    stance.s.RF: 0.018479836550154536
    swing.q.SOL: 0.009650158992665228
    swing.q.GAS: 0.007068052212384242
    swing.q.VAS: 0.009931198463491586
    swing.q.RF: 0.008735992242126584
    swing.q.GLU: 0.004703279372045118
    balance.c_d_rad_per_m: 0.3052048266596803
    balance.c_v_rad_s_per_m: -0.06459799403827825
    initial_state.pelvis_vx_mps: 1.3125683625742923
    initial_state.joints_deg.hip_l: 179.49713260008807
    initial_state.joints_deg.knee_l: 174.98253249365575
    initial_state.joints_deg.ankle_l: 78.2127936103166
    initial_state.joints_deg.hip_r: 139.3002653456252
    initial_state.joints_deg.knee_r: 173.75184982699432
    initial_state.joints_deg.ankle_r: 86.94396813742279

sample_rate_Hz: 2400
delays_s:
  hip: 0
  knee: 0
  ankle: 0
  contact: 0

stance:
  p: {SOL: 0.006552111548990149, TA: 0.01605701788740298, GAS: 0.003991392824105366, VAS: 0.10102505059429605, HAM: 0.05738205011806356, RF: 0.014407505064876619, GLU: 0.10761763478448352, HFL: 0.05276947607100681}
  G_SOL: 1.1014625083255751
  G_TA: 1.1684741772904348
  H_TA: 0.7030284463309618
  G_SOL_TA: 0.3745312254158681
  G_GAS: 1.0841939167135801
  G_VAS: 1.1320399982849916
  k_theta: 2.0792226392883473
  theta_k_off_deg: 8.93288020729217
  trunk_pd:
    HAM: {K_per_rad: 2.1228267908784417, D_s_per_rad: 0.23894117434720494, target_deg: 6}
    GLU: {K_per_rad: 2.081939192100986, D_s_per_rad: 0.22901929541799224, target_deg: 6}
    HFL: {K_per_rad: 1.968989421270307, D_s_per_rad: 0.24665696817709104, target_deg: 5.552216658200771}
  s: {VAS: 0.28501186226439845, RF: 0.018479836550154536, GLU: 0.2434504092103629, HFL: 0.2809544333179821}
  d_SI: 9.641113149803251

swing:
  q: {SOL: 0.009650158992665228, TA: 0.02551562600022926, GAS: 0.007068052212384242, VAS: 0.009931198463491586, HAM: 0.00608262636364828, RF: 0.008735992242126584, GLU: 0.004703279372045118, HFL: 0.011576591194403196}
  G_TA: 1.2146258222935222
  H_TA: 0.6337396649015489
  G_HAM: 0.5672955696593756
  G_GLU: 0.4132744332744942
  G_HFL: 0.6211768123936683
  H_HFL: 0.48864712116336895
  G_HAM_HFL: 3.8138997885385093
  H_HAM: 0.9063863417534567
  k_Theta: 1.2159698185787557
  sp_pd:
    VAS: {K_per_rad: 0.019576690334815544, D_s_per_rad: 0.012428613848741239, target_deg: 8.049910910699696}
    GLU: {K_per_rad: 1.2481155591728146, D_s_per_rad: 0.19018303452188007}
    HFL: {K_per_rad: 1.1105498864267396, D_s_per_rad: 0.18389533796899102}
  theta_h0_deg: 27.433022002519188
  d_SP: 8.090174762520608e-05

balance:
  c_d_rad_per_m: 0.3052048266596803
  c_v_rad_s_per_m: -0.06459799403827825
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3125683625742923
  joints_deg: {ankle_l: 78.2127936103166, ankle_r: 86.94396813742279, hip_l: 179.49713260008807, hip_r: 139.3002653456252, knee_l: 174.98253249365575, knee_r: 173.75184982699432}
