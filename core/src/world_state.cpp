// Binary state of a world: everything a continuation needs for the same bits. Candidate lists
// are not stored: a continuation rebuilds them, and results do not depend on when that happens.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>
#include <sstream>
#include <string_view>
#include <vector>

#include "world_impl.hpp"

namespace dem {

namespace {
// Format 3: a header (magic, version, layout signature, body length, FNV-1a checksum of the body)
// before the body; the body begins with the layout description (the columns by name and size,
// contact_row_columns.hpp's lists), so that a state of another layout is refused naming where
// it differs. The body is checked whole before anything is committed.
constexpr char kMagic[8] = {'D', 'E', 'M', 'S', 'T', 'A', 'T', '3'};
constexpr std::uint32_t kFormatVersion = 3;

struct StateHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t layout;  ///< hash of the columns' count and element sizes and the record sizes
  std::uint64_t body_bytes;
  std::uint64_t checksum;  ///< FNV-1a over the body
};
static_assert(sizeof(StateHeader) == 40);

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

/// The layout a body of this build has: each column by name (rows) or position (particles) and
/// element size, then the record sizes. Entries are separated by ','.
std::string layout_description() {
  std::string d;
  detail::ParticleStore store;
  int k = 0;
  store.for_each_column(
      [&](const auto& c) { d += "particle" + std::to_string(k++) + "/" + std::to_string(sizeof(c[0])) + ","; });
  detail::LiveContacts rows;
  rows.for_each_named_column([&](const char* name, const auto& c) {
    d += std::string("row.") + name + "/" + std::to_string(sizeof(c[0])) + ",";
  });
  d += "lost/" + std::to_string(sizeof(LostParticle)) + ",overlaps/" + std::to_string(sizeof(OverlapStatistics));
  return d;
}

std::uint64_t layout_signature() { return fnv1a(layout_description()); }

/// Where layout `theirs` differs from `ours`, in words.
std::string layout_difference(const std::string& theirs, const std::string& ours) {
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::size_t at = 0;
    while (at <= s.size()) {
      const std::size_t end = std::min(s.find(',', at), s.size());
      v.push_back(s.substr(at, end - at));
      at = end + 1;
    }
    return v;
  };
  const std::vector<std::string> a = split(theirs), b = split(ours);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const std::string there = i < a.size() ? "'" + a[i] + "'" : "nothing",
                    here = i < b.size() ? "'" + b[i] + "'" : "nothing";
  return "entry " + std::to_string(i + 1) + " is " + there + " there and " + here + " here (" +
         std::to_string(a.size()) + " entries there, " + std::to_string(b.size()) + " here; name/bytes)";
}

struct Writer {
  std::ostream& out;
  template <class T>
  void pod(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& t) {
    pod(static_cast<std::uint64_t>(t.size()));
    out.write(t.data(), static_cast<std::streamsize>(t.size()));
  }
  template <class Column>
  void column(const Column& c) {
    column(c, c.size());
  }
  /// the first n entries (a quarter wedge's particles, without the images at the tail)
  template <class Column>
  void column(const Column& c, std::size_t n) {
    pod(static_cast<std::uint64_t>(n));
    out.write(reinterpret_cast<const char*>(c.data()), static_cast<std::streamsize>(n * sizeof(c[0])));
  }
};

struct Reader {
  std::istream& in;
  std::uint64_t left;  ///< bytes of the body not yet read: no length may ask for more
  bool ok = true;
  template <class T>
  void pod(T& v) {
    if (left < sizeof v) ok = false;
    if (!ok) return;
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    left -= sizeof v;
    ok = ok && static_cast<bool>(in);
  }
  void text(std::string& t, std::uint64_t longest) {
    std::uint64_t n = 0;
    pod(n);
    if (!ok || n > left || n > longest) {
      ok = false;
      return;
    }
    left -= n;
    t.resize(n);
    in.read(t.data(), static_cast<std::streamsize>(n));
    ok = ok && static_cast<bool>(in);
  }
  template <class Column>
  void column(Column& c) {
    std::uint64_t n = 0;
    pod(n);
    if (!ok || n > left / sizeof(c[0])) {
      ok = false;
      return;
    }
    left -= n * sizeof(c[0]);
    c.resize(n);
    in.read(reinterpret_cast<char*>(c.data()), static_cast<std::streamsize>(n * sizeof(c[0])));
    ok = ok && static_cast<bool>(in);
  }
};

