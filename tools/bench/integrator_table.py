#!/usr/bin/env python3
"""Integrator x accuracy table for the walker (docs/benchmarks.md).

For each integrator setting, simulates the shipped walker and controller for --duration seconds, and reports the
real-time factor (runs that record nothing), steps, realizations, and the deviation of the gait from a tight-accuracy reference run
(RungeKuttaMerson, accuracy --reference-accuracy, default 1e-6): the largest difference of any clinical hip/knee/ankle angle over the first
0.3 s (before the first touchdown's contact-mode switches) and over the whole run (deg), and the mean speed.

Usage: python3 tools/bench/integrator_table.py [--model M] [--controller C] [--duration 1.0] [--out DIR]
       [--reference-accuracy 1e-6] [--repeats 1]  (repeats: the real-time factor is the median of that many runs)
"""
import argparse, csv, os, subprocess, sys

ANGLES = [f"{j}{s}_deg" for s in ("_r", "_l") for j in ("hip_flexion", "knee_flexion", "ankle_dorsiflexion")]

def run(bioloco, model, controller, duration, out, integ, acc=None, step=None, record="0.005"):
    args = [bioloco, "simulate", model, "--controller", controller, "--duration", str(duration),
            "--integrator", integ, "--out", out, "--record-interval", record, "--no-stop-on-fall"]
    if acc is not None: args += ["--accuracy", str(acc)]
    if step is not None: args += ["--fixed-step", str(step)]
    rc = subprocess.run(args, capture_output=True, text=True).returncode
    summary = {}
    for line in open(os.path.join(out, "summary.yaml")):
        if ":" in line and not line.startswith("#"):
            k, v = line.split(":", 1)
            summary[k.strip()] = v.strip()
    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv")))) if os.path.exists(os.path.join(out, "timeseries.csv")) else []
    return rc, summary, rows

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bioloco", default="./build/tools/bioloco")
    ap.add_argument("--model", default="models/gh2010_walker.yaml")
    ap.add_argument("--controller", default="models/controllers/walk_1.25_default.yaml")
    ap.add_argument("--reference-accuracy", type=float, default=1e-6)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--duration", type=float, default=1.0)
    ap.add_argument("--out", default="results/integrator_table")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    _, ref_s, ref = run(a.bioloco, a.model, a.controller, a.duration, os.path.join(a.out, "reference"), "rkm",
                        a.reference_accuracy)
    settings = [("rkm", 1e-2, None), ("rkm", 1e-3, None), ("rkm", 1e-4, None),
                ("rk3", 1e-2, None), ("rk3", 1e-3, None),
                ("see2", 1e-1, None), ("see2", 1e-2, None), ("see2", 1e-3, None), ("see2", 1e-4, None),
                ("cpodes", 1e-3, None), ("fixed_rk2", None, 1/1200), ("fixed_rk2", None, 1/2400),
                ("fixed_see", None, 1/600), ("fixed_see", None, 1/1200), ("fixed_see", None, 1/2400)]
    print(f"model {a.model}, controller {a.controller}, {a.duration} s; reference rkm {a.reference_accuracy:g}: "
          f"{ref_s.get('real_time_factor')}x real time, {ref_s.get('integrator_steps')} steps, "
          f"mean speed {ref_s.get('mean_speed_mps')} m/s")
    print("| integrator | accuracy / step | status | x real time | steps | realizations | max angle dev, first 0.3 s (deg) | max angle dev, whole run (deg) | mean speed (m/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for integ, acc, step in settings:
        name = f"{integ}_{acc if acc else step:.3g}"
        rc, s, rows = run(a.bioloco, a.model, a.controller, a.duration, os.path.join(a.out, name), integ, acc, step)
        factors = []
        for _ in range(a.repeats):  # timing runs record nothing (the runs are deterministic)
            factors.append(float(run(a.bioloco, a.model, a.controller, a.duration, os.path.join(a.out, name + "_t"),
                                     integ, acc, step, record="0")[1].get("real_time_factor", "nan")))
        s["real_time_factor"] = sorted(factors)[len(factors) // 2]
        n = min(len(rows), len(ref))
        dev = max((abs(float(rows[i][k]) - float(ref[i][k])) for i in range(n) for k in ANGLES), default=float("nan"))
        early = max((abs(float(rows[i][k]) - float(ref[i][k])) for i in range(n) if float(ref[i]["time_s"]) <= 0.3
                     for k in ANGLES), default=float("nan"))
        label = f"{acc:g}" if acc else f"1/{round(1/step)} s"
        status = s.get("status", "?")
        if status == "unstable": dev = early = float("nan"); s["mean_speed_mps"] = "nan"
        print(f"| {integ} | {label} | {status} | {float(s.get('real_time_factor', 'nan')):.2f} | {s.get('integrator_steps')} | "
              f"{s.get('realizations')} | {early:.3g} | {dev:.3g} | {float(s.get('mean_speed_mps', 'nan')):.3f} |")
        sys.stdout.flush()

if __name__ == "__main__":
    main()
