#!/usr/bin/env python3
"""Plots an optimization's convergence (best-so-far, generation best and median cost vs generation) from the
generations.csv that `bioloco optimize` writes. The cost is −R (the paper's return, negated; lower is better).

Usage: python3 tools/plot_convergence.py RUN_DIR --out FIGURE.png   (needs matplotlib)
"""
import argparse, csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--out", required=True)
a = ap.parse_args()
rows = list(csv.DictReader(open(os.path.join(a.run, "generations.csv"))))
g = [int(r["generation"]) for r in rows]
fig, ax = plt.subplots(1, 2, figsize=(11, 4))
ax[0].plot(g, [float(r["best_cost"]) for r in rows], label="best so far")
ax[0].plot(g, [float(r["generation_best"]) for r in rows], ".", label="generation best")
ax[0].set_xlabel("generation"); ax[0].set_ylabel("cost = -R"); ax[0].legend(); ax[0].grid(alpha=0.3)
ax[0].set_title("best")
ax[1].semilogy(g, [float(r["generation_median"]) for r in rows], label="generation median")
ax[1].semilogy(g, [float(r["sigma"]) for r in rows], label="CMA-ES sigma")
ax[1].set_xlabel("generation"); ax[1].legend(); ax[1].grid(alpha=0.3); ax[1].set_title("median cost and step size")
fig.suptitle(f"bioloco optimize: {os.path.basename(os.path.normpath(a.run))} ({rows[-1]['evaluations']} evaluations, "
             f"{float(rows[-1]['wall_time_s']) / 60:.0f} min)")
fig.tight_layout()
fig.savefig(a.out, dpi=90)
print(f"wrote {a.out}: {len(rows)} generations, best {rows[-1]['best_cost']}")
