#include "bioloco/core/Units.h"
#include "bioloco/io/NameList.h"
#include "bioloco/model/MusculoskeletalModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bioloco/io/InputError.h"

namespace bioloco {
namespace {

using SimTK::MobilizedBody;
using SimTK::Vec3;

Vec3 v3(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

SimTK::Transform transform(const FrameDescription& f) {
  const auto& r = f.rotation_xyz_rad;
  const SimTK::Rotation R(SimTK::BodyRotationSequence, r[0], SimTK::XAxis, r[1], SimTK::YAxis, r[2], SimTK::ZAxis);
  return SimTK::Transform(R, v3(f.position_m));
}

MobilizedBody makeMobilizer(MobilizedBody& parent, const BodyDescription& d) {
  const Vec3 com = v3(d.com_m);
  const SimTK::Inertia Icom(v3(d.inertia_moments_kgm2), v3(d.inertia_products_kgm2));
  const SimTK::Body::Rigid body(SimTK::MassProperties(d.mass_kg, com, Icom.shiftFromMassCenter(-com, d.mass_kg)));
  const SimTK::Transform F = transform(d.parent_frame), M = transform(d.child_frame);
  switch (d.mobilizer) {
    case MobilizerType::Pin: return MobilizedBody::Pin(parent, F, body, M);
    case MobilizerType::Slider: return MobilizedBody::Slider(parent, F, body, M);
    case MobilizerType::Universal: return MobilizedBody::Universal(parent, F, body, M);
    case MobilizerType::Gimbal: return MobilizedBody::Gimbal(parent, F, body, M);
    case MobilizerType::Ball: return MobilizedBody::Ball(parent, F, body, M);
    case MobilizerType::Free: return MobilizedBody::Free(parent, F, body, M);
    case MobilizerType::Planar: return MobilizedBody::Planar(parent, F, body, M);
    case MobilizerType::Weld: return MobilizedBody::Weld(parent, F, body, M);
  }
  throw std::logic_error("unknown mobilizer type");
}

template <class Map>
const typename Map::mapped_type& lookup(const Map& m, const std::string& key, const char* what) {
  const auto it = m.find(key);
  if (it == m.end()) throw std::out_of_range(std::string("no ") + what + " '" + key + "'; known: " +
                                             joinNames(m, [](const auto& kv) { return kv.first; }));
  return it->second;
}

}  // namespace

const SimTK::MobilizedBody& MusculoskeletalModel::getRootBody() const {
  for (const BodyDescription& b : description_.bodies)
    if (b.parent == "ground" && b.mobilizer != MobilizerType::Weld) return bodies_.at(b.name);
  throw std::logic_error(description_.file + ": no body is joined to ground by a moving mobilizer");
}

SimTK::Vec3 MusculoskeletalModel::getUpAxis() const {
  const SimTK::Vec3 g = v3(description_.gravity_mps2);
  const double n = g.norm();
  return n > 0 ? SimTK::Vec3(-g / n) : SimTK::Vec3(0, 1, 0);
}

double MusculoskeletalModel::Relay::getExcitation(const SimTK::State& s, int channel) const {
  return target ? target->getExcitation(s, channel) : 0.0;  // the MTU clamps 0 to u_min
}

MusculoskeletalModel::MusculoskeletalModel(const ModelDescription& d, const ExcitationSource* excitation)
    : description_(d) {
  relay_.target = excitation;
  forces_.setNumberOfThreads(1);
  SimTK::Force::Gravity(forces_, matter_, v3(d.gravity_mps2));

  bodies_["ground"] = matter_.updGround();
  for (const BodyDescription& b : d.bodies) {
    const auto parent = bodies_.find(b.parent);
    if (parent == bodies_.end()) throw InputError("body '" + b.name + "': unknown parent '" + b.parent + "'");
    bodies_[b.name] = makeMobilizer(parent->second, b);
  }
  massCenter_ = MassCenter(matter_);

  for (const CoordinateDescription& c : d.coordinates)
    coordinates_[c.name] = JointCoordinate(c.name, lookup(bodies_, c.body, "body"), c.q_index, c.offset, c.sign,
                                           mobilizerUIndexOfQ(d.findBody(c.body)->mobilizer, c.q_index));

  if (!d.legs.empty()) {
    metabolics_ = std::make_unique<MetabolicEnergyModel>(d.muscle_set.metabolics);
    // One force element for all MTUs (MusculotendonForceSet.h); the handles are its MTUs by index.
    muscleSet_ = std::make_unique<MusculotendonForceSet>(forces_, matter_, d.muscle_set.curves, *metabolics_, &relay_);
    int channel = 0;
    for (const LegDescription& leg : d.legs)
      for (const std::string& type : leg.muscles) {
        const MusculotendonParameters p = mtuParameters(d, type + leg.suffix);
        std::vector<JointCoordinate> coords;
        for (const JointAttachment& j : p.joints) {
          const auto it = leg.joints.find(j.joint);
          if (it == leg.joints.end())
            throw InputError("MTU '" + p.name + "': joint '" + j.joint + "' is not mapped for leg '" + leg.suffix + "'");
          coords.push_back(lookup(coordinates_, it->second, "coordinate"));
        }
        muscles_.push_back(MusculotendonForce(*muscleSet_, muscleSet_->add(p, coords, channel++)));
      }
  }

  for (const SoftLimitDescription& l : d.soft_limits) {
    SoftJointLimitParameters p;
    p.lower_rad = l.lower_rad;
    p.upper_rad = l.upper_rad;
    p.stiffness_Nm_per_rad = l.stiffness_Nm_per_rad;
    p.max_velocity_rad_per_s = l.max_velocity_rad_per_s;
    limits_.push_back(SoftJointLimitForce(forces_, matter_, lookup(coordinates_, l.coordinate, "coordinate"), p));
  }

  // Joint springs: τ_φ = −k·(φ − φ₀) on φ = offset + sign·q is the mobility force −k·(q − q₀) on q with
  // q₀ = (φ₀ − offset)/sign (sign = ±1).
  for (const JointSpringDescription& j : d.joint_springs) {
    const JointCoordinate& c = lookup(coordinates_, j.coordinate, "coordinate");
    const MobilizedBody& body = lookup(bodies_, d.findCoordinate(j.coordinate)->body, "body");
    springs_[j.coordinate] = SimTK::Force::MobilityLinearSpring(forces_, body, SimTK::MobilizerQIndex(c.which()),
                                                               j.stiffness_Nm_per_rad, (j.target_rad - c.offset()) / c.sign());
  }

  if (d.contact && !d.contact_points.empty()) {
    const ContactModelDescription& c = *d.contact;
    const double bw = d.totalMass() * v3(d.gravity_mps2).norm();  // body weight (N)
    GroundContactParameters p;
    p.vertical_stiffness_N_per_m = c.vertical_stiffness_N_per_m ? *c.vertical_stiffness_N_per_m
                                                                : *c.vertical_stiffness_BW_per_m * bw;
    p.horizontal_stiffness_N_per_m = c.horizontal_stiffness_N_per_m ? *c.horizontal_stiffness_N_per_m
                                                                    : *c.horizontal_stiffness_BW_per_m * bw;
    p.vertical_max_velocity_mps = c.vertical_max_velocity_mps;
    p.horizontal_max_velocity_mps = c.horizontal_max_velocity_mps;
    p.stick_friction_coefficient = c.stick_friction_coefficient;
    p.slide_friction_coefficient = c.slide_friction_coefficient;
    p.stick_velocity_mps = c.stick_velocity_mps;
    p.ground_height_m = c.ground_height_m;
    std::vector<GroundContactPoint> points;
    for (const ContactPointDescription& cp : d.contact_points)
      points.push_back({cp.name, lookup(bodies_, cp.body, "body").getMobilizedBodyIndex(), v3(cp.position_m), cp.radius_m});
    contact_ = std::make_unique<GroundContactForce>(forces_, matter_, points, p);
  }
  system_.realizeTopology();
}

MusculoskeletalModel::~MusculoskeletalModel() = default;

void MusculoskeletalModel::setExcitationSource(const ExcitationSource* e) { relay_.target = e; }

const MobilizedBody& MusculoskeletalModel::getBody(const std::string& name) const {
  return lookup(bodies_, name, "body");
}
const JointCoordinate& MusculoskeletalModel::getCoordinate(const std::string& name) const {
  return lookup(coordinates_, name, "coordinate");
}
bool MusculoskeletalModel::isRotational(const std::string& name) const {
  getCoordinate(name);
  return description_.findCoordinate(name)->rotational;
}

int MusculoskeletalModel::getMuscleChannel(const std::string& name) const {
  for (std::size_t i = 0; i < muscles_.size(); ++i)
    if (muscles_[i].getParameters().name == name) return static_cast<int>(i);
  throw std::out_of_range("no MTU '" + name + "'; known: " +
                          joinNames(muscles_, [](const auto& m) { return m.getParameters().name; }));
}
const MusculotendonForce& MusculoskeletalModel::getMuscle(const std::string& name) const {
  return muscles_[getMuscleChannel(name)];
}
const SoftJointLimitForce& MusculoskeletalModel::getSoftLimit(const std::string& coordinate) const {
  for (const auto& l : limits_)
    if (l.getCoordinate().name() == coordinate) return l;
  throw std::out_of_range("no soft limit on '" + coordinate + "'; known: " +
                          joinNames(limits_, [](const auto& l) { return l.getCoordinate().name(); }));
}
double MusculoskeletalModel::getJointSpringTorque(const SimTK::State& s, const std::string& coordinate) const {
  const SimTK::Force::MobilityLinearSpring& spring = lookup(springs_, coordinate, "joint spring on coordinate");
  SimTK::Vector_<SimTK::SpatialVec> bodyForces(matter_.getNumBodies(), SimTK::SpatialVec(Vec3(0), Vec3(0)));
  SimTK::Vector_<Vec3> particleForces(0);
  SimTK::Vector mobilityForces(s.getNU(), 0.0);
  spring.calcForceContribution(s, bodyForces, particleForces, mobilityForces);
  const JointCoordinate& c = getCoordinate(coordinate);
  return c.sign() * mobilityForces[matter_.getMobilizedBody(c.mobilizedBodyIndex()).getFirstUIndex(s) + c.whichU()];
}

const GroundContactForce& MusculoskeletalModel::getContact() const {
  if (!contact_) throw std::logic_error("model '" + description_.name + "' has no contact points");
  return *contact_;
}
std::vector<std::string> MusculoskeletalModel::getCoordinateNames() const {
  std::vector<std::string> names;
  for (const auto& c : description_.coordinates) names.push_back(c.name);
  return names;
}

SimTK::State MusculoskeletalModel::defaultState() const {
  SimTK::State s = system_.getDefaultState();
  system_.realizeModel(s);
  for (const auto& [name, value] : description_.default_pose) getCoordinate(name).setAngle(matter_, s, value);
  system_.realize(s, SimTK::Stage::Position);
  if (contact_) contact_->resetContactState(s);
  system_.realize(s, SimTK::Stage::Position);
  return s;
}

void MusculoskeletalModel::setPose(SimTK::State& s, const std::map<std::string, double>& values) const {
  for (const auto& [name, value] : values)
    getCoordinate(name).setAngle(matter_, s, isRotational(name) ? value * kRadPerDeg : value);
  system_.realize(s, SimTK::Stage::Position);
  if (contact_) contact_->resetContactState(s);
  system_.realize(s, SimTK::Stage::Position);
}

double MusculoskeletalModel::equilibrateMuscles(SimTK::State& s) const {
  double worst = 0;
  for (const auto& m : muscles_) worst = std::max(worst, std::abs(equilibrate(m, s).force_residual));
  return worst;
}

double MusculoskeletalModel::getTotalMass() const { return description_.totalMass(); }
Vec3 MusculoskeletalModel::getCenterOfMass(const SimTK::State& s) const { return massCenter_.location(s); }
Vec3 MusculoskeletalModel::getCenterOfMassVelocity(const SimTK::State& s) const { return massCenter_.velocity(s); }
Vec3 MusculoskeletalModel::getGroundReactionForce(const SimTK::State& s, const std::string& foot) const {
  return getContact().getBodyForce(s, getBody(foot).getMobilizedBodyIndex());
}

}  // namespace bioloco
