# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 4 (models/scenarios/humanoid3d_walk_1.25_stage4.yaml, 200 generations). Used by
# humanoid3d_walk_1.25_stage4.yaml, which adds the §4.4 servos at their optimized values. Provenance below.
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25_stage4.yaml"
  scenario_name: "humanoid3d_walk_1.25_stage4"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/humanoid3d_walk_1.25_stage3_reflex.yaml"
  seed: 4
  population_size: 16
  generation_found: 104
  generations_done: 200
  evaluations: 3200
  wall_time_s: 2848.959
  cost: 355.39228126526564
  terms:
    speed: 165.95254688109574
    fall: 14.000000000000057
    effort: 3.516140327025158
    cot: 0
    upright: 0.752923546587319
    head: 2.6521382532357087
    heading: 102.84840973027504
    lateral: 65.67012252704662
  status: "fell"
  mean_speed_mps: 0.9166027163454654
  simulated_time_s: 14.93
  duration_s: 15
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
    fixed_see: "fixed_step_s 0.0008333333333333334"
  free:
    stance.p.SOL: 0.04839613190579378
    stance.p.TA: 0.007560093037008361
    stance.p.GAS: 0.02959018063479582
    stance.p.VAS: 0.12336071296912263
    stance.p.HAM: 0.09621192967347672
    stance.p.GLU: 0.07700327982347781
    stance.p.HFL: 0.16628155564094801
    stance.G_SOL: 0.7449872282195401
    stance.G_TA: 1.2165717710583337
    stance.H_TA: 0.7747249079853147
    stance.G_SOL_TA: 0.40000549727944446
    stance.G_GAS: 1.2781414808824871
    stance.G_VAS: 1.8827456038592472
    stance.k_theta: 2.0470695543031487
    stance.theta_k_off_deg: 0.8800311353016324
    stance.trunk_pd.HAM.K_per_rad: 2.5554815179802635
    stance.trunk_pd.HAM.D_s_per_rad: 0.19686213994557444
    stance.trunk_pd.GLU.K_per_rad: 1.5150536750873898
    stance.trunk_pd.GLU.D_s_per_rad: 0.23069093739481317
    stance.trunk_pd.HFL.K_per_rad: 1.1170553800916008
    stance.trunk_pd.HFL.D_s_per_rad: 0.2547973846332321
    stance.trunk_pd.HFL.target_deg: 4.573263547241885
    stance.s.GLU: 0.208629292600513
    stance.s.HFL: 0.39738051131503355
    stance.d_SI: 9.31931718991244
    swing.q.TA: 0.03121492288541179
    swing.q.HFL: 0.06098280312039964
    swing.q.HAM: 0.030918342862044305
    swing.G_TA: 1.7010130683610745
    swing.H_TA: 0.5324981542897615
    swing.G_HAM: 0.4206453060764678
    swing.G_GLU: 0.29242443082377245
    swing.G_HFL: 0.32303695135172555
    swing.H_HFL: 0.3734664137751221
    swing.G_HAM_HFL: 5.2287730851116905
    swing.H_HAM: 0.9897779960001292
    swing.k_Theta: 1.6281862584842126
    swing.sp_pd.VAS.K_per_rad: 0.17826178888834973
    swing.sp_pd.VAS.D_s_per_rad: 0.04036389546344714
    swing.sp_pd.VAS.target_deg: 10.295950229687875
    swing.sp_pd.GLU.K_per_rad: 1.2691218469083678
    swing.sp_pd.GLU.D_s_per_rad: 0.20974585571376042
    swing.sp_pd.HFL.K_per_rad: 0.7784984229851527
    swing.sp_pd.HFL.D_s_per_rad: 0.25532702298628146
    swing.theta_h0_deg: 33.90856177567774
    swing.d_SP: -0.12032112313455767
    stance.p.RF: 0.022169816588585974
    stance.s.VAS: 0.28266274155894816
    stance.s.RF: 1.630762513298717e-05
    swing.q.SOL: 0.019220309361386217
    swing.q.GAS: 0.005144275059263042
    swing.q.VAS: 0.025355230339555113
    swing.q.RF: 0.039239241704418115
    swing.q.GLU: 0.00011341142934620887
    balance.c_d_rad_per_m: 0.20736234902678552
    balance.c_v_rad_s_per_m: -0.05652470462998125
    initial_state.pelvis_vx_mps: 0.9872924972428854
    initial_state.joints_deg.hip_l: 180.90439226305813
    initial_state.joints_deg.knee_l: 173.3039660319172
    initial_state.joints_deg.ankle_l: 84.0409145186397
    initial_state.joints_deg.hip_r: 132.40282334041353
    initial_state.joints_deg.knee_r: 170.9796863019052
    initial_state.joints_deg.ankle_r: 92.93786334528167
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.27930071567799086
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.23470402351246503
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 842.858407540872
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 904.1968448872925
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 416.5749088190191
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 334.75098270375446
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 135.6508012180665
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 43.58978731880531
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1202.3860410024865
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 608.883286049801
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 254.50429575319953
    components.arms.alpha_arm: -0.3422856923018559
    components.arms.theta_de_deg: 1.7243000815708174

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.04839613190579378, TA: 0.007560093037008361, GAS: 0.02959018063479582, VAS: 0.12336071296912263, HAM: 0.09621192967347672, RF: 0.022169816588585974, GLU: 0.07700327982347781, HFL: 0.16628155564094801}
  G_SOL: 0.7449872282195401
  G_TA: 1.2165717710583337
  H_TA: 0.7747249079853147
  G_SOL_TA: 0.40000549727944446
  G_GAS: 1.2781414808824871
  G_VAS: 1.8827456038592472
  k_theta: 2.0470695543031487
  theta_k_off_deg: 0.8800311353016324
  trunk_pd:
    HAM: {K_per_rad: 2.5554815179802635, D_s_per_rad: 0.19686213994557444, target_deg: 6}
    GLU: {K_per_rad: 1.5150536750873898, D_s_per_rad: 0.23069093739481317, target_deg: 6}
    HFL: {K_per_rad: 1.1170553800916008, D_s_per_rad: 0.2547973846332321, target_deg: 4.573263547241885}
  s: {VAS: 0.28266274155894816, RF: 1.630762513298717e-05, GLU: 0.208629292600513, HFL: 0.39738051131503355}
  d_SI: 9.31931718991244

