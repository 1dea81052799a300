#include "bioloco/export/VtpSeriesExport.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "bioloco/io/AtomicFile.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}
}  // namespace

std::string vtpOfPose(const BodyPose& p) {
  std::vector<SimTK::Vec3> pts;
  std::vector<double> pa, pf, pl;
  auto add = [&](const SimTK::Vec3& x, double a, double f, double l) {
    pts.push_back(x), pa.push_back(a), pf.push_back(f), pl.push_back(l);
    return int(pts.size()) - 1;
  };
  std::vector<std::vector<int>> lines;
  for (const auto& s : p.segments) {
    std::vector<int> ids;
    for (const auto& x : s.points) ids.push_back(add(x, 0, 0, 0));
    lines.push_back(ids);
  }
  std::vector<int> verts;
  for (const auto& c : p.contacts) verts.push_back(add(c.position, 0, 0, 0));
  for (const auto& m : p.mtus) {
    const int a = add(m.origin, m.activation, m.force_N, m.fiber_length_norm);
    const int b = add(m.insertion, m.activation, m.force_N, m.fiber_length_norm);
    lines.push_back({a, b});
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
    << "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" << num(p.time_s)
    << "</DataArray></FieldData>\n"
    << "<Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfVerts=\"" << verts.size() << "\" NumberOfLines=\""
    << lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  auto scalars = [&](const char* name, const std::vector<double>& v) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">";
    for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << num(v[i]);
    o << "</DataArray>\n";
  };
  o << "<PointData Scalars=\"activation\">\n";
  scalars("activation", pa);
  scalars("force_N", pf);
  scalars("fiber_length_norm", pl);
  o << "</PointData>\n<CellData Scalars=\"kind\">\n";
  // Cell order in VTK PolyData: Verts, then Lines.
  std::vector<double> kind, ca, cf;
  for (std::size_t i = 0; i < verts.size(); ++i) kind.push_back(0), ca.push_back(0), cf.push_back(0);
  for (std::size_t i = 0; i < p.segments.size(); ++i) kind.push_back(1), ca.push_back(0), cf.push_back(0);
  for (const auto& m : p.mtus) kind.push_back(2), ca.push_back(m.activation), cf.push_back(m.force_N);
  scalars("kind", kind);
  scalars("activation", ca);
  scalars("force_N", cf);
  o << "</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">";
  for (std::size_t i = 0; i < pts.size(); ++i) o << (i ? " " : "") << num(pts[i][0]) << " " << num(pts[i][1]) << " " << num(pts[i][2]);
  o << "</DataArray>\n</Points>\n";
  auto cells = [&](const char* tag, const std::vector<std::vector<int>>& c) {
    o << "<" << tag << ">\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">";
    bool first = true;
    for (const auto& cell : c)
      for (int id : cell) o << (first ? "" : " ") << id, first = false;
    o << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">";
    long off = 0;
    for (std::size_t i = 0; i < c.size(); ++i) o << (i ? " " : "") << (off += long(c[i].size()));
    o << "</DataArray>\n</" << tag << ">\n";
  };
  std::vector<std::vector<int>> vcells;
  for (int v : verts) vcells.push_back({v});
  cells("Verts", vcells);
  cells("Lines", lines);
  o << "</Piece>\n</PolyData>\n</VTKFile>\n";
  return o.str();
}

int writeVtpSeries(const GaitResult& result, const std::string& pvd_path, int stride) {
  namespace fs = std::filesystem;
  if (stride < 1) throw InputError("vtp stride must be >= 1");
  result.table.requireFinite();  // loadGaitResult checks files; this also covers a result built in code
  fs::path pvd(pvd_path);
  if (pvd.extension() != ".pvd") pvd += ".pvd";
  const fs::path dir = pvd.parent_path() / (pvd.stem().string() + "_frames");
  // The frames go to a staging folder first, which then replaces the frame folder; the .pvd that lists them is
  // written last. A failure on the way removes what this call wrote, so no half-written set is left.
  const fs::path staging = temporaryPathFor(dir.string());
  bool replaced = false;  // the old frame folder is gone and the new one is in its place
  try {
    GaitPoser poser(result);
    fs::remove_all(staging);
    fs::create_directories(staging);
    std::ostringstream c;
    c << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n<Collection>\n";
    int n = 0;
    for (std::size_t r = 0; r < result.table.rows(); r += std::size_t(stride), ++n) {
      const BodyPose p = poser.poseOfRow(r);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.vtp", n);
      writeFileAtomically((staging / name).string(), vtpOfPose(p));
      c << "  <DataSet timestep=\"" << num(p.time_s) << "\" group=\"\" part=\"0\" file=\"" << dir.filename().string()
        << "/" << name << "\"/>\n";
    }
    c << "</Collection>\n</VTKFile>\n";
    fs::remove_all(dir);
    replaced = true;
    fs::rename(staging, dir);
    writeFileAtomically(pvd.string(), c.str());
    return n;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    if (replaced) {  // the old set is already gone: leave none rather than frames without their .pvd
      fs::remove_all(dir, ec);
      fs::remove(pvd, ec);
    }
    throw;
  }
}

}  // namespace bioloco
