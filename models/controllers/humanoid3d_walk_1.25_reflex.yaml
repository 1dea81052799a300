# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 2 (models/scenarios/humanoid3d_walk_1.25.yaml:
# the reflex and §4.4 parameters together, from stage 1). Used by humanoid3d_walk_1.25.yaml, which adds the §4.4
# posture at the values found with it. 312 generations (stopped by hand: no better sample after generation 134),
# 4 992 evaluations, 1 709 s wall on the shared 2-core machine; best cost 941.36 (falls at 5.57 s with the
# scenario's step, fixed_step_s 0.000833333333333333; at 2.70 s with bioloco simulate's default 1/1200 s:
# docs/walker3d.md, "Optimizing the walk").
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25.yaml"
  scenario_name: "humanoid3d_walk_1.25"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/humanoid3d_walk_1.25_stage1.yaml"
  seed: 1
  population_size: 16
  generation_found: 124
  generations_done: 312
  evaluations: 4992
  wall_time_s: 1708.906
  cost: 941.3648579066617
  terms:
    speed: 27.89502994475651
    fall: 886
    effort: 3.789441660483416
    cot: 0
    upright: 0.30417593902590107
    head: 0.8168326757015519
    heading: 0.9246848543027426
    lateral: 21.634692832391565
  status: "fell"
  mean_speed_mps: 1.0262125032381753
  simulated_time_s: 5.57
  duration_s: 10
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.04264361283840204
    stance.p.TA: 0.02284513207397439
    stance.p.GAS: 0.03260368442750611
    stance.p.VAS: 0.11254514254795045
    stance.p.HAM: 0.1490823234232139
    stance.p.GLU: 0.04570300552606839
    stance.p.HFL: 0.11129693573300399
    stance.G_SOL: 0.7647008633638512
    stance.G_TA: 1.2630060283291882
    stance.H_TA: 0.7958679759057172
    stance.G_SOL_TA: 0.43424245560270464
    stance.G_GAS: 1.7175322913945283
    stance.G_VAS: 1.7070070900561791
    stance.k_theta: 1.8793011117831686
    stance.theta_k_off_deg: -0.8191763102582454
    stance.trunk_pd.HAM.K_per_rad: 2.6615324034118806
    stance.trunk_pd.HAM.D_s_per_rad: 0.19462677378437174
    stance.trunk_pd.GLU.K_per_rad: 1.3299232471396643
    stance.trunk_pd.GLU.D_s_per_rad: 0.24814621242474266
    stance.trunk_pd.HFL.K_per_rad: 1.6058337456288934
    stance.trunk_pd.HFL.D_s_per_rad: 0.24997819310517927
    stance.trunk_pd.HFL.target_deg: 3.869982772537891
    stance.s.GLU: 0.32512471187107345
    stance.s.HFL: 0.3560898856696714
    stance.d_SI: 9.589807565089371
    swing.q.TA: 0.025087270598812824
    swing.q.HFL: 0.039346137349483036
    swing.q.HAM: 0.023178187603139645
    swing.G_TA: 1.5605613162408853
    swing.H_TA: 0.5088026331747024
    swing.G_HAM: 0.4385275818334409
    swing.G_GLU: 0.3741551805891312
    swing.G_HFL: 0.3660864333925045
    swing.H_HFL: 0.43290223123589683
    swing.G_HAM_HFL: 4.643111864831076
    swing.H_HAM: 0.931300711449053
    swing.k_Theta: 1.6015207685906474
    swing.sp_pd.VAS.K_per_rad: 0.09510526790858505
    swing.sp_pd.VAS.D_s_per_rad: 0.07232791234540967
    swing.sp_pd.VAS.target_deg: 10.56461214484305
    swing.sp_pd.GLU.K_per_rad: 1.2071114009913246
    swing.sp_pd.GLU.D_s_per_rad: 0.15979115957302056
    swing.sp_pd.HFL.K_per_rad: 0.7105035904567871
    swing.sp_pd.HFL.D_s_per_rad: 0.2397320422717084
    swing.theta_h0_deg: 34.22202645453629
    swing.d_SP: -0.2671425215459605
    stance.p.RF: 0.006550437908673545
    stance.s.VAS: 0.2667016728110366
    stance.s.RF: 0.0011477766190266716
    swing.q.SOL: 0.007238397895236331
    swing.q.GAS: 0.0159902129403491
    swing.q.VAS: 0.017877394563778178
    swing.q.RF: 0.032957638386561475
    swing.q.GLU: 0.00023300215741276983
    balance.c_d_rad_per_m: 0.25199536829513025
    balance.c_v_rad_s_per_m: -0.03970475759076826
    initial_state.pelvis_vx_mps: 1.0402562722625919
    initial_state.joints_deg.hip_l: 182.47950987730115
    initial_state.joints_deg.knee_l: 173.54906572416652
    initial_state.joints_deg.ankle_l: 83.98651740111747
    initial_state.joints_deg.hip_r: 127.1188049584133
    initial_state.joints_deg.knee_r: 165.66977459073408
    initial_state.joints_deg.ankle_r: 90.05764330577465
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.24980955841223346
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.27150384722335863
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 918.5700228772397
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 1026.997216492592
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 331.512104032824
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 285.70573230352284
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 137.54662446853726
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 27.022135288491814
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1022.4122842640693
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 950.7576805726746
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 232.88549439583755
    components.arms.alpha_arm: -0.248915497232791
    components.arms.theta_de_deg: 3.13165157623128

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.04264361283840204, TA: 0.02284513207397439, GAS: 0.03260368442750611, VAS: 0.11254514254795045, HAM: 0.1490823234232139, RF: 0.006550437908673545, GLU: 0.04570300552606839, HFL: 0.11129693573300399}
  G_SOL: 0.7647008633638512
  G_TA: 1.2630060283291882
  H_TA: 0.7958679759057172
  G_SOL_TA: 0.43424245560270464
  G_GAS: 1.7175322913945283
  G_VAS: 1.7070070900561791
  k_theta: 1.8793011117831686
  theta_k_off_deg: -0.8191763102582454
  trunk_pd:
    HAM: {K_per_rad: 2.6615324034118806, D_s_per_rad: 0.19462677378437174, target_deg: 6}
    GLU: {K_per_rad: 1.3299232471396643, D_s_per_rad: 0.24814621242474266, target_deg: 6}
    HFL: {K_per_rad: 1.6058337456288934, D_s_per_rad: 0.24997819310517927, target_deg: 3.8699827725378912}
  s: {VAS: 0.2667016728110366, RF: 0.0011477766190266716, GLU: 0.32512471187107345, HFL: 0.3560898856696714}
  d_SI: 9.589807565089371

