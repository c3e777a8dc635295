// One time step (velocity Verlet, kick-drift-kick) and advance(). Data flow of a step:
//   kick v += dt/2 F/m, w += dt/2 T/I ; drift x += dt v        (per particle)
//   rebuild if any particle moved > skin/2 or a wall moved > skin/2 or one left the domain
//   pair pass, wall pass                                        (per slot, writes per-slot forces)
//   sum forces per particle in stable-id order + gravity ; kick (per particle)
//   health check ; contact ids and events ; observers
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "validate.hpp"
#include "world_impl.hpp"

namespace dem {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
constexpr std::size_t kSlotBlock = 4096;
constexpr std::size_t kParticleBlock = 2048;

/// Saves the host's floating-point mode (a -ffast-math host sets flush-to-zero), sets IEEE
/// defaults for our passes and restores the host's mode on exit.
class FloatingPointMode {
 public:
  FloatingPointMode() {
#if defined(__SSE2__)
    saved_ = _mm_getcsr();
    _mm_setcsr(0x1F80);  // all exceptions masked, round to nearest, no FTZ, no DAZ
#endif
  }
  ~FloatingPointMode() {
#if defined(__SSE2__)
    _mm_setcsr(saved_);
#endif
  }
  FloatingPointMode(const FloatingPointMode&) = delete;
  FloatingPointMode& operator=(const FloatingPointMode&) = delete;

 private:
  unsigned saved_ = 0;
};
}  // namespace

template <class F>
void World::Impl::for_blocks(std::size_t n, std::size_t block, F&& f) {
  const std::size_t nblocks = (n + block - 1) / block;
  auto run = [&](std::size_t b) { f(b, b * block, std::min(n, (b + 1) * block)); };
  if (!arena || nblocks <= 1) {
    for (std::size_t b = 0; b < nblocks; ++b) run(b);
    return;
  }
  arena->execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nblocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t b = r.begin(); b != r.end(); ++b) run(b);
    });
  });
}

Status World::Impl::prepare() {
  if (tables_dirty) {
    if (Status s = rebuild_law_table(); !s.ok()) return s;
    if (dt > 0.0 || config.time_step > 0.0 || store.size() > 0) {
      if (dt == 0.0) {
        if (config.time_step > 0.0) {
          dt = config.time_step;
        } else if (store.size() > 0) {
          dt = quarter_period_min() / config.steps_per_quarter_period;
        }
      }
    }
    if (dt > 0.0)
      if (Status s = check_time_step(); !s.ok()) return s;
  }
  if (dt == 0.0)
    return Status::error(StatusCode::invalid_state,
                         "the automatic time step needs particles: add particles or set config.time_step");
  if (skin <= 0.0) {
    if (config.skin >= 0.0) {
      skin = config.skin;
    } else {
      double r_min = INFINITY;
      for (double r : store.radius) r_min = std::min(r_min, r);
      skin = std::isfinite(r_min) ? 0.5 * r_min : 0.0;
    }
  }
  if (!forces_valid) {
    update_walls_now();
    const auto t0 = Clock::now();
    rebuild();
    phase.neighbour_upkeep += seconds_since(t0);
    evaluate_forces();
    finish_events();  // contacts present at set-up begin at this step
    forces_valid = true;
  }
  return Status::success();
}

bool World::Impl::kick(double half_dt) {
  detail::ParticleStore& p = store;
  const std::size_t nblocks = (p.size() + kParticleBlock - 1) / kParticleBlock;
  std::vector<char> bad(nblocks, 0);
  for_blocks(p.size(), kParticleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    const kernels::KickArgs k{p.vel_x.data(),   p.vel_y.data(),    p.vel_z.data(),    p.omega_x.data(),
                              p.omega_y.data(), p.omega_z.data(),  p.force_x.data(),  p.force_y.data(),
                              p.force_z.data(), p.torque_x.data(), p.torque_y.data(), p.torque_z.data(),
                              p.inv_mass.data(), p.inv_inertia.data(), half_dt, begin, end};
    bad[blk] = kernels->kick(k) ? 1 : 0;
  });
  for (char b : bad)
    if (b) return true;
  return false;
}

