// World: creation, materials, walls, particles, views and hashes. The step is in world_step.cpp.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <new>
#include <cstdlib>
#include <thread>

#include <tbb/global_control.h>
#include <tbb/info.h>

#include "hatched_plate.hpp"
#include "laws/cohesion.hpp"
#include "laws/rolling.hpp"
#include "mesh_body.hpp"
#include "validate.hpp"
#include "world_impl.hpp"

namespace dem {

using detail::Bound;
using detail::check_range;

namespace {
template <class F>
auto guarded(F&& f) noexcept -> decltype(f()) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return Status::error(StatusCode::out_of_memory, "out of memory");
  } catch (const std::exception& e) {
    return Status::error(StatusCode::internal_error, e.what());
  } catch (...) {
    return Status::error(StatusCode::internal_error, "an exception that is not a std::exception");
  }
}

Vec3 normalised(const Vec3& v) {
  const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return {v.x / n, v.y / n, v.z / n};
}

Status check_material(const World::Impl& w, std::string_view name, MaterialId m) {
  if (m.value < w.materials.size()) return Status::success();
  return Status::error(StatusCode::invalid_parameter,
                       "parameter '" + std::string(name) + "' = " + std::to_string(m.value) +
                           " names no material (allowed [0, " + std::to_string(w.materials.size()) + "))");
}

Status check_wall_count(const World::Impl& w) {
  if (w.walls.size() < 256) return Status::success();
  return Status::error(StatusCode::invalid_state, "at most 256 walls per world");
}

/// With a skin frame (WorldConfig::skin_frame_axis) every wall must look the same from the turning
/// frame: planes and disks normal to the axis, disks, cylinders and turning plates centred on it,
/// any translation along it. Else the skin criterion would miss contacts with it.
struct WallNames {
  const char *kind, *axis, *point;  ///< e.g. "disk", "normal", "center"
};
Status check_symmetric_about(const WallRecord& r, const WallNames& names, Vec3 n, Vec3 o, const char* config_name,
                             const char* rule) {
  const kernels::WallGeometry& g = r.at_rest;
  const char* kind = names.kind;
  auto parallel = [&](const double v[3], double length) {  // |v x n| small against |v|
    const double cx = v[1] * n.z - v[2] * n.y, cy = v[2] * n.x - v[0] * n.z, cz = v[0] * n.y - v[1] * n.x;
    return std::sqrt(cx * cx + cy * cy + cz * cz) <= 1e-9 * length;
  };
  auto fail = [&](const std::string& what) {
    return Status::error(StatusCode::invalid_parameter, std::string("parameter '") + kind + "." + what +
                                                            "' does not fit " + config_name + ": " + rule);
  };
  const double* axis = g.axis;
  if (!parallel(axis, std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]))) return fail(names.axis);
  const double speed =
      std::sqrt(g.velocity[0] * g.velocity[0] + g.velocity[1] * g.velocity[1] + g.velocity[2] * g.velocity[2]);
  if (speed > 0.0 && !parallel(g.velocity, speed)) return fail("velocity");
  if (g.kind != kernels::kWallPlane) {
    const double d[3] = {g.point[0] - o.x, g.point[1] - o.y, g.point[2] - o.z};
    if (!parallel(d, 1e3)) return fail(names.point);  // within 1 um of the axis
  }
  return Status::success();
}
Status check_symmetric(const World::Impl& w, const WallRecord& r, const WallNames& names,
                       const detail::FeatureWall* features) {
  if (w.skin_frame_on)
    if (Status s = check_symmetric_about(r, names, {w.skin_frame_n[0], w.skin_frame_n[1], w.skin_frame_n[2]},
                                         w.config.skin_frame_point, "config.skin_frame_axis",
                                         "with a skin frame every wall must be symmetric about the axis (planes and "
                                         "disks normal to it, disks, cylinders and plates centred on it, translations "
                                         "along it)");
        !s.ok())
      return s;
  if (!w.config.quarter_wedge) return Status::success();
  if (Status s = check_symmetric_about(r, names, {0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, "config.quarter_wedge",
                                       "in a quarter wedge every wall must be the same after a quarter turn about the "
                                       "z axis (planes and disks normal to it, disks, cylinders and plates centred on "
                                       "it, translations along it)");
      !s.ok())
    return s;
  if (features != nullptr && features->feature_turned(0, 1) < 0)
    return Status::error(
        StatusCode::invalid_parameter,
        std::string("parameter '") + names.kind + "' is a " + features->kind_name() +
            ": config.quarter_wedge takes analytic walls and cross-hatched plates centred on the z axis "
            "and facing +z (a mesh's triangles have no known quarter-turn map)");
  return Status::success();
}

/// Appends a validated wall; feature walls (plates, meshes) also hand over their geometry.
Result<WallId> push_wall(World::Impl& w, const WallRecord& r, std::unique_ptr<detail::FeatureWall> features,
                         const WallNames& names) {
  if (Status s = check_symmetric(w, r, names, features.get()); !s.ok()) return s;
  w.walls.push_back(r);
  w.feature_wall_of.push_back(features ? static_cast<std::int32_t>(w.feature_walls.size()) : -1);
  if (features) w.feature_walls.push_back(std::move(features));
  w.rebuild_needed = true;
  w.tables_dirty = true;  // a wall material may meet the particles now: its pairs' laws are checked again
  w.forces_valid = false;
  return WallId{static_cast<std::uint32_t>(w.walls.size() - 1)};
}

/// Why two materials' laws have no mixed law (World::Impl::unmixed_models): 0 they mix; 1 their
/// contact models differ, 2 their rolling models, 3 their cohesion models (`none` mixes with any).
std::uint8_t unmixable(const ContactLaw& a, const ContactLaw& b) {
  if (a.model != b.model) return 1;
  if (a.rolling != b.rolling && a.rolling != RollingModel::none && b.rolling != RollingModel::none) return 2;
  if (a.cohesion != b.cohesion && a.cohesion != CohesionModel::none && b.cohesion != CohesionModel::none) return 3;
  return 0;
}

ContactLaw mean_law(const ContactLaw& a, const ContactLaw& b) {
  auto mean = [](double x, double y) { return 0.5 * (x + y); };
  ContactLaw m;
  m.k_load = mean(a.k_load, b.k_load);
  m.restitution = mean(a.restitution, b.restitution);
  m.friction = mean(a.friction, b.friction);
  m.tangential_stiffness_ratio = mean(a.tangential_stiffness_ratio, b.tangential_stiffness_ratio);
  m.normal_damping_ratio = mean(a.normal_damping_ratio, b.normal_damping_ratio);
  m.tangential_damping_ratio = mean(a.tangential_damping_ratio, b.tangential_damping_ratio);
  m.model = a.model;  // the same model (else unmixable: refused at the first advance if the pair meets)
  // Y_eff and G_eff: LIGGGHTS' pair value 1/((1 - nu_i^2)/Y_i + (1 - nu_j^2)/Y_j) is exactly the
  // harmonic mean of the two materials' own Y_eff (and likewise G_eff)
  auto harmonic = [](double x, double y) { return x > 0 && y > 0 ? 2.0 / (1.0 / x + 1.0 / y) : 0.5 * (x + y); };
  m.young_modulus = harmonic(a.young_modulus, b.young_modulus);
  m.characteristic_velocity = mean(a.characteristic_velocity, b.characteristic_velocity);
  m.shear_modulus = harmonic(a.shear_modulus, b.shear_modulus);
  m.max_stiffness_ratio = mean(a.max_stiffness_ratio, b.max_stiffness_ratio);
  m.adhesion_stiffness_ratio = mean(a.adhesion_stiffness_ratio, b.adhesion_stiffness_ratio);
  m.plasticity_depth = mean(a.plasticity_depth, b.plasticity_depth);
  m.peak_force_stiffening = mean(a.peak_force_stiffening, b.peak_force_stiffening);
  detail::mix_rolling(a, b, m);  // the parts' own rules (core/src/laws/)
  detail::mix_cohesion(a, b, m);
  return m;
}
}  // namespace

