#include "bioloco/control/GaitInitialState.h"

#include "bioloco/io/YamlNode.h"

namespace bioloco {

GaitInitialState loadGaitInitialState(const std::string& path) {
  const YamlNode root = YamlNode::loadFile(path);
  GaitInitialState init;
  if (!root.has("initial_state")) return init;
  const YamlNode n = root["initial_state"];
  n.expectKeys({"pelvis_vx_mps", "joints_deg"}, {"contact_clearance_m"});
  init.pelvis_vx_mps = n.getDouble("pelvis_vx_mps", Range::closed(-10, 10));
  init.contact_clearance_m = n.getDouble("contact_clearance_m", init.contact_clearance_m, Range::closed(-0.05, 10));
  const YamlNode j = n["joints_deg"];
  for (const auto& k : j.keys()) init.joints_deg[k] = j.getDouble(k, Range::closed(-360, 360));
  return init;
}

}  // namespace bioloco
