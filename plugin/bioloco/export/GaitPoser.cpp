#include "bioloco/core/Units.h"
#include "bioloco/export/GaitPoser.h"

#include <algorithm>
#include <cmath>

#include "bioloco/export/MuscleAnchors.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
long optionalColumn(const CsvTable& t, const std::string& name) {
  const auto& c = t.columns();
  const auto it = std::find(c.begin(), c.end(), name);
  return it == c.end() ? -1 : long(it - c.begin());
}
SimTK::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

GaitPoser::GaitPoser(const GaitResult& result, PoserOptions options) : result_(result), options_(options) {
  model_ = std::make_unique<MusculoskeletalModel>(result.model);
  state_ = model_->defaultState();
  const CsvTable& t = result.table;
  for (const auto& n : model_->getCoordinateNames()) {
    const bool rot = model_->isRotational(n);
    const std::string col = n + (rot ? "_deg" : "_m");
    const long c = optionalColumn(t, col);
    if (c < 0) throw InputError(result.dir + "/timeseries.csv: no column '" + col + "' for model coordinate '" + n + "'");
    coords_.push_back({n, std::size_t(c), rot ? kRadPerDeg : 1.0});
  }
  const auto& d = result.model;
  leg_bodies_.resize(d.legs.size());
  for (std::size_t k = 0; k < d.legs.size(); ++k) {
    const auto& L = d.legs[k];
    const char* joints[] = {"hip", "knee", "ankle"};
    const LegSegment segs[] = {LegSegment::Thigh, LegSegment::Shank, LegSegment::Foot};
    for (int j = 0; j < 3; ++j) {
      const auto it = L.joints.find(joints[j]);
      if (it == L.joints.end()) continue;
      const auto* cd = d.findCoordinate(it->second);
      if (!cd) continue;
      leg_bodies_[k][int(segs[j])] = cd->body;
      body_leg_[cd->body] = int(k);
      if (segs[j] == LegSegment::Thigh) {
        const auto* b = d.findBody(cd->body);
        if (b) leg_bodies_[k][int(LegSegment::Pelvis)] = b->parent;
      }
    }
    grf_columns_.push_back({optionalColumn(t, "grf" + L.suffix + "_x_N"), optionalColumn(t, "grf" + L.suffix + "_y_N")});
    for (const auto& m : model_->getMuscles()) {
      const std::string& name = m.getParameters().name;
      if (name.size() <= L.suffix.size() || name.compare(name.size() - L.suffix.size(), L.suffix.size(), L.suffix))
        continue;
      const MuscleAnchor* a = findMuscleAnchor(name.substr(0, name.size() - L.suffix.size()));
      if (!a) continue;
      mtus_.push_back({name, int(k), a, optionalColumn(t, name + "_a"), optionalColumn(t, name + "_F_N"),
                       optionalColumn(t, name + "_lCE_norm")});
    }
  }
  com_x_ = optionalColumn(t, "com_x_m");
  com_y_ = optionalColumn(t, "com_y_m");
}

GaitPoser::~GaitPoser() = default;

double GaitPoser::legZ(int leg) const {
  if (leg < 0 || options_.leg_separation_m == 0) return 0.0;
  return (leg == 0 ? 0.5 : -0.5) * options_.leg_separation_m;
}

BodyPose GaitPoser::poseAt(double t) {
  std::vector<double> row(result_.table.columns().size());
  for (std::size_t c = 0; c < row.size(); ++c) row[c] = result_.valueAt(c, t);
  return pose(row, t);
}

BodyPose GaitPoser::poseOfRow(std::size_t r) {
  std::vector<double> row(result_.table.columns().size());
  for (std::size_t c = 0; c < row.size(); ++c) row[c] = result_.table.at(r, c);
  return pose(row, row[0]);
}

