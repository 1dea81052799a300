# VAS weak, continuation (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with VAS at 25 % of its
# F0, from the 30 % controller (weak_vas_0.3_1.25.yaml). Made by:
#   bioloco optimize models/scenarios/weak_vas_0.25_1.25.yaml --out DIR --threads 1   (optimized Simbody build)
# seed 1, 80 generations (best from generation 59), 1280 evaluations, 1312 s wall (shared machine); cost 3.123,
# 1.254 m/s. 20 s checks with VAS x 0.25: 1.261 m/s at simulate's default step and at 0.000833333333333333 s,
# 1.259 m/s at 1/2400 s, no fall. The next continuation step toward the paper's 10 %.
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_vas_0.25_1.25.yaml"
  scenario_name: "weak_vas_0.25_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/weak_vas_0.3_1.25.yaml"
  seed: 1
  population_size: 16
  generation_found: 59
  generations_done: 80
  evaluations: 1280
  wall_time_s: 1311.670
  cost: 3.122952971479682
  terms:
    speed: 0.015665853263152972
    fall: 0
    effort: 2.147925452060545
    cot: 0
    upright: 0.4822240436538292
    head: 0.47713762250215574
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2536131534314632
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    VAS: 0.25
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.024925428886508005
    stance.p.TA: 0.09116797888345947
    stance.p.GAS: 0.009803641054022589
    stance.p.VAS: 0.18144815054447055
    stance.p.HAM: 0.0025214726845682323
    stance.p.GLU: 0.1506419961221641
    stance.p.HFL: 0.1209597948232734
    stance.G_SOL: 1.009622733009198
    stance.G_TA: 1.166681414204258
    stance.H_TA: 0.6975237405895901
    stance.G_SOL_TA: 0.3328948910746815
    stance.G_GAS: 1.0295898057627948
    stance.G_VAS: 1.36111117910011
    stance.k_theta: 1.6658206100029653
    stance.theta_k_off_deg: 11.625360859998032
    stance.trunk_pd.HAM.K_per_rad: 2.2572731936239867
    stance.trunk_pd.HAM.D_s_per_rad: 0.20265593275017826
    stance.trunk_pd.GLU.K_per_rad: 2.64445339902904
    stance.trunk_pd.GLU.D_s_per_rad: 0.2733914290196453
    stance.trunk_pd.HFL.K_per_rad: 1.2047133203646179
    stance.trunk_pd.HFL.D_s_per_rad: 0.18881809324748727
    stance.trunk_pd.HFL.target_deg: 2.7703636086589603
    stance.s.GLU: 0.36976579577188
    stance.s.HFL: 0.20415125936161144
    stance.d_SI: 9.707719374530216
    swing.q.TA: 0.015427039597356234
    swing.q.HFL: 0.020027238013417714
    swing.q.HAM: 0.0084823525530713
    swing.G_TA: 1.416847850279203
    swing.H_TA: 0.6576077422580404
    swing.G_HAM: 0.4917121075293233
    swing.G_GLU: 0.266921295328588
    swing.G_HFL: 0.5514303225389766
    swing.H_HFL: 0.5190618103266872
    swing.G_HAM_HFL: 3.7103507803352294
    swing.H_HAM: 0.7785784722261707
    swing.k_Theta: 1.0387775071474088
    swing.sp_pd.VAS.K_per_rad: 0.09224674995926077
    swing.sp_pd.VAS.D_s_per_rad: 0.09789956242869714
    swing.sp_pd.VAS.target_deg: 3.1909097645160793
    swing.sp_pd.GLU.K_per_rad: 0.6566509140532886
    swing.sp_pd.GLU.D_s_per_rad: 0.12082686650318056
    swing.sp_pd.HFL.K_per_rad: 1.158150747055161
    swing.sp_pd.HFL.D_s_per_rad: 0.23057779174620685
    swing.theta_h0_deg: 26.47830585853084
    swing.d_SP: -0.050374651341378356
    stance.p.RF: 0.05842724311025873
    stance.s.VAS: 0.43124907153302605
    stance.s.RF: 0.10505488906564692
    swing.q.SOL: 0.0014417953562205607
    swing.q.GAS: 0.004806696818071052
    swing.q.VAS: 0.005742108994292337
    swing.q.RF: 0.021969464040155196
    swing.q.GLU: 0.017721265270662367
    balance.c_d_rad_per_m: 0.32180945076772566
    balance.c_v_rad_s_per_m: 0.059508706732544187
    initial_state.pelvis_vx_mps: 1.3601858140425
    initial_state.joints_deg.hip_l: 183.39072663405662
    initial_state.joints_deg.knee_l: 178.82384354787774
    initial_state.joints_deg.ankle_l: 83.76448075634606
    initial_state.joints_deg.hip_r: 146.16616131883285
    initial_state.joints_deg.knee_r: 176.87447073432173
    initial_state.joints_deg.ankle_r: 81.03966423825447

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.024925428886508005, TA: 0.09116797888345947, GAS: 0.009803641054022589, VAS: 0.18144815054447055, HAM: 0.0025214726845682323, RF: 0.05842724311025873, GLU: 0.1506419961221641, HFL: 0.1209597948232734}
  G_SOL: 1.009622733009198
  G_TA: 1.166681414204258
  H_TA: 0.6975237405895901
  G_SOL_TA: 0.3328948910746815
  G_GAS: 1.0295898057627948
  G_VAS: 1.36111117910011
  k_theta: 1.6658206100029653
  theta_k_off_deg: 11.625360859998032
  trunk_pd:
    HAM: {K_per_rad: 2.2572731936239867, D_s_per_rad: 0.20265593275017826, target_deg: 6}
    GLU: {K_per_rad: 2.64445339902904, D_s_per_rad: 0.2733914290196453, target_deg: 6}
    HFL: {K_per_rad: 1.2047133203646179, D_s_per_rad: 0.18881809324748727, target_deg: 2.7703636086589603}
  s: {VAS: 0.43124907153302605, RF: 0.10505488906564692, GLU: 0.36976579577188, HFL: 0.20415125936161144}
  d_SI: 9.707719374530216

swing:
  q: {SOL: 0.0014417953562205607, TA: 0.015427039597356234, GAS: 0.004806696818071052, VAS: 0.005742108994292337, HAM: 0.0084823525530713, RF: 0.021969464040155196, GLU: 0.017721265270662367, HFL: 0.020027238013417714}
  G_TA: 1.416847850279203
  H_TA: 0.6576077422580404
  G_HAM: 0.4917121075293233
  G_GLU: 0.266921295328588
  G_HFL: 0.5514303225389766
  H_HFL: 0.5190618103266872
  G_HAM_HFL: 3.7103507803352294
  H_HAM: 0.7785784722261707
  k_Theta: 1.0387775071474088
  sp_pd:
    VAS: {K_per_rad: 0.09224674995926077, D_s_per_rad: 0.09789956242869714, target_deg: 3.1909097645160793}
    GLU: {K_per_rad: 0.6566509140532886, D_s_per_rad: 0.12082686650318056}
    HFL: {K_per_rad: 1.158150747055161, D_s_per_rad: 0.23057779174620685}
  theta_h0_deg: 26.47830585853084
  d_SP: -0.050374651341378356

balance:
  c_d_rad_per_m: 0.32180945076772566
  c_v_rad_s_per_m: 0.059508706732544187
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.3601858140425
  joints_deg: {ankle_l: 83.76448075634606, ankle_r: 81.03966423825447, hip_l: 183.39072663405662, hip_r: 146.16616131883285, knee_l: 178.82384354787774, knee_r: 176.87447073432173}
