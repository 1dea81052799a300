#!/usr/bin/env python3
"""Simulation speed of bioloco's 2D walker measured side by side with an equivalent OpenSim 4.6 model.

What it does
  1. Runs bioloco's walker (default models/gh2010_walker.yaml + models/controllers/walk_1.25_default.yaml) for
     --duration seconds once with recording (every --record-interval s) to get the 16 excitations and the initial
     state, then --repeats times summary-only (--record-interval 0) for each bioloco integrator, reading
     real_time_factor from summary.yaml and the wall time of the process.
  2. Builds an equivalent OpenSim model from the bioloco model YAML itself (PyYAML): the same bodies (mass, COM,
     inertia, joint offsets), a PlanarJoint pelvis and PinJoints, 16 Millard2012EquilibriumMuscle (or
     DeGrooteFregly2016Muscle, --muscle) with the same F_max, v_max and normalized lengths on two-/three-point
     GeometryPaths whose moment arms approximate bioloco's (see build_paths), SmoothSphereHalfSpaceForce contact
     at the heel and ball points, CoordinateLimitForce soft limits.
  3. Drives the OpenSim muscles open loop with the recorded excitations (PrescribedController, piecewise-linear
     functions) from bioloco's initial state, and times only the integration (opensim.Manager.integrate) with
     SemiExplicitEuler2 at a fixed 1/1200 s step and RungeKuttaMerson at accuracy 1e-3.
  4. Prints a markdown table (engine, integrator, simulated s, wall s, real-time factor, bioloco/OpenSim ratio of
     real-time factors for the matching integrator), optionally written to --out-md.

Open loop, the OpenSim model falls (the reflex controller is a feedback law and the two models' muscle, contact
and limit laws differ): that is expected. The OpenSim run stops when the pelvis (hip joint) drops below
--fall-height (after the fall nothing but the feet touches the ground) and the real-time factors are compared
over the simulated time each engine ran; the table says how long the OpenSim model stayed up.

OpenSim is a reference used by this script only; the C++ library and its tests never import it.

Run (from the repository root; OpenSim 4.6 from PyPI in a venv):
  python3 -m venv .venv-osim && .venv-osim/bin/pip install opensim==4.6 pyyaml
  .venv-osim/bin/python tools/bench/compare_opensim.py --bioloco build/tools/bioloco --duration 10 \\
      --repeats 3 --out-md /tmp/compare_opensim.md
(--bioloco-lib DIR adds DIR to LD_LIBRARY_PATH for the bioloco process; default: <bioloco's dir>/../plugin.)
COMPARE_OPENSIM_DEBUG=1 prints OpenSim's full message when an integration stops.

Sources: Geyer H, Herr H (2010) IEEE TNSRE 18(3):263-273 (model, moment-arm and length laws); Millard M,
Uchida T, Seth A, Delp SL (2013) J Biomech Eng 135(2):021005 (Millard2012EquilibriumMuscle); De Groote F et al.
(2016) Ann Biomed Eng 44(10):2922-2936 (DeGrooteFregly2016Muscle); Serrancoli G et al. (2019) IEEE TNSRE
27(3):495-504 (SmoothSphereHalfSpaceForce); OpenSim 4.6 API documentation (simtk.org/api_docs/opensim).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile
import time

import yaml

DEG = math.pi / 180.0


# ----------------------------------------------------------------------------------------------- bioloco side
def bioloco_env(args):
    env = dict(os.environ)
    lib = args.bioloco_lib or os.path.join(os.path.dirname(os.path.abspath(args.bioloco)), "..", "plugin")
    if os.path.isdir(lib):
        env["LD_LIBRARY_PATH"] = os.path.abspath(lib) + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    return env


def run_bioloco(args, out, record, integrator, accuracy=None, step=None, duration=None):
    cmd = ["nice", args.bioloco, "simulate", args.model, "--controller", args.controller,
           "--duration", repr(duration if duration is not None else args.duration), "--out", out, "--record-interval", str(record),
           "--integrator", integrator]
    if accuracy is not None:
        cmd += ["--accuracy", str(accuracy)]
    if step is not None:
        cmd += ["--fixed-step", repr(step)]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=bioloco_env(args))
    wall = time.perf_counter() - t0
    if p.returncode != 0 and not os.path.exists(os.path.join(out, "summary.yaml")):
        sys.exit(f"bioloco failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr}")
    with open(os.path.join(out, "summary.yaml")) as f:
        summary = yaml.safe_load(f)
    return summary, wall


def read_timeseries(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


# ----------------------------------------------------------------------------------------------- model YAML
def load_model(path):
    with open(path) as f:
        model = yaml.safe_load(f)
    set_path = os.path.join(os.path.dirname(path), model["muscles"]["set"])
    with open(set_path) as f:
        mset = yaml.safe_load(f)
    return model, mset


def v3(x):
    import opensim as osim
    return osim.Vec3(float(x[0]), float(x[1]), float(x[2]))


# Planar kinematics of one joint in the parent frame: p_parent = joint_pos + R(q) p_child (pin about z, no
# frame rotation in this model; checked in build_model).
def rot(q, p):
    c, s = math.cos(q), math.sin(q)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])


def segment_length(j_pos, far, far_on_parent, near, q):
    """Length of the straight segment between a point on the parent and one on the child of a pin joint."""
    if far_on_parent:
        a, b = far, near
    else:
        a, b = near, far
    bp = rot(q, b)
    bp = (j_pos[0] + bp[0], j_pos[1] + bp[1])
    return math.hypot(bp[0] - a[0], bp[1] - a[1])


class Crossing:
    """One joint crossed by one MTU: GH2010 law and the OpenSim two-point segment that approximates it."""

    def __init__(self, coord, spec, jpos):
        self.coord = coord            # bioloco coordinate dict (offset_deg, sign)
        self.r = spec["moment_arm_m"]
        self.s = 1.0 if spec["action"] in ("extension", "plantarflexion") else -1.0
        self.phi_max = spec.get("phi_max_deg")
        self.phi_ref = spec["phi_ref_deg"]
        self.rho = spec["rho"]
        self.jpos = jpos              # joint centre in the parent frame

    def q_of(self, phi_deg):
        return (phi_deg - self.coord["offset_deg"]) / self.coord["sign"] * DEG

    def phi_of(self, q):
        return self.coord["offset_deg"] + self.coord["sign"] * q / DEG

    def bioloco_arm(self, q):
        """Generalized moment arm dtau_q/dF of bioloco (GH2010): sign * s * r(phi), r(phi) = r cos(phi - phi_max)
        at the knee and ankle, r at the hip (Geyer & Herr 2010)."""
        phi = self.phi_of(q)
        r = self.r * math.cos((phi - self.phi_max) * DEG) if self.phi_max is not None else self.r
        return self.coord["sign"] * self.s * r

    def place_near(self, far, far_on_parent):
        """Near point at radius r from the joint centre such that at the angle of the largest arm (phi_max; 180 deg
        at the hip) the radius is perpendicular to the segment: a two-point segment's moment arm about the joint is
        at most r, reached there, and falls off like r cos(phi - phi_max) when the far point is far away (the
        geometry behind GH2010's cos law). Returns the near point in its own body frame."""
        q_star = self.q_of(self.phi_max if self.phi_max is not None else 180.0)
        # far point relative to the joint centre, expressed in the near point's body frame at q_star
        if far_on_parent:   # near point on the child: child frame = R(-q) (p - jpos)
            d = rot(-q_star, (far[0] - self.jpos[0], far[1] - self.jpos[1]))
        else:               # near point on the parent; far on the child
            d = rot(q_star, far)
        L = math.hypot(*d)
        theta = math.acos(min(1.0, self.r / L))
        best = None
        for sgn in (1.0, -1.0):
            u = rot(sgn * theta, (d[0] / L, d[1] / L))
            rel = (self.r * u[0], self.r * u[1])
            near = rel if far_on_parent else (self.jpos[0] + rel[0], self.jpos[1] + rel[1])
            arm = -(segment_length(self.jpos, far, far_on_parent, near, q_star + 1e-6)
                    - segment_length(self.jpos, far, far_on_parent, near, q_star - 1e-6)) / 2e-6
            if arm * self.bioloco_arm(q_star) > 0:
                best = near
        return best


def build_paths(model, mset):
    """Path points and normalized-length scale for every MTU.

    bioloco (GH2010) applies tau = s r(phi) F but changes the MTU length by rho * integral r dphi, i.e. its
    length excursion is rho times what the moment arm implies. A geometric path in OpenSim has moment arm
    -dl/dq (virtual work), so both cannot hold with the same lengths. Because a Hill MTU without pennation is
    invariant when l_opt, l_slack and the path length are scaled by one factor (all its curves take l/l_opt,
    l_T/l_slack and v/(v_max l_opt); Millard et al. 2013), the OpenSim MTU uses l_opt/rho and l_slack/rho with a
    path whose moment arm is r: torques and normalized fiber/tendon kinematics then match GH2010. For RF, whose
    rho differs between hip (0.3) and knee (0.5), the knee's rho is used: its hip excursion is 0.5/0.3 of bioloco's.
    The path length at every joint's phi_ref equals (l_opt + l_slack)/rho, GH2010's reference length.

    Geometry: monoarticular: far point on the parent at distance L from the joint, near point on the child
    (place_near); L is solved so that the length at phi_ref is right. Biarticular: near point on the proximal body
    (hip) or the distal body (knee), and one shared far point on the middle body, equidistant from both joints
    and offset from the segment axis by d; d is solved for the reference length."""
    bodies = {b["name"]: b for b in model["bodies"]}
    coords = {c["name"]: c for c in model["coordinates"]}
    out = []
    for leg in model["muscles"]["legs"]:
        jmap = leg["joints"]
        for mname, m in mset["muscles"].items():
            cr = []
            for js in m["joints"]:
                cname = jmap[js["joint"]]
                coord = coords[cname]
                child = coord["body"]
                jpos = bodies[child].get("parent_frame", {}).get("position_m", [0, 0, 0])
                cr.append((child, bodies[child]["parent"], Crossing(coord, js, (jpos[0], jpos[1]))))
            # proximal first: order by chain depth
            order = {"hip": 0, "knee": 1, "ankle": 2}
            cr.sort(key=lambda c: order[[k for k, v in jmap.items() if v == c[2].coord["name"]][0]])
            rho = cr[-1][2].rho
            target = (m["optimal_fiber_length_m"] + m["tendon_slack_length_m"]) / rho

            def make(x):
                if len(cr) == 1:
                    child, parent, c = cr[0]
                    # far point up the parent's segment axis (the parent's frame y axis points from the joint
                    # towards the parent's proximal end)
                    far = (c.jpos[0], c.jpos[1] + x)
                    near = c.place_near(far, True)
                    return [(parent, far), (child, near)]
                (c1b, p1b, c1), (c2b, p2b, c2) = cr
                assert c1b == p2b, "a biarticular MTU must cross two adjacent joints"
                # middle body frame: joint 1 at its origin, joint 2 at c2.jpos
                mid = (c2.jpos[0] / 2 + x, c2.jpos[1] / 2)
                n1 = c1.place_near(mid, False)   # on the proximal body (parent of joint 1)
                n2 = c2.place_near(mid, True)    # on the distal body (child of joint 2)
                return [(p1b, n1), (c1b, mid), (c2b, n2)]

            def total_len(x):
                pts = make(x)
                if len(cr) == 1:
                    c = cr[0][2]
                    return segment_length(c.jpos, pts[0][1], True, pts[1][1], c.q_of(c.phi_ref))
                c1, c2 = cr[0][2], cr[1][2]
                return (segment_length(c1.jpos, pts[0][1], True, pts[1][1], c1.q_of(c1.phi_ref)) +
                        segment_length(c2.jpos, pts[1][1], True, pts[2][1], c2.q_of(c2.phi_ref)))

            lo, hi = (2.5 * max(c[2].r for c in cr), 3.0) if len(cr) == 1 else (0.0, 3.0)
            if total_len(lo) > target:
                sys.exit(f"{mname}{leg['suffix']}: reference length {target:.3f} m is shorter than the shortest path")
            for _ in range(80):
                mid_x = 0.5 * (lo + hi)
                if total_len(mid_x) < target:
                    lo = mid_x
                else:
                    hi = mid_x
            out.append({"name": mname + leg["suffix"], "type": mname, "spec": m, "scale": 1.0 / rho,
                        "points": make(0.5 * (lo + hi)), "crossings": [c[2] for c in cr]})
    return out


# ----------------------------------------------------------------------------------------------- OpenSim model
def build_model(args, model, mset, excitations, times):
    import opensim as osim
    om = osim.Model()
    om.setName(model["name"] + "_opensim")
    om.setGravity(v3(model["gravity_mps2"]))
    bodies, joints, coord_objs = {}, {}, {}
    coords = model["coordinates"]
    for b in model["bodies"]:
        I = b["inertia_kgm2"]
        body = osim.Body(b["name"], b["mass_kg"], v3(b["com_m"]), osim.Inertia(I[0], I[1], I[2]))
        bodies[b["name"]] = body
        om.addBody(body)
    for b in model["bodies"]:
        pf = b.get("parent_frame", {})
        if pf.get("rotation_deg") or pf.get("orientation_deg") or b.get("child_frame"):
            sys.exit(f"{b['name']}: frame rotations are not supported by this script")
        parent = om.getGround() if b["parent"] == "ground" else bodies[b["parent"]]
        loc = v3(pf.get("position_m", [0, 0, 0]))
        mine = sorted([c for c in coords if c["body"] == b["name"]], key=lambda c: c["q"])
        if b["mobilizer"] == "planar":
            j = osim.PlanarJoint(b["name"] + "_joint", parent, loc, osim.Vec3(0), bodies[b["name"]],
                                 osim.Vec3(0), osim.Vec3(0))
        elif b["mobilizer"] == "pin":
            j = osim.PinJoint(b["name"] + "_joint", parent, loc, osim.Vec3(0), bodies[b["name"]],
                              osim.Vec3(0), osim.Vec3(0))
        else:
            sys.exit(f"mobilizer {b['mobilizer']} not supported")
        for i, c in enumerate(mine):   # PlanarJoint q = (rz, tx, ty), as Simbody's Planar mobilizer
            j.upd_coordinates(i).setName(c["name"])
            j.upd_coordinates(i).setRangeMin(-1e3)
            j.upd_coordinates(i).setRangeMax(1e3)
            coord_objs[c["name"]] = j.upd_coordinates(i)
        om.addJoint(j)

    # Soft joint limits: GH2010 tau = k dphi (1 + sgn omega/omega_max) beyond the limit (Geyer & Herr 2010);
    # CoordinateLimitForce is k dphi plus a constant damping, here k * 5 deg / omega_max (the GH2010 damping at
    # 5 deg into the limit), with a 1 deg transition.
    sl = model.get("soft_limits")
    if sl:
        for lim in sl["limits"]:
            c = next(c for c in coords if c["name"] == lim["coordinate"])
            k = lim.get("stiffness_Nm_per_deg", sl["stiffness_Nm_per_deg"])
            # phi bounds -> q bounds (sign may flip them)
            lower_q = upper_q = None
            if "lower_deg" in lim:
                q = (lim["lower_deg"] - c["offset_deg"]) / c["sign"]
                if c["sign"] > 0: lower_q = q
                else: upper_q = q
            if "upper_deg" in lim:
                q = (lim["upper_deg"] - c["offset_deg"]) / c["sign"]
                if c["sign"] > 0: upper_q = q
                else: lower_q = q
            # a one-sided limit: the other side 360 deg away with stiffness 1e-9 (a stiffness-0 side
            # gives NaN forces in OpenSim 4.6)
            f = osim.CoordinateLimitForce(c["name"], upper_q if upper_q is not None else lower_q + 360.0,
                                          k if upper_q is not None else 1e-9,
                                          lower_q if lower_q is not None else upper_q - 360.0,
                                          k if lower_q is not None else 1e-9,
                                          k * 5.0 / sl["max_velocity_deg_per_s"], 1.0)
            f.setName("limit_" + c["name"])
            om.addForce(f)

    # Contact: a ContactSphere of radius R centred at each GH2010 contact point, on a half space lowered by R,
    # so a sphere touches exactly when its point reaches the ground (GH2010's point contact). The smooth Hertz
    # force (Serrancoli et al. 2019) differs from GH2010's linear spring: its stiffness is calibrated so that each
    # of the 4 points carries BW/4 at GH2010's static penetration BW/(4 k_gy); its dissipation 1/(1.5 v_gy,max)
    # matches the GH2010 (1 + v/v_max) damping factor; friction: mu_static, mu_dynamic of GH2010, tanh
    # transition at --transition-velocity instead of GH2010's stick spring.
    ct = model["contact"]
    mass = sum(b["mass_kg"] for b in model["bodies"])
    bw = mass * abs(model["gravity_mps2"][1])
    kgy = ct.get("vertical_stiffness_N_per_m") or ct["vertical_stiffness_BW_per_m"] * bw
    R = args.sphere_radius
    delta = bw / 4 / kgy
    ground_y = ct.get("ground_height_m", 0.0)
    floor = osim.ContactHalfSpace(osim.Vec3(0, ground_y - R, 0), osim.Vec3(0, 0, -math.pi / 2), om.getGround(),
                                  "floor")
    om.addContactGeometry(floor)
    stiffness = args.contact_stiffness or calibrate_contact(R, delta, bw / 4)
    for p in ct["points"]:
        sph = osim.ContactSphere(R, v3(p["position_m"]), bodies[p["body"]], p["name"])
        om.addContactGeometry(sph)
        f = osim.SmoothSphereHalfSpaceForce("contact_" + p["name"], sph, floor)
        f.set_stiffness(stiffness)
        f.set_dissipation(1.0 / (1.5 * ct["vertical_max_velocity_mps"]))
        f.set_static_friction(ct["stick_friction_coefficient"])
        f.set_dynamic_friction(ct["slide_friction_coefficient"])
        f.set_viscous_friction(0.0)
        f.set_transition_velocity(args.transition_velocity)
        om.addForce(f)

    paths = build_paths(model, mset)
    curves = mset.get("curves", {})
    tau = mset.get("activation", {}).get("time_constant_s", 0.01)
    umin = mset.get("activation", {}).get("min_excitation", 0.01)
    damping = model["muscles"].get("options", {}).get("fiber_damping", mset.get("options", {}).get("fiber_damping", 0))
    ctrl = osim.PrescribedController()
    ctrl.setName("bioloco_excitations")
    muscles = []
    for mt in paths:
        sp = mt["spec"]
        lopt = sp["optimal_fiber_length_m"] * mt["scale"]
        lsl = sp["tendon_slack_length_m"] * mt["scale"]
        if args.muscle == "millard":
            mu = osim.Millard2012EquilibriumMuscle(mt["name"], sp["max_isometric_force_N"], lopt, lsl, 0.0)
            mu.set_fiber_damping(damping)   # Millard et al. 2013's damped model (bioloco's fiber_damping)
            mu.set_minimum_activation(umin)
            mu.set_activation_time_constant(tau)      # GH2010: one tau for rise and fall
            mu.set_deactivation_time_constant(tau)
            tc = mu.upd_TendonForceLengthCurve()
            tc.set_strain_at_one_norm_force(curves.get("tendon_reference_strain", 0.04))
            fv = mu.upd_ForceVelocityCurve()
            fv.set_max_eccentric_velocity_force_multiplier(curves.get("fv_eccentric_force", 1.5))
        else:
            mu = osim.DeGrooteFregly2016Muscle()
            mu.setName(mt["name"])
            mu.set_max_isometric_force(sp["max_isometric_force_N"])
            mu.set_optimal_fiber_length(lopt)
            mu.set_tendon_slack_length(lsl)
            mu.set_pennation_angle_at_optimal(0.0)
            mu.set_fiber_damping(damping)
            mu.set_activation_time_constant(tau)
            mu.set_deactivation_time_constant(tau)
            mu.set_tendon_strain_at_one_norm_force(curves.get("tendon_reference_strain", 0.04))
            mu.set_ignore_tendon_compliance(False)
            mu.set_tendon_compliance_dynamics_mode("explicit")
            mu.set_min_control(umin)  # GH2010 stimulation clamp [0.01, 1]
        mu.set_max_contraction_velocity(sp["max_contraction_velocity_lopt_per_s"])
        for i, (body, pt) in enumerate(mt["points"]):
            mu.addNewPathPoint(f"{mt['name']}_p{i}", bodies[body], osim.Vec3(pt[0], pt[1], 0))
        om.addForce(mu)
        muscles.append(mu)
        fn = osim.PiecewiseLinearFunction()
        for t, u in zip(times, excitations[mt["name"]]):
            fn.addPoint(t, u)
        ctrl.addActuator(mu)
        ctrl.prescribeControlForActuator(mt["name"], fn)
    om.addController(ctrl)
    om.finalizeConnections()
    return om, paths, coord_objs, stiffness


def calibrate_contact(R, delta, load):
    """SmoothSphereHalfSpaceForce is linear in its stiffness; evaluate it for stiffness 1 at penetration delta."""
    import opensim as osim
    m = osim.Model()
    b = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1))
    m.addBody(b)
    j = osim.SliderJoint("j", m.getGround(), osim.Vec3(0), osim.Vec3(0, 0, math.pi / 2), b, osim.Vec3(0),
                         osim.Vec3(0, 0, math.pi / 2))
    m.addJoint(j)
    sph = osim.ContactSphere(R, osim.Vec3(0), b, "s")
    m.addContactGeometry(sph)
    hs = osim.ContactHalfSpace(osim.Vec3(0), osim.Vec3(0, 0, -math.pi / 2), m.getGround(), "h")
    m.addContactGeometry(hs)
    f = osim.SmoothSphereHalfSpaceForce("c", sph, hs)
    f.set_stiffness(1e6)
    f.set_dissipation(0.0)
    m.addForce(f)
    s = m.initSystem()
    j.getCoordinate().setValue(s, R - delta)
    m.realizeVelocity(s)
    return load / f.getRecordValues(s).get(1) * 1e6


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.abspath(os.path.join(here, "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bioloco", default=os.environ.get("BIOLOCO", os.path.join(root, "build", "tools", "bioloco")))
    ap.add_argument("--bioloco-lib", default=None, help="added to LD_LIBRARY_PATH (default <bioloco dir>/../plugin)")
    ap.add_argument("--model", default=os.path.join(root, "models", "gh2010_walker.yaml"))
    ap.add_argument("--controller", default=os.path.join(root, "models", "controllers", "walk_1.25_default.yaml"))
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--record-interval", type=float, default=0.005,
                    help="excitation sampling of the bioloco run (a multiple of the fixed step, or recording changes the steps)")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per setting; the best is reported")
    ap.add_argument("--muscle", choices=["millard", "degroote"], default="millard",
                    help="millard (default): Millard2012EquilibriumMuscle (damped, elastic tendon); degroote: "
                         "DeGrooteFregly2016Muscle (explicit tendon-force state)")
    ap.add_argument("--fixed-step", type=float, default=1 / 1200)
    ap.add_argument("--accuracy", type=float, default=1e-3)
    ap.add_argument("--integrators", default="see2_fixed,see2_fixed_2x,rkm",
                    help="OpenSim integrators: see2_fixed (SemiExplicitEuler2 at --fixed-step), see2_fixed_2x (at twice "
                         "it: substeps of --fixed-step), rkm (RungeKuttaMerson at --accuracy)")
    ap.add_argument("--fall-height", type=float, default=0.6, help="pelvis (hip) height below which it has fallen")
    ap.add_argument("--chunk", type=float, default=0.05, help="OpenSim integrates in chunks of this to check falls")
    ap.add_argument("--sphere-radius", type=float, default=0.02)
    ap.add_argument("--contact-stiffness", type=float, default=None, help="default: calibrated (see build_model)")
    ap.add_argument("--transition-velocity", type=float, default=0.1)
    ap.add_argument("--work", default=None, help="folder for bioloco's output (default: a temporary folder)")
    ap.add_argument("--write-osim", default=None, help="also write the OpenSim model to this .osim file")
    ap.add_argument("--out-md", default=None, help="write the table as markdown to this file")
    args = ap.parse_args()
    work = args.work or tempfile.mkdtemp(prefix="compare_opensim_")
    os.makedirs(work, exist_ok=True)

    import opensim as osim
    osim.Logger.removeFileSink()      # no opensim.log in the working directory
    osim.Logger.setLevelString("warn")
    model, mset = load_model(args.model)

    # 1. bioloco: one recorded run (excitations, initial state), then timed summary-only runs.
    rec_dir = os.path.join(work, "bioloco_recorded")
    rec_summary, _ = run_bioloco(args, rec_dir, args.record_interval, "fixed_see", step=args.fixed_step)
    ts = read_timeseries(os.path.join(rec_dir, "timeseries.csv"))
    cols = list(ts)
    times = ts["time_s"]
    rows = []
    bl_settings = [("fixed_see", f"semi-explicit Euler, fixed 1/{round(1 / args.fixed_step)} s", None, args.fixed_step,
                    "see2_fixed"),
                   ("rkm", f"RungeKuttaMerson, accuracy {args.accuracy:g}", args.accuracy, None, "rkm")]
    bl_rtf = {}

    def time_bioloco(duration, tag):
        for integ, label, acc, step, key in bl_settings:
            best = None
            for i in range(args.repeats):
                s, wall = run_bioloco(args, os.path.join(work, f"bioloco_{integ}_{tag}_{i}"), 0, integ, acc, step,
                                      duration)
                cand = (float(s["real_time_factor"]), wall, s)
                if best is None or cand[0] > best[0]:
                    best = cand
            rtf, wall, s = best
            sim_t = float(s.get("simulated_time_s", duration))
            bl_rtf[(key, tag)] = rtf
            rows.append(["bioloco", label, sim_t, sim_t / rtf, wall, rtf, None, s.get("status", "?")])
            print(f"bioloco {label}, {sim_t:g} s: {rtf:.2f}x real time (best of {args.repeats}), "
                  f"status {s.get('status')}", flush=True)

    time_bioloco(args.duration, "full")

    # 2. OpenSim model from the same YAML
    excit = {}
    for leg in model["muscles"]["legs"]:
        for mname in mset["muscles"]:
            name = mname + leg["suffix"]
            if name + "_u" not in ts:
                sys.exit(f"no excitation column {name}_u in timeseries.csv")
            excit[name] = ts[name + "_u"]
    t_build = time.perf_counter()
    om, paths, coord_objs, kc = build_model(args, model, mset, excit, times)
    if args.write_osim:
        om.printToXML(args.write_osim)
    state = om.initSystem()
    t_build = time.perf_counter() - t_build

    # initial state from bioloco's first recorded row
    init = initial_state_from(ts, model)
    for name, q in init["q"].items():
        coord_objs[name].setValue(state, q, False)
    for name, u in init["u"].items():
        coord_objs[name].setSpeedValue(state, u)
    om.assemble(state)
    for mu_name in excit:   # bioloco's initial activation (its a columns), fibers in equilibrium
        mu = osim.Muscle.safeDownCast(om.getForceSet().get(mu_name))
        mu.setActivation(state, max(ts[mu_name + "_a"][0], 0.01))
    om.equilibrateMuscles(state)

    # moment-arm check over the walk's recorded range
    arm_report = moment_arm_errors(om, state, paths, coord_objs, ts, model)

    init_state = osim.State(state)
    osim_rows = []
    for key in [k.strip() for k in args.integrators.split(",") if k.strip()]:
        best = None
        for i in range(args.repeats):
            st = osim.State(init_state)
            res = integrate(om, st, key, args)
            if best is None or res["wall"] < best["wall"]:
                best = res
        rtf = best["t_end"] / best["wall"] if best["wall"] > 0 else float("nan")
        label = {"see2_fixed": f"SemiExplicitEuler2, fixed 1/{round(1 / args.fixed_step)} s",
                 "see2_fixed_2x": f"SemiExplicitEuler2, fixed 1/{round(1 / (2 * args.fixed_step))} s "
                                  f"(substeps 1/{round(1 / args.fixed_step)} s)",
                 "rkm": f"RungeKuttaMerson, accuracy {args.accuracy:g}"}[key]
        up = best["t_fall"] if best["t_fall"] is not None else best["t_end"]
        osim_rows.append((key, rtf, best["t_end"]))
        rows.append([f"OpenSim 4.6 ({'Millard2012Equilibrium' if args.muscle == 'millard' else 'DeGrooteFregly2016'})",
                     label, best["t_end"], best["wall"], best["wall"], rtf, None,
                     f"{best['status']}; up {up:.2f} s"])
        print(f"OpenSim {label}: {best['t_end']:.3f} s simulated in {best['wall']:.3f} s: {rtf:.2f}x real time "
              f"({best['status']}, pelvis above {args.fall_height} m for {up:.2f} s)", flush=True)

    # bioloco again over the simulated time OpenSim reached (short runs include bioloco's set-up in its factor)
    t_same = min((t for _, _, t in osim_rows), default=args.duration)
    if 0 < t_same < args.duration - 1e-9:
        time_bioloco(t_same, "same")
    for row in rows:
        if row[0].startswith("OpenSim"):
            key = "see2_fixed" if row[1].startswith("SemiExplicit") else "rkm"   # both SE2 rows vs fixed_see
            rtf = row[5]
            full = bl_rtf.get((key, "full"), float("nan")) / rtf if rtf > 0 else float("nan")
            same = bl_rtf.get((key, "same"), bl_rtf.get((key, "full"), float("nan"))) / rtf if rtf > 0 else float("nan")
            row[6] = (full, same)
    md = format_table(args, rows, rec_summary, t_build, kc, arm_report)
    print(md)
    if args.out_md:
        with open(args.out_md, "w") as f:
            f.write(md)


