// One time step (velocity Verlet, kick-drift-kick) and advance(). Data flow of a step:
//   kick v += dt/2 F/m, w += dt/2 T/I ; drift x += dt v        (per particle)
//   rebuild if the two largest displacements (or the largest and a wall's travel) add up to > skin,
//   or a particle left the domain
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
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr std::size_t kRowBlock = 512;  // live contacts are few: small blocks so both cores get some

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

Status World::Impl::prepare() {
  if (tables_dirty) {
    if (Status s = rebuild_law_table(); !s.ok()) return s;
    dt = time_step_now();  // fixed from the first resolution on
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
    if (!unchecked_particles.empty())  // once per batch of new spheres, never per step
      if (Status s = check_new_particles(); !s.ok()) return s;
    setting_up = true;  // no time passes at this evaluation: no spring or statistic advances
    evaluate_forces();
    setting_up = false;
    // F = contact + m g, as the kick forms it
    detail::ParticleStore& p = store;
    const Vec3 g = config.gravity;
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.force_x[i] = p.contact_x[i] + p.mass[i] * g.x;
      p.force_y[i] = p.contact_y[i] + p.mass[i] * g.y;
      p.force_z[i] = p.contact_z[i] + p.mass[i] * g.z;
    }
    finish_events();  // contacts present at set-up begin at this step
    forces_valid = true;
  }
  return Status::success();
}

kernels::KickArgs World::Impl::kick_args(double half_dt, bool new_forces, std::size_t begin, std::size_t end) {
  detail::ParticleStore& p = store;
  return {p.vel_x.data(),
          p.vel_y.data(),
          p.vel_z.data(),
          p.omega_x.data(),
          p.omega_y.data(),
          p.omega_z.data(),
          p.force_x.data(),
          p.force_y.data(),
          p.force_z.data(),
          p.contact_x.data(),
          p.contact_y.data(),
          p.contact_z.data(),
          p.mass.data(),
          p.torque_x.data(),
          p.torque_y.data(),
          p.torque_z.data(),
          p.inv_mass.data(),
          p.inv_inertia.data(),
          {config.gravity.x, config.gravity.y, config.gravity.z},
          half_dt,
          new_forces,
          begin,
          end};
}

std::pair<double, double> World::Impl::kick_drift_and_largest_displacements2() {
  detail::ParticleStore& p = store;
  const std::size_t n = real_count();  // a quarter wedge's images are copied from their particles after
  const std::size_t nblocks = (n + kParticleBlock - 1) / kParticleBlock;
  std::vector<double> block_max(nblocks, 0.0), block_second(nblocks, 0.0);
  kernels::DriftArgs frame{p.pos_x.data(),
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
                           0,
                           0};
  // the skin frame's turn since the rebuild (any turn is a valid frame; this one follows the flow)
  if (skin_frame_on) {
    const double* n = skin_frame_n;
    const double theta = skin_frame_omega * static_cast<double>(step + 1 - rebuild_step) * dt;
    const double c = std::cos(theta), s = std::sin(theta), t = 1.0 - c;
    double* m = frame.reference_turn;  // Rodrigues: R = c I + s [n]x + t n n^T
    m[0] = c + t * n[0] * n[0], m[1] = t * n[0] * n[1] - s * n[2], m[2] = t * n[0] * n[2] + s * n[1];
    m[3] = t * n[1] * n[0] + s * n[2], m[4] = c + t * n[1] * n[1], m[5] = t * n[1] * n[2] - s * n[0];
    m[6] = t * n[2] * n[0] - s * n[1], m[7] = t * n[2] * n[1] + s * n[0], m[8] = c + t * n[2] * n[2];
    const double o[3] = {config.skin_frame_point.x, config.skin_frame_point.y, config.skin_frame_point.z};
    for (int r = 0; r < 3; ++r)
      frame.reference_shift[r] = o[r] - (m[3 * r] * o[0] + m[3 * r + 1] * o[1] + m[3 * r + 2] * o[2]);
    frame.turn_reference = true;
  }
  for_blocks(n, kParticleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    kernels::DriftArgs d = frame;
    d.begin = begin;
    d.end = end;
    (void)kernels->kick(kick_args(0.5 * dt, false, begin, end));  // a non-finite velocity shows in the drift
    d.second_largest = &block_second[blk];
    block_max[blk] = kernels->drift(d);
  });
  refresh_images();
  double first = 0.0, second = 0.0;  // the two largest over all blocks (max and min: any order)
  for (std::size_t b = 0; b < nblocks; ++b) {
    second = std::max(second, std::min(first, block_max[b]));
    first = std::max(first, block_max[b]);
    second = std::max(second, block_second[b]);
  }
  return {first, second};
}

