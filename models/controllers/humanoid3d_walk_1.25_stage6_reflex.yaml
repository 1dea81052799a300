# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 6 (models/scenarios/humanoid3d_walk_1.25_stage6.yaml:
# robust_cost mean over three fixed steps, 20 s evaluations; stopped after 36 generations, best from generation 28,
# 576 evaluations, 1238 s wall on a shared machine with the optimized Simbody build; cost 798.97). Used by
# humanoid3d_walk_1.25_stage6.yaml, which adds the §4.4 servos at their optimized values. Provenance below.
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25_stage6.yaml"
  scenario_name: "humanoid3d_walk_1.25_stage6"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/humanoid3d_walk_1.25_stage5_reflex.yaml"
  seed: 6
  population_size: 16
  generation_found: 28
  generations_done: 36
  evaluations: 576
  wall_time_s: 1237.525
  cost: 798.967041648874
  terms:
    speed: 293.25089341913844
    fall: 289.3333333333333
    effort: 3.32040834702897
    cot: 0
    upright: 0.9238735214159547
    head: 2.647600831630108
    heading: 90.97710741649622
    lateral: 118.51382477983111
  status: "fell"
  mean_speed_mps: 0.8734266226688029
  simulated_time_s: 18.55333333333333
  duration_s: 20
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.0008333333333333334
  robust_to:
    fixed_see: "fixed_step_s 0.000833333333333333"
    fixed_see: "fixed_step_s 0.000416666666666667"
    robust_cost: "mean"
  free:
    stance.p.SOL: 0.04350686160135128
    stance.p.TA: 0.00988681494603221
    stance.p.GAS: 0.012424154866898227
    stance.p.VAS: 0.12888465040512329
    stance.p.HAM: 0.10439278641735093
    stance.p.GLU: 0.07737322596170904
    stance.p.HFL: 0.17445592664217333
    stance.G_SOL: 0.7555559057623806
    stance.G_TA: 1.3836446520119297
    stance.H_TA: 0.6414562160402519
    stance.G_SOL_TA: 0.41570658244509573
    stance.G_GAS: 1.2406552032589482
    stance.G_VAS: 1.8688947800427331
    stance.k_theta: 2.241598390784463
    stance.theta_k_off_deg: 2.5134505038285297
    stance.trunk_pd.HAM.K_per_rad: 2.6002628069085225
    stance.trunk_pd.HAM.D_s_per_rad: 0.18984200553454486
    stance.trunk_pd.GLU.K_per_rad: 1.342124939008565
    stance.trunk_pd.GLU.D_s_per_rad: 0.24582440222105836
    stance.trunk_pd.HFL.K_per_rad: 1.080804675655553
    stance.trunk_pd.HFL.D_s_per_rad: 0.27016208111370593
    stance.trunk_pd.HFL.target_deg: 3.4863258710407656
    stance.s.GLU: 0.17968450164770453
    stance.s.HFL: 0.3868373938007177
    stance.d_SI: 9.331340034388468
    swing.q.TA: 0.01991374170316892
    swing.q.HFL: 0.06264819386508384
    swing.q.HAM: 0.026076790084988016
    swing.G_TA: 1.7318585379451026
    swing.H_TA: 0.4471913001039989
    swing.G_HAM: 0.38963506807734366
    swing.G_GLU: 0.29467196911056154
    swing.G_HFL: 0.28602226963315786
    swing.H_HFL: 0.34430676996701
    swing.G_HAM_HFL: 4.9076231455019546
    swing.H_HAM: 1.0199191766860114
    swing.k_Theta: 1.7924760840580103
    swing.sp_pd.VAS.K_per_rad: 0.19086306009395135
    swing.sp_pd.VAS.D_s_per_rad: 0.038214318446600476
    swing.sp_pd.VAS.target_deg: 13.812268105463795
    swing.sp_pd.GLU.K_per_rad: 1.1605634960515026
    swing.sp_pd.GLU.D_s_per_rad: 0.18993867339965922
    swing.sp_pd.HFL.K_per_rad: 0.7954993912677903
    swing.sp_pd.HFL.D_s_per_rad: 0.23933193662258775
    swing.theta_h0_deg: 35.475355928765715
    swing.d_SP: -0.15960245772813408
    stance.p.RF: 0.018888354833692934
    stance.s.VAS: 0.2798937328634495
    stance.s.RF: 1.6320054421524802e-06
    swing.q.SOL: 0.031559212055073886
    swing.q.GAS: 0.006779209134789314
    swing.q.VAS: 0.03113577455090965
    swing.q.RF: 0.045439206753648514
    swing.q.GLU: 0.005790312156945953
    balance.c_d_rad_per_m: 0.20953166979045293
    balance.c_v_rad_s_per_m: -0.06823601793919984
    initial_state.pelvis_vx_mps: 1.0437412393179972
    initial_state.joints_deg.hip_l: 178.50442854554814
    initial_state.joints_deg.knee_l: 173.45222026755457
    initial_state.joints_deg.ankle_l: 81.82639047543046
    initial_state.joints_deg.hip_r: 132.75081406686675
    initial_state.joints_deg.knee_r: 171.30365665027352
    initial_state.joints_deg.ankle_r: 91.96229742697724
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.25188216847687
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.23625715019794852
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 696.4987997223096
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 837.0990780921763
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 414.8179586697005
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 346.4887910036895
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 125.35583937490492
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 48.72084356257063
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1272.7321200404356
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 742.1787569324594
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 244.474613945341
    components.arms.alpha_arm: -0.3205981889516483
    components.arms.theta_de_deg: 1.5152956584365844

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.04350686160135128, TA: 0.00988681494603221, GAS: 0.012424154866898227, VAS: 0.12888465040512329, HAM: 0.10439278641735093, RF: 0.018888354833692934, GLU: 0.07737322596170904, HFL: 0.17445592664217333}
  G_SOL: 0.7555559057623806
  G_TA: 1.3836446520119297
  H_TA: 0.6414562160402519
  G_SOL_TA: 0.41570658244509573
  G_GAS: 1.2406552032589482
  G_VAS: 1.8688947800427331
  k_theta: 2.241598390784463
  theta_k_off_deg: 2.5134505038285297
  trunk_pd:
    HAM: {K_per_rad: 2.6002628069085225, D_s_per_rad: 0.18984200553454486, target_deg: 6}
    GLU: {K_per_rad: 1.342124939008565, D_s_per_rad: 0.24582440222105836, target_deg: 6}
    HFL: {K_per_rad: 1.080804675655553, D_s_per_rad: 0.27016208111370593, target_deg: 3.4863258710407656}
  s: {VAS: 0.2798937328634495, RF: 1.6320054421524802e-06, GLU: 0.17968450164770453, HFL: 0.3868373938007177}
  d_SI: 9.331340034388468

