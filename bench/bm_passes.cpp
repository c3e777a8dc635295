// Per-pass benchmarks on the settled 12,000-pellet dense bed, per kernel path:
//   BM_ContactForce/<isa>  the contact law over the live pair contacts (items = contacts)
//   BM_LawPartPerContact/part  each law part's cost per contact on the same rows
//   BM_ContactModelPerContact/model  each contact model's cost per contact on the same rows
//   BM_PairFilter/<isa>    the touch test over the candidate pairs (items = candidates)
//   BM_WallContacts/<isa>  wall filter + law (items = wall candidates)
//   BM_Kick/<isa>, BM_Drift/<isa>  the integration passes (items = particles)
//   BM_ContactSum          per-particle sums in stable-id order (items = particles)
//   BM_NeighbourRebuild    re-sort + candidates + re-linking of live contacts, 1 and 2 threads (items = particles)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel_table.hpp"
#include "bench_main.hpp"
#include "scenes.hpp"
#include "laws/cohesion.hpp"
#include "laws/hertz.hpp"
#include "laws/hooke.hpp"
#include "laws/rolling.hpp"
#include "world_test_access.hpp"

namespace {

using dem::kernels::Isa;

dem::World& bed() {
  static dem::World w = [] {
    dem::bench::DenseBedSpec spec;
    spec.settle_steps = 2000;
    return dem::bench::make_dense_bed(spec);
  }();
  return w;
}

dem::World::Impl& impl() { return dem::detail::WorldTestAccess::impl(bed()); }

dem::World& hatched_bed() {
  static dem::World w = [] {
    dem::bench::DenseBedSpec spec;
    spec.settle_steps = 2000;
    spec.hatched_plate = true;
    return dem::bench::make_dense_bed(spec);
  }();
  return w;
}

dem::kernels::ParticleColumns columns(const dem::detail::ParticleStore& p) { return p.columns(); }

bool usable(benchmark::State& state, Isa isa) {
  if (static_cast<int>(isa) > static_cast<int>(dem::kernels::best_supported_isa())) {
    state.SkipWithError("ISA not supported by this CPU");
    return false;
  }
  state.SetLabel(dem::kernels::isa_name(isa));
  return true;
}

void BM_ContactForce(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = impl();
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  // work on a copy of the rows: the law updates history
  dem::detail::LiveContacts rows = w.pair_rows;
  const auto cols = columns(w.store);
  const auto rc = rows.columns();
  for (auto _ : state) t->pair_law({cols, rc, w.law_table.data(), w.walls_now.data(), w.dt, 0, rows.size()});
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows.size()));
  state.counters["contacts"] = static_cast<double>(rows.size());
}