void World::Impl::make_arena(int requested) {
  // the machine's parallelism, or what the host allowed through tbb::global_control
  const int hw =
      std::max({1, tbb::info::default_concurrency(),
                static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism))});
  threads = std::max(1, std::min(requested, hw));
  arena.reset();
  if (threads > 1) arena = std::make_unique<tbb::task_arena>(threads);
}

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

Result<World> World::create(const WorldConfig& config) noexcept {
  return guarded([&]() -> Result<World> {
    if (Status s = detail::validate(config); !s.ok()) return s;
    auto impl = std::make_unique<Impl>();
    impl->config = config;
    if (const Vec3 a = config.skin_frame_axis; a.x != 0.0 || a.y != 0.0 || a.z != 0.0) {
      const Vec3 n = normalised(a);
      impl->skin_frame_on = true;
      impl->skin_frame_n[0] = n.x, impl->skin_frame_n[1] = n.y, impl->skin_frame_n[2] = n.z;
    }
    // kernel path: an explicit choice, else DEM_ISA, else the CPU's best; clamped to the CPU
    const kernels::Isa best = kernels::best_supported_isa();
    kernels::Isa want = best;
    switch (config.kernel_path) {
      case KernelPath::reference:
        want = kernels::Isa::reference;
        break;
      case KernelPath::sse2:
        want = kernels::Isa::sse2;
        break;
      case KernelPath::avx2:
        want = kernels::Isa::avx2;
        break;
      case KernelPath::avx512:
        want = kernels::Isa::avx512;
        break;
      case KernelPath::automatic:
        if (const char* env = std::getenv("DEM_ISA"); env != nullptr && *env != '\0') {
          if (!kernels::parse_isa(env, want))
            return Status::error(StatusCode::invalid_parameter, std::string("environment variable 'DEM_ISA' = '") +
                                                                    env +
                                                                    "' is not one of reference, sse2, avx2, avx512");
        }
        break;
    }
    impl->isa = static_cast<int>(want) <= static_cast<int>(best) ? want : best;
    impl->kernels = kernels::table_for(impl->isa);
    impl->make_arena(config.thread_count);
    return World(std::move(impl));
  });
}

