# The 3D humanoid's walking controller at 1.25 m/s (Wang et al. 2012 §4, §4.4), as far as the optimization has
# come: the legs' reflex controller from stage 1 (humanoid3d_walk_1.25_stage1.yaml) with the §4.4 out-of-plane,
# upper-body and arm control (humanoid3d_walk_posture.yaml). It does NOT walk yet: with bioloco simulate's default
# integrator it falls at 2.14 s after 1.74 m (docs/walker3d.md, "Optimizing the walk").
# Run: bioloco simulate models/humanoid3d.yaml --controller models/controllers/humanoid3d_walk_1.25.yaml --duration 5 --out DIR
format: bioloco-composition/1
name: humanoid3d_walk_1.25
components:
  - {type: reflex, file: humanoid3d_walk_1.25_stage1.yaml}
  - {type: include, file: humanoid3d_walk_posture.yaml}
initial_state:
  pelvis_vx_mps: 1.1381061323570063
  joints_deg: {ankle_l: 81.73586329663242, ankle_r: 90.65519974725929, hip_l: 184.2727897307288, hip_r: 132.0916762539725, knee_l: 171.838136360081, knee_r: 167.74120922308208}
