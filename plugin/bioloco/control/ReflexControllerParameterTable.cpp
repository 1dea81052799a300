#include "bioloco/control/ReflexControllerParameterTable.h"

#include <limits>
#include <stdexcept>

#include "bioloco/core/Units.h"

namespace bioloco {
namespace {

using S = ControllerSetup;
using D = ControllerParameterDeclaration;

D number(const char* key, const char* symbol, const char* unit, double lo, double hi, const char* source,
         const char* meaning, double& (*ref)(S&)) {
  D d;
  d.key = key, d.symbol = symbol, d.unit = unit, d.min = lo, d.max = hi, d.source = source, d.meaning = meaning;
  d.number = ref;
  return d;
}
D angle(const char* key, const char* symbol, double lo, double hi, const char* source, const char* meaning,
        double& (*ref)(S&)) {
  D d = number(key, symbol, "deg", lo, hi, source, meaning, ref);
  d.kind = ControllerValueKind::kAngle;
  return d;
}
D muscles(const char* key, const char* symbol, const char* source, const char* meaning, MuscleValueMap& (*ref)(S&)) {
  D d = number(key, symbol, "1", 0, 1, source, meaning, nullptr);
  d.kind = ControllerValueKind::kMuscleValues;
  d.muscles = ref;
  return d;
}
D flag(const char* key, const char* symbol, bool fallback, const char* source, const char* meaning, bool& (*ref)(S&)) {
  D d = number(key, symbol, "", 0, 0, source, meaning, nullptr);
  d.kind = ControllerValueKind::kFlag;
  d.flag = ref;
  d.required = false;
  d.default_value = fallback ? 1 : 0;
  return d;
}
D choice(const char* key, const char* symbol, const char* first, const char* second, bool fallback_second,
         const char* source, const char* meaning, bool& (*ref)(S&)) {
  D d = flag(key, symbol, fallback_second, source, meaning, ref);
  d.kind = ControllerValueKind::kChoice;
  d.choices[0] = first, d.choices[1] = second;
  return d;
}
D optional(D d, double fallback) {
  d.required = false;
  d.default_value = fallback;
  return d;
}

// The member a declaration fills (a captureless lambda, so it converts to the declaration's function pointer).
#define BIOLOCO_MEMBER(expr) [](S& s) -> auto& { return s.expr; }

std::vector<D> makeTable() {
  const double gain = 100;  // force, length and PD gains: [0, 100] (per F/F0, per l/l_opt, per rad, s per rad)
  const char* kLengthOffset = "l_opt";
  std::vector<D> t = {
      optional(number("sample_rate_Hz", "1/h", "Hz", 500, 100000,
                      "§3: the paper simulates and controls at 2400 Hz",
                      "sampling rate of the delay lines and the phase machine", BIOLOCO_MEMBER(parameters.sample_rate_Hz)),
               2400),
      // ---- §4.1 neural delays (GH2010 §3.1) ----
      number("delays_s.hip", "Δt_hip", "s", 0, 0.2, "§4.1 (GH2010 short loop: 5 ms)",
             "delay of GLU, HFL, HAM, RF, the hip angle, d̃ and the trunk Θ", BIOLOCO_MEMBER(parameters.delay_hip_s)),
      number("delays_s.knee", "Δt_VAS", "s", 0, 0.2, "§4.1 (GH2010 mid loop: 10 ms)",
             "delay of VAS and the knee angle", BIOLOCO_MEMBER(parameters.delay_knee_s)),
      number("delays_s.ankle", "Δt_ankle", "s", 0, 0.2, "§4.1 (GH2010 long loop: 20 ms)",
             "delay of SOL, GAS and TA", BIOLOCO_MEMBER(parameters.delay_ankle_s)),
      number("delays_s.contact", "Δt_contact", "s", 0, 0.2, "§4.1 (GH2010: 10 ms)",
             "delay of the ground-contact signal (stance ↔ swing)", BIOLOCO_MEMBER(parameters.delay_contact_s)),
      // ---- §4.2 stance ----
      muscles("stance.p", "p_m", "§4.2 stance table (GH2010 S0; S0_bal for HAM, GLU, HFL)",
              "stance pre-stimulation of each MTU type of the model's muscle set (all of them)",
              BIOLOCO_MEMBER(parameters.p)),
      number("stance.G_SOL", "G_SOL", "1", 0, gain, "§4.2 SOL: p + u^F_SOL (GH2010 G_SOL)",
             "SOL positive force feedback, u per F/F0", BIOLOCO_MEMBER(parameters.G_SOL)),
      number("stance.G_TA", "G_TA", "1", 0, gain, "§4.2 TA: p + u^L_TA − u^F_SOL (GH2010 G_TA)",
             "TA length feedback, u per l/l_opt", BIOLOCO_MEMBER(parameters.G_TA)),
      number("stance.H_TA", "H_TA", kLengthOffset, 0, 3, "§4.2 TA u^L_TA (GH2010 l_off,TA)",
             "TA length feedback offset", BIOLOCO_MEMBER(parameters.H_TA)),
      number("stance.G_SOL_TA", "G_SOL,TA", "1", 0, gain, "§4.2 TA −u^F_SOL, a gain of its own (GH2010 G_SOL,TA)",
             "SOL force inhibition of TA, u per F/F0", BIOLOCO_MEMBER(parameters.G_SOL_TA)),
      number("stance.G_GAS", "G_GAS", "1", 0, gain, "§4.2 GAS: p + u^F_GAS (GH2010 G_GAS)",
             "GAS positive force feedback", BIOLOCO_MEMBER(parameters.G_GAS)),
      number("stance.G_VAS", "G_VAS", "1", 0, gain, "§4.2 VAS: p + u^F_VAS + … (GH2010 G_VAS)",
             "VAS positive force feedback", BIOLOCO_MEMBER(parameters.G_VAS)),
      number("stance.k_theta", "k_θ", "1/rad", 0, gain,
             "§4.2 VAS {k_θ·(θ_k − θ_k^off)}₋ while θ̇_k < 0 (GH2010 k_φ)",
             "VAS inhibition per rad of knee over-extension", BIOLOCO_MEMBER(parameters.k_theta)),
      angle("stance.theta_k_off_deg", "θ_k^off", -30, 120, "§4.2 VAS (GH2010 φ_k,off = 170° inner angle)",
            "knee flexion below which an extending knee inhibits VAS", BIOLOCO_MEMBER(parameters.theta_k_off_rad)),
      number("stance.trunk_pd.HAM.K_per_rad", "K_HAM", "1/rad", 0, gain, "§4.2 HAM {u^Θ_HAM}_lead (GH2010 k_p)",
             "trunk-lean PD gain of HAM, lead leg only; positive part", BIOLOCO_MEMBER(parameters.trunk_HAM.K_per_rad)),
      number("stance.trunk_pd.HAM.D_s_per_rad", "D_HAM", "s/rad", 0, gain, "§4.2 HAM u^Θ (GH2010 k_d)",
             "trunk-lean PD damping of HAM", BIOLOCO_MEMBER(parameters.trunk_HAM.D_s_per_rad)),
      angle("stance.trunk_pd.HAM.target_deg", "Θ_HAM", -180, 180, "§4.2 HAM u^Θ (GH2010 θ_ref = 6°)",
            "trunk-lean target of HAM (forward lean +)", BIOLOCO_MEMBER(parameters.trunk_HAM.target_rad)),
      number("stance.trunk_pd.GLU.K_per_rad", "K_GLU", "1/rad", 0, gain, "§4.2 GLU {u^Θ_GLU}_lead (GH2010 k_p)",
             "trunk-lean PD gain of GLU, lead leg only; positive part", BIOLOCO_MEMBER(parameters.trunk_GLU.K_per_rad)),
      number("stance.trunk_pd.GLU.D_s_per_rad", "D_GLU", "s/rad", 0, gain, "§4.2 GLU u^Θ (GH2010 k_d)",
             "trunk-lean PD damping of GLU", BIOLOCO_MEMBER(parameters.trunk_GLU.D_s_per_rad)),
      angle("stance.trunk_pd.GLU.target_deg", "Θ_GLU", -180, 180, "§4.2 GLU u^Θ (GH2010 θ_ref = 6°)",
            "trunk-lean target of GLU", BIOLOCO_MEMBER(parameters.trunk_GLU.target_rad)),
      number("stance.trunk_pd.HFL.K_per_rad", "K_HFL", "1/rad", 0, gain, "§4.2 HFL {u^Θ_HFL}_lead (GH2010 k_p)",
             "trunk-lean PD gain of HFL, lead leg only; negated negative part",
             BIOLOCO_MEMBER(parameters.trunk_HFL.K_per_rad)),
      number("stance.trunk_pd.HFL.D_s_per_rad", "D_HFL", "s/rad", 0, gain, "§4.2 HFL u^Θ (GH2010 k_d)",
             "trunk-lean PD damping of HFL", BIOLOCO_MEMBER(parameters.trunk_HFL.D_s_per_rad)),
      angle("stance.trunk_pd.HFL.target_deg", "Θ_d", -180, 180, "§4.2 HFL u^Θ; §4.3 Θ_d (GH2010 θ_ref = 6°)",
            "trunk-lean target of HFL, also Θ_d of the swing HFL law", BIOLOCO_MEMBER(parameters.trunk_HFL.target_rad)),
      muscles("stance.s", "s_m", "§4.2 swing-initiation column (GH2010 ΔS = 0.25 for GLU, HFL)",
              "swing-initiation offsets: VAS −s, RF +s, GLU −s, HFL +s (those four are required)",
              BIOLOCO_MEMBER(parameters.s)),
      number("stance.d_SI", "d̃_SI", "leg lengths", -10, 10, "§4 Fig. 4: swing initiation when d̃ > d̃_SI (not in GH2010)",
             "swing-initiation threshold of the normalized COM–ankle distance", BIOLOCO_MEMBER(parameters.d_SI)),
      // ---- §4.3 swing ----
      muscles("swing.q", "q_m", "§4.3 swing table (GH2010 S0 in swing)",
              "swing pre-stimulation of each MTU type of the model's muscle set (all of them)",
              BIOLOCO_MEMBER(parameters.q)),
      number("swing.G_TA", "G_TA (swing)", "1", 0, gain, "§4.3 TA: q + u^L_TA (GH2010 G_TA, no SOL inhibition)",
             "TA length feedback in swing", BIOLOCO_MEMBER(parameters.G_TA_swing)),
      number("swing.H_TA", "H_TA (swing)", kLengthOffset, 0, 3, "§4.3 TA u^L_TA (GH2010 l_off,TA)",
             "TA length feedback offset in swing", BIOLOCO_MEMBER(parameters.H_TA_swing)),
      number("swing.G_HAM", "G_HAM", "1", 0, gain, "§4.3 HAM: q + u^F_HAM (GH2010 G_HAM)",
             "HAM positive force feedback in swing", BIOLOCO_MEMBER(parameters.G_HAM)),
      number("swing.G_GLU", "G_GLU", "1", 0, gain, "§4.3 GLU: q + u^F_GLU (GH2010 G_GLU)",
             "GLU positive force feedback in swing", BIOLOCO_MEMBER(parameters.G_GLU)),
      number("swing.G_HFL", "G_HFL", "1", 0, gain, "§4.3 HFL: q + u^L_HFL − u^L_HAM + k_Θ·(Θ_lto − Θ_d) (GH2010 G_HFL)",
             "HFL length feedback", BIOLOCO_MEMBER(parameters.G_HFL)),
      number("swing.H_HFL", "H_HFL", kLengthOffset, 0, 3, "§4.3 HFL u^L_HFL (GH2010 l_off,HFL)",
             "HFL length feedback offset", BIOLOCO_MEMBER(parameters.H_HFL)),
      number("swing.G_HAM_HFL", "G_HAM,HFL", "1", 0, gain, "§4.3 HFL −u^L_HAM (GH2010 G_HAM,HFL)",
             "HAM length feedback that suppresses HFL", BIOLOCO_MEMBER(parameters.G_HAM_HFL)),
      number("swing.H_HAM", "H_HAM", kLengthOffset, 0, 3, "§4.3 HFL −u^L_HAM (GH2010 l_off,HAM)",
             "offset of that HAM length feedback", BIOLOCO_MEMBER(parameters.H_HAM)),
      number("swing.k_Theta", "k_Θ", "1/rad", 0, gain, "§4.3 HFL k_Θ·(Θ_lto − Θ_d) (GH2010 k_lean)",
             "HFL excitation per rad of trunk lean at lift-off beyond Θ_d", BIOLOCO_MEMBER(parameters.k_Theta)),
      number("swing.sp_pd.VAS.K_per_rad", "K_VAS (SP)", "1/rad", 0, gain, "§4.3 stance preparation VAS: q + u^θk_VAS",
             "knee PD gain of VAS in stance preparation; positive part", BIOLOCO_MEMBER(parameters.sp_VAS.K_per_rad)),
      number("swing.sp_pd.VAS.D_s_per_rad", "D_VAS (SP)", "s/rad", 0, gain, "§4.3 stance preparation VAS",
             "knee PD damping of VAS in stance preparation", BIOLOCO_MEMBER(parameters.sp_VAS.D_s_per_rad)),
      angle("swing.sp_pd.VAS.target_deg", "θ_k (SP)", -180, 180, "§4.3 stance preparation VAS",
            "knee-flexion target of stance preparation", BIOLOCO_MEMBER(parameters.sp_VAS.target_rad)),
      number("swing.sp_pd.GLU.K_per_rad", "K_GLU (SP)", "1/rad", 0, gain, "§4.3 stance preparation GLU: q + u^θh_GLU",
             "hip PD gain of GLU toward θ_h; positive part", BIOLOCO_MEMBER(parameters.sp_GLU.K_per_rad)),
      number("swing.sp_pd.GLU.D_s_per_rad", "D_GLU (SP)", "s/rad", 0, gain, "§4.3 stance preparation GLU",
             "hip PD damping of GLU", BIOLOCO_MEMBER(parameters.sp_GLU.D_s_per_rad)),
      number("swing.sp_pd.HFL.K_per_rad", "K_HFL (SP)", "1/rad", 0, gain, "§4.3 stance preparation HFL: q + u^θh_HFL",
             "hip PD gain of HFL toward θ_h; negated negative part", BIOLOCO_MEMBER(parameters.sp_HFL.K_per_rad)),
      number("swing.sp_pd.HFL.D_s_per_rad", "D_HFL (SP)", "s/rad", 0, gain, "§4.3 stance preparation HFL",
             "hip PD damping of HFL", BIOLOCO_MEMBER(parameters.sp_HFL.D_s_per_rad)),
      angle("swing.theta_h0_deg", "θ_h0", -90, 120, "§4.3 θ_h, the base of the SIMBICON law (not in GH2010)",
            "hip-flexion target of stance preparation before balance feedback", BIOLOCO_MEMBER(parameters.theta_h0_rad)),
      number("swing.d_SP", "d̃_SP", "leg lengths", -10, 10, "§4 Fig. 4: stance preparation when d̃ < d̃_SP (not in GH2010)",
             "stance-preparation threshold of the normalized COM–ankle distance", BIOLOCO_MEMBER(parameters.d_SP)),
      // ---- SIMBICON balance feedback (§4.3, Yin et al. 2007) ----
      number("balance.c_d_rad_per_m", "c_d", "rad/m", -20, 20, "§4.3 θ_h = θ_h0 + c_d·d + c_v·v (Yin et al. 2007)",
             "hip target per m of stance ankle → COM distance", BIOLOCO_MEMBER(parameters.c_d)),
      number("balance.c_v_rad_s_per_m", "c_v", "rad·s/m", -20, 20, "§4.3 SIMBICON law (Yin et al. 2007)",
             "hip target per m/s of COM velocity", BIOLOCO_MEMBER(parameters.c_v)),
      choice("balance.hip_target_frame", "", "local", "global", false,
             "§4.3 (ambiguous: SIMBICON targets the global thigh angle)",
             "θ_h is the local hip flexion (local) or the thigh's global angle, hip flexion − Θ (global)",
             BIOLOCO_MEMBER(parameters.hip_target_global)),
      // ---- options ----
      flag("options.sp_replaces", "", true, "§4.3 (ambiguous: the paper's equations replace)",
           "stance preparation replaces the swing GLU, HFL, VAS laws (true) or adds its PD terms to them (false)",
           BIOLOCO_MEMBER(parameters.sp_replaces)),
      // ---- §5 initial state ----
      number("initial_state.pelvis_vx_mps", "v_x0", "m/s", -10, 10, "§5 (optimized with the controller; GH2010 1.3 m/s)",
             "initial forward velocity of every body", BIOLOCO_MEMBER(initial_state.pelvis_vx_mps)),
  };
  D joints = number("initial_state.joints_deg", "φ_0", "deg", -360, 360, "§5 (GH2010 initial joint angles)",
                    "initial inner angles of named model coordinates", nullptr);
  joints.kind = ControllerValueKind::kCoordinateValues;
  joints.coordinates = BIOLOCO_MEMBER(initial_state.joints_deg);
  t.push_back(joints);
  D clearance = optional(number("initial_state.contact_clearance_m", "h_0", "m", -0.05, 10,
                              "bioloco (GH2010 starts the stance foot on the ground)",
                              "height of the lowest contact point above the ground at the start; −0.001 starts "
                              "the supporting foot 1 mm in the ground, > 0 drops the model",
                              BIOLOCO_MEMBER(initial_state.contact_clearance_m)),
                       -0.001);
  clearance.omit_when_default = true;
  t.push_back(clearance);
  return t;
}
#undef BIOLOCO_MEMBER

std::string firstComponent(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? "" : key.substr(0, dot);
}

void insert(ControllerKeyNode& root, const D& d) {
  ControllerKeyNode* node = &root;
  const std::string key = d.key;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::string path = key.substr(0, dot);
    ControllerKeyNode* child = nullptr;
    for (auto& c : node->children)
      if (c.name == part) child = &c;
    if (!child) {
      node->children.push_back({part, path, nullptr, {}, false});
      child = &node->children.back();
    }
    if (dot == std::string::npos) {
      child->parameter = &d;
      return;
    }
    node = child;
    start = dot + 1;
  }
}

// A map is required in its parent when it holds a required key, unless it is an optional top-level block.
bool markRequired(ControllerKeyNode& n, int depth) {
  if (n.parameter) return n.required = n.parameter->required;
  bool any = false;
  for (auto& c : n.children) any = markRequired(c, depth + 1) || any;
  if (depth == 1)
    for (const auto& s : controllerFileSections())
      if (n.name == s.key && s.optional) any = false;
  return n.required = any;
}

}  // namespace

