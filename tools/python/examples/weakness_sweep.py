"""SOL+GAS strength 100 % -> 10 % under the shipped controller: how far and how fast the walker goes.
Run from the repository root: PYTHONPATH=build/tools/python python3 tools/python/examples/weakness_sweep.py [DURATION_S]"""
import os
import sys

import bioloco

duration = float(sys.argv[1] if len(sys.argv) > 1 else os.environ.get("BIOLOCO_EXAMPLE_DURATION", 10))
figure = os.path.join(os.environ.get("BIOLOCO_EXAMPLE_FIGURE_DIR", "."), "weakness_sweep.png")
controller = bioloco.Controller.load("models/controllers/walk_1.25_default.yaml")
rows = []
for strength in (1.0, 0.8, 0.6, 0.4, 0.2, 0.1):
    model = bioloco.Model("models/gh2010_walker.yaml")
    for name in model.muscles:
        if name.startswith(("SOL_", "GAS_")):
            model.muscles[name].max_isometric_force_N *= strength
    s = bioloco.simulate(model, controller, duration=duration, record_every=0).summary
    rows.append((100 * strength, s["status"], s["simulated_time_s"], s["mean_speed_mps"], s["cost_of_transport_J_per_kg_m"]))
print(f"{'SOL+GAS %':>9} {'status':>8} {'time s':>7} {'speed m/s':>9} {'CoT J/(kg m)':>12}")
for r in rows:
    print(f"{r[0]:9.0f} {r[1]:>8} {r[2]:7.2f} {r[3]:9.3f} {r[4]:12.2f}")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.plot([r[0] for r in rows], [r[2] for r in rows], "o-")
    plt.xlabel("SOL+GAS strength (% of F0)"), plt.ylabel(f"time walked of {duration:g} s (s)")
    plt.savefig(figure, dpi=100), print("wrote", figure)
except ImportError:
    print("(matplotlib not importable: no figure)")