BodyPose GaitPoser::pose(const std::vector<double>& row, double t) {
  const auto& matter = model_->getMatter();
  for (const auto& c : coords_) model_->getCoordinate(c.name).setAngle(matter, state_, row[c.column] * c.scale);
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  const auto& d = result_.model;
  BodyPose p;
  p.time_s = t;
  auto inGround = [&](const std::string& body, const SimTK::Vec3& p_B) {
    SimTK::Vec3 g = model_->getBody(body).getBodyTransform(state_) * p_B;
    const auto it = body_leg_.find(body);
    g[2] += legZ(it == body_leg_.end() ? -1 : it->second);
    return g;
  };
  for (const auto& b : d.bodies) {
    PoseSegment s;
    s.body = b.name;
    const auto it = body_leg_.find(b.name);
    s.leg = it == body_leg_.end() ? -1 : it->second;
    std::vector<SimTK::Vec3> local;
    for (const auto& cp : d.contact_points)
      if (cp.body == b.name) local.push_back(vec(cp.position_m));
    if (!local.empty()) {
      local.push_back({0, 0, 0});
      std::sort(local.begin(), local.end(), [](const SimTK::Vec3& a, const SimTK::Vec3& c) { return a[0] < c[0]; });
    } else {
      SimTK::Vec3 distal(0);
      for (const auto& c : d.bodies)
        if (c.parent == b.name && vec(c.parent_frame.position_m).norm() > distal.norm())
          distal = vec(c.parent_frame.position_m);
      if (distal.norm() < 0.01) distal = 2.0 * vec(b.com_m);
      local = {SimTK::Vec3(0), distal};
    }
    for (const auto& q : local) s.points.push_back(inGround(b.name, q));
    p.segments.push_back(std::move(s));
    if (b.parent != "ground") p.joints.push_back({b.name, p.segments.back().leg, inGround(b.name, SimTK::Vec3(0))});
    else p.pelvis = inGround(b.name, SimTK::Vec3(0));
  }
  for (const auto& cp : d.contact_points) {
    const auto it = body_leg_.find(cp.body);
    p.contacts.push_back({cp.name, it == body_leg_.end() ? -1 : it->second, inGround(cp.body, vec(cp.position_m))});
  }
  for (const auto& m : mtus_) {
    const MuscleAnchor* a = m.anchor;
    const auto& bodies = leg_bodies_[m.leg];
    const auto ob = bodies.find(int(a->origin_segment)), ib = bodies.find(int(a->insertion_segment));
    if (ob == bodies.end() || ib == bodies.end()) continue;
    PoseMtu u;
    u.name = m.name;
    u.leg = m.leg;
    // The origin may lie on the trunk (no leg z): both ends get the leg's z, so the line stays in the leg plane.
    u.origin = model_->getBody(ob->second).getBodyTransform(state_) * SimTK::Vec3(a->origin_m[0], a->origin_m[1], 0);
    u.insertion = model_->getBody(ib->second).getBodyTransform(state_) * SimTK::Vec3(a->insertion_m[0], a->insertion_m[1], 0);
    const double z = legZ(m.leg) + options_.mtu_z_offset_m;
    u.origin[2] += z;
    u.insertion[2] += z;
    u.activation = m.a >= 0 ? row[m.a] : 0.0;
    u.force_N = m.f >= 0 ? row[m.f] : 0.0;
    u.fiber_length_norm = m.l >= 0 ? row[m.l] : 0.0;
    p.mtus.push_back(u);
  }
  const double ground = d.contact ? d.contact->ground_height_m : 0.0;
  for (std::size_t k = 0; k < d.legs.size(); ++k) {
    PoseGrf g;
    g.leg = int(k);
    const auto& [cx, cy] = grf_columns_[k];
    g.force_N = SimTK::Vec3(cx >= 0 ? row[cx] : 0.0, cy >= 0 ? row[cy] : 0.0, 0.0);
    SimTK::Vec3 sum(0), all(0);
    int n = 0, na = 0;
    for (const auto& c : p.contacts) {
      if (c.leg != int(k)) continue;
      all += c.position, ++na;
      if (c.position[1] <= ground + 0.01) sum += c.position, ++n;
    }
    if (n) g.point = sum / n;
    else if (na) g.point = all / na;
    p.grfs.push_back(g);
  }
  if (com_x_ >= 0 && com_y_ >= 0) p.com = SimTK::Vec3(row[com_x_], row[com_y_], 0);
  else p.com = model_->getCenterOfMass(state_);
  return p;
}

}  // namespace bioloco
