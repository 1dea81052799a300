# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 3 (models/scenarios/humanoid3d_walk_1.25_stage3.yaml, stopped after 251 generations). Used by
# humanoid3d_walk_1.25_stage3.yaml, which adds the §4.4 servos at their optimized values. Provenance below.
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25_stage3.yaml"
  scenario_name: "humanoid3d_walk_1.25_stage3"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/humanoid3d_walk_1.25_reflex.yaml"
  seed: 3
  population_size: 16
  generation_found: 213
  generations_done: 251
  evaluations: 4016
  wall_time_s: 4083.677
  cost: 183.43469692493724
  terms:
    speed: 55.56023676452535
    fall: 64.00000000000006
    effort: 3.4737585144993552
    cot: 0
    upright: 0.48440621384584936
    head: 2.10069422921883
    heading: 47.853404095089275
    lateral: 9.962197107758554
  status: "fell"
  mean_speed_mps: 1.0104234176587206
  simulated_time_s: 9.68
  duration_s: 10
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.041961377093576155
    stance.p.TA: 0.00727907024093364
    stance.p.GAS: 0.03745133864063587
    stance.p.VAS: 0.09183683325849
    stance.p.HAM: 0.12484182489938978
    stance.p.GLU: 0.050604660754911504
    stance.p.HFL: 0.15730283780368337
    stance.G_SOL: 0.7684886816793199
    stance.G_TA: 1.1682925902264016
    stance.H_TA: 0.7759752999422926
    stance.G_SOL_TA: 0.40999024897879144
    stance.G_GAS: 1.427286915760697
    stance.G_VAS: 1.8104491451900815
    stance.k_theta: 2.110065236807092
    stance.theta_k_off_deg: 4.338526699380924
    stance.trunk_pd.HAM.K_per_rad: 2.538936987265434
    stance.trunk_pd.HAM.D_s_per_rad: 0.17931904882875244
    stance.trunk_pd.GLU.K_per_rad: 1.2929004403508604
    stance.trunk_pd.GLU.D_s_per_rad: 0.21554161801160532
    stance.trunk_pd.HFL.K_per_rad: 1.280659314730404
    stance.trunk_pd.HFL.D_s_per_rad: 0.23943377637463892
    stance.trunk_pd.HFL.target_deg: 3.639718218999302
    stance.s.GLU: 0.2512353734999433
    stance.s.HFL: 0.3963517866869136
    stance.d_SI: 9.37509225062921
    swing.q.TA: 0.042862735181434845
    swing.q.HFL: 0.05537366733884081
    swing.q.HAM: 0.0280847259856416
    swing.G_TA: 1.602101549492105
    swing.H_TA: 0.5468526455816735
    swing.G_HAM: 0.4522539667502118
    swing.G_GLU: 0.32881577155728947
    swing.G_HFL: 0.3170412478368376
    swing.H_HFL: 0.4089351978266398
    swing.G_HAM_HFL: 5.151284533560107
    swing.H_HAM: 0.9975169366472649
    swing.k_Theta: 1.5947260085394326
    swing.sp_pd.VAS.K_per_rad: 0.148894916037298
    swing.sp_pd.VAS.D_s_per_rad: 0.04436179261547857
    swing.sp_pd.VAS.target_deg: 8.542223203772636
    swing.sp_pd.GLU.K_per_rad: 1.2045374164776423
    swing.sp_pd.GLU.D_s_per_rad: 0.20538175715161838
    swing.sp_pd.HFL.K_per_rad: 0.8068038100290013
    swing.sp_pd.HFL.D_s_per_rad: 0.243039878926238
    swing.theta_h0_deg: 33.54700694921636
    swing.d_SP: -0.10363652067548529
    stance.p.RF: 0.014467269078381384
    stance.s.VAS: 0.30882284700970686
    stance.s.RF: 0.03438861740138818
    swing.q.SOL: 0.03127164671715391
    swing.q.GAS: 0.004321786336189015
    swing.q.VAS: 0.01681706834624792
    swing.q.RF: 0.04222440211794172
    swing.q.GLU: 0.001254555578587519
    balance.c_d_rad_per_m: 0.2594491945644611
    balance.c_v_rad_s_per_m: 0.01704322580847193
    initial_state.pelvis_vx_mps: 1.0099051305266156
    initial_state.joints_deg.hip_l: 181.68700110346418
    initial_state.joints_deg.knee_l: 172.72708583640036
    initial_state.joints_deg.ankle_l: 85.1218970270014
    initial_state.joints_deg.hip_r: 133.62349291837657
    initial_state.joints_deg.knee_r: 167.81703123061467
    initial_state.joints_deg.ankle_r: 93.0124328816526
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.31484267268122795
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.16987726136548753
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 800.1889465031389
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 864.0478735316672
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 383.26905969214545
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 348.50060704547263
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 126.96373673645586
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 42.035999304962445
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1312.8133768981086
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 642.7811435751071
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 269.5945725209706
    components.arms.alpha_arm: -0.3364226376860277
    components.arms.theta_de_deg: 1.1628479811895056

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.041961377093576155, TA: 0.00727907024093364, GAS: 0.03745133864063587, VAS: 0.09183683325849, HAM: 0.12484182489938978, RF: 0.014467269078381384, GLU: 0.050604660754911504, HFL: 0.15730283780368337}
  G_SOL: 0.7684886816793199
  G_TA: 1.1682925902264016
  H_TA: 0.7759752999422926
  G_SOL_TA: 0.40999024897879144
  G_GAS: 1.427286915760697
  G_VAS: 1.8104491451900815
  k_theta: 2.110065236807092
  theta_k_off_deg: 4.338526699380924
  trunk_pd:
    HAM: {K_per_rad: 2.538936987265434, D_s_per_rad: 0.17931904882875244, target_deg: 6}
    GLU: {K_per_rad: 1.2929004403508604, D_s_per_rad: 0.21554161801160532, target_deg: 6}
    HFL: {K_per_rad: 1.280659314730404, D_s_per_rad: 0.23943377637463892, target_deg: 3.639718218999302}
  s: {VAS: 0.30882284700970686, RF: 0.03438861740138818, GLU: 0.2512353734999433, HFL: 0.3963517866869136}
  d_SI: 9.37509225062921

