#!/usr/bin/env bash
# Table 1 of Wang et al. 2012, regenerated from the shipped controllers (walking rows so far; running rows when their
# controllers exist). Simulates every controller of the list below for 20 s, validates each against its reference
# speed (bioloco validate; Bovi et al. 2011 walking curves in validation/data/), measures its spatiotemporal gait
# (stride time, cadence, step length, stance %) against validation/data/spatiotemporal_reference.csv (Bovi et al.
# 2011 Gait & Posture 33(1):6-13, interpolated in speed; Hamner & Delp 2013 J Biomech 46(4):780-787 for running),
# runs the push trials of tools/push_trials.py (N seeded 20 s walks with random 100 N, 0.4 s trunk pushes per row,
# and a force sweep on nwalk), and writes (tools/table1_report.py) docs/table1.md, docs/table1.html (one
# self-contained page) and docs/figures/table1_cot.png (cost of transport vs speed) with the paper's numbers beside
# ours. A controller file that does not exist yet, a run that falls, a result without complete cycles or without a
# human reference at its speed is listed with the reason; the table still comes out.
# Usage: bash tools/table1.sh [OUT_DIR=results/table1]   (needs a build: bash tools/build.sh, or BIOLOCO_BIN=...)
# Environment: BIOLOCO_BIN (default ./build/tools/bioloco); TABLE1_PUSH_TRIALS (trials per push set, default 20;
# 0 skips the push trials); TABLE1_PUSH_SWEEP (extra push forces in N for nwalk, default "10 25 50").
# The figure needs matplotlib: python3's, else .venv/bin/python's (python3 -m venv .venv && .venv/bin/pip install
# matplotlib); without it the report says the figure was not regenerated.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/table1}
bin=${BIOLOCO_BIN:-./build/tools/bioloco}
export BIOLOCO_BIN=$bin
push_trials=${TABLE1_PUSH_TRIALS:-20}
push_sweep=${TABLE1_PUSH_SWEEP:-10 25 50}
mkdir -p "$out"
# name | model | controller | reference | paper hip knee ankle average (Table 1; the paper's fwalk average is printed
# as 1.28 although its three scores average 1.53)
rows=(
  "swalk|models/gh2010_walker.yaml|models/controllers/swalk_1.0.yaml|walk-1.0|0.41 1.28 1.41 1.04"
  "nwalk|models/gh2010_walker.yaml|models/controllers/walk_1.25_default.yaml|walk-1.25|0.43 1.79 1.34 1.19"
  "mintorque|models/gh2010_walker.yaml|models/controllers/mintorque_1.25.yaml|walk-1.25|1.35 1.79 4.32 2.49"
  "minact|models/gh2010_walker.yaml|models/controllers/minact_1.25.yaml|walk-1.25|1.51 3.20 3.74 2.82"
  "fwalk|models/gh2010_walker.yaml|models/controllers/fwalk_1.5.yaml|walk-1.5|0.79 2.53 1.28 1.28"
  "vfwalk|models/gh2010_walker.yaml|models/controllers/vfwalk_1.75.yaml|walk-1.75|1.31 3.19 1.69 2.06"
)
validated=() skipped=()
for r in "${rows[@]}"; do
  IFS='|' read -r name model controller reference paper <<< "$r"
  if [ ! -f "$controller" ]; then skipped+=("$name: $controller not optimized yet"); continue; fi
  echo "[table1] $name: simulating $controller (20 s)"
  if ! $bin simulate "$model" --controller "$controller" --duration 20 --out "$out/$name" > "$out/$name.log" 2>&1; then
    skipped+=("$name: simulation failed: $(tail -1 "$out/$name.log")"); continue
  fi
  if grep -q "^fell: true" "$out/$name/summary.yaml"; then
    skipped+=("$name: fell ($(grep '^reason:' "$out/$name/summary.yaml" | cut -d' ' -f2-))"); continue
  fi
  echo "[table1] $name: validating against $reference"
  if ! $bin validate "$out/$name" --reference "$reference" --report "$out/${name}_report" --no-plots \
        > "$out/${name}_validate.log" 2>&1 || [ ! -s "$out/${name}_report/table.csv" ] ||
        [ "$(wc -l < "$out/${name}_report/table.csv")" -lt 2 ]; then
    skipped+=("$name: no score ($(tail -1 "$out/${name}_validate.log"))"); continue
  fi
  validated+=("$name|$model|$controller|$reference|$paper")
