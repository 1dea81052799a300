"""The shipped controllers for 1.0-1.75 m/s (Table 1's walking rows): speed, stride time and cost of transport.
Run from the repository root: PYTHONPATH=build/tools/python python3 tools/python/examples/speed_sweep.py [DURATION_S]"""
import os
import sys

import bioloco

duration = float(sys.argv[1] if len(sys.argv) > 1 else os.environ.get("BIOLOCO_EXAMPLE_DURATION", 10))
figure = os.path.join(os.environ.get("BIOLOCO_EXAMPLE_FIGURE_DIR", "."), "speed_sweep.png")
model = bioloco.Model("models/gh2010_walker.yaml")
rows = []
for target, name in ((1.0, "swalk_1.0"), (1.25, "walk_1.25_default"), (1.5, "fwalk_1.5"), (1.75, "vfwalk_1.75")):
    c = bioloco.Controller.load(f"models/controllers/{name}.yaml")
    s = bioloco.simulate(model, c, duration=duration, record_every=0).summary
    rows.append((target, name, s["status"], s["mean_speed_mps"], s["stride_time_s"], s["cost_of_transport_J_per_kg_m"]))
print(f"{'target':>6} {'controller':>18} {'status':>7} {'speed m/s':>9} {'stride s':>8} {'CoT J/(kg m)':>12}")
for r in rows:
    print(f"{r[0]:6.2f} {r[1]:>18} {r[2]:>7} {r[3]:9.3f} {r[4]:8.3f} {r[5]:12.2f}")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.plot([r[3] for r in rows], [r[5] for r in rows], "o-")
    plt.xlabel("speed (m/s)"), plt.ylabel("cost of transport (J/(kg m))")
    plt.savefig(figure, dpi=100), print("wrote", figure)
except ImportError:
    print("(matplotlib not importable: no figure)")
