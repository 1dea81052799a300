#include "bioloco/simulation/ResultColumns.h"

namespace bioloco {

const char* toString(GroundAxis a) {
  switch (a) {
    case GroundAxis::X: return "x";
    case GroundAxis::Y: return "y";
    case GroundAxis::Z: return "z";
  }
  return "?";
}

const char* toString(LegJoint j) {
  switch (j) {
    case LegJoint::Hip: return "hip";
    case LegJoint::Knee: return "knee";
    case LegJoint::Ankle: return "ankle";
  }
  return "?";
}

namespace columns {

std::string time() { return "time_s"; }
std::string comPosition(GroundAxis a) { return std::string("com_") + toString(a) + "_m"; }
std::string comVelocity(GroundAxis a) { return std::string("com_v") + toString(a) + "_mps"; }
std::string trunkLean() { return "trunk_lean_deg"; }
std::string rootPosition(GroundAxis a) { return std::string("root_") + toString(a) + "_m"; }
std::string rootOrientation(int k) {
  static const char* const names[4] = {"root_qw", "root_qx", "root_qy", "root_qz"};
  return names[k];
}

std::string coordinate(const std::string& name, bool rotational) { return name + (rotational ? "_deg" : "_m"); }
std::string coordinateVelocity(const std::string& name, bool rotational) {
  return name + (rotational ? "_vel_deg_per_s" : "_vel_mps");
}

std::string clinicalAngle(LegJoint j, const std::string& sfx) {
  const char* stem = j == LegJoint::Hip ? "hip_flexion" : j == LegJoint::Knee ? "knee_flexion" : "ankle_dorsiflexion";
  return stem + sfx + "_deg";
}
std::string muscleTorque(LegJoint j, const std::string& sfx) { return toString(j) + sfx + "_muscle_torque_Nm"; }
std::string limitTorque(LegJoint j, const std::string& sfx) { return toString(j) + sfx + "_limit_torque_Nm"; }
std::string grf(const std::string& sfx, GroundAxis a) { return "grf" + sfx + "_" + toString(a) + "_N"; }
std::string phase(const std::string& sfx) { return "phase" + sfx; }

const char* muscleColumnEnding(MuscleQuantity q) {
  switch (q) {
    case MuscleQuantity::Excitation: return "_u";
    case MuscleQuantity::Activation: return "_a";
    case MuscleQuantity::TendonForce: return "_F_N";
    case MuscleQuantity::NormalizedFiberLength: return "_lCE_norm";
    case MuscleQuantity::FiberVelocity: return "_vCE_mps";
    case MuscleQuantity::MetabolicRate: return "_metabolic_W";
  }
  return "?";
}
std::string muscle(const std::string& mtu, MuscleQuantity q) { return mtu + muscleColumnEnding(q); }

bool parseMuscleColumn(const std::string& column, MuscleQuantity q, std::string* mtu) {
  const std::string end = muscleColumnEnding(q);
  if (column.size() <= end.size() || column.compare(column.size() - end.size(), end.size(), end) != 0) return false;
  if (mtu) *mtu = column.substr(0, column.size() - end.size());
  return true;
}

}  // namespace columns
}  // namespace bioloco
