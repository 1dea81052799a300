#!/usr/bin/env python3
"""Check `bioloco export --format mot|sto|vtp` against OpenSim 4.6.

What it checks
--------------
1. OpenSim 4.6 reads the files: `opensim.TimeSeriesTable` loads RESULT.mot and RESULT.sto (STOFileAdapter);
   the .mot says inDegrees=yes.
2. Columns: the .mot has `pelvis_tilt pelvis_tx pelvis_ty hip_flexion_r knee_angle_r ankle_angle_r
   hip_flexion_l knee_angle_l ankle_angle_l`; the .sto has, per MTU of the time series,
   /forceset/NAME/{activation, fiber_length, normalized_fiber_length, tendon_force}.
3. Values against timeseries.csv, every row: pelvis_tilt = -trunk_pitch, hip_flexion = 180 - phi_hip,
   knee_angle = -(180 - phi_knee), ankle_angle = 90 - phi_ankle (deg), pelvis_tx/ty (m); activation = NAME_a,
   normalized_fiber_length = NAME_lCE_norm, fiber_length = NAME_lCE_norm * l_opt, tendon_force = NAME_F_N.
4. Conventions in OpenSim's own kinematics: an OpenSim model of the GH2010 walker is built here (HAT on a
   PlanarJoint [pelvis_tilt, pelvis_tx, pelvis_ty], thighs, shanks, feet on PinJoints about z named like the
   .mot columns; segment lengths 0.5 m, heel -0.04 m and ball +0.16 m from the ankle, from
   models/gh2010_walker.yaml), every .mot row is applied (degrees -> rad), and the heel and ball positions
   OpenSim computes are compared with the contact points of the ParaView frames (`--format vtp`) that bioloco
   computed with Simbody. Agreement means the .mot drives an OpenSim sagittal gait model into the same poses.
Pass: |difference| <= 1e-6 (values written with 10 significant digits) and <= 1e-6 m for positions.

A 3D result (a model with a free pelvis, e.g. models/humanoid3d.yaml: its .mot has `pelvis_list`) is checked
instead by `check_3d`:
1. OpenSim 4.6 reads the .mot (`opensim.TimeSeriesTable`), inDegrees=yes, as many rows as timeseries.csv with the
   same times.
2. Columns: `pelvis_tilt pelvis_list pelvis_rotation pelvis_tx pelvis_ty pelvis_tz`, then every coordinate of the
   model file under its `clinical_name` (Hamner et al. 2010's OpenSim names; the neck has none there), in order.
3. Values, every row and column, against the recorded timeseries columns: q = (phi - offset)/sign in degrees from
   NAME_deg (offset, sign from the model file's coordinates), NAME_m for translations.
4. The pelvis columns in OpenSim's own kinematics: a model with Hamner's ground_pelvis CustomJoint (rotations
   pelvis_tilt about z, pelvis_list about x, pelvis_rotation about y; translations pelvis_tx/ty/tz along x, y, z
   of ground) is driven by every .mot row; the pelvis orientation and origin OpenSim computes are compared with
   the recorded root quaternion (root_qw..qz) and position (root_x/y/z_m).
The Hamner 2010 OpenSim model itself is not used (not available offline here): this is a reading, column and
values check, not a check of the whole 3D pose in Hamner's model.

Usage: .venv/bin/python validation/opensim_export_check.py RESULT_DIR [--bioloco build/tools/bioloco]
Writes the exports to RESULT_DIR/opensim_check/ and prints a summary; exit status 0 when everything passes.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import opensim as osim
import yaml


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = [[float(x) for x in r] for r in rows[1:] if r]
    return {name: [r[i] for r in data] for i, name in enumerate(header)}, len(data)


def table_columns(table):
    labels = list(table.getColumnLabels())
    cols = {}
    for i, name in enumerate(labels):
        col = table.getDependentColumnAtIndex(i)
        cols[name] = [col[k] for k in range(table.getNumRows())]
    return labels, cols, list(table.getIndependentColumn())


def build_walker():
    """The GH2010 walker's kinematic tree in OpenSim (masses irrelevant here)."""
    m = osim.Model()
    m.setName("gh2010_walker_kinematics")
    ground = m.getGround()

    def body(name):
        b = osim.Body(name, 1.0, osim.Vec3(0), osim.Inertia(0.1, 0.1, 0.1))
        m.addBody(b)
        return b

    hat = body("hat")
    planar = osim.PlanarJoint("hat_planar", ground, osim.Vec3(0), osim.Vec3(0), hat, osim.Vec3(0), osim.Vec3(0))
    for k, n in enumerate(["pelvis_tilt", "pelvis_tx", "pelvis_ty"]):
        planar.upd_coordinates(k).setName(n)
    m.addJoint(planar)
    for s in ["r", "l"]:
        thigh, shank, foot = body("thigh_" + s), body("shank_" + s), body("foot_" + s)
        for name, parent, child, y in [("hip_" + s, hat, thigh, 0.0), ("knee_" + s, thigh, shank, -0.5),
                                       ("ankle_" + s, shank, foot, -0.5)]:
            j = osim.PinJoint(name, parent, osim.Vec3(0, y, 0), osim.Vec3(0), child, osim.Vec3(0), osim.Vec3(0))
            m.addJoint(j)
        m.getJointSet().get("hip_" + s).upd_coordinates(0).setName("hip_flexion_" + s)
        m.getJointSet().get("knee_" + s).upd_coordinates(0).setName("knee_angle_" + s)
        m.getJointSet().get("ankle_" + s).upd_coordinates(0).setName("ankle_angle_" + s)
        for point, x in [("heel_" + s, -0.04), ("ball_" + s, 0.16)]:
            m.addMarker(osim.Marker(point, foot, osim.Vec3(x, 0, 0)))
    m.finalizeConnections()
    return m


