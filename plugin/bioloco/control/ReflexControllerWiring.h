#pragma once
/** @file
 * What the reflex controller senses and drives on a model, resolved once, when it is wired (no names are looked
 * up while it runs). wireReflexController() reads everything from the model file (docs/model_format.md):
 *
 * - the legs (`muscles.legs`): exactly two, as the laws couple two legs (lead leg, swing initiation at the other
 *   leg's touchdown; Wang et al. 2012 §4); each leg's MTUs in the model's order, and its `hip`, `knee`, `ankle`
 *   joints from the leg's `joints` map;
 * - the eight roles of the laws (ReflexRole): on each leg, the MTU whose muscle-set name is the role's symbol;
 * - ground contact of a leg: the contact points on its `foot` body, each with its own radius;
 * - d̃ = (x_COM − x_ankle)/leg length: the ankle joint centre (the origin of the ankle mobilizer's frame on its body)
 *   and the `gait:` block's `leg_length_m`; x is the heading frame's forward axis (`heading_body`, HeadingFrame.h);
 * - the trunk lean Θ: from the `gait:` block's `theta_base` station to the centre of mass of its `trunk_body`.
 *
 * The per-muscle maps of the parameters (`stance.p`, `swing.q`, `stance.s`) must name MTU types of the model's
 * muscle set and give a value for every MTU type the legs use (`stance.s`: for VAS, RF, GLU, HFL). Every problem
 * is an InputError naming the file, line, column and key where possible.
 */
#include <array>
#include <string>
#include <vector>

#include <Simbody.h>

#include "bioloco/control/HeadingFrame.h"
#include "bioloco/control/ReflexControllerParameters.h"
#include "bioloco/control/ReflexRole.h"
#include "bioloco/core/JointCoordinate.h"
#include "bioloco/model/ModelDescription.h"
#include "bioloco/model/MusculoskeletalModel.h"
#include "bioloco/muscle/MusculotendonForce.h"

namespace bioloco {

/** The most MTUs one leg may have (the controller keeps its excitations in fixed-size storage). */
constexpr int kMaxReflexMtusPerLeg = 16;

/** A ground-contact point of a foot: the foot is in contact when the point's centre is at or below the ground
 *  plane plus its radius. */
struct ReflexContactStation {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 station_m;    ///< centre, in the body frame (m)
  double radius_m = 0;      ///< the contact sphere's radius (m)
};

/** What the controller senses and drives on one leg. */
struct ReflexLegWiring {
  /** The leg's MTUs (not owned), in the model's order; the excitation channel each reads; and its MTU type's
   *  muscle-set name ("SOL", ...), the key of the per-muscle parameter maps. */
  std::vector<const MusculotendonForce*> mtus;
  std::vector<int> channels;
  std::vector<std::string> types;
  /** For each ReflexRole, the position in `mtus` of the MTU that fills it (see resolveRoles()). */
  std::array<int, kNumReflexRoles> role_mtus{};
  /** Sagittal coordinates (GH2010 inner angles). */
  JointCoordinate hip, knee, ankle;
  /** The ankle joint centre, for d̃: a station (m) on the ankle's body. */
  SimTK::MobilizedBodyIndex ankle_body;
  SimTK::Vec3 ankle_station{0};
  /** The foot's contact points. */
  std::vector<ReflexContactStation> contact_stations;

  /** Fills role_mtus from `types` (each role: the MTU type named by its symbol); std::invalid_argument if a role
   *  has none (wireReflexController() reports that as an InputError first). */
  void resolveRoles();
};

/** The model as the controller sees it. */
struct ReflexControllerWiring {
  std::array<ReflexLegWiring, 2> legs;  ///< in the model's leg order (the walker: [0] right, [1] left)
  /** Upper body Θ: the vector from `trunk_base_station` on `trunk_base_body` to `trunk_com_station` on
   *  `trunk_body` (its centre of mass). */
  SimTK::MobilizedBodyIndex trunk_body, trunk_base_body;
  SimTK::Vec3 trunk_com_station{0}, trunk_base_station{0};
  /** Leg length for d̃ = (x_COM − x_ankle)/leg length (m). */
  double leg_length_m = 1.0;
  /** The frame whose forward axis d̃, Θ and the COM velocity are measured along (the `gait:` block's
   *  `heading_body`; ground x when absent). */
  HeadingFrame heading;
  /** Ground height (m) for contact sensing. */
  double ground_height_m = 0.0;
};

/** Checks, without building anything, that a reflex controller with `parameters` can drive `model` (the list
 *  in the file comment); InputError otherwise. */
void checkReflexControllerFits(const ModelDescription& model, const ReflexControllerParameters& parameters);

/** The wiring of a reflex controller with `parameters` to `model` (checkReflexControllerFits() first). */
ReflexControllerWiring wireReflexController(const MusculoskeletalModel& model,
                                            const ReflexControllerParameters& parameters);

}  // namespace bioloco