namespace {
void prepare_blocks(std::vector<World::Impl::BlockLists>& blocks, std::size_t n) {
  if (blocks.size() < n) blocks.resize(n);
  for (auto& b : blocks) {
    if (b.began.size() < World::Impl::kSlotBlock) {
      b.began.resize(World::Impl::kSlotBlock);
      b.ended.resize(World::Impl::kSlotBlock);
    }
    b.n_began = b.n_ended = 0;
  }
}
}  // namespace

bool World::Impl::evaluate_forces(bool then_kick) {
  ++contacts_version;  // the contact views are made again at their next call
  const detail::ParticleStore& p = store;
  const kernels::ParticleColumns columns = p.columns();
  // 1. filters: which candidates touch; begins and ends (each block owns its slots and lists)
  auto t0 = Clock::now();
  // The pair filter reads only the gap bins that can touch (pair_filter_ranges); not with liquid
  // bridges, whose contacts outlive the touch, and not before the bins exist.
  const bool by_gap = !any_bridge && !pair_gap_bins.start.empty() && pair_gap_bins.start.back() == pair_slots.size();
  if (by_gap) pair_filter_ranges(closable_since_rebuild, pair_ranges);
  auto filter = [&](detail::CandidateSlots& slots, std::vector<BlockLists>& blocks, auto pass, bool pairs) {
    const kernels::CandidateColumns cand = slots.columns();
    prepare_blocks(blocks, (slots.size() + kSlotBlock - 1) / kSlotBlock);
    for_blocks(slots.size(), kSlotBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      BlockLists& out = blocks[blk];
      kernels::FilterArgs f{columns,          cand, walls_now.data(), begin, end,
                            out.began.data(), 0,    out.ended.data(), 0,     any_bridge ? law_table.data() : nullptr};
      if (pairs && !any_bridge) {  // slots whose gap at the rebuild is wider than can have closed since are passed over
        f.gap_at_rebuild = slots.gap.data();
        f.closable = closable_since_rebuild;
      }
      if (pairs && by_gap) {  // the block's part of each range the bins leave to read, in slot order
        auto r = std::partition_point(pair_ranges.begin(), pair_ranges.end(),
                                      [&](const std::pair<std::size_t, std::size_t>& q) { return q.second <= begin; });
        for (; r != pair_ranges.end() && r->first < end; ++r) {
          f.begin = std::max(begin, r->first);
          f.end = std::min(end, r->second);
          pass(f);
        }
      } else {
        pass(f);
      }
      out.n_began = f.n_began;
      out.n_ended = f.n_ended;
    });
  };
  filter(pair_slots, pair_blocks, kernels->pair_filter, true);
  const auto t1 = Clock::now();
  filter(wall_slots, wall_blocks, kernels->wall_filter, false);
  feature_filter();
  const auto t2 = Clock::now();
  // 2. rows: ended contacts leave, new ones join (serial, in block order)
  update_rows();
  update_feature_rows();
  const auto t3 = Clock::now();
  // 3. the contact law over the dense live rows
  //    (then the rolling part, if a law has one, on the same block: a torque of its own; with a
  //    model per pair, each pass runs each run of rows of one model)
  const bool rolling = any_rolling;
  auto law = [&](detail::LiveContacts& rows, auto pass, auto rolling_pass) {
    const kernels::ContactColumns c = rows.columns();
    for_blocks(rows.size(), kRowBlock, [&](std::size_t, std::size_t begin, std::size_t end) {
      // no time passes at the set-up evaluation (before the first step, and again after spheres,
      // walls or laws were added): the springs (tangential, rolling) keep their stretch and the
      // statistics their sums, as LIGGGHTS' setup pass writes no history
      const double step = setting_up ? 0.0 : dt;
      const kernels::LawArgs args{columns,        c,           law_table.data(), walls_now.data(), step,
                                  begin,          end,         contact_model,    hooke_iterations, rolling_model,
                                  cohesion_model, row_groups()};
      pass(args);
      if (rolling) rolling_pass(args);
    });
  };
  law(pair_rows, kernels->pair_law, kernels->pair_rolling);
  const auto t4 = Clock::now();
  law(wall_rows, kernels->wall_law, kernels->wall_rolling);
  law(feature_rows, kernels->surface_law, kernels->wall_rolling);
  const auto t5 = Clock::now();
  using std::chrono::duration;
  phase.pair_contacts += duration<double>(t1 - t0).count() + duration<double>(t4 - t3).count();
  phase.wall_contacts += duration<double>(t2 - t1).count() + duration<double>(t5 - t4).count();
  phase.neighbour_upkeep += duration<double>(t3 - t2).count();

  t0 = Clock::now();
  const bool non_finite = sum_contact_forces(then_kick);
  phase.integration += seconds_since(t0);
  return non_finite;
}