swing:
  q: {SOL: 0.03127164671715391, TA: 0.042862735181434845, GAS: 0.004321786336189015, VAS: 0.01681706834624792, HAM: 0.0280847259856416, RF: 0.04222440211794172, GLU: 0.001254555578587519, HFL: 0.05537366733884081}
  G_TA: 1.602101549492105
  H_TA: 0.5468526455816735
  G_HAM: 0.4522539667502118
  G_GLU: 0.32881577155728947
  G_HFL: 0.3170412478368376
  H_HFL: 0.4089351978266398
  G_HAM_HFL: 5.151284533560107
  H_HAM: 0.9975169366472649
  k_Theta: 1.5947260085394326
  sp_pd:
    VAS: {K_per_rad: 0.148894916037298, D_s_per_rad: 0.04436179261547857, target_deg: 8.542223203772636}
    GLU: {K_per_rad: 1.2045374164776423, D_s_per_rad: 0.20538175715161838}
    HFL: {K_per_rad: 0.8068038100290013, D_s_per_rad: 0.243039878926238}
  theta_h0_deg: 33.54700694921636
  d_SP: -0.10363652067548529

balance:
  c_d_rad_per_m: 0.2594491945644611
  c_v_rad_s_per_m: 0.01704322580847193
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.0099051305266156
  joints_deg: {ankle_l: 85.1218970270014, ankle_r: 93.0124328816526, hip_l: 181.68700110346418, hip_r: 133.62349291837657, knee_l: 172.72708583640036, knee_r: 167.81703123061467}