// Each law part's cost per contact: the pair law pass (and the rolling pass, for a rolling part)
// over the same live rows of the settled bed (so no part changes which contacts there are), the
// production path; part 0 none, 1 cdt, 2 epsd, 3 epsd2 (mu_r 0.1, eta_r 0.3), 4 sjkr, 5 sjkr2
// (k 2e4 J/m^3), 6 liquid bridge (10 nL of water, eta 1e-3 Pa s). The seed's law. The difference of
// ns per contact to part 0 is the part's own cost.
void BM_LawPartPerContact(benchmark::State& state) {
  auto& w = impl();
  const dem::kernels::KernelTable* t = dem::kernels::table_for(dem::kernels::best_supported_isa());
  const int part = static_cast<int>(state.range(0));
  const dem::RollingModel rolling[] = {dem::RollingModel::none, dem::RollingModel::cdt, dem::RollingModel::epsd,
                                       dem::RollingModel::epsd2};
  const dem::CohesionModel cohesion[] = {dem::CohesionModel::sjkr, dem::CohesionModel::sjkr2,
                                         dem::CohesionModel::liquid_bridge};
  std::vector<dem::kernels::LawRecord> laws = w.law_table;
  dem::ContactLaw l;
  l.rolling = part >= 1 && part <= 3 ? rolling[part] : dem::RollingModel::none;
  l.rolling_friction = 0.1;
  l.rolling_damping = 0.3;
  l.cohesion = part >= 4 ? cohesion[part - 4] : dem::CohesionModel::none;
  l.cohesion_energy_density = 2e4;
  l.bridge_volume = 1e-11;
  l.liquid_viscosity = 1e-3;
  for (auto& r : laws) dem::detail::fill_rolling(l, r), dem::detail::fill_cohesion(l, r);
  dem::detail::LiveContacts rows = w.pair_rows;  // a copy: the law updates history
  const auto cols = columns(w.store);
  const auto rc = rows.columns();
  const dem::kernels::LawArgs args{cols,
                                   rc,
                                   laws.data(),
                                   w.walls_now.data(),
                                   w.dt,
                                   0,
                                   rows.size(),
                                   w.contact_model,
                                   w.hooke_iterations,
                                   static_cast<std::uint32_t>(l.rolling),
                                   static_cast<std::uint32_t>(l.cohesion)};
  for (auto _ : state) {
    t->pair_law(args);
    if (l.rolling != dem::RollingModel::none) t->pair_rolling(args);
  }
  const char* names[] = {"none", "cdt", "epsd", "epsd2", "sjkr", "sjkr2", "liquid_bridge"};
  state.SetLabel(std::string(names[part]) + " " + t->name);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows.size()));
  state.counters["ns_per_contact"] = benchmark::Counter(static_cast<double>(state.iterations() * rows.size()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(rows.size());
}
BENCHMARK(BM_LawPartPerContact)->ArgName("part")->DenseRange(0, 6);

// Each contact model's cost per contact: the pair law pass over the same live rows of the settled
// bed, the production path; model 0 walton_braun (the seed's), 1 hooke, 2 hertz (the peer's Y, nu
// 0.3, e 0.25), 3 hooke_hysteresis (k2max/k1 2, kc/k1 0.2, phi_f 0.05), 4 walton_braun_peak (S 2000 /m).
void BM_ContactModelPerContact(benchmark::State& state) {
  auto& w = impl();
  const dem::kernels::KernelTable* t = dem::kernels::table_for(dem::kernels::best_supported_isa());
  const auto model = static_cast<dem::ContactModel>(state.range(0));
  dem::ContactLaw l = dem::liggghts_hertz_law(3242240.2, 0.3, 3242240.2, 0.3, 0.25, 0.5);
  if (model == dem::ContactModel::walton_braun || model == dem::ContactModel::walton_braun_peak) l = dem::ContactLaw{};
  l.model = model;
  l.adhesion_stiffness_ratio = 0.2;
  l.peak_force_stiffening = 2000.0;
  double q_lo = INFINITY, q_hi = 0;
  for (std::size_t i = 0; i < w.store.size(); ++i) {
    const double q = w.store.radius[i] * w.store.radius[i] * w.store.mass[i];
    q_lo = std::min(q_lo, q), q_hi = std::max(q_hi, q);
  }
  std::vector<dem::kernels::LawRecord> laws = w.law_table;
  int iterations = 1;
  for (auto& r : laws) {
    dem::detail::fill_walton_braun(l, r);
    dem::detail::fill_rolling(l, r);
    dem::detail::fill_cohesion(l, r);
    dem::detail::fill_hertz(l, r);
    dem::detail::fill_hooke_hysteresis(l, r);
    iterations = std::max(iterations, dem::detail::fill_hooke(l, 0.125 * q_lo * 0.25, 0.125 * q_hi * 4.0, r));
  }
  dem::detail::LiveContacts rows = w.pair_rows;  // a copy: the law updates history
  const auto cols = columns(w.store);
  const auto rc = rows.columns();
  const dem::kernels::LawArgs args{cols,
                                   rc,
                                   laws.data(),
                                   w.walls_now.data(),
                                   w.dt,
                                   0,
                                   rows.size(),
                                   static_cast<std::uint32_t>(model),
                                   iterations,
                                   dem::kernels::kRolling_none,
                                   dem::kernels::kCohesion_none};
  for (auto _ : state) t->pair_law(args);
  state.SetLabel(std::string(dem::kernels::kModelNames[static_cast<int>(model)]) + " " + t->name);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows.size()));
  state.counters["ns_per_contact"] = benchmark::Counter(static_cast<double>(state.iterations() * rows.size()),
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts"] = static_cast<double>(rows.size());
}
BENCHMARK(BM_ContactModelPerContact)->ArgName("model")->DenseRange(0, 4);

void BM_PairFilter(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = impl();
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  const auto cols = columns(w.store);
  std::vector<std::uint32_t> began(w.pair_slots.size()), ended(w.pair_slots.size());
  for (auto _ : state) {
    dem::kernels::FilterArgs f{
        cols, w.pair_slots.columns(), w.walls_now.data(), 0, w.pair_slots.size(), began.data(), 0, ended.data(), 0};
    t->pair_filter(f);
    benchmark::DoNotOptimize(f.n_began);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.pair_slots.size()));
}

void BM_WallContacts(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = impl();
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  const auto cols = columns(w.store);
  dem::detail::LiveContacts rows = w.wall_rows;
  std::vector<std::uint32_t> began(w.wall_slots.size() + 1), ended(w.wall_slots.size() + 1);
  for (auto _ : state) {
    dem::kernels::FilterArgs f{
        cols, w.wall_slots.columns(), w.walls_now.data(), 0, w.wall_slots.size(), began.data(), 0, ended.data(), 0};
    t->wall_filter(f);
    t->wall_law({cols, rows.columns(), w.law_table.data(), w.walls_now.data(), w.dt, 0, rows.size()});
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.wall_slots.size()));
}