/// A state whose checksum is right can still be inconsistent (written by hand, or by a bug): the
/// indices a step dereferences are checked before anything is committed.
Status check_consistency(detail::ParticleStore& store, detail::LiveContacts (&rows)[3],
                         const std::vector<std::int64_t>& index_of_id, std::size_t materials, std::size_t walls,
                         std::uint32_t next_particle_id, const Vec3& lo, const Vec3& hi, bool quarter_wedge,
                         double wedge_margin) {
  const double domain_min[3] = {lo.x, lo.y, lo.z}, domain_max[3] = {hi.x, hi.y, hi.z};
  auto bad = [](const std::string& why) { return Status::error(StatusCode::invalid_parameter, "state: " + why); };
  const std::size_t n = store.id.size();
  bool same = true;
  store.for_each_column([&](const auto& c) { same = same && c.size() == n; });
  if (!same) return bad("its particle columns have different lengths");
  if (index_of_id.size() > next_particle_id) return bad("more particle ids than the next id");
  std::size_t mapped = 0;
  for (std::int64_t k : index_of_id) {
    if (k < -1 || k >= static_cast<std::int64_t>(n)) return bad("a particle index out of range");
    mapped += k >= 0;
  }
  if (mapped != n) return bad("its id map does not cover every particle once");
  for (std::size_t i = 0; i < n; ++i) {
    if (store.id[i] >= index_of_id.size() || index_of_id[store.id[i]] != static_cast<std::int64_t>(i))
      return bad("particle " + std::to_string(i) + ": its id " + std::to_string(store.id[i]) + " is not mapped to it");
    if (store.material[i] >= materials) return bad("particle id " + std::to_string(store.id[i]) + ": no such material");
    // the radius within add_sphere's (0, 1] m: a huge one overflows the plate's stud indices (UB)
    if (!(store.radius[i] > 0.0 && store.radius[i] <= 1.0) || !(store.mass[i] > 0.0) || !std::isfinite(store.mass[i]))
      return bad("particle id " + std::to_string(store.id[i]) + ": radius not in (0, 1] m or mass not positive");
    const double x[3] = {store.pos_x[i], store.pos_y[i], store.pos_z[i]};
    for (int d = 0; d < 3; ++d)
      if (!(x[d] >= domain_min[d] && x[d] <= domain_max[d]))  // NaN fails too
        return bad("particle id " + std::to_string(store.id[i]) + ": position outside the domain");
    // a quarter wedge's state holds its particles within the fold margin of the wedge (not a whole
    // vessel's, whose particles would fold onto each other's images)
    const double ox = std::min(x[0], 0.0), oy = std::min(x[1], 0.0);
    if (quarter_wedge && !(std::sqrt(ox * ox + oy * oy) <= wedge_margin * (1.0 + 1e-9)))
      return bad("particle id " + std::to_string(store.id[i]) +
                 ": outside the quarter wedge by more than its fold margin (a whole vessel's state?)");
    if (!std::isfinite(store.vel_x[i] + store.vel_y[i] + store.vel_z[i] + store.omega_x[i] + store.omega_y[i] +
                       store.omega_z[i]))
      return bad("particle id " + std::to_string(store.id[i]) + ": a velocity is not finite");
  }
  const std::size_t laws = materials * materials;
  auto id_ok = [&](std::uint64_t id) { return id < index_of_id.size() && index_of_id[id] >= 0; };
  // a quarter wedge's pair partner may be an image: its particle's id | k << 30
  const std::uint64_t partner_mask = quarter_wedge ? World::Impl::kSourceIdMask : 0xffffffffu;
  const char* names[3] = {"pair", "wall", "plate/mesh"};
  for (int t = 0; t < 3; ++t) {
    detail::LiveContacts& r = rows[t];
    const std::size_t m = r.key.size();
    same = true;
    r.for_each_column([&](const auto& c) { same = same && c.size() == m; });
    if (!same) return bad(std::string(names[t]) + " contact columns have different lengths");
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint64_t key = r.key[k];
      const bool ok = r.a[k] < n && r.law[k] < laws &&
                      (t == 0 ? r.b[k] < n && id_ok(key >> 32) && id_ok(key & partner_mask)
                              : id_ok(key >> 32) && ((key >> 24) & 0xffu) < walls && (t == 2 || r.b[k] < walls));
      if (!ok)
        return bad(std::string(names[t]) + " contact " + std::to_string(k) + ": a particle, wall or law out of range");
    }
  }
  return Status::success();
}

}  // namespace

