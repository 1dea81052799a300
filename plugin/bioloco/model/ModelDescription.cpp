#include "bioloco/core/Units.h"
#include "bioloco/io/NameList.h"
#include "bioloco/model/ModelDescription.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <Eigen/Eigenvalues>

#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/EditDistance.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {
namespace {

/** The model schema's declared physical ranges (docs/reliability.md, "Declared ranges"): each key's range is
 *  declared here once and checked where the key is read, with the usual FILE:LINE:COLUMN: key message naming the
 *  range. Wide enough for any human or animal walker, narrow enough to catch unit mistakes (g for kg, mm for m). */
namespace ranges {
const Range kMass_kg = Range::closed(0.01, 200);                // a body segment
const Range kPosition_m = Range::closed(-5, 5);                 // frames, COM, stations, contact points
const Range kInertia_kgm2 = Range::closed(0, 100);              // principal moments about the COM
const Range kInertiaProduct_kgm2 = Range::closed(-100, 100);
const Range kGravity_mps2 = Range::closed(-100, 100);           // each component
const Range kAngle_deg = Range::closed(-360, 360);              // rotations, offsets, limits, targets, poses
const Range kTranslation_m = Range::closed(-100, 100);          // translational offsets and poses
const Range kLength_m = Range::closed(1e-4, 5);                 // leg length
const Range kContactRadius_m = Range::closed(0, 1);
const Range kStiffness_N_per_m = {0, 1e9, true};
const Range kStiffness_BW_per_m = {0, 1e6, true};
const Range kContactVelocity_mps = Range::closed(1e-4, 100);    // max relaxation and stick velocities (dampers)
const Range kFriction = Range::closed(0, 5);
const Range kGroundHeight_m = Range::closed(-10, 10);
const Range kLimitStiffness_Nm_per_deg = {0, 1e5, true};
const Range kLimitVelocity_deg_per_s = Range::closed(0.01, 1e5);  // the limit's damping: k / this
const Range kSpringStiffness_Nm_per_rad = {0, 1e7, true};
}  // namespace ranges

const std::vector<std::string> kMobilizerNames = {"pin", "slider", "universal", "gimbal",
                                                  "ball", "free", "planar", "weld"};

std::array<double, 3> vec3(const YamlNode& n, Range r = Range::any()) {
  const std::vector<double> v = n.asDoubleVector(3, r);
  return {v[0], v[1], v[2]};
}

FrameDescription parseFrame(const YamlNode& n) {
  n.expectKeys({}, {"position_m", "rotation_xyz_deg"});
  FrameDescription f;
  if (n.has("position_m")) f.position_m = vec3(n["position_m"], ranges::kPosition_m);
  if (n.has("rotation_xyz_deg")) {
    const auto r = vec3(n["rotation_xyz_deg"], ranges::kAngle_deg);
    for (int i = 0; i < 3; ++i) f.rotation_xyz_rad[i] = r[i] * kRadPerDeg;
  }
  return f;
}

BodyDescription parseBody(const YamlNode& n) {
  n.expectKeys({"name", "parent", "mobilizer", "mass_kg", "com_m", "inertia_kgm2"}, {"parent_frame", "child_frame"});
  BodyDescription b;
  b.name = n.getString("name");
  b.parent = n.getString("parent");
  const std::string type = n.getChoice("mobilizer", kMobilizerNames);
  for (std::size_t i = 0; i < kMobilizerNames.size(); ++i)
    if (kMobilizerNames[i] == type) b.mobilizer = static_cast<MobilizerType>(i);
  if (n.has("parent_frame")) b.parent_frame = parseFrame(n["parent_frame"]);
  if (n.has("child_frame")) b.child_frame = parseFrame(n["child_frame"]);
  b.mass_kg = n.getDouble("mass_kg", ranges::kMass_kg);
  b.com_m = vec3(n["com_m"], ranges::kPosition_m);
  const YamlNode in = n["inertia_kgm2"];
  const std::vector<double> v = in.asDoubleVector(0, ranges::kInertiaProduct_kgm2);
  if (v.size() != 3 && v.size() != 6)
    throw in.error("expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg·m², about the COM)");
  for (int i = 0; i < 3; ++i) {
    if (!ranges::kInertia_kgm2.contains(v[i]))
      throw in.error("moment " + std::to_string(v[i]) + " outside the allowed range " +
                     ranges::kInertia_kgm2.describe() + " kg·m²");
    b.inertia_moments_kgm2[i] = v[i];
    if (v.size() == 6) b.inertia_products_kgm2[i] = v[3 + i];
  }
  const auto& m = b.inertia_moments_kgm2;
  const double tol = 1e-12 * (m[0] + m[1] + m[2]);
  if (m[0] + m[1] < m[2] - tol || m[0] + m[2] < m[1] - tol || m[1] + m[2] < m[0] - tol)
    throw in.error("moments violate the triangle inequality (Ixx + Iyy >= Izz, ...)");
  if (v.size() == 6) {
    // With products, the physical conditions hold for the principal moments (the eigenvalues): the matrix is
    // positive semi-definite and its eigenvalues satisfy the triangle inequality (a rigid body's inertia).
    const auto& p = b.inertia_products_kgm2;
    Eigen::Matrix3d I;
    I << m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2];
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    const double etol = 1e-9 * std::max(1e-12, e.cwiseAbs().maxCoeff());
    if (e(0) < -etol || e(0) + e(1) < e(2) - etol)
      throw in.error("the principal moments (eigenvalues " + std::to_string(e(0)) + ", " + std::to_string(e(1)) + ", " +
                     std::to_string(e(2)) + " kg·m²) are not those of a rigid body: they must be >= 0 and satisfy "
                     "the triangle inequality; check the products of inertia");
  }
  return b;
}

