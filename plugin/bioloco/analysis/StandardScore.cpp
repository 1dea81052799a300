#include "bioloco/analysis/StandardScore.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
constexpr int kScorePoints = 100;  // 0..99 %

JointScores scoreAll(const std::array<std::vector<double>, 3>& sim, const std::array<HumanCurve, 3>& human,
                     double floor, int shift, bool remove_offset) {
  JointScores s;
  for (int j = 0; j < 3; ++j) {
    double offset = 0;
    if (remove_offset) {
      for (int i = 0; i < kScorePoints; ++i) offset += sim[j][(i + shift) % kScorePoints] - human[j].mean[i];
      offset /= kScorePoints;
    }
    s.joint[j] = standardScore(sim[j], human[j], floor, shift, offset);
  }
  s.average = (s.joint[0] + s.joint[1] + s.joint[2]) / 3.0;
  return s;
}
}  // namespace

double standardScore(const std::vector<double>& sim, const HumanCurve& human, double floor, int shift, double offset) {
  if (sim.size() < kScorePoints || human.mean.size() < kScorePoints || human.sd.size() < kScorePoints)
    throw std::invalid_argument("standardScore: curves need at least 100 points");
  shift = ((shift % kScorePoints) + kScorePoints) % kScorePoints;
  double sum = 0;
  for (int i = 0; i < kScorePoints; ++i)
    sum += std::fabs(sim[(i + shift) % kScorePoints] - offset - human.mean[i]) / std::max(human.sd[i], floor);
  return sum / kScorePoints;
}

GaitScores scoreGait(const SimulatedCurves& sim, const HumanReference& ref, const StandardScoreOptions& o) {
  // A NaN would make every score "nan" silently (the time series is checked when read; this guards the rest).
  for (int j = 0; j < 3; ++j)
    for (const auto& [curve, what] : {std::pair{&sim.angle_deg[j], "angle"}, std::pair{&sim.moment_Nm_per_kg[j], "moment"}})
      for (std::size_t i = 0; i < curve->size(); ++i)
        if (!std::isfinite((*curve)[i]))
          throw InputError(std::string("standard score: the simulated ") + jointName(j) + " " + what +
                           " curve is not finite at " + std::to_string(i) + " % of the gait cycle");
  GaitScores g;
  g.angles = scoreAll(sim.angle_deg, ref.angle_deg, o.angle_sd_floor_deg, 0, false);
  g.moments = scoreAll(sim.moment_Nm_per_kg, ref.moment_Nm_per_kg, o.moment_sd_floor_Nm_per_kg, 0, false);
  g.angles_offset_removed = scoreAll(sim.angle_deg, ref.angle_deg, o.angle_sd_floor_deg, 0, true);
  if (o.align) {
    g.aligned = true;
    double best = INFINITY;
    for (int s = 0; s < kScorePoints; ++s) {
      const double a = scoreAll(sim.angle_deg, ref.angle_deg, o.angle_sd_floor_deg, s, false).average;
      if (a < best) best = a, g.shift_pct = s;
    }
    g.angles_aligned = scoreAll(sim.angle_deg, ref.angle_deg, o.angle_sd_floor_deg, g.shift_pct, false);
    g.moments_aligned = scoreAll(sim.moment_Nm_per_kg, ref.moment_Nm_per_kg, o.moment_sd_floor_Nm_per_kg, g.shift_pct, false);
  }
  return g;
}

}  // namespace bioloco
