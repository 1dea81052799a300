#include "bioloco/core/Units.h"
#include "bioloco/control/ReflexControllerParameterSpace.h"
#include "bioloco/io/EditDistance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>

#include "bioloco/core/NumberFormat.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const char* kMuscles[kNumMuscleTypes] = {"GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"};
// Swing-initiation offsets the controller uses (and the shipped file lists).
const char* kSwingInitMuscles[] = {"VAS", "RF", "GLU", "HFL"};

struct Entry {
  std::string name;
  std::function<double&(ControllerSetup&)> ref;
  double factor;  // struct value = file value · factor
  double min, max;
};

int muscleIndex(const char* m) {
  MuscleType t;
  parseMuscleType(m, &t);
  return static_cast<int>(t);
}

const std::vector<Entry>& table() {
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> e;
    using P = ReflexControllerParameters;
    auto add = [&](std::string name, double P::*member, double lo, double hi, double factor = 1.0) {
      e.push_back({std::move(name), [member](ControllerSetup& s) -> double& { return s.parameters.*member; },
                   factor, lo, hi});
    };
    auto addMuscles = [&](const std::string& prefix, std::array<double, kNumMuscleTypes> P::*member,
                          const std::vector<const char*>& muscles) {
      for (const char* m : muscles) {
        const int i = muscleIndex(m);
        e.push_back({prefix + m, [member, i](ControllerSetup& s) -> double& { return (s.parameters.*member)[i]; },
                     1.0, 0.0, 1.0});
      }
    };
    auto addPd = [&](const std::string& prefix, PdLaw P::*member, bool target) {
      e.push_back({prefix + "K_per_rad", [member](ControllerSetup& s) -> double& { return (s.parameters.*member).K_per_rad; },
                   1.0, 0.0, kInf});
      e.push_back({prefix + "D_s_per_rad",
                   [member](ControllerSetup& s) -> double& { return (s.parameters.*member).D_s_per_rad; }, 1.0, 0.0,
                   kInf});
      if (target)
        e.push_back({prefix + "target_deg",
                     [member](ControllerSetup& s) -> double& { return (s.parameters.*member).target_rad; }, kRadPerDeg,
                     -180.0, 180.0});
    };
    const std::vector<const char*> all(std::begin(kMuscles), std::end(kMuscles));
    add("sample_rate_Hz", &P::sample_rate_Hz, 500, 100000);
    add("delays_s.hip", &P::delay_hip_s, 0, 0.2);
    add("delays_s.knee", &P::delay_knee_s, 0, 0.2);
    add("delays_s.ankle", &P::delay_ankle_s, 0, 0.2);
    add("delays_s.contact", &P::delay_contact_s, 0, 0.2);
    addMuscles("stance.p.", &P::p, all);
    add("stance.G_SOL", &P::G_SOL, 0, 100);
    add("stance.G_TA", &P::G_TA, 0, 100);
    add("stance.H_TA", &P::H_TA, 0, 3);
    add("stance.G_SOL_TA", &P::G_SOL_TA, 0, 100);
    add("stance.G_GAS", &P::G_GAS, 0, 100);
    add("stance.G_VAS", &P::G_VAS, 0, 100);
    add("stance.k_theta", &P::k_theta, 0, 100);
    add("stance.theta_k_off_deg", &P::theta_k_off_rad, -30, 120, kRadPerDeg);
    addPd("stance.trunk_pd.HAM.", &P::trunk_HAM, true);
    addPd("stance.trunk_pd.GLU.", &P::trunk_GLU, true);
    addPd("stance.trunk_pd.HFL.", &P::trunk_HFL, true);
    addMuscles("stance.s.", &P::s, std::vector<const char*>(std::begin(kSwingInitMuscles), std::end(kSwingInitMuscles)));
    add("stance.d_SI", &P::d_SI, -10, 10);
    addMuscles("swing.q.", &P::q, all);
    add("swing.G_TA", &P::G_TA_swing, 0, 100);
    add("swing.H_TA", &P::H_TA_swing, 0, 3);
    add("swing.G_HAM", &P::G_HAM, 0, 100);
    add("swing.G_GLU", &P::G_GLU, 0, 100);
    add("swing.G_HFL", &P::G_HFL, 0, 100);
    add("swing.H_HFL", &P::H_HFL, 0, 3);
    add("swing.G_HAM_HFL", &P::G_HAM_HFL, 0, 100);
    add("swing.H_HAM", &P::H_HAM, 0, 3);
    add("swing.k_Theta", &P::k_Theta, 0, 100);
    addPd("swing.sp_pd.VAS.", &P::sp_VAS, true);
    addPd("swing.sp_pd.GLU.", &P::sp_GLU, false);
    addPd("swing.sp_pd.HFL.", &P::sp_HFL, false);
    add("swing.theta_h0_deg", &P::theta_h0_rad, -90, 120, kRadPerDeg);
    add("swing.d_SP", &P::d_SP, -10, 10);
    add("balance.c_d_rad_per_m", &P::c_d, -20, 20);
    add("balance.c_v_rad_s_per_m", &P::c_v, -20, 20);
    e.push_back({"initial_state.pelvis_vx_mps",
                 [](ControllerSetup& s) -> double& { return s.initial_state.pelvis_vx_mps; }, 1.0, -10, 10});
    return e;
  }();
  return entries;
}

