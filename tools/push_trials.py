#!/usr/bin/env python3
"""Push robustness, measured: N seeded walks of one controller with random pushes on the trunk, and the share that
survive (the paper's §6 push experiment: Wang et al. 2012 push the walkers with 100 N for 0.4 s on the torso).

For trial k (seed = first seed + k) it writes OUT/seed_K/composition.yaml, a bioloco-composition/1 file with
  components: the controller file (type reflex, absolute path) and one `push` component on body `hat` at station
              (0, 0.35, 0) m, FORCE N for DURATION s, `random: {seed: K, first_s, last_s, interval_s, directions_deg}`
              (plugin/bioloco/control/BodyPush.h: start times first_s + sum of U(interval) up to last_s, each
              direction drawn uniformly from the list, from a 64-bit Mersenne twister seeded by K);
  initial_state: the controller file's own block, copied (a composition's initial_state is what the simulation
              uses),
then runs `bioloco simulate MODEL --controller composition.yaml --duration T --out OUT/seed_K` and reads its
summary.yaml (fell, fall_time_s, reason). A trial survives when the walker has not fallen after T s. The push
schedule of each trial is recomputed here with the same generator (mt19937_64, checked against the C++ standard's
10000th output) so the report can say which push a fall followed.

Inputs:  MODEL and CONTROLLER (a bioloco-controller/1 file with an initial_state block); the bioloco binary from
         $BIOLOCO_BIN or ./build/tools/bioloco; options below.
Outputs: OUT/trials.csv (seed, survived, end_s and reason of a trial that fell or whose integration failed,
         every push as start_s@direction_deg, the last push before the end and how many came before it) and
         OUT/summary.csv (one row: name, model, controller, push force, duration, body, station, schedule, trials,
         seeds, pushes, survivors, share with its 95 % Wilson interval, trials that ended within 2.5 s of their first
         push (a fall after a push is detected 1.1-2.3 s later here),
         integrator failures, median end time), read by tools/table1.sh. A trial whose integration fails
         (status unstable) counts as not surviving. Paths in the outputs are as given on the command line.

Usage (from the repository root):
  python3 tools/push_trials.py models/gh2010_walker.yaml models/controllers/walk_1.25_default.yaml \\
      [--trials 20] [--first-seed 1] [--duration 20] [--force 100] [--push-duration 0.4] [--out results/push/NAME]
"""
import argparse, csv, math, os, subprocess, sys

MASK64 = (1 << 64) - 1


class MT19937_64:
    """std::mt19937_64 (the C++ standard's parameters), raw 64-bit outputs."""

    def __init__(self, seed):
        self.mt = [0] * 312
        self.mt[0] = seed & MASK64
        for i in range(1, 312):
            self.mt[i] = (6364136223846793005 * (self.mt[i - 1] ^ (self.mt[i - 1] >> 62)) + i) & MASK64
        self.i = 312

    def __call__(self):
        if self.i >= 312:
            for k in range(312):
                y = (self.mt[k] & 0xFFFFFFFF80000000) | (self.mt[(k + 1) % 312] & 0x7FFFFFFF)
                v = self.mt[(k + 156) % 312] ^ (y >> 1)
                if y & 1:
                    v ^= 0xB5026F5AA96619E9
                self.mt[k] = v
            self.i = 0
        x = self.mt[self.i]
        self.i += 1
        x ^= (x >> 29) & 0x5555555555555555
        x ^= (x << 17) & 0x71D67FFFEDA60000
        x ^= (x << 37) & 0xFFF7EEE000000000
        x ^= x >> 43
        return x & MASK64


def _check_generator():
    g = MT19937_64(5489)
    for _ in range(9999):
        g()
    assert g() == 9981545732273789042, "mt19937_64 does not match the C++ standard"


def push_schedule(seed, first_s, last_s, interval, directions):
    """The pushes BodyPush.cpp draws for `random:` (same order of draws: direction, then the next interval)."""
    g = MT19937_64(seed)
    uniform = lambda: (g() >> 11) * (1.0 / 9007199254740992.0)
    pushes, t = [], first_s
    while t <= last_s:
        k = min(len(directions) - 1, int(uniform() * len(directions)))
        pushes.append((t, directions[k]))
        t += interval[0] + (interval[1] - interval[0]) * uniform()
    return pushes


def initial_state_block(controller):
    """The controller file's top-level `initial_state:` block, as text (its lines up to the next top-level key)."""
    lines, inside = [], False
    for line in open(controller):
        if line.startswith("initial_state:"):
            inside = True
        elif inside and line.strip() and not line[0].isspace() and not line.lstrip().startswith("#"):
            break
        if inside:
            lines.append(line.rstrip("\n"))
    if not lines:
        raise SystemExit("push_trials: %s has no top-level initial_state block" % controller)
    return "\n".join(lines).rstrip() + "\n"


def summary(path):
    d = {}
    for line in open(path):
        if ":" in line and not line.startswith("#"):
            k, v = line.split(":", 1)
            d[k.strip()] = v.strip().strip('"')
    return d


