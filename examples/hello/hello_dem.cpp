// The smallest host of the engine: a cylinder with a floor, 200 pellets poured in, 0.3 s of
// settling, and the result printed. Builds through find_package(dem) or add_subdirectory.
#include <cstdio>
#include <vector>

#include <dem/dem.hpp>

int main() {
  dem::WorldConfig cfg;  // SI units throughout
  cfg.domain_min = {-0.05, -0.05, -0.01};
  cfg.domain_max = {0.05, 0.05, 0.2};
  auto world = dem::World::create(cfg);
  if (!world) return std::fprintf(stderr, "%s\n", world.status().message.c_str()), 1;

  dem::MaterialDef pellet;  // rho = 1500 kg/m^3, K1 = 800 N/m, e = 0.25, mu = 1
  pellet.contact.normal_damping_ratio = 0.05;
  const dem::MaterialId m = world->add_material(pellet).value();
  const dem::Status walls[] = {
      world->add_disk_wall({.center = {0, 0, 0}, .normal = {0, 0, 1}, .radius = 0.04, .material = m}).status(),
      world->add_cylinder_wall({.base = {0, 0, 0}, .axis = {0, 0, 1}, .radius = 0.04, .height = 0.2, .material = m})
          .status()};
  for (const dem::Status& w : walls)
    if (!w.ok()) return std::fprintf(stderr, "%s\n", w.message.c_str()), 1;

  std::vector<dem::Vec3> positions;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) positions.push_back({-0.012 + 0.006 * i, -0.012 + 0.006 * j, 0.005 + 0.006 * k});
  const std::vector<double> radii(positions.size(), 0.002);
  if (auto r = world->add_spheres(positions, radii, m); !r)
    return std::fprintf(stderr, "%s\n", r.status().message.c_str()), 1;

  const dem::StepStatus s = world->advance(0.3);
  if (!s.ok()) return std::fprintf(stderr, "%s\n", s.status.message.c_str()), 1;

  const dem::ParticleView p = world->particles();
  double z = 0;
  for (std::size_t i = 0; i < p.size(); ++i) z += p.pos_z[i] / static_cast<double>(p.size());
  std::printf("hello dem: %zu particles, %llu steps of %.3g s, mean height %.2f mm, %zu contacts, %zu lost\n", p.size(),
              static_cast<unsigned long long>(s.steps_done), world->time_step(), 1e3 * z, world->contacts().size(),
              world->lost_particles().size());
  std::printf("%s\n", dem::build_info().c_str());
  return 0;
}
