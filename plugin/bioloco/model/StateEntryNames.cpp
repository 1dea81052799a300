#include "bioloco/model/StateEntryNames.h"

namespace bioloco {

StateEntryNames::StateEntryNames(const MusculoskeletalModel& model, const SimTK::State& s)
    : q_(s.getNQ()), u_(s.getNU()), z_(s.getNZ()) {
  const auto& matter = model.getMatter();
  const int q0 = s.getQStart(matter.getMySubsystemIndex()), u0 = s.getUStart(matter.getMySubsystemIndex());
  // Mobilizer entries by body first, then the model's coordinates over them.
  for (const BodyDescription& b : model.getDescription().bodies) {
    const SimTK::MobilizedBody& body = model.getBody(b.name);
    for (int k = 0; k < body.getNumQ(s); ++k)
      q_.at(q0 + body.getFirstQIndex(s) + k) = "body " + b.name + ", mobilizer q " + std::to_string(k);
    for (int k = 0; k < body.getNumU(s); ++k)
      u_.at(u0 + body.getFirstUIndex(s) + k) = "body " + b.name + ", mobilizer u " + std::to_string(k);
  }
  for (const std::string& name : model.getCoordinateNames()) {
    const JointCoordinate& c = model.getCoordinate(name);
    const SimTK::MobilizedBody& body = matter.getMobilizedBody(c.mobilizedBodyIndex());
    q_.at(q0 + body.getFirstQIndex(s) + c.which()) = "coordinate " + name;
    u_.at(u0 + body.getFirstUIndex(s) + c.whichU()) = "speed of coordinate " + name;
  }
  const auto& muscles = model.getMuscles();
  static const char* kMuscleStates[3] = {"activation", "normalized fiber length", "metabolic energy"};
  for (std::size_t channel = 0; channel < muscles.size(); ++channel) {
    const int first = muscles[channel].getFirstZIndexInState(s);
    for (int k = 0; k < 3; ++k)
      z_.at(first + k) = "MTU " + muscles[channel].getParameters().name + " (channel " + std::to_string(channel) +
                         "): " + kMuscleStates[k];
  }
  for (const SoftJointLimitForce& l : model.getSoftLimits())
    z_.at(l.getZIndexInState(s)) = "soft joint limit of " + l.getCoordinate().name() + ": integral of torque squared";
  // Whatever no element above claims (e.g. a component's own states): its subsystem and position.
  for (std::size_t i = 0; i < q_.size(); ++i)
    if (q_[i].empty()) q_[i] = "q[" + std::to_string(i) + "]";
  for (std::size_t i = 0; i < u_.size(); ++i)
    if (u_[i].empty()) u_[i] = "u[" + std::to_string(i) + "]";
  for (SimTK::SubsystemIndex sub(0); sub < s.getNumSubsystems(); ++sub)
    for (int k = 0; k < s.getNZ(sub); ++k) {
      std::string& name = z_.at(s.getZStart(sub) + k);
      if (name.empty()) name = "state " + std::to_string(k) + " of subsystem '" + s.getSubsystemName(sub) + "'";
    }
}

}  // namespace bioloco
