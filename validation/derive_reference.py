#!/usr/bin/env python3
"""Derives the human reference curves of `bioloco validate` (validation/data/*.csv) from local copies of the
published gait datasets (Bovi et al. 2011 walking, Hamner & Delp 2013 running; folder given with --shared).

One format for every file: 101 rows (0..100 % of the gait cycle, right foot strike to the next), columns
  percent_gait_cycle,
  hip_flexion_deg_mean, hip_flexion_deg_sd, knee_flexion_deg_mean, knee_flexion_deg_sd,
  ankle_dorsiflexion_deg_mean, ankle_dorsiflexion_deg_sd,
  hip_extension_moment_Nm_per_kg_mean, _sd, knee_extension_moment_Nm_per_kg_mean, _sd,
  ankle_plantarflexion_moment_Nm_per_kg_mean, _sd
Signs (as in the published tables; validation/data/README.md): hip flexion +, knee flexion +, ankle dorsiflexion + (deg); net
internal moments per body mass (N m/kg) with hip extensor +, knee extensor +, ankle plantarflexor +.
The source files already use these signs, so values are copied unchanged (no resampling: the sources are 101
points at 0..100 %).

Walking: Bovi et al. 2011 adult group (bovi2011_sagittal_mean_sd.csv) at its measured conditions, and the
data folder's linear interpolation in speed to 1.0/1.25/1.5/1.75 m/s (the Wang 2012 Table 1 speeds).
Running: Hamner & Delp 2013, group mean and between-subject SD of 10 subjects at 2/3/4/5 m/s.

Usage: .venv/bin/python validation/derive_reference.py --shared DIR [--out validation/data]
  DIR holds the published tables (bovi2011_multispeed_walking/, hamner2013_running/; validation/data/README.md).
Needs numpy only for the checks (csv module for the rest).
"""
import argparse, csv, os
from collections import defaultdict
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
VARS = [  # (source variable, output column stem)
    ("hip_flexion_angle", "hip_flexion_deg"),
    ("knee_flexion_angle", "knee_flexion_deg"),
    ("ankle_dorsiflexion_angle", "ankle_dorsiflexion_deg"),
    ("hip_extension_moment", "hip_extension_moment_Nm_per_kg"),
    ("knee_extension_moment", "knee_extension_moment_Nm_per_kg"),
    ("ankle_plantarflexion_moment", "ankle_plantarflexion_moment_Nm_per_kg"),
]
# Bovi adult conditions written as measured (speed = stride length x cadence / 120, bovi2011_condition_speeds.csv).
# M_medium (1.50) is not written separately: walk-1.5 is 0.995 M + 0.005 L.
BOVI_MEASURED = {"XS_very_slow": 0.85, "S_slow": 1.20, "natural": 1.21, "L_fast": 1.96}


def speed_name(kind, v):
    s = f"{v:.2f}".rstrip("0")
    return f"{kind}-{s}0" if s.endswith(".") else f"{kind}-{s}"


def collect(rows, key_fields):
    """{key: {variable: (pct[], mean[], sd[])}} from long-format rows."""
    out = defaultdict(lambda: defaultdict(list))
    for r in rows:
        out[tuple(r[k] for k in key_fields)][r["variable"]].append(
            (float(r["pct_gait_cycle"]), float(r["mean"]), float(r["sd"])))
    return out


def write(path, curves):
    cols = ["percent_gait_cycle"]
    data = [np.arange(101.0)]
    for src, stem in VARS:
        pts = sorted(curves[src])
        pct = np.array([p[0] for p in pts])
        assert len(pts) == 101 and np.allclose(pct, np.arange(101)), (path, src, len(pts))
        mean, sd = np.array([p[1] for p in pts]), np.array([p[2] for p in pts])
        assert np.all(np.isfinite(mean)) and np.all(sd >= 0), (path, src)
        cols += [stem + "_mean", stem + "_sd"]
        data += [mean, sd]
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for i in range(101):
            w.writerow([f"{d[i]:.10g}" for d in data])
    sds = {stem: float(np.min(data[2 + 2 * k])) for k, (_, stem) in enumerate(VARS)}
    print(f"{os.path.relpath(path)}: min SD " + ", ".join(f"{k.split('_')[0]}{'M' if 'moment' in k else 'A'}="
                                                        f"{v:.3g}" for k, v in sds.items()))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--shared", required=True,
                    help="folder with the published tables (bovi2011_multispeed_walking/, hamner2013_running/)")
    ap.add_argument("--out", default=os.path.join(HERE, "data"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    bovi = os.path.join(a.shared, "bovi2011_multispeed_walking")
    with open(os.path.join(bovi, "bovi2011_sagittal_mean_sd.csv")) as f:
        measured = collect([r for r in csv.DictReader(f) if r["group"] == "adult"], ["condition"])
    for cond, v in BOVI_MEASURED.items():
        write(os.path.join(a.out, speed_name("walk", v) + ".csv"), measured[(cond,)])
    with open(os.path.join(bovi, "bovi2011_adult_interpolated_to_wang2012_walking_speeds.csv")) as f:
        interp = collect(list(csv.DictReader(f)), ["target_speed_mps"])
    for (v,), curves in sorted(interp.items()):
        write(os.path.join(a.out, speed_name("walk", float(v)) + ".csv"), curves)
    with open(os.path.join(a.shared, "hamner2013_running", "hamner2013_group_mean_sd.csv")) as f:
        run = collect(list(csv.DictReader(f)), ["speed_mps"])
    for (v,), curves in sorted(run.items()):
        write(os.path.join(a.out, speed_name("run", float(v)) + ".csv"), curves)


if __name__ == "__main__":
    main()
