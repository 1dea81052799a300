# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 6 (models/scenarios/humanoid3d_walk_1.25_stage6.yaml:
# robust_cost mean over three fixed steps, 20 s evaluations; stopped after 74 generations, best from generation 73,
# 1184 evaluations, 2150 s wall on a shared machine with the optimized Simbody build; cost 411.07, fall 0). Used by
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
  generation_found: 73
  generations_done: 74
  evaluations: 1184
  wall_time_s: 2150.144
  cost: 411.06715910310885
  terms:
    speed: 237.32944322920693
    fall: 0
    effort: 3.2840856632531987
    cot: 0
    upright: 1.064902322820615
    head: 2.680068355983568
    heading: 83.49887772607683
    lateral: 83.20978180576772
  status: "ok"
  mean_speed_mps: 0.9581004963982371
  simulated_time_s: 20
  duration_s: 20
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.0008333333333333334
  robust_to:
    fixed_see: "fixed_step_s 0.000833333333333333"
    fixed_see: "fixed_step_s 0.000416666666666667"
    robust_cost: "mean"
  free:
    stance.p.SOL: 0.042111013503269054
    stance.p.TA: 0.010298630059305387
    stance.p.GAS: 0.011501007390897907
    stance.p.VAS: 0.11040860908365085
    stance.p.HAM: 0.10322690879004613
    stance.p.GLU: 0.07723710687538272
    stance.p.HFL: 0.16527286249255826
    stance.G_SOL: 0.7961453912498204
    stance.G_TA: 1.3941895199785508
    stance.H_TA: 0.6381726784930792
    stance.G_SOL_TA: 0.4121020629761139
    stance.G_GAS: 1.1989243533916945
    stance.G_VAS: 1.8969941032901592
    stance.k_theta: 2.258999583067316
    stance.theta_k_off_deg: 2.4010760180860546
    stance.trunk_pd.HAM.K_per_rad: 2.573721090185263
    stance.trunk_pd.HAM.D_s_per_rad: 0.18973214372022665
    stance.trunk_pd.GLU.K_per_rad: 1.2362009898784831
    stance.trunk_pd.GLU.D_s_per_rad: 0.25294708185795356
    stance.trunk_pd.HFL.K_per_rad: 1.0036762383543485
    stance.trunk_pd.HFL.D_s_per_rad: 0.257052949118531
    stance.trunk_pd.HFL.target_deg: 3.4090165546219406
    stance.s.GLU: 0.20192881252969305
    stance.s.HFL: 0.3711909165813655
    stance.d_SI: 9.290796868496184
    swing.q.TA: 0.021424205132426533
    swing.q.HFL: 0.06034912140851978
    swing.q.HAM: 0.03018079608912059
    swing.G_TA: 1.7139221454792188
    swing.H_TA: 0.45679499547512115
    swing.G_HAM: 0.37815181877687665
    swing.G_GLU: 0.3031790537969724
    swing.G_HFL: 0.2922914232351151
    swing.H_HFL: 0.3002481022380737
    swing.G_HAM_HFL: 4.964264635849124
    swing.H_HAM: 1.0482008713248063
    swing.k_Theta: 1.834517449232287
    swing.sp_pd.VAS.K_per_rad: 0.16848574810171893
    swing.sp_pd.VAS.D_s_per_rad: 0.044067714894455705
    swing.sp_pd.VAS.target_deg: 13.832368250010594
    swing.sp_pd.GLU.K_per_rad: 1.1402494813343114
    swing.sp_pd.GLU.D_s_per_rad: 0.18694183870600004
    swing.sp_pd.HFL.K_per_rad: 0.771171224354784
    swing.sp_pd.HFL.D_s_per_rad: 0.25054277872641334
    swing.theta_h0_deg: 35.49168778154834
    swing.d_SP: -0.1770578311009489
    stance.p.RF: 0.017528292071105907
    stance.s.VAS: 0.280495614906034
    stance.s.RF: 0.001723948682385634
    swing.q.SOL: 0.037172068481234916
    swing.q.GAS: 0.0113836567209221
    swing.q.VAS: 0.037137794694556144
    swing.q.RF: 0.040123320829221404
    swing.q.GLU: 0.0035234524989596304
    balance.c_d_rad_per_m: 0.21295146910736207
    balance.c_v_rad_s_per_m: -0.07980600254766858
    initial_state.pelvis_vx_mps: 1.011828883793843
    initial_state.joints_deg.hip_l: 178.51337398441865
    initial_state.joints_deg.knee_l: 174.3095748614874
    initial_state.joints_deg.ankle_l: 82.23273900773144
    initial_state.joints_deg.hip_r: 133.1333633811034
    initial_state.joints_deg.knee_r: 169.85912654204068
    initial_state.joints_deg.ankle_r: 91.91382284008078
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.22656974014696135
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.24543781350512714
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 691.7285477874898
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 799.0356519278155
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 424.59388035633475
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 343.3908541242184
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 130.62935048773218
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 54.48569091983062
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1302.0093715690598
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 708.6057581976825
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 224.23794869819565
    components.arms.alpha_arm: -0.33897691072860614
    components.arms.theta_de_deg: 0.9344946701983962

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.042111013503269054, TA: 0.010298630059305387, GAS: 0.011501007390897907, VAS: 0.11040860908365085, HAM: 0.10322690879004613, RF: 0.017528292071105907, GLU: 0.07723710687538272, HFL: 0.16527286249255826}
  G_SOL: 0.7961453912498204
  G_TA: 1.3941895199785508
  H_TA: 0.6381726784930792
  G_SOL_TA: 0.4121020629761139
  G_GAS: 1.1989243533916945
  G_VAS: 1.8969941032901592
  k_theta: 2.258999583067316
  theta_k_off_deg: 2.4010760180860546
  trunk_pd:
    HAM: {K_per_rad: 2.573721090185263, D_s_per_rad: 0.18973214372022665, target_deg: 6}
    GLU: {K_per_rad: 1.2362009898784831, D_s_per_rad: 0.25294708185795356, target_deg: 6}
    HFL: {K_per_rad: 1.0036762383543485, D_s_per_rad: 0.257052949118531, target_deg: 3.4090165546219406}
  s: {VAS: 0.280495614906034, RF: 0.001723948682385634, GLU: 0.20192881252969305, HFL: 0.3711909165813655}
  d_SI: 9.290796868496184

