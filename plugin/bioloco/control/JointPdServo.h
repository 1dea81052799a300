#pragma once
/** @file
 * Joint-space PD servos (paper §4.4: "the remaining DOFs are controlled by PD servos"), as one Simbody force
 * element for any number of coordinates: τ = k_p·(θ_target − θ) − k_d·θ̇ on each coordinate's inner angle θ
 * (rad; metres for a translational coordinate, N and N/m then), optionally clamped to ±τ_max. A controller
 * component (type `joint_pd` in controller files) that drives joint torques only.
 *
 * File entry (a `components:` item of a composition file, docs/controller_format.md):
 *   - type: joint_pd
 *     name: posture
 *     servos:
 *       - {coordinate: hip_r, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 100, target_deg: 180}
 *       - {coordinate: pelvis_tx, kp_N_per_m: 10, kd_Ns_per_m: 1, target_m: 0, max_force_N: 50}
 *       - coordinate: subtalar_r            # paper §4.4: the coronal ankle holds the foot's global orientation
 *         global: {body: foot_r, axis: x, sign: 1}
 *         kp_Nm_per_rad: 30
 *         kd_Nms_per_rad: 3
 *         target_deg: 0
 *         leg: _r                           # two states switched at foot strike (§4.4): stance / swing gains
 *         stance: {kp_Nm_per_rad: 120, kd_Nms_per_rad: 10, target_deg: 0}
 *       - coordinate: hip_adduction_r       # §4.4: coronal hip, pelvis in stance, thigh + SIMBICON law in swing
 *         global: {body: thigh_r, axis: x, sign: 1, frame: heading}
 *         kp_Nm_per_rad: 1000
 *         kd_Nms_per_rad: 40
 *         target_deg: 0
 *         swing_balance: {c_d_rad_per_m: 0.5, c_v_rad_s_per_m: 0.2}
 *         leg: _r
 *         stance: {kp_Nm_per_rad: 1000, kd_Nms_per_rad: 40, target_deg: 0,
 *                  global: {body: pelvis, axis: x, sign: -1, frame: heading}}
 *
 * `global:` measures, instead of the coordinate, the orientation of a body about a ground axis (x forward: roll,
 * the coronal plane; y up: heading, the transverse plane; z: pitch, the sagittal plane) — the angle of the body's y
 * axis about x or z, of its x axis about y — and its angular velocity about that axis; τ = sign·(k_p·(θ_target − θ)
 * − k_d·θ̇) then acts on the coordinate (sign −1 when a positive coordinate torque turns the body the other way,
 * e.g. a stance hip turning the pelvis). `frame: heading` measures roll and pitch about the axes of the gait's
 * heading frame (control/HeadingFrame.h, the model's `gait: heading_body`) instead of ground's, as SIMBICON does
 * (Yin et al. 2007); heading (axis y) is always measured in ground. `leg:` (a model leg's suffix) switches between
 * the entry's own gains and target in swing and its `stance:` ones while that leg is in stance, by the
 * composition's gait state machine; `stance:` may give its own `global:` (paper §4.4: the coronal stance hip holds
 * the pelvis, the swing hip places the thigh).
 *
 * `swing_balance: {c_d_rad_per_m, c_v_rad_s_per_m}` (with `leg:` and a `global:` roll or pitch) adds SIMBICON's
 * balance feedback to the swing target (paper §4.4: "the coronal swing hip target angles follow the same feedback
 * law as θ_h"; Yin et al. 2007): θ_target = θ_d0 + c_d·d + c_v·v in the sagittal plane (axis z) and
 * θ_d0 − c_d·d − c_v·v in the coronal plane (axis x), d = the COM minus the stance (other) leg's ankle joint centre
 * and v = the COM velocity, both along the heading frame's forward axis (z) or lateral axis ℓ (x). The signs make
 * positive gains place the measured body's lower end (the swing foot below a thigh) further toward where the COM is
 * off and moving, the stabilizing sense, in both planes.
 */
#include <memory>
#include <string>
#include <vector>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/control/HeadingFrame.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/core/MassCenter.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

/** What a servo measures: a body's orientation about one axis (`global:`), or, with an empty body, its coordinate. */
struct PdServoMeasure {
  std::string body;    ///< "" = the coordinate itself
  int axis = 0;        ///< 0 x (roll), 1 y (heading), 2 z (pitch)
  double sign = 1;     ///< maps the body-frame torque onto the coordinate (±1)
  bool heading = false;  ///< roll and pitch about the heading frame's axes (`frame: heading`) instead of ground's
};

