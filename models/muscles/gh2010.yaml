# Geyer & Herr 2010 musculotendon set: the paper's 8 MTU types per leg (Wang et al. 2012, §3).
#
# Sources (Geyer & Herr 2010, IEEE TNSRE 18(3):263-273, and Geyer's hmodel Matlab/Simulink release):
#   - Element laws and constants: Geyer & Herr, IEEE TNSRE 18(3), 2010, as implemented in Geyer's Simulink
#     release (icoderaven/bio-opt hmodel/nms_model.mdl).
#   - Muscle parameters and attachments: hmodel/nms_model_MechInit.m (identical in three public copies).
#   - RF (not in GH2010): Song & Geyer (fluitr/Gait_simulation Model/nms_MechInit.m); the knee arm is kept at
#     the GH2010 constant-form 0.06 m (Song's r 0.06 -> 0.04 variable form is not used).
#   - Slow-twitch fractions: 0.5 for all (SCONE / OpenSim default; the paper's values are in its missing
#     supplement). Uchida 2016 lumped values, for reference: GLU .55 HFL .50 HAM .499 RF .387 VAS .484
#     GAS .546 SOL .759 TA .721.
#
# Angles are GH2010 inner angles in degrees: 180 = straight hip/knee, 90 = neutral ankle; a larger angle is
# hip/knee extension or ankle plantarflexion. "action" is the direction of the torque the MTU produces.
format: bioloco-muscle-set/1
name: gh2010
source: "Geyer H, Herr H (2010) IEEE TNSRE 18(3):263-273; RF from Song S, Geyer H (2015) J Physiol 593(16)"

options:
  fl_exponent: 3                  # GH2010; 4 is reported for the paper's supplement (unverified)
  pe_scaled_by_fv: true           # GH2010 mdl; the paper's text reads F_MTU = F_CE + F_PE (false)
  tendon_curve: gh2010_quadratic  # or thelen2003_exponential

curves:
  tendon_reference_strain: 0.04   # eps_ref: f_SE(eps_ref) = 1
  fl_width: 0.56                  # w
  fl_value_at_width: 0.05         # f_L(1 +- w) = 0.05, i.e. c = ln 0.05
  fv_curvature: 5.0               # K
  fv_eccentric_force: 1.5         # N
  fv_eccentric_shape: 7.56
  fv_inverse_extension_slope: 0.01
  fv_denominator_floor: 0.001     # bioloco regularization (see docs/muscle_model.md)

activation:
  time_constant_s: 0.01           # tau: da/dt = (u - a)/tau; paper a_{t+1} = 100 h (u_t - a_t) + a_t
  min_excitation: 0.01            # GH2010 stimulation clamp [0.01, 1]

metabolics:
  model: paper                    # paper | opensim_bhargava2004 | umberger2010 (see docs/muscle_model.md)

muscles:
  SOL:
    max_isometric_force_N: 4000
    optimal_fiber_length_m: 0.04
    tendon_slack_length_m: 0.26
    max_contraction_velocity_lopt_per_s: 6
    slow_twitch_fraction: 0.5
    joints:
      - {joint: ankle, action: plantarflexion, moment_arm_m: 0.05, phi_max_deg: 110, phi_ref_deg: 80, rho: 0.5}
  TA:
    max_isometric_force_N: 800
    optimal_fiber_length_m: 0.06
    tendon_slack_length_m: 0.24
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: ankle, action: dorsiflexion, moment_arm_m: 0.04, phi_max_deg: 80, phi_ref_deg: 110, rho: 0.7}
  GAS:
    max_isometric_force_N: 1500
    optimal_fiber_length_m: 0.05
    tendon_slack_length_m: 0.40
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: ankle, action: plantarflexion, moment_arm_m: 0.05, phi_max_deg: 110, phi_ref_deg: 80, rho: 0.7}
      - {joint: knee, action: flexion, moment_arm_m: 0.05, phi_max_deg: 140, phi_ref_deg: 165, rho: 0.7}
  VAS:
    max_isometric_force_N: 6000
    optimal_fiber_length_m: 0.08
    tendon_slack_length_m: 0.23
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: knee, action: extension, moment_arm_m: 0.06, phi_max_deg: 165, phi_ref_deg: 125, rho: 0.7}
  HAM:
    max_isometric_force_N: 3000
    optimal_fiber_length_m: 0.10
    tendon_slack_length_m: 0.31
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: hip, action: extension, moment_arm_m: 0.08, phi_ref_deg: 155, rho: 0.7}
      - {joint: knee, action: flexion, moment_arm_m: 0.05, phi_max_deg: 180, phi_ref_deg: 180, rho: 0.7}
  GLU:
    max_isometric_force_N: 1500
    optimal_fiber_length_m: 0.11
    tendon_slack_length_m: 0.13
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: hip, action: extension, moment_arm_m: 0.10, phi_ref_deg: 150, rho: 0.5}
  HFL:
    max_isometric_force_N: 2000
    optimal_fiber_length_m: 0.11
    tendon_slack_length_m: 0.10
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: hip, action: flexion, moment_arm_m: 0.10, phi_ref_deg: 180, rho: 0.5}
  RF:
    max_isometric_force_N: 1200
    optimal_fiber_length_m: 0.08
    tendon_slack_length_m: 0.35
    max_contraction_velocity_lopt_per_s: 12
    slow_twitch_fraction: 0.5
    joints:
      - {joint: hip, action: flexion, moment_arm_m: 0.08, phi_ref_deg: 170, rho: 0.3}
      - {joint: knee, action: extension, moment_arm_m: 0.06, phi_max_deg: 165, phi_ref_deg: 125, rho: 0.5}
