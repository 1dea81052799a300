#pragma once
/** @file
 * Human reference gait curves of `bioloco validate`: the CSV files of validation/data (format, units, signs and
 * sources in validation/data/README.md; made by validation/derive_reference.py). Each file has 101 rows
 * (percent_gait_cycle 0..100) and mean/SD columns of the sagittal hip, knee and ankle angles (deg; flexion and
 * dorsiflexion +) and net internal moments per body mass (N m/kg; hip extensor, knee extensor, ankle
 * plantarflexor +). Names are `walk-SPEED` or `run-SPEED` (SPEED in m/s), e.g. walk-1.25, run-4.0.
 */
#include <array>
#include <string>
#include <vector>

namespace bioloco {

/** One reference variable: 101-point mean and SD. */
struct HumanCurve {
  std::vector<double> mean, sd;
};

enum JointIndex { kHip = 0, kKnee = 1, kAnkle = 2 };
inline const char* jointName(int j) { return j == kHip ? "hip" : j == kKnee ? "knee" : "ankle"; }

struct HumanReference {
  std::string name;      ///< "walk-1.25"
  std::string gait;      ///< "walk" or "run" (from the name; "" if the name has neither prefix)
  double speed_mps = 0;  ///< from the name (NaN if it has none)
  std::string path;
  std::array<HumanCurve, 3> angle_deg;          ///< hip flexion, knee flexion, ankle dorsiflexion
  std::array<HumanCurve, 3> moment_Nm_per_kg;   ///< hip extension, knee extension, ankle plantarflexion
};

/** The CSV column stems, per joint: "hip_flexion_deg", ... and "hip_extension_moment_Nm_per_kg", ... */
std::string angleColumnStem(int joint);
std::string momentColumnStem(int joint);

/** Loads one file; throws InputError (naming the file) on missing columns, a row count other than 101, a
 *  percent column other than 0..100, non-finite values or negative SDs. */
HumanReference loadHumanReference(const std::string& csv_path);

/** $BIOLOCO_VALIDATION_DATA if set, else "validation/data" (relative to the working directory). */
std::string defaultReferenceDir();

/** Reference names (file stems of walk-*.csv and run-*.csv) in `dir`, sorted; throws InputError if none. */
std::vector<std::string> listHumanReferences(const std::string& dir);

/** `spec`: a name in `dir` ("walk-1.25"), a path to a .csv file, or "auto": the reference of gait `gait`
 *  ("walk" / "run"; "" = any) whose speed is nearest to `speed_mps`. Unknown names throw InputError listing
 *  what there is. */
HumanReference selectHumanReference(const std::string& spec, const std::string& dir, double speed_mps,
                                    const std::string& gait);

}  // namespace bioloco
