# HAM weak, continuation stage 2 of 3 (Wang et al. 2012 §6): walking at 1.25 m/s on the default walker with HAM
# at 35 % of its F0, from stage 1 (weak_ham_0.5_1.25.yaml). Made by:
#   bioloco optimize models/scenarios/weak_ham_0.35_1.25.yaml --out DIR --threads 2
# seed 1, 40 generations (best from generation 32), 640 evaluations, 272 s wall; cost 2.81342, 1.250 m/s.
# It is the start of stage 3 (weak_ham_1.25.yaml: HAM at 25 %, the paper's).
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/weak_ham_0.35_1.25.yaml"
  scenario_name: "weak_ham_0.35_1.25"
  model: "models/gh2010_walker.yaml"
  initial_controller: "models/controllers/weak_ham_0.5_1.25.yaml"
  seed: 1
  population_size: 16
  generation_found: 32
  generations_done: 40
  evaluations: 640
  wall_time_s: 271.761
  cost: 2.813423834569717
  terms:
    speed: 3.185733156254021e-06
    fall: 0
    effort: 1.883445891217561
    cot: 0
    upright: 0.5423569054345397
    head: 0.38761785218446054
    heading: 0
    lateral: 0
  status: "ok"
  mean_speed_mps: 1.2499484754657448
  simulated_time_s: 12
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.000833333333333333
  strength:
    HAM: 0.35
  robust_to:
    fixed_see: "fixed_step_s 0.000416666666666667"
  free:
    stance.p.SOL: 0.005113610509174435
    stance.p.TA: 0.03366033689003921
    stance.p.GAS: 0.006802094874412709
    stance.p.VAS: 0.060469719597556204
    stance.p.HAM: 0.10322130203481253
    stance.p.GLU: 0.1201174857081062
    stance.p.HFL: 0.05241942107522851
    stance.G_SOL: 1.1219240305838316
    stance.G_TA: 1.0447077752144938
    stance.H_TA: 0.6618345402972886
    stance.G_SOL_TA: 0.47114815706778723
    stance.G_GAS: 1.1998252571601944
    stance.G_VAS: 1.1094167897324956
    stance.k_theta: 2.118257214149609
    stance.theta_k_off_deg: 3.777596983266151
    stance.trunk_pd.HAM.K_per_rad: 2.6279700439572067
    stance.trunk_pd.HAM.D_s_per_rad: 0.2639740869515596
    stance.trunk_pd.GLU.K_per_rad: 2.099505818424301
    stance.trunk_pd.GLU.D_s_per_rad: 0.25036043285454473
    stance.trunk_pd.HFL.K_per_rad: 1.7291767893882466
    stance.trunk_pd.HFL.D_s_per_rad: 0.23233418435324146
    stance.trunk_pd.HFL.target_deg: 2.6711937248091746
    stance.s.GLU: 0.27026494190856104
    stance.s.HFL: 0.3323709270066765
    stance.d_SI: 9.77414705748969
    swing.q.TA: 0.011239544343098633
    swing.q.HFL: 0.0032726208465114195
    swing.q.HAM: 0.03374037585160718
    swing.G_TA: 1.2128726264226404
    swing.H_TA: 0.670980566547872
    swing.G_HAM: 0.5078102089812995
    swing.G_GLU: 0.5140632872977524
    swing.G_HFL: 0.4798839649380574
    swing.H_HFL: 0.5854444631176525
    swing.G_HAM_HFL: 3.9763888794091673
    swing.H_HAM: 0.8749004782954233
    swing.k_Theta: 1.1329081576558524
    swing.sp_pd.VAS.K_per_rad: 0.17410879013417824
    swing.sp_pd.VAS.D_s_per_rad: 0.005658853690695963
    swing.sp_pd.VAS.target_deg: 4.221252913500793
    swing.sp_pd.GLU.K_per_rad: 1.1567589555812823
    swing.sp_pd.GLU.D_s_per_rad: 0.16868164823847787
    swing.sp_pd.HFL.K_per_rad: 1.1319715253488092
    swing.sp_pd.HFL.D_s_per_rad: 0.22361903959104412
    swing.theta_h0_deg: 27.0190876382903
    swing.d_SP: -0.0011402198875317682
    stance.p.RF: 0.022411582504929056
    stance.s.VAS: 0.26451187489898975
    stance.s.RF: 0.01095926805918387
    swing.q.SOL: 0.000750320389990667
    swing.q.GAS: 0.017639070714464952
    swing.q.VAS: 0.0038702927441800934
    swing.q.RF: 0.014692815176681202
    swing.q.GLU: 0.0007448870085393063
    balance.c_d_rad_per_m: 0.27634681185113497
    balance.c_v_rad_s_per_m: 0.052259429050439773
    initial_state.pelvis_vx_mps: 1.2127796681387333
    initial_state.joints_deg.hip_l: 178.5657807314077
    initial_state.joints_deg.knee_l: 175.9526610168966
    initial_state.joints_deg.ankle_l: 83.07075690186461
    initial_state.joints_deg.hip_r: 136.17424398041487
    initial_state.joints_deg.knee_r: 172.60551537773884
    initial_state.joints_deg.ankle_r: 80.43037821160314

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.005113610509174435, TA: 0.03366033689003921, GAS: 0.006802094874412709, VAS: 0.060469719597556204, HAM: 0.10322130203481253, RF: 0.022411582504929056, GLU: 0.1201174857081062, HFL: 0.05241942107522851}
  G_SOL: 1.1219240305838316
  G_TA: 1.0447077752144938
  H_TA: 0.6618345402972886
  G_SOL_TA: 0.47114815706778723
  G_GAS: 1.1998252571601944
  G_VAS: 1.1094167897324956
  k_theta: 2.118257214149609
  theta_k_off_deg: 3.7775969832661516
  trunk_pd:
    HAM: {K_per_rad: 2.6279700439572067, D_s_per_rad: 0.2639740869515596, target_deg: 6}
    GLU: {K_per_rad: 2.099505818424301, D_s_per_rad: 0.25036043285454473, target_deg: 6}
    HFL: {K_per_rad: 1.7291767893882466, D_s_per_rad: 0.23233418435324146, target_deg: 2.6711937248091746}
  s: {VAS: 0.26451187489898975, RF: 0.01095926805918387, GLU: 0.27026494190856104, HFL: 0.3323709270066765}
  d_SI: 9.77414705748969

