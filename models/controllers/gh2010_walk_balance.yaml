# Model: made and checked on the literal GH2010 model, now models/gh2010_walker_literal.yaml (it was called
# gh2010_walker.yaml until that name went to the non-stiff default model); simulate it there with --integrator see2.
# A walking controller for the GH2010 planar walker: Geyer & Herr 2010 reflex gains under the paper's control
# laws (Wang et al. 2012, §4.1-4.3), hand-tuned in three places so that it walks (see provenance below).
#
# Source: Geyer's release (icoderaven/bio-opt hmodel/nms_model_ControlInit.m), as tabulated in
# Geyer & Herr 2010 Table I and that release (the "Geyer code" values),
# mapped onto the parameters of Wang et al. 2012 §4.2-4.3. Differences from GH2010 itself, all from the paper's text:
# no load scaling of the hip PD laws (the lead leg owns the upper body instead), no 0.7 factor on GLU, no
# contralateral-load VAS inhibition; RF is new (pre-stimulation only). GH2010 has no d_SI (swing initiation
# only at double stance) and no stance preparation: d_SI = 10 and d_SP = -10 switch those conditions off.
format: bioloco-controller/1
name: gh2010_walk_balance
source: "Geyer H, Herr H (2010) IEEE TNSRE 18(3):263-273, Geyer nms_model_ControlInit.m"

sample_rate_Hz: 2400           # delay lines and phase machine (the paper's control rate)
delays_s:                      # paper §4.1, after GH2010
  hip: 0.005                   # GLU, HFL, HAM, RF, trunk angle
  knee: 0.010                  # VAS, knee angle
  ankle: 0.020                 # SOL, GAS, TA
  contact: 0.010               # ground contact

stance:
  p: {SOL: 0.01, TA: 0.01, GAS: 0.01, VAS: 0.08, HAM: 0.05, RF: 0.01, GLU: 0.05, HFL: 0.05}
  G_SOL: 1.2                   # SOL positive force feedback
  G_TA: 1.1                    # TA length feedback ...
  H_TA: 0.72                   # ... above l_CE/l_opt = 0.72 (1 - 0.5 w)
  G_SOL_TA: 0.4                # SOL force inhibition of TA
  G_GAS: 1.1
  G_VAS: 1.2
  k_theta: 2.0                 # per rad: VAS inhibition when the knee extends past theta_k_off
  theta_k_off_deg: 10          # knee flexion (GH2010: 170 deg inner angle)
  trunk_pd:                    # upper-body orientation (forward lean +), GH2010 kp 1/30deg, kd 0.2 s, 6 deg
    HAM: {K_per_rad: 1.91, D_s_per_rad: 0.2, target_deg: 6}
    GLU: {K_per_rad: 1.91, D_s_per_rad: 0.2, target_deg: 6}
    HFL: {K_per_rad: 1.91, D_s_per_rad: 0.2, target_deg: 6}
  s: {VAS: 0.3, RF: 0.0, GLU: 0.25, HFL: 0.25}   # swing initiation (GH2010 delta S = 0.25); s_VAS stands in for
                               # GH2010's contralateral-load VAS inhibition (k_bw = 1 per HAT weight)
  d_SI: 10.0                   # off: swing initiation at double stance only, as GH2010

swing:
  q: {SOL: 0.01, TA: 0.01, GAS: 0.01, VAS: 0.01, HAM: 0.01, RF: 0.01, GLU: 0.01, HFL: 0.01}
  G_TA: 1.1
  H_TA: 0.72
  G_HAM: 0.65                  # HAM force feedback (late swing)
  G_GLU: 0.5                   # GLU force feedback
  G_HFL: 0.5                   # HFL length feedback ...
  H_HFL: 0.65                  # ... above 0.65
  G_HAM_HFL: 4.0               # HAM length suppresses HFL ...
  H_HAM: 0.85                  # ... above 0.85
  k_Theta: 1.146               # per rad of (Theta at lift-off - Theta_d): 2 %/deg
  sp_pd:                       # stance preparation (the paper's addition to GH2010)
    VAS: {K_per_rad: 0.0, D_s_per_rad: 0.0, target_deg: 5}   # knee PD off
    GLU: {K_per_rad: 1.0, D_s_per_rad: 0.2}   # hip PD toward theta_h (SIMBICON target)
    HFL: {K_per_rad: 1.0, D_s_per_rad: 0.2}
  theta_h0_deg: 25
  d_SP: -0.1                   # stance preparation once the ankle is 0.1 leg lengths ahead of the COM

balance:                       # SIMBICON hip target theta_h = theta_h0 + c_d d + c_v v (used in stance prep.)
  c_d_rad_per_m: 0.3           # 0.3 rad more swing-hip flexion per m of COM ahead of the stance ankle
  c_v_rad_s_per_m: 0.0
  hip_target_frame: local

provenance:
  method: "hand-tuned from models/controllers/gh2010_walk.yaml (the literal GH2010 gains fall after 1.2 s)"
  changes: "s_VAS 0 -> 0.3; stance preparation on (d_SP -10 -> -0.1, sp_pd GLU/HFL K 1/rad, D 0.2 s/rad); c_d 0 -> 0.3"
  search: "s_VAS in {0, 0.3, 0.6, 1.0}, then sp K in {1, 3} x c_v in {0, 0.3}; the first setting that did not fall"
  result: "25 s simulated without falling: 34.87 m at 1.395 m/s, 41 steps, CoT 3.38 J/(kg m) (see2, accuracy 1e-3)"
  command: "bioloco simulate models/gh2010_walker_literal.yaml --controller models/controllers/gh2010_walk_balance.yaml --duration 25 --integrator see2 --out results/walk"
  date: "2026-12-14"

options:
  sp_replaces: true            # stance-preparation laws replace the swing GLU/HFL/VAS laws (paper's equations)

initial_state:                 # GH2010: v_x0 = 1.3 m/s; left (stance) ankle/knee/hip 85/175/175 deg inner
  pelvis_vx_mps: 1.3           # angles, right (swing) 90/175/140 deg
  joints_deg: {hip_l: 175, knee_l: 175, ankle_l: 85, hip_r: 140, knee_r: 175, ankle_r: 90}
