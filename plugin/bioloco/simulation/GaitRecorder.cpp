#include "bioloco/simulation/GaitRecorder.h"

#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/ResultColumns.h"

namespace bioloco {

using SimTK::State;

GaitRecorder::GaitRecorder(const MusculoskeletalModel& model, const ControllerComposition& controllers)
    : model_(model), phases_(controllers.gaitPhases()), muscleTorques_(model) {
  static const char* const kJoints[3] = {"hip", "knee", "ankle"};
  for (const LegDescription& L : model.getDescription().legs) {
    Leg leg;
    for (int j = 0; j < 3; ++j) {
      const auto it = L.joints.find(kJoints[j]);
      if (it == L.joints.end())
        throw InputError(model.getDescription().file + ": leg '" + L.suffix + "' has no '" + kJoints[j] + "' joint");
      leg.joints[j] = &model.getCoordinate(it->second);
      for (std::size_t l = 0; l < model.getSoftLimits().size(); ++l)
        if (model.getSoftLimits()[l].getCoordinate().name() == it->second) leg.limits[j].push_back(static_cast<int>(l));
    }
    // The foot: the model file's `foot:` body of the leg, else the ankle's child body.
    leg.foot = L.foot.empty() ? leg.joints[2]->mobilizedBodyIndex() : model.getBody(L.foot).getMobilizedBodyIndex();
    legs_.push_back(leg);
  }
}

std::vector<std::string> GaitRecorder::columns() const {
  // Names from ResultColumns.h; the order is the order of sampleRow().
  using G = GroundAxis;
  std::vector<std::string> c = {columns::time(),          columns::comPosition(G::X), columns::comPosition(G::Y),
                                columns::comPosition(G::Z), columns::comVelocity(G::X), columns::trunkLean(),
                                columns::rootPosition(G::X), columns::rootPosition(G::Y),
                                columns::rootPosition(G::Z),  columns::rootOrientation(0),
                                columns::rootOrientation(1),  columns::rootOrientation(2),
                                columns::rootOrientation(3)};
  for (const auto& n : model_.getCoordinateNames()) {
    const bool rot = model_.isRotational(n);
    c.push_back(columns::coordinate(n, rot));
    c.push_back(columns::coordinateVelocity(n, rot));
  }
  for (const LegDescription& leg : model_.getDescription().legs) {
    const std::string& sfx = leg.suffix;
    for (const LegJoint j : kLegJoints) c.push_back(columns::clinicalAngle(j, sfx));
    for (const LegJoint j : kLegJoints) {
      c.push_back(columns::muscleTorque(j, sfx));
      c.push_back(columns::limitTorque(j, sfx));
    }
    for (const G a : kGroundAxes) c.push_back(columns::grf(sfx, a));
    c.push_back(columns::phase(sfx));
  }
  for (const auto& m : model_.getMuscles())
    for (const MuscleQuantity q : kMuscleQuantities) c.push_back(columns::muscle(m.getParameters().name, q));
  if (model_.hasContact())  // the sum over all contact points
    for (const G a : kGroundAxes) c.push_back(columns::grf("_total", a));
  return c;
}

std::vector<double> GaitRecorder::sample(const State& s) const {
  const auto& matter = model_.getMatter();
  std::vector<double> r;
  const SimTK::Vec3 com = model_.getCenterOfMass(s), v = model_.getCenterOfMassVelocity(s);
  r.insert(r.end(), {s.getTime(), com[0], com[1], com[2], v[0], (phases_ ? phases_->trunkLean(s) : 0.0) / kRadPerDeg});
  const SimTK::Transform& X_GR = model_.getRootBody().getBodyTransform(s);
  const SimTK::Quaternion q(X_GR.R());
  r.insert(r.end(), {X_GR.p()[0], X_GR.p()[1], X_GR.p()[2], q[0], q[1], q[2], q[3]});
  for (const auto& n : model_.getCoordinateNames()) {
    const bool rot = model_.isRotational(n);
    const auto& c = model_.getCoordinate(n);
    r.push_back(c.angle(matter, s) / (rot ? kRadPerDeg : 1.0));
    r.push_back(c.angularVelocity(matter, s) / (rot ? kRadPerDeg : 1.0));
  }
  const auto& desc = model_.getDescription();
  for (int leg = 0; leg < static_cast<int>(desc.legs.size()); ++leg) {
    const double hip = legs_[leg].joints[0]->angle(matter, s);
    const double knee = legs_[leg].joints[1]->angle(matter, s);
    const double ankle = legs_[leg].joints[2]->angle(matter, s);
    r.insert(r.end(), {180 - hip / kRadPerDeg, 180 - knee / kRadPerDeg, 90 - ankle / kRadPerDeg});
    for (int j = 0; j < 3; ++j) {
      double limit = 0;
      for (const int l : legs_[leg].limits[j]) limit += model_.getSoftLimits()[l].getTorque(s);
      r.push_back(muscleTorques_.torque(s, leg, j));
      r.push_back(limit);
    }
    const SimTK::Vec3 grf = model_.getContact().getBodyForce(s, legs_[leg].foot);
    r.insert(r.end(), {grf[0], grf[1], grf[2]});
    r.push_back(static_cast<double>(phases_ && leg < phases_->numLegs() ? phases_->phase(s, leg) : GaitPhase::Swing));
  }
  for (const auto& m : model_.getMuscles()) {
    const auto& o = m.getOutputs(s);
    r.insert(r.end(), {o.excitation, o.activation, o.kin.tendon_force_N, o.kin.normalized_fiber_length,
                       o.kin.fiber_velocity_mps, o.metabolic.total_W});
  }
  if (model_.hasContact()) {  // the sum over all contact points (N, Ground)
    SimTK::Vec3 total(0);
    for (const auto& p : model_.getContact().getOutputs(s)) total += p.force();
    r.insert(r.end(), {total[0], total[1], total[2]});
  }
  return r;
}

}  // namespace bioloco
