#include "bioloco/control/ReflexControllerWiring.h"

#include <algorithm>
#include <stdexcept>

#include "bioloco/io/NameList.h"
#include "bioloco/io/EditDistance.h"
#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

const char* kJoints[] = {"hip", "knee", "ankle"};
// The roles whose swing-initiation offsets s_m the laws use (§4.2).
const ReflexRole kSwingInitiationRoles[] = {ReflexRole::VAS, ReflexRole::RF, ReflexRole::GLU, ReflexRole::HFL};

std::string fileOf(const ModelDescription& m) { return m.file.empty() ? std::string("model") : m.file; }

int position(const std::vector<std::string>& v, const std::string& s) {
  const auto it = std::find(v.begin(), v.end(), s);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

void checkLeg(const ModelDescription& model, std::size_t i) {
  const LegDescription& L = model.legs[i];
  const std::string key = "muscles.legs[" + std::to_string(i) + "]";
  const std::string where = L.location.empty() ? fileOf(model) : L.location;
  for (const char* j : kJoints)
    if (!L.joints.count(j))
      throw InputError(where + ": key '" + key + ".joints': the reflex controller needs the leg's '" + j +
                       "' joint (the sagittal hip, knee and ankle)");
  if (L.foot.empty())
    throw InputError(where + ": key '" + key + ".foot': missing; the reflex controller senses a leg's ground contact "
                     "at the contact points of its foot body");
  if (static_cast<int>(L.muscles.size()) > kMaxReflexMtusPerLeg)
    throw InputError(where + ": key '" + key + ".muscles': the reflex controller drives at most " +
                     std::to_string(kMaxReflexMtusPerLeg) + " MTUs per leg");
  std::vector<std::string> missing, have;
  for (ReflexRole r : kReflexRoles)
    if (position(L.muscles, toString(r)) < 0) missing.push_back(toString(r) + L.suffix);
  for (const auto& m : L.muscles) have.push_back(m + L.suffix);
  if (!missing.empty())
    throw InputError(where + ": key '" + key + ".muscles': the reflex laws need the MTUs " + joinNames(missing) +
                     " (roles SOL, TA, GAS, VAS, HAM, RF, GLU, HFL of Wang et al. 2012 §4); the leg has " +
                     (have.empty() ? "none" : joinNames(have)));
}

void checkMuscleNames(const MuscleValueMap& map, const MuscleSet& set, const std::string& set_path) {
  std::vector<std::string> known;
  for (const auto& m : set.muscles) known.push_back(m.name);
  for (const auto& e : map.entries()) {
    if (position(known, e.muscle) >= 0) continue;
    std::string hint;
    std::size_t best = 3;
    for (const auto& k : known)
      if (const std::size_t d = editDistance(e.muscle, k); d < best) best = d, hint = k;
    throw InputError((e.location.empty() ? std::string("controller") : e.location) + ": key '" + map.key + "." +
                     e.muscle + "': the model's muscle set" + (set_path.empty() ? "" : " (" + set_path + ")") +
                     " has no muscle '" + e.muscle + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                     "; known: " + joinNames(known));
  }
}

}  // namespace

void ReflexLegWiring::resolveRoles() {
  for (ReflexRole r : kReflexRoles) {
    const int k = position(types, toString(r));
    if (k < 0) throw std::invalid_argument(std::string("ReflexLegWiring: no MTU for the role ") + toString(r));
    role_mtus[static_cast<int>(r)] = k;
  }
}

void checkReflexControllerFits(const ModelDescription& model, const ReflexControllerParameters& P) {
  if (model.legs.size() != 2)
    throw InputError(fileOf(model) + ": key 'muscles.legs': the reflex controller couples exactly two legs (lead leg, "
                     "swing initiation at the other leg's touchdown; Wang et al. 2012 §4); this model has " +
                     std::to_string(model.legs.size()));
  if (!model.gait)
    throw InputError(fileOf(model) + ": key 'gait': missing; the reflex controller needs the model's gait block "
                     "(trunk_body, theta_base, head_station_m, leg_length_m; docs/model_format.md)");
  for (std::size_t i = 0; i < model.legs.size(); ++i) checkLeg(model, i);
  for (const MuscleValueMap* m : {&P.p, &P.q, &P.s}) checkMuscleNames(*m, model.muscle_set, model.muscle_set_path);
  for (const LegDescription& L : model.legs)
    for (const std::string& type : L.muscles) {
      P.p.require(type, "stance pre-stimulation of every MTU type the model's legs use");
      P.q.require(type, "swing pre-stimulation of every MTU type the model's legs use");
    }
  for (ReflexRole r : kSwingInitiationRoles) P.s.require(toString(r), "the swing-initiation offsets of VAS, RF, GLU, HFL");
}

ReflexControllerWiring wireReflexController(const MusculoskeletalModel& model, const ReflexControllerParameters& P) {
  const ModelDescription& desc = model.getDescription();
  checkReflexControllerFits(desc, P);
  const SimTK::SimbodyMatterSubsystem& matter = model.getMatter();
  const SimTK::State s0 = model.defaultState();
  ReflexControllerWiring w;
  for (std::size_t leg = 0; leg < 2; ++leg) {
    const LegDescription& L = desc.legs[leg];
    ReflexLegWiring& lw = w.legs[leg];
    for (const std::string& type : L.muscles) {
      const std::string name = type + L.suffix;  // MusculoskeletalModel names a leg's MTUs type + suffix
      lw.mtus.push_back(&model.getMuscle(name));
      lw.channels.push_back(model.getMuscleChannel(name));
      lw.types.push_back(type);
    }
    lw.resolveRoles();
    lw.hip = model.getCoordinate(L.joints.at("hip"));
    lw.knee = model.getCoordinate(L.joints.at("knee"));
    lw.ankle = model.getCoordinate(L.joints.at("ankle"));
    lw.ankle_body = lw.ankle.mobilizedBodyIndex();
    lw.ankle_station = matter.getMobilizedBody(lw.ankle_body).getOutboardFrame(s0).p();  // the ankle joint centre
    for (const auto& p : desc.contact_points)
      if (p.body == L.foot)
        lw.contact_stations.push_back({model.getBody(p.body).getMobilizedBodyIndex(),
                                       SimTK::Vec3(p.position_m[0], p.position_m[1], p.position_m[2]), p.radius_m});
  }
  const GaitDescription& g = *desc.gait;
  const SimTK::MobilizedBody& trunk = model.getBody(g.trunk_body);
  w.trunk_body = trunk.getMobilizedBodyIndex();
  w.trunk_com_station = trunk.getBodyMassCenterStation(s0);
  w.trunk_base_body = model.getBody(g.theta_base_body).getMobilizedBodyIndex();
  w.trunk_base_station = SimTK::Vec3(g.theta_base_station_m[0], g.theta_base_station_m[1], g.theta_base_station_m[2]);
  if (!g.heading_body.empty()) w.heading = HeadingFrame(model.getBody(g.heading_body).getMobilizedBodyIndex());
  w.leg_length_m = g.leg_length_m;
  w.ground_height_m = desc.contact ? desc.contact->ground_height_m : 0.0;
  return w;
}

}  // namespace bioloco
