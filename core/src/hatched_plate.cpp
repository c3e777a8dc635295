#include "hatched_plate.hpp"

#include <algorithm>
#include <cmath>

namespace dem::detail {

namespace {
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
}  // namespace

HatchedPlate HatchedPlate::from(const HatchedPlateDef& d) {
  HatchedPlate p;
  const double nn = std::sqrt(d.normal.x * d.normal.x + d.normal.y * d.normal.y + d.normal.z * d.normal.z);
  const double n[3] = {d.normal.x / nn, d.normal.y / nn, d.normal.z / nn};
  // e1: the x axis projected into the plate (the y axis if the normal is close to x)
  double a[3] = {1, 0, 0};
  if (std::abs(n[0]) > 0.9) a[0] = 0, a[1] = 1;
  const double an = dot(a, n);
  double e1[3] = {a[0] - an * n[0], a[1] - an * n[1], a[2] - an * n[2]};
  const double e1n = std::sqrt(dot(e1, e1));
  for (double& v : e1) v /= e1n;
  const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
  for (int k = 0; k < 3; ++k) {
    p.n[k] = n[k];
    p.e1[k] = e1[k];
    p.e2[k] = e2[k];
  }
  p.center[0] = d.center.x;
  p.center[1] = d.center.y;
  p.center[2] = d.center.z;
  p.radius = d.radius;
  p.stud = d.stud_size;
  p.groove = d.groove_width;
  p.depth = d.groove_depth;
  p.pitch = d.stud_size + d.groove_width;
  p.phase_ = d.orientation;  // the grid angle at t = 0
  p.omega_ = d.angular_velocity;
  p.lattice = static_cast<int>(std::floor(d.radius / p.pitch)) + 1;
  p.whole_studs = d.rim == RimTreatment::whole_studs;
  return p;
}

bool HatchedPlate::stud_exists(int i, int j) const {
  if (std::abs(i) > lattice || std::abs(j) > lattice) return false;
  const double corner = whole_studs ? 0.5 * stud : 0.0;
  const double u = std::abs(i) * pitch + corner, v = std::abs(j) * pitch + corner;
  return u * u + v * v <= radius * radius;
}

std::uint32_t HatchedPlate::stud_count() const {
  std::uint32_t c = 0;
  for (int i = -lattice; i <= lattice; ++i)
    for (int j = -lattice; j <= lattice; ++j) c += stud_exists(i, j) ? 1u : 0u;
  return c;
}

double HatchedPlate::feature_height(std::uint32_t feature) const { return feature == 0 ? INFINITY : depth; }

std::int64_t HatchedPlate::feature_turned(std::uint32_t feature, int quarter_turns) const {
  // a quarter turn about z maps the plate onto itself when its normal is along z and its centre on
  // the axis (the quarter wedge checks both when the plate is added); the floor stays the floor
  // (facing +z: the frozen sides, kept in the plate's frame, then turn as lab vectors do)
  if (!(n[2] > 1.0 - 1e-12) || std::abs(center[0]) > 1e-9 || std::abs(center[1]) > 1e-9) return -1;
  if (feature == 0 || (quarter_turns & 3) == 0) return feature;
  const int side = 2 * lattice + 1;
  const int cell = static_cast<int>(feature) - 1, i = cell / side - lattice, j = cell % side - lattice;
  // the stud's centre in the plate's frame at rest, turned about z, read back on the grid
  double o[3] = {pitch * (i * e1[0] + j * e2[0]), pitch * (i * e1[1] + j * e2[1]), pitch * (i * e1[2] + j * e2[2])};
  for (int k = 0; k < (quarter_turns & 3); ++k) {
    const double x = o[0];
    o[0] = -o[1];
    o[1] = x;
  }
  const int ti = static_cast<int>(std::lround(dot(o, e1) / pitch)),
            tj = static_cast<int>(std::lround(dot(o, e2) / pitch));
  if (!stud_exists(ti, tj)) return -1;
  return feature_of(ti, tj);
}

bool HatchedPlate::near(const double x[3], double r, double margin) const {
  const HatchedPlate& p = *this;
  const double q[3] = {x[0] - p.center[0], x[1] - p.center[1], x[2] - p.center[2]};
  const double u = dot(q, p.e1), v = dot(q, p.e2), w = dot(q, p.n);
  const double reach = p.radius + r + margin;
  return w < p.depth + r + margin && u * u + v * v < reach * reach;
}

bool HatchedPlate::behind(const WallFrame& f, const double x[3], double, std::uint32_t& feature,
                          double& depth_behind) const {
  const HatchedPlate& p = *this;
  const double q[3] = {x[0] - p.center[0], x[1] - p.center[1], x[2] - p.center[2]};
  const double u0 = dot(q, p.e1), v0 = dot(q, p.e2), w = dot(q, p.n);
  const double u = f.cos_theta * u0 + f.sin_theta * v0, v = -f.sin_theta * u0 + f.cos_theta * v0;
  if (u * u + v * v <= p.radius * p.radius && w < 0.0) {  // below the groove floor
    feature = 0;
    depth_behind = -w;
    return true;
  }
  if (!(w > 0.0 && w < p.depth)) return false;
  const int i = static_cast<int>(std::lround(u / p.pitch)), j = static_cast<int>(std::lround(v / p.pitch));
  const double half = 0.5 * p.stud, du = half - std::abs(u - i * p.pitch), dv = half - std::abs(v - j * p.pitch);
  if (!(du > 0.0 && dv > 0.0) || !p.stud_exists(i, j)) return false;  // strictly inside the stud only
  feature = p.feature_of(i, j);
  depth_behind = std::min({du, dv, p.depth - w});  // to the nearest face
  return true;
}

int HatchedPlate::touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
                          int capacity, double gap) const {
  const HatchedPlate& p = *this;
  const double q[3] = {x[0] - p.center[0], x[1] - p.center[1], x[2] - p.center[2]};
  const double u0 = dot(q, p.e1), v0 = dot(q, p.e2), w = dot(q, p.n);
  // into the plate's rotated frame (rotation by -theta)
  const double u = f.cos_theta * u0 + f.sin_theta * v0, v = -f.sin_theta * u0 + f.cos_theta * v0;
  int count = 0;
  // m: outward normal of the acting surface, side: the side to keep (both in the plate frame)
  auto emit = [&](std::uint32_t feature, double overlap, const double m[3], const double side[3], bool tunnelled) {
    if (count >= capacity) return;
    FeatureTouch& t = out[count++];
    t.feature = feature;
    t.overlap = overlap;
    t.tunnelled = tunnelled;
    t.inherit = kNoFeature;
    for (int k = 0; k < 3; ++k) t.frozen[k] = side[k];
    // outward normal back to the lab: rotate by +theta, then out of the plate basis
    const double mu = f.cos_theta * m[0] - f.sin_theta * m[1], mv = f.sin_theta * m[0] + f.cos_theta * m[1];
    for (int k = 0; k < 3; ++k) t.normal[k] = 0.0 - (mu * p.e1[k] + mv * p.e2[k] + m[2] * p.n[k]);
    // contact point x + lever normal; plate surface velocity there = omega n x (c - centre)
    const double lever = r - 0.5 * overlap;
    const double c[3] = {q[0] + lever * t.normal[0], q[1] + lever * t.normal[1], q[2] + lever * t.normal[2]};
    const double o[3] = {p.omega_ * p.n[0], p.omega_ * p.n[1], p.omega_ * p.n[2]};
    t.velocity[0] = o[1] * c[2] - o[2] * c[1];
    t.velocity[1] = o[2] * c[0] - o[0] * c[2];
    t.velocity[2] = o[0] * c[1] - o[1] * c[0];
  };
  // the groove floor (a plane: its inside is below) out to the rim, and a rim's width beyond it: a
  // centre within r past the rim rests on the rim's edge (taken as the floor's plane). Without it a
  // pellet pressed into the plate-wall corner until its centre passed the rim (soft REF contacts,
  // a stud face pushing it out) slid down past the plate and was lost.
  const double reach = p.radius + r;
  const bool over_disk = u * u + v * v <= reach * reach;
  if (over_disk && r - w > -gap) {
    const double up[3] = {0.0, 0.0, 1.0};
    emit(0u, r - w, up, up, w < 0.0);
  }
  if (w - r - gap >= p.depth) return count;
  const double half = 0.5 * p.stud;
  const double rg = r + gap;
  const int i_lo = static_cast<int>(std::ceil((u - rg - half) / p.pitch));
  const int i_hi = static_cast<int>(std::floor((u + rg + half) / p.pitch));
  const int j_lo = static_cast<int>(std::ceil((v - rg - half) / p.pitch));
  const int j_hi = static_cast<int>(std::floor((v + rg + half) / p.pitch));
  for (int i = i_lo; i <= i_hi; ++i)
    for (int j = j_lo; j <= j_hi; ++j) {
      if (!p.stud_exists(i, j)) continue;
      const double lo[3] = {i * p.pitch - half, j * p.pitch - half, 0.0};
      const double hi[3] = {i * p.pitch + half, j * p.pitch + half, p.depth};
      const double s[3] = {u, v, w};
      double d[3];
      for (int k = 0; k < 3; ++k) d[k] = s[k] - std::clamp(s[k], lo[k], hi[k]);
      const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const std::uint32_t feature = p.feature_of(i, j);
      double m[3];
      const bool known = frozen.of(feature, m);
      if (d2 > 0.0) {  // centre outside the stud: the closest point decides; a new contact freezes it
        const double dist = std::sqrt(d2);
        if (r - dist <= -gap) continue;
        const double closest[3] = {d[0] / dist, d[1] / dist, d[2] / dist};
        emit(feature, r - dist, closest, known ? m : closest, false);
        continue;
      }
      // centre inside the stud: the frozen side's plane through the support point
      if (!known) m[0] = 0.0, m[1] = 0.0, m[2] = 1.0;  // (cannot happen below ~r/dt impact speed)
      double depth_along = 0.0, mid = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double support = m[k] > 0.0 ? hi[k] : lo[k];
        depth_along += m[k] * (s[k] - support);
        mid += m[k] * (s[k] - 0.5 * (lo[k] + hi[k]));
      }
      emit(feature, r - depth_along, m, m, mid < 0.0);
    }
  return count;
}

}  // namespace dem::detail
