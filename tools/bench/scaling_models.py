#!/usr/bin/env python3
"""Writes the models of the cost-scaling benchmark (docs/benchmarks.md, "How cost grows").

The 3D humanoid (models/humanoid3d.yaml: 30 joint DOFs, 16 MTUs) with every MTU of its muscle set split into
COPIES identical MTUs of 1/COPIES of its maximum isometric force: the same dynamics (a Hill MTU's forces and
rates scale with F_max, so COPIES equal copies driven alike sum to the original), with COPIES times the MTU
elements and states. COPIES = 5 gives the issue's test model of 30 DOFs and 80 MTUs.

    python3 tools/bench/scaling_models.py --copies 5 --out /tmp/scaling
    ./build/tools/bioloco simulate /tmp/scaling/humanoid3d_80mtu.yaml \
        --controller models/controllers/humanoid3d_stand_pd.yaml --duration 2 --record-interval 0 --out /tmp/s80

Only the muscle-set file is rewritten; the model file is copied with its `muscles.set` pointing at the new set
(so every other path in it must stay valid from the output folder: the model has no other file references).
Needs PyYAML for reading; the files are written as plain YAML text.
"""
import argparse
import os
import sys

import yaml


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default="models/humanoid3d.yaml")
    ap.add_argument("--copies", type=int, default=5, help="MTUs per original MTU (default 5: 16 -> 80 MTUs)")
    ap.add_argument("--out", required=True, help="output folder")
    a = ap.parse_args()
    if a.copies < 1:
        sys.exit("--copies must be >= 1")

    model_text = open(a.model).read()
    model = yaml.safe_load(model_text)
    set_rel = model["muscles"]["set"]
    set_path = os.path.join(os.path.dirname(os.path.abspath(a.model)), set_rel)
    muscle_set = yaml.safe_load(open(set_path))
    legs = len(model["muscles"]["legs"])

    split = {}
    for name, m in muscle_set["muscles"].items():
        for k in range(a.copies):
            c = dict(m)
            c["max_isometric_force_N"] = m["max_isometric_force_N"] / a.copies
            if "mass_kg" in c:
                c["mass_kg"] = m["mass_kg"] / a.copies
            split[name if k == 0 else f"{name}{k + 1}"] = c
    muscle_set["muscles"] = split
    muscle_set["name"] = f"{muscle_set['name']}_x{a.copies}"
    n_mtus = len(split) * legs

    os.makedirs(a.out, exist_ok=True)
    set_name = f"gh2010_x{a.copies}.yaml"
    with open(os.path.join(a.out, set_name), "w") as f:
        f.write(f"# {os.path.basename(set_path)} with every MTU split into {a.copies} of 1/{a.copies} of its F_max "
                f"(tools/bench/scaling_models.py)\n")
        yaml.safe_dump(muscle_set, f, sort_keys=False, default_flow_style=None)
    model_name = f"humanoid3d_{n_mtus}mtu.yaml"
    out_text = model_text.replace(f"set: {set_rel}", f"set: {set_name}", 1)
    if out_text == model_text:
        sys.exit(f"{a.model}: no 'set: {set_rel}' line to rewrite")
    out_text = out_text.replace("name: humanoid3d\n", f"name: humanoid3d_{n_mtus}mtu\n", 1)
    with open(os.path.join(a.out, model_name), "w") as f:
        f.write(f"# {a.model} with {n_mtus} MTUs ({a.copies} per original MTU; tools/bench/scaling_models.py)\n")
        f.write(out_text)
    print(os.path.join(a.out, model_name))
    return 0


if __name__ == "__main__":
    sys.exit(main())
