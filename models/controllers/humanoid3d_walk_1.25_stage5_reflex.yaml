# The legs' reflex controller of the 3D humanoid's 1.25 m/s walk, stage 5 (models/scenarios/humanoid3d_walk_1.25_stage5.yaml:
# robust_cost mean over three fixed steps, 12 s evaluations; 150 generations, best from generation 149, 2400 evaluations,
# 5714 s wall on a shared machine, resumed from generation 59 on the optimized Simbody build; cost 285.17). Used by
# humanoid3d_walk_1.25_stage5.yaml, which adds the §4.4 servos at their optimized values. Provenance below.
format: bioloco-controller/1
name: "walk_1.25_default_optimized_optimized_optimized_optimized_optimized"
provenance:
  tool: "bioloco optimize"
  scenario: "models/scenarios/humanoid3d_walk_1.25_stage5.yaml"
  scenario_name: "humanoid3d_walk_1.25_stage5"
  model: "models/humanoid3d.yaml"
  initial_controller: "models/controllers/humanoid3d_walk_1.25_stage4_reflex.yaml"
  seed: 5
  population_size: 16
  generation_found: 149
  generations_done: 150
  evaluations: 2400
  wall_time_s: 5714.035
  cost: 285.17014344857733
  terms:
    speed: 77.3805618059309
    fall: 85.3333333333333
    effort: 3.4908766663623854
    cot: 0
    upright: 0.6648968743479653
    head: 2.6606420630439227
    heading: 64.50763236270798
    lateral: 51.132200342850915
  status: "fell"
  mean_speed_mps: 1.0188947217047994
  simulated_time_s: 11.573333333333332
  duration_s: 12
  integrator: "fixed_see"
  accuracy: 0.001
  fixed_step_s: 0.0008333333333333334
  robust_to:
    fixed_see: "fixed_step_s 0.000833333333333333"
    fixed_see: "fixed_step_s 0.000416666666666667"
    robust_cost: "mean"
  free:
    stance.p.SOL: 0.046265211118725225
    stance.p.TA: 0.009344664456166656
    stance.p.GAS: 0.009934207481355404
    stance.p.VAS: 0.1166277662373468
    stance.p.HAM: 0.10772630405856859
    stance.p.GLU: 0.07495423033677467
    stance.p.HFL: 0.1722144480017153
    stance.G_SOL: 0.7730870474172039
    stance.G_TA: 1.326294261968248
    stance.H_TA: 0.655163407677174
    stance.G_SOL_TA: 0.3883632014265338
    stance.G_GAS: 1.2280156504130704
    stance.G_VAS: 1.8936642595793847
    stance.k_theta: 2.129713719672082
    stance.theta_k_off_deg: 3.038518208216961
    stance.trunk_pd.HAM.K_per_rad: 2.6271951529774107
    stance.trunk_pd.HAM.D_s_per_rad: 0.1837827132422153
    stance.trunk_pd.GLU.K_per_rad: 1.344032068849268
    stance.trunk_pd.GLU.D_s_per_rad: 0.24037478705478746
    stance.trunk_pd.HFL.K_per_rad: 1.0155447220465312
    stance.trunk_pd.HFL.D_s_per_rad: 0.2579769131386614
    stance.trunk_pd.HFL.target_deg: 3.925750685195915
    stance.s.GLU: 0.1880801614407527
    stance.s.HFL: 0.39631493961434044
    stance.d_SI: 9.332351433764723
    swing.q.TA: 0.02206994905657557
    swing.q.HFL: 0.0615342590907626
    swing.q.HAM: 0.025542856052774895
    swing.G_TA: 1.780627953354424
    swing.H_TA: 0.469390841800015
    swing.G_HAM: 0.4058228200426241
    swing.G_GLU: 0.2976865526700567
    swing.G_HFL: 0.2911037942620948
    swing.H_HFL: 0.3133971972411731
    swing.G_HAM_HFL: 4.9456474560389125
    swing.H_HAM: 1.0163325519469912
    swing.k_Theta: 1.8167009958237275
    swing.sp_pd.VAS.K_per_rad: 0.20182118576416413
    swing.sp_pd.VAS.D_s_per_rad: 0.04408333767530877
    swing.sp_pd.VAS.target_deg: 13.370584419508162
    swing.sp_pd.GLU.K_per_rad: 1.1344690650200258
    swing.sp_pd.GLU.D_s_per_rad: 0.18886737556482477
    swing.sp_pd.HFL.K_per_rad: 0.7764638094814755
    swing.sp_pd.HFL.D_s_per_rad: 0.24336093176870086
    swing.theta_h0_deg: 35.070685603881365
    swing.d_SP: -0.1565311042276712
    stance.p.RF: 0.01693131330793743
    stance.s.VAS: 0.280039354480018
    stance.s.RF: 0.0028048623998848973
    swing.q.SOL: 0.02724421365699553
    swing.q.GAS: 4.233960077090759e-05
    swing.q.VAS: 0.032135212406117504
    swing.q.RF: 0.042314097286334784
    swing.q.GLU: 0.006442669884307608
    balance.c_d_rad_per_m: 0.23131114331237873
    balance.c_v_rad_s_per_m: -0.05452811753240632
    initial_state.pelvis_vx_mps: 1.0382468724842069
    initial_state.joints_deg.hip_l: 179.19606281036658
    initial_state.joints_deg.knee_l: 172.59363797434096
    initial_state.joints_deg.ankle_l: 82.77921786118814
    initial_state.joints_deg.hip_r: 133.0185829777619
    initial_state.joints_deg.knee_r: 171.15393252868847
    initial_state.joints_deg.ankle_r: 91.8384543375502
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_d_rad_per_m: 0.2532865666805032
    components.out_of_plane.servos.hip_adduction_r.swing_balance.c_v_rad_s_per_m: 0.23827372561865828
    components.out_of_plane.servos.hip_adduction_r.kp_Nm_per_rad: 694.6154584985608
    components.out_of_plane.servos.hip_adduction_r.stance.kp_Nm_per_rad: 859.2063982310423
    components.out_of_plane.servos.hip_rotation_r.kp_Nm_per_rad: 421.034188705321
    components.out_of_plane.servos.hip_rotation_r.stance.kp_Nm_per_rad: 351.3037848936423
    components.out_of_plane.servos.subtalar_r.stance.kp_Nm_per_rad: 132.18025451891643
    components.out_of_plane.servos.subtalar_r.kp_Nm_per_rad: 48.38253041929162
    components.out_of_plane.servos.lumbar_extension.kp_Nm_per_rad: 1273.71087248036
    components.out_of_plane.servos.lumbar_bending.kp_Nm_per_rad: 758.0199094319955
    components.out_of_plane.servos.lumbar_rotation.kp_Nm_per_rad: 236.63431873213247
    components.arms.alpha_arm: -0.306231728983321
    components.arms.theta_de_deg: 0.8147193222892555