def initial_state_from(ts, model):
    """q (rad / m) and u of bioloco's first recorded row: columns <coordinate>_deg / _m hold the coordinate's value
    (offset + sign * q, GH2010 inner angles for the joints), <coordinate>_vel_deg_per_s / _vel_mps its rate."""
    q, u = {}, {}
    for c in model["coordinates"]:
        rotational = c["type"] == "rotational"
        offset = c.get("offset_deg", 0.0) if rotational else c.get("offset_m", 0.0)
        scale = DEG if rotational else 1.0
        val, vel = (c["name"] + "_deg", c["name"] + "_vel_deg_per_s") if rotational else \
            (c["name"] + "_m", c["name"] + "_vel_mps")
        q[c["name"]] = (ts[val][0] - offset) / c["sign"] * scale
        u[c["name"]] = ts[vel][0] / c["sign"] * scale
    return {"q": q, "u": u}


def moment_arm_errors(om, state, paths, coord_objs, ts, model):
    import opensim as osim
    rep = []
    s = osim.State(state)
    for mt in paths[:8]:   # one leg; the other is the same geometry
        mu = osim.Muscle.safeDownCast(om.getForceSet().get(mt["name"]))
        for c in mt["crossings"]:
            co = coord_objs[c.coord["name"]]
            q0 = co.getValue(state)
            # the walk's range of this coordinate (phi recorded in degrees) or +-30 deg around phi_ref
            qs = ts.get(c.coord["name"] + "_deg")
            if qs:
                lo = min(qs); hi = max(qs)
                grid = [(lo + (hi - lo) * i / 20) for i in range(21)]
                grid = [(g - c.coord["offset_deg"]) / c.coord["sign"] * DEG for g in grid]
            else:
                grid = [c.q_of(c.phi_ref + d) for d in range(-30, 31, 3)]
            worst = 0.0
            for q in grid:
                co.setValue(s, q, False)
                om.realizePosition(s)
                arm = mu.computeMomentArm(s, co)
                worst = max(worst, abs(arm - c.bioloco_arm(q)))
            co.setValue(s, q0, False)
            rep.append((mt["type"], c.coord["name"].rsplit("_", 1)[0], c.r, worst,
                        min(c.phi_of(g) for g in grid), max(c.phi_of(g) for g in grid)))
    return rep


