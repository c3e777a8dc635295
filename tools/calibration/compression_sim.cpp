#include "compression_sim.hpp"

#include <cmath>
#include <cstdlib>

namespace calibration {
namespace {

dem::WorldConfig quiet_world(double radius) {
  dem::WorldConfig wc;
  wc.gravity = {0, 0, 0};
  wc.domain_min = {-20 * radius, -20 * radius, -20 * radius};
  wc.domain_max = {20 * radius, 20 * radius, 20 * radius};
  wc.thread_count = 1;
  return wc;
}

}  // namespace

dem::Result<SimulatedCompression> simulate_compression(double diameter, double density, const dem::ContactLaw& wall_law,
                                                       const std::vector<double>& turning, double speed,
                                                       double record_every) {
  if (!(diameter > 0) || !(speed > 0) || !(record_every > 0) || turning.empty())
    return dem::Status::error(
        dem::StatusCode::invalid_parameter,
        "simulate_compression: diameter, speed and record_every must be > 0 and turning non-empty");
  const double r = 0.5 * diameter;
  // gravity on: between engagements the pellet rests on the lower platen, as in the test (its
  // weight, ~5e-5 N for 2 mm, is below the force noise)
  dem::WorldConfig wc = quiet_world(r);
  wc.gravity = {0, 0, -9.81};
  auto world = dem::World::create(wc);
  if (!world) return world.status();
  dem::World& w = *world;
  dem::MaterialDef pellet;
  pellet.density = density;
  pellet.contact = wall_law;
  auto mp = w.add_material(pellet);
  auto mw = w.add_material(pellet);
  if (!mp || !mw) return !mp ? mp.status() : mw.status();
  if (dem::Status s = w.set_contact_law(*mp, *mw, wall_law); !s.ok()) return s;
  auto bottom = w.add_plane_wall({{0, 0, 0}, {0, 0, 1}, {0, 0, 0}, *mw});
  auto top = w.add_plane_wall({{0, 0, 2 * r}, {0, 0, -1}, {0, 0, -speed}, *mw});
  if (!bottom || !top) return !bottom ? bottom.status() : top.status();
  if (auto p = w.add_sphere({{0, 0, r}, r, {}, {}, *mp}); !p) return p.status();
  SimulatedCompression out;
  out.time_step = w.time_step();
  const double mass = density * 4.0 / 3.0 * M_PI * r * r * r;
  out.contact_period = 2 * M_PI * std::sqrt(mass / (2 * wall_law.k_load));
  const double dt = out.time_step;
  const std::uint64_t chunk = std::max<std::uint64_t>(1, std::llround(record_every / (speed * dt)));
  double travel = 0;  // of the top platen, from first touch
  auto platen_force = [&]() {
    double f = 0;
    for (const dem::ContactView& c : w.contacts())
      if (c.kind == dem::ContactKind::particle_wall && c.wall.value == top->value) f += c.normal_force;
    return f;
  };
  out.displacement.push_back(0.0);
  out.force.push_back(0.0);
  out.segment.push_back(0);
  double direction = 1.0;
  for (std::size_t seg = 0; seg < turning.size(); ++seg) {
    const double target = turning[seg];
    direction = target > travel ? 1.0 : -1.0;
    if (dem::Status s = w.set_wall_velocity(*top, {0, 0, -direction * speed}); !s.ok()) return s;
    while (direction * (target - travel) > 0.5 * speed * dt) {
      const std::uint64_t left = static_cast<std::uint64_t>(std::llround(direction * (target - travel) / (speed * dt)));
      const std::uint64_t n = std::max<std::uint64_t>(1, std::min(chunk, left));
      const dem::StepStatus st = w.advance_steps(n);
      if (!st.ok()) return st.status;
      out.steps += st.steps_done;
      travel += direction * speed * dt * static_cast<double>(st.steps_done);
      out.displacement.push_back(travel);
      out.force.push_back(platen_force());
      out.segment.push_back(static_cast<int>(seg));
    }
  }
  return out;
}

namespace {
/// One impact, the first touch `phase` (in [0, 1)) of a time step after the start.
dem::Result<double> one_impact(double diameter, double density, const dem::ContactLaw& law, bool wall, double speed,
                               double phase) {
  const double r = 0.5 * diameter;
  auto build = [&](double gap) -> dem::Result<dem::World> {
    auto world = dem::World::create(quiet_world(r));
    if (!world) return world.status();
    dem::MaterialDef m;
    m.density = density;
    m.contact = law;
    auto mid = world->add_material(m);
    if (!mid) return mid.status();
    dem::Status s;
    if (wall) {
      s = world->add_plane_wall({{0, 0, 0}, {0, 0, 1}, {0, 0, 0}, *mid}).status();
      if (s.ok()) s = world->add_sphere({{0, 0, r + gap}, r, {0, 0, -speed}, {}, *mid}).status();
    } else {
      s = world->add_sphere({{-r - 0.5 * gap, 0, 0}, r, {0.5 * speed, 0, 0}, {}, *mid}).status();
      if (s.ok()) s = world->add_sphere({{r + 0.5 * gap, 0, 0}, r, {-0.5 * speed, 0, 0}, {}, *mid}).status();
    }
    if (!s.ok()) return s;
    return world;
  };
  auto probe = build(0.0);  // for the time step
  if (!probe) return probe.status();
  auto world = build((10.0 + phase) * speed * probe->time_step());  // the gap closes in 10 + phase steps
  if (!world) return world.status();
  dem::World& w = *world;
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    const dem::StepStatus st = w.advance_steps(5);
    if (!st.ok()) return st.status;
    const bool in_contact = !w.contacts().empty();
    touched = touched || in_contact;
    if (touched && !in_contact) break;
  }
  const dem::ParticleView p = w.particles();
  if (wall) return p.vel_z[0] / speed;
  const std::int64_t a = w.index_of(dem::ParticleId{0}), b = w.index_of(dem::ParticleId{1});
  return (p.vel_x[static_cast<std::size_t>(b)] - p.vel_x[static_cast<std::size_t>(a)]) / speed;
}
}  // namespace