Result<MaterialId> World::add_material(const MaterialDef& def) noexcept {
  return guarded([&]() -> Result<MaterialId> {
    if (Status s = detail::validate(def); !s.ok()) return s;
    Impl& w = *impl_;
    const std::size_t n = w.materials.size();
    std::vector<ContactLaw> laws((n + 1) * (n + 1));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) laws[i * (n + 1) + j] = w.pair_laws[i * n + j];
    std::vector<std::uint8_t> unmixed((n + 1) * (n + 1), 0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) unmixed[i * (n + 1) + j] = w.unmixed_models[i * n + j];
    for (std::size_t i = 0; i < n; ++i) {
      laws[i * (n + 1) + n] = laws[n * (n + 1) + i] = mean_law(w.materials[i].contact, def.contact);
      unmixed[i * (n + 1) + n] = unmixed[n * (n + 1) + i] = unmixable(w.materials[i].contact, def.contact);
    }
    laws[n * (n + 1) + n] = def.contact;
    w.materials.push_back(def);
    w.pair_laws = std::move(laws);
    w.unmixed_models = std::move(unmixed);
    w.tables_dirty = true;
    return MaterialId{static_cast<std::uint32_t>(n)};
  });
}

Status World::set_contact_law(MaterialId a, MaterialId b, const ContactLaw& law) noexcept {
  return guarded([&]() -> Status {
    Impl& w = *impl_;
    if (Status s = check_material(w, "set_contact_law.a", a); !s.ok()) return s;
    if (Status s = check_material(w, "set_contact_law.b", b); !s.ok()) return s;
    if (Status s = detail::validate("contact_law", law); !s.ok()) return s;
    const std::size_t n = w.materials.size();
    const std::size_t ab = a.value * n + b.value, ba = b.value * n + a.value;
    const ContactLaw before = w.pair_laws[ab];
    const std::uint8_t unmixed_before = w.unmixed_models[ab];
    w.pair_laws[ab] = w.pair_laws[ba] = law;
    w.unmixed_models[ab] = w.unmixed_models[ba] = 0;
    w.tables_dirty = true;
    // once the time step is fixed, a law it cannot resolve (< 3 steps per quarter-period) is
    // refused here, naming the steps, and the law stays as it was (below 8: a warning, as at the
    // first advance); steps_per_quarter_period() tells the resolution
    if (w.dt > 0.0 && w.rebuild_law_table().ok())
      if (Status s = w.check_time_step(); !s.ok()) {
        w.pair_laws[ab] = w.pair_laws[ba] = before;
        w.unmixed_models[ab] = w.unmixed_models[ba] = unmixed_before;
        (void)w.rebuild_law_table();
        s.message = "set_contact_law(" + std::to_string(a.value) + ", " + std::to_string(b.value) + "): " + s.message;
        return s;
      }
    return Status::success();
  });
}

Result<MaterialDef> World::material(MaterialId id) const noexcept {
  return guarded([&]() -> Result<MaterialDef> {
    if (Status s = check_material(*impl_, "material", id); !s.ok()) return s;
    return impl_->materials[id.value];
  });
}

Result<ContactLaw> World::contact_law(MaterialId a, MaterialId b) const noexcept {
  return guarded([&]() -> Result<ContactLaw> {
    const Impl& w = *impl_;
    if (Status s = check_material(w, "contact_law.a", a); !s.ok()) return s;
    if (Status s = check_material(w, "contact_law.b", b); !s.ok()) return s;
    return w.pair_laws[a.value * w.materials.size() + b.value];
  });
}

Status World::update_contact_law(MaterialId a, MaterialId b, const std::function<void(ContactLaw&)>& edit) noexcept {
  return guarded([&]() -> Status {
    Result<ContactLaw> law = contact_law(a, b);
    if (!law) return law.status();
    if (!edit) return Status::error(StatusCode::invalid_parameter, "parameter 'edit' is empty");
    ContactLaw changed = *law;
    edit(changed);
    return set_contact_law(a, b, changed);
  });
}

Result<WallId> World::add_plane_wall(const PlaneWallDef& d) noexcept {
  return guarded([&]() -> Result<WallId> {
    Impl& w = *impl_;
    Status s = check_wall_count(w);
    if (s.ok()) s = detail::check_finite_vec("plane.point", d.point, 1e6);
    if (s.ok()) s = detail::check_direction("plane.normal", d.normal);
    if (s.ok()) s = detail::check_finite_vec("plane.velocity", d.velocity, 1e4);
    if (s.ok()) s = check_material(w, "plane.material", d.material);
    if (!s.ok()) return s;
    const Vec3 n = normalised(d.normal);
    WallRecord r{{kernels::kWallPlane,
                  {d.point.x, d.point.y, d.point.z},
                  {n.x, n.y, n.z},
                  0.0,
                  0.0,
                  0.0,
                  {d.velocity.x, d.velocity.y, d.velocity.z}},
                 d.material};
    return push_wall(w, r, nullptr, {"plane", "normal", "point"});
  });
}

Result<WallId> World::add_cylinder_wall(const CylinderWallDef& d) noexcept {
  return guarded([&]() -> Result<WallId> {
    Impl& w = *impl_;
    Status s = check_wall_count(w);
    if (s.ok()) s = detail::check_finite_vec("cylinder.base", d.base, 1e6);
    if (s.ok()) s = detail::check_direction("cylinder.axis", d.axis);
    if (s.ok()) s = check_range("cylinder.radius", d.radius, 0.0, Bound::open, 1e3, Bound::closed);
    if (s.ok()) s = check_range("cylinder.height", d.height, 0.0, Bound::open, 1e3, Bound::closed);
    if (s.ok())
      s = check_range("cylinder.angular_velocity", d.angular_velocity, -1e5, Bound::closed, 1e5, Bound::closed);
    if (s.ok()) s = check_material(w, "cylinder.material", d.material);
    if (!s.ok()) return s;
    const Vec3 n = normalised(d.axis);
    WallRecord r{{kernels::kWallCylinder,
                  {d.base.x, d.base.y, d.base.z},
                  {n.x, n.y, n.z},
                  d.radius,
                  d.height,
                  d.angular_velocity,
                  {0.0, 0.0, 0.0}},
                 d.material};
    return push_wall(w, r, nullptr, {"cylinder", "axis", "base"});
  });
}

