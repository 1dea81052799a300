#include "bioloco/core/Units.h"
#include "bioloco/export/GaitPoser.h"

#include <algorithm>
#include <cmath>

#include "bioloco/export/MuscleAnchors.h"
#include "bioloco/io/InputError.h"

namespace bioloco {

namespace {
SimTK::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

GaitPoser::GaitPoser(const GaitResult& result, PoserOptions options) : result_(result), options_(options) {
  model_ = std::make_unique<MusculoskeletalModel>(result.model);
  state_ = model_->defaultState();
  for (const auto& n : model_->getCoordinateNames()) {
    const bool rot = model_->isRotational(n);
    const std::string col = columns::coordinate(n, rot);
    const long c = result.findColumn(col);
    if (c < 0)
      throw InputError(resultTimeSeriesPath(result.dir) + ": no column '" + col + "' for model coordinate '" + n + "'");
    coords_.push_back({n, std::size_t(c), rot ? kRadPerDeg : 1.0});
  }
  // A quaternion root (free or ball) is posed from the recorded root orientation (its rotation has no
  // coordinate); the translations of a free root are coordinates (pelvis_tx ...) or, without them, the root position.
  for (const auto& b : result.model.bodies)
    if (b.parent == "ground" && b.mobilizer != MobilizerType::Weld) {
      if (b.mobilizer == MobilizerType::Free || b.mobilizer == MobilizerType::Ball) {
        for (int k = 0; k < 4; ++k) root_q_[k] = result.findColumn(columns::rootOrientation(k));
        for (int k = 0; k < 3; ++k) root_p_[k] = result.findColumn(columns::rootPosition(static_cast<GroundAxis>(k)));
        quaternion_root_ = true;
      }
      break;
    }
  const auto& d = result.model;
  leg_bodies_.resize(d.legs.size());
  hip_.assign(d.legs.size(), SimTK::Vec3(0));
  segment_length_.assign(d.legs.size(), {0, 0, 0, 0});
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
        if (b) hip_[k] = vec(b->parent_frame.position_m);
      }
    }
    std::array<long, 3> grf{};
    for (const GroundAxis a : kGroundAxes) grf[int(a)] = result.findColumn(columns::grf(L.suffix, a));
    grf_columns_.push_back(grf);
    for (const auto& m : model_->getMuscles()) {
      const std::string& name = m.getParameters().name;
      if (name.size() <= L.suffix.size() || name.compare(name.size() - L.suffix.size(), L.suffix.size(), L.suffix))
        continue;
      const MuscleAnchor* a = findMuscleAnchor(name.substr(0, name.size() - L.suffix.size()));
      if (!a) continue;
      mtus_.push_back({name, int(k), a, result.findColumn(columns::muscle(name, MuscleQuantity::Activation)),
                       result.findColumn(columns::muscle(name, MuscleQuantity::TendonForce)),
                       result.findColumn(columns::muscle(name, MuscleQuantity::NormalizedFiberLength))});
    }
  }
  // Thigh and shank lengths: proximal joint to the next segment's joint.
  for (std::size_t k = 0; k < d.legs.size(); ++k)
    for (const LegSegment s : {LegSegment::Thigh, LegSegment::Shank}) {
      const auto a = leg_bodies_[k].find(int(s)), b = leg_bodies_[k].find(int(s) + 1);
      if (a == leg_bodies_[k].end() || b == leg_bodies_[k].end()) continue;
      const auto *pa = d.findBody(a->second), *pb = d.findBody(b->second);
      if (pa && pb && pb->parent == pa->name)
        segment_length_[k][int(s)] = (vec(pb->parent_frame.position_m) - vec(pa->child_frame.position_m)).norm();
    }
  shapes_ = segmentShapes(d);
  for (const auto& b : d.bodies) {
    int side = -1;
    for (std::size_t k = 0; k < d.legs.size() && side < 0; ++k) {
      const std::string& sfx = d.legs[k].suffix;
      if (!sfx.empty() && b.name.size() > sfx.size() && b.name.compare(b.name.size() - sfx.size(), sfx.size(), sfx) == 0)
        side = int(k);
    }
    const auto it = body_leg_.find(b.name);
    if (side < 0 && it != body_leg_.end()) side = it->second;
    body_side_.push_back(side);
  }
  for (const GroundAxis a : kGroundAxes) com_columns_[int(a)] = result.findColumn(columns::comPosition(a));
  // Legs in one plane (a planar model): both hips at the same z in the default pose.
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  std::vector<double> hip_z;
  for (const auto& bodies : leg_bodies_) {
    const auto it = bodies.find(int(LegSegment::Thigh));
    if (it != bodies.end()) hip_z.push_back(model_->getBody(it->second).getBodyOriginLocation(state_)[2]);
  }
  separate_legs_ = hip_z.size() >= 2;
  for (double z : hip_z)
    if (std::abs(z - hip_z.front()) > 1e-9) separate_legs_ = false;
}