swing:
  q: {SOL: 0.019220309361386217, TA: 0.03121492288541179, GAS: 0.005144275059263042, VAS: 0.025355230339555113, HAM: 0.030918342862044305, RF: 0.039239241704418115, GLU: 0.00011341142934620887, HFL: 0.06098280312039964}
  G_TA: 1.7010130683610745
  H_TA: 0.5324981542897615
  G_HAM: 0.4206453060764678
  G_GLU: 0.29242443082377245
  G_HFL: 0.32303695135172555
  H_HFL: 0.3734664137751221
  G_HAM_HFL: 5.2287730851116905
  H_HAM: 0.9897779960001292
  k_Theta: 1.6281862584842126
  sp_pd:
    VAS: {K_per_rad: 0.17826178888834973, D_s_per_rad: 0.04036389546344714, target_deg: 10.295950229687875}
    GLU: {K_per_rad: 1.2691218469083678, D_s_per_rad: 0.20974585571376042}
    HFL: {K_per_rad: 0.7784984229851527, D_s_per_rad: 0.25532702298628146}
  theta_h0_deg: 33.90856177567774
  d_SP: -0.12032112313455767

balance:
  c_d_rad_per_m: 0.20736234902678552
  c_v_rad_s_per_m: -0.05652470462998125
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 0.9872924972428854
  joints_deg: {ankle_l: 84.0409145186397, ankle_r: 92.93786334528167, hip_l: 180.90439226305813, hip_r: 132.40282334041353, knee_l: 173.3039660319172, knee_r: 170.9796863019052}