void BM_Kick(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = impl();
  auto& p = w.store;
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  for (auto _ : state) benchmark::DoNotOptimize(t->kick(w.kick_args(0.0, true, 0, p.size())));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.size()));
}

void BM_Drift(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = impl();
  auto& p = w.store;
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  std::vector<double> vz(p.size(), 0.0);  // zero velocity: the bed does not move
  for (auto _ : state) {
    const dem::kernels::DriftArgs d{
        p.pos_x.data(), p.pos_y.data(), p.pos_z.data(), vz.data(),    vz.data(), vz.data(), p.ref_x.data(),
        p.ref_y.data(), p.ref_z.data(), 1e-6,           {-1, -1, -1}, {1, 1, 1}, 0,         p.size()};
    benchmark::DoNotOptimize(t->drift(d));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.size()));
}

// The analytic cross-hatched plate: geometry of every touching stud for each particle near the
// plate, in the plate's frame (items = particles near the plate), and the law of those contacts.
void BM_HatchedPlateGeometry(benchmark::State& state) {
  auto& w = dem::detail::WorldTestAccess::impl(hatched_bed());
  for (auto _ : state) w.feature_filter();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.feature_candidates.size()));
  state.counters["near_plate"] = static_cast<double>(w.feature_candidates.size());
  state.counters["plate_contacts"] = static_cast<double>(w.feature_rows.size());
}

void BM_HatchedPlateLaw(benchmark::State& state, Isa isa) {
  if (!usable(state, isa)) return;
  auto& w = dem::detail::WorldTestAccess::impl(hatched_bed());
  const dem::kernels::KernelTable* t = dem::kernels::table_for(isa);
  dem::detail::LiveContacts rows = w.feature_rows;
  const auto cols = columns(w.store);
  for (auto _ : state)
    t->surface_law({cols, rows.columns(), w.law_table.data(), w.walls_now.data(), w.dt, 0, rows.size()});
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows.size()));
}

dem::World& mesh_bed() {
  static dem::World w = [] {
    dem::bench::DenseBedSpec spec;
    spec.settle_steps = 2000;
    spec.mesh_plate = true;
    return dem::bench::make_dense_bed(spec);
  }();
  return w;
}

// The same plate as a triangle mesh (STL geometry): binned triangles, closest point per patch.
void BM_StlPlateGeometry(benchmark::State& state) {
  auto& w = dem::detail::WorldTestAccess::impl(mesh_bed());
  for (auto _ : state) w.feature_filter();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.feature_candidates.size()));
  state.counters["near_plate"] = static_cast<double>(w.feature_candidates.size());
  state.counters["plate_contacts"] = static_cast<double>(w.feature_rows.size());
}

void BM_ContactSum(benchmark::State& state) {
  auto& w = impl();
  for (auto _ : state) w.sum_contact_forces(false);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.store.size()));
}

dem::World& bed_two_threads() {
  static dem::World w = [] {
    dem::bench::DenseBedSpec spec;
    spec.settle_steps = 2000;
    spec.threads = 2;
    return dem::bench::make_dense_bed(spec);
  }();
  return w;
}

// arg: threads (1 or 2)
void BM_NeighbourRebuild(benchmark::State& state) {
  auto& w = dem::detail::WorldTestAccess::impl(state.range(0) == 2 ? bed_two_threads() : bed());
  for (auto _ : state) w.rebuild();
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w.store.size()));
  state.counters["candidates_per_particle"] =
      static_cast<double>(w.pair_slots.size()) / static_cast<double>(w.store.size());
}

#define DEM_PER_ISA(fn)                             \
  BENCHMARK_CAPTURE(fn, reference, Isa::reference); \
  BENCHMARK_CAPTURE(fn, sse2, Isa::sse2);           \
  BENCHMARK_CAPTURE(fn, avx2, Isa::avx2);           \
  BENCHMARK_CAPTURE(fn, avx512, Isa::avx512)

DEM_PER_ISA(BM_ContactForce);
DEM_PER_ISA(BM_PairFilter);
DEM_PER_ISA(BM_WallContacts);
DEM_PER_ISA(BM_Kick);
DEM_PER_ISA(BM_Drift);
DEM_PER_ISA(BM_HatchedPlateLaw);
BENCHMARK(BM_HatchedPlateGeometry);
BENCHMARK(BM_StlPlateGeometry);
BENCHMARK(BM_ContactSum);
BENCHMARK(BM_NeighbourRebuild)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

DEM_BENCHMARK_MAIN()