double World::Impl::drift_and_max_displacement2() {
  detail::ParticleStore& p = store;
  const std::size_t nblocks = (p.size() + kParticleBlock - 1) / kParticleBlock;
  std::vector<double> block_max(nblocks, 0.0);
  for_blocks(p.size(), kParticleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    const kernels::DriftArgs d{p.pos_x.data(),
                               p.pos_y.data(),
                               p.pos_z.data(),
                               p.vel_x.data(),
                               p.vel_y.data(),
                               p.vel_z.data(),
                               p.ref_x.data(),
                               p.ref_y.data(),
                               p.ref_z.data(),
                               dt,
                               {config.domain_min.x, config.domain_min.y, config.domain_min.z},
                               {config.domain_max.x, config.domain_max.y, config.domain_max.z},
                               begin,
                               end};
    block_max[blk] = kernels->drift(d);
  });
  double m = 0.0;
  for (double b : block_max) m = b > m ? b : m;  // max is order-independent
  return m;
}

namespace {
void prepare_blocks(std::vector<World::Impl::BlockLists>& blocks, std::size_t n) {
  if (blocks.size() < n) blocks.resize(n);
  for (auto& b : blocks) {
    if (b.touching.size() < kSlotBlock) {
      b.touching.resize(kSlotBlock);
      b.began.resize(kSlotBlock);
      b.ended.resize(kSlotBlock);
    }
    b.n_touching = b.n_began = b.n_ended = 0;
  }
}
}  // namespace

void World::Impl::evaluate_forces() {
  const detail::ParticleStore& p = store;
  const kernels::ParticleColumns columns{p.pos_x.data(), p.pos_y.data(), p.pos_z.data(), p.vel_x.data(),
                                         p.vel_y.data(), p.vel_z.data(), p.omega_x.data(), p.omega_y.data(),
                                         p.omega_z.data(), p.radius.data(), p.mass.data()};
  // pairs: filter then law, block by block (each block owns its slots and its lists)
  auto t0 = Clock::now();
  const kernels::SlotColumns pair_columns = pair_slots.columns();
  const std::size_t pair_nblocks = (pair_slots.size() + kSlotBlock - 1) / kSlotBlock;
  prepare_blocks(pair_blocks, pair_nblocks);
  for_blocks(pair_slots.size(), kSlotBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    BlockLists& out = pair_blocks[blk];
    kernels::FilterArgs f{columns, pair_columns, nullptr, step, begin, end, out.touching.data(), 0,
                          out.began.data(), 0, out.ended.data(), 0};
    kernels->pair_filter(f);
    out.n_touching = f.n_touching;
    out.n_began = f.n_began;
    out.n_ended = f.n_ended;
    kernels->pair_law({columns, pair_columns, law_table.data(), walls_now.data(), dt, out.touching.data(), out.n_touching});
  });
  phase.pair_contacts += seconds_since(t0);

  // walls: one chunk = one wall's slots (the filter broadcasts that wall's geometry)
  t0 = Clock::now();
  const kernels::SlotColumns wall_columns = wall_slots.columns();
  prepare_blocks(wall_blocks, wall_chunks.size());
  for_blocks(wall_chunks.size(), 1, [&](std::size_t blk, std::size_t, std::size_t) {
    const WallChunk& c = wall_chunks[blk];
    BlockLists& out = wall_blocks[blk];
    kernels::FilterArgs f{columns, wall_columns, &walls_now[c.wall], step, c.begin, c.end, out.touching.data(), 0,
                          out.began.data(), 0, out.ended.data(), 0};
    kernels->wall_filter(f);
    out.n_touching = f.n_touching;
    out.n_began = f.n_began;
    out.n_ended = f.n_ended;
    kernels->wall_law({columns, wall_columns, law_table.data(), walls_now.data(), dt, out.touching.data(), out.n_touching});
  });
  phase.wall_contacts += seconds_since(t0);

  t0 = Clock::now();
  sum_contact_forces();
  phase.integration += seconds_since(t0);
}