done

pushes=()
if [ "$push_trials" -gt 0 ]; then
  for v in "${validated[@]}"; do
    IFS='|' read -r name model controller reference paper <<< "$v"
    case "$reference" in walk-*) ;; *) continue ;; esac   # the paper pushes its runners with 50 N: not yet here
    forces=100
    [ "$name" = nwalk ] && forces="$push_sweep 100"
    for force in $forces; do
      echo "[table1] $name: $push_trials push trials, ${force} N for 0.4 s"
      d="$out/push/${name}_${force}N"
      if python3 tools/push_trials.py "$model" "$controller" --trials "$push_trials" --force "$force" \
            --push-duration 0.4 --name "$name" --out "$d" > "$out/push_${name}_${force}N.log" 2>&1; then
        pushes+=("$d")
      else
        skipped+=("$name: push trials at ${force} N failed: $(tail -1 "$out/push_${name}_${force}N.log")")
      fi
    done
  done
fi

# The paper's experiments (§6): name | model | controller | the paper's outcome. Each is simulated 20 s and measured
# against nwalk by tools/table1_report.py (minimum stance knee flexion, stance knee extension moment, ...).
experiments=(
  "HAM weak (50 %, continuation stage 1)|@HAM:0.5|models/controllers/weak_ham_0.5_1.25.yaml|(intermediate)"
  "HAM weak (35 %, continuation stage 2)|@HAM:0.35|models/controllers/weak_ham_0.35_1.25.yaml|(intermediate)"
  "HAM weak|models/gh2010_walker_weak_ham.yaml|models/controllers/weak_ham_1.25.yaml|knee hyperextension: minimum knee flexion 2 deg vs 9 deg in nwalk"
  "GAS+SOL weak|models/gh2010_walker_weak_gas_sol.yaml|models/controllers/weak_gas_sol_1.25.yaml|mild crouch (more stance knee flexion)"
  "VAS weak (30 %, continuation stage)|@VAS:0.3|models/controllers/weak_vas_0.3_1.25.yaml|(intermediate)"
  "VAS weak (25 %, continuation stage)|@VAS:0.25|models/controllers/weak_vas_0.25_1.25.yaml|(intermediate)"
  "VAS weak|models/gh2010_walker_weak_vas.yaml|models/controllers/weak_vas_1.25.yaml|quadriceps avoidance (less stance knee extension moment)"
  "ablation: no activation dynamics, no delays|models/gh2010_walker_no_activation_dynamics.yaml|models/controllers/ablation_1.25.yaml|ankle torque builds too fast, short steps"
)
exps=()
for e in "${experiments[@]}"; do
  IFS='|' read -r ename emodel econtroller eoutcome <<< "$e"
  tag=$(echo "$ename" | tr -c 'A-Za-z0-9' '_')
  if [ ! -f "$econtroller" ]; then skipped+=("$ename: $econtroller not optimized yet"); continue; fi
  if [[ "$emodel" == @* ]]; then   # the default walker with one MTU type's F0 scaled (a scenario's strength:)
    IFS=':' read -r etype efactor <<< "${emodel#@}"
    emodel="$out/model_$tag.yaml"
    sed -e "s|set: muscles/|set: $PWD/models/muscles/|" -e "/^muscles:/a\  strength: {$etype: $efactor}" \
      models/gh2010_walker.yaml > "$emodel"
  fi
  echo "[table1] experiment $ename: simulating $econtroller (20 s)"
  if $bin simulate "$emodel" --controller "$econtroller" --duration 20 --out "$out/exp_$tag" > "$out/exp_$tag.log" 2>&1 ||
     grep -q "^status: fell" "$out/exp_$tag/summary.yaml" 2>/dev/null; then
    exps+=("$ename|$out/exp_$tag|$eoutcome")
  else
    skipped+=("$ename: simulation failed: $(tail -1 "$out/exp_$tag.log")")
  fi
done

py=python3
python3 -c 'import matplotlib' 2>/dev/null || { [ -x .venv/bin/python ] && py=.venv/bin/python; }
$py tools/table1_report.py "$out" "${validated[@]/#/V:}" "${skipped[@]/#/S:}" "${pushes[@]/#/P:}" "${exps[@]/#/E:}"
