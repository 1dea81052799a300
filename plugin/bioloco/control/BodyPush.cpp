#include "bioloco/control/BodyPush.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "bioloco/io/NameList.h"
#include "bioloco/core/CustomForceHandle.h"
#include "bioloco/core/Units.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
/** The push component's declared ranges (docs/reliability.md, "Declared ranges"). Times reach as far as the longest
 *  simulation (SimulationSettingRanges::duration_s); a random schedule holds at most kMaxPushes pushes, so that a
 *  huge `last_s` or a tiny `interval_s` cannot allocate without bound. */
const Range kTime_s = Range::closed(0, 1e6);
const Range kPushDuration_s = {0, 1e3, true};
const Range kInterval_s = Range::closed(1e-3, 1e6);
const Range kStation_m = Range::closed(-5, 5);
constexpr double kMaxPushes = 1e6;
}  // namespace

BodyPushParameters parseBodyPushParameters(const YamlNode& e) {
  e.expectKeys({"type", "body", "force_N", "duration_s"}, {"name", "station_m", "pushes", "random"});
  BodyPushParameters p;
  p.name = e.getString("name", "push");
  p.body = e.getString("body");
  p.where = e["body"].location() + ": key '" + e["body"].path() + "'";
  if (e.has("station_m")) {
    const auto v = e["station_m"].asDoubleVector(3, kStation_m);
    p.station_m = SimTK::Vec3(v[0], v[1], v[2]);
    p.at_com = false;
  }
  p.force_N = e.getDouble("force_N", Range::closed(0, 1e5));
  p.duration_s = e.getDouble("duration_s", kPushDuration_s);
  if (e.has("pushes")) {
    const YamlNode list = e["pushes"];
    if (!list.isSequence()) throw list.error("expected a list of {start_s, direction_deg}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      list[i].expectKeys({"start_s", "direction_deg"});
      p.pushes.push_back({list[i].getDouble("start_s", kTime_s),
                          list[i].getDouble("direction_deg", Range::closed(-360, 360)) * kRadPerDeg});
    }
  }
  if (e.has("random")) {
    const YamlNode r = e["random"];
    r.expectKeys({"seed", "first_s", "last_s", "interval_s", "directions_deg"});
    const auto interval = r["interval_s"].asDoubleVector(2, kInterval_s);
    if (interval[1] < interval[0]) throw r["interval_s"].error("expected [min, max] with min <= max");
    const auto dirs = r["directions_deg"].asDoubleVector(0, Range::closed(-360, 360));
    if (dirs.empty()) throw r["directions_deg"].error("expected at least one direction");
    std::mt19937_64 rng(static_cast<std::uint64_t>(r.getInt("seed", Range::nonNegative())));
    // Draws as functions of raw 64-bit outputs (not std:: distributions), so schedules are the same on every
    // standard library.
    auto uniform = [&rng]() { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
    const double last = r.getDouble("last_s", kTime_s), first = r.getDouble("first_s", kTime_s);
    if ((last - first) / interval[0] > kMaxPushes)
      throw r.error("[first_s, last_s] = [" + std::to_string(first) + ", " + std::to_string(last) +
                    "] s at intervals from " + std::to_string(interval[0]) + " s would schedule more than 1e6 pushes");
    for (double t = first; t <= last;
         t += interval[0] + (interval[1] - interval[0]) * uniform()) {
      const std::size_t k = std::min(dirs.size() - 1, static_cast<std::size_t>(uniform() * dirs.size()));
      p.pushes.push_back({t, dirs[k] * kRadPerDeg});
    }
  }
  std::sort(p.pushes.begin(), p.pushes.end(), [](const Push& a, const Push& b) { return a.start_s < b.start_s; });
  return p;
}

class BodyPush::Impl : public SimTK::Force::Custom::Implementation {
 public:
  Impl(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex body, SimTK::Vec3 station,
       const BodyPush& owner)
      : matter_(matter), body_(body), station_(station), owner_(owner) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Vec3 f = owner_.force(s.getTime());
    if (f == SimTK::Vec3(0)) return;
    matter_.getMobilizedBody(body_).applyForceToBodyPoint(s, station_, f, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::MobilizedBodyIndex body_;
  SimTK::Vec3 station_;
  const BodyPush& owner_;
};

BodyPush::BodyPush(MusculoskeletalModel& model, const BodyPushParameters& p) : parameters_(p) {
  if (!model.getDescription().findBody(p.body))
    throw InputError((p.where.empty() ? std::string() : p.where + ": ") + "component '" + p.name + "': body '" +
                     p.body + "' is not in model " + model.getDescription().file + "; known: " +
                     joinNames(model.getDescription().bodies, [](const auto& b) { return b.name; }));
  const SimTK::MobilizedBody& body = model.getBody(p.body);
  const SimTK::Vec3 station =
      p.at_com ? body.getDefaultMassProperties().getMassCenter() : p.station_m;
  AnonymousForceHandle(model.updForces(), new Impl(model.getMatter(), body.getMobilizedBodyIndex(), station, *this));
}

SimTK::Vec3 BodyPush::force(double t) const {
  for (const Push& p : parameters_.pushes) {
    if (t < p.start_s) break;
    if (t < p.start_s + parameters_.duration_s)
      return parameters_.force_N * SimTK::Vec3(std::cos(p.direction_rad), 0, std::sin(p.direction_rad));
  }
  return SimTK::Vec3(0);
}

}  // namespace bioloco
