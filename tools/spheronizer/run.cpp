#include "run.hpp"

#include "size_distribution.hpp"

#include "atomic_file.hpp"
#include "liggghts_dump.hpp"
#include "restart_file.hpp"
#include "vtu.hpp"

#include <chrono>
#include <cstddef>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <sstream>
#include <utility>

namespace spheronizer {

namespace {
using Clock = std::chrono::steady_clock;

constexpr double kBelowPlate = 0.01;  ///< the domain's floor under the groove floor [m]

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}
}  // namespace

dem::Result<Vessel> build_vessel(const Config& c) {
  dem::WorldConfig wc;
  const double R = c.vessel_radius;
  // pellets that fall through a plate-wall gap leave the domain below the plate: counted as lost
  wc.domain_min = {-R - 0.01, -R - 0.01, -c.groove_depth - kBelowPlate};
  wc.domain_max = {R + 0.01, R + 0.01, c.lid_height + 0.01};
  wc.thread_count = c.threads;
  wc.steps_per_quarter_period = c.steps_per_quarter_period;
  wc.time_step = c.time_step;
  // a loaded state the user runs anyway (run.initial_state_check = "warn") is not refused by the
  // engine's own check of new spheres either; its findings become warnings
  wc.allow_initial_overlaps = c.initial_state_check == "warn";
  wc.max_initial_overlap_fraction = c.initial_state_max_overlap;
  // spun-up REF, 2 threads, ns per particle-step: skin 1 mm 88, 2 mm 80, 3 mm 77, 4 mm 83 (the
  // fast pellets near the plate use up a small skin in a few steps); the skin never changes a result
  wc.skin = c.skin >= 0.0 ? c.skin : 1.5 * c.pellet_radius;
  if (c.skin_frame) wc.skin_frame_axis = {0.0, 0.0, 1.0};
  wc.quarter_wedge = c.quarter_wedge;
  // the fold margin fixed by the pellet, not by time.skin (free on a continuation: folds change bits)
  wc.quarter_wedge_margin = 1.5 * c.pellet_radius;
  wc.air_drag.enabled = c.air_drag;
  wc.air_drag.density = c.air_density;
  wc.air_drag.viscosity = c.air_viscosity;  // the vessel's axis: every wall is symmetric about it
  auto w = dem::World::create(wc);
  if (!w) return w.status();
  Vessel v{std::move(w).value(), {}, {}, {}, 0, 0, {}, c.quarter_wedge};
  // three materials: the pellets, the bowl's wall with the lid, the plate; each pellet-surface
  // pair its own law (config.hpp: resolved_law, from [pair.*] or the [process] / [material] keys)
  dem::MaterialDef pellet;
  pellet.density = c.density;
  pellet.contact = resolved_law(c, Pair::particle_particle);
  auto mp = v.world.add_material(pellet);
  if (!mp) return mp.status();
  const dem::MaterialDef surface = pellet;  // the surfaces' own laws are set per pair below
  auto mw = v.world.add_material(surface);
  if (!mw) return mw.status();
  if (dem::Status s = v.world.set_contact_law(*mp, *mw, resolved_law(c, Pair::particle_wall)); !s.ok()) return s;
  auto mplate = v.world.add_material(surface);
  if (!mplate) return mplate.status();
  if (dem::Status s = v.world.set_contact_law(*mp, *mplate, resolved_law(c, Pair::particle_plate)); !s.ok()) return s;
  const double omega = c.plate_rpm * 2.0 * M_PI / 60.0;
  dem::Result<dem::WallId> plate = dem::Status::error(dem::StatusCode::internal_error, "no plate");
  if (c.plate == PlateKind::hatched) {
    dem::HatchedPlateDef d;
    d.center = {0, 0, -c.groove_depth};  // analysis height z = 0 at the stud tops
    d.radius = R - c.plate_gap;
    d.stud_size = c.stud;
    d.groove_width = c.groove;
    d.groove_depth = c.groove_depth;
    d.angular_velocity = 0.0;  // starts at rest for settling
    d.material = *mplate;
    plate = v.world.add_hatched_plate(d);
  } else if (c.plate == PlateKind::flat) {
    plate = v.world.add_disk_wall({{0, 0, 0}, {0, 0, 1}, R - c.plate_gap, 0.0, {}, *mplate});
  } else {
    dem::MeshWallDef d;
    d.stl_path = c.plate_stl.c_str();
    d.stl_scale = c.plate_stl_scale;
    d.offset = {0.0, 0.0, c.plate_stl_dz};
    d.material = *mplate;
    d.contact = c.mesh_contact;
    plate = v.world.add_mesh_wall(d);
  }
  (void)omega;
  if (!plate) return plate.status();
  v.plate = *plate;
  // the bowl's wall goes on below the plate down to the domain's floor: a pellet pressed into the
  // plate-wall corner until its centre passes the plate's rim (the REF contacts are soft: 1200 g at
  // 1500 rpm reaches wall overlaps of 2.3 radii) is still held inside the vessel; one that ends up
  // under the plate is pushed back up by the groove floor (counted tunnelled), one in a gap falls
  // out of the domain (counted lost). Ending the wall at the groove floor let such a centre fly out
  // sideways (the 10 s long run lost a pellet at r = 173 mm, z = -11.5 mm).
  const double wall_bottom = -c.groove_depth - kBelowPlate;
  auto cyl = v.world.add_cylinder_wall({{0, 0, wall_bottom}, {0, 0, 1}, R, c.lid_height - wall_bottom, 0.0, *mw});
  if (!cyl) return cyl.status();
  v.cylinder = *cyl;
  auto lid = v.world.add_disk_wall({{0, 0, c.lid_height}, {0, 0, -1}, R, 0.0, {}, *mw});
  if (!lid) return lid.status();
  v.lid = *lid;
  v.pellet_mass = c.density * 4.0 / 3.0 * M_PI * std::pow(c.pellet_radius, 3);
  const double load = c.quarter_wedge ? 0.25 * c.load_kg : c.load_kg;  // the wedge holds a quarter
  v.requested_particles = static_cast<std::uint64_t>(std::llround(load / v.pellet_mass));
  if (c.size_distribution != "constant") {  // radii by mass, from a stream of their own (the seed's + 1)
    std::mt19937_64 rng(static_cast<std::uint64_t>(c.seed) + 0x5157ull);
    v.fill_radii = radii_for_load(RadiusDistribution(c), load, c.density, rng);
    v.requested_particles = v.fill_radii.size();
  }
  return v;
}

