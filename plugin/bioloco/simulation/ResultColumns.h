#pragma once
/** @file
 * The column names of a result folder's `timeseries.csv` (GaitSimulation::timeSeriesColumns writes them; the
 * result readers, exports, renderers, the validation report and the Python scripts of tools/ and validation/
 * read them by name). Every name is made here, by one function per quantity, so that writer and readers cannot
 * drift apart. Names end in their unit: _m, _mps, _deg, _deg_per_s, _N, _Nm, _W; `phase_r` is a GaitPhase
 * number (control/GaitPhase.h) and the MTU columns `_u`, `_a`, `_lCE_norm` are dimensionless.
 *
 * Ground axes are Simbody's Ground frame of the model: x forward, y up, z to the walker's right (towards the
 * side camera). A planar model records z = 0 (com_z_m, root_z_m) and no out-of-plane force (grf_r_z_N).
 */
#include <array>
#include <string>

namespace bioloco {

/** An axis of the Ground frame. */
enum class GroundAxis { X = 0, Y = 1, Z = 2 };
constexpr std::array<GroundAxis, 3> kGroundAxes = {GroundAxis::X, GroundAxis::Y, GroundAxis::Z};
/** "x", "y" or "z". */
const char* toString(GroundAxis axis);

/** A sagittal leg joint of the reflex walker (the keys of a model leg's `joints:` map and the joint names of
 *  the muscle set). */
enum class LegJoint { Hip = 0, Knee = 1, Ankle = 2 };
constexpr std::array<LegJoint, 3> kLegJoints = {LegJoint::Hip, LegJoint::Knee, LegJoint::Ankle};
/** "hip", "knee" or "ankle". */
const char* toString(LegJoint joint);

/** A recorded quantity of one MTU (MusculotendonOutputs, muscle/MusculotendonForce.h). */
enum class MuscleQuantity {
  Excitation,             ///< `_u`: neural excitation u (0..1)
  Activation,             ///< `_a`: activation a (0..1)
  TendonForce,            ///< `_F_N`: MTU (tendon) force (N)
  NormalizedFiberLength,  ///< `_lCE_norm`: fiber length / optimal fiber length
  FiberVelocity,          ///< `_vCE_mps`: fiber velocity (m/s, < 0 shortening)
  MetabolicRate,          ///< `_metabolic_W`: metabolic energy rate (W)
};
/** In the order of the time series (u, a, F, lCE, vCE, metabolic rate). */
constexpr std::array<MuscleQuantity, 6> kMuscleQuantities = {
    MuscleQuantity::Excitation,    MuscleQuantity::Activation,    MuscleQuantity::TendonForce,
    MuscleQuantity::NormalizedFiberLength, MuscleQuantity::FiberVelocity, MuscleQuantity::MetabolicRate};

namespace columns {

/** `time_s`: simulated time (s); always the first column. */
std::string time();
/** `com_x_m`, `com_y_m`, `com_z_m`: whole-body mass centre in Ground (m). */
std::string comPosition(GroundAxis axis);
/** `com_vx_mps` (recorded), `com_vy_mps`, `com_vz_mps`: mass-centre velocity in Ground (m/s). */
std::string comVelocity(GroundAxis axis);
/** `trunk_lean_deg`: the controller's trunk lean Θ (deg, forward +; ReflexController::getTrunkLean). */
std::string trunkLean();
/** `root_x_m`, `root_y_m`, `root_z_m`: origin of the root body (the body on Ground; the GH2010 hip point). */
std::string rootPosition(GroundAxis axis);
/** `root_qw`, `root_qx`, `root_qy`, `root_qz` (component 0–3): the root body's orientation in Ground as a unit
 *  quaternion (w first, Simbody's order); with the root position it poses a free (quaternion) root, whose rotation
 *  is no scalar coordinate. */
std::string rootOrientation(int component);
/** A model coordinate: `NAME_deg` (rotational: the GH2010 inner angle φ, core/JointCoordinate.h) or `NAME_m`
 *  (translational). */
std::string coordinate(const std::string& name, bool rotational);
/** Its rate: `NAME_vel_deg_per_s` or `NAME_vel_mps`. */
std::string coordinateVelocity(const std::string& name, bool rotational);
/** Clinical sagittal angle of a leg (deg): `hip_flexion_r_deg` (180 − φ_hip), `knee_flexion_r_deg`
 *  (180 − φ_knee), `ankle_dorsiflexion_r_deg` (90 − φ_ankle); the signs of the human reference data. */
std::string clinicalAngle(LegJoint joint, const std::string& leg_suffix);
/** `hip_r_muscle_torque_Nm`: sum of the leg's MTU torques on the joint (N·m; + extension / plantarflexion). */
std::string muscleTorque(LegJoint joint, const std::string& leg_suffix);
/** `hip_r_limit_torque_Nm`: soft joint-limit torque on the joint's coordinate (N·m, same sign). */
std::string limitTorque(LegJoint joint, const std::string& leg_suffix);
/** `grf_r_x_N`, `grf_r_y_N` (vertical), `grf_r_z_N`: ground reaction force on the leg's foot in Ground (N). */
std::string grf(const std::string& leg_suffix, GroundAxis axis);
/** `phase_r`: the leg's GaitPhase as a number (0 stance, 1 swing initiation, 2 swing, 3 stance preparation). */
std::string phase(const std::string& leg_suffix);
/** An MTU quantity: `SOL_r_u`, `SOL_r_a`, `SOL_r_F_N`, `SOL_r_lCE_norm`, `SOL_r_vCE_mps`, `SOL_r_metabolic_W`
 *  (`mtu` is the MTU name, type + leg suffix). */
std::string muscle(const std::string& mtu, MuscleQuantity quantity);
/** The column-name ending of an MTU quantity ("_a", ...). */
const char* muscleColumnEnding(MuscleQuantity quantity);
/** True when `column` is `MTU + ending of quantity` for a non-empty MTU name; the MTU name goes to `mtu`. */
bool parseMuscleColumn(const std::string& column, MuscleQuantity quantity, std::string* mtu);

}  // namespace columns
}  // namespace bioloco
