# Model: made and checked on the literal GH2010 model, now models/gh2010_walker_literal.yaml (it was called
# gh2010_walker.yaml until that name went to the non-stiff default model); simulate it there with --integrator see2.
# Optimized for 1.25 m/s from the literal GH2010 gains: bioloco optimize from models/controllers/gh2010_walk.yaml
# (which falls at 1.22 s). Command:
#   bioloco optimize models/scenarios/walk_1.25.yaml --out results/opt_walk_1.25 --threads 2
# seed 1, lambda 16, 57 free parameters, 10 s evaluations (see2 1e-3); stopped after 25 generations = 400
# evaluations, 23.1 min wall on 2 cores; best from generation 17 (272 evaluations): cost 1.888, 10 s at 1.241 m/s.
# Check: bioloco simulate models/gh2010_walker_literal.yaml --integrator see2 --controller models/controllers/walk_1.25_from_gh2010.yaml
#   --duration 20  ->  20 s without falling, 24.19 m at 1.209 m/s, 31 steps, CoT 3.66 J/(kg m).
# Convergence: docs/figures/opt_walk_1.25_from_gh2010_convergence.png; the provenance block is the optimizer's own.
# Best controller so far of bioloco optimize (written atomically each generation).
format: bioloco-controller/1
name: "gh2010_walk_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/walk_1.25.yaml"
  scenario_name: "walk_1.25"
  model: "models/gh2010_walker_literal.yaml"
  model_at_the_time: "models/gh2010_walker.yaml (the literal GH2010 model, renamed since)"
  initial_controller: "models/controllers/gh2010_walk.yaml"
  seed: 1
  population_size: 16
  generation_found: 17
  generations_done: 25
  evaluations: 400
  wall_time_s: 1383.339
  cost: 1.8883645326260996
  terms:
    speed: 0.08020550954849279
    fall: 0
    effort: 1.8081590230776068
    cot: 0
    upright: 0
    head: 0
  status: "ok"
  mean_speed_mps: 1.2410442471255347
  simulated_time_s: 10
  duration_s: 10
  integrator: "see2"
  accuracy: 0.001
  free:
    stance.p.SOL: 0.009256929847809726
    stance.p.TA: 0.0007876808606975764
    stance.p.GAS: 1.2649207949126662e-05
    stance.p.VAS: 0.1745275035575693
    stance.p.HAM: 0.014098997239481013
    stance.p.GLU: 0.1080357489541755
    stance.p.HFL: 0.07837018856870014
    stance.G_SOL: 1.053260204750511
    stance.G_TA: 0.8654889351030803
    stance.H_TA: 0.6251163901994415
    stance.G_SOL_TA: 0.21993069607673946
    stance.G_GAS: 1.1767860715287755
    stance.G_VAS: 1.0868784410476713
    stance.k_theta: 2.1650792849417555
    stance.theta_k_off_deg: 15.40955849079535
    stance.trunk_pd.HAM.K_per_rad: 1.5544005053047065
    stance.trunk_pd.HAM.D_s_per_rad: 0.22170290284813607
    stance.trunk_pd.GLU.K_per_rad: 1.9645754126368025
    stance.trunk_pd.GLU.D_s_per_rad: 0.20914311285898063
    stance.trunk_pd.HFL.K_per_rad: 1.1823071250305506
    stance.trunk_pd.HFL.D_s_per_rad: 0.16196260125848286
    stance.trunk_pd.HFL.target_deg: 7.72456537649119
    stance.s.GLU: 0.27995047378166565
    stance.s.HFL: 0.27691185717685873
    stance.s.VAS: 0.21673777137812947
    stance.s.RF: 0.10742852546264879
    stance.d_SI: 8.83443452915221
    swing.q.TA: 0.04149288627742827
    swing.q.HFL: 0.016216812039512977
    swing.q.HAM: 0.005995231685411035
    swing.G_TA: 1.063081345090038
    swing.H_TA: 0.41711478316576195
    swing.G_HAM: 0.3264787499440035
    swing.G_GLU: 0.457202247460752
    swing.G_HFL: 0.7174485484194639
    swing.H_HFL: 0.4672056587488887
    swing.G_HAM_HFL: 3.3342403182642815
    swing.H_HAM: 0.8149032654040755
    swing.k_Theta: 1.2473192022570323
    swing.sp_pd.VAS.K_per_rad: 0.1285806167815323
    swing.sp_pd.VAS.D_s_per_rad: 0.06173139631397692
    swing.sp_pd.VAS.target_deg: 3.1884005192887157
    swing.sp_pd.GLU.K_per_rad: 0.20439732175082198
    swing.sp_pd.GLU.D_s_per_rad: 0.008804139859629852
    swing.sp_pd.HFL.K_per_rad: 0.06874533104248329
    swing.sp_pd.HFL.D_s_per_rad: 0.040393176275097475
    swing.theta_h0_deg: 33.38059041476985
    swing.d_SP: -8.554270777823815
    balance.c_d_rad_per_m: 0.007930976626007563
    balance.c_v_rad_s_per_m: 0.13355712694740932
    initial_state.pelvis_vx_mps: 1.469962578523346
    initial_state.joints_deg.hip_l: 172.0548582186066
    initial_state.joints_deg.knee_l: 176.07924352542906
    initial_state.joints_deg.ankle_l: 83.25149122203328
    initial_state.joints_deg.hip_r: 143.83653224016714
    initial_state.joints_deg.knee_r: 181.48980281537274
    initial_state.joints_deg.ankle_r: 90.20573710384589

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.009256929847809726, TA: 0.0007876808606975764, GAS: 1.2649207949126662e-05, VAS: 0.1745275035575693, HAM: 0.014098997239481013, RF: 0.01, GLU: 0.1080357489541755, HFL: 0.07837018856870014}
  G_SOL: 1.053260204750511
  G_TA: 0.8654889351030803
  H_TA: 0.6251163901994415
  G_SOL_TA: 0.21993069607673946
  G_GAS: 1.1767860715287755
  G_VAS: 1.0868784410476713
  k_theta: 2.1650792849417555
  theta_k_off_deg: 15.40955849079535
  trunk_pd:
    HAM: {K_per_rad: 1.5544005053047065, D_s_per_rad: 0.22170290284813607, target_deg: 6}
    GLU: {K_per_rad: 1.9645754126368025, D_s_per_rad: 0.20914311285898063, target_deg: 6}
    HFL: {K_per_rad: 1.1823071250305506, D_s_per_rad: 0.16196260125848286, target_deg: 7.72456537649119}
  s: {VAS: 0.21673777137812947, RF: 0.10742852546264879, GLU: 0.27995047378166565, HFL: 0.27691185717685873}
  d_SI: 8.83443452915221