CoordinateDescription parseCoordinate(const YamlNode& n) {
  n.expectKeys({"name", "body", "q", "type", "sign"}, {"offset_deg", "offset_m", "clinical_name"});
  CoordinateDescription c;
  c.name = n.getString("name");
  c.body = n.getString("body");
  c.q_index = n.getInt("q", Range::closed(0, 6));
  c.rotational = n.getChoice("type", {"rotational", "translational"}) == "rotational";
  if (c.rotational) {
    if (n.has("offset_m")) throw n["offset_m"].error("a rotational coordinate takes offset_deg");
    c.offset = n.getDouble("offset_deg", 0.0, ranges::kAngle_deg) * kRadPerDeg;
  } else {
    if (n.has("offset_deg")) throw n["offset_deg"].error("a translational coordinate takes offset_m");
    c.offset = n.getDouble("offset_m", 0.0, ranges::kTranslation_m);
  }
  const YamlNode sign = n["sign"];
  c.sign = sign.asDouble();
  if (c.sign != 1.0 && c.sign != -1.0) throw sign.error("sign must be 1 or -1");
  c.clinical_name = n.getString("clinical_name", c.name);
  return c;
}

ContactModelDescription parseContactModel(const YamlNode& n) {
  ContactModelDescription c;
  const auto stiffness = [&](const std::string& what, std::optional<double>& si, std::optional<double>& bw) {
    const std::string a = what + "_stiffness_N_per_m", b = what + "_stiffness_BW_per_m";
    if (n.has(a) == n.has(b)) throw n.error("give exactly one of '" + a + "' and '" + b + "'");
    if (n.has(a)) si = n.getDouble(a, ranges::kStiffness_N_per_m);
    else bw = n.getDouble(b, ranges::kStiffness_BW_per_m);
  };
  stiffness("vertical", c.vertical_stiffness_N_per_m, c.vertical_stiffness_BW_per_m);
  stiffness("horizontal", c.horizontal_stiffness_N_per_m, c.horizontal_stiffness_BW_per_m);
  c.vertical_max_velocity_mps = n.getDouble("vertical_max_velocity_mps", ranges::kContactVelocity_mps);
  c.horizontal_max_velocity_mps = n.getDouble("horizontal_max_velocity_mps", ranges::kContactVelocity_mps);
  c.stick_friction_coefficient = n.getDouble("stick_friction_coefficient", ranges::kFriction);
  c.slide_friction_coefficient = n.getDouble("slide_friction_coefficient", ranges::kFriction);
  c.stick_velocity_mps = n.getDouble("stick_velocity_mps", ranges::kContactVelocity_mps);
  c.ground_height_m = n.getDouble("ground_height_m", 0.0, ranges::kGroundHeight_m);
  return c;
}

