#!/usr/bin/env python3
"""Writes the Table 1 report of tools/table1.sh: docs/table1.md, docs/table1.html (the same report as one
self-contained page, the figure embedded) and docs/figures/table1_cot.png (cost of transport vs speed).

Inputs (made by tools/table1.sh; run that, not this):
  OUT_DIR                      results of table1.sh: OUT_DIR/<row>/{summary.yaml,timeseries.csv} (bioloco simulate),
                               OUT_DIR/<row>_report/table.csv (bioloco validate), OUT_DIR/push/<trial>/summary.csv
                               (tools/push_trials.py)
  V:row|model|controller|reference|paper hip knee ankle average    a validated row (reference e.g. walk-1.25)
  S:text                       a run that is not in the table, with its reason
  P:dir                        a push-trial folder with summary.csv
  validation/data/spatiotemporal_reference.csv  human speed, stride time, cadence, step length, stance % (mean, SD):
                               Bovi et al. 2011 Gait & Posture 33(1):6-13 (walking, interpolated in speed: our
                               approximation); Hamner & Delp 2013 J Biomech 46(4):780-787 (running). Made by
                               validation/derive_spatiotemporal.py.

Simulated spatiotemporal measures, from each run's timeseries.csv (100 Hz), cycles starting after the 5 s transient
(as bioloco validate), both legs pooled: a leg's cycle runs from its phase column (phase_r, phase_l; GaitPhase:
0 stance, 1 swing initiation, 2 swing, 3 stance preparation) entering stance (0 or 1) to the next entry; toe-off is
where it leaves stance (1 -> 2). Stride time = cycle duration, cadence = 120 / stride time, step length = half the
COM distance per cycle, stance % = toe-off time / stride time (the phases follow ground contact after the 10 ms
contact delay at both ends, so the delay cancels). Cross-check: stance % as the share of samples with vertical GRF >
20 N (Hamner's toe-off threshold). Speed = COM distance / time over those cycles. "z" = (sim - human mean) / human
SD. Without matplotlib (python3 or .venv/bin/python) the figure is not regenerated and the report says so.
"""
import base64, csv, datetime, html, io, os, re, statistics, sys

from push_trials import summary  # summary.yaml as a flat map (same folder)

TRANSIENT_S = 5.0
REF = "validation/data/spatiotemporal_reference.csv"
FIG = "docs/figures/table1_cot.png"
MD, HTML = "docs/table1.md", "docs/table1.html"


def references():
    ref = {}
    for r in csv.DictReader(line for line in open(REF) if not line.startswith("#")):
        ref[(r["gait"], float(r["speed_mps"]), r["quantity"])] = (float(r["mean"]), float(r["sd"]), r["source"])
    return ref


def spatiotemporal(run_dir):
    """Cycle measures of a result folder (both legs, after the transient); None when no complete cycle."""
    t, x, grf, phase = [], [], {"r": [], "l": []}, {"r": [], "l": []}
    for r in csv.DictReader(open(os.path.join(run_dir, "timeseries.csv"))):
        t.append(float(r["time_s"]))
        x.append(float(r["com_x_m"]))
        for leg in "rl":
            phase[leg].append(int(round(float(r["phase_" + leg]))))
            grf[leg].append(float(r["grf_%s_y_N" % leg]))
    stance = lambda p: p in (0, 1)
    strides, stance_pct, grf_pct, spans = [], [], [], []
    for leg in "rl":
        p = phase[leg]
        strikes = [i for i in range(1, len(p)) if stance(p[i]) and not stance(p[i - 1]) and t[i] >= TRANSIENT_S]
        for a, b in zip(strikes, strikes[1:]):
            offs = [i for i in range(a + 1, b) if not stance(p[i]) and stance(p[i - 1])]
            if len(offs) != 1:
                continue
            T = t[b] - t[a]
            strides.append(T)
            stance_pct.append(100.0 * (t[offs[0]] - t[a]) / T)
            grf_pct.append(100.0 * sum(1 for i in range(a, b) if grf[leg][i] > 20.0) / (b - a))
            spans.append((a, b))
    if not strides:
        return None
    a0, b1 = min(s[0] for s in spans), max(s[1] for s in spans)
    speed = (x[b1] - x[a0]) / (t[b1] - t[a0])
    m = statistics.fmean
    sd = lambda v: statistics.stdev(v) if len(v) > 1 else 0.0
    T = m(strides)
    return {"cycles": len(strides), "speed_mps": (speed, 0.0), "stride_time_s": (T, sd(strides)),
            "cadence_steps_per_min": (m([120.0 / s for s in strides]), sd([120.0 / s for s in strides])),
            "step_length_m": (m([speed * s / 2 for s in strides]), sd([speed * s / 2 for s in strides])),
            "stance_pct": (m(stance_pct), sd(stance_pct)), "grf_stance_pct": (m(grf_pct), sd(grf_pct))}


