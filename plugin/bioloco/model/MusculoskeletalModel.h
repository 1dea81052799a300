#pragma once
/** @file
 * A Simbody MultibodySystem built from a ModelDescription: bodies and mobilizers, gravity, one
 * MusculotendonForceSet holding every MTU of every leg (a MusculotendonForce handle each), one SoftJointLimitForce per limit, one Simbody MobilityLinearSpring per
 * joint spring and one GroundContactForce for all contact points. The model owns the System and all force
 * handles; it is neither copyable nor movable (force elements keep references to its subsystems), so create it
 * with std::make_unique when it must move.
 * The general force subsystem runs single-threaded (the Simbody 3.7 sources). All simulation state is in the
 * SimTK::State; this object is immutable after construction except for the excitation source pointer.
 *
 * Units: SI throughout; named "inner angle" coordinates are GH2010 inner angles (rad in code, deg in setPose).
 */
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/contact/GroundContactForce.h"
#include "bioloco/muscle/MetabolicEnergyModel.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/core/MassCenter.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/model/SoftJointLimitForce.h"
#include "bioloco/muscle/ExcitationSource.h"
#include "bioloco/muscle/MusculotendonEquilibrium.h"
#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {

class MusculoskeletalModel {
 public:
  /** Builds and realizes Topology. `excitation` (may be null: every MTU then gets u_min) must outlive the model
   *  or be replaced first; MTU channel k is the k-th MTU in getMuscles() order (legs in file order, then the
   *  muscle-set order within a leg). Throws InputError for inconsistent descriptions. */
  explicit MusculoskeletalModel(const ModelDescription& description, const ExcitationSource* excitation = nullptr);
  MusculoskeletalModel(const MusculoskeletalModel&) = delete;
  MusculoskeletalModel& operator=(const MusculoskeletalModel&) = delete;
  ~MusculoskeletalModel();

  /** Re-targets the excitation input (takes effect at the next realization; the State is unaffected). */
  void setExcitationSource(const ExcitationSource* excitation);

  const ModelDescription& getDescription() const { return description_; }
  const SimTK::MultibodySystem& getSystem() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
  const SimTK::GeneralForceSubsystem& getForces() const { return forces_; }
  /** For adding components (e.g. a controller) before the next realizeTopology(). */
  SimTK::GeneralForceSubsystem& updForces() { return forces_; }
  /** The metabolic model the MTUs use (the muscle set's `metabolics:` options); basal rate for J_M and CoT. */
  const MetabolicEnergyModel& getMetabolicModel() const { return *metabolics_; }

  /** Body by name ("ground" included); throws std::out_of_range listing known names. */
  const SimTK::MobilizedBody& getBody(const std::string& name) const;
  const JointCoordinate& getCoordinate(const std::string& name) const;
  /** Whether a coordinate is rotational (value in rad) rather than translational (m). */
  bool isRotational(const std::string& coordinate) const;
  const MusculotendonForce& getMuscle(const std::string& name) const;   ///< e.g. "SOL_r"
  const std::vector<MusculotendonForce>& getMuscles() const { return muscles_; }
  /** Channel of an MTU (its index in getMuscles()). */
  int getMuscleChannel(const std::string& name) const;
  const SoftJointLimitForce& getSoftLimit(const std::string& coordinate) const;
  const std::vector<SoftJointLimitForce>& getSoftLimits() const { return limits_; }
  /** Torque (N·m, on the coordinate's value φ) of the joint spring on `coordinate`, from its Simbody force
   *  element; Stage::Position. Throws std::out_of_range when that coordinate has no spring. */
  double getJointSpringTorque(const SimTK::State& s, const std::string& coordinate) const;
  bool hasContact() const { return contact_ != nullptr; }
  /** Throws std::logic_error if the model has no contact points. */
  const GroundContactForce& getContact() const;
  /** Coordinate names in file order. */
  std::vector<std::string> getCoordinateNames() const;

  /** A default state: q = 0, then the description's default pose, muscles at a = u_min, l̃ = 1, contact modes
   *  reset to the pose (stick where penetrating), realized to Position. Muscles are not equilibrated. */
  SimTK::State defaultState() const;
  /** Sets named coordinates: rotational ones as inner angles in degrees, translational ones in metres.
   *  Unknown names throw std::out_of_range listing the known ones. Resets the contact modes to the new pose. */
  void setPose(SimTK::State& state, const std::map<std::string, double>& values) const;
  /** Equilibrates every MTU at its current activation and joint state (writes l̃); returns the worst force
   *  residual (dimensionless, per F_max). */
  double equilibrateMuscles(SimTK::State& state) const;

  /** The root body: the first body of the file joined to Ground by a mobilizer that moves (e.g. the planar
   *  walker's HAT, a 3D model's free pelvis); throws std::logic_error when every body is welded. */
  const SimTK::MobilizedBody& getRootBody() const;
  /** Unit up axis in Ground: −gravity/|gravity| (+y for the shipped models, the ground contact's normal). */
  SimTK::Vec3 getUpAxis() const;
  /** Unit walking direction in Ground: +x (distances, speeds and the initial forward velocity use it). */
  SimTK::Vec3 getForwardAxis() const { return SimTK::Vec3(1, 0, 0); }

  /** Sum of body masses (kg). */
  double getTotalMass() const;
  /** Whole-body centre of mass in Ground (m); Stage::Position. */
  SimTK::Vec3 getCenterOfMass(const SimTK::State& s) const;
  /** Its velocity in Ground (m/s); Stage::Velocity. */
  SimTK::Vec3 getCenterOfMassVelocity(const SimTK::State& s) const;
  /** Total ground reaction force (N, Ground) on body `foot` from its contact points; Stage::Velocity. */
  SimTK::Vec3 getGroundReactionForce(const SimTK::State& s, const std::string& foot) const;

 private:
  class Relay : public ExcitationSource {
   public:
    const ExcitationSource* target = nullptr;
    double getExcitation(const SimTK::State& s, int channel) const override;
  };

  ModelDescription description_;
  Relay relay_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_{system_};
  SimTK::GeneralForceSubsystem forces_{system_};
  std::unique_ptr<MetabolicEnergyModel> metabolics_;
  std::map<std::string, SimTK::MobilizedBody> bodies_;
  std::map<std::string, JointCoordinate> coordinates_;
  std::unique_ptr<MusculotendonForceSet> muscleSet_;  // all MTUs as one force element (null without legs)
  std::vector<MusculotendonForce> muscles_;
  std::vector<SoftJointLimitForce> limits_;
  std::map<std::string, SimTK::Force::MobilityLinearSpring> springs_;  // by coordinate name
  std::unique_ptr<GroundContactForce> contact_;
  MassCenter massCenter_;  // whole-body COM, the same computation as the reflex controller's (core/MassCenter.h)
};

}  // namespace bioloco