double ControllerParameterDeclaration::toStruct(double v) const {
  return kind == ControllerValueKind::kAngle ? v * kRadPerDeg : v;
}
double ControllerParameterDeclaration::toFile(double v) const {
  return kind == ControllerValueKind::kAngle ? v / kRadPerDeg : v;
}

const std::vector<ControllerParameterDeclaration>& controllerParameterTable() {
  static const std::vector<D> table = makeTable();
  return table;
}

const std::vector<ControllerFileSection>& controllerFileSections() {
  static const std::vector<ControllerFileSection> sections = {
      {"", "Sampling", false, true},
      {"delays_s", "Neural delays (§4.1)", false, false},
      {"stance", "Stance laws (§4.2)", false, true},
      {"swing", "Swing laws and stance preparation (§4.3)", false, true},
      {"balance", "Balance feedback (§4.3, SIMBICON)", false, true},
      {"options", "Options", true, true},
      {"initial_state", "Initial state (§5)", true, true},
  };
  return sections;
}

const ControllerFileSection& controllerFileSectionOf(const ControllerParameterDeclaration& d) {
  const std::string top = firstComponent(d.key);
  for (const auto& s : controllerFileSections())
    if (top == s.key) return s;
  throw std::logic_error(std::string("controller parameter table: no section for ") + d.key);
}

const std::vector<std::string>& controllerFileMetadataKeys() {
  static const std::vector<std::string> keys = {"format", "name", "source", "provenance"};
  return keys;
}

const ControllerKeyNode& controllerFileKeyTree() {
  static const ControllerKeyNode tree = [] {
    ControllerKeyNode root;
    for (const D& d : controllerParameterTable()) {
      controllerFileSectionOf(d);  // every declaration belongs to a section
      insert(root, d);
    }
    for (auto& c : root.children) markRequired(c, 1);
    root.required = true;
    return root;
  }();
  return tree;
}

}  // namespace bioloco