Status World::write_state(std::ostream& file) const noexcept {
  try {
    const Impl& w = *impl_;
    std::ostringstream out(std::ios::binary);
    Writer wr{out};
    wr.text(layout_description());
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
    // without a quarter wedge's images (made again by the continuation's rebuild); a pair row's
    // image partner is written as its particle's index (rows re-link by key)
    const std::size_t n_real = w.real_count();
    store.for_each_column([&](const auto& c) { wr.column(c, n_real); });
    // (from the key: after an edit dropped the images, a row's b may still name one)
    const bool remap = w.config.quarter_wedge;
    std::vector<std::uint32_t> pair_b;
    if (remap) {
      pair_b.assign(w.pair_rows.b.begin(), w.pair_rows.b.end());
      for (std::size_t r = 0; r < pair_b.size(); ++r) {
        const auto partner = static_cast<std::uint32_t>(w.pair_rows.key[r] & World::Impl::kSourceIdMask);
        const std::int64_t i = partner < w.index_of_id.size() ? w.index_of_id[partner] : -1;
        if (pair_b[r] >= n_real) pair_b[r] = i >= 0 ? static_cast<std::uint32_t>(i) : 0;
      }
    }
    for (const detail::LiveContacts* rows : {&w.pair_rows, &w.wall_rows, &w.feature_rows})
      const_cast<detail::LiveContacts*>(rows)->for_each_column([&](const auto& c) {
        if (static_cast<const void*>(&c) == static_cast<const void*>(&w.pair_rows.b) && remap)
          wr.column(pair_b);
        else
          wr.column(c);
      });
    wr.column(w.index_of_id);
    wr.pod(static_cast<std::uint64_t>(w.lost.size()));
    for (const LostParticle& l : w.lost) wr.pod(l);
    wr.pod(w.overlaps);
    const std::string_view body = out.view();
    StateHeader h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.version = kFormatVersion;
    h.layout = layout_signature();
    h.body_bytes = body.size();
    h.checksum = fnv1a(body);
    file.write(reinterpret_cast<const char*>(&h), sizeof h);
    file.write(body.data(), static_cast<std::streamsize>(body.size()));
    if (!file) return Status::error(StatusCode::invalid_state, "writing the state failed");
    return Status::success();
  } catch (const std::exception& e) {
    return Status::error(StatusCode::internal_error, e.what());
  }
}