Result<WallId> World::add_disk_wall(const DiskWallDef& d) noexcept {
  return guarded([&]() -> Result<WallId> {
    Impl& w = *impl_;
    Status s = check_wall_count(w);
    if (s.ok()) s = detail::check_finite_vec("disk.center", d.center, 1e6);
    if (s.ok()) s = detail::check_direction("disk.normal", d.normal);
    if (s.ok()) s = check_range("disk.radius", d.radius, 0.0, Bound::open, 1e3, Bound::closed);
    if (s.ok()) s = check_range("disk.angular_velocity", d.angular_velocity, -1e5, Bound::closed, 1e5, Bound::closed);
    if (s.ok()) s = detail::check_finite_vec("disk.velocity", d.velocity, 1e4);
    if (s.ok()) s = check_material(w, "disk.material", d.material);
    if (!s.ok()) return s;
    const Vec3 n = normalised(d.normal);
    WallRecord r{{kernels::kWallDisk,
                  {d.center.x, d.center.y, d.center.z},
                  {n.x, n.y, n.z},
                  d.radius,
                  0.0,
                  d.angular_velocity,
                  {d.velocity.x, d.velocity.y, d.velocity.z}},
                 d.material};
    return push_wall(w, r, nullptr, {"disk", "normal", "center"});
  });
}

Result<WallId> World::add_hatched_plate(const HatchedPlateDef& d) noexcept {
  return guarded([&]() -> Result<WallId> {
    Impl& w = *impl_;
    Status s = check_wall_count(w);
    if (s.ok()) s = detail::check_finite_vec("hatched_plate.center", d.center, 1e6);
    if (s.ok()) s = detail::check_direction("hatched_plate.normal", d.normal);
    if (s.ok()) s = check_range("hatched_plate.radius", d.radius, 0.0, Bound::open, 1e3, Bound::closed);
    if (s.ok()) s = check_range("hatched_plate.stud_size", d.stud_size, 0.0, Bound::open, d.radius, Bound::closed);
    if (s.ok())
      s = check_range("hatched_plate.groove_width", d.groove_width, 0.0, Bound::open, d.radius, Bound::closed);
    if (s.ok())
      s = check_range("hatched_plate.groove_depth", d.groove_depth, 0.0, Bound::open, d.radius, Bound::closed);
    if (s.ok()) s = check_range("hatched_plate.orientation", d.orientation, -1e3, Bound::closed, 1e3, Bound::closed);
    if (s.ok())
      s = check_range("hatched_plate.angular_velocity", d.angular_velocity, -1e5, Bound::closed, 1e5, Bound::closed);
    if (s.ok()) s = check_material(w, "hatched_plate.material", d.material);
    if (s.ok() && d.radius / (d.stud_size + d.groove_width) > 2000.0)
      s = Status::error(StatusCode::invalid_parameter,
                        "parameter 'hatched_plate.stud_size' + 'groove_width' is too small for the radius (at most "
                        "2000 studs across the radius)");
    if (!s.ok()) return s;
    const detail::HatchedPlate plate = detail::HatchedPlate::from(d);
    WallRecord r{{kernels::kWallFeatures,
                  {d.center.x, d.center.y, d.center.z},
                  {plate.n[0], plate.n[1], plate.n[2]},
                  d.radius,
                  d.groove_depth,
                  d.angular_velocity,
                  {0.0, 0.0, 0.0}},
                 d.material};
    return push_wall(w, r, std::make_unique<detail::HatchedPlate>(plate), {"hatched_plate", "normal", "center"});
  });
}

