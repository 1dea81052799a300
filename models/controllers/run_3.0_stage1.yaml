# Running at 3.0 m/s, stage 1 of 2 (Wang et al. 2012 section 6): the default GH2010 walker from vfwalk_1.75 with the
# paper's running initialization (G_GAS, G_SOL doubled, 3.05 m/s, swing initiation on at d_SI 0.25), 3 s evaluations.
# Made by:
#   bioloco optimize models/scenarios/run_3.0_stage1.yaml --out DIR --threads 1   (optimized Simbody build)
# seed 30, 200 generations (best from generation 198), 3200 evaluations, 787 s wall (shared machine); cost 297.2:
# 2.19 m/s over 2.9 s with flight phases (a bounding run), then it falls. The start of stage 2
# (models/scenarios/run_3.0.yaml, 10 s evaluations); not a running controller yet.
format: bioloco-controller/1
name: "vfwalk_1.75_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/run_3.0_stage1.yaml"
  scenario_name: "run_3.0_stage1"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/vfwalk_1.75.yaml"
  seed: 30
  population_size: 16
  generation_found: 198
  generations_done: 200
  evaluations: 3200
  wall_time_s: 786.722
  cost: 297.18904708744293
  terms:
    speed: 190.41233409795495
    fall: 100.00000000000009
    effort: 5.173328455119612
    cot: 0
    upright: 0.9460682488953185
    head: 0.6573162854729899
    heading: 0
    lateral: 0
  status: "fell"
  mean_speed_mps: 2.1896949614434145
  simulated_time_s: 2.9
  duration_s: 3
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.03955757307343989
    stance.p.TA: 0.017930809618681088
    stance.p.GAS: 0.003493435179997508
    stance.p.VAS: 0.16691783872694815
    stance.p.HAM: 0.03419288784234326
    stance.p.GLU: 0.05705155649391715
    stance.p.HFL: 0.08957698611162704
    stance.G_SOL: 3.349733548045074
    stance.G_TA: 0.7041209899512879
    stance.H_TA: 0.6546193199441175
    stance.G_SOL_TA: 0.47642760540120144
    stance.G_GAS: 2.1827862006354684
    stance.G_VAS: 1.1348750775868606
    stance.k_theta: 1.6371799604275024
    stance.theta_k_off_deg: 1.6692102892887037
    stance.trunk_pd.HAM.K_per_rad: 2.1938061695383424
    stance.trunk_pd.HAM.D_s_per_rad: 0.24079694353554493
    stance.trunk_pd.GLU.K_per_rad: 2.2139339918061243
    stance.trunk_pd.GLU.D_s_per_rad: 0.2633580659475723
    stance.trunk_pd.HFL.K_per_rad: 1.9051609429787377
    stance.trunk_pd.HFL.D_s_per_rad: 0.22342948993456307
    stance.trunk_pd.HFL.target_deg: 1.65667261294189
    stance.s.GLU: 0.2069398350483321
    stance.s.HFL: 0.33204211904162223
    stance.d_SI: 0.4637753396180113
    swing.q.TA: 0.043562278596684205
    swing.q.HFL: 0.011682932898011048
    swing.q.HAM: 0.018592150805892098
    swing.G_TA: 0.9841911086061947
    swing.H_TA: 0.5019266166817625
    swing.G_HAM: 0.425208526008904
    swing.G_GLU: 0.3813199766870171
    swing.G_HFL: 0.7298148207310589
    swing.H_HFL: 0.33711307727183776
    swing.G_HAM_HFL: 3.987416827864983
    swing.H_HAM: 0.9095996426933928
    swing.k_Theta: 1.2808965748679197
    swing.sp_pd.VAS.K_per_rad: 0.6078019409058563
    swing.sp_pd.VAS.D_s_per_rad: 0.00034070304378249275
    swing.sp_pd.VAS.target_deg: 8.982097651925773
    swing.sp_pd.GLU.K_per_rad: 0.582518066753052
    swing.sp_pd.GLU.D_s_per_rad: 0.0911044895075825
    swing.sp_pd.HFL.K_per_rad: 1.176891810506252
    swing.sp_pd.HFL.D_s_per_rad: 0.1444450198788456
    swing.theta_h0_deg: 13.124861483410802
    swing.d_SP: 0.22609258472319158
    stance.p.RF: 0.047468236314211355
    stance.s.VAS: 0.20821434990977067
    stance.s.RF: 0.11533471406707727
    swing.q.SOL: 0.005287184125119818
    swing.q.GAS: 0.0614146228630981
    swing.q.VAS: 0.02432920662663406
    swing.q.RF: 0.09155756976912602
    swing.q.GLU: 0.006103091477014502
    balance.c_d_rad_per_m: 0.35454923872780464
    balance.c_v_rad_s_per_m: 0.19112811648863026
    initial_state.pelvis_vx_mps: 2.5223036679075004
    initial_state.joints_deg.hip_l: 177.38013195334946
    initial_state.joints_deg.knee_l: 173.02069630299687
    initial_state.joints_deg.ankle_l: 81.08782853289978
    initial_state.joints_deg.hip_r: 136.75192967590488
    initial_state.joints_deg.knee_r: 170.7596304822787
    initial_state.joints_deg.ankle_r: 82.01795608011952

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.03955757307343989, TA: 0.017930809618681088, GAS: 0.003493435179997508, VAS: 0.16691783872694815, HAM: 0.03419288784234326, RF: 0.047468236314211355, GLU: 0.05705155649391715, HFL: 0.08957698611162704}
  G_SOL: 3.349733548045074
  G_TA: 0.7041209899512879
  H_TA: 0.6546193199441175
  G_SOL_TA: 0.47642760540120144
  G_GAS: 2.1827862006354684
  G_VAS: 1.1348750775868606
  k_theta: 1.6371799604275024
  theta_k_off_deg: 1.6692102892887037
  trunk_pd:
    HAM: {K_per_rad: 2.1938061695383424, D_s_per_rad: 0.24079694353554493, target_deg: 6}
    GLU: {K_per_rad: 2.2139339918061243, D_s_per_rad: 0.2633580659475723, target_deg: 6}
    HFL: {K_per_rad: 1.9051609429787377, D_s_per_rad: 0.22342948993456307, target_deg: 1.65667261294189}
  s: {VAS: 0.20821434990977067, RF: 0.11533471406707727, GLU: 0.2069398350483321, HFL: 0.33204211904162223}
  d_SI: 0.4637753396180113