dem::Result<double> simulate_restitution(double diameter, double density, const dem::ContactLaw& law, bool wall,
                                         double speed) {
  // the mean over 8 entry phases of the first touch within a time step: the effective e of a
  // flow, where contacts begin at every phase (one impact alone varies by a few % with damping)
  double sum = 0;
  const int phases = 8;
  for (int k = 0; k < phases; ++k) {
    auto e = one_impact(diameter, density, law, wall, speed, (k + 0.5) / phases);
    if (!e) return e.status();
    sum += *e;
  }
  return sum / phases;
}

dem::Result<dem::ContactLaw> match_restitution(double target, double diameter, double density, dem::ContactLaw law,
                                               bool wall, RestitutionKnob knob) {
  if (!(target > 0 && target < 1))
    return dem::Status::error(dem::StatusCode::invalid_parameter, "target restitution must lie in (0, 1)");
  // e_eff rises with eq. 4's e and falls with the damping: bisection on the knob
  double lo = knob == RestitutionKnob::damping ? 0.0 : target, hi = knob == RestitutionKnob::damping ? 2.0 : 1.0;
  auto effective = [&](double x) -> dem::Result<double> {
    dem::ContactLaw l = law;
    (knob == RestitutionKnob::damping ? l.normal_damping_ratio : l.restitution) = x;
    return simulate_restitution(diameter, density, l, wall);
  };
  auto at_lo = effective(lo);
  if (!at_lo) return at_lo.status();
  if (knob == RestitutionKnob::damping && *at_lo < target)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "damping cannot raise the restitution: without damping it is already below the target "
                              "(raise CoR instead)");
  for (int it = 0; it < 40 && hi - lo > 1e-6; ++it) {
    const double mid = 0.5 * (lo + hi);
    auto e = effective(mid);
    if (!e) return e.status();
    const bool too_high = *e > target;
    if (knob == RestitutionKnob::damping ? too_high : !too_high)
      lo = mid;
    else
      hi = mid;
  }
  (knob == RestitutionKnob::damping ? law.normal_damping_ratio : law.restitution) = 0.5 * (lo + hi);
  return law;
}

}  // namespace calibration