ContactPointDescription parseContactPoint(const YamlNode& n) {
  n.expectKeys({"name", "body", "position_m"}, {"radius_m"});
  ContactPointDescription p;
  p.name = n.getString("name");
  p.body = n.getString("body");
  p.position_m = vec3(n["position_m"], ranges::kPosition_m);
  p.radius_m = n.getDouble("radius_m", 0.0, ranges::kContactRadius_m);
  return p;
}

YamlNode sequence(const YamlNode& parent, const std::string& key) {
  YamlNode s = parent[key];
  if (!s.isSequence()) throw s.error("expected a list");
  return s;
}

void requireUnique(std::set<std::string>& seen, const YamlNode& n, const std::string& what) {
  const std::string name = n.getString("name");
  if (!seen.insert(name).second) throw n["name"].error("duplicate " + what + " name '" + name + "'");
}

ModelDescription parse(const YamlNode& root, const std::string& base_dir) {
  root.expectKeys({"format", "gravity_mps2", "bodies"},
                  {"name", "source", "coordinates", "contact", "muscles", "soft_limits", "joint_springs", "default_pose",
                   "simulation", "gait"});
  root.expectFormat("bioloco-model/1");
  ModelDescription d;
  d.name = root.getString("name", "");
  d.source = root.getString("source", "");
  d.gravity_mps2 = vec3(root["gravity_mps2"], ranges::kGravity_mps2);
  if (root.has("simulation")) {
    const YamlNode sim = root["simulation"];
    sim.expectKeys({"integrator"}, {"accuracy", "fixed_step_s"});
    IntegratorHint h;
    if (!parseIntegratorKind(sim.getString("integrator"), &h.integrator))
      throw sim["integrator"].error("unknown integrator '" + sim.getString("integrator") + "' (" +
                                    integratorKindNames() + ")");
    if (sim.has("accuracy")) h.accuracy = sim.getDouble("accuracy", SimulationSettingRanges::accuracy());
    if (sim.has("fixed_step_s")) h.fixed_step_s = sim.getDouble("fixed_step_s", SimulationSettingRanges::fixed_step_s());
    d.integrator_hint = h;
  }

  // Bodies, parents first.
  std::set<std::string> names;
  const YamlNode bodies = sequence(root, "bodies");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const YamlNode b = bodies[i];
    requireUnique(names, b, "body");
    BodyDescription body = parseBody(b);
    if (body.name == "ground") throw b["name"].error("'ground' is reserved");
    if (body.parent != "ground" && !d.findBody(body.parent))
      throw b["parent"].error("unknown parent '" + body.parent + "' (parents must be listed before children)");
    d.bodies.push_back(body);
  }

  // Gait sensing.
  if (root.has("gait")) {
    const YamlNode g = root["gait"];
    g.expectKeys({"trunk_body", "theta_base", "head_station_m", "leg_length_m"}, {"heading_body"});
    GaitDescription gait;
    gait.location = g.location();
    gait.trunk_body = g.getString("trunk_body");
    if (!d.findBody(gait.trunk_body)) throw g["trunk_body"].error("unknown body '" + gait.trunk_body + "'");
    const YamlNode base = g["theta_base"];
    base.expectKeys({"body", "station_m"});
    gait.theta_base_body = base.getString("body");
    if (gait.theta_base_body != "ground" && !d.findBody(gait.theta_base_body))
      throw base["body"].error("unknown body '" + gait.theta_base_body + "'");
    gait.theta_base_station_m = vec3(base["station_m"], ranges::kPosition_m);
    if (g.has("heading_body")) {
      gait.heading_body = g.getString("heading_body");
      if (!d.findBody(gait.heading_body)) throw g["heading_body"].error("unknown body '" + gait.heading_body + "'");
    }
    gait.head_station_m = vec3(g["head_station_m"], ranges::kPosition_m);
    gait.leg_length_m = g.getDouble("leg_length_m", ranges::kLength_m);
    d.gait = gait;
  }

  // Coordinates.
  std::set<std::string> coordNames;
  if (root.has("coordinates")) {
    const YamlNode cs = sequence(root, "coordinates");
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const YamlNode c = cs[i];
      requireUnique(coordNames, c, "coordinate");
      CoordinateDescription cd = parseCoordinate(c);
      const BodyDescription* b = d.findBody(cd.body);
      if (!b) throw c["body"].error("unknown body '" + cd.body + "'");
      if (cd.q_index >= mobilizerNumQ(b->mobilizer))
        throw c["q"].error("q " + std::to_string(cd.q_index) + " out of range: a " +
                           mobilizerTypeName(b->mobilizer) + " mobilizer has " +
                           std::to_string(mobilizerNumQ(b->mobilizer)) + " q");
      if (!mobilizerQIsScalarCoordinate(b->mobilizer, cd.q_index))
        throw c["q"].error(std::string("q ") + std::to_string(cd.q_index) + " of body '" + cd.body + "' (a " +
                           mobilizerTypeName(b->mobilizer) + " mobilizer) cannot carry a coordinate (needs qdot = u" +
                           (b->mobilizer == MobilizerType::Free ? "; a free mobilizer's q0-q3 are a quaternion, "
                                                                  "q4-q6 its translations)"
                                                                : ")"));
      if (b->mobilizer == MobilizerType::Free && cd.rotational)
        throw c["type"].error("q " + std::to_string(cd.q_index) + " of free body '" + cd.body +
                              "' is a translation: type must be translational");
      d.coordinates.push_back(cd);
    }
  }

  // Contact.
  if (root.has("contact")) {
    const YamlNode c = root["contact"];
    c.expectKeys({"model", "points", "vertical_max_velocity_mps", "horizontal_max_velocity_mps",
                  "stick_friction_coefficient", "slide_friction_coefficient", "stick_velocity_mps"},
                 {"vertical_stiffness_N_per_m", "vertical_stiffness_BW_per_m", "horizontal_stiffness_N_per_m",
                  "horizontal_stiffness_BW_per_m", "ground_height_m"});
    c.getChoice("model", {"gh2010"});
    d.contact = parseContactModel(c);
    std::set<std::string> pointNames;
    const YamlNode ps = sequence(c, "points");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      requireUnique(pointNames, ps[i], "contact point");
      ContactPointDescription p = parseContactPoint(ps[i]);
      if (!d.findBody(p.body)) throw ps[i]["body"].error("unknown body '" + p.body + "'");
      d.contact_points.push_back(p);
    }
  }

  // Muscles: the set instantiated per leg.
  if (root.has("muscles")) {
    const YamlNode m = root["muscles"];
    m.expectKeys({"set", "legs"}, {"options", "strength"});
    const YamlNode setNode = m["set"];
    const std::filesystem::path rel = setNode.asString();
    d.muscle_set_path = (rel.is_absolute() ? rel : std::filesystem::path(base_dir) / rel).lexically_normal().string();
    if (!std::filesystem::exists(d.muscle_set_path))
      throw setNode.error("muscle set file '" + d.muscle_set_path + "' not found");
    d.muscle_set = loadMuscleSet(d.muscle_set_path);
    if (m.has("options")) applyMuscleOptions(m["options"], &d.muscle_set.curves);
    if (m.has("strength")) applyMuscleStrength(m["strength"], &d);  // weakness experiments (paper §6)
    const YamlNode legs = sequence(m, "legs");
    std::set<std::string> suffixes;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const YamlNode l = legs[i];
      l.expectKeys({"suffix", "joints"}, {"muscles", "foot"});
      LegDescription leg;
      leg.location = l.location();
      leg.suffix = l.getString("suffix");
      if (!suffixes.insert(leg.suffix).second) throw l["suffix"].error("duplicate suffix '" + leg.suffix + "'");
      const YamlNode joints = l["joints"];
      if (!joints.isMap()) throw joints.error("expected a map from muscle-set joint names to coordinates");
      for (const std::string& j : joints.keys()) {
        const YamlNode v = joints[j];
        const std::string coord = v.asString();
        const CoordinateDescription* cd = d.findCoordinate(coord);
        if (!cd) throw v.error("unknown coordinate '" + coord + "'");
        if (!cd->rotational) throw v.error("coordinate '" + coord + "' is translational; muscles need angles");
        leg.joints[j] = coord;
      }
      if (l.has("muscles")) {
        const YamlNode ms = sequence(l, "muscles");
        for (std::size_t k = 0; k < ms.size(); ++k) {
          const std::string name = ms[k].asString();
          if (!d.muscle_set.find(name))
            throw ms[k].error("muscle set has no MTU '" + name + "'; known: " +
                              joinNames(d.muscle_set.muscles, [](const auto& p) { return p.name; }));
          leg.muscles.push_back(name);
        }
      } else {
        for (const auto& p : d.muscle_set.muscles) leg.muscles.push_back(p.name);
      }
      if (l.has("foot")) {
        const YamlNode foot = l["foot"];
        leg.foot = foot.asString();
        if (!d.findBody(leg.foot)) throw foot.error("unknown body '" + leg.foot + "'");
        bool touches = false;
        for (const auto& p : d.contact_points) touches = touches || p.body == leg.foot;
        if (!touches) throw foot.error("body '" + leg.foot + "' has no contact points (contact.points): a foot senses "
                                       "ground contact through them");
      }
      for (const std::string& name : leg.muscles)
        for (const auto& att : d.muscle_set.get(name).joints)
          if (!leg.joints.count(att.joint))
            throw joints.error("MTU '" + name + "' spans joint '" + att.joint + "', which this leg does not map");
      d.legs.push_back(leg);
    }
  }

  // Soft joint limits.
  if (root.has("soft_limits")) {
    const YamlNode sl = root["soft_limits"];
    sl.expectKeys({"stiffness_Nm_per_deg", "max_velocity_deg_per_s", "limits"});
    const double k = sl.getDouble("stiffness_Nm_per_deg", ranges::kLimitStiffness_Nm_per_deg) / kRadPerDeg;
    const double w = sl.getDouble("max_velocity_deg_per_s", ranges::kLimitVelocity_deg_per_s) * kRadPerDeg;
    const YamlNode ls = sequence(sl, "limits");
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const YamlNode l = ls[i];
      l.expectKeys({"coordinate"}, {"lower_deg", "upper_deg", "stiffness_Nm_per_deg"});
      SoftLimitDescription s;
      s.coordinate = l.getString("coordinate");
      const CoordinateDescription* cd = d.findCoordinate(s.coordinate);
      if (!cd) throw l["coordinate"].error("unknown coordinate '" + s.coordinate + "'");
      if (!cd->rotational) throw l["coordinate"].error("soft limits need a rotational coordinate");
      if (l.has("lower_deg")) s.lower_rad = l.getDouble("lower_deg", ranges::kAngle_deg) * kRadPerDeg;
      if (l.has("upper_deg")) s.upper_rad = l.getDouble("upper_deg", ranges::kAngle_deg) * kRadPerDeg;
      if (!s.lower_rad && !s.upper_rad) throw l.error("give lower_deg, upper_deg or both");
      if (s.lower_rad && s.upper_rad && !(*s.lower_rad < *s.upper_rad)) throw l.error("lower_deg must be < upper_deg");
      s.stiffness_Nm_per_rad =
          l.has("stiffness_Nm_per_deg") ? l.getDouble("stiffness_Nm_per_deg", ranges::kLimitStiffness_Nm_per_deg) / kRadPerDeg
                                        : k;
      s.max_velocity_rad_per_s = w;
      d.soft_limits.push_back(s);
    }
  }

  // Joint springs.
  if (root.has("joint_springs")) {
    const YamlNode js = sequence(root, "joint_springs");
    for (std::size_t i = 0; i < js.size(); ++i) {
      const YamlNode j = js[i];
      j.expectKeys({"coordinate", "stiffness_Nm_per_rad", "target_deg"});
      JointSpringDescription sp;
      sp.coordinate = j.getString("coordinate");
      const CoordinateDescription* cd = d.findCoordinate(sp.coordinate);
      if (!cd) throw j["coordinate"].error("unknown coordinate '" + sp.coordinate + "'");
      if (!cd->rotational) throw j["coordinate"].error("a joint spring needs a rotational coordinate");
      sp.stiffness_Nm_per_rad = j.getDouble("stiffness_Nm_per_rad", ranges::kSpringStiffness_Nm_per_rad);
      sp.target_rad = j.getDouble("target_deg", ranges::kAngle_deg) * kRadPerDeg;
      d.joint_springs.push_back(sp);
    }
  }

  // Default pose.
  if (root.has("default_pose")) {
    const YamlNode p = root["default_pose"];
    if (!p.isMap()) throw p.error("expected a map coordinate -> value (deg or m)");
    for (const std::string& name : p.keys()) {
      const YamlNode v = p[name];
      const CoordinateDescription* cd = d.findCoordinate(name);
      if (!cd) throw v.error("unknown coordinate '" + name + "'");
      d.default_pose[name] =
          cd->rotational ? v.asDouble(ranges::kAngle_deg) * kRadPerDeg : v.asDouble(ranges::kTranslation_m);
    }
  }
  return d;
}

}  // namespace