Result<WallId> World::add_mesh_wall(const MeshWallDef& d) noexcept {
  return guarded([&]() -> Result<WallId> {
    Impl& w = *impl_;
    Status s = check_wall_count(w);
    if (s.ok()) s = detail::check_finite_vec("mesh.origin", d.origin, 1e6);
    if (s.ok()) s = detail::check_finite_vec("mesh.offset", d.offset, 1e6);
    if (s.ok()) s = detail::check_direction("mesh.axis", d.axis);
    if (s.ok()) s = check_range("mesh.angular_velocity", d.angular_velocity, -1e5, Bound::closed, 1e5, Bound::closed);
    if (s.ok()) s = check_material(w, "mesh.material", d.material);
    if (s.ok() && d.contact != MeshContact::patches && d.contact != MeshContact::liggghts)
      s = Status::error(StatusCode::invalid_parameter,
                        "parameter 'mesh.contact' = " + std::to_string(static_cast<int>(d.contact)) +
                            " is not a MeshContact: allowed patches (0) or liggghts (1)");
    if (!s.ok()) return s;
    detail::TriangleMesh mesh;
    if (d.stl_path) {
      Result<detail::TriangleMesh> read = detail::read_stl(d.stl_path, d.stl_scale);
      if (!read) return read.status();
      mesh = std::move(read).value();
      if (mesh.dropped_degenerate > 0) {
        const std::string text = "STL '" + std::string(d.stl_path) + "': " + std::to_string(mesh.dropped_degenerate) +
                                 " zero-area triangles dropped (" + std::to_string(mesh.triangles.size()) + " kept)";
        w.warnings.push_back(text);
        if (w.config.log) w.config.log(LogLevel::warning, text);
      }
    } else {
      if (d.vertex_count == 0 || d.triangle_count == 0 || !d.vertices || !d.triangles)
        return Status::error(StatusCode::invalid_parameter,
                             "parameter 'mesh' needs stl_path or vertices and triangles (none given)");
      for (std::size_t i = 0; i < d.vertex_count; ++i) {
        if (Status c = detail::check_finite_vec("mesh.vertices[" + std::to_string(i) + "]", d.vertices[i], 1e6);
            !c.ok())
          return c;
        mesh.vertices.push_back({d.vertices[i].x, d.vertices[i].y, d.vertices[i].z});
      }
      for (std::size_t t = 0; t < d.triangle_count; ++t) {
        std::array<std::uint32_t, 3> tri{d.triangles[3 * t], d.triangles[3 * t + 1], d.triangles[3 * t + 2]};
        for (std::uint32_t k : tri)
          if (k >= d.vertex_count)
            return Status::error(StatusCode::invalid_parameter,
                                 "parameter 'mesh.triangles[" + std::to_string(t) + "]' names vertex " +
                                     std::to_string(k) + " (allowed [0, " + std::to_string(d.vertex_count) + "))");
        mesh.triangles.push_back(tri);
      }
    }
    if (d.contact == MeshContact::liggghts)  // its edge vectors and barycentric frame need an area
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& a = mesh.vertices[mesh.triangles[t][0]];
        const auto& b = mesh.vertices[mesh.triangles[t][1]];
        const auto& c = mesh.vertices[mesh.triangles[t][2]];
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
          return Status::error(StatusCode::invalid_parameter,
                               "parameter 'mesh.triangles[" + std::to_string(t) +
                                   "]' has zero area (repeated or colinear vertices): not allowed with "
                                   "MeshContact::liggghts");
      }
    if (mesh.triangles.size() > 0xffffffu)  // a contact's key holds its feature (triangle or patch) in 24 bits
      return Status::error(
          StatusCode::invalid_parameter,
          "parameter 'mesh' has " + std::to_string(mesh.triangles.size()) + " triangles (allowed at most 16777215)");
    for (auto& p : mesh.vertices) {
      p[0] += d.offset.x;
      p[1] += d.offset.y;
      p[2] += d.offset.z;
    }
    const Vec3 n = normalised(d.axis);
    const double origin[3] = {d.origin.x, d.origin.y, d.origin.z}, axis[3] = {n.x, n.y, n.z};
    WallRecord r{{kernels::kWallFeatures,
                  {d.origin.x, d.origin.y, d.origin.z},
                  {n.x, n.y, n.z},
                  0.0,
                  0.0,
                  d.angular_velocity,
                  {0.0, 0.0, 0.0}},
                 d.material};
    return push_wall(w, r,
                     std::make_unique<detail::MeshBody>(std::move(mesh), origin, axis, d.angular_velocity, d.contact),
                     {"mesh", "axis", "origin"});
  });
}

Status World::set_wall_angular_velocity(WallId wall, double omega) noexcept {
  Impl& w = *impl_;
  if (wall.value >= w.walls.size())
    return Status::error(StatusCode::invalid_parameter, "parameter 'wall' = " + std::to_string(wall.value) +
                                                            " names no wall (allowed [0, " +
                                                            std::to_string(w.walls.size()) + "))");
  if (Status s = check_range("angular_velocity", omega, -1e5, Bound::closed, 1e5, Bound::closed); !s.ok()) return s;
  if (w.walls[wall.value].at_rest.kind == kernels::kWallPlane && omega != 0.0)
    return Status::error(StatusCode::invalid_parameter, "parameter 'angular_velocity': a plane wall cannot turn");
  w.walls[wall.value].at_rest.angular_velocity = omega;
  if (const std::int32_t f = w.feature_wall_of[wall.value]; f >= 0)
    w.feature_walls[static_cast<std::size_t>(f)]->set_angular_velocity(omega, static_cast<double>(w.step) * w.dt);
  w.update_walls_now();
  return Status::success();
}

Result<double> World::wall_angle(WallId wall) const noexcept {
  const Impl& w = *impl_;
  if (wall.value >= w.walls.size())
    return Status::error(StatusCode::invalid_parameter, "parameter 'wall' = " + std::to_string(wall.value) +
                                                            " names no wall (allowed [0, " +
                                                            std::to_string(w.walls.size()) + "))");
  const std::int32_t f = w.feature_wall_of[wall.value];
  if (f < 0)
    return Status::error(StatusCode::invalid_parameter,
                         "parameter 'wall' = " + std::to_string(wall.value) +
                             ": an analytic wall keeps no angle (only hatched plates and meshes have one)");
  double phase = 0, omega = 0;
  w.feature_walls[static_cast<std::size_t>(f)]->angle_state(phase, omega);
  return phase + omega * (static_cast<double>(w.step) * w.dt);
}

