#pragma once
/** @file
 * A composition of controller components (control/ControllerComponent.h) driving one model: e.g. the paper's
 * per-leg reflex laws + joint PD servos for the other DOFs + anything a user writes. It is built from a
 * ControllerDescription — a list of component recipes and an initial state — which a controller file gives:
 *
 * - a reflex controller file (`format: bioloco-controller/1`, docs/controller_format.md) is one `reflex` component
 *   and its `initial_state:`;
 * - a composition file (`format: bioloco-composition/1`) lists components:
 *
 *       format: bioloco-composition/1
 *       name: stand_pd
 *       components:
 *         - {type: reflex, file: walk_1.25_default.yaml}      # a reflex controller file, relative to this one
 *         - type: joint_pd                                      # control/JointPdServo.h
 *           name: posture
 *           servos: [{coordinate: hip_r, kp_Nm_per_rad: 2000, kd_Nms_per_rad: 100, target_deg: 180}]
 *       initial_state: {pelvis_vx_mps: 0, joints_deg: {knee_r: 175}}
 *
 * `{type: include, file: F}` splices in the components of composition file F (its `components:` only), so that
 * e.g. the 3D humanoid's out-of-plane and upper-body servos are written once and shared by its controllers and
 * scenarios.
 *
 * New component types register a parser (registerControllerComponentType) and are then available in files.
 * Each MTU channel is driven by at most one component (an InputError otherwise); undriven channels get 0, which
 * the MTU clamps to its minimum excitation.
 */
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/control/ControllerSetup.h"
#include "bioloco/control/GaitInitialState.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/io/YamlNode.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

/** A recipe that builds one component into a model (adding its force elements); throws InputError when the
 *  model lacks what the component names. */
using ControllerComponentFactory = std::function<std::unique_ptr<ControllerComponent>(MusculoskeletalModel&)>;

/** What a controller file describes. */
struct ControllerDescription {
  std::string file;   ///< the file read ("" when built in code)
  std::string name;
  std::vector<ControllerComponentFactory> components;
  GaitInitialState initial_state;
};

/** Parses a `components:` list (of a composition or scenario file) into recipes, in order; `base_dir` resolves
 *  relative paths. InputError with file:line:column:key for unknown types and bad entries. */
std::vector<ControllerComponentFactory> parseControllerComponents(const YamlNode& list, const std::string& base_dir);
/** One entry (not `include`) of such a list into its recipe. */
ControllerComponentFactory parseControllerComponent(const YamlNode& entry, const std::string& base_dir);
/** Calls `visit(entry, base_dir)` for each entry of a `components:` list, in order, with `include` entries replaced
 *  by the entries of the files they name (base_dir: the folder of the file the entry is in). */
using ControllerComponentEntryVisitor = std::function<void(const YamlNode& entry, const std::string& base_dir)>;
void visitControllerComponentEntries(const YamlNode& list, const std::string& base_dir,
                                     const ControllerComponentEntryVisitor& visit);
/** Loads a reflex controller file or a composition file (InputError with file:line:column:key). */
ControllerDescription loadControllerDescription(const std::string& path);
/** Same; for a reflex controller file also its ControllerSetup (the numbers addressable by name,
 *  ReflexControllerParameterSpace.h) into `*reflex_setup`, which is reset for a composition file. */
ControllerDescription loadControllerDescription(const std::string& path, std::optional<ControllerSetup>* reflex_setup);
/** The description of one reflex controller with the given parameters (the optimizer's samples). */
ControllerDescription reflexControllerDescription(const ReflexControllerParameters& parameters,
                                                  const GaitInitialState& initial_state);

/** Parses a `components:` entry of type `type` into a recipe; `base_dir` resolves relative paths. */
using ControllerComponentParser =
    std::function<ControllerComponentFactory(const YamlNode& entry, const std::string& base_dir)>;
/** Makes `type` available in composition files (thread-safe; replaces an earlier parser of the same type). The
 *  built-in types are `reflex`, `joint_pd`, `arm_swing` and `push` (and `include`, which cannot be replaced). */
void registerControllerComponentType(const std::string& type, ControllerComponentParser parser);

class ControllerComposition : public ExcitationSource {
 public:
  /** Builds every component into `model`, checks that no MTU channel is driven twice, realizes Topology and
   *  makes this composition the model's excitation source. `model` must outlive the composition and must not
   *  be simulated after the composition is destroyed. */
  ControllerComposition(MusculoskeletalModel& model, const ControllerDescription& description);
  ~ControllerComposition() override;
  ControllerComposition(const ControllerComposition&) = delete;
  ControllerComposition& operator=(const ControllerComposition&) = delete;

  int size() const { return static_cast<int>(components_.size()); }
  const ControllerComponent& component(int i) const { return *components_.at(i); }
  /** The first component's gait state machine, or nullptr when no component has one. */
  const GaitPhaseSource* gaitPhases() const { return phases_; }
  /** Smallest of the components' maximum steps (s; infinity when none limits it). */
  double maxStepSize() const;
  /** Initializes every component, in order. */
  void initialize(SimTK::State& state) const;
  /** Σ over components of Σ τ² of their joint torques (N²·m²); Stage::Velocity. */
  double jointTorqueSquared(const SimTK::State& state) const;
  /** The excitation of `channel` from the component that drives it (0 when none does). */
  double getExcitation(const SimTK::State& state, int channel) const override;

 private:
  MusculoskeletalModel& model_;
  std::vector<std::unique_ptr<ControllerComponent>> components_;
  std::vector<const ExcitationSource*> sourceOfChannel_;
  const GaitPhaseSource* phases_ = nullptr;
};

}  // namespace bioloco
