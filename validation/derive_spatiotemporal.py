#!/usr/bin/env python3
"""Derives the spatiotemporal human references of Table 1 (validation/data/spatiotemporal_reference.csv): speed,
stride time, cadence, stride and step length and stance (toe-off) % of the gait cycle, each mean +- SD, for
walking at 1.0 / 1.25 / 1.5 / 1.75 m/s and running at 2 / 3 / 4 / 5 m/s (the speeds of Wang et al. 2012, Table 1).

Sources (published; local copies of their tables are read from the folder given with --shared):
  Walking: Bovi G, Rabuffetti M, Mazzoleni P, Ferrarin M (2011). A multiple-task gait analysis approach:
    kinematic, kinetic and EMG reference data for healthy young and adult subjects. Gait & Posture 33(1):6-13.
    doi:10.1016/j.gaitpost.2010.08.009 (supplement mmc3, "Parameters" sheet), adult group, overground.
    Input: bovi2011_multispeed_walking/bovi2011_spatiotemporal.csv (parameter, task, group, n_strides, mean, sd)
    and bovi2011_condition_speeds.csv (speed = stride length x cadence / 120 per condition).
  Running: Hamner SR, Delp SL (2013). Muscle contributions to fore-aft and vertical body mass center accelerations
    over a range of running speeds. J Biomech 46(4):780-787. doi:10.1016/j.jbiomech.2012.11.024 (SimTK
    nmbl_running; processed as in Fox A (2024) R Soc Open Sci 11(5):231909. doi:10.1098/rsos.231909), treadmill,
    10 subjects x 3 right-leg cycles per speed.
    Input: hamner2013_running/hamner2013_cycles.csv (subject, speed_mps, cycle, ..., stride_time_s,
    toe_off_pct_20N: right vertical GRF first below 20 N).

Processing:
  Walking (OUR APPROXIMATION): Bovi's speed-controlled adult conditions XS (0.85 m/s), S (1.20), M (1.50) and
    L (1.96) are interpolated linearly in speed to each target speed, means and SDs alike (the self-selected
    "Natural" condition, 1.21 m/s, is not used, as for the curves of derive_reference.py): 1.0 = XS-S, 1.25 = S-M,
    1.5 = M-L (essentially M), 1.75 = M-L. Step length = stride length / 2 (SD / 2). The speed's mean is the target;
    its SD is Bovi's SD of speed / body height scaled by the same ratio (speed x SD/mean of %BH/s: a coefficient-of-
    variation approximation, Bovi gives no speed in m/s). n = the smaller stride count of the two conditions
    (Bovi's N counts strides, pooled across subjects, so its SD is not strictly between-subject).
  Running: per subject the mean of its 3 cycles of stride time, toe-off %, cadence (120 / stride time), stride
    length (belt speed x stride time) and step length (half of it); then mean and between-subject SD (ddof 1) over
    the 10 subject means (n = 10), as for the running curves of derive_reference.py. Toe-off is a 20 N GRF
    threshold; our simulated stance % comes from the controller's phases (see tools/table1.sh).

Output: CSV with header comments (#), columns speed_mps, gait, source, quantity, mean, sd, n. Quantities:
  speed_mps, stride_time_s, cadence_steps_per_min, stride_length_m, step_length_m, stance_pct.

Usage (re-runnable; csv module only):
  python3 validation/derive_spatiotemporal.py --shared DIR [--out validation/data/spatiotemporal_reference.csv]
  DIR is the folder holding the published tables, bovi2011_multispeed_walking/ and hamner2013_running/
  (validation/data/README.md: origin and processing).
"""
import argparse, csv, os, statistics
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
WALK_SPEEDS = [1.0, 1.25, 1.5, 1.75]
BOVI_CONDITIONS = ["XS", "S", "M", "L"]        # speed-controlled adult conditions, slowest first
BOVI_PARAMS = {  # Bovi parameter name -> our quantity
    "Cadence [steps / min]": "cadence_steps_per_min",
    "Stride length [m]": "stride_length_m",
    "Stride time [s]": "stride_time_s",
    "Stance time [%GC]": "stance_pct",
    "Gait speed / BH [%BH / s]": "speed_bh",
}
ORDER = ["speed_mps", "stride_time_s", "cadence_steps_per_min", "stride_length_m", "step_length_m", "stance_pct"]


