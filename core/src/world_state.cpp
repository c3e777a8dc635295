// Binary state of a world: everything a continuation needs for the same bits. Candidate lists
// are not stored: a continuation rebuilds them, and results do not depend on when that happens.
#include <array>
#include <cstring>
#include <istream>
#include <ostream>

#include "world_impl.hpp"

namespace dem {

namespace {
constexpr char kMagic[8] = {'D', 'E', 'M', 'S', 'T', 'A', 'T', '1'};

struct Writer {
  std::ostream& out;
  template <class T>
  void pod(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class Column>
  void column(const Column& c) {
    pod(static_cast<std::uint64_t>(c.size()));
    out.write(reinterpret_cast<const char*>(c.data()), static_cast<std::streamsize>(c.size() * sizeof(c[0])));
  }
};

struct Reader {
  std::istream& in;
  bool ok = true;
  template <class T>
  void pod(T& v) {
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    ok = ok && static_cast<bool>(in);
  }
  template <class Column>
  void column(Column& c) {
    std::uint64_t n = 0;
    pod(n);
    if (!ok || n > (std::uint64_t{1} << 36)) {
      ok = false;
      return;
    }
    c.resize(n);
    in.read(reinterpret_cast<char*>(c.data()), static_cast<std::streamsize>(n * sizeof(c[0])));
    ok = ok && static_cast<bool>(in);
  }
};

}  // namespace

Status World::write_state(std::ostream& out) const noexcept {
  try {
    const Impl& w = *impl_;
    Writer wr{out};
    out.write(kMagic, sizeof kMagic);
    wr.pod(static_cast<std::uint64_t>(w.materials.size()));
    wr.pod(static_cast<std::uint64_t>(w.walls.size()));
    wr.pod(w.step);
    wr.pod(w.dt);
    wr.pod(w.skin);
    wr.pod(w.next_particle_id);
    wr.pod(w.next_contact_id);
    for (const auto& wall : w.walls) {
      wr.pod(wall.at_rest.kind);
      wr.pod(wall.at_rest.angular_velocity);
      for (int d = 0; d < 3; ++d) wr.pod(wall.at_rest.point[d]);  // set_wall_velocity moves both
      for (int d = 0; d < 3; ++d) wr.pod(wall.at_rest.velocity[d]);
    }
    for (const auto& f : w.feature_walls) {
      double a = 0, b = 0;
      f->angle_state(a, b);
      wr.pod(a);
      wr.pod(b);
    }
    auto& store = const_cast<detail::ParticleStore&>(w.store);
    store.for_each_column([&](const auto& c) { wr.column(c); });
    for (const detail::LiveContacts* rows : {&w.pair_rows, &w.wall_rows, &w.feature_rows})
      const_cast<detail::LiveContacts*>(rows)->for_each_column([&](const auto& c) { wr.column(c); });
    wr.column(w.index_of_id);
    wr.pod(static_cast<std::uint64_t>(w.lost.size()));
    for (const LostParticle& l : w.lost) wr.pod(l);
    wr.pod(w.overlaps);
    if (!out) return Status::error(StatusCode::invalid_state, "writing the state failed");
    return Status::success();
  } catch (const std::exception& e) {
    return Status::error(StatusCode::internal_error, e.what());
  }
}

Status World::read_state(std::istream& in) noexcept {
  try {
    Impl& w = *impl_;
    char magic[sizeof kMagic];
    in.read(magic, sizeof magic);
    if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
      return Status::error(StatusCode::invalid_parameter, "state: not a DEM state (bad magic)");
    Reader rd{in};
    std::uint64_t materials = 0, walls = 0;
    rd.pod(materials);
    rd.pod(walls);
    if (!rd.ok || materials != w.materials.size() || walls != w.walls.size())
      return Status::error(StatusCode::invalid_parameter,
                           "state: written by a world with " + std::to_string(materials) + " materials and " +
                               std::to_string(walls) + " walls; this one has " + std::to_string(w.materials.size()) +
                               " and " + std::to_string(w.walls.size()));
    // everything is read into locals first, so a failed read leaves the world as it was
    std::uint64_t step = 0;
    double dt = 0, skin = 0;
    std::uint32_t next_pid = 0;
    std::uint64_t next_cid = 0;
    rd.pod(step);
    rd.pod(dt);
    rd.pod(skin);
    rd.pod(next_pid);
    rd.pod(next_cid);
    std::vector<std::pair<double, double>> kinds(w.walls.size());
    std::vector<std::array<double, 6>> motion(kinds.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      rd.pod(kinds[i].first);
      rd.pod(kinds[i].second);
      for (double& x : motion[i]) rd.pod(x);
    }
    std::vector<std::pair<double, double>> angles(w.feature_walls.size());
    for (auto& a : angles) {
      rd.pod(a.first);
      rd.pod(a.second);
    }
    if (!rd.ok) return Status::error(StatusCode::invalid_parameter, "state: truncated header");
    for (std::size_t i = 0; i < kinds.size(); ++i)
      if (kinds[i].first != w.walls[i].at_rest.kind)
        return Status::error(StatusCode::invalid_parameter, "state: wall " + std::to_string(i) + " is of another kind");
    detail::ParticleStore store;
    store.for_each_column([&](auto& c) { rd.column(c); });
    detail::LiveContacts rows[3];
    for (auto& r : rows) r.for_each_column([&](auto& c) { rd.column(c); });
    std::vector<std::int64_t> index_of_id;
    rd.column(index_of_id);
    std::uint64_t nlost = 0;
    rd.pod(nlost);
    std::vector<LostParticle> lost(rd.ok && nlost < (1u << 30) ? nlost : 0);
    for (auto& l : lost) rd.pod(l);
    OverlapStatistics overlaps;
    rd.pod(overlaps);
    if (!rd.ok) return Status::error(StatusCode::invalid_parameter, "state: truncated or corrupt");
    // all read: commit
    w.step = step;
    w.dt = dt;
    // the skin only decides when lists are rebuilt, never a result: a continuation may choose its own
    w.skin = w.config.skin >= 0.0 ? w.config.skin : skin;
    w.next_particle_id = next_pid;
    w.next_contact_id = next_cid;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      w.walls[i].at_rest.angular_velocity = kinds[i].second;
      for (int d = 0; d < 3; ++d) w.walls[i].at_rest.point[d] = motion[i][d];
      for (int d = 0; d < 3; ++d) w.walls[i].at_rest.velocity[d] = motion[i][3 + d];
    }
    for (std::size_t i = 0; i < angles.size(); ++i)
      w.feature_walls[i]->set_angle_state(angles[i].first, angles[i].second);
    w.store = std::move(store);
    w.pair_rows = std::move(rows[0]);
    w.wall_rows = std::move(rows[1]);
    w.feature_rows = std::move(rows[2]);
    w.pair_rows_before = w.pair_rows.size();
    w.wall_rows_before = w.wall_rows.size();
    w.feature_rows_before = w.feature_rows.size();
    w.index_of_id = std::move(index_of_id);
    w.lost = std::move(lost);
    w.overlaps = overlaps;
    w.events.clear();
    w.tables_dirty = true;  // law table and time-step check
    w.rebuild_needed = true;
    w.forces_valid = true;  // forces and torques of the last step came with the state
    w.pair_slots = {};
    w.wall_slots = {};
    w.feature_candidates.clear();
    w.update_walls_now();
    if (Status s = w.rebuild_law_table(); !s.ok()) return s;
    w.rebuild();  // candidates for the stored contacts: rows re-link by key
    return Status::success();
  } catch (const std::exception& e) {
    return Status::error(StatusCode::internal_error, e.what());
  }
}

}  // namespace dem