def integrate(om, state, key, args):
    import opensim as osim
    mgr = osim.Manager(om)
    mgr.setWriteToStorage(False)
    mgr.setRecordStatesTrajectory(False)
    mgr.setPerformAnalyses(False)
    if key in ("see2_fixed", "see2_fixed_2x"):
        # Simbody's SemiExplicitEuler2Integrator takes two half steps (plus a big one for its error estimate) per
        # step, so at 2x the step its substeps equal bioloco's fixed semi-explicit Euler steps (Simbody docs).
        mgr.setIntegratorMethod(osim.Manager.IntegratorMethod_SemiExplicitEuler2)
        mgr.setIntegratorFixedStepSize(args.fixed_step * (2 if key == "see2_fixed_2x" else 1))
    elif key == "rkm":
        mgr.setIntegratorMethod(osim.Manager.IntegratorMethod_RungeKuttaMerson)
        mgr.setIntegratorAccuracy(args.accuracy)
    else:
        sys.exit(f"unknown integrator {key}")
    state.setTime(0.0)
    mgr.initialize(state)
    pelvis_y = om.getCoordinateSet().get("pelvis_ty")
    t, t_fall, status = 0.0, None, "ran"
    wall = 0.0
    while t < args.duration - 1e-12:
        t_next = min(args.duration, t + args.chunk)
        w0 = time.perf_counter()
        try:
            st = mgr.integrate(t_next)
        except Exception as e:  # integrator failure after a fall
            wall += time.perf_counter() - w0
            msg = " ".join(str(e).split())
            if os.environ.get("COMPARE_OPENSIM_DEBUG"):
                print(msg, file=sys.stderr)
            status = "integrator stopped at %.3f s: %s" % (t, msg[msg.find(": ", msg.find("integrate")) + 2:][:120])
            break
        wall += time.perf_counter() - w0
        t = st.getTime()
        y = pelvis_y.getValue(st)
        if math.isnan(y):
            status = "NaN state"
            break
        if y < args.fall_height:
            t_fall = t
            status = "fell"
            break
    else:
        status = "ran the full duration"
    return {"t_end": t, "wall": wall, "t_fall": t_fall, "status": status}