Status World::set_wall_velocity(WallId wall, const Vec3& velocity) noexcept {
  Impl& w = *impl_;
  if (wall.value >= w.walls.size())
    return Status::error(StatusCode::invalid_parameter, "parameter 'wall' = " + std::to_string(wall.value) +
                                                            " names no wall (allowed [0, " +
                                                            std::to_string(w.walls.size()) + "))");
  if (Status s = detail::check_finite_vec("velocity", velocity, 1e4); !s.ok()) return s;
  if (w.feature_wall_of[wall.value] >= 0)
    return Status::error(StatusCode::invalid_parameter,
                         "parameter 'wall': a hatched plate or mesh cannot translate (it turns about its axis)");
  if (w.config.quarter_wedge && (velocity.x != 0.0 || velocity.y != 0.0))
    return Status::error(StatusCode::invalid_parameter,
                         "parameter 'velocity' must be along z with config.quarter_wedge (the same after a quarter "
                         "turn about z)");
  kernels::WallGeometry& g = w.walls[wall.value].at_rest;
  const double t = static_cast<double>(w.step) * w.dt;
  const double v[3] = {velocity.x, velocity.y, velocity.z};
  for (int d = 0; d < 3; ++d) {  // the same point now, moving at the new velocity
    g.point[d] = g.point[d] + g.velocity[d] * t - v[d] * t;
    g.velocity[d] = v[d];
  }
  w.rebuild_needed = true;
  w.update_walls_now();
  return Status::success();
}

namespace {
Status check_sphere(const World::Impl& w, const SphereDef& d) {
  const WorldConfig& c = w.config;
  Status s = check_range("sphere.radius", d.radius, 0.0, Bound::open, 1.0, Bound::closed);
  if (s.ok())
    s = check_range("sphere.position.x", d.position.x, c.domain_min.x, Bound::closed, c.domain_max.x, Bound::closed);
  if (s.ok())
    s = check_range("sphere.position.y", d.position.y, c.domain_min.y, Bound::closed, c.domain_max.y, Bound::closed);
  if (s.ok())
    s = check_range("sphere.position.z", d.position.z, c.domain_min.z, Bound::closed, c.domain_max.z, Bound::closed);
  if (s.ok()) s = detail::check_finite_vec("sphere.velocity", d.velocity, 1e4);
  if (s.ok()) s = detail::check_finite_vec("sphere.angular_velocity", d.angular_velocity, 1e7);
  if (s.ok()) s = check_material(w, "sphere.material", d.material);
  return s;
}

/// Appends a checked sphere.
ParticleId push_sphere(World::Impl& w, const SphereDef& d) {
  w.drop_images();  // a quarter wedge's images sit at the store's tail: the next rebuild makes them again
  detail::ParticleStore& p = w.store;
  const double mass = w.materials[d.material.value].density * (4.0 / 3.0) * M_PI * d.radius * d.radius * d.radius;
  p.pos_x.push_back(d.position.x);
  p.pos_y.push_back(d.position.y);
  p.pos_z.push_back(d.position.z);
  p.vel_x.push_back(d.velocity.x);
  p.vel_y.push_back(d.velocity.y);
  p.vel_z.push_back(d.velocity.z);
  p.omega_x.push_back(d.angular_velocity.x);
  p.omega_y.push_back(d.angular_velocity.y);
  p.omega_z.push_back(d.angular_velocity.z);
  p.force_x.push_back(0.0);
  p.force_y.push_back(0.0);
  p.force_z.push_back(0.0);
  p.contact_x.push_back(0.0);
  p.contact_y.push_back(0.0);
  p.contact_z.push_back(0.0);
  p.torque_x.push_back(0.0);
  p.torque_y.push_back(0.0);
  p.torque_z.push_back(0.0);
  p.radius.push_back(d.radius);
  p.mass.push_back(mass);
  p.inv_mass.push_back(1.0 / mass);
  p.inv_inertia.push_back(1.0 / (0.4 * mass * d.radius * d.radius));
  p.ref_x.push_back(d.position.x);
  p.ref_y.push_back(d.position.y);
  p.ref_z.push_back(d.position.z);
  p.material.push_back(d.material.value);
  const std::uint32_t id = w.next_particle_id++;
  p.id.push_back(id);
  w.index_of_id.push_back(static_cast<std::int64_t>(p.size() - 1));
  w.unchecked_particles.push_back(id);  // against walls and neighbours before its first step
  w.rebuild_needed = true;
  w.forces_valid = false;
  w.tables_dirty = true;  // the smallest particle may have changed: re-check the time step
  return ParticleId{id};
}

Status check_id_space(const World::Impl& w, std::size_t more) {
  if (w.config.quarter_wedge) {  // an image's id is its particle's | k << 30
    if (more <= std::size_t{World::Impl::kSourceIdMask} - w.next_particle_id) return Status::success();
    return Status::error(StatusCode::invalid_state, "particle id space exhausted (2^30 - 1 ids in a quarter wedge)");
  }
  if (more <= std::size_t{~std::uint32_t{0}} - w.next_particle_id) return Status::success();
  return Status::error(StatusCode::invalid_state, "particle id space exhausted (2^32 - 1 ids)");
}

/// ids[k] in the world and none twice; `seen` is scratch by stable id
Status check_ids(const World::Impl& w, std::span<const ParticleId> ids, const char* name) {
  std::vector<std::uint8_t> seen(w.index_of_id.size(), 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const std::uint32_t id = ids[k].value;
    if (id >= w.index_of_id.size() || w.index_of_id[id] < 0)
      return Status::error(StatusCode::invalid_parameter, std::string("parameter '") + name + "[" + std::to_string(k) +
                                                              "]' = " + std::to_string(id) +
                                                              " names no particle in the world");
    if (seen[id]++)
      return Status::error(StatusCode::invalid_parameter, std::string("parameter '") + name + "[" + std::to_string(k) +
                                                              "]' = " + std::to_string(id) + " is given twice");
  }
  return Status::success();
}
}  // namespace