const std::string kJointPrefix = "initial_state.joints_deg.";

const Entry* findFixed(const std::string& name) {
  for (const Entry& e : table())
    if (e.name == name) return &e;
  return nullptr;
}


std::string lastComponent(const std::string& s) {
  const auto dot = s.rfind('.');
  return dot == std::string::npos ? s : s.substr(dot + 1);
}

[[noreturn]] void unknown(const ControllerSetup& setup, const std::string& name) {
  const auto all = ReflexControllerParameterSpace::parameters(setup);
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::size_t limit = std::max<std::size_t>(3, name.size() / 4);
  for (const auto& p : all) {
    std::size_t d = editDistance(name, p.name);
    // The same last component (e.g. "G_SOL" for "stance.G_SOL") counts as close.
    if (lastComponent(p.name) == lastComponent(name) || lastComponent(p.name) == name) d = std::min<std::size_t>(d, 1);
    if (d <= limit) scored.push_back({d, p.name});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string msg = "unknown controller parameter '" + name + "'";
  if (!scored.empty()) {
    msg += "; did you mean: ";
    for (std::size_t i = 0; i < scored.size() && i < 6; ++i) msg += (i ? ", " : "") + scored[i].second;
  } else {
    msg += "; names look like stance.G_SOL, stance.p.SOL, stance.trunk_pd.HAM.target_deg, swing.d_SP, "
           "balance.c_d_rad_per_m, initial_state.joints_deg.hip_r (" + std::to_string(all.size()) + " in all)";
  }
  throw InputError(msg);
}

bool isJoint(const ControllerSetup& setup, const std::string& name) {
  return name.rfind(kJointPrefix, 0) == 0 && setup.initial_state.joints_deg.count(name.substr(kJointPrefix.size()));
}

}  // namespace

ControllerSetup loadControllerSetup(const std::string& path) {
  ControllerSetup s;
  s.parameters = loadReflexControllerParameters(path);
  s.initial_state = loadGaitInitialState(path);
  return s;
}

std::vector<ControllerParameterInfo> ReflexControllerParameterSpace::parameters(const ControllerSetup& setup) {
  std::vector<ControllerParameterInfo> out;
  for (const Entry& e : table()) out.push_back({e.name, e.min, e.max});
  for (const auto& [joint, v] : setup.initial_state.joints_deg) out.push_back({kJointPrefix + joint, -360, 360});
  return out;
}

