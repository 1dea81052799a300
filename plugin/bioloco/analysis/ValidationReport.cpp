#include "bioloco/analysis/ValidationReport.h"
#include "bioloco/core/NumberFormat.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/CsvTable.h"
#include "bioloco/io/InputError.h"
#include "bioloco/simulation/GaitResult.h"
#include "bioloco/simulation/ResultColumns.h"
#ifdef BIOLOCO_WITH_VTK
#include "bioloco/render/GaitCyclePlot.h"
#endif

namespace bioloco {

namespace fs = std::filesystem;

namespace {
const char* kAngleTitle[3] = {"hip flexion", "knee flexion", "ankle dorsiflexion"};
const char* kMomentTitle[3] = {"hip extension moment", "knee extension moment", "ankle plantarflexion moment"};

std::string fmt(double x, const char* f = "%.2f") {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
std::string full(double x) { return formatDoubleExact(x); }

std::string readFile(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

/** One score table: header cells, then rows of cells. */
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::vector<Table> scoreTables(const std::vector<ResultValidation>& rs, const ValidationOptions& o) {
  auto row = [](const ResultValidation& r, const JointScores& s) {
    return std::vector<std::string>{r.reference.name + (std::isfinite(r.reference.speed_mps)
                                                            ? " (" + fmt(r.reference.speed_mps, "%g") + " m/s)"
                                                            : ""),
                                    r.name, fmt(r.mean_speed_mps, "%.3f"), std::to_string(r.cycles),
                                    fmt(s.joint[0]), fmt(s.joint[1]), fmt(s.joint[2]), fmt(s.average)};
  };
  const std::vector<std::string> h = {"Ref.", "Result", "speed (m/s)", "cycles", "hip", "knee", "ankle", "average"};
  std::vector<Table> t = {{"Joint angles (as Table 1 of Wang et al. 2012)", h, {}},
                          {"Joint angles, constant offset removed", h, {}},
                          {std::string(o.net_moments ? "Net joint moments" : "Muscle joint moments") + " (N·m/kg)", h, {}}};
  for (const auto& r : rs) {
    t[0].rows.push_back(row(r, r.scores.angles));
    t[1].rows.push_back(row(r, r.scores.angles_offset_removed));
    t[2].rows.push_back(row(r, r.scores.moments));
  }
  if (o.score.align) {
    std::vector<std::string> ha = h;
    ha.insert(ha.begin() + 4, "shift (%)");
    Table a{"Joint angles, aligned by circular shift", ha, {}}, m{"Joint moments, same shift", ha, {}};
    for (const auto& r : rs) {
      auto ra = row(r, r.scores.angles_aligned), rm = row(r, r.scores.moments_aligned);
      ra.insert(ra.begin() + 4, std::to_string(r.scores.shift_pct));
      rm.insert(rm.begin() + 4, std::to_string(r.scores.shift_pct));
      a.rows.push_back(ra);
      m.rows.push_back(rm);
    }
    t.push_back(a);
    t.push_back(m);
  }
  return t;
}

std::string describeOptions(const ValidationOptions& o) {
  std::ostringstream s;
  s << "Standard score = mean over the 100 points 0..99 % of the gait cycle of |sim − human mean| / max(human SD, "
       "floor) (Wang et al. 2012 §6.1); SD floor "
    << fmt(o.score.angle_sd_floor_deg, "%g") << " deg for angles, " << fmt(o.score.moment_sd_floor_Nm_per_kg, "%g")
    << " N·m/kg for moments. Cycles: right foot strike to the next ("
    << (o.cycles.source == StrikeSource::Grf ? "vertical GRF rising through " + fmt(o.cycles.grf_threshold_N, "%g") + " N"
                                             : std::string("phase_r entering stance"))
    << "), after a " << fmt(o.cycles.transient_s, "%g") << " s transient, averaged. Moments: "
    << (o.net_moments ? "muscle + soft-limit torque" : "muscle torque") << " / body mass. No time alignment"
    << (o.score.align ? " except in the 'aligned' tables." : ".");
  return s.str();
}

}  // namespace

CsvTable validationCyclesTable(const ResultValidation& r) {
  std::vector<std::string> cols = {"percent_gait_cycle"};
  for (int j = 0; j < 3; ++j) cols.push_back(angleColumnStem(j) + "_mean"), cols.push_back(angleColumnStem(j) + "_sd");
  for (int j = 0; j < 3; ++j) cols.push_back(momentColumnStem(j) + "_mean"), cols.push_back(momentColumnStem(j) + "_sd");
  for (const auto& a : r.activations) cols.push_back(a.first + "_a_mean"), cols.push_back(a.first + "_a_sd");
  CsvTable t(cols);
  for (int i = 0; i < kCyclePoints; ++i) {
    std::vector<double> row = {double(i)};
    for (const auto* set : {&r.angle_deg, &r.moment_Nm_per_kg})
      for (const auto& c : *set) row.push_back(c.mean[i]), row.push_back(c.sd[i]);
    for (const auto& a : r.activations) row.push_back(a.second.mean[i]), row.push_back(a.second.sd[i]);
    t.addRow(row);
  }
  return t;
}

StrikeSource parseStrikeSource(const std::string& name, const ValidationOptionNames& names) {
  if (name == "grf") return StrikeSource::Grf;
  if (name == "phase") return StrikeSource::Phase;
  throw InputError(std::string(names.strikes) + ": expected grf or phase, not '" + name + "'");
}

void checkValidationOptions(const ValidationOptions& o, const ValidationOptionNames& names) {
  if (!(o.score.angle_sd_floor_deg >= 0) || !(o.score.moment_sd_floor_Nm_per_kg >= 0) || !(o.cycles.transient_s >= 0))
    throw InputError(std::string(names.sd_floor) + " values and " + names.transient + " must be >= 0");
  if (!(o.mass_kg >= 0)) throw InputError(std::string(names.mass) + " must be > 0");
}

ResultValidation validateResult(const std::string& dir, const ValidationOptions& o) {
  GaitResultOptions load;
  load.load_model = !(o.mass_kg > 0);  // the body mass comes from the model unless given
  load.required_summary_keys = {"mean_speed_mps"};
  load.model_hint = "run from the folder simulate ran in, or pass --mass KG";
  const fs::path p(dir);
  return validateGaitResult(loadGaitResult(dir, load), (p.filename().empty() ? p.parent_path() : p).filename().string(), o);
}

ResultValidation validateGaitResult(const GaitResult& result, const std::string& name, const ValidationOptions& o) {
  ResultValidation r;
  r.dir = result.dir;
  r.name = name;
  result.table.requireFinite();  // loadGaitResult has checked a folder's; a result made in memory may hold NaN
  r.mean_speed_mps = result.summary.run.mean_speed_mps;
  r.status = result.summary.has("status") ? result.summary.run.status : "";
  r.model = result.summary.model;
  r.mass_kg = o.mass_kg > 0 ? o.mass_kg : result.model.totalMass();
  const CsvTable& ts = result.table;
  const GaitCycles cyc(ts, o.cycles);
  r.cycles = cyc.count();
  r.dropped_cycles = cyc.droppedCycles();
  r.cycle_duration_s = cyc.meanCycleDuration();
  r.flight_fraction = cyc.flightFraction();
  r.gait = r.flight_fraction > o.run_flight_fraction ? "run" : "walk";
  const std::string& s = o.cycles.leg_suffix;
  SimulatedCurves sim;
  for (int j = 0; j < 3; ++j) {
    const LegJoint joint = kLegJoints[j];  // kHip, kKnee, kAnkle
    r.angle_deg[j] = cyc.average(columns::clinicalAngle(joint, s));
    std::vector<double> m = cyc.columnValues(columns::muscleTorque(joint, s));
    if (o.net_moments) {
      const std::vector<double> l = cyc.columnValues(columns::limitTorque(joint, s));
      for (std::size_t i = 0; i < m.size(); ++i) m[i] += l[i];
    }
    for (double& x : m) x /= r.mass_kg;
    r.moment_Nm_per_kg[j] = cyc.average(m);
    sim.angle_deg[j] = r.angle_deg[j].mean;
    sim.moment_Nm_per_kg[j] = r.moment_Nm_per_kg[j].mean;
  }
  for (const auto& c : ts.columns()) {
    std::string mtu;
    if (columns::parseMuscleColumn(c, MuscleQuantity::Activation, &mtu) && mtu.size() > s.size() &&
        mtu.compare(mtu.size() - s.size(), s.size(), s) == 0)
      r.activations.emplace_back(mtu.substr(0, mtu.size() - s.size()), cyc.average(c));
  }
  r.reference = selectHumanReference(o.reference, o.reference_dir.empty() ? defaultReferenceDir() : o.reference_dir,
                                     r.mean_speed_mps, r.gait);
  r.scores = scoreGait(sim, r.reference, o.score);
  return r;
}

ValidationBatch validateResults(const std::vector<std::string>& dirs, const ValidationOptions& o) {
  ValidationBatch b;
  for (const auto& dir : dirs) {
    try {
      b.results.push_back(validateResult(dir, o));
    } catch (const std::exception& e) {
      if (dirs.size() == 1) throw;
      b.skipped.push_back({dir, e.what()});
    }
  }
  if (b.results.empty() && !b.skipped.empty())
    throw InputError("none of the result folders could be scored: " + b.skipped.front().reason);
  return b;
}

std::vector<std::vector<ValidationTableCell>> validationTableRows(const std::vector<ResultValidation>& rs,
                                                                  const ValidationOptions& o) {
  std::vector<std::vector<ValidationTableCell>> out;
  for (const auto& r : rs) {
    std::vector<ValidationTableCell> row;
    auto text = [&](const char* c, const std::string& v) { row.push_back({c, false, 0, v}); };
    auto number = [&](const std::string& c, double v) { row.push_back({c, true, v, ""}); };
    auto count = [&](const char* c, int v) { row.push_back({c, true, double(v), "", true}); };
    text("result", r.name);
    text("result_dir", r.dir);
    text("reference", r.reference.name);
    number("reference_speed_mps", r.reference.speed_mps);
    text("gait", r.gait);
    number("mean_speed_mps", r.mean_speed_mps);
    number("mass_kg", r.mass_kg);
    count("cycles", r.cycles);
    count("dropped_cycles", r.dropped_cycles);
    number("cycle_duration_s", r.cycle_duration_s);
    number("angle_sd_floor_deg", o.score.angle_sd_floor_deg);
    number("moment_sd_floor_Nm_per_kg", o.score.moment_sd_floor_Nm_per_kg);
    std::vector<std::pair<const char*, const JointScores*>> groups = {
        {"angle", &r.scores.angles}, {"angle_offset_removed", &r.scores.angles_offset_removed}, {"moment", &r.scores.moments}};
    if (o.score.align) {
      groups.push_back({"aligned_angle", &r.scores.angles_aligned});
      groups.push_back({"aligned_moment", &r.scores.moments_aligned});
    }
    for (std::size_t k = 0; k < groups.size(); ++k) {
      if (k == 3) count("shift_pct", r.scores.shift_pct);
      const char* joints[] = {"hip", "knee", "ankle"};
      for (int j = 0; j < 3; ++j) number(std::string(groups[k].first) + "_" + joints[j], groups[k].second->joint[j]);
      number(std::string(groups[k].first) + "_average", groups[k].second->average);
    }
    out.push_back(row);
  }
  return out;
}

ReportOutput writeValidationReport(std::vector<ResultValidation>& rs, const ValidationOptions& o, const std::string& out,
                                   const std::vector<SkippedResult>& skipped) {
  ReportOutput ro;
  fs::create_directories(out);
  std::map<std::string, int> seen;
  for (auto& r : rs)
    if (++seen[r.name] > 1) r.name += "_" + std::to_string(seen[r.name]);
  auto path = [&](const std::string& f) { return (fs::path(out) / f).string(); };
  auto put = [&](const std::string& f, const std::string& text) {
    writeFileAtomically(path(f), text);
    ro.files.push_back(path(f));
  };

  for (const auto& r : rs) {
    validationCyclesTable(r).write(path(r.name + "_cycles.csv"), 17);
    ro.files.push_back(path(r.name + "_cycles.csv"));
    if (r.status == "fell") ro.warnings.push_back(r.name + ": the simulation fell; only cycles before the fall are scored");
    if (r.status == "interrupted" || r.status == "over_budget")
      ro.warnings.push_back(r.name + ": the simulation was stopped early (status " + r.status +
                            "); only the cycles it completed are scored");
  }

  // Plots.
  std::map<std::string, std::vector<std::string>> images;
  if (o.plots) {
#ifdef BIOLOCO_WITH_VTK
    bool ok = true;
    for (const auto& r : rs) {
      if (!ok) break;
      std::vector<CyclePanel> ang, mom, act;
      for (int j = 0; j < 3; ++j) {
        ang.push_back({std::string(kAngleTitle[j]) + " (deg)", "deg", r.angle_deg[j].mean, r.angle_deg[j].sd,
                       r.reference.angle_deg[j].mean, r.reference.angle_deg[j].sd});
        mom.push_back({std::string(kMomentTitle[j]) + " (N m/kg)", "N m/kg", r.moment_Nm_per_kg[j].mean,
                       r.moment_Nm_per_kg[j].sd, r.reference.moment_Nm_per_kg[j].mean, r.reference.moment_Nm_per_kg[j].sd});
      }
      for (const auto& a : r.activations) act.push_back({a.first + " activation", "a", a.second.mean, a.second.sd, {}, {}, 0.0, 1.0});
      try {
        struct Figure {
          const char* kind;
          const std::vector<CyclePanel>* panels;
          int columns;
        };
        for (const Figure& fig : {Figure{"angles", &ang, 3}, Figure{"moments", &mom, 3}, Figure{"activations", &act, 4}}) {
          if (fig.panels->empty()) continue;
          const std::string f = r.name + "_" + fig.kind + ".png";
          const int rows = (int(fig.panels->size()) + fig.columns - 1) / fig.columns;
          writeGaitCyclePlot(*fig.panels, fig.columns, path(f), 1500, 420 * rows);
          images[r.name].push_back(f);
          ro.files.push_back(path(f));
        }
      } catch (const std::exception& e) {
        ro.warnings.push_back(std::string("plots skipped: ") + e.what());
        ok = false;
      }
    }
#else
    ro.warnings.push_back("plots skipped: bioloco was built without VTK");
#endif
  }

  const std::vector<Table> tables = scoreTables(rs, o);
  // table.md
  std::ostringstream md;
  md << "# bioloco validate: standard scores\n\n" << describeOptions(o) << "\n";
  for (const auto& t : tables) {
    md << "\n## " << t.title << "\n\n|";
    for (const auto& h : t.header) md << " " << h << " |";
    md << "\n|";
    for (std::size_t k = 0; k < t.header.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& row : t.rows) {
      md << "|";
      for (const auto& c : row) md << " " << c << " |";
      md << "\n";
    }
  }
  md << "\n## References\n\n";
  std::map<std::string, std::string> refs;
  for (const auto& r : rs) refs[r.reference.name] = r.reference.path;
  for (const auto& [n, p] : refs) md << "- " << n << ": `" << p << "` (sources: validation/data/README.md)\n";
  if (!skipped.empty()) {
    md << "\n## Not scored\n\n| result | reason |\n|---|---|\n";
    for (const auto& k : skipped) md << "| " << k.dir << " | " << k.reason << " |\n";
  }
  put("table.md", md.str());

  // table.csv
  std::ostringstream csv;
  const auto rows = validationTableRows(rs, o);
  if (rows.empty()) {  // the header alone
    ResultValidation none;
    const auto header = validationTableRows({none}, o);
    for (std::size_t k = 0; k < header[0].size(); ++k) csv << (k ? "," : "") << header[0][k].column;
    csv << "\n";
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r == 0) {
      for (std::size_t k = 0; k < rows[r].size(); ++k) csv << (k ? "," : "") << rows[r][k].column;
      csv << "\n";
    }
    for (std::size_t k = 0; k < rows[r].size(); ++k)
      csv << (k ? "," : "") << (rows[r][k].is_count    ? std::to_string(static_cast<long long>(rows[r][k].number))
                                : rows[r][k].is_number ? full(rows[r][k].number)
                                                       : rows[r][k].text);
    csv << "\n";
  }
  put("table.csv", csv.str());

  // report.html
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>bioloco validate</title><style>"
       "body{font-family:sans-serif;max-width:1600px;margin:1em auto}table{border-collapse:collapse;margin:0.5em 0}"
       "td,th{border:1px solid #999;padding:3px 8px;text-align:right}img{max-width:100%}</style></head><body>\n"
    << "<h1>bioloco validate: standard scores</h1>\n<p>" << htmlEscape(describeOptions(o)) << "</p>\n";
  for (const auto& t : tables) {
    h << "<h2>" << htmlEscape(t.title) << "</h2>\n<table><tr>";
    for (const auto& c : t.header) h << "<th>" << htmlEscape(c) << "</th>";
    h << "</tr>\n";
    for (const auto& row : t.rows) {
      h << "<tr>";
      for (const auto& c : row) h << "<td>" << htmlEscape(c) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n";
  }
  if (!skipped.empty()) {
    h << "<h2>Not scored</h2>\n<table><tr><th>result</th><th>reason</th></tr>\n";
    for (const auto& k : skipped) h << "<tr><td>" << htmlEscape(k.dir) << "</td><td>" << htmlEscape(k.reason) << "</td></tr>\n";
    h << "</table>\n";
  }
  for (const auto& w : ro.warnings) h << "<p><b>warning:</b> " << htmlEscape(w) << "</p>\n";
  for (const auto& r : rs) {
    h << "<h2>" << htmlEscape(r.name) << "</h2>\n<p>" << htmlEscape(r.dir) << ": " << fmt(r.mean_speed_mps, "%.3f")
      << " m/s, " << r.cycles << " cycles of " << fmt(r.cycle_duration_s, "%.3f") << " s, body mass "
      << fmt(r.mass_kg, "%g") << " kg, reference " << htmlEscape(r.reference.name) << ". Red: simulation mean "
      << "(± 1 SD across cycles); dashed black and grey: human mean ± 1 SD.</p>\n";
    for (const auto& f : images[r.name])
      h << "<p><img alt=\"" << htmlEscape(f) << "\" src=\"data:image/png;base64," << base64(readFile(path(f))) << "\"></p>\n";
  }
  h << "</body></html>\n";
  put("report.html", h.str());
  return ro;
}

}  // namespace bioloco