void World::Impl::sum_contact_forces() {
  detail::ParticleStore& q = store;
  const std::size_t n = q.size();
  // 1. this step's adjacency of touching contacts (counting sort by particle)
  touch_start.assign(n + 1, 0);
  for (const BlockLists& blk : pair_blocks)
    for (std::size_t k = 0; k < blk.n_touching; ++k) {
      const std::uint32_t s = blk.touching[k];
      ++touch_start[pair_slots.a[s] + 1];
      ++touch_start[pair_slots.b[s] + 1];
    }
  for (const BlockLists& blk : wall_blocks)
    for (std::size_t k = 0; k < blk.n_touching; ++k) ++touch_start[wall_slots.a[blk.touching[k]] + 1];
  for (std::size_t i = 0; i < n; ++i) touch_start[i + 1] += touch_start[i];
  touch_entry.resize(touch_start[n]);
  std::vector<std::uint32_t>& fill = scratch_fill;
  fill.assign(touch_start.begin(), touch_start.end() - 1);
  for (const BlockLists& blk : pair_blocks)
    for (std::size_t k = 0; k < blk.n_touching; ++k) {
      const std::uint32_t s = blk.touching[k];
      touch_entry[fill[pair_slots.a[s]]++] = s << 2;
      touch_entry[fill[pair_slots.b[s]]++] = (s << 2) | 1u;
    }
  for (const BlockLists& blk : wall_blocks)
    for (std::size_t k = 0; k < blk.n_touching; ++k) {
      const std::uint32_t s = blk.touching[k];
      touch_entry[fill[wall_slots.a[s]]++] = (s << 2) | 2u;
    }
  // 2. a fixed order per particle, given by stable ids: pair partners by id, then walls by key
  auto order_key = [&](std::uint32_t e) -> std::uint64_t {
    const std::uint32_t s = e >> 2, tag = e & 3u;
    if (tag == 2u) return (std::uint64_t{1} << 63) | (wall_slots.key[s] & 0xffffffffu);
    return tag == 0u ? (pair_slots.key[s] & 0xffffffffu) : (pair_slots.key[s] >> 32);
  };
  for (std::size_t i = 0; i < n; ++i)
    if (touch_start[i + 1] - touch_start[i] > 1)
      std::sort(touch_entry.begin() + touch_start[i], touch_entry.begin() + touch_start[i + 1],
                [&](std::uint32_t l, std::uint32_t r) { return order_key(l) < order_key(r); });
  // 3. the sums, then gravity
  const detail::ContactSlots& ps = pair_slots;
  const detail::ContactSlots& ws = wall_slots;
  const Vec3 g = config.gravity;
  for_blocks(n, kParticleBlock, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
      for (std::uint32_t e = touch_start[i]; e < touch_start[i + 1]; ++e) {
        const std::uint32_t entry = touch_entry[e], s = entry >> 2, tag = entry & 3u;
        const detail::ContactSlots& c = tag == 2u ? ws : ps;
        if (tag == 1u) {
          fx = fx - c.fa_x[s]; fy = fy - c.fa_y[s]; fz = fz - c.fa_z[s];
          tx = tx + c.tb_x[s]; ty = ty + c.tb_y[s]; tz = tz + c.tb_z[s];
        } else {
          fx = fx + c.fa_x[s]; fy = fy + c.fa_y[s]; fz = fz + c.fa_z[s];
          tx = tx + c.ta_x[s]; ty = ty + c.ta_y[s]; tz = tz + c.ta_z[s];
        }
      }
      q.force_x[i] = fx + q.mass[i] * g.x;
      q.force_y[i] = fy + q.mass[i] * g.y;
      q.force_z[i] = fz + q.mass[i] * g.z;
      q.torque_x[i] = tx; q.torque_y[i] = ty; q.torque_z[i] = tz;
    }
  });
}

