#pragma once
/** @file
 * A musculoskeletal model as plain data, parsed from a model YAML file (`format: bioloco-model/1`, described in
 * docs/model_format.md; shipped example `models/gh2010_walker.yaml`). MusculoskeletalModel turns it into a
 * Simbody system. Every number comes from the file: nothing here has a literature default. Angles are stored
 * in radians, lengths in metres, after conversion from the file's `_deg` / `_m` keys.
 */
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bioloco/muscle/MuscleSet.h"
#include "bioloco/core/IntegratorKind.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {

/** A frame fixed to a body: position (m) and body-fixed X-Y-Z rotation (rad) relative to the body frame. */
struct FrameDescription {
  std::array<double, 3> position_m{0, 0, 0};
  std::array<double, 3> rotation_xyz_rad{0, 0, 0};
};

/** Simbody mobilizer kinds a body may use to join its parent. */
enum class MobilizerType { Pin, Slider, Universal, Gimbal, Ball, Free, Planar, Weld };
/** Lower-case YAML name ("pin", ...). */
const char* mobilizerTypeName(MobilizerType t);
/** Number of generalized coordinates q of a mobilizer type (Ball 4, Free 7: quaternions). */
int mobilizerNumQ(MobilizerType t);
/** True where q number `q` has qdot = u for one u, so it can carry a JointCoordinate: every q of Pin, Slider,
 *  Universal, Gimbal, Planar; the translations q4..q6 of Free (its q0..q3 are a quaternion); none of Ball, Weld. */
bool mobilizerQIsScalarCoordinate(MobilizerType t, int q);
/** The generalized speed u whose derivative relation matches q (`q`, except Free: q4..q6 → u3..u5). */
int mobilizerUIndexOfQ(MobilizerType t, int q);

struct BodyDescription {
  std::string name;
  std::string parent;              ///< "ground" or an earlier body
  MobilizerType mobilizer = MobilizerType::Weld;
  FrameDescription parent_frame;   ///< mobilizer frame F on the parent
  FrameDescription child_frame;    ///< mobilizer frame M on this body
  double mass_kg = 0;
  std::array<double, 3> com_m{0, 0, 0};          ///< centre of mass in the body frame (m)
  std::array<double, 3> inertia_moments_kgm2{0, 0, 0};   ///< Ixx, Iyy, Izz about the COM, body axes (kg·m²)
  std::array<double, 3> inertia_products_kgm2{0, 0, 0};  ///< Ixy, Ixz, Iyz about the COM (kg·m²)
};

/** A named scalar coordinate: value = offset + sign·q, where q is mobilizer q number `q_index` of `body`.
 *  Rotational coordinates are GH2010 inner angles (rad); translational ones are positions (m). */
struct CoordinateDescription {
  std::string name;
  std::string body;
  int q_index = 0;
  bool rotational = true;
  double offset = 0;   ///< rad (rotational) or m (translational)
  double sign = 1;     ///< +1 or −1
  /** Name of the raw q in OpenSim conventions (e.g. "hip_flexion_r"; q in rad or m), used by exporters. */
  std::string clinical_name;
};

/** A ground-contact point: a sphere of `radius_m` centred at `position_m` in `body`'s frame. */
struct ContactPointDescription {
  std::string name;
  std::string body;
  std::array<double, 3> position_m{0, 0, 0};
  double radius_m = 0;
};

/** GH2010 ground contact law constants (Geyer & Herr 2010), per contact point. */
struct ContactModelDescription {
  /** Vertical stiffness k_gy (N/m). Resolved: either given in N/m or as body weights per metre. */
  std::optional<double> vertical_stiffness_N_per_m;
  std::optional<double> vertical_stiffness_BW_per_m;
  double vertical_max_velocity_mps = 0;    ///< v_gy,max (m/s)
  std::optional<double> horizontal_stiffness_N_per_m;   ///< k_gx (N/m), or:
  std::optional<double> horizontal_stiffness_BW_per_m;
  double horizontal_max_velocity_mps = 0;  ///< v_gx,max (m/s)
  double stick_friction_coefficient = 0;   ///< μ_stick
  double slide_friction_coefficient = 0;   ///< μ_slide
  double stick_velocity_mps = 0;           ///< slide → stick when |v_t| below this (m/s)
  double ground_height_m = 0;              ///< height of the (horizontal) ground plane (m)
};