def vtp_contacts(path):
    """Contact-point positions (Verts) of one bioloco .vtp frame, in file order (heel_r ball_r heel_l ball_l)."""
    root = ET.parse(path).getroot()
    piece = root.find("PolyData/Piece")
    pts = [float(x) for x in piece.find("Points/DataArray").text.split()]
    conn = [int(x) for x in piece.find("Verts/DataArray[@Name='connectivity']").text.split()]
    return [pts[3 * i:3 * i + 3] for i in conn]


def find_model(result):
    """The model file named in RESULT/summary.yaml (as written, or from the result folder's parents, or the repo)."""
    with open(os.path.join(result, "summary.yaml")) as f:
        path = yaml.safe_load(f)["model"]
    candidates = [path]
    d = os.path.abspath(result)
    while True:
        candidates.append(os.path.join(d, path))
        if os.path.dirname(d) == d:
            break
        d = os.path.dirname(d)
    candidates.append(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", path))
    for c in candidates:
        if os.path.exists(c):
            return c
    raise SystemExit("model %s of %s not found" % (path, result))


def quat_matrix(w, x, y, z):
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def build_pelvis():
    """Hamner's (gait2392's) ground_pelvis joint: a CustomJoint, rotations about z, x, y, translations x, y, z."""
    m = osim.Model()
    m.setName("ground_pelvis_only")
    pelvis = osim.Body("pelvis", 1.0, osim.Vec3(0), osim.Inertia(0.1, 0.1, 0.1))
    m.addBody(pelvis)
    st = osim.SpatialTransform()
    axes = [("pelvis_tilt", (0, 0, 1)), ("pelvis_list", (1, 0, 0)), ("pelvis_rotation", (0, 1, 0)),
            ("pelvis_tx", (1, 0, 0)), ("pelvis_ty", (0, 1, 0)), ("pelvis_tz", (0, 0, 1))]
    for k, (name, axis) in enumerate(axes):
        ta = st.updTransformAxis(k)
        names = osim.ArrayStr()
        names.append(name)
        ta.setCoordinateNames(names)
        ta.setAxis(osim.Vec3(*axis))
        ta.set_function(osim.LinearFunction(1.0, 0.0))
    j = osim.CustomJoint("ground_pelvis", m.getGround(), osim.Vec3(0), osim.Vec3(0), pelvis, osim.Vec3(0),
                         osim.Vec3(0), st)
    m.addJoint(j)
    m.finalizeConnections()
    return m


def check_3d(a, mot, ts, n):
    """Reading, columns and values of a 3D model's .mot (see the module docstring)."""
    failures, worst = [], {}

    def check(what, got, want, tol=a.tol):
        d = abs(got - want)
        worst[what] = max(worst.get(what, 0.0), d)
        if not d <= tol:
            failures.append("%s: %.10g vs %.10g" % (what, got, want))

    with open(find_model(a.result)) as f:
        model = yaml.safe_load(f)
    mt = osim.TimeSeriesTable(mot)
    if mt.getTableMetaDataAsString("inDegrees") != "yes":
        failures.append("mot inDegrees=%s" % mt.getTableMetaDataAsString("inDegrees"))
    labels, cols, time = table_columns(mt)
    coords = model["coordinates"]
    root = [b["name"] for b in model["bodies"] if b["parent"] == "ground"][0]
    expected = []
    for c in coords:
        if c["body"] == root and "pelvis_tilt" not in expected:
            expected += ["pelvis_tilt", "pelvis_list", "pelvis_rotation"]
        expected.append(c.get("clinical_name", c["name"]))
    if labels != expected:
        failures.append("mot columns %s" % labels)
    joint = [c for c in coords if c["body"] != root]
    if len(time) != n:
        failures.append("mot rows %d vs %d" % (len(time), n))
    for i in range(min(n, len(time))):
        check("time", time[i], ts["time_s"][i], 1e-9)
        for c in coords:
            name = c.get("clinical_name", c["name"])
            if c.get("type", "rotational") == "translational":
                want = ts[c["name"] + "_m"][i]
            else:
                want = (ts[c["name"] + "_deg"][i] - c.get("offset_deg", 0.0)) / c.get("sign", 1)
            check("coordinates (deg, m), %d columns" % len(coords), cols[name][i], want)
    # Pelvis orientation and position in OpenSim's kinematics vs the recorded root.
    pm = build_pelvis()
    state = pm.initSystem()
    cs = pm.getCoordinateSet()
    body = pm.getBodySet().get("pelvis")
    max_list = 0.0
    for i in range(min(n, len(time))):
        for name in ("pelvis_tilt", "pelvis_list", "pelvis_rotation"):
            cs.get(name).setValue(state, math.radians(cols[name][i]), False)
        for name in ("pelvis_tx", "pelvis_ty", "pelvis_tz"):
            cs.get(name).setValue(state, cols[name][i], False)
        pm.realizePosition(state)
        X = body.getTransformInGround(state)
        R = np.array([[X.R().get(r, k) for k in range(3)] for r in range(3)])
        Rrec = quat_matrix(ts["root_qw"][i], ts["root_qx"][i], ts["root_qy"][i], ts["root_qz"][i])
        # Rotation angle between them: |Q - I|_F = 2*sqrt(2)*sin(angle/2) (no acos near 1).
        ang = 2 * math.asin(min(1.0, np.linalg.norm(Rrec.T @ R - np.eye(3)) / (2 * math.sqrt(2))))
        check("pelvis orientation in OpenSim (rad)", ang, 0.0, 1e-7)
        for k, axis in enumerate("xyz"):
            check("pelvis origin in OpenSim (m)", X.p().get(k), ts["root_%s_m" % axis][i], 1e-6)
        max_list = max(max_list, abs(cols["pelvis_list"][i]), abs(cols["pelvis_rotation"][i]))
    print("OpenSim %s: %d rows, %s; .mot time + %d coordinate columns (%d joint DOFs + 6 pelvis), inDegrees=%s" %
          (osim.__version__, n, model["name"], len(labels), len(joint), mt.getTableMetaDataAsString("inDegrees")))
    print("  columns: %s" % " ".join(labels))
    print("  max |pelvis_list|, |pelvis_rotation| (deg) %.3g" % max_list)
    for k in sorted(worst):
        print("  max |difference| %-44s %.3g" % (k, worst[k]))
    if failures:
        print("FAIL (%d): %s" % (len(failures), "; ".join(failures[:10])))
        return 1
    print("PASS")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("result")
    ap.add_argument("--bioloco", default=os.path.join(os.path.dirname(__file__), "..", "build", "tools", "bioloco"))
    ap.add_argument("--tol", type=float, default=1e-6)
    a = ap.parse_args()
    out = os.path.join(a.result, "opensim_check")
    os.makedirs(out, exist_ok=True)
    mot, sto, pvd = (os.path.join(out, "walk." + e) for e in ("mot", "sto", "pvd"))
    for fmt, path in (("mot", mot), ("sto", sto), ("vtp", pvd)):
        subprocess.run([a.bioloco, "export", a.result, "--format", fmt, "--out", path], check=True)
    ts, n = read_csv(os.path.join(a.result, "timeseries.csv"))
    if "pelvis_list" in osim.TimeSeriesTable(mot).getColumnLabels():
        return check_3d(a, mot, ts, n)
    failures = []
    worst = {}

    def check(what, got, want, tol=a.tol):
        d = abs(got - want)
        worst[what] = max(worst.get(what, 0.0), d)
        if not d <= tol:
            failures.append("%s: %.10g vs %.10g" % (what, got, want))

    # 1-3: .mot
    mt = osim.TimeSeriesTable(mot)
    in_degrees = mt.getTableMetaDataAsString("inDegrees")
    if in_degrees != "yes":
        failures.append("mot inDegrees=%s" % in_degrees)
    labels, cols, time = table_columns(mt)
    expected = ["pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "knee_angle_r", "ankle_angle_r",
                "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]
    if labels != expected:
        failures.append("mot columns %s" % labels)
    if len(time) != n:
        failures.append("mot rows %d vs %d" % (len(time), n))
    for i in range(min(n, len(time))):
        check("mot time", time[i], ts["time_s"][i], 1e-9)
        check("pelvis_tilt", cols["pelvis_tilt"][i], -ts["trunk_pitch_deg"][i])
        check("pelvis_tx", cols["pelvis_tx"][i], ts["pelvis_tx_m"][i])
        check("pelvis_ty", cols["pelvis_ty"][i], ts["pelvis_ty_m"][i])
        for s in ("_r", "_l"):
            check("hip_flexion", cols["hip_flexion" + s][i], 180 - ts["hip" + s + "_deg"][i])
            check("knee_angle", cols["knee_angle" + s][i], -(180 - ts["knee" + s + "_deg"][i]))
            check("ankle_angle", cols["ankle_angle" + s][i], 90 - ts["ankle" + s + "_deg"][i])
    # .sto
    st = osim.TimeSeriesTable(sto)
    slabels, scols, stime = table_columns(st)
    lopt = {"SOL": 0.04, "TA": 0.06, "GAS": 0.05, "VAS": 0.08, "HAM": 0.10, "GLU": 0.11, "HFL": 0.11, "RF": 0.08}
    mtus = [c[:-2] for c in ts if c.endswith("_a") and c[:-2] + "_lCE_norm" in ts]
    want_labels = ["/forceset/%s/%s" % (m, q) for m in mtus
                   for q in ("activation", "fiber_length", "normalized_fiber_length", "tendon_force")]
    if slabels != want_labels:
        failures.append("sto columns differ: %s ..." % slabels[:4])
    for m in mtus:
        lo = lopt.get(m.split("_")[0])
        for i in range(n):
            check("activation", scols["/forceset/%s/activation" % m][i], ts[m + "_a"][i])
            check("normalized_fiber_length", scols["/forceset/%s/normalized_fiber_length" % m][i], ts[m + "_lCE_norm"][i])
            if lo is not None:
                check("fiber_length", scols["/forceset/%s/fiber_length" % m][i], lo * ts[m + "_lCE_norm"][i])
            f = ts[m + "_F_N"][i]
            check("tendon_force", scols["/forceset/%s/tendon_force" % m][i], f, a.tol * max(1.0, abs(f)))
    # 4: OpenSim kinematics from the .mot vs bioloco's (Simbody) contact points in the .vtp frames.
    model = build_walker()
    state = model.initSystem()
    coords = model.getCoordinateSet()
    markers = [model.getMarkerSet().get(p) for p in ("heel_r", "ball_r", "heel_l", "ball_l")]
    frames_dir = os.path.join(out, "walk_frames")
    for i in range(min(n, len(time))):
        for name in expected:
            v = cols[name][i]
            coords.get(name).setValue(state, math.radians(v) if name not in ("pelvis_tx", "pelvis_ty") else v, False)
        model.realizePosition(state)
        ref = vtp_contacts(os.path.join(frames_dir, "frame_%05d.vtp" % i))
        for mk, r in zip(markers, ref):
            p = mk.getLocationInGround(state)
            for k in range(3):
                check("contact point position (m)", p.get(k), r[k], 1e-6)
    print("OpenSim %s: %s rows; .mot %d columns, .sto %d columns, %d MTUs" %
          (osim.__version__, n, len(labels), len(slabels), len(mtus)))
    for k in sorted(worst):
        print("  max |difference| %-28s %.3g" % (k, worst[k]))
    if failures:
        print("FAIL (%d): %s" % (len(failures), "; ".join(failures[:10])))
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