Status World::Impl::check_finite() {
  const detail::ParticleStore& p = store;
  bool bad = false;
  for (std::size_t i = 0; i < p.size() && !bad; ++i) {
    const double s = p.pos_x[i] + p.pos_y[i] + p.pos_z[i] + p.vel_x[i] + p.vel_y[i] + p.vel_z[i] + p.omega_x[i] +
                     p.omega_y[i] + p.omega_z[i];
    bad = !std::isfinite(s);
  }
  if (!bad) return Status::success();
  // lowest stable id first, and the first quantity found non-finite
  for (std::size_t id = 0; id < index_of_id.size(); ++id) {
    const std::int64_t j = index_of_id[id];
    if (j < 0) continue;
    const auto i = static_cast<std::size_t>(j);
    const std::pair<const char*, double> q[] = {{"position.x", p.pos_x[i]}, {"position.y", p.pos_y[i]},
                                                {"position.z", p.pos_z[i]}, {"velocity.x", p.vel_x[i]},
                                                {"velocity.y", p.vel_y[i]}, {"velocity.z", p.vel_z[i]},
                                                {"angular_velocity.x", p.omega_x[i]},
                                                {"angular_velocity.y", p.omega_y[i]},
                                                {"angular_velocity.z", p.omega_z[i]}};
    for (const auto& [name, v] : q)
      if (!std::isfinite(v)) {
        std::ostringstream m;
        m << "non-finite " << name << " = " << v << " of particle id " << id << " at step " << step;
        return Status::error(StatusCode::non_finite_state, m.str());
      }
  }
  return Status::error(StatusCode::non_finite_state, "non-finite state at step " + std::to_string(step));
}

Status World::Impl::step_once() {
  auto t0 = Clock::now();
  kick(0.5 * dt);
  const double max_d2 = drift_and_max_displacement2();
  phase.integration += seconds_since(t0);
  ++step;
  if (max_d2 == INFINITY)  // a centre left the domain, or is NaN: the latter is an error, not a loss
    if (Status s = check_finite(); !s.ok()) return s;
  update_walls_now();

  t0 = Clock::now();
  double wall_speed = 0.0;
  for (const auto& w : walls) {
    const double* v = w.at_rest.velocity;
    wall_speed = std::max(wall_speed, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
  }
  const double wall_travel = wall_speed * static_cast<double>(step - rebuild_step) * dt;
  const double half_skin = 0.5 * skin;
  if (rebuild_needed || skin == 0.0 || max_d2 > half_skin * half_skin || wall_travel > half_skin) rebuild();
  phase.neighbour_upkeep += seconds_since(t0);

  evaluate_forces();
  t0 = Clock::now();
  const bool non_finite = kick(0.5 * dt);
  Status s = non_finite ? check_finite() : Status::success();
  phase.integration += seconds_since(t0);
  ++phase.steps;
  finish_events();
  return s;
}

StepStatus World::advance_steps(std::uint64_t steps) noexcept {
  FloatingPointMode fp;
  StepStatus out;
  Impl& w = *impl_;
  const std::size_t lost_before = w.lost.size();
  try {
    out.status = w.prepare();
    if (out.status.ok() && !w.events.empty()) {  // contacts found at set-up belong to step 0
      for (auto& o : w.observers)
        if (o.on_contact_events) o.on_contact_events(*this, w.events);
      w.events.clear();
    }
    for (std::uint64_t k = 0; k < steps && out.status.ok(); ++k) {
      out.status = w.step_once();
      if (!out.status.ok()) break;
      ++out.steps_done;
      for (auto& o : w.observers) {
        if (o.on_contact_events && !w.events.empty()) o.on_contact_events(*this, w.events);
        if (o.on_step && w.step % o.every_n_steps == 0) o.on_step(*this);
      }
      w.events.clear();
    }
  } catch (const std::bad_alloc&) {
    out.status = Status::error(StatusCode::out_of_memory, "out of memory during advance");
  } catch (const std::exception& e) {
    out.status = Status::error(StatusCode::internal_error, e.what());
  }
  out.lost_particles = w.lost.size() - lost_before;
  return out;
}

StepStatus World::advance(double duration) noexcept {
  StepStatus out;
  if (Status s = detail::check_range("advance.duration", duration, 0.0, detail::Bound::closed, 1e9,
                                     detail::Bound::closed);
      !s.ok()) {
    out.status = s;
    return out;
  }
  {
    FloatingPointMode fp;
    try {
      out.status = impl_->prepare();
    } catch (...) {
      out.status = Status::error(StatusCode::internal_error, "prepare failed");
    }
    if (!out.status.ok()) return out;
  }
  const double dt = impl_->dt;
  return advance_steps(static_cast<std::uint64_t>(std::llround(duration / dt)));
}

}  // namespace dem