def bovi(shared):
    folder = os.path.join(shared, "bovi2011_multispeed_walking")
    stats = {}  # (condition, quantity) -> (mean, sd, n)
    for r in csv.DictReader(open(os.path.join(folder, "bovi2011_spatiotemporal.csv"))):
        if r["group"] == "adult" and r["task"] in BOVI_CONDITIONS and r["parameter"] in BOVI_PARAMS:
            stats[(r["task"], BOVI_PARAMS[r["parameter"]])] = (float(r["mean"]), float(r["sd"]), int(r["n_strides"]))
    speed = {}
    for r in csv.DictReader(open(os.path.join(folder, "bovi2011_condition_speeds.csv"))):
        if r["group"] == "adult" and r["task"] in BOVI_CONDITIONS:
            speed[r["task"]] = float(r["approx_speed_mps_from_stride_x_cadence"])
    missing = [(c, q) for c in BOVI_CONDITIONS for q in BOVI_PARAMS.values() if (c, q) not in stats]
    if missing or len(speed) != len(BOVI_CONDITIONS):
        raise SystemExit("derive_spatiotemporal: Bovi tables lack %s / speeds %s" % (missing, sorted(speed)))
    rows = []
    for v in WALK_SPEEDS:
        i = max(k for k in range(len(BOVI_CONDITIONS) - 1) if speed[BOVI_CONDITIONS[k]] <= v or k == 0)
        lo, hi = BOVI_CONDITIONS[i], BOVI_CONDITIONS[i + 1]
        w = (v - speed[lo]) / (speed[hi] - speed[lo])
        if not 0 <= w <= 1:
            raise SystemExit("derive_spatiotemporal: %.2f m/s outside Bovi's %s-%s" % (v, lo, hi))
        src = "Bovi2011 adult %s-%s w=%.3f" % (lo, hi, w)
        blend = {}
        for q in BOVI_PARAMS.values():
            (m0, s0, n0), (m1, s1, n1) = stats[(lo, q)], stats[(hi, q)]
            blend[q] = ((1 - w) * m0 + w * m1, (1 - w) * s0 + w * s1, min(n0, n1))
        m, s, n = blend["speed_bh"]
        out = {"speed_mps": (v, v * s / m, n)}
        for q in ("stride_time_s", "cadence_steps_per_min", "stride_length_m", "stance_pct"):
            out[q] = blend[q]
        m, s, n = blend["stride_length_m"]
        out["step_length_m"] = (m / 2, s / 2, n)
        rows += [(v, "walk", src, q) + out[q] for q in ORDER]
    return rows


def hamner(shared):
    path = os.path.join(shared, "hamner2013_running", "hamner2013_cycles.csv")
    per_subject = defaultdict(lambda: defaultdict(list))  # (speed, subject) -> quantity -> cycle values
    for r in csv.DictReader(open(path)):
        v, t, to = float(r["speed_mps"]), float(r["stride_time_s"]), float(r["toe_off_pct_20N"])
        d = per_subject[(v, r["subject"])]
        d["speed_mps"].append(v)
        d["stride_time_s"].append(t)
        d["cadence_steps_per_min"].append(120.0 / t)
        d["stride_length_m"].append(v * t)
        d["step_length_m"].append(v * t / 2)
        d["stance_pct"].append(to)
    rows = []
    for v in sorted({k[0] for k in per_subject}):
        subjects = sorted(s for (sv, s) in per_subject if sv == v)
        for q in ORDER:
            means = [statistics.fmean(per_subject[(v, s)][q]) for s in subjects]
            sd = statistics.stdev(means) if q != "speed_mps" else 0.0   # treadmill belt speed
            rows.append((v, "run", "Hamner2013 %d subjects x 3 cycles" % len(subjects), q,
                         statistics.fmean(means), sd, len(subjects)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shared", required=True,
                    help="folder with the published tables (bovi2011_multispeed_walking/, hamner2013_running/)")
    ap.add_argument("--out", default=os.path.join(HERE, "data", "spatiotemporal_reference.csv"))
    a = ap.parse_args()
    rows = bovi(a.shared) + hamner(a.shared)
    header = [
        "# Spatiotemporal human references for Table 1 (mean, SD, n), made by validation/derive_spatiotemporal.py.",
        "# Walking: Bovi G, Rabuffetti M, Mazzoleni P, Ferrarin M (2011). Gait & Posture 33(1):6-13.",
        "#   doi:10.1016/j.gaitpost.2010.08.009 (supplement mmc3, Parameters sheet), adult group, overground.",
        "#   Our approximation: conditions XS/S/M/L (0.85/1.20/1.50/1.96 m/s) interpolated linearly in speed",
        "#   (means and SDs; source column = the two conditions and the weight of the faster). n = strides",
        "#   (pooled across subjects). speed SD = speed x CV of Bovi's speed/body height; step length = stride / 2.",
        "# Running: Hamner SR, Delp SL (2013). J Biomech 46(4):780-787. doi:10.1016/j.jbiomech.2012.11.024",
        "#   (SimTK nmbl_running; processing of Fox A (2024) R Soc Open Sci 11(5):231909), treadmill; mean and",
        "#   between-subject SD (ddof 1) of 10 subject means of 3 right-leg cycles; stance_pct = toe-off at 20 N",
        "#   vertical GRF; cadence = 120 / stride time, stride length = belt speed x stride time.",
        "# Units: speed_mps m/s, stride_time_s s, cadence_steps_per_min steps/min, *_length_m m, stance_pct % of cycle.",
    ]
    with open(a.out, "w", newline="") as f:
        f.write("\n".join(header) + "\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["speed_mps", "gait", "source", "quantity", "mean", "sd", "n"])
        for v, g, src, q, m, s, n in rows:
            w.writerow(["%g" % v, g, src, q, "%.4g" % m, "%.3g" % s, n])
    print("derive_spatiotemporal: wrote %s (%d rows)" % (os.path.relpath(a.out), len(rows)))


if __name__ == "__main__":
    main()
