#!/usr/bin/env python3
"""Independent numpy re-computation of the standard scores of a `bioloco validate` report.

For every row of REPORT/table.csv it reads the simulated curves REPORT/<result>_cycles.csv (written by the C++
with %.17g) and the human reference validation/data/<reference>.csv, recomputes

    score = mean_{i=0..99} |sim[i] - mean[i]| / max(sd[i], floor)        (Wang et al. 2012 §6.1)

for angles, offset-removed angles (sim - mean(sim - human) over 0..99) and moments (and, with --align in the
report, the circular shift minimizing the angle average and the shifted scores), and compares them with the
table. Exit status 1 if any |difference| > --tol (default 1e-9).

Usage: .venv/bin/python validation/score_crosscheck.py REPORT [--reference-dir validation/data] [--tol 1e-9]
"""
import argparse, csv, os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ANG = ["hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg"]
MOM = ["hip_extension_moment_Nm_per_kg", "knee_extension_moment_Nm_per_kg", "ankle_plantarflexion_moment_Nm_per_kg"]
JOINTS = ["hip", "knee", "ankle"]


def load(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    assert d.shape == (101,), (path, d.shape)
    return d


def score(sim, mean, sd, floor, shift=0, offset=0.0):
    s = np.roll(sim[:100], -shift)  # s[i] = sim[(i + shift) % 100]
    return float(np.mean(np.abs(s - offset - mean[:100]) / np.maximum(sd[:100], floor)))


def scores(sim, ref, stems, floor, shift=0, remove_offset=False):
    out = []
    for st in stems:
        s, m = np.roll(sim[st + "_mean"][:100], -shift), ref[st + "_mean"][:100]
        off = float(np.mean(s - m)) if remove_offset else 0.0
        out.append(score(sim[st + "_mean"], ref[st + "_mean"], ref[st + "_sd"], floor, shift, off))
    return out + [sum(out) / 3.0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("report")
    ap.add_argument("--reference-dir", default=os.path.join(HERE, "data"))
    ap.add_argument("--tol", type=float, default=1e-9)
    a = ap.parse_args()
    worst, n = 0.0, 0
    with open(os.path.join(a.report, "table.csv")) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        sim = load(os.path.join(a.report, r["result"] + "_cycles.csv"))
        ref = load(os.path.join(a.reference_dir, r["reference"] + ".csv"))
        fa, fm = float(r["angle_sd_floor_deg"]), float(r["moment_sd_floor_Nm_per_kg"])
        mine = {"angle": scores(sim, ref, ANG, fa), "angle_offset_removed": scores(sim, ref, ANG, fa, 0, True),
                "moment": scores(sim, ref, MOM, fm)}
        if "shift_pct" in r:
            best = min(range(100), key=lambda s: scores(sim, ref, ANG, fa, s)[3])
            assert best == int(r["shift_pct"]), (best, r["shift_pct"])
            mine["aligned_angle"] = scores(sim, ref, ANG, fa, best)
            mine["aligned_moment"] = scores(sim, ref, MOM, fm, best)
        for g, vals in mine.items():
            for j, v in zip(JOINTS + ["average"], vals):
                d = abs(v - float(r[f"{g}_{j}"]))
                worst, n = max(worst, d), n + 1
                if d > a.tol:
                    print(f"MISMATCH {r['result']} {g}_{j}: numpy {v!r} C++ {r[f'{g}_{j}']}")
        print(f"{r['result']} vs {r['reference']}: angles " +
              " ".join(f"{v:.4f}" for v in mine["angle"]) + " | moments " + " ".join(f"{v:.4f}" for v in mine["moment"]))
    print(f"{n} scores compared, max |numpy - C++| = {worst:.3g} (tol {a.tol:g}): {'OK' if worst <= a.tol else 'FAIL'}")
    sys.exit(0 if worst <= a.tol else 1)


if __name__ == "__main__":
    main()