const char* mobilizerTypeName(MobilizerType t) { return kMobilizerNames[static_cast<int>(t)].c_str(); }

int mobilizerNumQ(MobilizerType t) {
  switch (t) {
    case MobilizerType::Pin: case MobilizerType::Slider: return 1;
    case MobilizerType::Universal: return 2;
    case MobilizerType::Gimbal: case MobilizerType::Planar: return 3;
    case MobilizerType::Ball: return 4;
    case MobilizerType::Free: return 7;
    case MobilizerType::Weld: return 0;
  }
  return 0;
}

bool mobilizerQIsScalarCoordinate(MobilizerType t, int q) {
  if (q < 0 || q >= mobilizerNumQ(t)) return false;
  if (t == MobilizerType::Ball) return false;
  if (t == MobilizerType::Free) return q >= 4;
  return true;
}

int mobilizerUIndexOfQ(MobilizerType t, int q) { return t == MobilizerType::Free ? q - 1 : q; }

double ModelDescription::totalMass() const {
  double m = 0;
  for (const auto& b : bodies) m += b.mass_kg;
  return m;
}

const BodyDescription* ModelDescription::findBody(const std::string& n) const {
  for (const auto& b : bodies)
    if (b.name == n) return &b;
  return nullptr;
}

const CoordinateDescription* ModelDescription::findCoordinate(const std::string& n) const {
  for (const auto& c : coordinates)
    if (c.name == n) return &c;
  return nullptr;
}