dem::Status fill(Vessel& v, const Config& c) {
  const double r = v.fill_radii.empty() ? c.pellet_radius : RadiusDistribution(c).r_max();
  const double a = 2.1 * r;  // lattice spacing: 5 % clearance of the largest pellets
  const double rmax = c.vessel_radius - 1.5 * r;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> jitter(-0.02 * r, 0.02 * r);
  std::uint64_t n = 0;
  const int half = static_cast<int>(rmax / a) + 1;
  std::vector<std::pair<double, double>> sites;
  for (int k = 0; n < v.requested_particles; ++k) {
    const double z = 1.5 * r + k * a;
    if (z > c.lid_height - 1.5 * r)
      return dem::Status::error(
          dem::StatusCode::invalid_parameter,
          "key 'process.LOAD': " + std::to_string(v.requested_particles) + " pellets do not fit below the lid");
    sites.clear();
    for (int j = -half; j <= half; ++j)
      for (int i = -half; i <= half; ++i) {
        const double x = i * a + (k % 2) * 0.5 * a, y = j * a;
        if (std::hypot(x, y) > rmax) continue;
        // the wedge's sites, half a spacing from its sides: a site and the quarter-turn image of one
        // by the other side are then a spacing apart
        if (c.quarter_wedge && !(x >= 0.5 * a && y >= 0.5 * a)) continue;
        sites.emplace_back(x, y);
      }
    // the layer's sites in a random order (Fisher-Yates on the fill's stream from run.seed): a layer the load fills
    // only in part is spread over the whole plate, not a half disc, so the bed starts as round as the vessel, in the
    // whole vessel as in the wedge
    for (std::size_t m = sites.size(); m > 1; --m) std::swap(sites[m - 1], sites[rng() % m]);
    for (const auto& [x, y] : sites) {
      if (n == v.requested_particles) break;
      const double ri = v.fill_radii.empty() ? r : v.fill_radii[n];
      auto id = v.world.add_sphere({{x + jitter(rng), y + jitter(rng), z}, ri, {}, {}, dem::MaterialId{0}});
      if (!id) return id.status();
      ++n;
    }
  }
  return dem::Status::success();
}

namespace {
CollisionClass class_of(const dem::ContactView& c, const Vessel& v) {
  if (c.kind == dem::ContactKind::particle_particle) return CollisionClass::particle;
  if (c.wall == v.plate) return CollisionClass::plate;
  if (c.wall == v.lid) return CollisionClass::lid;
  return CollisionClass::wall;
}

void json_pair(std::ostream& o, const char* key, const MeanStd& m) {
  o << "{\"mean\": " << m.mean << ", \"std\": " << m.std << ", \"n\": " << m.n << "}";
  (void)key;
}
}  // namespace

SpinUpCheck spin_up_check(const std::vector<double>& window_means, double spun_s, double spinup_min_s,
                          double spinup_max_s) {
  const std::size_t k = window_means.size();
  bool plateau = false;
  if (k >= 3) {
    const double m = window_means[k - 1];
    plateau = std::abs(window_means[k - 2] - m) < 0.03 * std::abs(m) &&
              std::abs(window_means[k - 3] - m) < 0.03 * std::abs(m);
  }
  SpinUpCheck r;
  r.done = (spun_s >= spinup_min_s && plateau) || spun_s >= spinup_max_s;
  r.steady = r.done && plateau;
  return r;
}

dem::Status check_initial_state(const DumpFrame& f, const Config& c,
                                const std::function<void(const std::string&)>& warn) {
  const std::string where = "run.initial_state '" + c.initial_state + "'";
  const double tol = c.initial_state_radius_tolerance, depth = c.initial_state_max_overlap;
  const RadiusDistribution sizes(c);
  const double r_lo = (1.0 - tol) * sizes.r_min(), r_hi = (1.0 + tol) * sizes.r_max();
  // the plate's lowest surface (the groove floor of a hatched or STL plate) and the lid
  const double floor_z = c.plate == PlateKind::flat  ? 0.0
                         : c.plate == PlateKind::stl ? c.plate_stl_dz  // a file's floor at z = 0, shifted
                                                     : -c.groove_depth;
  std::vector<std::string> problems;
  std::uint64_t count = 0;
  auto problem = [&](const std::string& text) {
    if (++count <= 20) problems.push_back(text);
  };
  auto mm = [](double x) { return dem_tools::shortest_decimal(std::round(x * 1e7) / 1e4); };
  for (std::size_t i = 0; i < f.atoms.size(); ++i) {
    const DumpAtom& a = f.atoms[i];
    const std::string atom = "atom " + std::to_string(a.id);
    if (i > 0 && f.atoms[i - 1].id == a.id) problem(atom + ": the id appears twice");
    if (!(a.radius >= r_lo && a.radius <= r_hi))
      problem(atom + ": radius " + mm(a.radius) + " mm is outside " +
              std::string(sizes.kind() == "constant" ? "PS" : "the [size] radii") + " +- " +
              dem_tools::shortest_decimal(100 * tol) + " % = [" + mm(r_lo) + ", " + mm(r_hi) +
              "] mm (run.initial_state_radius_tolerance)");
    const double z = a.position.z + c.initial_state_dz, rr = std::hypot(a.position.x, a.position.y);
    if (rr > c.vessel_radius)
      problem(atom + ": centre outside the vessel (r = " + mm(rr) + " mm > " + mm(c.vessel_radius) + " mm)");
    else if (c.vessel_radius - rr < (1.0 - depth) * a.radius)
      problem(atom + ": overlaps the cylinder by more than " + dem_tools::shortest_decimal(depth) +
              " of its radius (r = " + mm(rr) + " mm)");
    if (z < floor_z)
      problem(atom + ": centre below the plate (z = " + mm(z) + " mm, the plate's floor at " + mm(floor_z) + " mm)");
    else if (z - floor_z < (1.0 - depth) * a.radius)
      problem(atom + ": overlaps the plate's floor by more than " + dem_tools::shortest_decimal(depth) +
              " of its radius (z = " + mm(z) + " mm)");
    if (z > c.lid_height - (1.0 - depth) * a.radius)
      problem(atom + ": " + (z > c.lid_height ? "centre above the lid" : "overlaps the lid") + " (z = " + mm(z) +
              " mm)");
  }
  // pairs overlapping deeper than `depth` of the smaller radius: a uniform grid of the largest diameter
  double r_max = 0;
  for (const DumpAtom& a : f.atoms) r_max = std::max(r_max, std::isfinite(a.radius) ? a.radius : 0.0);
  if (r_max > 0 && f.atoms.size() > 1) {
    const double cell = 2.0 * r_max;
    std::map<std::array<std::int64_t, 3>, std::vector<std::size_t>> grid;
    auto key = [&](const DumpAtom& a) {
      return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(a.position.x / cell)),
                                         static_cast<std::int64_t>(std::floor(a.position.y / cell)),
                                         static_cast<std::int64_t>(std::floor(a.position.z / cell))};
    };
    for (std::size_t i = 0; i < f.atoms.size(); ++i) {  // atoms far outside are reported above
      const dem::Vec3& x = f.atoms[i].position;
      if (std::abs(x.x) < 1e3 && std::abs(x.y) < 1e3 && std::abs(x.z) < 1e3) grid[key(f.atoms[i])].push_back(i);
    }
    for (const auto& [k, members] : grid)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto other = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
            if (other == grid.end()) continue;
            for (std::size_t i : members)
              for (std::size_t j : other->second) {
                if (j <= i || count > 100000) continue;  // enough to refuse it (and no N^2 on a pile)
                const DumpAtom &a = f.atoms[i], &b = f.atoms[j];
                const double d = std::sqrt((a.position.x - b.position.x) * (a.position.x - b.position.x) +
                                           (a.position.y - b.position.y) * (a.position.y - b.position.y) +
                                           (a.position.z - b.position.z) * (a.position.z - b.position.z));
                const double overlap = a.radius + b.radius - d, r_small = std::min(a.radius, b.radius);
                if (overlap > depth * r_small)
                  problem("atoms " + std::to_string(a.id) + " and " + std::to_string(b.id) + " overlap by " +
                          dem_tools::shortest_decimal(std::round(100.0 * overlap / r_small)) +
                          " % of the smaller radius (more than run.initial_state_max_overlap = " +
                          dem_tools::shortest_decimal(depth) + ")");
              }
          }
  }
  if (count == 0) return dem::Status::success();
  std::string text = where + ": " + std::to_string(count) + " pellet" + (count > 1 ? "s are" : " is") +
                     " not a valid start (" + std::to_string(f.atoms.size()) + " atoms):";
  for (const std::string& p : problems) text += "\n  " + p;
  if (count > problems.size()) text += "\n  ... and " + std::to_string(count - problems.size()) + " more";
  if (c.initial_state_check == "warn") {
    warn("warning: " + text + "\n(run.initial_state_check = \"warn\": running anyway)");
    return dem::Status::success();
  }
  return dem::Status::error(dem::StatusCode::invalid_parameter,
                            text + "\n(set run.initial_state_check = \"warn\" to run it anyway)");
}