swing:
  q: {SOL: 0.031559212055073886, TA: 0.01991374170316892, GAS: 0.006779209134789314, VAS: 0.03113577455090965, HAM: 0.026076790084988016, RF: 0.045439206753648514, GLU: 0.005790312156945953, HFL: 0.06264819386508384}
  G_TA: 1.7318585379451026
  H_TA: 0.4471913001039989
  G_HAM: 0.38963506807734366
  G_GLU: 0.29467196911056154
  G_HFL: 0.28602226963315786
  H_HFL: 0.34430676996701
  G_HAM_HFL: 4.9076231455019546
  H_HAM: 1.0199191766860114
  k_Theta: 1.7924760840580103
  sp_pd:
    VAS: {K_per_rad: 0.19086306009395135, D_s_per_rad: 0.038214318446600476, target_deg: 13.812268105463795}
    GLU: {K_per_rad: 1.1605634960515026, D_s_per_rad: 0.18993867339965922}
    HFL: {K_per_rad: 0.7954993912677903, D_s_per_rad: 0.23933193662258775}
  theta_h0_deg: 35.475355928765715
  d_SP: -0.15960245772813408

balance:
  c_d_rad_per_m: 0.20953166979045293
  c_v_rad_s_per_m: -0.06823601793919984
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.0437412393179972
  joints_deg: {ankle_l: 81.82639047543046, ankle_r: 91.96229742697724, hip_l: 178.50442854554814, hip_r: 132.75081406686675, knee_l: 173.45222026755457, knee_r: 171.30365665027352}
