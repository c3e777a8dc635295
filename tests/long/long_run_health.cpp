// Long-run health (issue 13): the REF vessel at 1500 rpm with 1200 g for 10 s of simulated time
// (DEM_LONG_SECONDS overrides; about an hour on 2 cores) keeps every pellet (count and mass, to
// the bit), keeps the energy bounded (no pellet faster than twice the rim speed, the spun-up
// kinetic energy within a factor 2 of its own mean) and reports the deep overlaps and mid-plane
// crossings. Writes a time series CSV
// (long_run_health.csv) a spreadsheet reads. Not part of .ci/run: build with -DDEM_LONG_TESTS=ON,
// run `ctest -L long`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "config.hpp"
#include "run.hpp"

namespace {
struct Sample {
  double t, mass, kinetic, rotational, potential, max_speed, toroidal;
  std::size_t particles;
};

Sample sample(const dem::World& w) {
  const dem::ParticleView p = w.particles();
  Sample s{w.time(), 0, 0, 0, 0, 0, 0, p.size()};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vel_x[i] * p.vel_x[i] + p.vel_y[i] * p.vel_y[i] + p.vel_z[i] * p.vel_z[i];
    const double w2 = p.omega_x[i] * p.omega_x[i] + p.omega_y[i] * p.omega_y[i] + p.omega_z[i] * p.omega_z[i];
    s.mass += p.mass[i];
    s.kinetic += 0.5 * p.mass[i] * v2;
    s.rotational += 0.5 * 0.4 * p.mass[i] * p.radius[i] * p.radius[i] * w2;  // solid sphere, I = 2/5 m r^2
    s.potential += p.mass[i] * 9.81 * p.pos_z[i];
    s.max_speed = std::max(s.max_speed, std::sqrt(v2));
    const double r = std::hypot(p.pos_x[i], p.pos_y[i]);
    if (r > 0) s.toroidal += (p.pos_x[i] * p.vel_y[i] - p.pos_y[i] * p.vel_x[i]) / r / static_cast<double>(p.size());
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "long_run_health.csv";
  const double seconds = std::getenv("DEM_LONG_SECONDS") ? std::atof(std::getenv("DEM_LONG_SECONDS")) : 10.0;
  spheronizer::Config c;
  dem::Status s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF");
  for (const char* kv : {"ROT=1500", "LOAD=1200", "threads=2"})
    if (s.ok()) s = spheronizer::apply_set(c, kv);
  if (s.ok()) s = spheronizer::check_config(c);
  auto built = s.ok() ? spheronizer::build_vessel(c) : dem::Result<spheronizer::Vessel>(s);
  if (!built) return std::fprintf(stderr, "long run: %s\n", built.status().message.c_str()), 1;
  spheronizer::Vessel& v = *built;
  if (dem::Status f = spheronizer::fill(v, c); !f.ok()) return std::fprintf(stderr, "fill: %s\n", f.message.c_str()), 1;
  dem::World& w = v.world;
  const Sample first = sample(w);
  const double omega = c.plate_rpm * 2.0 * M_PI / 60.0, rim_speed = omega * c.vessel_radius;
  const std::uint64_t per_sample = static_cast<std::uint64_t>(std::llround(0.01 / w.time_step()));
  const std::uint64_t settle = static_cast<std::uint64_t>(std::llround(c.settle_s / w.time_step()));
  const std::uint64_t total = static_cast<std::uint64_t>(std::llround(seconds / w.time_step()));
  std::fprintf(stderr, "long run: %zu pellets (%.6g kg), dt %.4g s, %llu steps (%.3g s simulated), rim %.3g m/s\n",
               first.particles, first.mass, w.time_step(), static_cast<unsigned long long>(total), seconds, rim_speed);
  std::vector<Sample> series{first};
  const auto t0 = std::chrono::steady_clock::now();
  bool spinning = false;
  std::size_t reported_lost = 0;
  while (w.step() < total) {
    if (!spinning && w.step() >= settle) {
      if (dem::Status a = w.set_wall_angular_velocity(v.plate, omega); !a.ok()) return 1;
      spinning = true;
    }
    const std::uint64_t next = std::min(total, (w.step() / per_sample + 1) * per_sample);
    const dem::StepStatus st = w.advance_steps(next - w.step());
    if (!st.ok())
      return std::fprintf(stderr, "long run: step %llu: %s\n", (unsigned long long)w.step(), st.status.message.c_str()),
             1;
    series.push_back(sample(w));
    if (w.lost_particles().size() > reported_lost) {  // a lost pellet is named at once
      for (std::size_t k = reported_lost; k < w.lost_particles().size(); ++k) {
        const dem::LostParticle& l = w.lost_particles()[k];
        std::printf("lost: id %llu at step %llu, position (%.6g, %.6g, %.6g) m, velocity (%.4g, %.4g, %.4g) m/s\n",
                    static_cast<unsigned long long>(l.id.value), static_cast<unsigned long long>(l.step), l.position.x,
                    l.position.y, l.position.z, l.velocity.x, l.velocity.y, l.velocity.z);
      }
      reported_lost = w.lost_particles().size();
      std::fflush(stdout);
    }
    if (series.size() % 100 == 1) {  // every simulated second: the health figures so far
      const dem::OverlapStatistics o = w.overlap_statistics();
      std::printf(
          "t = %.2f s: pellets %zu (lost %zu), mass %s, kinetic %.5g J, rotational %.5g J, max speed %.4g m/s, "
          "tunnelled %llu, max overlap/r particle %.3g wall %.3g stud %.3g floor %.3g\n",
          w.time(), series.back().particles, w.lost_particles().size(),
          series.back().mass == first.mass ? "unchanged" : "CHANGED", series.back().kinetic, series.back().rotational,
          series.back().max_speed, (unsigned long long)o.tunnelled_contacts, o.particle.max_overlap_over_radius,
          o.wall.max_overlap_over_radius, o.plate_stud.max_overlap_over_radius, o.plate_floor.max_overlap_over_radius);
      std::fflush(stdout);
    }
    if (series.size() % 50 == 0) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "  t = %.2f s, kinetic %.4g J, max speed %.3g m/s, %.0f s wall, ETA %.0f s\n", w.time(),
                   series.back().kinetic, series.back().max_speed, wall,
                   wall * static_cast<double>(total - w.step()) / static_cast<double>(w.step()));
    }
  }
  std::ofstream csv(out);
  csv << "t_s,particles,mass_kg,kinetic_J,rotational_J,potential_J,max_speed_m_per_s,mean_toroidal_m_per_s\n";
  csv.precision(10);
  for (const Sample& x : series)
    csv << x.t << "," << x.particles << "," << x.mass << "," << x.kinetic << "," << x.rotational << "," << x.potential
        << "," << x.max_speed << "," << x.toroidal << "\n";
  // the spun-up part: from 1 s after the plate started
  const double spun = c.settle_s + 1.0;
  std::vector<double> ke;
  double max_speed = 0;
  for (const Sample& x : series)
    if (x.t >= spun) ke.push_back(x.kinetic + x.rotational), max_speed = std::max(max_speed, x.max_speed);
  const double mean = ke.empty() ? 0 : std::accumulate(ke.begin(), ke.end(), 0.0) / static_cast<double>(ke.size());
  const auto [lo, hi] =
      ke.empty() ? std::pair{0.0, 0.0}
                 : std::pair{*std::min_element(ke.begin(), ke.end()), *std::max_element(ke.begin(), ke.end())};
  const dem::OverlapStatistics ov = w.overlap_statistics();
  const Sample last = series.back();
  std::printf("long run: %.3g s simulated in %.0f s wall (%llu steps)\n", w.time(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              (unsigned long long)w.step());
  std::printf("  pellets %zu -> %zu, lost %zu, mass %.17g -> %.17g kg\n", first.particles, last.particles,
              w.lost_particles().size(), first.mass, last.mass);
  std::printf(
      "  spun-up kinetic energy (translation + rotation) mean %.5g J, min %.5g, max %.5g (%zu samples); max speed %.4g "
      "m/s (rim %.4g)\n",
      mean, lo, hi, ke.size(), max_speed, rim_speed);
  auto cls = [](const char* name, const dem::OverlapClass& o) {
    std::printf("  %s: %llu contacts, > r/4 %llu, > r/2 %llu, > stud height %llu, max overlap/r %.4g\n", name,
                (unsigned long long)o.contacts, (unsigned long long)o.above_quarter_radius,
                (unsigned long long)o.above_half_radius, (unsigned long long)o.above_stud_height,
                o.max_overlap_over_radius);
  };
  cls("particle", ov.particle);
  cls("wall", ov.wall);
  cls("plate stud", ov.plate_stud);
  cls("plate floor", ov.plate_floor);
  std::printf("  mid-plane crossings (tunnelled contacts): %llu\n", (unsigned long long)ov.tunnelled_contacts);
  // each lost pellet where and when it left: through the wall (r > vessel radius), the plate
  // (below the groove floor) or the lid
  for (const dem::LostParticle& l : w.lost_particles()) {
    const double r = std::hypot(l.position.x, l.position.y);
    const char* where = r > c.vessel_radius              ? "outside the cylinder wall"
                        : l.position.z < -c.groove_depth ? "below the plate's groove floor"
                        : l.position.z > c.lid_height    ? "above the lid"
                                                         : "inside the vessel (domain edge?)";
    std::printf(
        "  LOST id %llu at step %llu (t = %.6f s): position (%.6g, %.6g, %.6g) m, r = %.6g m, velocity (%.4g, %.4g, "
        "%.4g) m/s: %s\n",
        static_cast<unsigned long long>(l.id.value), static_cast<unsigned long long>(l.step),
        static_cast<double>(l.step) * w.time_step(), l.position.x, l.position.y, l.position.z, r, l.velocity.x,
        l.velocity.y, l.velocity.z, where);
  }
  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    if (!ok) std::printf("FAILED: %s\n", what), ++failures;
  };
  check(last.particles == first.particles && w.lost_particles().empty(), "every pellet kept");
  check(last.mass == first.mass, "the mass kept to the bit");
  check(max_speed <= 2.0 * rim_speed, "no pellet faster than twice the rim speed");
  check(!ke.empty() && hi <= 2.0 * mean && lo >= 0.5 * mean, "spun-up kinetic energy within a factor 2 of its mean");
  // reported, not asserted (the issue asks for the figures): REF's soft contacts (K1 0.8 N/mm) at
  // 1500 rpm and 1200 g are squeezed beyond the studs' mid-planes now and then
  if (ov.tunnelled_contacts > 0)
    std::printf("NOTE: %llu centres went past a stud's mid-plane or below the floor (pushed back out)\n",
                (unsigned long long)ov.tunnelled_contacts);
  return failures == 0 ? 0 : 1;
}