swing:
  q: {SOL: 0.037172068481234916, TA: 0.021424205132426533, GAS: 0.0113836567209221, VAS: 0.037137794694556144, HAM: 0.03018079608912059, RF: 0.040123320829221404, GLU: 0.0035234524989596304, HFL: 0.06034912140851978}
  G_TA: 1.7139221454792188
  H_TA: 0.45679499547512115
  G_HAM: 0.37815181877687665
  G_GLU: 0.3031790537969724
  G_HFL: 0.2922914232351151
  H_HFL: 0.3002481022380737
  G_HAM_HFL: 4.964264635849124
  H_HAM: 1.0482008713248063
  k_Theta: 1.834517449232287
  sp_pd:
    VAS: {K_per_rad: 0.16848574810171893, D_s_per_rad: 0.044067714894455705, target_deg: 13.832368250010594}
    GLU: {K_per_rad: 1.1402494813343114, D_s_per_rad: 0.18694183870600004}
    HFL: {K_per_rad: 0.771171224354784, D_s_per_rad: 0.25054277872641334}
  theta_h0_deg: 35.49168778154834
  d_SP: -0.1770578311009489

balance:
  c_d_rad_per_m: 0.21295146910736207
  c_v_rad_s_per_m: -0.07980600254766858
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.011828883793843
  joints_deg: {ankle_l: 82.23273900773144, ankle_r: 91.91382284008078, hip_l: 178.51337398441865, hip_r: 133.1333633811034, knee_l: 174.3095748614874, knee_r: 169.85912654204068}
