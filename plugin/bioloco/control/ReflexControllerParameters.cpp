#include "bioloco/core/Units.h"
#include "bioloco/control/ReflexControllerParameters.h"

#include <cmath>

#include "bioloco/io/YamlNode.h"

namespace bioloco {
namespace {
const char* kNames[kNumMuscleTypes] = {"GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"};

std::array<double, kNumMuscleTypes> perMuscle(const YamlNode& n, const std::vector<std::string>& required,
                                              Range range) {
  std::vector<std::string> all(std::begin(kNames), std::end(kNames));
  n.expectKeys(required, all);
  std::array<double, kNumMuscleTypes> out{};
  for (int i = 0; i < kNumMuscleTypes; ++i) out[i] = n.getDouble(kNames[i], 0.0, range);
  return out;
}

PdLaw pd(const YamlNode& n, bool withTarget) {
  if (withTarget) n.expectKeys({"K_per_rad", "D_s_per_rad", "target_deg"});
  else n.expectKeys({"K_per_rad", "D_s_per_rad"});
  PdLaw l;
  l.K_per_rad = n.getDouble("K_per_rad", Range::nonNegative());
  l.D_s_per_rad = n.getDouble("D_s_per_rad", Range::nonNegative());
  if (withTarget) l.target_rad = n.getDouble("target_deg", Range::closed(-180, 180)) * kRadPerDeg;
  return l;
}

ReflexControllerParameters parse(const YamlNode& root) {
  root.expectKeys({"format", "delays_s", "stance", "swing", "balance"},
                  {"name", "source", "provenance", "sample_rate_Hz", "options", "initial_state"});
  root.expectFormat("bioloco-controller/1");
  ReflexControllerParameters p;
  p.name = root.getString("name", "");
  p.sample_rate_Hz = root.getDouble("sample_rate_Hz", 2400.0, Range::closed(500, 100000));

  const YamlNode d = root["delays_s"];
  d.expectKeys({"hip", "knee", "ankle", "contact"});
  p.delay_hip_s = d.getDouble("hip", Range::closed(0, 0.2));
  p.delay_knee_s = d.getDouble("knee", Range::closed(0, 0.2));
  p.delay_ankle_s = d.getDouble("ankle", Range::closed(0, 0.2));
  p.delay_contact_s = d.getDouble("contact", Range::closed(0, 0.2));

  const Range gain = Range::closed(0, 100);
  const YamlNode st = root["stance"];
  st.expectKeys({"p", "G_SOL", "G_TA", "H_TA", "G_SOL_TA", "G_GAS", "G_VAS", "k_theta", "theta_k_off_deg",
                 "trunk_pd", "s", "d_SI"});
  p.p = perMuscle(st["p"], {"GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"}, Range::closed(0, 1));
  p.G_SOL = st.getDouble("G_SOL", gain);
  p.G_TA = st.getDouble("G_TA", gain);
  p.H_TA = st.getDouble("H_TA", Range::closed(0, 3));
  p.G_SOL_TA = st.getDouble("G_SOL_TA", gain);
  p.G_GAS = st.getDouble("G_GAS", gain);
  p.G_VAS = st.getDouble("G_VAS", gain);
  p.k_theta = st.getDouble("k_theta", gain);
  p.theta_k_off_rad = st.getDouble("theta_k_off_deg", Range::closed(-30, 120)) * kRadPerDeg;
  const YamlNode tp = st["trunk_pd"];
  tp.expectKeys({"HAM", "GLU", "HFL"});
  p.trunk_HAM = pd(tp["HAM"], true);
  p.trunk_GLU = pd(tp["GLU"], true);
  p.trunk_HFL = pd(tp["HFL"], true);
  p.s = perMuscle(st["s"], {"VAS", "RF", "GLU", "HFL"}, Range::closed(0, 1));
  p.d_SI = st.getDouble("d_SI", Range::closed(-10, 10));

  const YamlNode sw = root["swing"];
  sw.expectKeys({"q", "G_TA", "H_TA", "G_HAM", "G_GLU", "G_HFL", "H_HFL", "G_HAM_HFL", "H_HAM", "k_Theta",
                 "sp_pd", "theta_h0_deg", "d_SP"});
  p.q = perMuscle(sw["q"], {"GLU", "HFL", "HAM", "RF", "VAS", "GAS", "SOL", "TA"}, Range::closed(0, 1));
  p.G_TA_swing = sw.getDouble("G_TA", gain);
  p.H_TA_swing = sw.getDouble("H_TA", Range::closed(0, 3));
  p.G_HAM = sw.getDouble("G_HAM", gain);
  p.G_GLU = sw.getDouble("G_GLU", gain);
  p.G_HFL = sw.getDouble("G_HFL", gain);
  p.H_HFL = sw.getDouble("H_HFL", Range::closed(0, 3));
  p.G_HAM_HFL = sw.getDouble("G_HAM_HFL", gain);
  p.H_HAM = sw.getDouble("H_HAM", Range::closed(0, 3));
  p.k_Theta = sw.getDouble("k_Theta", gain);
  const YamlNode sp = sw["sp_pd"];
  sp.expectKeys({"VAS", "GLU", "HFL"});
  p.sp_VAS = pd(sp["VAS"], true);
  p.sp_GLU = pd(sp["GLU"], false);
  p.sp_HFL = pd(sp["HFL"], false);
  p.theta_h0_rad = sw.getDouble("theta_h0_deg", Range::closed(-90, 120)) * kRadPerDeg;
  p.d_SP = sw.getDouble("d_SP", Range::closed(-10, 10));

  const YamlNode b = root["balance"];
  b.expectKeys({"c_d_rad_per_m", "c_v_rad_s_per_m"}, {"hip_target_frame"});
  p.c_d = b.getDouble("c_d_rad_per_m", Range::closed(-20, 20));
  p.c_v = b.getDouble("c_v_rad_s_per_m", Range::closed(-20, 20));
  if (b.has("hip_target_frame")) p.hip_target_global = b.getChoice("hip_target_frame", {"local", "global"}) == "global";

  if (root.has("options")) {
    const YamlNode o = root["options"];
    o.expectKeys({}, {"sp_replaces"});
    p.sp_replaces = o.getBool("sp_replaces", p.sp_replaces);
  }
  return p;
}

}  // namespace

const char* toString(MuscleType m) { return kNames[static_cast<int>(m)]; }

bool parseMuscleType(const std::string& name, MuscleType* out) {
  for (int i = 0; i < kNumMuscleTypes; ++i)
    if (name == kNames[i]) {
      *out = static_cast<MuscleType>(i);
      return true;
    }
  return false;
}

ReflexControllerParameters loadReflexControllerParameters(const std::string& path) {
  return parse(YamlNode::loadFile(path));
}
ReflexControllerParameters parseReflexControllerParameters(const std::string& text, const std::string& source) {
  return parse(YamlNode::loadString(text, source));
}

}  // namespace bioloco
