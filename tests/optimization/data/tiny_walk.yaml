# A tiny optimization scenario for tests: 0.3 s evaluations, 4 samples, 4 free parameters.
format: bioloco-scenario/1
name: tiny_walk
model: ../../../models/gh2010_walker.yaml
controller: ../../../models/controllers/gh2010_walk_balance.yaml
simulation:
  duration_s: 0.3
  integrator: see2
  accuracy: 1.0e-3
objective:
  target_speed_mps: 1.25
  w_speed: 100
  w_fall: 200
  w_effort: paper
  w_M: 100
  w_L: 0.5
  w_cot: 0
  failure_cost: 1.0e+6
cmaes:
  population_size: 4
  max_generations: 2
  seed: 7
  sigma: 0.5
  bounds: piecewise_quadratic
free:
  - {name: stance.G_SOL, step: 0.1, upper: 5}
  - {name: stance.G_VAS, step: 0.1, upper: 5}
  - {name: swing.G_HFL, step: 0.05, upper: 3}
  - {name: initial_state.pelvis_vx_mps, step: 0.05, lower: 0.5, upper: 2.5}