Status World::read_state(std::istream& file) noexcept {
  try {
    Impl& w = *impl_;
    StateHeader h{};
    file.read(reinterpret_cast<char*>(&h), sizeof h);
    const auto got = static_cast<std::size_t>(file.gcount());
    if (got >= 8 && std::memcmp(h.magic, kMagic, 7) == 0 && h.magic[7] >= '1' && h.magic[7] < kMagic[7])
      return Status::error(StatusCode::invalid_parameter,
                           std::string("state: written by an older version (state format ") + h.magic[7] +
                               "; this build reads format 3)");
    if (got < sizeof kMagic || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
      return Status::error(StatusCode::invalid_parameter, "state: not a DEM state (bad magic)");
    if (got < sizeof h) return Status::error(StatusCode::invalid_parameter, "state: truncated header");
    if (h.version != kFormatVersion)
      return Status::error(StatusCode::invalid_parameter, "state: format " + std::to_string(h.version) +
                                                              ", this build reads " + std::to_string(kFormatVersion));
    // the body, read in pieces so that a corrupt length cannot ask for more memory than the file has
    std::string body;
    for (std::uint64_t left = h.body_bytes; left > 0 && file;) {
      const std::size_t piece = static_cast<std::size_t>(std::min<std::uint64_t>(left, 1u << 24));
      const std::size_t at = body.size();
      body.resize(at + piece);
      file.read(body.data() + at, static_cast<std::streamsize>(piece));
      body.resize(at + static_cast<std::size_t>(file.gcount()));
      left -= static_cast<std::uint64_t>(file.gcount());
    }
    if (body.size() != h.body_bytes)
      return Status::error(StatusCode::invalid_parameter, "state: truncated (" + std::to_string(body.size()) + " of " +
                                                              std::to_string(h.body_bytes) + " bytes)");
    if (fnv1a(body) != h.checksum)
      return Status::error(StatusCode::invalid_parameter,
                           "state: damaged (its checksum does not match: changed after it was written)");
    const std::uint64_t body_bytes = body.size();
    std::istringstream in(std::move(body), std::ios::binary);
    Reader rd{in, body_bytes};
    std::string layout;
    rd.text(layout, 1u << 16);
    const std::string ours = layout_description();
    if (!rd.ok || layout != ours)
      return Status::error(StatusCode::invalid_parameter,
                           "state: its particle and contact columns differ from this build's (another version): " +
                               (rd.ok ? layout_difference(layout, ours) : std::string("no layout description")));
    if (h.layout != layout_signature())
      return Status::error(
          StatusCode::invalid_parameter,
          "state: its header's layout signature does not match its layout description (a damaged header)");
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
    // every number the dynamics go on from is finite (a NaN wall angle reached the plate's stud
    // index as UB: a libFuzzer input, tests/fuzz/regressions/restart/)
    if (!(std::isfinite(dt) && dt > 0.0))
      return Status::error(StatusCode::invalid_parameter, "state: time step must be finite and > 0");
    if (!(std::isfinite(skin) && skin >= 0.0))
      return Status::error(StatusCode::invalid_parameter, "state: skin must be finite and >= 0");
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      bool finite = std::isfinite(kinds[i].second);
      for (double x : motion[i]) finite = finite && std::isfinite(x);
      if (!finite)
        return Status::error(
            StatusCode::invalid_parameter,
            "state: wall " + std::to_string(i) + "'s motion (point, velocity, angular velocity) is not finite");
    }
    const double now = static_cast<double>(step) * dt;
    for (std::size_t i = 0; i < angles.size(); ++i)
      if (!std::isfinite(angles[i].first) || !std::isfinite(angles[i].second) ||
          !std::isfinite(angles[i].first + angles[i].second * now))
        return Status::error(
            StatusCode::invalid_parameter,
            "state: feature wall " + std::to_string(i) + "'s angle is not finite at step " + std::to_string(step));
    detail::ParticleStore store;
    store.for_each_column([&](auto& c) { rd.column(c); });
    detail::LiveContacts rows[3];
    for (auto& r : rows) r.for_each_column([&](auto& c) { rd.column(c); });
    std::vector<std::int64_t> index_of_id;
    rd.column(index_of_id);
    std::uint64_t nlost = 0;
    rd.pod(nlost);
    std::vector<LostParticle> lost(rd.ok && nlost <= rd.left / sizeof(LostParticle) ? nlost : 0);
    if (lost.size() != nlost) rd.ok = false;
    for (auto& l : lost) rd.pod(l);
    OverlapStatistics overlaps;
    rd.pod(overlaps);
    if (!rd.ok) return Status::error(StatusCode::invalid_parameter, "state: truncated or corrupt");
    if (rd.left != 0)
      return Status::error(StatusCode::invalid_parameter,
                           "state: " + std::to_string(rd.left) + " bytes after the end of the state");
    if (Status s = check_consistency(store, rows, index_of_id, w.materials.size(), w.walls.size(), next_pid,
                                     w.config.domain_min, w.config.domain_max, w.config.quarter_wedge,
                                     w.config.quarter_wedge_margin >= 0.0 ? w.config.quarter_wedge_margin
                                     : w.config.skin >= 0.0               ? w.config.skin
                                                                          : skin);
        !s.ok())
      return s;
    // all read and consistent: commit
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
    w.image_count = 0;  // the rebuild below makes a quarter wedge's images again
    w.image_source.clear();
    w.image_turns.clear();
    w.image_of.clear();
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
    w.unchecked_particles.clear();  // the state replaces the spheres added before it, checked or not
    // a host's loads and removals named the particles before it: they go (loads are the host's,
    // not in the state: set them again)
    w.load_kept.clear();
    w.load_next.clear();
    w.any_kept_load = w.any_next_load = false;
    w.removal_requested.clear();
    w.removal_pending = false;
    w.removed_count = 0;    // not in the state: counted from the read on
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
