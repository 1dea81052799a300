# Stage 1 of the 3D humanoid's 1.25 m/s walk (issue "The paper's 3D humanoid walks"): the legs' reflex controller
# optimized with the §4.4 posture file humanoid3d_walk_posture.yaml fixed. It does NOT walk yet: it falls at 3.81 s
# (cost 1274.65, fall term 1238) with the scenario's step, fixed_step_s 0.000833333333333333; with bioloco
# simulate's default step, the double nearest 1/1200 s (4e-16 larger), it falls at 2.14 s: a falling 3D walker's
# fall time is chaotic in the last bits of its inputs (docs/walker3d.md). It is the start of stage 2
# (models/scenarios/humanoid3d_walk_1.25.yaml).
# Made by: bioloco optimize models/scenarios/humanoid3d_walk_1.25_stage1.yaml --out DIR --threads 2 (the scenario
# then had its first name, humanoid3d_walk_1.25.yaml, as the provenance says); 150 generations, 2400
# evaluations, 1230 s wall on the 2-core machine (shared). Use with the posture file: humanoid3d_walk_1.25.yaml.
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25.yaml"
  scenario_name: "humanoid3d_walk_1.25"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/walk_1.25_default.yaml"
  seed: 1
  population_size: 16
  generation_found: 142
  generations_done: 150
  evaluations: 2400
  wall_time_s: 1229.971
  cost: 1274.6479476143663
  terms:
    speed: 28.845186622791253
    fall: 1238
    effort: 3.7774904540331544
    cot: 0
    upright: 0.19581364314626226
    head: 0.7369452012644169
    heading: 0
    lateral: 3.0925116931312266
  status: "fell"
  mean_speed_mps: 0.9748470402831874
  simulated_time_s: 3.81
  duration_s: 10
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.020589149129746236
    stance.p.TA: 0.02414300770542685
    stance.p.GAS: 0.030396378205861968
    stance.p.VAS: 0.11397741399094552
    stance.p.HAM: 0.131272680221884
    stance.p.GLU: 0.019306735584181903
    stance.p.HFL: 0.06857613467423117
    stance.G_SOL: 0.9871466089453357
    stance.G_TA: 1.4385467398916743
    stance.H_TA: 0.7907705653753956
    stance.G_SOL_TA: 0.503118361167765
    stance.G_GAS: 1.4377320496252726
    stance.G_VAS: 1.495224151840633
    stance.k_theta: 1.8206917623399943
    stance.theta_k_off_deg: 0.7404832758552367
    stance.trunk_pd.HAM.K_per_rad: 2.2822230901058123
    stance.trunk_pd.HAM.D_s_per_rad: 0.1927370762965799
    stance.trunk_pd.GLU.K_per_rad: 1.9092641670592951
    stance.trunk_pd.GLU.D_s_per_rad: 0.1967756259350694
    stance.trunk_pd.HFL.K_per_rad: 1.9931959061552211
    stance.trunk_pd.HFL.D_s_per_rad: 0.23738979440656785
    stance.trunk_pd.HFL.target_deg: 1.9233179781139924
    stance.s.GLU: 0.2585584405554008
    stance.s.HFL: 0.33531138178069764
    stance.d_SI: 9.696640128191724
    swing.q.TA: 0.02246086950860188
    swing.q.HFL: 0.015348489924745108
    swing.q.HAM: 0.029358558986104705
    swing.G_TA: 1.4920275953792284
    swing.H_TA: 0.6245860486021387
    swing.G_HAM: 0.4778150361360369
    swing.G_GLU: 0.4176723007205614
    swing.G_HFL: 0.48466047293215925
    swing.H_HFL: 0.4889521470520305
    swing.G_HAM_HFL: 4.326577206466175
    swing.H_HAM: 0.9914899102951292
    swing.k_Theta: 1.4778720352373287
    swing.sp_pd.VAS.K_per_rad: 0.09026312437077791
    swing.sp_pd.VAS.D_s_per_rad: 0.040711415405274204
    swing.sp_pd.VAS.target_deg: 6.081911272955109
    swing.sp_pd.GLU.K_per_rad: 1.085419348493785
    swing.sp_pd.GLU.D_s_per_rad: 0.12717738103228188
    swing.sp_pd.HFL.K_per_rad: 0.8721969924000749
    swing.sp_pd.HFL.D_s_per_rad: 0.1956070533292937
    swing.theta_h0_deg: 34.49706349812173
    swing.d_SP: -0.12353407296399424
    stance.p.RF: 0.020546991962510436
    stance.s.VAS: 0.27133484792802565
    stance.s.RF: 0.010764022807943242
    swing.q.SOL: 0.014261663848949122
    swing.q.GAS: 0.005875168074119786
    swing.q.VAS: 0.032832683732225795
    swing.q.RF: 0.023376202086557128
    swing.q.GLU: 0.007698343363987375
    balance.c_d_rad_per_m: 0.206674594853562
    balance.c_v_rad_s_per_m: 0.044496622773216477
    initial_state.pelvis_vx_mps: 1.1381061323570063
    initial_state.joints_deg.hip_l: 184.2727897307288
    initial_state.joints_deg.knee_l: 171.838136360081
    initial_state.joints_deg.ankle_l: 81.73586329663242
    initial_state.joints_deg.hip_r: 132.0916762539725
    initial_state.joints_deg.knee_r: 167.74120922308208
    initial_state.joints_deg.ankle_r: 90.65519974725929

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.020589149129746236, TA: 0.02414300770542685, GAS: 0.030396378205861968, VAS: 0.11397741399094552, HAM: 0.131272680221884, RF: 0.020546991962510436, GLU: 0.019306735584181903, HFL: 0.06857613467423117}
  G_SOL: 0.9871466089453357
  G_TA: 1.4385467398916743
  H_TA: 0.7907705653753956
  G_SOL_TA: 0.503118361167765
  G_GAS: 1.4377320496252726
  G_VAS: 1.495224151840633
  k_theta: 1.8206917623399943
  theta_k_off_deg: 0.7404832758552367
  trunk_pd:
    HAM: {K_per_rad: 2.2822230901058123, D_s_per_rad: 0.1927370762965799, target_deg: 6}
    GLU: {K_per_rad: 1.9092641670592951, D_s_per_rad: 0.1967756259350694, target_deg: 6}
    HFL: {K_per_rad: 1.9931959061552211, D_s_per_rad: 0.23738979440656785, target_deg: 1.9233179781139924}
  s: {VAS: 0.27133484792802565, RF: 0.010764022807943242, GLU: 0.2585584405554008, HFL: 0.33531138178069764}
  d_SI: 9.696640128191724