bool ReflexControllerParameterSpace::has(const ControllerSetup& setup, const std::string& name) {
  return findFixed(name) || isJoint(setup, name);
}

ControllerParameterInfo ReflexControllerParameterSpace::info(const ControllerSetup& setup, const std::string& name) {
  if (const Entry* e = findFixed(name)) return {e->name, e->min, e->max};
  if (isJoint(setup, name)) return {name, -360, 360};
  unknown(setup, name);
}

double ReflexControllerParameterSpace::get(const ControllerSetup& setup, const std::string& name) {
  if (const Entry* e = findFixed(name)) return e->ref(const_cast<ControllerSetup&>(setup)) / e->factor;
  if (isJoint(setup, name)) return setup.initial_state.joints_deg.at(name.substr(kJointPrefix.size()));
  unknown(setup, name);
}

void ReflexControllerParameterSpace::set(ControllerSetup& setup, const std::string& name, double value) {
  if (const Entry* e = findFixed(name)) {
    e->ref(setup) = e->factor == 1.0 ? value : value * e->factor;
    return;
  }
  if (isJoint(setup, name)) {
    setup.initial_state.joints_deg[name.substr(kJointPrefix.size())] = value;
    return;
  }
  unknown(setup, name);
}

namespace {

// Degrees whose product with kRadPerDeg is exactly `rad` (the loader computes deg·kRadPerDeg), shortest text first.
std::string formatDegrees(double rad) {
  const double q = rad / kRadPerDeg;
  double c = q;
  for (int k = 0; k < 8; ++k, c = std::nextafter(c, kInf)) {
    const std::string t = formatDoubleExact(c);
    if (std::strtod(t.c_str(), nullptr) * kRadPerDeg == rad) return t;
  }
  c = q;
  for (int k = 0; k < 8; ++k, c = std::nextafter(c, -kInf)) {
    const std::string t = formatDoubleExact(c);
    if (std::strtod(t.c_str(), nullptr) * kRadPerDeg == rad) return t;
  }
  return formatDoubleExact(q);
}

std::string f(double x) { return formatDoubleExact(x); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') { out += "\\n"; continue; }
    out += c;
  }
  return out + "\"";
}

std::string scalar(const std::string& v) {
  if (!v.empty()) {
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (end && *end == '\0' && v.find_first_of("infINFnaNAN") == std::string::npos) return v;
  }
  return quoted(v);
}

void writeProvenance(std::ostringstream& y, const std::vector<ProvenanceEntry>& entries, int indent) {
  for (const auto& e : entries) {
    y << std::string(indent, ' ') << e.key << ":";
    if (e.children.empty()) {
      y << " " << scalar(e.value) << "\n";
    } else {
      y << "\n";
      writeProvenance(y, e.children, indent + 2);
    }
  }
}

std::string muscleMap(const std::array<double, kNumMuscleTypes>& a, const std::vector<const char*>& always) {
  std::string out = "{";
  bool first = true;
  // File order of the shipped controller: listed muscles first, then any other non-zero ones.
  std::vector<const char*> order = always;
  for (const char* m : kMuscles)
    if (std::find_if(order.begin(), order.end(), [&](const char* o) { return std::string(o) == m; }) == order.end() &&
        a[muscleIndex(m)] != 0.0)
      order.push_back(m);
  for (const char* m : order) {
    out += (first ? "" : ", ") + std::string(m) + ": " + f(a[muscleIndex(m)]);
    first = false;
  }
  return out + "}";
}

std::string pd(const PdLaw& l, bool target) {
  std::string out = "{K_per_rad: " + f(l.K_per_rad) + ", D_s_per_rad: " + f(l.D_s_per_rad);
  if (target) out += ", target_deg: " + formatDegrees(l.target_rad);
  return out + "}";
}

}  // namespace

