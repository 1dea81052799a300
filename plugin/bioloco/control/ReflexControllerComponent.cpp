#include "bioloco/control/ReflexControllerComponent.h"

#include <stdexcept>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {

ReflexControllerWiring wire(const MusculoskeletalModel& model) {
  const ModelDescription& desc = model.getDescription();
  if (desc.legs.size() != 2) throw InputError(desc.file + ": the reflex controller needs exactly 2 legs");
  ReflexControllerWiring w;
  for (int leg = 0; leg < 2; ++leg) {
    const LegDescription& L = desc.legs[leg];
    ReflexLegWiring& lw = w.legs[leg];
    for (int i = 0; i < kNumMuscleTypes; ++i) {
      const std::string name = std::string(toString(static_cast<MuscleType>(i))) + L.suffix;
      lw.mtus[i] = &model.getMuscle(name);
      lw.channels[i] = model.getMuscleChannel(name);
    }
    for (const char* j : {"hip", "knee", "ankle"})
      if (!L.joints.count(j)) throw InputError(desc.file + ": leg '" + L.suffix + "' has no '" + j + "' joint");
    lw.hip = model.getCoordinate(L.joints.at("hip"));
    lw.knee = model.getCoordinate(L.joints.at("knee"));
    lw.ankle = model.getCoordinate(L.joints.at("ankle"));
    lw.ankle_body = lw.ankle.mobilizedBodyIndex();  // the foot's frame origin is the ankle joint centre
    lw.ankle_station = SimTK::Vec3(0);
    for (const auto& p : desc.contact_points)
      if (model.getBody(p.body).getMobilizedBodyIndex() == lw.ankle_body)
        lw.contact_stations.emplace_back(lw.ankle_body, SimTK::Vec3(p.position_m[0], p.position_m[1], p.position_m[2]));
    if (lw.contact_stations.empty()) throw InputError(desc.file + ": leg '" + L.suffix + "' foot has no contact points");
  }
  // Upper body: the trunk is the parent body of the hips; Θ runs from the hip centre to its COM.
  const SimTK::MobilizedBody& thigh = model.getMatter().getMobilizedBody(w.legs[0].hip.mobilizedBodyIndex());
  const SimTK::MobilizedBody& trunk = thigh.getParentMobilizedBody();
  w.trunk_body = w.trunk_base_body = trunk.getMobilizedBodyIndex();
  w.trunk_com_station = trunk.getBodyMassCenterStation(model.defaultState());
  w.trunk_base_station = thigh.getInboardFrame(model.defaultState()).p();
  // Leg length: hip → knee → ankle distances in the straight pose.
  const SimTK::MobilizedBody& shank = model.getMatter().getMobilizedBody(w.legs[0].knee.mobilizedBodyIndex());
  const SimTK::MobilizedBody& foot = model.getMatter().getMobilizedBody(w.legs[0].ankle.mobilizedBodyIndex());
  const SimTK::State s0 = model.defaultState();
  w.leg_length_m = shank.getInboardFrame(s0).p().norm() + foot.getInboardFrame(s0).p().norm();
  w.ground_height_m = desc.contact ? desc.contact->ground_height_m : 0.0;
  return w;
}

}  // namespace

ReflexControllerComponent::ReflexControllerComponent(MusculoskeletalModel& model,
                                                     const ReflexControllerParameters& parameters) {
  ReflexControllerWiring w;
  try {
    w = wire(model);
  } catch (const std::out_of_range& e) {  // a name the controller needs is not in the model
    throw InputError(model.getDescription().file + ": the reflex controller cannot be wired to this model: " +
                     e.what());
  }
  controller_ = std::make_unique<ReflexController>(model.updForces(), model.getMatter(), w, parameters);
  for (const auto& leg : w.legs)
    for (int ch : leg.channels) channels_.push_back(ch);
}

}  // namespace bioloco