Result<ParticleId> World::add_sphere(const SphereDef& d) noexcept {
  return guarded([&]() -> Result<ParticleId> {
    Impl& w = *impl_;
    if (Status s = check_sphere(w, d); !s.ok()) return s;
    if (Status s = check_id_space(w, 1); !s.ok()) return s;
    return push_sphere(w, d);
  });
}

Result<ParticleId> World::add_spheres(std::span<const SphereDef> spheres) noexcept {
  return guarded([&]() -> Result<ParticleId> {
    Impl& w = *impl_;
    if (spheres.empty()) return Status::error(StatusCode::invalid_parameter, "parameter 'spheres' is empty");
    for (std::size_t i = 0; i < spheres.size(); ++i)
      if (Status s = check_sphere(w, spheres[i]); !s.ok()) {
        s.message = "sphere " + std::to_string(i) + ": " + s.message;
        return s;
      }
    if (Status s = check_id_space(w, spheres.size()); !s.ok()) return s;
    // everything a sphere appends to is reserved first: no allocation can fail halfway through
    w.store.for_each_column([&](auto& column) { column.reserve(column.size() + spheres.size()); });
    w.index_of_id.reserve(w.index_of_id.size() + spheres.size());
    w.unchecked_particles.reserve(w.unchecked_particles.size() + spheres.size());
    const ParticleId first = push_sphere(w, spheres[0]);
    for (std::size_t i = 1; i < spheres.size(); ++i) (void)push_sphere(w, spheres[i]);
    return first;
  });
}

Status World::remove_particles(std::span<const ParticleId> ids) noexcept {
  return guarded([&]() -> Status {
    Impl& w = *impl_;
    if (Status s = check_ids(w, ids, "ids"); !s.ok()) return s;
    if (ids.empty()) return Status::success();
    w.removal_requested.resize(w.index_of_id.size(), 0);
    for (ParticleId id : ids) w.removal_requested[id.value] = 1;
    w.removal_pending = true;
    if (w.forces_valid) {  // rows exist: a rebuild takes the particles out and ends their contacts
      // the rest's forces again before the next step (no time passes); set first, so that a rebuild
      // stopped by an exception still leaves the next advance to rebuild and evaluate
      w.forces_valid = false;
      w.rebuild_needed = true;
      w.rebuild();
    } else {
      (void)w.remove_leaving_particles();
      w.rebuild_needed = true;
    }
    return Status::success();
  });
}

std::uint64_t World::removed_particles() const noexcept { return impl_->removed_count; }

Status World::set_velocities(std::span<const ParticleId> ids, std::span<const Vec3> velocities,
                             std::span<const Vec3> angular_velocities) noexcept {
  return guarded([&]() -> Status {
    Impl& w = *impl_;
    if (Status s = detail::check_entries("velocities", velocities.size(), "ids", ids.size()); !s.ok()) return s;
    if (Status s = detail::check_entries("angular_velocities", angular_velocities.size(), "ids", ids.size(), true);
        !s.ok())
      return s;
    if (Status s = check_ids(w, ids, "ids"); !s.ok()) return s;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (Status s = detail::check_finite_vec("velocities[" + std::to_string(k) + "]", velocities[k], 1e4); !s.ok())
        return s;
      if (!angular_velocities.empty())
        if (Status s =
                detail::check_finite_vec("angular_velocities[" + std::to_string(k) + "]", angular_velocities[k], 1e7);
            !s.ok())
          return s;
    }
    detail::ParticleStore& p = w.store;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto i = static_cast<std::size_t>(w.index_of_id[ids[k].value]);
      p.vel_x[i] = velocities[k].x, p.vel_y[i] = velocities[k].y, p.vel_z[i] = velocities[k].z;
      if (!angular_velocities.empty())
        p.omega_x[i] = angular_velocities[k].x, p.omega_y[i] = angular_velocities[k].y,
        p.omega_z[i] = angular_velocities[k].z;
    }
    return Status::success();
  });
}

Status World::set_positions(std::span<const ParticleId> ids, std::span<const Vec3> positions) noexcept {
  return guarded([&]() -> Status {
    Impl& w = *impl_;
    const WorldConfig& c = w.config;
    if (Status s = detail::check_entries("positions", positions.size(), "ids", ids.size()); !s.ok()) return s;
    if (Status s = check_ids(w, ids, "ids"); !s.ok()) return s;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::string at = "positions[" + std::to_string(k) + "]";
      Status s = check_range(at + ".x", positions[k].x, c.domain_min.x, Bound::closed, c.domain_max.x, Bound::closed);
      if (s.ok())
        s = check_range(at + ".y", positions[k].y, c.domain_min.y, Bound::closed, c.domain_max.y, Bound::closed);
      if (s.ok())
        s = check_range(at + ".z", positions[k].z, c.domain_min.z, Bound::closed, c.domain_max.z, Bound::closed);
      if (!s.ok()) return s;
    }
    detail::ParticleStore& p = w.store;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const auto i = static_cast<std::size_t>(w.index_of_id[ids[k].value]);
      p.pos_x[i] = positions[k].x, p.pos_y[i] = positions[k].y, p.pos_z[i] = positions[k].z;
      w.unchecked_particles.push_back(ids[k].value);  // against walls and neighbours at the next advance
    }
    if (!ids.empty()) {
      w.rebuild_needed = true;
      w.forces_valid = false;
      ++w.contacts_version;  // views name positions that moved: made again
    }
    return Status::success();
  });
}

