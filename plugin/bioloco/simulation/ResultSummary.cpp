#include "bioloco/simulation/ResultSummary.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/InputFile.h"
#include "bioloco/io/InputError.h"
#include "bioloco/io/YamlNode.h"

namespace bioloco {

namespace {

/** A YAML double-quoted scalar. */
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out + "\"";
}

/** A number as the writer prints it (ostream, 10 digits; "nan" and "inf" included). */
double number(const YamlNode& node) {
  const std::string s = node.asString();
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) throw node.error("expected a number, got '" + s + "'");
  return x;
}

long long count(const YamlNode& node) {
  const std::string s = node.asString();
  char* end = nullptr;
  const long long n = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || n < 0)
    throw node.error("expected a count (integer >= 0), got '" + s + "'");
  return n;
}

}  // namespace

bool ResultSummary::has(const std::string& key) const { return std::find(keys.begin(), keys.end(), key) != keys.end(); }

const std::vector<std::string>& summaryYamlKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const SummaryValue& v : summaryYamlValues(ResultSummary())) k.push_back(v.key);
    return k;
  }();
  return keys;
}

ResultSummary makeResultSummary(const SimulationSummary& run, const std::string& model,
                                const std::string& controller, const SimulationOptions& o) {
  ResultSummary r;
  r.model = model;
  r.controller = controller;
  r.integrator = o.integrator;
  r.accuracy = o.accuracy;
  r.fixed_step_s = o.fixed_step_s;
  r.run = run;
  r.keys = summaryYamlKeys();
  return r;
}

std::vector<SummaryValue> summaryYamlValues(const ResultSummary& r) {
  using K = SummaryValue::Kind;
  const SimulationSummary& s = r.run;
  auto text = [](const char* k, const std::string& v) { return SummaryValue{k, K::kText, v, 0}; };
  auto word = [](const char* k, const std::string& v) { return SummaryValue{k, K::kWord, v, 0}; };
  auto number = [](const char* k, double v) { return SummaryValue{k, K::kNumber, "", v}; };
  auto count = [](const char* k, long long v) { return SummaryValue{k, K::kCount, "", static_cast<double>(v)}; };
  return {text("model", r.model),
          text("controller", r.controller),
          word("integrator", toString(r.integrator)),
          number("accuracy", r.accuracy),
          number("fixed_step_s", r.fixed_step_s),
          word("status", s.status),
          text("reason", s.reason),
          SummaryValue{"fell", K::kFlag, "", s.fell ? 1.0 : 0.0},
          number("fall_time_s", s.fall_time_s),
          number("simulated_time_s", s.simulated_time_s),
          number("distance_m", s.distance_m),
          number("mean_speed_mps", s.mean_speed_mps),
          count("steps", s.steps),
          number("stride_time_s", s.stride_time_s),
          number("metabolic_energy_J", s.metabolic_energy_J),
          number("basal_energy_J", s.basal_energy_J),
          number("mean_metabolic_rate_W", s.mean_metabolic_rate_W),
          number("cost_of_transport_J_per_kg_m", s.cost_of_transport_J_per_kg_m),
          number("limit_torque_squared_mean_N2m2", s.limit_torque_squared_mean),
          number("wall_time_s", s.wall_time_s),
          number("real_time_factor", s.real_time_factor),
          count("integrator_steps", s.integrator_steps),
          count("integrator_steps_attempted", s.integrator_steps_attempted),
          count("realizations", s.realizations)};
}

std::string summaryYamlText(const ResultSummary& r) {
  std::ostringstream y;
  y.precision(10);
  y << "# bioloco simulate summary (written last: its presence means the run finished)\n";
  for (const SummaryValue& v : summaryYamlValues(r)) {
    y << v.key << ": ";
    switch (v.kind) {
      case SummaryValue::Kind::kText: y << quoted(v.text); break;
      case SummaryValue::Kind::kWord: y << v.text; break;
      case SummaryValue::Kind::kFlag: y << (v.number != 0 ? "true" : "false"); break;
      case SummaryValue::Kind::kNumber: y << v.number; break;
      case SummaryValue::Kind::kCount: y << static_cast<long long>(v.number); break;
    }
    y << "\n";
  }
  return y.str();
}

void writeSummaryYaml(const std::string& path, const ResultSummary& summary) {
  writeFileAtomically(path, summaryYamlText(summary));
}

ResultSummary parseSummaryYaml(const std::string& text, const std::string& source,
                               const std::vector<std::string>& required) {
  const YamlNode y = YamlNode::loadString(text, source);
  const std::vector<std::string>& known = summaryYamlKeys();
  for (const auto& k : required)
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw std::invalid_argument("parseSummaryYaml: '" + k + "' is not a summary.yaml key");
  std::vector<std::string> optional;
  for (const auto& k : known)
    if (std::find(required.begin(), required.end(), k) == required.end()) optional.push_back(k);
  y.expectKeys(required, optional);

  ResultSummary r;
  SimulationSummary& s = r.run;
  r.keys = y.keys();
  auto text_of = [&](const char* key, std::string* out) {
    if (y.has(key)) *out = y.getString(key);
  };
  auto number_of = [&](const char* key, double* out) {
    if (y.has(key)) *out = number(y[key]);
  };
  auto count_of = [&](const char* key, long long* out) {
    if (y.has(key)) *out = count(y[key]);
  };
  text_of("model", &r.model);
  text_of("controller", &r.controller);
  if (y.has("integrator")) {
    const YamlNode n = y["integrator"];
    if (!parseIntegratorKind(n.asString(), &r.integrator))
      throw n.error("unknown integrator '" + n.asString() + "' (" + integratorKindNames() + ")");
  }
  number_of("accuracy", &r.accuracy);
  number_of("fixed_step_s", &r.fixed_step_s);
  if (y.has("status")) s.status = y.getChoice("status", {"ok", "fell", "unstable", "interrupted", "over_budget"});
  text_of("reason", &s.reason);
  s.fell = y.getBool("fell", s.fell);
  number_of("fall_time_s", &s.fall_time_s);
  number_of("simulated_time_s", &s.simulated_time_s);
  number_of("distance_m", &s.distance_m);
  number_of("mean_speed_mps", &s.mean_speed_mps);
  if (y.has("steps")) s.steps = y.getInt("steps", Range::nonNegative());
  number_of("stride_time_s", &s.stride_time_s);
  number_of("metabolic_energy_J", &s.metabolic_energy_J);
  number_of("basal_energy_J", &s.basal_energy_J);
  number_of("mean_metabolic_rate_W", &s.mean_metabolic_rate_W);
  number_of("cost_of_transport_J_per_kg_m", &s.cost_of_transport_J_per_kg_m);
  number_of("limit_torque_squared_mean_N2m2", &s.limit_torque_squared_mean);
  number_of("wall_time_s", &s.wall_time_s);
  number_of("real_time_factor", &s.real_time_factor);
  count_of("integrator_steps", &s.integrator_steps);
  count_of("integrator_steps_attempted", &s.integrator_steps_attempted);
  count_of("realizations", &s.realizations);
  return r;
}

ResultSummary readSummaryYaml(const std::string& path, const std::vector<std::string>& required) {
  return parseSummaryYaml(readInputFile(path, InputFileKind::kYaml), path, required);
}

}  // namespace bioloco
