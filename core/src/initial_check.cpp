// The check of new spheres, once before their first step: a sphere placed behind a wall or
// outside the cylinder would be shot out by the wall's full overlap, and two spheres at the same
// centre have no contact normal. Runs over the candidate lists the rebuild just made (pairs
// within r_a + r_b + skin, analytic walls within the skin, particles near feature walls), so
// its cost is one pass over those lists per batch of additions, never a step's.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "world_impl.hpp"

namespace dem {

namespace {
/// One problem of one new sphere; sorted by (id, partner kind, partner) for a fixed report.
struct Problem {
  std::uint32_t id;
  int order;  ///< 0: a wall, 1: a particle
  std::uint32_t partner;
  std::string text;
  bool operator<(const Problem& o) const {
    return id != o.id ? id < o.id : order != o.order ? order < o.order : partner < o.partner;
  }
};

const char* analytic_kind(double kind) {
  if (kind == kernels::kWallPlane) return "plane";
  if (kind == kernels::kWallCylinder) return "cylinder";
  return "disk";
}

/// `mask`: a quarter wedge's image is named by its particle's id (and where the image is)
std::string at(const detail::ParticleStore& p, std::size_t i, std::uint32_t mask = ~std::uint32_t{0}) {
  std::ostringstream m;
  m << "particle id " << (p.id[i] & mask) << (p.id[i] & ~mask ? " (its quarter-turn image)" : "") << " at ("
    << p.pos_x[i] << ", " << p.pos_y[i] << ", " << p.pos_z[i] << ") m";
  return m.str();
}
}  // namespace

Status World::Impl::check_new_particles() {
  const detail::ParticleStore& p = store;
  const std::size_t n = p.size();
  std::vector<char> fresh(n, 0);
  for (std::uint32_t id : unchecked_particles)
    if (id < index_of_id.size() && index_of_id[id] >= 0) fresh[static_cast<std::size_t>(index_of_id[id])] = 1;
  for (std::size_t g = 0; g < image_count; ++g) fresh[real_count() + g] = fresh[image_source[g]];  // a quarter wedge's
  const double f = config.max_initial_overlap_fraction;
  std::vector<Problem> problems;
  auto fraction = [](double overlap, double radius) {
    std::ostringstream m;
    m << overlap << " m = " << overlap / radius;
    return m.str();
  };
  auto limit = [&] {
    std::ostringstream m;
    m << " (allowed up to config.max_initial_overlap_fraction = " << f << ")";
    return m.str();
  };
  // 1. pairs: every touching pair is a candidate (r_a + r_b + skin)
  for (std::size_t s = 0; s < pair_slots.size(); ++s) {
    const std::uint32_t a = pair_slots.a[s], b = pair_slots.b[s];
    if (!fresh[a] && !fresh[b]) continue;
    const double dx = p.pos_x[b] - p.pos_x[a], dy = p.pos_y[b] - p.pos_y[a], dz = p.pos_z[b] - p.pos_z[a];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double r_small = std::min(p.radius[a], p.radius[b]), overlap = p.radius[a] + p.radius[b] - d;
    if (d > 0.0 && !(overlap > f * r_small)) continue;
    const std::uint32_t named = fresh[a] ? a : b, other = named == a ? b : a;             // a new one first
    const std::uint32_t mask = config.quarter_wedge ? kSourceIdMask : ~std::uint32_t{0};  // an image: its particle
    std::string text = at(p, named, mask) + (d == 0.0 ? " has the same centre as " : " overlaps ") + at(p, other, mask);
    if (d > 0.0) text += " by " + fraction(overlap, r_small) + " of the smaller radius" + limit();
    problems.push_back({p.id[named] & mask, 1, p.id[other] & mask, std::move(text)});
  }
  // 2. analytic walls, as the wall pass sees them (no margin)
  for (std::size_t w = 0; w + 1 < wall_slot_start.size(); ++w) {
    const kernels::WallGeometry& g = walls_now[w];
    for (std::size_t s = wall_slot_start[w]; s < wall_slot_start[w + 1]; ++s) {
      const std::uint32_t i = wall_slots.a[s];
      if (!fresh[i]) continue;
      const double r = p.radius[i];
      const double rx = p.pos_x[i] - g.point[0], ry = p.pos_y[i] - g.point[1], rz = p.pos_z[i] - g.point[2];
      const double along = rx * g.axis[0] + ry * g.axis[1] + rz * g.axis[2];
      const double qx = rx - along * g.axis[0], qy = ry - along * g.axis[1], qz = rz - along * g.axis[2];
      const double q = std::sqrt(qx * qx + qy * qy + qz * qz);
      double behind = 0.0, overlap = 0.0;  // behind > 0: the centre is on the wall's far side
      if (g.kind == kernels::kWallCylinder) {
        if (!(along >= 0.0 && along <= g.height && q > 0.0)) continue;
        behind = q - g.radius;
        overlap = q + r - g.radius;
      } else {
        if (g.kind == kernels::kWallDisk && !(q <= g.radius)) continue;
        behind = -along;
        overlap = r - along;
      }
      std::ostringstream m;
      m << at(p, i);
      if (behind > 0.0) {
        m << " has its centre " << (g.kind == kernels::kWallCylinder ? "outside" : "behind") << " wall " << w << " ("
          << analytic_kind(g.kind);
        if (g.kind != kernels::kWallPlane) m << " of radius " << g.radius << " m";
        m << ") by " << behind << " m";
      } else if (overlap > f * r) {
        m << " overlaps wall " << w << " (" << analytic_kind(g.kind) << ") by " << fraction(overlap, r)
          << " of its radius" << limit();
      } else {
        continue;
      }
      problems.push_back({p.id[i], 0, static_cast<std::uint32_t>(w), m.str()});
    }
  }
  // 3. feature walls (plates, meshes): a centre inside the solid, then each touching feature
  struct NoSide final : detail::FrozenSide {
    bool of(std::uint32_t, double*) const override { return false; }
  } no_side;
  const double t = static_cast<double>(step) * dt;
  for (const FeatureCandidate& c : feature_candidates) {
    if (!fresh[c.particle]) continue;
    const detail::FeatureWall& fw = *feature_walls[static_cast<std::size_t>(feature_wall_of[c.wall])];
    const detail::WallFrame frame = fw.frame(t);
    const std::uint32_t i = c.particle;
    const double x[3] = {p.pos_x[i], p.pos_y[i], p.pos_z[i]}, r = p.radius[i];
    std::uint32_t feature = 0;
    double depth = 0.0;
    std::ostringstream m;
    m << at(p, i);
    if (fw.behind(frame, x, r, feature, depth)) {
      m << " has its centre behind wall " << c.wall << " (" << fw.kind_name() << ", feature " << feature << ") by "
        << depth << " m";
      problems.push_back({p.id[i], 0, c.wall, m.str()});
      continue;
    }
    detail::FeatureTouch touches[16];
    const int nt = fw.touches(frame, x, r, no_side, touches, 16);
    double deepest = 0.0;
    for (int k = 0; k < nt; ++k)
      if (touches[k].overlap > deepest) deepest = touches[k].overlap, feature = touches[k].feature;
    if (!(deepest > f * r)) continue;
    m << " overlaps wall " << c.wall << " (" << fw.kind_name() << ", feature " << feature << ") by "
      << fraction(deepest, r) << " of its radius" << limit();
    problems.push_back({p.id[i], 0, c.wall, m.str()});
  }
  // the check's own touch searches are not the dynamics': their left-out touches are not reported
  dropped_touches_seen.resize(feature_walls.size(), 0);
  for (std::size_t k = 0; k < feature_walls.size(); ++k) dropped_touches_seen[k] = feature_walls[k]->dropped_touches();
  if (problems.empty()) {
    unchecked_particles.clear();
    return Status::success();
  }
  std::sort(problems.begin(), problems.end());
  constexpr std::size_t kNamed = 5;  // the first few in full; the count of all
  std::string list;
  for (std::size_t k = 0; k < problems.size() && k < kNamed; ++k) list += (k ? "; " : "") + problems[k].text;
  const std::string count = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems");
  if (config.allow_initial_overlaps) {
    const std::string text = "new spheres accepted by config.allow_initial_overlaps with " + count +
                             " (a centre behind a wall is pushed out by the wall's full overlap): " + list +
                             (problems.size() > kNamed ? "; ..." : "");
    warnings.push_back(text);
    if (config.log) config.log(LogLevel::warning, text);
    unchecked_particles.clear();
    return Status::success();
  }
  return Status::error(StatusCode::invalid_parameter,
                       "parameter 'sphere.position': " + list + (problems.size() > kNamed ? "; ..." : "") + " (" +
                           count + " among the new spheres; set config.allow_initial_overlaps to run them anyway)");
}

}  // namespace dem