swing:
  q: {SOL: 0.014261663848949122, TA: 0.02246086950860188, GAS: 0.005875168074119786, VAS: 0.032832683732225795, HAM: 0.029358558986104705, RF: 0.023376202086557128, GLU: 0.007698343363987375, HFL: 0.015348489924745108}
  G_TA: 1.4920275953792284
  H_TA: 0.6245860486021387
  G_HAM: 0.4778150361360369
  G_GLU: 0.4176723007205614
  G_HFL: 0.48466047293215925
  H_HFL: 0.4889521470520305
  G_HAM_HFL: 4.326577206466175
  H_HAM: 0.9914899102951292
  k_Theta: 1.4778720352373287
  sp_pd:
    VAS: {K_per_rad: 0.09026312437077791, D_s_per_rad: 0.040711415405274204, target_deg: 6.081911272955109}
    GLU: {K_per_rad: 1.085419348493785, D_s_per_rad: 0.12717738103228188}
    HFL: {K_per_rad: 0.8721969924000749, D_s_per_rad: 0.1956070533292937}
  theta_h0_deg: 34.49706349812173
  d_SP: -0.12353407296399424

balance:
  c_d_rad_per_m: 0.206674594853562
  c_v_rad_s_per_m: 0.044496622773216477
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.1381061323570063
  joints_deg: {ankle_l: 81.73586329663242, ankle_r: 90.65519974725929, hip_l: 184.2727897307288, hip_r: 132.0916762539725, knee_l: 171.838136360081, knee_r: 167.74120922308208}