std::string writeControllerYaml(const ControllerSetup& setup, const std::vector<ProvenanceEntry>& provenance,
                                const std::string& comment) {
  const ReflexControllerParameters& p = setup.parameters;
  const std::vector<const char*> fileOrder = {"SOL", "TA", "GAS", "VAS", "HAM", "RF", "GLU", "HFL"};
  std::ostringstream y;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) y << "# " << line << "\n";
  }
  y << "format: bioloco-controller/1\n";
  y << "name: " << quoted(p.name) << "\n";
  if (!provenance.empty()) {
    y << "provenance:\n";
    writeProvenance(y, provenance, 2);
  }
  y << "\nsample_rate_Hz: " << f(p.sample_rate_Hz) << "\n";
  y << "delays_s:\n  hip: " << f(p.delay_hip_s) << "\n  knee: " << f(p.delay_knee_s) << "\n  ankle: "
    << f(p.delay_ankle_s) << "\n  contact: " << f(p.delay_contact_s) << "\n";
  y << "\nstance:\n";
  y << "  p: " << muscleMap(p.p, fileOrder) << "\n";
  y << "  G_SOL: " << f(p.G_SOL) << "\n  G_TA: " << f(p.G_TA) << "\n  H_TA: " << f(p.H_TA) << "\n  G_SOL_TA: "
    << f(p.G_SOL_TA) << "\n  G_GAS: " << f(p.G_GAS) << "\n  G_VAS: " << f(p.G_VAS) << "\n  k_theta: "
    << f(p.k_theta) << "\n  theta_k_off_deg: " << formatDegrees(p.theta_k_off_rad) << "\n";
  y << "  trunk_pd:\n    HAM: " << pd(p.trunk_HAM, true) << "\n    GLU: " << pd(p.trunk_GLU, true)
    << "\n    HFL: " << pd(p.trunk_HFL, true) << "\n";
  y << "  s: " << muscleMap(p.s, std::vector<const char*>(std::begin(kSwingInitMuscles), std::end(kSwingInitMuscles)))
    << "\n";
  y << "  d_SI: " << f(p.d_SI) << "\n";
  y << "\nswing:\n";
  y << "  q: " << muscleMap(p.q, fileOrder) << "\n";
  y << "  G_TA: " << f(p.G_TA_swing) << "\n  H_TA: " << f(p.H_TA_swing) << "\n  G_HAM: " << f(p.G_HAM)
    << "\n  G_GLU: " << f(p.G_GLU) << "\n  G_HFL: " << f(p.G_HFL) << "\n  H_HFL: " << f(p.H_HFL)
    << "\n  G_HAM_HFL: " << f(p.G_HAM_HFL) << "\n  H_HAM: " << f(p.H_HAM) << "\n  k_Theta: " << f(p.k_Theta) << "\n";
  y << "  sp_pd:\n    VAS: " << pd(p.sp_VAS, true) << "\n    GLU: " << pd(p.sp_GLU, false) << "\n    HFL: "
    << pd(p.sp_HFL, false) << "\n";
  y << "  theta_h0_deg: " << formatDegrees(p.theta_h0_rad) << "\n  d_SP: " << f(p.d_SP) << "\n";
  y << "\nbalance:\n  c_d_rad_per_m: " << f(p.c_d) << "\n  c_v_rad_s_per_m: " << f(p.c_v)
    << "\n  hip_target_frame: " << (p.hip_target_global ? "global" : "local") << "\n";
  y << "\noptions:\n  sp_replaces: " << (p.sp_replaces ? "true" : "false") << "\n";
  y << "\ninitial_state:\n  pelvis_vx_mps: " << f(setup.initial_state.pelvis_vx_mps) << "\n  joints_deg: {";
  bool first = true;
  for (const auto& [joint, v] : setup.initial_state.joints_deg) {
    y << (first ? "" : ", ") << joint << ": " << f(v);
    first = false;
  }
  y << "}\n";
  return y.str();
}

}  // namespace bioloco