# --- a tiny document model rendered to Markdown and HTML -------------------------------------------------------
def md_inline_to_html(s):
    s = html.escape(s, quote=False)
    s = re.sub(r"`([^`]+)`", r"<code>\1</code>", s)
    s = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", s)
    s = re.sub(r"\[([^\]]+)\]\(([^)]+)\)", r'<a href="\2">\1</a>', s)
    return s


def render_md(blocks):
    out = []
    for b in blocks:
        kind = b[0]
        if kind == "h1": out += ["# " + b[1], ""]
        elif kind == "h2": out += ["## " + b[1], ""]
        elif kind == "p": out += [b[1], ""]
        elif kind == "ul": out += ["- " + i for i in b[1]] + [""]
        elif kind == "img": out += ["![%s](%s)" % (b[2], os.path.relpath(b[1], "docs")), ""]
        elif kind == "table":
            out.append("| " + " | ".join(b[1]) + " |")
            out.append("|" + "---|" * len(b[1]))
            out += ["| " + " | ".join(r) + " |" for r in b[2]]
            out.append("")
    return "\n".join(out)


def render_html(blocks, title):
    css = ("body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
           "table{border-collapse:collapse;margin:1em 0;font-size:90%}th,td{border:1px solid #bbb;padding:3px 7px;"
           "text-align:right}th{background:#eee}td:first-child,th:first-child{text-align:left}"
           "code{background:#f4f4f4;padding:0 2px}img{max-width:100%}")
    out = ["<!DOCTYPE html>", "<html><head><meta charset=\"utf-8\"><title>%s</title><style>%s</style></head><body>"
           % (html.escape(title), css)]
    for b in blocks:
        kind = b[0]
        if kind in ("h1", "h2"): out.append("<%s>%s</%s>" % (kind, md_inline_to_html(b[1]), kind))
        elif kind == "p": out.append("<p>%s</p>" % md_inline_to_html(b[1]))
        elif kind == "ul": out.append("<ul>" + "".join("<li>%s</li>" % md_inline_to_html(i) for i in b[1]) + "</ul>")
        elif kind == "img":
            if os.path.exists(b[1]):
                data = base64.b64encode(open(b[1], "rb").read()).decode()
                out.append('<p><img alt="%s" src="data:image/png;base64,%s"></p>' % (html.escape(b[2]), data))
        elif kind == "table":
            out.append("<table><tr>" + "".join("<th>%s</th>" % md_inline_to_html(h) for h in b[1]) + "</tr>")
            out += ["<tr>" + "".join("<td>%s</td>" % md_inline_to_html(c) for c in r) + "</tr>" for r in b[2]]
            out.append("</table>")
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def cot_plot(points, path):
    """points: (row, gait, speed, gross CoT, CoT without basal). False when matplotlib is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    for gait, color in (("walk", "tab:blue"), ("run", "tab:red")):
        pts = sorted((p for p in points if p[1] == gait), key=lambda p: p[2])
        if not pts:
            continue
        v = [p[2] for p in pts]
        ax.plot(v, [p[3] for p in pts], "o-", color=color, label="%s: gross (with basal)" % gait)
        ax.plot(v, [p[4] for p in pts], "o--", color=color, mfc="white", label="%s: without basal" % gait)
        for p in pts:
            ax.annotate(p[0], (p[2], p[3]), textcoords="offset points", xytext=(0, 7), ha="center", fontsize=8)
    ax.set_xlabel("speed (m/s)")
    ax.set_ylabel("cost of transport (J/(kg·m))")
    ax.set_ylim(0, 1.15 * max(p[3] for p in points))
    ax.grid(alpha=0.3)
    ax.set_title("Cost of transport of the Table 1 controllers (20 s each)")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path)
    return True


def knee_measures(run_dir):
    """Stance knee measures of a 20 s run after the 5 s transient, both legs: minimum knee flexion in stance (deg,
    flexion = 180 - the GH2010 inner knee angle; stance = phases 0 and 1; the minimum over all stance samples), the
    maximum, and the range of the stance knee muscle moment
    (N m, the largest knee muscle torque in stance: the knee MTUs' net moment on the inner angle, extension +)."""
    rows = [r for r in csv.DictReader(open(os.path.join(run_dir, "timeseries.csv"))) if float(r["time_s"]) >= 5]
    out = {}
    flex, ext = [], []
    for leg in "rl":
        st = [r for r in rows if r["phase_" + leg] in ("0", "1")]
        flex += [180 - float(r["knee_%s_deg" % leg]) for r in st]
        col = "knee_%s_muscle_torque_Nm" % leg
        if st and col in st[0]:
            ext += [float(r[col]) for r in st]
    out["min_stance_knee_flexion_deg"] = min(flex) if flex else float("nan")
    out["max_stance_knee_flexion_deg"] = max(flex) if flex else float("nan")
    out["stance_knee_muscle_torque_range_Nm"] = (min(ext), max(ext)) if ext else (float("nan"), float("nan"))
    # Ankle: the peak stance plantarflexion muscle moment (N m, plantarflexion +) and its fastest rise (N m/s,
    # finite differences of the recorded samples), for the ablation's "ankle torque that builds too fast".
    peak, rise = [], []
    for leg in "rl":
        col = "ankle_%s_muscle_torque_Nm" % leg
        if rows and col in rows[0]:
            for a, b in zip(rows, rows[1:]):
                if a["phase_" + leg] in ("0", "1") and b["phase_" + leg] in ("0", "1"):
                    dt = float(b["time_s"]) - float(a["time_s"])
                    if dt > 0:
                        rise.append((float(b[col]) - float(a[col])) / dt)
                    peak.append(float(b[col]))
    out["ankle_peak_Nm"] = max(peak) if peak else float("nan")
    out["ankle_rise_Nm_per_s"] = max(rise) if rise else float("nan")
    s = summary(os.path.join(run_dir, "summary.yaml"))
    steps = float(s.get("steps", "0") or 0)
    out["step_length_m"] = float(s.get("distance_m", "nan")) / steps if steps > 0 else float("nan")
    out["status"] = s.get("status", "?")
    out["speed"] = float(s.get("mean_speed_mps", "nan"))
    out["time"] = float(s.get("simulated_time_s", "nan"))
    return out


def experiments_block(out, exps, nwalk):
    """The paper's experiments (§6) against nwalk: minimum and maximum stance knee flexion and the stance knee
    muscle moment range, next to the paper's qualitative outcome."""
    blocks = [("h2", "Experiments (paper §6)")]
    rows = []
    if nwalk:
        m = knee_measures(os.path.join(out, "nwalk"))
        lo, hi = m["stance_knee_muscle_torque_range_Nm"]
        rows.append(["nwalk (reference)", "ok", "%.3f" % m["speed"], "%.1f" % m["min_stance_knee_flexion_deg"],
                     "%.1f" % m["max_stance_knee_flexion_deg"], "%.0f .. %.0f" % (lo, hi), "%.0f" % m["ankle_peak_Nm"],
                     "%.0f" % m["ankle_rise_Nm_per_s"], "%.3f" % m["step_length_m"], "paper: 9 deg minimum knee flexion"])
    for name, run_dir, outcome in exps:
        m = knee_measures(run_dir)
        lo, hi = m["stance_knee_muscle_torque_range_Nm"]
        status = m["status"] if m["status"] == "ok" else "%s at %.1f s" % (m["status"], m["time"])
        rows.append([name, status, "%.3f" % m["speed"], "%.1f" % m["min_stance_knee_flexion_deg"],
                     "%.1f" % m["max_stance_knee_flexion_deg"], "%.0f .. %.0f" % (lo, hi), "%.0f" % m["ankle_peak_Nm"],
                     "%.0f" % m["ankle_rise_Nm_per_s"], "%.3f" % m["step_length_m"], outcome])
    if not rows:
        return blocks + [("p", "No experiment controller is shipped yet.")]
    blocks.append(("p", "Each experiment's controller simulated 20 s on its model (the weakness models scale F0 of "
                   "both legs' MTUs of that type; the continuation stages use the default walker with a scenario "
                   "`strength:`); measures over stance after the 5 s transient, both legs: knee flexion = 180° − the "
                   "GH2010 inner knee angle; the knee muscle moment is the knee MTUs' net moment on the inner angle (N·m, extension +); "
                   "the ankle's the same (plantarflexion +), its rise from 10 ms samples; step length = distance / steps."))
    blocks.append(("table", ["experiment", "status", "speed (m/s)", "min stance knee flexion (deg)",
                             "max stance knee flexion (deg)", "stance knee muscle moment (N·m)",
                             "peak stance ankle muscle moment (N·m)", "its fastest rise (N·m/s)", "step length (m)",
                             "paper's outcome"], rows))
    return blocks


def main():
    out = sys.argv[1]
    valid = [a[2:].split("|") for a in sys.argv[2:] if a.startswith("V:")]
    skipped = [a[2:] for a in sys.argv[2:] if a.startswith("S:")]
    push_dirs = [a[2:] for a in sys.argv[2:] if a.startswith("P:")]
    exps = [a[2:].split("|") for a in sys.argv[2:] if a.startswith("E:")]
    ref = references()
    f2 = lambda x: "%.2f" % float(x)
    blocks = [("h1", "Table 1, regenerated"),
              ("p", "Generated by `bash tools/table1.sh` (%s; also as one page: [table1.html](table1.html)): each "
               "shipped controller simulated 20 s on its model, scored with `bioloco validate` against the walking "
               "reference at its speed (Bovi et al. 2011, interpolated; `validation/data/README.md`), cycles after a "
               "5 s transient. Standard score (paper §6.1): mean over 0–99 %% of the cycle of |sim − human mean| / "
               "human SD (SD floor 1°). **Raw** is the paper's definition; Bovi's ankle angle sits ≈ 20° below the "
               "usual zero, so the **offset-removed** score (constant offset subtracted) is the fair ankle comparison. "
               "The paper's rows are against its own 20-subject treadmill data, which are not available."
               % datetime.date.today().isoformat())]
    angle_rows, gait_rows, st_rows, points, beyond = [], [], [], [], []
    qs = [("speed_mps", "speed (m/s)", "%.3f", "%.2f"), ("stride_time_s", "stride time (s)", "%.3f", "%.3f"),
          ("cadence_steps_per_min", "cadence (steps/min)", "%.1f", "%.1f"),
          ("step_length_m", "step length (m)", "%.3f", "%.3f"), ("stance_pct", "stance (% of cycle)", "%.1f", "%.1f")]
    for name, model, controller, reference, paper in valid:
        row = list(csv.DictReader(open(os.path.join(out, name + "_report", "table.csv"))))[0]
        p = paper.split()
        angle_rows.append([name, "`%s`" % os.path.basename(controller), reference, "%.3f" % float(row["mean_speed_mps"]),
                           row["cycles"], f2(row["angle_hip"]), f2(row["angle_knee"]), f2(row["angle_ankle"]),
                           f2(row["angle_average"]), f2(row["angle_offset_removed_hip"]),
                           f2(row["angle_offset_removed_knee"]), f2(row["angle_offset_removed_ankle"]),
                           f2(row["angle_offset_removed_average"])] + p[:4])
        s = summary(os.path.join(out, name, "summary.yaml"))
        speed, cot = float(s["mean_speed_mps"]), float(s["cost_of_transport_J_per_kg_m"])
        mass_dist = float(s["metabolic_energy_J"]) / cot if cot > 0 else 0
        net = (float(s["metabolic_energy_J"]) - float(s["basal_energy_J"])) / mass_dist if mass_dist else 0
        gait = reference.split("-")[0]
        points.append((name, gait, speed, cot, net))
        gait_rows.append([name, "%.3f" % speed, "%.2f" % float(s["distance_m"]), s["steps"],
                          "%.3f" % float(s["stride_time_s"]), "%.2f" % cot,
                          "%.2f" % net, "%.1f" % float(s["mean_metabolic_rate_W"]), f2(row["moment_average"])])
        st = spatiotemporal(os.path.join(out, name))
        if st is None:
            skipped.append("%s: spatiotemporal table: no complete cycle after %g s" % (name, TRANSIENT_S))
            continue
        v_ref = float(reference.split("-", 1)[1])
        if (gait, v_ref, "stride_time_s") not in ref:
            skipped.append("%s: spatiotemporal table: no human reference for %s at %g m/s in %s" % (name, gait, v_ref, REF))
            continue
        cells = [name, reference, str(st["cycles"])]
        for q, _, fs, fr in qs:
            m, sd = st[q]
            rm, rs, _src = ref[(gait, v_ref, q)]
            z = "%+.1f" % ((m - rm) / rs) if rs > 0 else "—"
            cells += [(fs % m) + ((" ± " + fs % sd) if q != "speed_mps" else ""), (fr % rm) + " ± " + (fr % rs), z]
        for q, label, _, _ in qs:
            rm, rs, _src = ref[(gait, v_ref, q)]
            if rs > 0 and abs(st[q][0] - rm) > 2 * rs:
                beyond.append("%s %s (%+.1f)" % (name, label.split(" (")[0], (st[q][0] - rm) / rs))
        cells.append("%.1f" % st["grf_stance_pct"][0])
        cells.append(ref[(gait, v_ref, "stride_time_s")][2])
        st_rows.append(cells)
    head = ["row", "controller", "ref.", "speed (m/s)", "cycles", "hip", "knee", "ankle", "avg",
            "offset removed: hip", "knee", "ankle", "avg", "paper: hip", "knee", "ankle", "avg"]
    blocks += [("h2", "Joint angles"), ("table", head, angle_rows)]
    st_head = ["row", "ref.", "cycles"]
    for _, label, _, _ in qs:
        st_head += [label, "human", "z"]
    st_head += ["stance, GRF > 20 N (%)", "human source"]
    blocks += [("h2", "Spatiotemporal measures against human data"),
               ("p", "Simulated mean ± SD over the cycles of both legs after 5 s (from the controller's phase columns "
                "`phase_r`/`phase_l`: a cycle from entering stance to the next entry, toe-off at swing onset); human "
                "mean ± SD from `validation/data/spatiotemporal_reference.csv` (walking: Bovi et al. 2011 adults, "
                "Gait & Posture 33(1):6–13, interpolated linearly in speed between its XS/S/M/L conditions — our "
                "approximation, SD pooled over strides; running: Hamner & Delp 2013, J Biomech 46(4):780–787, SD "
                "between 10 subjects). **z** = (sim − human mean) / human SD. Speed: COM distance over those cycles "
                "(human SD from Bovi's speed/height variation). Step length = speed × stride time / 2. The GRF "
                "column is a cross-check of stance %: the share of samples with vertical GRF above 20 N."),
               ("table", st_head, st_rows),
               ("p", "More than 2 human SDs away: " + (", ".join(beyond) if beyond else "none") + ".")]
    blocks += [("h2", "Gait and energy of each run (20 s)"),
               ("p", "From each run's `summary.yaml`. CoT = metabolic energy / (body mass × distance), gross "
                "(including the model's basal rate, as `bioloco simulate` reports it); *without basal* subtracts the "
                "basal energy. The whole-run stride time (`summary.yaml`) includes the start; the spatiotemporal table's "
                "is after the 5 s transient. Net moments score: average standard score of the net joint moments (hip, knee, ankle)."),
               ("table", ["row", "speed (m/s)", "distance (m)", "steps", "stride time, whole run (s)", "CoT (J/(kg·m))", "CoT without basal",
                          "metabolic rate (W)", "net moments score avg"], gait_rows)]
    have_fig = cot_plot(points, FIG) if points else False
    blocks += [("h2", "Cost of transport vs speed"),
               ("p", "Walking rows (running rows appear when their controllers exist). Filled: gross CoT; hollow: "
                "without the basal rate." + ("" if have_fig else " **Figure not regenerated** (no matplotlib; "
                "`python3 -m venv .venv && .venv/bin/pip install matplotlib`): the image below may be stale."))]
    if os.path.exists(FIG):
        blocks.append(("img", FIG, "cost of transport vs speed"))
    # pushes
    push_rows, push_meta = [], []
    for d in push_dirs:
        r = list(csv.DictReader(open(os.path.join(d, "summary.csv"))))[0]
        push_rows.append([r["name"], "`%s`" % os.path.basename(r["controller"]), r["force_N"], r["duration_s"],
                          r["trials"], "%s–%s" % (r["first_seed"], r["last_seed"]), r["pushes"],
                          "%s/%s" % (r["survived"], r["trials"]), "%.0f %%" % (100 * float(r["share"])),
                          "%.0f–%.0f %%" % (100 * float(r["ci95_lo"]), 100 * float(r["ci95_hi"])),
                          r["ended_within_2.5s_of_first_push"], r["median_end_s"] or "—", r["integrator_failures"]])
        push_meta.append(r)
    blocks.append(("h2", "Push robustness"))
    if push_rows:
        m0 = push_meta[0]
        blocks += [("p", "Measured by `tools/push_trials.py` (run by this script; `TABLE1_PUSH_TRIALS=0` skips it): "
                    "N seeded %s s walks of each controller, each a `bioloco-composition/1` file of the reflex "
                    "controller, a `push` component on body `%s` at station (%s) m — %s (`random:` of "
                    "`plugin/bioloco/control/BodyPush.h`, seed = the trial's seed) — and the controller's own "
                    "`initial_state`. A trial survives when the walker has not fallen at the end; an integrator "
                    "failure counts as a fall. The paper (§6) pushes its walkers with 100 N for 0.4 s on the torso. "
                    "Every trial's first push starts at the same time (`first_s`), in the same gait phase, so trials "
                    "that fall after that push differ only in its direction (forward or backward): such sets are in "
                    "effect two trials. Per trial (pushes, end time, reason): "
                    "`results/table1/push/<row>_<force>N/trials.csv`. One set by hand: `python3 tools/push_trials.py "
                    "models/gh2010_walker.yaml models/controllers/walk_1.25_default.yaml --trials 20 --force 100 "
                    "--out results/push/nwalk` (options: `--help`)."
                    % (m0["simulated_s"], m0["body"], m0["station_m"].replace(" ", ", "), m0["schedule"])),
                   ("table", ["row", "controller", "force (N)", "push (s)", "N", "seeds", "pushes drawn", "survived",
                              "share", "95 % CI (Wilson)", "fell ≤ 2.5 s after the 1st push", "median fall time (s)",
                              "integrator failures"], push_rows)]
    else:
        blocks.append(("p", "Not run this time (`TABLE1_PUSH_TRIALS=0`, or no row walked): see `tools/push_trials.py`."))
    blocks += experiments_block(out, exps, [v for v in valid if v[0] == "nwalk"])
    blocks += [("h2", "Not in the table"), ("ul", skipped or ["(none)"]),
               ("p", "Per-run reports (HTML with plots when a display is available): `%s/<row>_report/`." % out)]
    open(MD, "w").write(render_md(blocks))
    open(HTML, "w").write(render_html(blocks, "Table 1, regenerated"))
    print("[table1] wrote %s, %s%s: %d rows, %d push sets, %d not in the table"
          % (MD, HTML, (", " + FIG) if have_fig else " (no figure: matplotlib missing)", len(valid), len(push_rows),
             len(skipped)))


if __name__ == "__main__":
    main()