GaitPoser::~GaitPoser() = default;

double GaitPoser::legZ(int leg) const {
  if (leg < 0 || options_.leg_separation_m == 0 || !separate_legs_) return 0.0;
  return (leg == 0 ? 0.5 : -0.5) * options_.leg_separation_m;
}

SimTK::Vec3 GaitPoser::anchorPoint(LegSegment segment, int leg, const double xy[2]) const {
  if (leg < 0 || leg >= int(hip_.size())) return SimTK::Vec3(xy[0], xy[1], 0);
  if (segment == LegSegment::Pelvis) return hip_[leg] + SimTK::Vec3(xy[0], xy[1], 0);
  const double L = segment_length_[leg][int(segment)];
  const double scale = segment != LegSegment::Foot && L > 0 ? L / kAnchorSegmentLength_m : 1.0;
  return SimTK::Vec3(xy[0], xy[1] * scale, 0);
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
  if (quaternion_root_ && root_q_[0] >= 0) {
    const SimTK::MobilizedBody& root = model_->getRootBody();
    root.setQToFitRotation(state_, SimTK::Rotation(SimTK::Quaternion(row[root_q_[0]], row[root_q_[1]],
                                                                      row[root_q_[2]], row[root_q_[3]])));
    if (root_p_[0] >= 0)
      root.setQToFitTranslation(state_, SimTK::Vec3(row[root_p_[0]], row[root_p_[1]], row[root_p_[2]]));
  }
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
  for (std::size_t bi = 0; bi < d.bodies.size(); ++bi) {
    const auto& b = d.bodies[bi];
    PoseSegment s;
    s.body = b.name;
    const auto it = body_leg_.find(b.name);
    s.leg = it == body_leg_.end() ? -1 : it->second;
    s.side = body_side_[bi];
    s.root = b.parent == "ground";
    const SimTK::Vec3 j0 = vec(b.child_frame.position_m);   // the proximal joint on the body
    std::vector<SimTK::Vec3> local;
    for (const auto& cp : d.contact_points)
      if (cp.body == b.name) local.push_back(vec(cp.position_m));
    for (const auto& c : d.bodies) s.has_children = s.has_children || c.parent == b.name;
    if (!local.empty()) {
      local.push_back(j0);
      std::sort(local.begin(), local.end(), [](const SimTK::Vec3& a, const SimTK::Vec3& c) { return a[0] < c[0]; });
    } else {
      SimTK::Vec3 distal = j0;
      for (const auto& c : d.bodies)
        if (c.parent == b.name && (vec(c.parent_frame.position_m) - j0).norm() > (distal - j0).norm())
          distal = vec(c.parent_frame.position_m);
      if ((distal - j0).norm() < 0.01) distal = 2.0 * vec(b.com_m);
      local = {j0, distal};
    }
    for (const auto& q : local) s.points.push_back(inGround(b.name, q));
    s.shape = shapes_[bi];
    SimTK::Transform X_GS = model_->getBody(b.name).getBodyTransform(state_) * shapes_[bi].frame;
    X_GS.updP()[2] += legZ(s.leg);
    s.shape.frame = X_GS;
    p.segments.push_back(std::move(s));
    if (b.parent != "ground") p.joints.push_back({b.name, p.segments.back().leg, inGround(b.name, j0)});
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
    // Anchors lie in their leg's plane: on the pelvis (the trunk) from the hip, on leg segments at their z;
    // both ends then get the drawing aid's leg z, so the line stays with its leg.
    u.origin = model_->getBody(ob->second).getBodyTransform(state_) * anchorPoint(a->origin_segment, m.leg, a->origin_m);
    u.insertion =
        model_->getBody(ib->second).getBodyTransform(state_) * anchorPoint(a->insertion_segment, m.leg, a->insertion_m);
    const double z = legZ(m.leg) + (separate_legs_ ? options_.mtu_z_offset_m : 0.0);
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
    for (int a = 0; a < 3; ++a) g.force_N[a] = grf_columns_[k][a] >= 0 ? row[grf_columns_[k][a]] : 0.0;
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
  const auto& [cx, cy, cz] = com_columns_;
  if (cx >= 0 && cy >= 0) {
    // A record without com_z_m (written before it existed): the mass centre's z from the pose.
    p.com = SimTK::Vec3(row[cx], row[cy], cz >= 0 ? row[cz] : model_->getCenterOfMass(state_)[2]);
  } else {
    p.com = model_->getCenterOfMass(state_);
  }
  return p;
}

}  // namespace bioloco
