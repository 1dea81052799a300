#include "bioloco/core/Units.h"
#include "bioloco/export/OpenSimExport.h"

#include <cstdio>
#include <sstream>

#include "bioloco/export/GaitPoser.h"
#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

std::string OpenSimTable::toString() const {
  std::ostringstream o;
  o << name << "\nversion=1\nnRows=" << rows.size() << "\nnColumns=" << columns.size()
    << "\ninDegrees=" << (in_degrees ? "yes" : "no") << "\nendheader\n";
  for (std::size_t c = 0; c < columns.size(); ++c) o << (c ? "\t" : "") << columns[c];
  o << "\n";
  char buf[64];
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) {
      std::snprintf(buf, sizeof buf, "%.10g", r[c] == 0 ? 0.0 : r[c]);  // no "-0"
      o << (c ? "\t" : "") << buf;
    }
    o << "\n";
  }
  return o.str();
}

OpenSimTable openSimCoordinates(const GaitResult& result) {
  OpenSimTable t;
  t.name = result.model.name + "_coordinates";
  t.in_degrees = true;
  t.columns.push_back("time");
  // A quaternion root (free or ball) has no rotation coordinate: its orientation is written as OpenSim's pelvis
  // joint angles, body-fixed Z-X-Y (pelvis_tilt about z, pelvis_list about x, pelvis_rotation about y), from the
  // recorded root quaternion, in OpenSim's column order: before the root's translations (pelvis_tx, _ty, _tz).
  long q[4] = {-1, -1, -1, -1};
  std::string root;
  for (const auto& b : result.model.bodies)
    if (b.parent == "ground" && b.mobilizer != MobilizerType::Weld) {
      root = b.name;
      if (b.mobilizer == MobilizerType::Free || b.mobilizer == MobilizerType::Ball)
        for (int k = 0; k < 4; ++k) q[k] = result.findColumn(columns::rootOrientation(k));
      break;
    }
  const bool rootAngles = q[0] >= 0 && q[1] >= 0 && q[2] >= 0 && q[3] >= 0;
  // One source per output column: a coordinate column (q_deg = (φ_deg − offset_deg)/sign; translations in m), or
  // root angle k (0 tilt, 1 list, 2 rotation).
  struct Src { long column; double offset, sign; int root_angle; };
  std::vector<Src> src;
  auto addRootAngles = [&] {
    const char* names[] = {"pelvis_tilt", "pelvis_list", "pelvis_rotation"};
    for (int k = 0; k < 3; ++k) t.columns.push_back(names[k]), src.push_back({-1, 0, 1, k});
  };
  bool rootDone = !rootAngles;
  for (const auto& c : result.model.coordinates) {
    if (!rootDone && c.body == root) addRootAngles(), rootDone = true;
    const std::string col = columns::coordinate(c.name, c.rotational);
    src.push_back({long(result.table.column(col)), c.rotational ? c.offset * 180.0 / kPi : c.offset, c.sign, -1});
    t.columns.push_back(c.clinical_name.empty() ? c.name : c.clinical_name);
  }
  if (!rootDone) addRootAngles();
  for (std::size_t r = 0; r < result.table.rows(); ++r) {
    std::vector<double> row{result.table.at(r, 0)};
    SimTK::Vec3 a(0);
    if (rootAngles) {
      const SimTK::Rotation R(SimTK::Quaternion(result.table.at(r, q[0]), result.table.at(r, q[1]),
                                                result.table.at(r, q[2]), result.table.at(r, q[3])));
      a = R.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::XAxis,
                                                  SimTK::YAxis);
    }
    for (const auto& s : src)
      row.push_back(s.root_angle >= 0 ? a[s.root_angle] * 180.0 / kPi
                                      : (result.table.at(r, std::size_t(s.column)) - s.offset) / s.sign);
    t.rows.push_back(std::move(row));
  }
  return t;
}

