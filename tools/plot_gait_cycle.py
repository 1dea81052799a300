#!/usr/bin/env python3
"""Plots the mean gait cycle of a `bioloco simulate` result (docs figure; the validation reports of bioloco
itself are made by the C++ build).

Cycles run from one right touchdown (phase_r entering stance) to the next, after a transient; each is resampled
to 101 points (0-100 % of the cycle) and the mean +- 1 SD across cycles is drawn for the right hip, knee and ankle
angles (flexion / dorsiflexion +), their muscle torques per body mass (extension / plantarflexion +), the
vertical ground reaction force (body weights) and the activations of the eight right-leg MTUs.

Usage: python3 tools/plot_gait_cycle.py RESULT_DIR --out FIGURE.png [--skip 5] [--mass 80]
Needs numpy and matplotlib (e.g. python3 -m venv .venv && .venv/bin/pip install numpy matplotlib).
"""
import argparse, csv, os
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("result")
ap.add_argument("--out", required=True)
ap.add_argument("--skip", type=float, default=5.0, help="transient to skip (s)")
ap.add_argument("--mass", type=float, default=80.0, help="body mass (kg) for N m/kg")
a = ap.parse_args()

rows = list(csv.DictReader(open(os.path.join(a.result, "timeseries.csv"))))
cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
t = cols["time_s"]
# Touch-downs: phase_r entering stance (0/1 after 2/3). The reference definition of bioloco's heel strikes is the
# C++ function heelStrikesFromPhase (and heelStrikesFromGrf for the vertical GRF) in
# plugin/bioloco/simulation/HeelStrikes.h, which the validation report and the renderer use.
stance = np.isin(cols["phase_r"], (0, 1))
strikes = [i for i in range(1, len(t)) if stance[i] and not stance[i - 1] and t[i] >= a.skip]
cycles = list(zip(strikes[:-1], strikes[1:]))
x = np.linspace(0, 100, 101)

def cycle_stats(values):
    curves = [np.interp(x, np.linspace(0, 100, j - i + 1), values[i:j + 1]) for i, j in cycles]
    c = np.array(curves)
    return c.mean(0), c.std(0)

panels = [
    ("hip_flexion_r_deg", "hip flexion (deg)", 1.0),
    ("knee_flexion_r_deg", "knee flexion (deg)", 1.0),
    ("ankle_dorsiflexion_r_deg", "ankle dorsiflexion (deg)", 1.0),
    ("hip_r_muscle_torque_Nm", "hip extension moment (N m/kg)", 1.0 / a.mass),
    ("knee_r_muscle_torque_Nm", "knee extension moment (N m/kg)", 1.0 / a.mass),
    ("ankle_r_muscle_torque_Nm", "ankle plantarflexion moment (N m/kg)", 1.0 / a.mass),
]
fig, axes = plt.subplots(3, 3, figsize=(13, 10))
for ax, (key, label, scale) in zip(axes.flat, panels):
    m, s = cycle_stats(cols[key] * scale)
    ax.fill_between(x, m - s, m + s, alpha=0.3)
    ax.plot(x, m)
    ax.set_title(label)
    ax.set_xlabel("% gait cycle (right touchdown to touchdown)")
    ax.grid(alpha=0.3)
ax = axes.flat[6]
m, s = cycle_stats(cols["grf_r_y_N"] / (a.mass * 9.81))
ax.fill_between(x, m - s, m + s, alpha=0.3)
ax.plot(x, m)
ax.set_title("vertical GRF, right foot (body weights)")
ax.set_xlabel("% gait cycle")
ax.grid(alpha=0.3)
ax = axes.flat[7]
for name in ("GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"):
    m, _ = cycle_stats(cols[f"{name}_r_a"])
    ax.plot(x, m, label=name)
ax.set_title("activations, right leg")
ax.set_xlabel("% gait cycle")
ax.legend(ncol=2, fontsize=8)
ax.grid(alpha=0.3)
ax = axes.flat[8]
ax.axis("off")
speed = (cols["com_x_m"][-1] - cols["com_x_m"][0]) / (t[-1] - t[0])
stride = np.mean([t[j] - t[i] for i, j in cycles])
ax.text(0, 0.9, f"{os.path.basename(os.path.normpath(a.result))}\n{len(cycles)} cycles after {a.skip:g} s\n"
        f"mean speed {speed:.3f} m/s\nstride time {stride:.3f} s\nstride length {speed * stride:.3f} m",
        va="top", fontsize=11)
fig.suptitle("GH2010 planar walker, mean +- 1 SD over cycles (bioloco simulate)")
fig.tight_layout()
fig.savefig(a.out, dpi=90)
print(f"wrote {a.out}: {len(cycles)} cycles, speed {speed:.3f} m/s, stride {stride:.3f} s")