/** One instantiation of the muscle set for a leg: MTU names get `suffix`; `joints` maps the muscle set's joint
 *  names (hip, knee, ankle) to coordinate names of this model; `muscles` lists the MTU types to create
 *  (in muscle-set order when taken from the set). */
struct LegDescription {
  std::string suffix;
  std::map<std::string, std::string> joints;
  std::vector<std::string> muscles;
  /** The foot body (optional key `foot`; "" when absent): a gait controller senses this leg's ground contact at
   *  the contact points on it. */
  std::string foot;
  /** "FILE:LINE:COLUMN" of the leg's entry, for errors found when a controller is wired to the model. */
  std::string location;
};

/** The model file's `gait:` block: what a gait controller senses on the body (Wang et al. 2012 §4; GH2010). */
struct GaitDescription {
  /** The upper body: the trunk lean Θ points from the base station to its centre of mass; the head is on it. */
  std::string trunk_body;
  /** Θ's base: a station (m) on a body, e.g. the hip joint centre on the HAT (GH2010: the mean hip position). */
  std::string theta_base_body;
  std::array<double, 3> theta_base_station_m{0, 0, 0};
  /** The head point on `trunk_body` (m), for head-stability terms. */
  std::array<double, 3> head_station_m{0, 0, 0};
  /** Leg length (m) normalizing the COM–ankle distance, d̃ = d / leg length (§4). */
  double leg_length_m = 0;
  /** Optional `heading_body` (e.g. the pelvis of a 3D model): the gait's sagittal plane turns with this body's
   *  heading, the projection of its x axis on the ground plane (Wang et al. 2012 §4.4, after SIMBICON's
   *  "character heading frame", Yin et al. 2007). "" (absent): ground x, as for a planar walker. */
  std::string heading_body;
  /** "FILE:LINE:COLUMN" of the block. */
  std::string location;
};

struct SoftLimitDescription {
  std::string coordinate;
  std::optional<double> lower_rad, upper_rad;   ///< inner angles (rad)
  double stiffness_Nm_per_rad = 0;              ///< the limit's own `stiffness_Nm_per_deg`, else the block's
  double max_velocity_rad_per_s = 0;
};

/** A linear torsional spring on a rotational coordinate (the `joint_springs:` block): τ = −k·(φ − φ₀) on the
 *  coordinate's value φ, no damping (e.g. the paper's toe joint, §4.4: 30 N·m/rad, target 0). */
struct JointSpringDescription {
  std::string coordinate;
  double stiffness_Nm_per_rad = 0;  ///< k
  double target_rad = 0;            ///< φ₀ (the coordinate's value: offset + sign·q)
};

/** The model file's `simulation:` block: the integrator a model needs (e.g. a stiff model: an error-controlled
 *  one). `bioloco simulate` and the optimizer use it when the command line / scenario name no integrator. */
/** The accepted ranges of the simulation settings, declared once for every place that reads them: a model file's
 *  `simulation:` block, a scenario's `simulation:` block and `robust_to:` entries, and `bioloco simulate`'s
 *  options (docs/reliability.md, "Declared ranges"). They bound the cost of one run: at most duration / step
 *  ≤ 1e6 s / 1e-6 s fixed steps, never an endless loop. */
struct SimulationSettingRanges {
  /** Simulated time (s): a millisecond to about 11.6 days. */
  static Range duration_s() { return Range::closed(1e-3, 1e6); }
  /** Fixed integrator step (s): 1 µs to 10 ms (the default walker: 1/1200 s; the paper: 1/2400 s). */
  static Range fixed_step_s() { return Range::closed(1e-6, 0.01); }
  /** Relative accuracy of the error-controlled integrators. */
  static Range accuracy() { return Range::closed(1e-12, 1.0); }
  /** Check interval of a run without recording (s). */
  static Range check_interval_s() { return Range::closed(1e-4, 1.0); }
  /** Wall-time budget of one run (s; absent: none). */
  static Range max_wall_time_s() { return Range::closed(1e-3, 1e7); }
  /** Budget of attempted integrator steps of one run (absent: none). */
  static Range max_integrator_steps() { return Range::closed(1, 2e9); }
};