sample_rate_Hz: 2400
delays_s:
  hip: 0.005
  knee: 0.01
  ankle: 0.02
  contact: 0.01

stance:
  p: {SOL: 0.046265211118725225, TA: 0.009344664456166656, GAS: 0.009934207481355404, VAS: 0.1166277662373468, HAM: 0.10772630405856859, RF: 0.01693131330793743, GLU: 0.07495423033677467, HFL: 0.1722144480017153}
  G_SOL: 0.7730870474172039
  G_TA: 1.326294261968248
  H_TA: 0.655163407677174
  G_SOL_TA: 0.3883632014265338
  G_GAS: 1.2280156504130704
  G_VAS: 1.8936642595793847
  k_theta: 2.129713719672082
  theta_k_off_deg: 3.038518208216961
  trunk_pd:
    HAM: {K_per_rad: 2.6271951529774107, D_s_per_rad: 0.1837827132422153, target_deg: 6}
    GLU: {K_per_rad: 1.344032068849268, D_s_per_rad: 0.24037478705478746, target_deg: 6}
    HFL: {K_per_rad: 1.0155447220465312, D_s_per_rad: 0.2579769131386614, target_deg: 3.9257506851959145}
  s: {VAS: 0.280039354480018, RF: 0.0028048623998848973, GLU: 0.1880801614407527, HFL: 0.39631493961434044}
  d_SI: 9.332351433764723

swing:
  q: {SOL: 0.02724421365699553, TA: 0.02206994905657557, GAS: 4.233960077090759e-05, VAS: 0.032135212406117504, HAM: 0.025542856052774895, RF: 0.042314097286334784, GLU: 0.006442669884307608, HFL: 0.0615342590907626}
  G_TA: 1.780627953354424
  H_TA: 0.469390841800015
  G_HAM: 0.4058228200426241
  G_GLU: 0.2976865526700567
  G_HFL: 0.2911037942620948
  H_HFL: 0.3133971972411731
  G_HAM_HFL: 4.9456474560389125
  H_HAM: 1.0163325519469912
  k_Theta: 1.8167009958237275
  sp_pd:
    VAS: {K_per_rad: 0.20182118576416413, D_s_per_rad: 0.04408333767530877, target_deg: 13.370584419508162}
    GLU: {K_per_rad: 1.1344690650200258, D_s_per_rad: 0.18886737556482477}
    HFL: {K_per_rad: 0.7764638094814755, D_s_per_rad: 0.24336093176870086}
  theta_h0_deg: 35.070685603881365
  d_SP: -0.1565311042276712

balance:
  c_d_rad_per_m: 0.23131114331237873
  c_v_rad_s_per_m: -0.05452811753240632
  hip_target_frame: local

options:
  sp_replaces: true

initial_state:
  pelvis_vx_mps: 1.0382468724842069
  joints_deg: {ankle_l: 82.77921786118814, ankle_r: 91.8384543375502, hip_l: 179.19606281036658, hip_r: 133.0185829777619, knee_l: 172.59363797434096, knee_r: 171.15393252868847}