swing:
  q: {SOL: 0.01, TA: 0.04149288627742827, GAS: 0.01, VAS: 0.01, HAM: 0.005995231685411035, RF: 0.01, GLU: 0.01, HFL: 0.016216812039512977}
  G_TA: 1.063081345090038
  H_TA: 0.41711478316576195
  G_HAM: 0.3264787499440035
  G_GLU: 0.457202247460752
  G_HFL: 0.7174485484194639
  H_HFL: 0.4672056587488887
  G_HAM_HFL: 3.3342403182642815
  H_HAM: 0.8149032654040755
  k_Theta: 1.2473192022570323
  sp_pd:
    VAS: {K_per_rad: 0.1285806167815323, D_s_per_rad: 0.06173139631397692, target_deg: 3.1884005192887157}
    GLU: {K_per_rad: 0.20439732175082198, D_s_per_rad: 0.008804139859629852}
    HFL: {K_per_rad: 0.06874533104248329, D_s_per_rad: 0.040393176275097475}
  theta_h0_deg: 33.38059041476985
  d_SP: -8.554270777823815

balance:
  c_d_rad_per_m: 0.007930976626007563
  c_v_rad_s_per_m: 0.13355712694740932
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.469962578523346
  joints_deg: {ankle_l: 83.25149122203328, ankle_r: 90.20573710384589, hip_l: 172.0548582186066, hip_r: 143.83653224016714, knee_l: 176.07924352542906, knee_r: 181.48980281537274}