swing:
  q: {SOL: 0.005287184125119818, TA: 0.043562278596684205, GAS: 0.0614146228630981, VAS: 0.02432920662663406, HAM: 0.018592150805892098, RF: 0.09155756976912602, GLU: 0.006103091477014502, HFL: 0.011682932898011048}
  G_TA: 0.9841911086061947
  H_TA: 0.5019266166817625
  G_HAM: 0.425208526008904
  G_GLU: 0.3813199766870171
  G_HFL: 0.7298148207310589
  H_HFL: 0.33711307727183776
  G_HAM_HFL: 3.987416827864983
  H_HAM: 0.9095996426933928
  k_Theta: 1.2808965748679197
  sp_pd:
    VAS: {K_per_rad: 0.6078019409058563, D_s_per_rad: 0.00034070304378249275, target_deg: 8.982097651925773}
    GLU: {K_per_rad: 0.582518066753052, D_s_per_rad: 0.0911044895075825}
    HFL: {K_per_rad: 1.176891810506252, D_s_per_rad: 0.1444450198788456}
  theta_h0_deg: 13.124861483410802
  d_SP: 0.22609258472319158

balance:
  c_d_rad_per_m: 0.35454923872780464
  c_v_rad_s_per_m: 0.19112811648863026
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 2.5223036679075004
  joints_deg: {ankle_l: 81.08782853289978, ankle_r: 82.01795608011952, hip_l: 177.38013195334946, hip_r: 136.75192967590488, knee_l: 173.02069630299687, knee_r: 170.7596304822787}
