#pragma once
/** @file
 * The paper's muscle-reflex controller (§4.1–4.3, control/ReflexController.h) as a controller component (type
 * `reflex` in composition files): it drives the MTUs of the model's two legs and runs the per-leg gait state
 * machine. Wiring (which MTUs, coordinates, bodies and contact points it senses) comes from the model.
 */
#include <memory>
#include <string>

#include "bioloco/control/ControllerComponent.h"
#include "bioloco/control/ReflexController.h"
#include "bioloco/model/MusculoskeletalModel.h"

namespace bioloco {

class ReflexControllerComponent : public ControllerComponent, public GaitPhaseSource {
 public:
  /** Wires the controller to `model` and adds it to the model's forces (before Topology). InputError naming the
   *  model file when the model lacks something the controller needs. */
  ReflexControllerComponent(MusculoskeletalModel& model, const ReflexControllerParameters& parameters);

  const std::string& name() const override { return controller_->getParameters().name; }
  const char* type() const override { return "reflex"; }
  std::vector<int> drivenMuscleChannels() const override { return channels_; }
  const ExcitationSource* excitationSource() const override { return &controller_->excitationSource(); }
  /** The delayed signals of paper §4.1: per leg MTU forces and lengths, hip and knee angles, contact, d̃; Θ. */
  std::vector<std::string> sensedSignals() const override;
  /** The reflex parameter table (control/ReflexControllerParameterTable.h), numbers and per-muscle values. */
  std::vector<ComponentParameter> parameterTable() const override;
  void initialize(SimTK::State& state) const override { controller_->initialize(state); }
  double maxStepSize() const override { return controller_->maxStepSize(); }
  const GaitPhaseSource* gaitPhases() const override { return this; }

  int numLegs() const override { return 2; }
  GaitPhase phase(const SimTK::State& s, int leg) const override { return controller_->getPhase(s, leg); }
  double phaseStartTime(const SimTK::State& s, int leg) const override {
    return controller_->getLegState(s, leg).phase_start_time_s;
  }
  double trunkLean(const SimTK::State& s) const override { return controller_->getTrunkLean(s); }

  const ReflexController& controller() const { return *controller_; }

 private:
  std::unique_ptr<ReflexController> controller_;
  std::vector<int> channels_;
};

}  // namespace bioloco
