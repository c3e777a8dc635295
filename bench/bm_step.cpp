// The whole step on a dense bed of 12,000 pellets with walls: ns per particle-step, by phase.
// BM_Scale: the same bed of 12,000, 186,000 (PS-'s count) and 1.5 M pellets (smaller pellets in the
// same vessel: the same packing, the cost per particle-step should not grow), with the memory per
// particle (heap growth while the bed is made and settled: particles, candidates, contacts, lists).
#include <algorithm>
#include <cmath>
#include <malloc.h>
#include <string>

#include <benchmark/benchmark.h>

#include "bench_main.hpp"
#include "scenes.hpp"

namespace {

void BM_DenseBedStep(benchmark::State& state) {
  dem::bench::DenseBedSpec spec;
  spec.threads = static_cast<int>(state.range(0));
  const dem::KernelPath paths[] = {dem::KernelPath::reference, dem::KernelPath::sse2, dem::KernelPath::avx2,
                                   dem::KernelPath::avx512};
  spec.path = paths[state.range(1)];
  spec.settle_steps = 2000;
  dem::World w = dem::bench::make_dense_bed(spec);
  const dem::PhaseTimes before = w.phase_times();
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const dem::StepStatus s = w.advance_steps(50);
    if (!s.ok()) {
      state.SkipWithError(s.status.message.c_str());
      break;
    }
    steps += s.steps_done;
  }
  const dem::PhaseTimes after = w.phase_times();
  const double ps = static_cast<double>(steps) * static_cast<double>(w.particles().size());
  state.SetItemsProcessed(static_cast<std::int64_t>(ps));
  auto ns = [&](double t1, double t0) { return 1e9 * (t1 - t0) / ps; };
  state.counters["ns_neighbour"] = ns(after.neighbour_upkeep, before.neighbour_upkeep);
  state.counters["ns_pairs"] = ns(after.pair_contacts, before.pair_contacts);
  state.counters["ns_walls"] = ns(after.wall_contacts, before.wall_contacts);
  state.counters["ns_integration"] = ns(after.integration, before.integration);
  state.counters["ns_total"] = benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_rebuild"] = static_cast<double>(after.steps - before.steps) /
                                        std::max<double>(1.0, static_cast<double>(after.rebuilds - before.rebuilds));
  const auto contacts = w.contacts();
  std::size_t pairs = 0;
  for (const auto& c : contacts) pairs += c.kind == dem::ContactKind::particle_particle;
  state.counters["contacts_per_particle"] = static_cast<double>(pairs) / static_cast<double>(w.particles().size());
  state.SetLabel(w.kernel_path_name());
}
// isa: 0 reference, 1 sse2, 2 avx2, 3 avx512 (clamped to what the CPU has; the label says which ran)
BENCHMARK(BM_DenseBedStep)
    ->ArgNames({"threads", "isa"})
    ->ArgsProduct({{1, 2}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// Heap bytes in use (glibc's mallinfo2: small blocks and mmapped large ones): the world's arrays.
double heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

// args: particles, threads
void BM_Scale(benchmark::State& state) {
  dem::bench::DenseBedSpec spec;
  spec.particles = static_cast<std::size_t>(state.range(0));
  spec.threads = static_cast<int>(state.range(1));
  spec.particle_radius = 0.002 * std::cbrt(12000.0 / static_cast<double>(spec.particles));
  spec.settle_steps = 300;
  const double before = heap_in_use();
  dem::World w = dem::bench::make_dense_bed(spec);
  const double after = heap_in_use();
  const dem::PhaseTimes p0 = w.phase_times();
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const dem::StepStatus s = w.advance_steps(10);
    if (!s.ok()) {
      state.SkipWithError(s.status.message.c_str());
      break;
    }
    steps += s.steps_done;
  }
  const dem::PhaseTimes p1 = w.phase_times();
  const double ps = static_cast<double>(steps) * static_cast<double>(w.particles().size());
  auto ns = [&](double t1, double t0) { return 1e9 * (t1 - t0) / ps; };
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_neighbour"] = ns(p1.neighbour_upkeep, p0.neighbour_upkeep);
  state.counters["ns_pairs"] = ns(p1.pair_contacts, p0.pair_contacts);
  state.counters["ns_walls"] = ns(p1.wall_contacts, p0.wall_contacts);
  state.counters["ns_integration"] = ns(p1.integration, p0.integration);
  state.counters["steps_per_rebuild"] =
      static_cast<double>(p1.steps - p0.steps) / std::max<double>(1.0, static_cast<double>(p1.rebuilds - p0.rebuilds));
  state.counters["bytes_per_particle"] =
      static_cast<double>(after - before) / static_cast<double>(w.particles().size());
  std::size_t pairs = 0;
  for (const auto& c : w.contacts()) pairs += c.kind == dem::ContactKind::particle_particle;
  state.counters["contacts_per_particle"] = static_cast<double>(pairs) / static_cast<double>(w.particles().size());
  state.SetLabel(w.kernel_path_name());
}
BENCHMARK(BM_Scale)
    ->ArgNames({"particles", "threads"})
    ->ArgsProduct({{12000, 186000, 1500000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// Neighbour strategy: skin 0 is a per-step sweep of the sorted cells (rebuild every step); a
// skin keeps candidates for several steps. Argument: skin in units of 0.1 mm.
void BM_SkinChoice(benchmark::State& state) {
  dem::bench::DenseBedSpec spec;
  spec.settle_steps = 2000;
  spec.skin = 1e-4 * static_cast<double>(state.range(0));
  dem::World w = dem::bench::make_dense_bed(spec);
  const dem::PhaseTimes before = w.phase_times();
  std::uint64_t steps = 0;
  for (auto _ : state) steps += w.advance_steps(20).steps_done;
  const dem::PhaseTimes after = w.phase_times();
  const double ps = static_cast<double>(steps) * static_cast<double>(w.particles().size());
  state.SetItemsProcessed(static_cast<std::int64_t>(ps));
  state.counters["ns_total"] = benchmark::Counter(ps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_neighbour"] = 1e9 * (after.neighbour_upkeep - before.neighbour_upkeep) / ps;
  state.counters["steps_per_rebuild"] = static_cast<double>(after.steps - before.steps) /
                                        std::max<double>(1.0, static_cast<double>(after.rebuilds - before.rebuilds));
  state.SetLabel(w.kernel_path_name());
}
BENCHMARK(BM_SkinChoice)
    ->ArgName("skin_0.1mm")
    ->Arg(0)
    ->Arg(2)
    ->Arg(5)
    ->Arg(9)
    ->Arg(18)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Each law part's cost: the whole step on the settled 12,000-pellet bed on the hatched plate
// (automatic path, 1 thread) with one part switched on at a time (part: 0 none, 1 cdt, 2 epsd,
// 3 epsd2, 4 sjkr, 5 sjkr2, 6 liquid bridge; the seed's law), as ns per contact-step: the step's
// time over (steps x live contacts). The difference to part 0 is the part's cost per contact.
void BM_LawPart(benchmark::State& state) {
  dem::bench::DenseBedSpec spec;
  spec.threads = 1;
  spec.hatched_plate = true;
  spec.settle_steps = 2000;
  const int part = static_cast<int>(state.range(0));
  const dem::RollingModel rolling[] = {dem::RollingModel::none, dem::RollingModel::cdt, dem::RollingModel::epsd,
                                       dem::RollingModel::epsd2};
  const dem::CohesionModel cohesion[] = {dem::CohesionModel::sjkr, dem::CohesionModel::sjkr2,
                                         dem::CohesionModel::liquid_bridge};
  if (part >= 1 && part <= 3) spec.rolling = rolling[part];
  if (part >= 4) spec.cohesion = cohesion[part - 4];
  dem::World w = dem::bench::make_dense_bed(spec);
  std::uint64_t steps = 0;
  double contact_steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::size_t live = w.contacts().size();  // the views are made outside the timing
    state.ResumeTiming();
    const dem::StepStatus s = w.advance_steps(50);
    if (!s.ok()) {
      state.SkipWithError(s.status.message.c_str());
      break;
    }
    steps += s.steps_done;
    contact_steps += static_cast<double>(s.steps_done) * static_cast<double>(live);
  }
  const char* names[] = {"none", "cdt", "epsd", "epsd2", "sjkr", "sjkr2", "liquid_bridge"};
  state.SetLabel(std::string(names[part]) + " " + w.kernel_path_name());
  state.counters["ns_per_contact_step"] =
      benchmark::Counter(contact_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["contacts_per_particle"] =
      static_cast<double>(w.contacts().size()) / static_cast<double>(w.particles().size());
  state.SetItemsProcessed(static_cast<std::int64_t>(static_cast<double>(steps) * w.particles().size()));
}
BENCHMARK(BM_LawPart)->ArgName("part")->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

DEM_BENCHMARK_MAIN()
