#!/usr/bin/env python3
"""Cross-check bioloco's `opensim_bhargava2004` metabolic preset against OpenSim 4.6.

What it checks
--------------
For a grid of muscle states, the per-muscle metabolic rates of bioloco
(`bioloco metabolics --model opensim_bhargava2004`, i.e.
`MetabolicEnergyModelOptions::opensimBhargava2004()` in
plugin/bioloco/metrics/MetabolicEnergyModel.cpp) are compared, term by term, with
OpenSim 4.6's `Bhargava2004MuscleMetabolicsProbe` evaluated on the same state.

* OpenSim side: a one-body model per muscle configuration (a body on a SliderJoint,
  one Millard2012EquilibriumMuscle from ground to the body, rigid tendon, no
  pennation). Each case sets the slider position (-> fibre length), the slider speed
  (-> fibre velocity), the activation state and the excitation (Model::setControls),
  realizes to Dynamics and reads from the muscle: excitation (getControl), activation,
  normalized fibre length, fibre velocity, active and passive fibre force, tendon force,
  active force-length multiplier. These are exactly the getters the probe uses.
* Probes (all with the probe defaults except the on/off switches, muscle mass given
  with use_provided_muscle_mass, ratio_slow_twitch_fibers set per configuration):
    total   all terms on, per-muscle column (basal excluded; reported separately)
    act     activation_rate_on only                       -> Adot
    maint   maintenance_rate_on only                      -> Mdot
    short   shortening_rate_on only (forbid_negative_total_power on, the default)
            -> Sdot including the raise that keeps the total >= 0
    short_raw  the same with forbid_negative_total_power off -> unclamped Sdot
    work    mechanical_work_rate_on only                  -> Wdot
    heat    activation+maintenance+shortening on, work off -> Adot+Mdot+Sdot after
            the clamp and the 1 W/kg floor (OpenSim applies the floor only when all three
            heat terms are on, so the single-term probes above are never floored)
* bioloco side: the inputs read from OpenSim are written to STATES.csv (17 significant
  digits), `bioloco metabolics` is run, and RATES.csv is read back.
* Compared: total, work, heat (= total - work, i.e. Adot+Mdot+Sdot after floors) for
  every case; activation, maintenance and shortening heat for every case where
  OpenSim's 1 W/kg floor does not bind. When it binds, OpenSim reports only the floored
  heat sum (no per-term split), while bioloco books the floored heat as
  activation = 1 W/kg x m, maintenance = shortening = 0, so those three terms are not
  comparable term by term there (their sum is, via `heat`).
* Pass criterion: every compared value within |d| <= atol + rtol*|OpenSim| with
  rtol = 1e-6 and atol = 1e-9 W (defaults). Both sides evaluate the same closed-form
  expressions in double precision on identical inputs, so the expected differences are
  rounding-level (~1e-14 relative); 1e-6 leaves ample room and still catches any formula
  or flag difference, which shows up at the 1e-3..1 level. The atol covers totals that
  are clamped to exactly 0 W.

How to run
----------
    bash tools/build.sh                               # builds ./build/tools/bioloco
    python3 -m venv .venv && .venv/bin/pip install opensim==4.6 numpy   # once
    python3 validation/opensim_metabolics_crosscheck.py --out results/metabolics_crosscheck

If `import opensim` fails under the invoking interpreter, the script re-executes itself
with ./.venv/bin/python when that exists. Outputs in --out: states.csv (bioloco input),
rates.csv (bioloco output), rates_paper.csv (negative control: the same states through
the default `paper` preset, which must disagree), crosscheck.csv (every case: inputs, both sides, diffs) and
summary.txt. Exit status: 0 = all within tolerance, 1 = some difference above tolerance,
2 = setup error (missing OpenSim / bioloco).
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _import_opensim():
    try:
        import opensim  # noqa: F401
        return opensim
    except ImportError:
        venv_py = os.path.join(REPO, ".venv", "bin", "python")
        in_venv = os.path.realpath(sys.prefix) == os.path.realpath(os.path.join(REPO, ".venv"))
        if os.path.exists(venv_py) and not in_venv and not os.environ.get("BIOLOCO_XCHECK_REEXEC"):
            os.environ["BIOLOCO_XCHECK_REEXEC"] = "1"
            os.execv(venv_py, [venv_py] + sys.argv)
        sys.stderr.write("error: cannot import opensim. Install it, e.g.\n"
                         "  python3 -m venv .venv && .venv/bin/pip install opensim==4.6 numpy\n")
        sys.exit(2)


# Muscle configurations: (name, F0 [N], l_opt [m], tendon slack [m], v_max [l_opt/s], mass [kg], slow-twitch ratio)
CONFIGS = [
    ("m1", 1000.0, 0.10, 0.20, 10.0, 0.40, 0.50),
    ("m2", 3000.0, 0.06, 0.30, 12.0, 1.20, 0.759),
    ("m3", 500.0, 0.12, 0.10, 8.0, 0.08, 0.20),
]
EXCITATIONS = [0.01, 0.25, 0.6, 1.0]
ACTIVATIONS = [0.01, 0.5, 1.0]
NORM_LENGTHS = [0.45, 0.5, 0.75, 1.0, 1.25, 1.5, 1.6, 1.8]
NORM_VELOCITIES = [-0.8, -0.3, -0.05, 0.0, 0.05, 0.3, 0.8]  # in l_opt*v_max per s; < 0 shortening
BODY_MASS_KG = 1.0

STATE_COLS = ["excitation", "activation", "normalized_fiber_length", "fiber_velocity_mps",
              "active_fiber_force_N", "passive_fiber_force_N", "mtu_force_N", "force_length",
              "optimal_fiber_length_m", "max_contraction_velocity_lopt_per_s", "mass_kg",
              "slow_twitch_fraction"]
RATE_COLS = ["activation_heat_W", "maintenance_heat_W", "shortening_heat_W", "work_rate_W", "total_W"]
# Compared quantities: (name, OpenSim key, bioloco key, compared only when floor does not bind)
TERMS = [
    ("activation", "act", "activation_heat_W", True),
    ("maintenance", "maint", "maintenance_heat_W", True),
    ("shortening", "short", "shortening_heat_W", True),
    ("work", "work", "work_rate_W", False),
    ("heat", "heat", "heat_W", False),
    ("total", "total", "total_W", False),
]
PROBES = {
    # name: (activation, maintenance, shortening, work, forbid_negative_total_power)
    "total": (True, True, True, True, True),
    "act": (True, False, False, False, True),
    "maint": (False, True, False, False, True),
    "short": (False, False, True, False, True),
    "short_raw": (False, False, True, False, False),
    "work": (False, False, False, True, True),
    "heat": (True, True, True, False, True),
}


def build_model(osim, cfg):
    name, F0, lopt, tsl, vmax, mass, ratio = cfg
    model = osim.Model()
    model.setName("crosscheck_" + name)
    body = osim.Body("slider_body", BODY_MASS_KG, osim.Vec3(0), osim.Inertia(0.01))
    model.addBody(body)
    joint = osim.SliderJoint("slider", model.getGround(), osim.Vec3(0), osim.Vec3(0),
                             body, osim.Vec3(0), osim.Vec3(0))
    model.addJoint(joint)
    mus = osim.Millard2012EquilibriumMuscle(name, F0, lopt, tsl, 0.0)
    mus.set_max_contraction_velocity(vmax)
    mus.set_ignore_tendon_compliance(True)  # fibre length/velocity follow the slider exactly
    mus.addNewPathPoint("origin", model.getGround(), osim.Vec3(0))
    mus.addNewPathPoint("insertion", body, osim.Vec3(0))
    model.addForce(mus)
    probes = {}
    for pname, (a_on, m_on, s_on, w_on, forbid) in PROBES.items():
        p = osim.Bhargava2004MuscleMetabolicsProbe(a_on, m_on, s_on, pname == "total", w_on)
        p.setName("bhargava_" + pname)
        p.set_report_total_metabolics_only(False)  # columns: TOTAL, BASAL, <muscle>
        p.set_forbid_negative_total_power(forbid)
        model.addProbe(p)
        # 7-argument addMuscle = provided muscle mass (use_provided_muscle_mass = true).
        p.addMuscle(name, ratio, 40.0, 133.0, 74.0, 111.0, mass)
        probes[pname] = p
    state = model.initSystem()
    for pname, p in probes.items():
        if not p.isUsingProvidedMass(name) or abs(p.getMuscleMass(name) - mass) > 0.0:
            raise RuntimeError(f"probe {pname}: muscle mass not provided as {mass}")
        if abs(p.getRatioSlowTwitchFibers(name) - ratio) > 0.0:
            raise RuntimeError(f"probe {pname}: ratio_slow_twitch_fibers not {ratio}")
    return model, state, joint.getCoordinate(), osim.Millard2012EquilibriumMuscle.safeDownCast(
        model.getMuscles().get(name)), probes


def probe_defaults(osim):
    p = osim.Bhargava2004MuscleMetabolicsProbe()
    return {
        "activation_rate_on": p.get_activation_rate_on(),
        "maintenance_rate_on": p.get_maintenance_rate_on(),
        "shortening_rate_on": p.get_shortening_rate_on(),
        "mechanical_work_rate_on": p.get_mechanical_work_rate_on(),
        "basal_rate_on": p.get_basal_rate_on(),
        "enforce_minimum_heat_rate_per_muscle": p.get_enforce_minimum_heat_rate_per_muscle(),
        "forbid_negative_total_power": p.get_forbid_negative_total_power(),
        "include_negative_mechanical_work": p.get_include_negative_mechanical_work(),
        "use_force_dependent_shortening_prop_constant": p.get_use_force_dependent_shortening_prop_constant(),
        "basal_coefficient": p.get_basal_coefficient(),
        "basal_exponent": p.get_basal_exponent(),
        "muscle_effort_scaling_factor": p.get_muscle_effort_scaling_factor(),
    }


def length_dependence_curve(osim):
    """Samples the default normalized_fiber_length_dependence_on_maintenance_rate curve."""
    p = osim.Bhargava2004MuscleMetabolicsProbe()
    f = p.get_normalized_fiber_length_dependence_on_maintenance_rate()
    xs = [-0.5, 0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5]
    out = []
    for x in xs:
        v = osim.Vector(1, x)
        out.append((x, f.calcValue(v)))
    return out


def g_bioloco(l):
    # Same as MetabolicEnergyModel::lengthFactor, for the curve comparison only.
    if l < 0.5:
        return 0.5
    if l < 1.0:
        return l
    if l < 1.5:
        return 3.0 - 2.0 * l
    return 0.0


def collect_cases(osim):
    cases = []
    for cfg in CONFIGS:
        name, F0, lopt, tsl, vmax, mass, ratio = cfg
        model, s, coord, mus, probes = build_model(osim, cfg)
        for u in EXCITATIONS:
            for a in ACTIVATIONS:
                for ln in NORM_LENGTHS:
                    for vn in NORM_VELOCITIES:
                        coord.setValue(s, tsl + ln * lopt, False)
                        coord.setSpeedValue(s, vn * vmax * lopt)
                        mus.setActivation(s, a)
                        model.realizeVelocity(s)
                        controls = model.getControls(s)
                        controls.set(0, u)
                        model.setControls(s, controls)
                        model.realizeDynamics(s)
                        row = {
                            "case": len(cases), "config": name,
                            "excitation": mus.getControl(s),
                            "activation": mus.getActivation(s),
                            "normalized_fiber_length": mus.getNormalizedFiberLength(s),
                            "fiber_velocity_mps": mus.getFiberVelocity(s),
                            "active_fiber_force_N": mus.getActiveFiberForce(s),
                            "passive_fiber_force_N": mus.getPassiveFiberForce(s),
                            "mtu_force_N": mus.getTendonForce(s),
                            "force_length": mus.getActiveForceLengthMultiplier(s),
                            "optimal_fiber_length_m": mus.getOptimalFiberLength(),
                            "max_contraction_velocity_lopt_per_s": mus.getMaxContractionVelocity(),
                            "mass_kg": mass,
                            "slow_twitch_fraction": ratio,
                        }
                        if abs(row["excitation"] - u) > 1e-15 or abs(row["activation"] - a) > 1e-15:
                            raise RuntimeError(f"state not applied: u={row['excitation']} a={row['activation']}")
                        for pname, p in probes.items():
                            out = p.getProbeOutputs(s)  # [TOTAL, BASAL, muscle]
                            row["os_" + pname] = out.get(2)
                            if pname == "total":
                                row["os_basal"] = out.get(1)
                                row["os_probe_TOTAL"] = out.get(0)
                        cases.append(row)
    return cases


def run_bioloco(exe, states_csv, rates_csv, model="opensim_bhargava2004"):
    cmd = [exe, "metabolics", "--input", states_csv, "--out", rates_csv, "--model", model]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        sys.stderr.write(res.stdout + res.stderr)
        raise RuntimeError("bioloco metabolics failed: " + " ".join(cmd))
    with open(rates_csv, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="results/metabolics_crosscheck", help="output folder")
    ap.add_argument("--bioloco", default="./build/tools/bioloco", help="path of the bioloco executable")
    ap.add_argument("--rtol", type=float, default=1e-6, help="relative tolerance (default 1e-6)")
    ap.add_argument("--atol", type=float, default=1e-9, help="absolute tolerance in W (default 1e-9)")
    ap.add_argument("--show", type=int, default=12, help="rows of the per-case table to print")
    args = ap.parse_args()

    exe = args.bioloco
    if not os.path.isabs(exe) and not os.path.exists(exe) and os.path.exists(os.path.join(REPO, exe)):
        exe = os.path.join(REPO, exe)
    if not os.path.exists(exe):
        sys.stderr.write(f"error: bioloco executable not found: {args.bioloco} (run bash tools/build.sh)\n")
        return 2
    exe = os.path.abspath(exe)

    osim = _import_opensim()
    osim.Logger.setLevelString("error")
    os.makedirs(args.out, exist_ok=True)

    defaults = probe_defaults(osim)
    curve = length_dependence_curve(osim)
    cases = collect_cases(osim)

    states_csv = os.path.join(args.out, "states.csv")
    rates_csv = os.path.join(args.out, "rates.csv")
    with open(states_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(STATE_COLS)
        for c in cases:
            w.writerow([repr(float(c[k])) for k in STATE_COLS])
    rates = run_bioloco(exe, states_csv, rates_csv)
    if len(rates) != len(cases):
        raise RuntimeError(f"bioloco returned {len(rates)} rows for {len(cases)} cases")

    # Negative control: the default "paper" preset (maintenance on a, total force in the shortening heat, no
    # negative work, no floors) must NOT pass; shows that the comparison can see a formula difference.
    paper = run_bioloco(exe, states_csv, os.path.join(args.out, "rates_paper.csv"), "paper")
    paper_max = max(abs(p["total_W"] - c["os_total"]) for p, c in zip(paper, cases))
    paper_over = sum(abs(p["total_W"] - c["os_total"]) > args.atol + args.rtol * abs(c["os_total"])
                     for p, c in zip(paper, cases))

    stats = {t[0]: {"n": 0, "max_abs": 0.0, "max_rel": 0.0, "worst": None, "fail": 0} for t in TERMS}
    n_floor = n_clamp = 0
    self_check_max = 0.0
    for c, r in zip(cases, rates):
        for k in STATE_COLS:  # the CSV round trip must be exact
            if r[k] != float(c[k]):
                raise RuntimeError(f"case {c['case']}: column {k} changed in the CSV round trip")
        r = dict(r)
        r["heat_W"] = r["activation_heat_W"] + r["maintenance_heat_W"] + r["shortening_heat_W"]
        m = c["mass_kg"]
        heat_clamped = c["os_act"] + c["os_maint"] + c["os_short"]
        c["floor_binds"] = int(heat_clamped < 1.0 * m)
        c["clamp_active"] = int(c["os_short"] != c["os_short_raw"])
        n_floor += c["floor_binds"]
        n_clamp += c["clamp_active"]
        # OpenSim's own consistency: total = max(A+M+S_clamped, m) + W.
        self_check_max = max(self_check_max, abs(max(heat_clamped, m) + c["os_work"] - c["os_total"]))
        for name, okey, bkey, skip_if_floor in TERMS:
            ref, val = c["os_" + okey], r[bkey]
            c["bl_" + okey] = val
            d = val - ref
            c["diff_" + okey] = d
            if skip_if_floor and c["floor_binds"]:
                c["cmp_" + okey] = 0
                continue
            c["cmp_" + okey] = 1
            st = stats[name]
            st["n"] += 1
            rel = abs(d) / abs(ref) if ref != 0 else (0.0 if d == 0 else math.inf)
            if abs(d) > st["max_abs"]:
                st["max_abs"], st["worst"] = abs(d), c["case"]
            if abs(ref) > args.atol:  # relative difference only where the reference is not ~0 W
                st["max_rel"] = max(st["max_rel"], rel)
            if abs(d) > args.atol + args.rtol * abs(ref):
                st["fail"] += 1

    # Per-case CSV.
    xcols = ["case", "config"] + STATE_COLS + ["os_basal", "floor_binds", "clamp_active", "os_short_raw"]
    for _, okey, _, _ in TERMS:
        xcols += ["os_" + okey, "bl_" + okey, "diff_" + okey, "cmp_" + okey]
    with open(os.path.join(args.out, "crosscheck.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(xcols)
        for c in cases:
            w.writerow([c[k] if isinstance(c[k], (int, str)) else repr(float(c[k])) for k in xcols])

    lines = []
    lines.append(f"OpenSim {osim.GetVersion() if hasattr(osim, 'GetVersion') else ''} "
                 f"Bhargava2004MuscleMetabolicsProbe vs bioloco --model opensim_bhargava2004")
    lines.append(f"bioloco: {exe}")
    lines.append("probe defaults: " + ", ".join(f"{k}={v}" for k, v in defaults.items()))
    gmax = max(abs(gv - g_bioloco(x)) for x, gv in curve)
    lines.append("maintenance length curve g (OpenSim default vs bioloco lengthFactor): "
                 + ", ".join(f"g({x:g})={gv:g}" for x, gv in curve) + f"; max |diff| = {gmax:.3g}")
    lines.append(f"cases: {len(cases)} ({len(CONFIGS)} muscles x {len(EXCITATIONS)} u x {len(ACTIVATIONS)} a x "
                 f"{len(NORM_LENGTHS)} l x {len(NORM_VELOCITIES)} v); OpenSim 1 W/kg floor binds in {n_floor}, "
                 f"negative-total clamp active in {n_clamp}")
    lines.append(f"OpenSim self-consistency |max(A+M+S,m)+W - total| max = {self_check_max:.3g} W")
    lines.append(f"basal (not part of the per-muscle rates): OpenSim {cases[0]['os_basal']:.17g} W for a "
                 f"{BODY_MASS_KG:g} kg model = {defaults['basal_coefficient']:g}*M^{defaults['basal_exponent']:g}")
    lines.append(f"negative control, bioloco --model paper vs the probe: max |d total| = {paper_max:.4g} W, "
                 f"{paper_over}/{len(cases)} totals over tolerance (expected: many)")
    lines.append("")
    # Per-case table (a selection: the first rows and the worst cases).
    n_spread = max(0, args.show // 2)
    show = [cases[i * len(cases) // n_spread + 7 * i % 97] for i in range(n_spread)] if n_spread else []
    worst = sorted(cases, key=lambda c: -abs(c["diff_total"]))[:max(0, args.show - len(show))]
    hdr = f"{'case':>5} {'mus':>3} {'u':>5} {'a':>5} {'l':>5} {'v[m/s]':>7} {'fl':>1}  " + \
          "  ".join(f"{t[0][:5]:>11}" for t in TERMS) + f"  {'max|diff|':>9}"
    lines.append("per-case (OpenSim value; max |bioloco - OpenSim| over compared terms):")
    lines.append(hdr)
    for c in show + [x for x in worst if x not in show]:
        md = max(abs(c["diff_" + t[1]]) for t in TERMS if c["cmp_" + t[1]])
        lines.append(f"{c['case']:>5} {c['config']:>3} {c['excitation']:>5.2f} {c['activation']:>5.2f} "
                     f"{c['normalized_fiber_length']:>5.2f} {c['fiber_velocity_mps']:>7.3f} {c['floor_binds']:>1}  "
                     + "  ".join(f"{c['os_' + t[1]]:>11.5g}" for t in TERMS) + f"  {md:>9.2g}")
    lines.append("")
    lines.append(f"{'term':<12} {'compared':>8} {'max abs diff [W]':>17} {'max rel diff':>13} "
                 f"{'worst case':>10} {'over tol':>8}")
    for name, _, _, _ in TERMS:
        st = stats[name]
        lines.append(f"{name:<12} {st['n']:>8} {st['max_abs']:>17.3e} {st['max_rel']:>13.3e} "
                     f"{str(st['worst']):>10} {st['fail']:>8}")
    lines.append(f"(tolerance |d| <= {args.atol:g} W + {args.rtol:g}*|OpenSim|; max rel diff = max |d|/|OpenSim| over "
                 f"|OpenSim| > {args.atol:g} W; activation/maintenance/shortening are not compared in the "
                 f"{n_floor} floor-bound cases, where OpenSim has no per-term split; their sum is in 'heat')")
    nfail = sum(st["fail"] for st in stats.values())
    ok = nfail == 0 and gmax <= 1e-12
    lines.append("RESULT: " + ("PASS" if ok else f"FAIL ({nfail} values over tolerance)"))
    text = "\n".join(lines)
    print(text)
    with open(os.path.join(args.out, "summary.txt"), "w") as f:
        f.write(text + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
