// Benchmark and oracle scenes. A dense bed: REF pellets (r = 2 mm, rho = 1500 kg/m^3,
// K1 = 0.8 N/mm, e = 0.25, mu = 1) in a cylinder R = 50 mm on a rotating disk, under a lid.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <dem/dem.hpp>

namespace dem::bench {

/// The cross-hatched plate as a triangle mesh, the same geometry as HatchedPlateDef (and as
/// tools/make_plate_stl.py): studs as open boxes (10 triangles), the floor a disk of `segments`
/// triangles at z = z0, stud tops at z0 + depth. Outward normals.
struct PlateMesh {
  std::vector<Vec3> vertices;
  std::vector<std::uint32_t> triangles;  ///< 3 per triangle
  std::size_t studs = 0;
};
inline PlateMesh make_plate_mesh(double radius, double stud, double groove, double depth, int segments, double z0,
                                 bool with_studs = true) {
  PlateMesh m;
  auto vertex = [&](double x, double y, double z) {
    m.vertices.push_back({x, y, z});
    return static_cast<std::uint32_t>(m.vertices.size() - 1);
  };
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m.triangles.insert(m.triangles.end(), {a, b, c});
  };
  const std::uint32_t centre = vertex(0, 0, z0);
  std::vector<std::uint32_t> rim;
  for (int k = 0; k < segments; ++k)
    rim.push_back(vertex(radius * std::cos(2 * M_PI * k / segments), radius * std::sin(2 * M_PI * k / segments), z0));
  for (int k = 0; k < segments; ++k) tri(centre, rim[k], rim[(k + 1) % segments]);
  if (!with_studs) return m;
  const double pitch = stud + groove, half = 0.5 * stud;
  const int n = static_cast<int>(radius / pitch) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const double u = std::abs(i) * pitch + half, v = std::abs(j) * pitch + half;
      if (u * u + v * v > radius * radius) continue;
      const double x0 = i * pitch - half, x1 = i * pitch + half, y0 = j * pitch - half, y1 = j * pitch + half,
                   z1 = z0 + depth;
      const std::uint32_t b00 = vertex(x0, y0, z0), b10 = vertex(x1, y0, z0), b11 = vertex(x1, y1, z0),
                          b01 = vertex(x0, y1, z0);
      const std::uint32_t t00 = vertex(x0, y0, z1), t10 = vertex(x1, y0, z1), t11 = vertex(x1, y1, z1),
                          t01 = vertex(x0, y1, z1);
      tri(t00, t10, t11);
      tri(t00, t11, t01);
      const std::uint32_t bottom[4] = {b00, b10, b11, b01}, top[4] = {t00, t10, t11, t01};
      for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) % 4;
        tri(bottom[e], bottom[f], top[f]);
        tri(bottom[e], top[f], top[e]);
      }
      ++m.studs;
    }
  return m;
}

struct DenseBedSpec {
  std::size_t particles = 12000;
  double particle_radius = 0.002;  ///< mean radius [m] (the vessel stays: more, smaller pellets fill it alike)
  int threads = 1;
  KernelPath path = KernelPath::automatic;
  double plate_rpm = 300.0;        ///< the disk turns, so the bed keeps moving
  std::uint64_t settle_steps = 0;  ///< steps run before the world is handed out
  std::uint64_t seed = 1;
  double polydispersity = 0.1;                   ///< radii uniform in r (1 +- this)
  bool hatched_plate = false;                    ///< the analytic cross-hatched plate instead of a flat disk
  bool mesh_plate = false;                       ///< the cross-hatched plate as a triangle mesh
  double skin = -1.0;                            ///< WorldConfig::skin (negative: automatic, r_min / 2)
  bool hooke = false;                            ///< LIGGGHTS' hooke law (the peer's Y, e 0.25) instead of Walton-Braun
  RollingModel rolling = RollingModel::none;     ///< rolling resistance, mu_r 0.1, eta_r 0.3 (epsd)
  CohesionModel cohesion = CohesionModel::none;  ///< cohesion, k 2e4 J/m^3 (bridges: 10 nL of water)
  /// a model per material pair: every other pellet of a second material of the other contact
  /// model with epsd rolling and sjkr cohesion, their pairs LIGGGHTS' hooke with cdt, the walls of
  /// a third material (Walton-Braun, mu 0.3, e 0.5) with each pellet material's own wall law
  bool mixed_models = false;
  /// another contact model of the pellets (hertz: the peer's Y and e 0.25; hooke_hysteresis: hooke's
  /// law with LIGGGHTS' tutorial coefficients k2max/k1 2, kc/k1 0.2, phi_f 0.05; walton_braun_peak:
  /// S 2000 /m); walton_braun or hooke: as `hooke` says
  ContactModel model = ContactModel::walton_braun;
  bool air_drag = false;  ///< Schiller-Naumann drag in air (WorldConfig::air_drag)
};