swing:
  q: {SOL: 0.000750320389990667, TA: 0.011239544343098633, GAS: 0.017639070714464952, VAS: 0.0038702927441800934, HAM: 0.03374037585160718, RF: 0.014692815176681202, GLU: 0.0007448870085393063, HFL: 0.0032726208465114195}
  G_TA: 1.2128726264226404
  H_TA: 0.670980566547872
  G_HAM: 0.5078102089812995
  G_GLU: 0.5140632872977524
  G_HFL: 0.4798839649380574
  H_HFL: 0.5854444631176525
  G_HAM_HFL: 3.9763888794091673
  H_HAM: 0.8749004782954233
  k_Theta: 1.1329081576558524
  sp_pd:
    VAS: {K_per_rad: 0.17410879013417824, D_s_per_rad: 0.005658853690695963, target_deg: 4.221252913500793}
    GLU: {K_per_rad: 1.1567589555812823, D_s_per_rad: 0.16868164823847787}
    HFL: {K_per_rad: 1.1319715253488092, D_s_per_rad: 0.22361903959104412}
  theta_h0_deg: 27.0190876382903
  d_SP: -0.0011402198875317682

balance:
  c_d_rad_per_m: 0.27634681185113497
  c_v_rad_s_per_m: 0.052259429050439773
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.2127796681387333
  joints_deg: {ankle_l: 83.07075690186461, ankle_r: 80.43037821160314, hip_l: 178.5657807314077, hip_r: 136.17424398041487, knee_l: 175.9526610168966, knee_r: 172.60551537773884}