def format_table(args, rows, rec_summary, t_build, kc, arm_report):
    L = []
    L.append(f"Model `{os.path.relpath(args.model)}`, controller `{os.path.relpath(args.controller)}`, "
             f"{args.duration:g} s requested; best of {args.repeats} runs per row. bioloco's rows: summary-only "
             f"runs (`--record-interval 0`), real-time factor from its summary.yaml (wall s: of the integration "
             f"= simulated / factor, and of the whole process). OpenSim rows: `Manager.integrate` only (model "
             f"build and initSystem {t_build:.2f} s not counted), open loop with bioloco's excitations recorded "
             f"every {args.record_interval:g} s, stopped once the pelvis is below {args.fall_height:g} m.")
    L.append("")
    L.append("| engine | integrator | simulated s | wall s (integration) | wall s (process) | real-time factor "
             "| bioloco/OpenSim, bioloco's full run | bioloco/OpenSim, same simulated time | note |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for e, integ, sim, wall, wproc, rtf, ratio, note in rows:
        r1, r2 = ("", "") if ratio is None else (f"{ratio[0]:.1f}", f"{ratio[1]:.1f}")
        L.append(f"| {e} | {integ} | {sim:.3f} | {wall:.3f} | {wproc:.3f} | {rtf:.2f} | {r1} | {r2} | {note} |")
    L.append("")
    L.append("Ratios are of real-time factors with the matching integrator (bioloco's fixed-step semi-explicit Euler "
             "against OpenSim's SemiExplicitEuler2, whose steps are two substeps; RungeKuttaMerson against "
             "RungeKuttaMerson at the same accuracy).")
    L.append("")
    L.append(f"Contact stiffness (SmoothSphereHalfSpaceForce, calibrated): {kc:.4g}; sphere radius "
             f"{args.sphere_radius:g} m; friction transition velocity {args.transition_velocity:g} m/s.")
    L.append("")
    L.append("Moment arms of the OpenSim paths against bioloco's (one leg; largest |difference| over the walk's "
             "range of the joint angle):")
    L.append("")
    L.append("| MTU | joint | GH2010 r (m) | max error (m) | range (deg) |")
    L.append("|---|---|---|---|---|")
    for mt, joint, r, err, lo, hi in arm_report:
        L.append(f"| {mt} | {joint} | {r:.3f} | {err:.4f} | {lo:.0f}–{hi:.0f} |")
    return "\n".join(L) + "\n"


if __name__ == "__main__":
    main()