namespace {
/// Whether every atom's quarter-turn copy (x, y) -> (-y, x), with its velocity and spin turned the
/// same way, its z, vz, wz and radius, is in the frame bit for bit (so all three are).
bool four_fold_symmetric(const DumpFrame& f) {
  if (f.atoms.size() % 4 != 0) return false;
  auto key = [](const DumpAtom& a) {
    return std::array<double, 10>{a.position.x,         a.position.y, a.position.z,         a.velocity.x,
                                  a.velocity.y,         a.velocity.z, a.angular_velocity.x, a.angular_velocity.y,
                                  a.angular_velocity.z, a.radius};
  };
  std::vector<std::array<double, 10>> all;  // finite: read_liggghts_dump refuses anything else
  all.reserve(f.atoms.size());
  for (const DumpAtom& a : f.atoms) all.push_back(key(a));
  std::sort(all.begin(), all.end());
  for (const std::array<double, 10>& k : all) {
    const std::array<double, 10> turned{-k[1], k[0], k[2], -k[4], k[3], k[5], -k[7], k[6], k[8], k[9]};
    if (!std::binary_search(all.begin(), all.end(), turned)) return false;
  }
  return true;
}
}  // namespace

dem::Status load_initial_state(Vessel& v, const Config& c, const std::function<void(const std::string&)>& warn) {
  auto frames = read_liggghts_dump(c.initial_state);
  if (!frames) return frames.status();
  const DumpFrame& f = frames->back();  // the last frame of the file
  if (f.atoms.empty())
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "run.initial_state '" + c.initial_state + "': its last frame has no atoms");
  if (dem::Status s = check_initial_state(f, c, warn); !s.ok()) return s;
  // a four-fold state (each atom's three quarter-turn copies in it, exactly: a wedge's own, or any
  // symmetric start) gives the wedge its quarter whole; any other loses the pellets near the sides
  const bool four_fold = c.quarter_wedge && four_fold_symmetric(f);
  std::uint64_t near_sides = 0;
  for (const DumpAtom& a : f.atoms) {
    const dem::Vec3 x{a.position.x, a.position.y, a.position.z + c.initial_state_dz};
    // the wedge takes the quarter x > 0, y >= 0 of a whole vessel's state, without the pellets
    // within their radius of its sides: the other side's pellets' quarter-turn images would overlap them
    if (c.quarter_wedge && !(x.x > 0.0 && x.y >= 0.0)) continue;
    if (c.quarter_wedge && !four_fold && (x.x < a.radius || x.y < a.radius)) {
      ++near_sides;
      continue;
    }
    auto id = v.world.add_sphere({x, a.radius, a.velocity, a.angular_velocity, dem::MaterialId{0}});
    if (!id)
      return dem::Status::error(id.status().code, "run.initial_state '" + c.initial_state + "', atom " +
                                                      std::to_string(a.id) + ": " + id.status().message);
  }
  if (near_sides > 0)
    warn("warning: run.initial_state '" + c.initial_state + "' in the quarter wedge: " + std::to_string(near_sides) +
         " pellets within their radius of the wedge's sides were left out (the other side's images would overlap "
         "them)");
  return dem::Status::success();
}

namespace {
/// Where a run stands: enough to continue it from a restart file with the same bits.
struct RunState {
  int phase = 0;  // 0 settling, 1 spin-up, 2 averaging, 3 done
  double spin_start = 0;
  std::uint64_t average_start = 0;
  double average_t0 = 0;
  int snapshot = 0;
  bool steady = false;
  double steady_time = 0;
  std::uint64_t steps = 0;
};
/// The plate's drive per averaging block: the torque the drive holds against the pellets (minus
/// the axial torque they exert on the plate, dem::WallLoad) and the power it puts into them, summed
/// over every step of the block.
struct PlateDrive {
  std::uint64_t samples = 0;
  double torque_sum = 0.0, power_sum = 0.0;  ///< sums of per-step values [N m], [W]
};
/// What a restart's payload holds, in order (its hash is checked before anything is parsed).
constexpr const char* kRestartLayout =
    "RunState{int phase; double spin_start; u64 average_start; double average_t0; int snapshot; bool steady; "
    "double steady_time; u64 steps} as bytes; u64 n + n doubles window_means; u64 n + n (double t, u32 len, name) "
    "pvd entries; PoloidalFields x blocks; CollisionStatistics x blocks; PoloidalFields; CollisionStatistics; "
    "PlateDrive{u64 samples; double torque_sum, power_sum} x blocks; World::write_state";
}  // namespace

dem::Status write_spun_up_state(const std::string& path, const Vessel& v) {
  const dem::Result<double> angle = v.world.wall_angle(v.plate);  // a flat disk keeps none: it needs none
  const double a = angle.ok() ? -*angle : 0.0, ca = std::cos(a), sa = std::sin(a);
  const dem::ParticleView p = v.world.particles();
  const std::size_t n = p.size(), copies = v.quarter_wedge ? 4 : 1;
  std::vector<std::uint32_t> id(n * copies);
  std::vector<double> x(n * copies), y(n * copies), vx(n * copies), vy(n * copies), wx(n * copies), wy(n * copies);
  std::vector<double> z(n * copies), vz(n * copies), wz(n * copies), radius(n * copies);
  for (std::size_t i = 0; i < n; ++i) {
    double xi = ca * p.pos_x[i] - sa * p.pos_y[i], yi = sa * p.pos_x[i] + ca * p.pos_y[i];
    double vxi = ca * p.vel_x[i] - sa * p.vel_y[i], vyi = sa * p.vel_x[i] + ca * p.vel_y[i];
    double wxi = ca * p.omega_x[i] - sa * p.omega_y[i], wyi = sa * p.omega_x[i] + ca * p.omega_y[i];
    for (std::size_t k = 0; k < copies; ++k) {  // copy k: k quarter turns, (x, y) -> (-y, x) each
      const std::size_t j = i * copies + k;
      id[j] = static_cast<std::uint32_t>(copies * p.id[i] + k);
      x[j] = xi, y[j] = yi, vx[j] = vxi, vy[j] = vyi, wx[j] = wxi, wy[j] = wyi;
      z[j] = p.pos_z[i], vz[j] = p.vel_z[i], wz[j] = p.omega_z[i], radius[j] = p.radius[i];
      xi = -std::exchange(yi, xi), vxi = -std::exchange(vyi, vxi), wxi = -std::exchange(wyi, wxi);
    }
  }
  dem::ParticleView turned;
  turned.id = id, turned.pos_x = x, turned.pos_y = y, turned.pos_z = z, turned.vel_x = vx, turned.vel_y = vy;
  turned.vel_z = vz, turned.omega_x = wx, turned.omega_y = wy, turned.omega_z = wz, turned.radius = radius;
  return write_liggghts_dump(path, turned, v.world.step(), 0.0);
}

