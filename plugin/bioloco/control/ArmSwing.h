#pragma once
/** @file
 * Arm swing (Wang et al. 2012 §4.4): PD servos with the paper's arm gains (30 N·m/rad, 3 N·m·s/rad) on each arm's
 * sagittal shoulder, transverse shoulder and elbow, whose targets follow the hips:
 *
 *   θ_s = α_arm·(θ_h^same − θ_h^other) + β·θ_de     (sagittal shoulder; the paper's θ_s^l with θ_h^l − θ_h^r)
 *   φ_s = γ·θ_de                                    (transverse shoulder)
 *   θ_e = θ_de                                      (elbow)
 *
 * θ_h = π − φ_hip is the hip flexion from the leg's GH2010 inner hip angle φ_hip (rad), as the reflex laws use it;
 * the shoulder and elbow targets are in their coordinates' inner angles (for the 3D humanoid the raw q: shoulder
 * flexion forward +, elbow flexion +). The paper gives the formula for the left arm and "mirrored" for the right
 * is our reading: each arm lists its own hip as `hip` and the other as `other_hip`. With hip and shoulder flexion
 * both positive forward, α_arm > 0 swings each arm with its own leg; human counter-phase swing needs α_arm < 0
 * (the paper does not state its sign convention; α_arm is optimized, and its sign with it). β and γ are "chosen
 * based on human motion data" in the paper's unavailable supplement: configuration values of the file.
 *
 * File entry (a `components:` item of a composition file):
 *   - type: arm_swing
 *     name: arms
 *     alpha_arm: -0.25          # swing scale (rad/rad), optimized in the paper
 *     theta_de_deg: 10          # desired elbow angle, optimized in the paper
 *     beta: -0.27               # shoulder offset per elbow angle (rad/rad)
 *     gamma: -0.135             # transverse shoulder per elbow angle (rad/rad)
 *     kp_Nm_per_rad: 30
 *     kd_Nms_per_rad: 3
 *     arms:
 *       - {shoulder_flexion: arm_flex_r, shoulder_rotation: arm_rot_r, elbow: elbow_flex_r, hip: hip_r, other_hip: hip_l}
 *       - {shoulder_flexion: arm_flex_l, shoulder_rotation: arm_rot_l, elbow: elbow_flex_l, hip: hip_l, other_hip: hip_r}
 */
#include <array>
#include <string>
#include <vector>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

/** One arm: the coordinates it drives and the hips its swing follows (model coordinate names). */
struct ArmSwingArm {
  std::string shoulder_flexion, shoulder_rotation, elbow, hip, other_hip;
  std::string where;  ///< "FILE:LINE:COL" of the entry, for wiring errors
};

struct ArmSwingParameters {
  std::string name = "arm_swing";
  double alpha_arm = 0;      ///< α_arm (rad/rad)
  double theta_de_rad = 0;   ///< θ_de (rad)
  double beta = 0;           ///< β (rad/rad)
  double gamma = 0;          ///< γ (rad/rad)
  double kp_Nm_per_rad = 30;   ///< paper §4.4
  double kd_Nms_per_rad = 3;   ///< paper §4.4
  std::vector<ArmSwingArm> arms;
};

/** Parses a `type: arm_swing` entry (InputError with file:line:column:key). */
ArmSwingParameters parseArmSwingParameters(const YamlNode& entry);

/** The three targets of one arm (rad, inner angles) for hip flexions θ_h^same, θ_h^other (rad). */
struct ArmSwingTargets {
  double shoulder_flexion_rad = 0, shoulder_rotation_rad = 0, elbow_rad = 0;
};
ArmSwingTargets armSwingTargets(const ArmSwingParameters& p, double hip_flexion_same_rad, double hip_flexion_other_rad);

class ArmSwing : public ControllerComponent {
 public:
  /** Adds the servos' force element to `model`; InputError naming the entry when a coordinate is unknown. */
  ArmSwing(MusculoskeletalModel& model, const ArmSwingParameters& parameters);
  ~ArmSwing() override;
  ArmSwing(const ArmSwing&) = delete;  // its force element refers to it
  ArmSwing& operator=(const ArmSwing&) = delete;

  const std::string& name() const override { return parameters_.name; }
  const char* type() const override { return "arm_swing"; }
  std::vector<std::string> drivenCoordinates() const override;
  std::vector<std::string> sensedSignals() const override;
  std::vector<ComponentParameter> parameterTable() const override;
  double jointTorqueSquared(const SimTK::State& state) const override;
  /** The torques (N·m on the inner angles: shoulder flexion, shoulder rotation, elbow) of arm `arm`; Stage::Velocity. */
  std::array<double, 3> torques(const SimTK::State& state, int arm) const;
  const ArmSwingParameters& parameters() const { return parameters_; }

 private:
  class Impl;
  struct Wired {
    std::array<JointCoordinate, 3> driven;  // shoulder flexion, shoulder rotation, elbow
    JointCoordinate hip, other_hip;
  };
  ArmSwingParameters parameters_;
  std::vector<Wired> arms_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
};

}  // namespace bioloco
