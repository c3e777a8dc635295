// Small scenes shared by the tests: the REF pellet (r = 2 mm, rho = 1500 kg/m^3, K1 = 0.8 N/mm)
// in head-on impacts against another pellet or each wall type.
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <dem/dem.hpp>

namespace dem::test {

constexpr double kRadius = 0.002;    // [m]
constexpr double kDensity = 1500.0;  // [kg/m^3]
constexpr double kLoad = 800.0;      // K1 [N/m]
inline double pellet_mass() { return kDensity * 4.0 / 3.0 * M_PI * kRadius * kRadius * kRadius; }

template <class T>
T must(Result<T> r) {
  if (!r.ok()) throw std::runtime_error(r.status().message);
  return std::move(r).value();
}
inline void must(const Status& s) {
  if (!s.ok()) throw std::runtime_error(s.message);
}

/// A closed box of six analytic planes, |x|, |y|, |z| <= h, normals pointing inwards.
inline void add_box_of_planes(World& w, double h, MaterialId m) {
  for (int d = 0; d < 3; ++d)
    for (int sgn : {-1, 1}) {
      Vec3 pt{}, n{};
      (d == 0 ? pt.x : d == 1 ? pt.y : pt.z) = sgn * h;
      (d == 0 ? n.x : d == 1 ? n.y : n.z) = -sgn;
      must(w.add_plane_wall({pt, n, {}, m}));
    }
}

/// The swirl tests' vessel (skin frame, quarter wedge): a 50 mm cylinder from z = -1.5 mm to a lid
/// at 100 mm on a cross-hatched plate turning at 600 rpm, all centred on the z axis; one material
/// (REF's pellet, e 0.5, mu 0.5), returned.
inline MaterialId add_swirl_vessel(World& w) {
  MaterialDef mat;
  mat.density = kDensity;
  mat.contact.k_load = kLoad;
  mat.contact.restitution = 0.5;
  mat.contact.friction = 0.5;
  const MaterialId m = must(w.add_material(mat));
  HatchedPlateDef plate;
  plate.center = {0.0, 0.0, -0.0015};
  plate.radius = 0.05;
  plate.angular_velocity = 600.0 * 2.0 * M_PI / 60.0;
  plate.material = m;
  must(w.add_hatched_plate(plate).status());
  must(w.add_cylinder_wall({{0, 0, -0.0015}, {0, 0, 1}, 0.05, 0.1, 0.0, m}).status());
  must(w.add_disk_wall({{0, 0, 0.1}, {0, 0, -1}, 0.05, 0.0, {}, m}).status());
  return m;
}

enum class Target { pair, plane, cylinder, lid, rotating_disk };
inline const char* name_of(Target t) {
  switch (t) {
    case Target::pair:
      return "pair";
    case Target::plane:
      return "plane";
    case Target::cylinder:
      return "cylinder";
    case Target::lid:
      return "lid";
    case Target::rotating_disk:
      return "rotating_disk";
  }
  return "?";
}

struct ImpactSpec {
  Target target = Target::pair;
  double restitution = 0.25;
  double steps_per_unloading_quarter = 10.0;  ///< ignored when time_step > 0
  double time_step = 0.0;
  double phase = 0.0;  ///< contact entry at this fraction of a step
  double normal_damping = 0.0;
  double speed = 1.0;  ///< approach speed [m/s]
  double friction = 0.5;
};

struct TracePoint {
  double overlap, overlap_max, normal_force, normal_speed;  // normal_speed: separation rate of the normal
};

struct ImpactResult {
  double restitution = 0;        ///< separation / approach normal speed
  double duration = 0;           ///< time with non-zero normal force, entry and zero-force interpolated [s]
  double expected_duration = 0;  ///< pi/2 sqrt(m/K1) + pi/2 sqrt(m/K2)
  double k_load = 0, k_unload = 0, m_eff = 0, time_step = 0;
  std::vector<TracePoint> trace;
  std::vector<ContactEvent> events;
  bool ended = false;
};

/// A sphere (or two) approaching the target head-on without gravity; runs until the contact ends.
inline ImpactResult normal_impact(const ImpactSpec& s) {
  ImpactResult out;
  const double m = pellet_mass();
  out.m_eff = s.target == Target::pair ? 0.5 * m : m;
  out.k_load = kLoad;
  out.k_unload = kLoad / (s.restitution * s.restitution);
  const double quarter_unload = 0.5 * M_PI * std::sqrt(out.m_eff / out.k_unload);
  const double dt = s.time_step > 0 ? s.time_step : quarter_unload / s.steps_per_unloading_quarter;
  out.time_step = dt;
  out.expected_duration = 0.5 * M_PI * std::sqrt(out.m_eff / out.k_load) + quarter_unload;

  WorldConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.time_step = dt;
  cfg.allow_coarse_time_step = true;
  cfg.domain_min = {-0.1, -0.1, -0.1};
  cfg.domain_max = {0.1, 0.1, 0.1};
  World w = must(World::create(cfg));
  MaterialDef mat;
  mat.density = kDensity;
  mat.contact.k_load = kLoad;
  mat.contact.restitution = s.restitution;
  mat.contact.normal_damping_ratio = s.normal_damping;
  mat.contact.friction = s.friction;
  const MaterialId mid = must(w.add_material(mat));

  const double v = s.speed;
  const double gap = (2.0 + s.phase) * v * dt;  // entry after 2 + phase steps
  const double r = kRadius;
  Vec3 n{0, 0, 1};  // direction of approach of the moving sphere (towards the target)
  ParticleId mover{};
  switch (s.target) {
    case Target::pair: {
      mover = must(w.add_sphere({{0, 0, -r - 0.5 * gap}, r, {0, 0, 0.5 * v}, {}, mid}));
      must(w.add_sphere({{0, 0, r + 0.5 * gap}, r, {0, 0, -0.5 * v}, {}, mid}));
      break;
    }
    case Target::plane:
      must(w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {}, mid}));
      mover = must(w.add_sphere({{0.001, 0, r + gap}, r, {0, 0, -v}, {}, mid}));
      n = {0, 0, -1};
      break;
    case Target::cylinder:
      must(w.add_cylinder_wall({{0, 0, -0.05}, {0, 0, 1}, 0.05, 0.1, 0.0, mid}));
      mover = must(w.add_sphere({{0.05 - r - gap, 0, 0.01}, r, {v, 0, 0}, {}, mid}));
      n = {1, 0, 0};
      break;
    case Target::lid:
      must(w.add_disk_wall({{0, 0, 0.05}, {0, 0, -1}, 0.05, 0.0, {}, mid}));
      mover = must(w.add_sphere({{0.01, 0, 0.05 - r - gap}, r, {0, 0, v}, {}, mid}));
      break;
    case Target::rotating_disk:
      must(w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, 0.05, 100.0, {}, mid}));
      mover = must(w.add_sphere({{0.01, 0, r + gap}, r, {0, 0, -v}, {}, mid}));
      n = {0, 0, -1};
      break;
  }
  auto approach_speed = [&]() {
    const ParticleView p = w.particles();
    const auto i = static_cast<std::size_t>(w.index_of(mover));
    const double va = p.vel_x[i] * n.x + p.vel_y[i] * n.y + p.vel_z[i] * n.z;
    if (s.target != Target::pair) return va;
    const auto j = static_cast<std::size_t>(w.index_of(ParticleId{1}));
    return va - (p.vel_x[j] * n.x + p.vel_y[j] * n.y + p.vel_z[j] * n.z);
  };
  auto overlap_now = [&]() {  // from positions
    const ParticleView p = w.particles();
    const auto i = static_cast<std::size_t>(w.index_of(mover));
    switch (s.target) {
      case Target::pair: {
        const auto j = static_cast<std::size_t>(w.index_of(ParticleId{1}));
        const double dz = p.pos_z[j] - p.pos_z[i];
        return 2 * r - std::abs(dz);
      }
      case Target::plane:
      case Target::rotating_disk:
        return r - p.pos_z[i];
      case Target::cylinder:
        return std::hypot(p.pos_x[i], p.pos_y[i]) + r - 0.05;
      case Target::lid:
        return r - (0.05 - p.pos_z[i]);
    }
    return 0.0;
  };
  const double v_in = approach_speed();
  w.add_observer({1,
                  [&](const World& world) {
                    const auto cs = world.contacts();
                    if (!cs.empty()) {
                      const ContactView& c = cs.front();
                      const double sep = -(c.relative_velocity.x * c.normal.x + c.relative_velocity.y * c.normal.y +
                                           c.relative_velocity.z * c.normal.z);
                      out.trace.push_back({c.overlap, c.overlap_max, c.normal_force, sep});
                    }
                  },
                  [&](const World&, std::span<const ContactEvent> ev) {
                    for (const auto& e : ev) {
                      out.events.push_back(e);
                      if (e.type == ContactEvent::Type::end) out.ended = true;
                    }
                  }});
  for (int k = 0; k < 200000 && !out.ended; ++k) must(w.advance_steps(1).status);
  must(w.advance_steps(1).status);
  const double v_out = approach_speed();
  out.restitution = -v_out / v_in;
  // interpolated times: entry at gap / v_in; zero force where the linear exit path crosses delta_0
  double overlap_max = 0;
  for (const auto& e : out.events)
    if (e.type == ContactEvent::Type::end) overlap_max = e.contact.overlap_max;
  const double overlap_0 = overlap_max * (1.0 - out.k_load / out.k_unload);
  const double t_entry = gap / v_in;
  const double t_zero = w.time() + (overlap_0 - overlap_now()) / v_out;
  out.duration = t_zero - t_entry;
  return out;
}

}  // namespace dem::test