/** One servo. Gains are per inner-angle unit: N·m/rad and N·m·s/rad (rotational), N/m and N·s/m (translational). */
struct PdServoParameters {
  std::string coordinate;
  double kp = 0;
  double kd = 0;
  double target = 0;  ///< inner angle (rad) or position (m)
  bool target_is_angle = true;  ///< the entry gave `target_deg` (rotational) rather than `target_m`
  double max_torque = std::numeric_limits<double>::infinity();  ///< |τ| limit (N·m or N)
  /** Where the coordinate was named ("FILE:LINE:COL: key 'PATH'"), for errors at wiring time; may be empty. */
  std::string where;
  /** `global:` (swing, or always without `leg:`). */
  PdServoMeasure global;
  /** `leg:` — the model leg (suffix) whose stance uses the `stance:` gains; empty: one set of gains. */
  std::string leg;
  double stance_kp = 0, stance_kd = 0, stance_target = 0;
  /** `stance: global:` — what the servo measures in stance; unset (has_stance_global false): `global`.
   *  `stance: local: true` sets has_stance_global with an empty stance_global: the coordinate itself in stance,
   *  whatever `global` measures in swing (e.g. a transverse hip that aims the swing thigh in ground but holds the
   *  stance hip's own angle, so that the pelvis turns with the planted foot). */
  bool has_stance_global = false;
  PdServoMeasure stance_global;
  /** `swing_balance:` SIMBICON feedback on the swing target (rad/m, rad·s/m); off unless has_swing_balance. */
  bool has_swing_balance = false;
  double c_d_rad_per_m = 0, c_v_rad_s_per_m = 0;
};

struct JointPdServoParameters {
  std::string name = "joint_pd";
  std::vector<PdServoParameters> servos;
};

/** Parses a `type: joint_pd` entry (InputError with file:line:column:key; coordinates are checked when the
 *  component is connected to a model). */
JointPdServoParameters parseJointPdServoParameters(const YamlNode& entry);

class JointPdServo : public ControllerComponent {
 public:
  /** Adds the servos' force element to `model` (before its Topology is realized). Throws InputError naming
   *  `source` when a coordinate is not in the model. */
  JointPdServo(MusculoskeletalModel& model, const JointPdServoParameters& parameters, const std::string& source = "");
  ~JointPdServo() override;
  JointPdServo(const JointPdServo&) = delete;  // its force element refers to it
  JointPdServo& operator=(const JointPdServo&) = delete;

  const std::string& name() const override { return parameters_.name; }
  const char* type() const override { return "joint_pd"; }
  std::vector<std::string> drivenCoordinates() const override;
  std::vector<std::string> sensedSignals() const override;
  std::vector<ComponentParameter> parameterTable() const override;
  double jointTorqueSquared(const SimTK::State& state) const override;
  /** The torque servo `i` applies in `state` (N·m or N, on the inner angle); Stage::Velocity. */
  double torque(const SimTK::State& state, int i) const;
  /** The target servo `i` tracks in `state` (rad or m, in what it measures: the coordinate, or the global angle),
   *  with its swing balance feedback; Stage::Velocity. */
  double target(const SimTK::State& state, int i) const;
  /** What servo `i` measures in `state` (rad or m) and its rate; Stage::Velocity. */
  double measured(const SimTK::State& state, int i, double* rate = nullptr) const;
  /** The composition's gait state machine, for servos with a `leg:` (called once all components are built). */
  void bindGaitPhases(const GaitPhaseSource* phases) override { phases_ = phases; }
  const JointPdServoParameters& parameters() const { return parameters_; }

 private:
  class Impl;
  /** What every servo of one realization shares, computed once per force evaluation. */
  struct Context {
    SimTK::Rotation R_GH;     ///< ground → heading frame
    SimTK::Vec3 forward{1, 0, 0};
    SimTK::Vec3 com{0}, com_velocity{0};  ///< only when a servo has swing balance
  };
  struct Measure {
    SimTK::MobilizedBodyIndex body;  // invalid: the coordinate
    int axis = 0;
    double sign = 1;
    bool heading = false;
  };
  Context context(const SimTK::State& s) const;
  bool inStance(const SimTK::State& s, int i) const;
  double measured(const SimTK::State& s, const Context& c, int i, bool stance, double* rate) const;
  double target(const SimTK::State& s, const Context& c, int i, bool stance) const;
  double torque(const SimTK::State& s, const Context& c, int i) const;
  Measure resolve(MusculoskeletalModel& model, const PdServoMeasure& m, const std::string& where) const;

  JointPdServoParameters parameters_;
  std::vector<JointCoordinate> coordinates_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
  std::vector<Measure> swingMeasures_, stanceMeasures_;  // per servo
  std::vector<int> legs_;                                // per servo (−1: no phase switching)
  /** Per servo with swing balance: the stance (other) leg's ankle joint centre (body, station in it). */
  std::vector<SimTK::MobilizedBodyIndex> stanceAnkleBodies_;
  std::vector<SimTK::Vec3> stanceAnkleStations_;
  HeadingFrame heading_;
  bool needsCom_ = false;
  bool needsHeading_ = false;  // a servo measures in, or balances along, a heading frame that turns with a body
  MassCenter com_;
  const GaitPhaseSource* phases_ = nullptr;
};

}  // namespace bioloco