swing:
  q: {SOL: 0.007238397895236331, TA: 0.025087270598812824, GAS: 0.0159902129403491, VAS: 0.017877394563778178, HAM: 0.023178187603139645, RF: 0.032957638386561475, GLU: 0.00023300215741276983, HFL: 0.039346137349483036}
  G_TA: 1.5605613162408853
  H_TA: 0.5088026331747024
  G_HAM: 0.4385275818334409
  G_GLU: 0.3741551805891312
  G_HFL: 0.3660864333925045
  H_HFL: 0.43290223123589683
  G_HAM_HFL: 4.643111864831076
  H_HAM: 0.931300711449053
  k_Theta: 1.6015207685906474
  sp_pd:
    VAS: {K_per_rad: 0.09510526790858505, D_s_per_rad: 0.07232791234540967, target_deg: 10.56461214484305}
    GLU: {K_per_rad: 1.2071114009913246, D_s_per_rad: 0.15979115957302056}
    HFL: {K_per_rad: 0.7105035904567871, D_s_per_rad: 0.2397320422717084}
  theta_h0_deg: 34.22202645453629
  d_SP: -0.2671425215459605

balance:
  c_d_rad_per_m: 0.25199536829513025
  c_v_rad_s_per_m: -0.03970475759076826
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.0402562722625919
  joints_deg: {ankle_l: 83.98651740111747, ankle_r: 90.05764330577465, hip_l: 182.47950987730115, hip_r: 127.1188049584133, knee_l: 173.54906572416652, knee_r: 165.66977459073408}