std::vector<std::string> mtuNames(const ModelDescription& d) {
  std::vector<std::string> names;
  for (const LegDescription& leg : d.legs)
    for (const std::string& type : leg.muscles) names.push_back(type + leg.suffix);
  return names;
}

MusculotendonParameters mtuParameters(const ModelDescription& d, const std::string& mtu) {
  if (const auto it = d.mtu_overrides.find(mtu); it != d.mtu_overrides.end()) return it->second;
  for (const LegDescription& leg : d.legs)
    for (const std::string& type : leg.muscles)
      if (type + leg.suffix == mtu) {
        MusculotendonParameters p = d.muscle_set.get(type);
        p.name = mtu;
        return p;
      }
  const std::vector<std::string> names = mtuNames(d);
  const std::string known = joinNames(names);
  throw InputError("model '" + d.name + "': no MTU '" + mtu + "'" + didYouMean(mtu, names) +
                   "; MTUs: " + (known.empty() ? "(none)" : known));
}

void setMtuParameters(ModelDescription* d, const MusculotendonParameters& p) {
  mtuParameters(*d, p.name);  // an unknown name is an InputError
  checkMusculotendonParameters(p, "model '" + d->name + "': MTU '" + p.name + "'");
  d->mtu_overrides[p.name] = p;
}

void applyMuscleStrength(const YamlNode& s, ModelDescription* d) {
  if (!s.isMap()) throw s.error("expected a map from muscle-set names to F0 factors, e.g. {GAS: 0.25}");
  for (const std::string& type : s.keys()) {
    MusculotendonParameters* found = nullptr;
    for (auto& mp : d->muscle_set.muscles)
      if (mp.name == type) found = &mp;
    if (!found)
      throw s[type].error("unknown muscle type '" + type + "' in " + d->muscle_set_path + "; known: " +
                          joinNames(d->muscle_set.muscles, [](const auto& mp) { return mp.name; }));
    found->max_isometric_force_N *= s.getDouble(type, {0.0, 10.0, true});
  }
}

ModelDescription loadModelDescription(const std::string& path) {
  ModelDescription d =
      parse(YamlNode::loadFile(path), std::filesystem::path(path).parent_path().string());
  d.file = path;
  return d;
}

ModelDescription parseModelDescription(const std::string& text, const std::string& source_name,
                                       const std::string& base_dir) {
  return parse(YamlNode::loadString(text, source_name), base_dir);
}

}  // namespace bioloco