// Schiller-Naumann drag (WorldConfig::air_drag) on each particle's velocity, added to its contact
// sum (the kick adds m g): one scalar loop for every kernel path, per particle, so no bit depends on
// the path or the thread count.
void World::Impl::add_air_drag(std::size_t begin, std::size_t end) {
  detail::ParticleStore& p = store;
  const double rho = config.air_drag.density, mu = config.air_drag.viscosity;
  for (std::size_t i = begin; i < end; ++i) {
    const double vx = p.vel_x[i], vy = p.vel_y[i], vz = p.vel_z[i];
    const double speed = std::sqrt(vx * vx + vy * vy + vz * vz), d = 2.0 * p.radius[i];
    const double re = rho * speed * d / mu;
    // F = -c v: Stokes with Schiller-Naumann's factor, finite at rest; Newton's C_D = 0.44 above Re 1000
    const double c = re <= 1000.0 ? 3.0 * M_PI * mu * d * (1.0 + 0.15 * std::pow(re, 0.687))
                                  : 0.5 * rho * 0.44 * M_PI * p.radius[i] * p.radius[i] * speed;
    p.contact_x[i] -= c * vx;
    p.contact_y[i] -= c * vy;
    p.contact_z[i] -= c * vz;
  }
}

Status World::Impl::check_finite() {
  const detail::ParticleStore& p = store;
  bool bad = false;
  for (std::size_t i = 0; i < real_count() && !bad; ++i) {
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
    const std::pair<const char*, double> q[] = {
        {"position.x", p.pos_x[i]},           {"position.y", p.pos_y[i]},
        {"position.z", p.pos_z[i]},           {"velocity.x", p.vel_x[i]},
        {"velocity.y", p.vel_y[i]},           {"velocity.z", p.vel_z[i]},
        {"angular_velocity.x", p.omega_x[i]}, {"angular_velocity.y", p.omega_y[i]},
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
  const auto [max_d2, second_d2] = kick_drift_and_largest_displacements2();  // v += dt/2 F/m, x += dt v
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
  // A candidate pair was within r_a + r_b + skin at the rebuild, so it cannot touch before its two
  // particles' displacements add up to the skin: the trigger is the two largest displacements'
  // sum (and, for a moving wall, the largest displacement plus the wall's travel). With a skin
  // frame, a hair below the skin: its turn is exact to rounding, not bit-exact.
  const double reach = skin * (skin_frame_omega != 0.0 ? 1.0 - 1e-9 : 1.0);
  const double d1 = std::sqrt(max_d2);
  // a quarter wedge's particle and its own quarter-turn image close their gap by up to sqrt(2) d1
  // (|d - R d| <= sqrt(2) |d| for a quarter turn R): the second largest then counts as d1 (sqrt(2) - 1)
  const double d2 = config.quarter_wedge ? std::max(std::sqrt(second_d2), (M_SQRT2 - 1.0) * (1.0 + 1e-12) * d1)
                                         : std::sqrt(second_d2);
  // a rounding margin far above the distances' rounding (~1e-18 m) and far below any gap that matters
  // (the largest so far: any bound at or above the current one is valid)
  closable_since_rebuild = std::max(closable_since_rebuild, (d1 + d2) * (1.0 + 1e-9) + kGapMargin);
  // a quarter wedge folds (at a rebuild) when a particle is further out than its margin
  const bool fold = config.quarter_wedge && wedge_outside2() > wedge_fold_margin() * wedge_fold_margin();
  if (fold || rebuild_needed || skin == 0.0 || !(d1 + d2 <= reach) || !(d1 + wall_travel <= reach)) rebuild();
  phase.neighbour_upkeep += seconds_since(t0);

  const bool non_finite = evaluate_forces(true);  // the closing half kick runs inside the sums' pass
  if (any_next_load) {                            // a next-step load has had its evaluation
    std::fill(load_next.begin(), load_next.end(), 0.0);
    any_next_load = false;
  }
  t0 = Clock::now();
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
  if (w.advancing) {
    out.status = Status::error(StatusCode::invalid_state,
                               "advance called from an observer's callback (advance after it returns)");
    return out;
  }
  w.advancing = true;
  struct Done {
    bool& flag;
    ~Done() { flag = false; }
  } done{w.advancing};
  const std::size_t lost_before = w.lost.size();
  try {
    out.status = w.prepare();
    // each round's events are taken out first: those an observer's edit makes (a removal's ends)
    // stay for the next round, and the span a callback holds stays valid
    std::vector<ContactEvent> events;
    if (out.status.ok() && !w.events.empty()) {  // contacts found at set-up belong to step 0
      events.swap(w.events);
      w.events.clear();
      w.for_observers([&](Impl::ObserverEntry& e) {
        if (e.observer.on_contact_events) e.observer.on_contact_events(*this, events);
      });
      events.clear();
    }
    for (std::uint64_t k = 0; k < steps && out.status.ok(); ++k) {
      if (!w.forces_valid) {  // an observer edited the world (removal, positions, spheres): forces again
        out.status = w.prepare();
        if (!out.status.ok()) break;
      }
      out.status = w.step_once();
      if (!out.status.ok()) break;
      ++out.steps_done;
      // this step's events; those an observer's edit makes (a removal's ends) go with the next step's
      events.swap(w.events);
      w.events.clear();
      Status stop;
      w.for_observers([&](Impl::ObserverEntry& e) {
        const Observer& o = e.observer;
        if (o.on_contact_events && !events.empty()) o.on_contact_events(*this, events);
        if (e.removed || w.step % o.every_n_steps != 0) return;
        if (o.on_step) o.on_step(*this);
        if (e.removed || !o.on_step_status || !stop.ok()) return;
        stop = o.on_step_status(*this);
        if (!stop.ok()) stop.message = "observer " + std::to_string(e.id) + ": " + stop.message;
      });
      events.clear();
      if (!stop.ok()) {
        out.status = std::move(stop);
        out.stopped_by_observer = true;
        break;
      }
    }
  } catch (const std::bad_alloc&) {
    out.status = Status::error(StatusCode::out_of_memory, "out of memory during advance");
  } catch (const std::exception& e) {
    out.status = Status::error(StatusCode::internal_error, e.what());
  } catch (...) {
    out.status =
        Status::error(StatusCode::internal_error, "an exception that is not a std::exception (an observer's?)");
  }
  out.lost_particles = w.lost.size() - lost_before;
  return out;
}

StepStatus World::advance(double duration) noexcept {
  StepStatus out;
  if (Status s =
          detail::check_range("advance.duration", duration, 0.0, detail::Bound::closed, 1e9, detail::Bound::closed);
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