OpenSimTable openSimMuscleStates(const GaitResult& result) {
  OpenSimTable t;
  t.name = result.model.name + "_muscle_states";
  t.columns.push_back("time");
  struct Src { std::size_t a, l, f; double lopt; };
  std::vector<Src> src;
  for (const auto& L : result.model.legs) {
    std::vector<std::string> types = L.muscles;
    if (types.empty())
      for (const auto& m : result.model.muscle_set.muscles) types.push_back(m.name);
    for (const auto& type : types) {
      const std::string n = type + L.suffix;
      double lopt = 0;
      for (const auto& m : result.model.muscle_set.muscles)
        if (m.name == type) lopt = m.optimal_fiber_length_m;
      src.push_back({result.table.column(columns::muscle(n, MuscleQuantity::Activation)),
                     result.table.column(columns::muscle(n, MuscleQuantity::NormalizedFiberLength)),
                     result.table.column(columns::muscle(n, MuscleQuantity::TendonForce)), lopt});
      for (const char* q : {"activation", "fiber_length", "normalized_fiber_length", "tendon_force"})
        t.columns.push_back("/forceset/" + n + "/" + q);
    }
  }
  for (std::size_t r = 0; r < result.table.rows(); ++r) {
    std::vector<double> row{result.table.at(r, 0)};
    for (const auto& s : src) {
      const double l = result.table.at(r, s.l);
      row.insert(row.end(), {result.table.at(r, s.a), l * s.lopt, l, result.table.at(r, s.f)});
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

OpenSimTable openSimGroundReactions(const GaitResult& result) {
  OpenSimTable t;
  t.name = result.model.name + "_ground_reactions";
  t.columns.push_back("time");
  for (const auto& L : result.model.legs) {
    const std::string leg = L.suffix.size() > 1 && L.suffix[0] == '_' ? L.suffix.substr(1) : L.suffix;
    for (const char* q : {"ground_force_v", "ground_force_p", "ground_torque_"})
      for (const char* a : {"x", "y", "z"}) t.columns.push_back(leg + "_" + q + a);
  }
  GaitPoser poser(result);  // no drawing aids: the model's own 3-D points
  for (std::size_t r = 0; r < result.table.rows(); ++r) {
    const BodyPose p = poser.poseOfRow(r);
    std::vector<double> row{p.time_s};
    for (const PoseGrf& g : p.grfs)
      row.insert(row.end(), {g.force_N[0], g.force_N[1], g.force_N[2], g.point[0], g.point[1], g.point[2], 0, 0, 0});
    t.rows.push_back(std::move(row));
  }
  return t;
}

OpenSimTable parseOpenSimStorage(const std::string& text, const std::string& source_name) {
  OpenSimTable t;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (header) {
      if (lineno == 1 && line.find('=') == std::string::npos) t.name = line;
      if (line == "inDegrees=yes") t.in_degrees = true;
      if (line == "endheader") header = false;
      continue;
    }
    if (t.columns.empty()) {
      std::istringstream f(line);
      std::string c;
      while (std::getline(f, c, '\t')) t.columns.push_back(c);
      continue;
    }
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream f(line);
    std::string cell;
    while (std::getline(f, cell, '\t')) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str()) throw InputError(source_name + ":" + std::to_string(lineno) + ": not a number '" + cell + "'");
    }
    if (row.size() != t.columns.size())
      throw InputError(source_name + ":" + std::to_string(lineno) + ": " + std::to_string(row.size()) + " cells, " +
                       std::to_string(t.columns.size()) + " columns");
    t.rows.push_back(std::move(row));
  }
  if (header) throw InputError(source_name + ": no 'endheader' line");
  return t;
}

void writeOpenSimFile(const GaitResult& result, const std::string& format, const std::string& path) {
  result.table.requireFinite();  // loadGaitResult checks files; this also covers a result built in code
  if (format == "mot") writeFileAtomically(path, openSimCoordinates(result).toString());
  else if (format == "sto") writeFileAtomically(path, openSimMuscleStates(result).toString());
  else if (format == "grf") writeFileAtomically(path, openSimGroundReactions(result).toString());
  else throw InputError("unknown OpenSim format '" + format + "' (mot, sto, grf)");
}

}  // namespace bioloco