def wilson(k, n, z=1.96):
    if n == 0:
        return 0.0, 0.0
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, c - h), min(1.0, c + h)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("model")
    ap.add_argument("controller")
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--force", type=float, default=100.0, help="N")
    ap.add_argument("--push-duration", type=float, default=0.4, help="s")
    ap.add_argument("--first", type=float, default=2.0, help="first push start, s")
    ap.add_argument("--last", type=float, default=18.0, help="no push starts after this, s")
    ap.add_argument("--interval", type=float, nargs=2, default=[2.0, 4.0], help="s between push starts")
    ap.add_argument("--directions", type=float, nargs="+", default=[0.0, 180.0], help="deg, 0 forward")
    ap.add_argument("--body", default="hat")
    ap.add_argument("--station", type=float, nargs=3, default=[0.0, 0.35, 0.0], help="m, in the body frame")
    ap.add_argument("--name", help="row name in the report (default: the controller file's stem)")
    ap.add_argument("--out", help="default results/push/NAME")
    a = ap.parse_args()
    _check_generator()
    name = a.name or os.path.splitext(os.path.basename(a.controller))[0]
    out = a.out or os.path.join("results", "push", name)
    binary = os.environ.get("BIOLOCO_BIN", "./build/tools/bioloco")
    controller_abs = os.path.abspath(a.controller)
    init = initial_state_block(a.controller)
    os.makedirs(out, exist_ok=True)
    fmt = lambda x: "%g" % x
    rows = []
    for k in range(a.first_seed, a.first_seed + a.trials):
        d = os.path.join(out, "seed_%d" % k)
        os.makedirs(d, exist_ok=True)
        comp = os.path.join(d, "composition.yaml")
        with open(comp, "w") as f:
            f.write("# push trial %d of tools/push_trials.py\nformat: bioloco-composition/1\nname: %s_push_%d\n"
                    "components:\n  - {type: reflex, file: %s}\n  - type: push\n    body: %s\n"
                    "    station_m: [%s]\n    force_N: %s\n    duration_s: %s\n"
                    "    random: {seed: %d, first_s: %s, last_s: %s, interval_s: [%s], directions_deg: [%s]}\n"
                    % (k, name, k, controller_abs, a.body, ", ".join(map(fmt, a.station)), fmt(a.force),
                       fmt(a.push_duration), k, fmt(a.first), fmt(a.last), ", ".join(map(fmt, a.interval)),
                       ", ".join(map(fmt, a.directions))))
            f.write(init)
        pushes = push_schedule(k, a.first, a.last, a.interval, a.directions)
        res = os.path.join(d, "result")
        log = os.path.join(d, "simulate.log")
        with open(log, "w") as lf:
            rc = subprocess.call([binary, "simulate", a.model, "--controller", comp, "--duration", fmt(a.duration),
                                  "--out", res], stdout=lf, stderr=subprocess.STDOUT)
        sp = os.path.join(res, "summary.yaml")
        if not os.path.exists(sp):   # bioloco exits 1 on an integrator failure but still writes its summary
            last = open(log).read().strip().splitlines()[-1:] or ["?"]
            raise SystemExit("push_trials: seed %d: simulation failed (rc %d): %s" % (k, rc, last[0]))
        s = summary(sp)
        fell = s.get("fell") == "true"
        unstable = not fell and s.get("status") != "ok"     # e.g. an integrator failure: not a survival either
        t_end = float(s.get("fall_time_s", 0)) if fell else float(s.get("simulated_time_s", 0)) if unstable else None
        before = [p for p in pushes if t_end is not None and p[0] <= t_end]
        reason = "fell" if fell else ("%s: %s" % (s.get("status"), s.get("reason", "").split(":")[0]) if unstable else "")
        rows.append({"seed": k, "survived": int(t_end is None),
                     "end_s": "%.2f" % t_end if t_end is not None else "", "reason": reason,
                     "pushes": " ".join("%.2f@%g" % p for p in pushes),
                     "last_push_before_end": ("%.2f@%g" % before[-1]) if before else "",
                     "pushes_before_end": len(before) if t_end is not None else len(pushes)})
        print("[push_trials] %s seed %d: %s" % (name, k, ("%s at %.2f s after %d push(es)" % (
            reason, t_end, len(before))) if t_end is not None else "survived %g s" % a.duration), flush=True)
    with open(os.path.join(out, "trials.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    n, k = len(rows), sum(r["survived"] for r in rows)
    lo, hi = wilson(k, n)
    summ = {"name": name, "model": a.model, "controller": a.controller, "force_N": fmt(a.force),
            "duration_s": fmt(a.push_duration), "body": a.body, "station_m": " ".join(map(fmt, a.station)),
            "schedule": "first %gs, every U(%g, %g) s up to %g s, directions %s deg" % (
                a.first, a.interval[0], a.interval[1], a.last, "/".join(map(fmt, a.directions))),
            "simulated_s": fmt(a.duration), "trials": n, "first_seed": a.first_seed, "last_seed": a.first_seed + n - 1,
            "pushes": sum(len(r["pushes"].split()) for r in rows), "survived": k, "share": "%.3f" % (k / n),
            "ci95_lo": "%.3f" % lo, "ci95_hi": "%.3f" % hi,
            "ended_within_2.5s_of_first_push": sum(1 for r in rows if not r["survived"] and float(r["end_s"]) <=
                                                   float(r["pushes"].split()[0].split("@")[0]) + 2.5),
            "integrator_failures": sum(1 for r in rows if r["reason"].startswith("unstable")),
            "median_end_s": "%.2f" % sorted(float(r["end_s"]) for r in rows if r["end_s"])[(n - k) // 2] if k < n else ""}
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summ.keys()), lineterminator="\n")
        w.writeheader()
        w.writerow(summ)
    print("[push_trials] %s, %s N for %s s: %d of %d survived %g s (%.0f %%, 95 %% CI %.0f-%.0f %%); %s/summary.csv"
          % (name, fmt(a.force), fmt(a.push_duration), k, n, a.duration, 100.0 * k / n, 100 * lo, 100 * hi, out))


if __name__ == "__main__":
    main()