Result<ParticleId> World::add_spheres(std::span<const Vec3> positions, std::span<const double> radii,
                                      MaterialId material) noexcept {
  if (Status s = detail::check_entries("radii", radii.size(), "positions", positions.size()); !s.ok()) return s;
  if (positions.empty()) return Status::error(StatusCode::invalid_parameter, "parameter 'positions' is empty");
  Result<ParticleId> first = Status::error(StatusCode::internal_error, "unreachable");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    Result<ParticleId> r = add_sphere({positions[i], radii[i], {}, {}, material});
    if (!r.ok()) {
      Status s = r.status();
      s.message = "sphere " + std::to_string(i) + ": " + s.message;
      return s;
    }
    if (i == 0) first = r;
  }
  return first;
}

Status World::set_velocity(ParticleId id, const Vec3& v, const Vec3& w) noexcept {
  const std::int64_t i = index_of(id);
  if (i < 0)
    return Status::error(StatusCode::invalid_parameter,
                         "parameter 'id' = " + std::to_string(id.value) + " names no particle in the world");
  if (Status s = detail::check_finite_vec("velocity", v, 1e4); !s.ok()) return s;
  if (Status s = detail::check_finite_vec("angular_velocity", w, 1e7); !s.ok()) return s;
  detail::ParticleStore& p = impl_->store;
  const auto k = static_cast<std::size_t>(i);
  p.vel_x[k] = v.x;
  p.vel_y[k] = v.y;
  p.vel_z[k] = v.z;
  p.omega_x[k] = w.x;
  p.omega_y[k] = w.y;
  p.omega_z[k] = w.z;
  return Status::success();
}

ObserverId World::add_observer(Observer o) noexcept {
  Impl& w = *impl_;
  ObserverId id{w.next_observer_id++};
  try {
    o.every_n_steps = std::max<std::uint64_t>(1, o.every_n_steps);
    auto e = std::make_shared<Impl::ObserverEntry>();
    e->observer = std::move(o);
    e->id = id.value;
    w.observers.push_back(std::move(e));
  } catch (...) {  // out of memory: not added; an id no observer has (remove_observer refuses it)
    id.value = ~std::uint32_t{0};
  }
  return id;
}

Status World::remove_observer(ObserverId id) noexcept {
  for (const auto& e : impl_->observers)
    if (e->id == id.value && !e->removed) {
      e->removed = true;  // skipped from now on, erased after the current (or the next) round of calls
      return Status::success();
    }
  return Status::error(StatusCode::invalid_parameter, "parameter 'id' = " + std::to_string(id.value) +
                                                          " names no observer (never added, or removed before)");
}

int World::thread_count() const noexcept { return impl_->threads; }

Status World::set_thread_count(int threads) noexcept {
  if (Status s = check_range("thread_count", threads, 1, Bound::closed, 1024, Bound::closed); !s.ok()) return s;
  return guarded([&]() -> Status {
    impl_->make_arena(threads);
    return Status::success();
  });
}

ParticleView World::particles() const noexcept {
  const detail::ParticleStore& p = impl_->store;
  const std::size_t n = impl_->real_count();  // not a quarter wedge's images
  auto first = [n](const auto& c) { return std::span(c.data(), n); };
  return {first(p.id),      first(p.pos_x),   first(p.pos_y),   first(p.pos_z),   first(p.vel_x),   first(p.vel_y),
          first(p.vel_z),   first(p.omega_x), first(p.omega_y), first(p.omega_z), first(p.force_x), first(p.force_y),
          first(p.force_z), first(p.radius),  first(p.mass),    first(p.material)};
}

std::span<const LostParticle> World::lost_particles() const noexcept { return impl_->lost; }

std::int64_t World::index_of(ParticleId id) const noexcept {
  return id.value < impl_->index_of_id.size() ? impl_->index_of_id[id.value] : -1;
}

std::uint64_t World::step() const noexcept { return impl_->step; }
double World::time() const noexcept { return static_cast<double>(impl_->step) * time_step(); }

double World::time_step() const noexcept { return impl_->time_step_now(); }

double World::steps_per_quarter_period() const noexcept {
  const double dt = time_step();
  return dt > 0.0 && impl_->store.size() > 0 ? impl_->quarter_period_min() / dt : 0.0;
}

std::vector<std::string> World::warnings() const { return impl_->warnings; }
PhaseTimes World::phase_times() const noexcept { return impl_->phase; }
OverlapStatistics World::overlap_statistics() const noexcept { return impl_->overlaps; }
std::string World::kernel_path_name() const { return impl_->kernels->name; }

std::uint64_t World::state_hash() const noexcept {
  const Impl& w = *impl_;
  const detail::ParticleStore& p = w.store;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over 64-bit words
  auto mix = [&h](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (v >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (std::size_t id = 0; id < w.index_of_id.size(); ++id) {
    const std::int64_t i = w.index_of_id[id];
    if (i < 0) continue;
    mix(id);
    for (const auto* col :
         {&p.pos_x, &p.pos_y, &p.pos_z, &p.vel_x, &p.vel_y, &p.vel_z, &p.omega_x, &p.omega_y, &p.omega_z})
      mix(std::bit_cast<std::uint64_t>((*col)[static_cast<std::size_t>(i)]));
  }
  return h;
}

}  // namespace dem