inline World make_dense_bed(const DenseBedSpec& s) {
  const double r = s.particle_radius, radius = 0.05, lid = 0.3;
  WorldConfig cfg;
  cfg.domain_min = {-0.06, -0.06, -0.01};
  cfg.domain_max = {0.06, 0.06, 0.31};
  cfg.thread_count = s.threads;
  cfg.kernel_path = s.path;
  cfg.skin = s.skin;
  cfg.air_drag.enabled = s.air_drag;
  auto created = World::create(cfg);
  if (!created) throw std::runtime_error(created.status().message);
  World w = std::move(created).value();
  MaterialDef pellet;
  pellet.contact.normal_damping_ratio = 0.05;
  if (s.hooke) pellet.contact = liggghts_hooke_law(3242240.2, 0.3, 3242240.2, 0.3, 0.25, 0.5);
  if (s.model == ContactModel::hertz) pellet.contact = liggghts_hertz_law(3242240.2, 0.3, 3242240.2, 0.3, 0.25, 0.5);
  if (s.model == ContactModel::hooke_hysteresis) {
    pellet.contact = liggghts_hooke_law(3242240.2, 0.3, 3242240.2, 0.3, 0.9, 0.5);
    pellet.contact.model = ContactModel::hooke_hysteresis;
    pellet.contact.adhesion_stiffness_ratio = 0.2;
  }
  if (s.model == ContactModel::walton_braun_peak) {
    pellet.contact.model = ContactModel::walton_braun_peak;
    pellet.contact.peak_force_stiffening = 2000.0;
  }
  pellet.contact.rolling = s.rolling;
  pellet.contact.rolling_friction = 0.1;
  pellet.contact.rolling_damping = 0.3;
  pellet.contact.cohesion = s.cohesion;
  pellet.contact.cohesion_energy_density = 2e4;
  pellet.contact.bridge_volume = 1e-11;  // liquid_bridge: water, 10 nL
  pellet.contact.liquid_viscosity = 1e-3;
  const MaterialId first = w.add_material(pellet).value();
  MaterialId m = first, second = first;
  if (s.mixed_models) {
    MaterialDef other;
    other.contact = s.hooke ? ContactLaw{} : liggghts_hooke_law(3242240.2, 0.3, 3242240.2, 0.3, 0.25, 0.5);
    other.contact.rolling = RollingModel::epsd;
    other.contact.rolling_friction = 0.2;
    other.contact.rolling_damping = 0.3;
    other.contact.cohesion = CohesionModel::sjkr;
    other.contact.cohesion_energy_density = 5e4;
    second = w.add_material(other).value();
    ContactLaw between = liggghts_hooke_law(3242240.2, 0.3, 3242240.2, 0.3, 0.4, 0.8);
    between.rolling = RollingModel::cdt;
    between.rolling_friction = 0.05;
    if (!w.set_contact_law(first, second, between).ok()) throw std::runtime_error("set_contact_law failed");
    MaterialDef steel;
    steel.contact.restitution = 0.5;
    steel.contact.friction = 0.3;
    m = w.add_material(steel).value();  // the walls'
    ContactLaw wall_first = steel.contact, wall_second = other.contact;
    wall_first.k_load = 1200.0;
    wall_second.friction = 0.6;
    wall_second.rolling = RollingModel::none;
    if (!w.set_contact_law(first, m, wall_first).ok() || !w.set_contact_law(second, m, wall_second).ok())
      throw std::runtime_error("set_contact_law failed");
  }
  if (s.mesh_plate) {
    const PlateMesh mesh = make_plate_mesh(radius, 0.003, 0.002, 0.0015, 128, -0.0015);
    MeshWallDef def;
    def.vertices = mesh.vertices.data();
    def.vertex_count = mesh.vertices.size();
    def.triangles = mesh.triangles.data();
    def.triangle_count = mesh.triangles.size() / 3;
    def.angular_velocity = s.plate_rpm * 2 * M_PI / 60.0;
    def.material = m;
    if (!w.add_mesh_wall(def)) throw std::runtime_error("add_mesh_wall failed");
  } else if (s.hatched_plate) {
    HatchedPlateDef plate;
    plate.center = {0, 0, -0.0015};  // stud tops at z = 0
    plate.radius = radius;
    plate.angular_velocity = s.plate_rpm * 2 * M_PI / 60.0;
    plate.material = m;
    if (!w.add_hatched_plate(plate)) throw std::runtime_error("add_hatched_plate failed");
  } else {
    if (!w.add_disk_wall({{0, 0, 0}, {0, 0, 1}, radius, s.plate_rpm * 2 * M_PI / 60.0, {}, m}))
      throw std::runtime_error("add_disk_wall failed");
  }
  if (!w.add_cylinder_wall({{0, 0, 0}, {0, 0, 1}, radius, lid, 0.0, m}))
    throw std::runtime_error("add_cylinder_wall failed");
  if (!w.add_disk_wall({{0, 0, lid}, {0, 0, -1}, radius, 0.0, {}, m})) throw std::runtime_error("add_disk_wall failed");
  // a lattice 1 % wider than the largest diameter, filled from the bottom up, stirred
  std::mt19937_64 rng(s.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 2.02 * r * (1.0 + s.polydispersity);
  std::size_t n = 0;
  const int half = static_cast<int>(std::ceil(radius / a)) + 1;  // the lattice spans the vessel
  for (int k = 0; n < s.particles && r * 1.2 + k * a <= lid - a; ++k)
    for (int j = -half; j <= half && n < s.particles; ++j)
      for (int i = -half; i <= half && n < s.particles; ++i) {
        const double x = i * a, y = j * a, z = r * 1.2 + k * a;
        if (std::hypot(x, y) > radius - 1.5 * a || z > lid - a) continue;
        SphereDef d;
        d.position = {x, y, z};
        d.radius = r * (1.0 + s.polydispersity * u(rng));
        d.velocity = {0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)};
        d.material = n % 2 == 1 ? second : first;
        if (!w.add_sphere(d)) throw std::runtime_error("add_sphere failed");
        ++n;
      }
  if (n < s.particles) throw std::runtime_error("the dense bed's vessel holds only " + std::to_string(n) + " pellets");
  if (s.settle_steps > 0) {
    const StepStatus st = w.advance_steps(s.settle_steps);
    if (!st.ok()) throw std::runtime_error(st.status.message);
  }
  return w;
}

}  // namespace dem::bench
