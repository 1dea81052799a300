#include "bioloco/analysis/HumanReference.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "bioloco/io/NameList.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/analysis/GaitCycles.h"

namespace bioloco {

namespace fs = std::filesystem;

std::string angleColumnStem(int j) {
  return j == kHip ? "hip_flexion_deg" : j == kKnee ? "knee_flexion_deg" : "ankle_dorsiflexion_deg";
}
std::string momentColumnStem(int j) {
  return j == kHip    ? "hip_extension_moment_Nm_per_kg"
         : j == kKnee ? "knee_extension_moment_Nm_per_kg"
                      : "ankle_plantarflexion_moment_Nm_per_kg";
}

namespace {
void parseName(const std::string& name, HumanReference* r) {
  r->name = name;
  r->speed_mps = NAN;
  for (const char* g : {"walk", "run"}) {
    const std::string p = std::string(g) + "-";
    if (name.rfind(p, 0) != 0) continue;
    r->gait = g;
    char* end = nullptr;
    const double v = std::strtod(name.c_str() + p.size(), &end);
    if (end && *end == '\0' && end != name.c_str() + p.size()) r->speed_mps = v;
  }
}

HumanCurve readCurve(const CsvTable& t, const std::string& stem, const std::string& path) {
  HumanCurve c;
  const std::size_t m = t.column(stem + "_mean"), s = t.column(stem + "_sd");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double mean = t.at(i, m), sd = t.at(i, s);
    if (!std::isfinite(mean) || !std::isfinite(sd) || sd < 0)
      throw InputError(path + ":" + std::to_string(i + 2) + ": " + stem + ": mean must be finite and SD finite and >= 0");
    c.mean.push_back(mean);
    c.sd.push_back(sd);
  }
  return c;
}
}  // namespace

HumanReference loadHumanReference(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": human reference file not found");
  const CsvTable t = CsvTable::read(path);
  if (t.rows() != kCyclePoints)
    throw InputError(path + ": " + std::to_string(t.rows()) + " rows, expected 101 (0..100 % of the gait cycle)");
  const std::size_t pc = t.column("percent_gait_cycle");
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (t.at(i, pc) != double(i))
      throw InputError(path + ":" + std::to_string(i + 2) + ": percent_gait_cycle must be " + std::to_string(i));
  HumanReference r;
  parseName(fs::path(path).stem().string(), &r);
  r.path = path;
  for (int j = 0; j < 3; ++j) {
    r.angle_deg[j] = readCurve(t, angleColumnStem(j), path);
    r.moment_Nm_per_kg[j] = readCurve(t, momentColumnStem(j), path);
  }
  return r;
}

std::string defaultReferenceDir() {
  const char* env = std::getenv("BIOLOCO_VALIDATION_DATA");
  return env && *env ? env : "validation/data";
}

std::vector<std::string> listHumanReferences(const std::string& dir) {
  std::vector<std::string> names;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string stem = e.path().stem().string();
      if (e.path().extension() == ".csv" && (stem.rfind("walk-", 0) == 0 || stem.rfind("run-", 0) == 0))
        names.push_back(stem);
    }
  std::sort(names.begin(), names.end());
  if (names.empty())
    throw InputError(dir + ": no human reference files (walk-*.csv, run-*.csv); set --reference-dir or "
                           "BIOLOCO_VALIDATION_DATA to bioloco's validation/data");
  return names;
}

HumanReference selectHumanReference(const std::string& spec, const std::string& dir, double speed,
                                    const std::string& gait) {
  if (spec.size() > 4 && spec.compare(spec.size() - 4, 4, ".csv") == 0) return loadHumanReference(spec);
  const std::vector<std::string> names = listHumanReferences(dir);
  const std::string list = joinNames(names);
  if (spec != "auto") {
    if (std::find(names.begin(), names.end(), spec) == names.end())
      throw InputError("--reference: unknown '" + spec + "' in " + dir + " (there are: " + list + ", auto)");
    return loadHumanReference((fs::path(dir) / (spec + ".csv")).string());
  }
  if (!std::isfinite(speed)) throw InputError("--reference auto: the result has no finite mean speed");
  std::string best;
  double best_d = INFINITY;
  for (const auto& n : names) {
    HumanReference r;
    parseName(n, &r);
    if (!gait.empty() && r.gait != gait) continue;
    const double d = std::fabs(r.speed_mps - speed);
    if (d < best_d) best_d = d, best = n;
  }
  if (best.empty()) throw InputError("--reference auto: no '" + gait + "' reference in " + dir + " (" + list + ")");
  return loadHumanReference((fs::path(dir) / (best + ".csv")).string());
}

}  // namespace bioloco
