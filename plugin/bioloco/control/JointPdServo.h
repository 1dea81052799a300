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
 *
 * `global:` measures, instead of the coordinate, the orientation of a body about a ground axis (x forward: roll,
 * the coronal plane; y up: heading, the transverse plane; z: pitch, the sagittal plane) — the angle of the body's y
 * axis about x or z, of its x axis about y — and its angular velocity about that axis; τ = sign·(k_p·(θ_target − θ)
 * − k_d·θ̇) then acts on the coordinate (sign −1 when a positive coordinate torque turns the body the other way,
 * e.g. a stance hip turning the pelvis). `leg:` (a model leg's suffix) switches between the entry's own gains and
 * target in swing and its `stance:` ones while that leg is in stance, by the composition's gait state machine.
 */
#include <memory>
#include <string>
#include <vector>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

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
  /** `global:` — measure body `global_body`'s orientation about ground axis `global_axis` (0 x, 1 y, 2 z) instead
   *  of the coordinate; `global_sign` maps the torque onto the coordinate. Empty body: the coordinate itself. */
  std::string global_body;
  int global_axis = 0;
  double global_sign = 1;
  /** `leg:` — the model leg (suffix) whose stance uses the `stance:` gains; empty: one set of gains. */
  std::string leg;
  double stance_kp = 0, stance_kd = 0, stance_target = 0;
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
  /** The composition's gait state machine, for servos with a `leg:` (called once all components are built). */
  void bindGaitPhases(const GaitPhaseSource* phases) override { phases_ = phases; }
  const JointPdServoParameters& parameters() const { return parameters_; }

 private:
  class Impl;
  JointPdServoParameters parameters_;
  std::vector<JointCoordinate> coordinates_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
  std::vector<SimTK::MobilizedBodyIndex> globalBodies_;  // per servo (invalid: the coordinate itself)
  std::vector<int> legs_;                                // per servo (−1: no phase switching)
  const GaitPhaseSource* phases_ = nullptr;
};

}  // namespace bioloco