struct IntegratorHint {
  IntegratorKind integrator = IntegratorKind::FixedSemiExplicitEuler;
  std::optional<double> accuracy;      ///< error-controlled integrators
  std::optional<double> fixed_step_s;  ///< fixed-step integrators (s)
};

struct ModelDescription {
  std::string name, source;
  std::string file;                            ///< the model file read ("" when parsed from text)
  std::array<double, 3> gravity_mps2{0, 0, 0};
  std::vector<BodyDescription> bodies;         ///< parents before children
  std::vector<CoordinateDescription> coordinates;
  std::vector<ContactPointDescription> contact_points;
  std::optional<ContactModelDescription> contact;   ///< present iff contact points are
  std::string muscle_set_path;                 ///< resolved path ("" when the model has no muscles)
  MuscleSet muscle_set;                        ///< loaded from muscle_set_path
  std::vector<LegDescription> legs;
  std::vector<SoftLimitDescription> soft_limits;
  std::vector<JointSpringDescription> joint_springs;
  std::optional<IntegratorHint> integrator_hint;  ///< the `simulation:` block, if any
  std::optional<GaitDescription> gait;            ///< the `gait:` block, if any
  /** Default pose: coordinate name → value (inner angle in rad, or m). Unlisted coordinates keep q = 0. */
  std::map<std::string, double> default_pose;
  /** Parameters of single MTUs (key: the MTU name, type + leg suffix, e.g. "SOL_r") that replace their muscle-set
   *  type's for that MTU only. No file key sets them: code does (setMtuParameters, e.g. the Python module's
   *  `model.muscles["SOL_r"].max_isometric_force = ...`). Empty for a model read from a file. */
  std::map<std::string, MusculotendonParameters> mtu_overrides;

  double totalMass() const;
  const BodyDescription* findBody(const std::string& name) const;
  const CoordinateDescription* findCoordinate(const std::string& name) const;
};

/** Scales F0 of the named MTU types of the model's muscle set (in every leg) by the given factors (0, 10]: the
 *  paper's weakness experiments (§6). `map` is e.g. `{HAM: 0.25}`, as the model file's `muscles: strength:` and a
 *  scenario's `strength:`; factors multiply. InputError naming the key for an unknown type or a bad factor. */
void applyMuscleStrength(const YamlNode& map, ModelDescription* model);

/** The model's MTU names (muscle-set type + leg suffix, e.g. "SOL_r"), in the order the model builds them: leg by
 *  leg, each in its `muscles:` order. */
std::vector<std::string> mtuNames(const ModelDescription& model);
/** The parameters MTU `mtu` is built with: its muscle-set type's, named `mtu`, or its entry of `mtu_overrides`.
 *  InputError "model 'NAME': no MTU 'X' (did you mean 'Y'?); MTUs: ..." for an unknown name. */
MusculotendonParameters mtuParameters(const ModelDescription& model, const std::string& mtu);
/** Sets the parameters of one MTU (`parameters.name`, e.g. "SOL_r"; its leg's other MTUs and the other leg keep
 *  theirs): stored in `mtu_overrides`. InputError as mtuParameters for an unknown name, and for a value the
 *  muscle-set loader would refuse (checkMusculotendonParameters, muscle/MuscleSet.h), naming the MTU and the field. */
void setMtuParameters(ModelDescription* model, const MusculotendonParameters& parameters);

/** Loads and validates a model file; the muscle set path is relative to the model file's folder. Unknown or
 *  missing keys, wrong types, out-of-range values and dangling names throw InputError naming file, line,
 *  column and key. */
ModelDescription loadModelDescription(const std::string& path);
/** Same, from text; `base_dir` resolves the muscle-set path. */
ModelDescription parseModelDescription(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_dir);

}  // namespace bioloco