dem::Result<RunResult> run(const Config& c, const std::function<void(const std::string&)>& progress,
                           const std::vector<FrameObserver>& frames) {
  const auto wall0 = Clock::now();
  auto built = build_vessel(c);
  if (!built) return built.status();
  Vessel v = std::move(built).value();
  dem::World& w = v.world;
  const double R = c.vessel_radius;
  const PoloidalGrid grid(c.cell, R, c.lid_height);
  PoloidalFields fields(grid);
  CollisionStatistics collisions(grid, R, c.breakage_force);
  PvdSeries series(c.out_dir + "/particles.pvd");
  // the same statistics per averaging block, for block-averaged standard errors
  std::vector<PoloidalFields> block_fields(static_cast<std::size_t>(c.blocks), PoloidalFields(grid));
  std::vector<CollisionStatistics> block_collisions(static_cast<std::size_t>(c.blocks),
                                                    CollisionStatistics(grid, R, c.breakage_force));
  std::vector<PlateDrive> block_drive(static_cast<std::size_t>(c.blocks));
  RunState st;
  std::vector<double> window_means;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(c.out_dir + "/vtu", ec);
  // temporaries of an earlier run that was killed mid-write (name.tmp.<pid>, that process gone)
  for (const fs::path& dir : {fs::path(c.out_dir), fs::path(c.out_dir) / "vtu"})
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const auto at = name.rfind(".tmp.");
      if (at == std::string::npos || name.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
      if (!fs::exists("/proc/" + name.substr(at + 5))) fs::remove(e.path(), ec);
    }
  if (ec)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "key 'run.out_dir': cannot create '" + c.out_dir + "': " + ec.message());

  if (c.restart_from.empty()) {
    if (dem::Status s = c.initial_state.empty() ? fill(v, c) : load_initial_state(v, c, progress); !s.ok()) return s;
  } else {  // continue: the vessel is built the same way, the state comes from the file
    auto file = read_restart_file(c.restart_from, kRestartLayout);
    if (!file) return file.status();
    if (dem::Status s = check_continuation(*file, c, c.restart_from); !s.ok()) return s;
    std::istringstream in(std::move(file->payload));
    {  // read as bytes and checked before use (a bool of another value than 0 or 1 is not a bool)
      unsigned char raw[sizeof st];
      in.read(reinterpret_cast<char*>(raw), sizeof raw);
      const unsigned char steady = raw[offsetof(RunState, steady)];
      int phase = -1, snapshot = -1;
      std::memcpy(&phase, raw + offsetof(RunState, phase), sizeof phase);
      std::memcpy(&snapshot, raw + offsetof(RunState, snapshot), sizeof snapshot);
      if (!in || steady > 1 || phase < 0 || phase > 3 || snapshot < 0)
        return dem::Status::error(dem::StatusCode::invalid_parameter,
                                  "restart '" + c.restart_from + "': its run state is not valid");
      std::memcpy(static_cast<void*>(&st), raw, sizeof st);
    }
    std::uint64_t nw = 0, ne = 0;
    in.read(reinterpret_cast<char*>(&nw), sizeof nw);
    window_means.resize(in && nw < 1000000 ? nw : 0);
    in.read(reinterpret_cast<char*>(window_means.data()),
            static_cast<std::streamsize>(window_means.size() * sizeof(double)));
    in.read(reinterpret_cast<char*>(&ne), sizeof ne);
    std::vector<std::pair<double, std::string>> entries(in && ne < 1000000 ? ne : 0);
    for (auto& e : entries) {
      std::uint32_t len = 0;
      in.read(reinterpret_cast<char*>(&e.first), sizeof e.first);
      in.read(reinterpret_cast<char*>(&len), sizeof len);
      e.second.resize(in && len < 4096 ? len : 0);
      in.read(e.second.data(), static_cast<std::streamsize>(e.second.size()));
    }
    series.restore(std::move(entries));
    bool blocks_ok = true;
    for (auto& b : block_fields) blocks_ok = blocks_ok && b.read(in);
    for (auto& b : block_collisions) blocks_ok = blocks_ok && b.read(in);
    if (blocks_ok && fields.read(in) && collisions.read(in))
      in.read(reinterpret_cast<char*>(block_drive.data()),
              static_cast<std::streamsize>(block_drive.size() * sizeof(PlateDrive)));
    else
      blocks_ok = false;
    if (!in || !blocks_ok)
      return dem::Status::error(dem::StatusCode::invalid_parameter, "restart '" + c.restart_from + "': truncated");
    if (dem::Status s = w.read_state(in); !s.ok())
      return dem::Status::error(s.code, "restart '" + c.restart_from + "': " + s.message);
  }
  // the time step, the law table and the new spheres are checked here, before any phase loop
  if (const dem::StepStatus s0 = w.advance_steps(0); !s0.ok()) {
    if (!c.initial_state.empty() && c.restart_from.empty())  // the engine counts the file's atoms from 0
      return dem::Status::error(s0.status.code, "run.initial_state '" + c.initial_state + "': " + s0.status.message +
                                                    " (particle id k is the file's (k+1)-th atom in id order)");
    return s0.status;
  }
  for (const std::string& m : w.warnings()) progress("spheronizer: warning: " + m);  // the engine's own
  const double dt = w.time_step();
  for (const auto& [what, seconds] : std::initializer_list<std::pair<const char*, double>>{
           {"the spin-up's 0.05 s plateau window", 0.05}, {"time.average_s", c.average_s}})
    if (std::llround(seconds / dt) < 1)
      return dem::Status::error(dem::StatusCode::invalid_parameter,
                                "key 'time.dt': a step of " + dem_tools::shortest_decimal(dt) + " s leaves " + what +
                                    " (" + dem_tools::shortest_decimal(seconds) + " s) without a step");
  double r_min = INFINITY, r_max = 0;
  for (double r : w.particles().radius) r_min = std::min(r_min, r), r_max = std::max(r_max, r);
  progress(fmt("spheronizer: %.0f pellets (r = %.3g", static_cast<double>(w.particles().size()), 1e3 * r_min) +
           (r_max > r_min ? fmt("-%.3g", 1e3 * r_max) : std::string()) +
           fmt(" mm), dt = %.3g s, %.1f steps per stiffest quarter-period", dt, w.steps_per_quarter_period()));
  RunResult out;

  auto write_restart = [&]() -> dem::Status {
    {
      std::ostringstream f(std::ios::binary);
      st.steps = out.steps;
      f.write(reinterpret_cast<const char*>(&st), sizeof st);
      const std::uint64_t nw = window_means.size(), ne = series.entries().size();
      f.write(reinterpret_cast<const char*>(&nw), sizeof nw);
      f.write(reinterpret_cast<const char*>(window_means.data()), static_cast<std::streamsize>(nw * sizeof(double)));
      f.write(reinterpret_cast<const char*>(&ne), sizeof ne);
      for (const auto& [t, name] : series.entries()) {
        const auto len = static_cast<std::uint32_t>(name.size());
        f.write(reinterpret_cast<const char*>(&t), sizeof t);
        f.write(reinterpret_cast<const char*>(&len), sizeof len);
        f.write(name.data(), len);
      }
      for (const auto& b : block_fields) b.write(f);
      for (const auto& b : block_collisions) b.write(f);
      fields.write(f);
      collisions.write(f);
      f.write(reinterpret_cast<const char*>(block_drive.data()),
              static_cast<std::streamsize>(block_drive.size() * sizeof(PlateDrive)));
      if (dem::Status s = w.write_state(f); !s.ok()) return s;
      // atomic: a crash or a full disk never leaves half a restart; the last good one stays
      return write_restart_file(c.out_dir + "/restart.bin", c, kRestartLayout, f.view());
    }
  };
  out.steps = st.steps;

  // analysis observers: active in the averaging phase (registered on entering it, or on resume)
  auto block_of = [&](std::uint64_t step) {
    const std::uint64_t total = std::max<std::uint64_t>(1, std::llround(c.average_s / dt));
    const std::uint64_t k = (step - st.average_start) * static_cast<std::uint64_t>(c.blocks) / total;
    return static_cast<std::size_t>(std::min<std::uint64_t>(k, static_cast<std::uint64_t>(c.blocks - 1)));
  };
  auto start_observers = [&]() {
    w.add_observer({1, nullptr, [&](const dem::World&, std::span<const dem::ContactEvent> ev) {
                      for (const dem::ContactEvent& e : ev) {
                        if (e.type != dem::ContactEvent::Type::end || e.contact.start_step < st.average_start) continue;
                        const dem::Vec3 pk = e.contact.peak_position;
                        const double ft = e.contact.force_time;
                        for (CollisionStatistics* target : {&collisions, &block_collisions[block_of(e.step)]})
                          target->add(class_of(e.contact, v), std::hypot(pk.x, pk.y), pk.z, e.contact.max_normal_force,
                                      ft, e.contact.impact_speed, e.contact.dissipated_work,
                                      ft > 0 ? e.contact.impulse / ft : 0.0);
                      }
                    }});
    const std::uint64_t sample_every = std::max<std::uint64_t>(1, std::llround(c.sample_interval_s / dt));
    w.add_observer({sample_every,
                    [&](const dem::World& world) {
                      const dem::ParticleView p = world.particles();
                      PoloidalFields& block = block_fields[block_of(world.step())];
                      for (std::size_t i = 0; i < p.size(); ++i) {
                        const double rr = std::hypot(p.pos_x[i], p.pos_y[i]);
                        const double cx = rr > 0 ? p.pos_x[i] / rr : 1.0, sy = rr > 0 ? p.pos_y[i] / rr : 0.0;
                        const double vr = cx * p.vel_x[i] + sy * p.vel_y[i], vt = cx * p.vel_y[i] - sy * p.vel_x[i];
                        fields.add(rr, p.pos_z[i], vr, p.vel_z[i], vt);
                        block.add(rr, p.pos_z[i], vr, p.vel_z[i], vt);
                      }
                    },
                    nullptr});
    for (const FrameObserver& f : frames)
      w.add_observer({std::max<std::uint64_t>(1, std::llround(f.interval_s / dt)), f.on_frame, nullptr});
    w.add_observer({1,
                    [&](const dem::World& world) {  // the plate's drive at every step
                      const dem::Result<dem::WallLoad> load = world.wall_load(v.plate);
                      if (!load) return;
                      PlateDrive& b = block_drive[block_of(world.step())];
                      ++b.samples;
                      // the whole plate's: a quarter wedge's plate carries a quarter of the pellets
                      const double whole = c.quarter_wedge ? 4.0 : 1.0;
                      b.torque_sum += -whole * load->axial_torque;
                      b.power_sum += whole * load->power;
                    },
                    nullptr});
  };
  dem::Status vtu_status;
  auto snap = [&](const dem::World& world) {
    if (!vtu_status.ok()) return;
    char name[64];
    std::snprintf(name, sizeof name, "vtu/particles_%04d.vtu", st.snapshot++);
    vtu_status = write_vtu(c.out_dir + "/" + name, world.particles());
    if (vtu_status.ok()) vtu_status = series.add(world.time(), name);
  };
  auto start_snapshots = [&]() {
    if (c.vtu_interval_s > 0.0)
      w.add_observer({std::max<std::uint64_t>(1, std::llround(c.vtu_interval_s / dt)), snap, nullptr});
  };
  if (st.phase == 2) {
    start_observers();
    start_snapshots();
  }

  const std::uint64_t restart_every =
      c.restart_every_s > 0 ? std::max<std::uint64_t>(1, std::llround(c.restart_every_s / dt)) : 0;
  const std::uint64_t stop_at =
      c.stop_after_s > 0 ? w.step() + std::max<std::uint64_t>(1, std::llround(c.stop_after_s / dt)) : ~std::uint64_t{0};
  auto last_report = Clock::now();
  const auto t_start = Clock::now();
  const std::uint64_t step_start = w.step();
  // advances to `target` (an absolute step) in chunks that end on restart and stop points
  auto advance_to = [&](std::uint64_t target, const char* phase) -> dem::Status {
    while (w.step() < target) {
      std::uint64_t next = target;
      if (restart_every) next = std::min(next, (w.step() / restart_every + 1) * restart_every);
      next = std::min({next, stop_at, w.step() + 2000});
      const dem::StepStatus s = w.advance_steps(next - w.step());
      out.steps += s.steps_done;
      if (!s.ok()) return s.status;
      if (!vtu_status.ok()) return vtu_status;  // a snapshot could not be written: stop now, the restart stays
      if (restart_every && w.step() % restart_every == 0)
        if (dem::Status r = write_restart(); !r.ok()) return r;
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_report).count() > 2.0 || w.step() == target) {
        const double rate = static_cast<double>(w.step() - step_start) /
                            std::max(std::chrono::duration<double>(now - t_start).count(), 1e-9);
        progress(std::string("  ") + phase +
                 fmt(": t = %.3f s, %.0f steps/s, ETA of this phase %.0f s", w.time(), rate,
                     static_cast<double>(target - w.step()) / std::max(rate, 1e-9)));
        last_report = now;
      }
      if (w.step() >= stop_at && w.step() < target) return dem::Status::error(dem::StatusCode::ok, "stopped");
    }
    return dem::Status::success();
  };
  auto steps_of = [&](double seconds) { return static_cast<std::uint64_t>(std::llround(seconds / dt)); };
  auto mean_toroidal = [&]() {
    const dem::ParticleView p = w.particles();
    double s = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double rr = std::hypot(p.pos_x[i], p.pos_y[i]);
      if (rr > 0) s += (p.pos_x[i] * p.vel_y[i] - p.pos_y[i] * p.vel_x[i]) / rr;
    }
    return p.size() ? s / static_cast<double>(p.size()) : 0.0;
  };
  auto stopped = [&](const dem::Status& s) { return s.ok() && s.message == "stopped"; };

  while (st.phase < 3) {
    dem::Status s;
    if (st.phase == 0) {  // 1. settle on the static plate
      s = advance_to(steps_of(c.settle_s), "settling");
      if (s.ok() && !stopped(s)) {
        // 2. the plate at full speed (as the seed implies), or ramped (time.ramp_s)
        s = w.set_wall_angular_velocity(v.plate, c.ramp_s > 0 ? 0.0 : c.plate_rpm * 2.0 * M_PI / 60.0);
        st.spin_start = w.time();
        st.phase = 1;
      }
    } else if (st.phase == 1) {  // steady when the mean toroidal speed plateaus after spinup_min_s
      const std::uint64_t spin0 = steps_of(c.settle_s);
      if (c.ramp_s > 0) {  // the ramp: omega steps up every 100 steps (at fixed steps, so restarts agree)
        const std::uint64_t ramp_end = spin0 + steps_of(c.ramp_s);
        while (s.ok() && !stopped(s) && w.step() < ramp_end) {
          const std::uint64_t k = (w.step() - spin0) / 100;
          const double f = static_cast<double>(100 * k) / static_cast<double>(ramp_end - spin0);
          s = w.set_wall_angular_velocity(v.plate, f * c.plate_rpm * 2.0 * M_PI / 60.0);
          if (s.ok()) s = advance_to(std::min(ramp_end, spin0 + 100 * (k + 1)), "ramp");
        }
        if (s.ok() && !stopped(s)) s = w.set_wall_angular_velocity(v.plate, c.plate_rpm * 2.0 * M_PI / 60.0);
      }
      const std::uint64_t window_end = spin0 + (window_means.size() + 1) * steps_of(0.05);
      if (s.ok() && !stopped(s)) s = advance_to(window_end, "spin-up");
      if (s.ok() && !stopped(s)) {
        window_means.push_back(mean_toroidal());
        const double t = w.time() - st.spin_start;
        const SpinUpCheck check = spin_up_check(window_means, t, c.spinup_min_s, c.spinup_max_s);
        const bool plateau = check.steady;
        if (check.done) {
          st.steady = plateau;
          st.steady_time = t;
          progress(std::string(plateau ? "  steady state" : "  no plateau (stopped at spinup_max_s)") +
                   fmt(" after %.2f s of spinning, mean toroidal speed %.3f m/s", t, window_means.back()));
          st.phase = 2;  // 3. averaging
          st.average_start = w.step();
          st.average_t0 = w.time();
          // the spun-up state (a branch point: run.initial_state reads it) and the spin-up's
          // window means (how long the flow took to settle), before the averaging
          if (dem::Status d = write_spun_up_state(c.out_dir + "/spun_up_state.dump", v); !d.ok()) return d;
          {
            dem_tools::AtomicFile f(c.out_dir + "/spinup.csv");
            f << "t_since_spin_start_s,mean_toroidal_speed_m_s\n";
            for (std::size_t k = 0; k < window_means.size(); ++k) f << 0.05 * (k + 1) << "," << window_means[k] << "\n";
            if (dem::Status e = f.commit(); !e.ok()) return e;
          }
          start_observers();
          if (c.vtu_interval_s > 0.0) snap(w);
          start_snapshots();
        }
      }
    } else {
      s = advance_to(st.average_start + steps_of(c.average_s), "averaging");
      if (s.ok() && !stopped(s)) st.phase = 3;
    }
    if (!s.ok()) return s;
    if (!vtu_status.ok()) return vtu_status;
    if (stopped(s)) {
      if (dem::Status r = write_restart(); !r.ok()) return r;
      progress(fmt("  stopped at t = %.3f s (stop_after_s); continue with --restart ", w.time()) + c.out_dir +
               "/restart.bin");
      out.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
      return out;
    }
  }
  out.finished = true;
  out.steady = st.steady;
  out.steady_state_time_s = st.steady_time;
  out.averaging_time_s = w.time() - st.average_t0;
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();

  // 4. outputs: each is tried; the failures are reported together, naming each path
  std::string output_errors;
  auto output_written = [&](const dem::Status& s) {
    if (!s.ok()) output_errors += (output_errors.empty() ? "" : "\n") + s.message;
  };
  const std::uint64_t np = w.particles().size();
  const double window = out.averaging_time_s;
  // the bins the Tables 3-4 rates run over: where the torus is (analysis.hpp, TableBins)
  double mean_radius = 0.0;  // of the pellets in the vessel (a size distribution's mean by number)
  for (std::size_t i = 0; i < np; ++i) mean_radius += w.particles().radius[i];
  mean_radius = np ? mean_radius / static_cast<double>(np) : c.pellet_radius;
  const TableBins bins = table_bins(fields, mean_radius, R);
  std::vector<char> in_cells(static_cast<std::size_t>(grid.nr) * grid.nz, 0), in_annuli(grid.nr, 0),
      in_bands(grid.nz, 0);
  for (int k : bins.cells) in_cells[k] = 1;
  for (int ir : bins.annuli) in_annuli[ir] = 1;
  for (int iz : bins.bands) in_bands[iz] = 1;
  auto rates = table_rates(collisions, window, np, bins);
  {
    dem_tools::AtomicFile f(c.out_dir + "/fields.csv");
    f << "r_mm,z_mm,samples,residence_per_m3,v_r_m_per_s,v_z_m_per_s,v_theta_m_per_s,"
         "particle_collisions,particle_collision_rate_1e-4_per_s_mm3,particle_collision_force_N,torus_cell\n";
    for (int iz = 0; iz < grid.nz; ++iz)
      for (int ir = 0; ir < grid.nr; ++ir) {
        const int k = iz * grid.nr + ir;
        const double rate = collisions.particle_rate(k, window, np) * 1e-9 / 1e-4;
        f << 1e3 * (ir + 0.5) * c.cell << "," << 1e3 * (iz + 0.5) * c.cell << "," << fields.samples(k) << ","
          << fields.residence(k) << "," << fields.mean_vr(k) << "," << fields.mean_vz(k) << "," << fields.mean_vtheta(k)
          << "," << collisions.particle_count(k) << "," << rate << "," << collisions.mean_particle_force(k) << ","
          << int{in_cells[k]} << "\n";
      }
    output_written(f.commit());
  }
  {
    dem_tools::AtomicFile f(c.out_dir + "/plate_profile.csv");
    f << "r_mm,plate_collisions,plate_collision_rate_1e-4_per_s_mm2,plate_collision_force_N,under_torus\n";
    for (int ir = 0; ir < grid.nr; ++ir) {
      const double rate = collisions.plate_rate(ir, window, np) * 1e-6 / 1e-4;
      f << 1e3 * (ir + 0.5) * c.cell << "," << collisions.plate_count(ir) << "," << rate << ","
        << collisions.mean_plate_force(ir) << "," << int{in_annuli[ir]} << "\n";
    }
    output_written(f.commit());
  }
  {
    dem_tools::AtomicFile f(c.out_dir + "/wall_profile.csv");
    f << "z_mm,wall_collisions,wall_collision_rate_eq7_as_printed_1e-4_per_s_mm2,"
         "wall_collision_rate_per_area_1e-4_per_s_mm2,wall_collision_force_N,beside_torus\n";
    for (int iz = 0; iz < grid.nz; ++iz) {
      f << 1e3 * (iz + 0.5) * c.cell << "," << collisions.wall_count(iz) << ","
        << collisions.wall_rate_as_printed(iz, window, np) * 1e-6 / 1e-4 << ","
        << collisions.wall_rate(iz, window, np) * 1e-6 / 1e-4 << "," << collisions.mean_wall_force(iz) << ","
        << int{in_bands[iz]} << "\n";
    }
    output_written(f.commit());
  }
  {
    dem_tools::AtomicFile f(c.out_dir + "/collision_distributions.csv");  // per class, log bins
    collisions.write_distributions(f.stream());
    output_written(f.commit());
  }
  {
    // a relative path from --set is relative to the working directory, one in a file to the file's
    // folder: written absolute, `run --config DIR/config.toml` reads the same files
    Config file = c;
    for (std::string* path : {&file.plate_stl, &file.initial_state})
      if (!path->empty()) *path = std::filesystem::absolute(*path).lexically_normal().string();
    dem_tools::AtomicFile f(c.out_dir + "/config.toml");
    f << to_toml(file);
    output_written(f.commit());
  }
  const dem::OverlapStatistics ov = w.overlap_statistics();
  dem_tools::AtomicFile j(c.out_dir + "/summary.json");
  j.stream().precision(10);
  auto ms = [&](const MeanStd& m) {
    std::ostringstream o;
    o.precision(10);
    json_pair(o, "", m);
    return o.str();
  };
  j << "{\n";
  j << "  \"velocity\": {\"poloidal\": " << ms(fields.poloidal_speed())
    << ", \"toroidal\": " << ms(fields.toroidal_speed()) << ", \"unit\": \"m/s\"},\n";
  {
    std::vector<double> printed;
    for (double x : rates["Ncw"]) printed.push_back(2.0 * M_PI * x);
    std::uint64_t in_bins[3] = {0, 0, 0};
    for (int k : bins.cells) in_bins[0] += collisions.particle_count(k);
    for (int ir : bins.annuli) in_bins[1] += collisions.plate_count(ir);
    for (int iz : bins.bands) in_bins[2] += collisions.wall_count(iz);
    auto share = [&](std::uint64_t part, CollisionClass k) {
      const std::uint64_t n = collisions.count(k);
      return n ? static_cast<double>(part) / static_cast<double>(n) : 0.0;
    };
    j << "  \"collision_rate\": {\"particle\": " << ms(mean_std(rates["Ncp"]))
      << ", \"plate\": " << ms(mean_std(rates["Ncf"])) << ", \"wall\": " << ms(mean_std(rates["Ncw"]))
      << ", \"wall_eq7_as_printed\": " << ms(mean_std(printed))
      << ", \"unit\": \"particle: 1e-4 /(s mm^3), eq. 5; plate: 1e-4 /(s mm^2), eq. 6; wall: 1e-4 /(s mm^2), eq. 7 "
         "per true area (N / (dz 2 pi r_a dt N_p)); wall_eq7_as_printed: eq. 7 as printed (dz r_a: per area per "
         "radian, 2 pi times the wall rate)\", \"bins\": \"mean and std over bins fixed by the time-averaged flow, "
         "every bin counted with or without collisions: particle over the torus cells (the fewest cells holding "
      << 100.0 * bins.sample_fraction
      << " % of the pellet-centre samples; fields.csv torus_cell), plate over the annuli with a torus cell below "
         "2 r_p (plate_profile.csv under_torus), wall over the bands with a torus cell within 2 r_p of the wall "
         "(wall_profile.csv beside_torus)\"},\n";
    {  // the torus's shape, and its block standard error as the means'
      const TorusShape shape = torus_shape(fields, bins, mean_radius, R);
      std::vector<double> h, wdt;
      for (const PoloidalFields& b : block_fields) {
        const TorusShape bs = torus_shape(b, bins, mean_radius, R);
        h.push_back(bs.height_at_wall);
        wdt.push_back(bs.width_at_plate);
      }
      const double root = std::sqrt(static_cast<double>(block_fields.size()));
      j << "  \"torus_shape\": {\"height_at_wall_mm\": " << 1e3 * shape.height_at_wall
        << ", \"height_at_wall_se_mm\": " << 1e3 * mean_std(h).std / root
        << ", \"width_at_plate_mm\": " << 1e3 * shape.width_at_plate
        << ", \"width_at_plate_se_mm\": " << 1e3 * mean_std(wdt).std / root << ", \"area_mm2\": " << 1e6 * shape.area
        << ", \"unit\": \"height below which 95 % of the pellet centres within 2 r_p of the wall lie (above the stud "
           "tops); width from the wall within which 95 % of the centres within 2 r_p of the plate lie; area of the "
           "torus cells in the poloidal cut; se: block standard errors\"},\n";
    }
    j << "  \"table_bins\": {\"torus_cells\": " << bins.cells.size() << ", \"plate_annuli\": " << bins.annuli.size()
      << ", \"wall_bands\": " << bins.bands.size() << ", \"sample_fraction\": " << bins.sample_fraction
      << ", \"mean_pellet_radius_mm\": " << 1e3 * mean_radius
      << ", \"share_of_collisions_in_bins\": {\"particle\": " << share(in_bins[0], CollisionClass::particle)
      << ", \"plate\": " << share(in_bins[1], CollisionClass::plate)
      << ", \"wall\": " << share(in_bins[2], CollisionClass::wall) << "}},\n";
  }
  j << "  \"collision_force\": {\"particle\": " << ms(collisions.force(CollisionClass::particle))
    << ", \"plate\": " << ms(collisions.force(CollisionClass::plate))
    << ", \"wall\": " << ms(collisions.force(CollisionClass::wall))
    << ", \"lid\": " << ms(collisions.force(CollisionClass::lid)) << ", \"unit\": \"N, per collision\"},\n";
  auto per_class = [&](auto stat) {
    std::ostringstream o;
    o << "{\"particle\": " << ms(stat(CollisionClass::particle)) << ", \"plate\": " << ms(stat(CollisionClass::plate))
      << ", \"wall\": " << ms(stat(CollisionClass::wall)) << ", \"lid\": " << ms(stat(CollisionClass::lid)) << "}";
    return o.str();
  };
  j << "  \"collision_duration_s\": " << per_class([&](CollisionClass k) { return collisions.duration(k); })
    << ",\n  \"collision_impact_speed_m_per_s\": "
    << per_class([&](CollisionClass k) { return collisions.impact_speed(k); })
    << ",\n  \"collision_dissipated_energy_J\": "
    << per_class([&](CollisionClass k) { return collisions.dissipated(k); })
    << ",\n  \"collision_mean_force_N\": " << per_class([&](CollisionClass k) { return collisions.mean_force(k); })
    << ",\n";
  {  // block-averaged standard errors of the Tables 3-4 means
    std::map<std::string, std::vector<double>> per_block;
    for (int b = 0; b < c.blocks; ++b)
      for (const auto& [q, value] : table_means(block_fields[b], block_collisions[b], window / c.blocks, np, bins))
        per_block[q].push_back(value);
    j << "  \"standard_error\": {\"blocks\": " << c.blocks;
    for (const auto& [q, values] : per_block)
      j << ", \"" << q << "\": " << mean_std(values).std / std::sqrt(static_cast<double>(values.size()));
    j << ", \"unit\": \"as the means; standard deviation of the block means / sqrt(blocks)\"},\n";
  }
  {  // the plate's drive: the mean over the window, its block standard error, each block
    std::vector<double> torque, power;
    std::uint64_t samples = 0;
    double torque_sum = 0.0, power_sum = 0.0;
    for (const PlateDrive& b : block_drive) {
      samples += b.samples;
      torque_sum += b.torque_sum;
      power_sum += b.power_sum;
      torque.push_back(b.samples ? b.torque_sum / static_cast<double>(b.samples) : 0.0);
      power.push_back(b.samples ? b.power_sum / static_cast<double>(b.samples) : 0.0);
    }
    const double root = std::sqrt(static_cast<double>(block_drive.size()));
    const double n = static_cast<double>(std::max<std::uint64_t>(1, samples));
    j << "  \"plate_drive\": {\"torque_N_m\": " << torque_sum / n
      << ", \"torque_se_N_m\": " << mean_std(torque).std / root << ", \"power_W\": " << power_sum / n
      << ", \"power_se_W\": " << mean_std(power).std / root << ", \"samples\": " << samples << ", \"per_block\": [";
    for (std::size_t b = 0; b < block_drive.size(); ++b)
      j << (b ? ", " : "") << "{\"torque_N_m\": " << torque[b] << ", \"power_W\": " << power[b] << "}";
    j << "], \"unit\": \"torque the drive holds against the pellets (minus the axial torque they exert on the plate, "
         "from their angular-momentum balance) and the power the plate puts into them (torque x angular velocity), "
         "means over every step of the averaging window and of each block; se: block standard errors; the motor's "
         "own losses (bearings, air) are not in it\"},\n";
    dem_tools::AtomicFile d(c.out_dir + "/plate_drive.csv");
    d << "block,t_from_s,t_to_s,steps,drive_torque_N_m,drive_power_W\n";
    for (std::size_t b = 0; b < block_drive.size(); ++b)
      d << b << "," << st.average_t0 + window * static_cast<double>(b) / c.blocks << ","
        << st.average_t0 + window * static_cast<double>(b + 1) / c.blocks << "," << block_drive[b].samples << ","
        << torque[b] << "," << power[b] << "\n";
    output_written(d.commit());
  }
  j << "  \"collisions\": {\"particle\": " << collisions.count(CollisionClass::particle)
    << ", \"plate\": " << collisions.count(CollisionClass::plate)
    << ", \"wall\": " << collisions.count(CollisionClass::wall)
    << ", \"lid\": " << collisions.count(CollisionClass::lid) << "},\n";
  j << "  \"fraction_above_breakage_force\": {\"breakage_force_N\": " << c.breakage_force
    << ", \"particle\": " << collisions.fraction_above_breakage(CollisionClass::particle)
    << ", \"plate\": " << collisions.fraction_above_breakage(CollisionClass::plate)
    << ", \"wall\": " << collisions.fraction_above_breakage(CollisionClass::wall) << "},\n";
  j << "  \"particles\": " << np << ",\n  \"requested_particles\": " << v.requested_particles << ",\n";
  j << "  \"quarter_wedge\": " << (c.quarter_wedge ? "true" : "false") << ",\n";
  j << "  \"steps\": " << out.steps << ",\n  \"time_step_s\": " << dt << ",\n";
  j << "  \"steady_state_time_s\": " << out.steady_state_time_s
    << ",\n  \"steady_state_reached\": " << (out.steady ? "true" : "false") << ",\n";
  j << "  \"averaging_time_s\": " << out.averaging_time_s << ",\n";
  j << "  \"lost_particles\": " << w.lost_particles().size() << ",\n";
  j << "  \"tunnelled_particles\": " << ov.tunnelled_contacts << ",\n";
  auto cls = [&](const dem::OverlapClass& o) {
    std::ostringstream s;
    s << "{\"contacts\": " << o.contacts << ", \"above_quarter_radius\": " << o.above_quarter_radius
      << ", \"above_half_radius\": " << o.above_half_radius << ", \"above_stud_height\": " << o.above_stud_height
      << ", \"max_overlap_over_radius\": " << o.max_overlap_over_radius << "}";
    return s.str();
  };
  j << "  \"overlap_distribution\": {\"particle\": " << cls(ov.particle) << ", \"wall\": " << cls(ov.wall)
    << ", \"plate_stud\": " << cls(ov.plate_stud) << ", \"plate_floor\": " << cls(ov.plate_floor) << "},\n";
  j << "  \"wall_time_s\": " << out.wall_time_s << ",\n";
  // the build, not the run environment: the kernel path and thread count go to run_info.json
  std::string info = dem::build_info();
  info = info.substr(0, info.find("; DEM_ISA"));
  j << "  \"build_info\": \"" << info << "\",\n";
  {
    dem_tools::AtomicFile ri(c.out_dir + "/run_info.json");
    ri << "{\"kernel_path\": \"" << w.kernel_path_name() << "\", \"threads\": " << c.threads
       << ", \"wall_time_s\": " << out.wall_time_s << ", \"continued_from\": \"" << c.restart_from << "\"}\n";
    output_written(ri.commit());
  }
  std::string cfg = to_toml(c, false);
  std::string esc;
  for (unsigned char ch : cfg) {  // a JSON string
    if (ch == '"' || ch == '\\') {
      esc += '\\';
      esc += static_cast<char>(ch);
    } else if (ch < 0x20) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", ch);
      esc += u;
    } else {
      esc += static_cast<char>(ch);
    }
  }
  j << "  \"configuration\": \"" << esc << "\"\n}\n";
  output_written(j.commit());
  if (!output_errors.empty())  // every output was tried: the ones that could be written are there
    return dem::Status::error(dem::StatusCode::invalid_state, output_errors);
  return out;
}

}  // namespace spheronizer
