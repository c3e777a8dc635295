// MeshContact::liggghts against LIGGGHTS 3.8 itself: one pellet (r = 1 mm, 1500 kg/m^3) on a
// static STL of a 20 x 20 mm floor with a 4 x 4 x 1 mm stud, LIGGGHTS' hooke law (Y = 5e6 Pa,
// nu = 0.3, e = 0.25, mu = 1: kn = kt = 857.39 N/m), dt = 1e-6 s, gravity 9.81 m/s^2: (a) rolled
// off the stud's top edge, (b) thrown onto its top corner, (c) thrown obliquely onto that corner,
// each on two orderings of the same triangles (floor first, top first), which change which
// triangle owns each edge and corner. LIGGGHTS' runs (bench/peer/mesh_contact/, run_all.sh):
// the pellet's state every 100 steps and the steps at which its set of touching triangles
// changes (at its dump's 10-step resolution). Here: the same set of touching triangles in the
// same order, each change within one dump interval (10 steps) of LIGGGHTS', and the trajectory
// within 1e-14 m, 1e-11 m/s and 1e-9 rad/s of LIGGGHTS' through the whole run (its dump prints 13
// significant digits: 5e-16 m, 5e-14 m/s, 3e-11 rad/s at these magnitudes; measured at most
// 5.3e-16 m, 4.2e-13 m/s and 6.2e-11 rad/s, printed: positions to the printed digits, velocities
// and spins within ten times them). The top-first roll is the case where LIGGGHTS' rules give a
// face and an edge contact at once (the side triangle owns the top edge): the patch mode (one
// contact per stud) must miss it by more than the tolerance (it misses it by 8 um and 0.08 m/s);
// on the other five cases it happens to follow LIGGGHTS as closely (printed, not asserted).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dem/dem.hpp"
#include "mesh_body.hpp"
#include "stl_reader.hpp"

#ifndef DEM_SOURCE_DIR
#error "DEM_SOURCE_DIR must name the source tree"
#endif

namespace dem {
namespace {

const std::string kDir = std::string(DEM_SOURCE_DIR) + "/bench/peer/mesh_contact/";

template <class T>
T must(Result<T> r) {
  EXPECT_TRUE(r.ok()) << r.status().message;
  return std::move(r).value();
}

struct Sample {
  long step;
  double x[3], v[3], w[3];
};
struct Change {
  long step;
  std::vector<std::uint32_t> triangles;
};

std::vector<std::uint32_t> parse_ids(const std::string& s) {
  std::vector<std::uint32_t> ids;
  if (s == "-") return ids;
  std::stringstream in(s);
  std::string tok;
  while (std::getline(in, tok, ',')) ids.push_back(static_cast<std::uint32_t>(std::stoul(tok)));
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::vector<Sample> read_trajectory(const std::string& tag) {
  std::ifstream in(kDir + "runs/traj_" + tag + ".txt");
  EXPECT_TRUE(in) << tag;
  std::vector<Sample> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream s(line);
    Sample a{};
    double t;
    s >> a.step >> t;
    for (double& x : a.x) s >> x;
    for (double& x : a.v) s >> x;
    for (double& x : a.w) s >> x;
    out.push_back(a);
  }
  return out;
}

std::vector<Change> read_changes(const std::string& tag) {
  std::ifstream in(kDir + "runs/events_" + tag + ".txt");
  EXPECT_TRUE(in) << tag;
  std::vector<Change> out;
  std::string line;
  std::getline(in, line);  // the title
  while (std::getline(in, line)) {
    std::stringstream s(line);
    Change c;
    double t;
    std::string ids;
    if (!(s >> c.step >> t >> ids)) continue;
    c.triangles = parse_ids(ids);
    out.push_back(c);
  }
  return out;
}

/// The pellet of a LIGGGHTS data file: position from "Atoms", velocity and spin from "Velocities".
void read_pellet(const std::string& file, Vec3& x, Vec3& v, Vec3& w) {
  std::ifstream in(kDir + file);
  ASSERT_TRUE(in) << file;
  std::string line, section;
  while (std::getline(in, line)) {
    if (line == "Atoms" || line == "Velocities") {
      section = line;
      continue;
    }
    std::stringstream s(line);
    int id;
    if (!(s >> id)) continue;
    if (section == "Atoms") {
      int type;
      double d, rho;
      s >> type >> d >> rho >> x.x >> x.y >> x.z;
    } else if (section == "Velocities") {
      s >> v.x >> v.y >> v.z >> w.x >> w.y >> w.z;
    }
  }
}

struct Case {
  const char* tag;
  const char* stl;
  const char* data;
  double t_end;
};
const Case kCases[] = {
    {"a_edge_floor_first", "stud_floor_first.stl", "edge_roll.data", 0.034},
    {"a_edge_top_first", "stud_top_first.stl", "edge_roll.data", 0.034},
    {"b_corner_floor_first", "stud_floor_first.stl", "corner_throw.data", 0.060},
    {"b_corner_top_first", "stud_top_first.stl", "corner_throw.data", 0.060},
    {"c_corner_oblique_floor_first", "stud_floor_first.stl", "corner_oblique.data", 0.034},
    {"c_corner_oblique_top_first", "stud_top_first.stl", "corner_oblique.data", 0.034},
};

struct Outcome {
  double max_dx = 0, max_dv = 0, max_dw = 0;
  std::vector<Change> changes;  // ours, at LIGGGHTS' 10-step resolution
};

Outcome run(const Case& c, MeshContact mode, const std::vector<Sample>& reference) {
  WorldConfig wc;
  wc.time_step = 1e-6;
  wc.gravity = {0, 0, -9.81};
  wc.domain_min = {-0.015, -0.015, -0.005};
  wc.domain_max = {0.015, 0.015, 0.025};
  World w = must(World::create(wc));
  MaterialDef pellet;
  pellet.density = 1500;
  pellet.contact = liggghts_hooke_law(5e6, 0.3, 5e6, 0.3, 0.25, 1.0);
  const MaterialId m = must(w.add_material(pellet));
  MeshWallDef mesh;
  const std::string stl = kDir + c.stl;
  mesh.stl_path = stl.c_str();
  mesh.material = m;
  mesh.contact = mode;
  must(w.add_mesh_wall(mesh));
  Vec3 x, v, spin;
  read_pellet(c.data, x, v, spin);
  must(w.add_sphere({x, 0.001, v, spin, m}));
  Outcome o;
  const long steps = std::lround(c.t_end / wc.time_step);
  std::size_t next = 0;
  std::vector<std::uint32_t> last;  // no contact before the first step
  for (long s = 0; s <= steps; ++s) {
    if (s > 0) {
      EXPECT_TRUE(w.advance_steps(1).ok());
    }
    if (s % 10 == 0 && s > 0) {  // contacts() holds the last step's contacts: none before the first
      std::vector<std::uint32_t> now;
      for (const ContactView& cv : w.contacts())
        if (cv.kind == ContactKind::particle_wall) now.push_back(cv.feature);
      std::sort(now.begin(), now.end());
      if (now != last) o.changes.push_back({s, now});
      last = now;
    }
    while (next < reference.size() && reference[next].step < s) ++next;
    if (next < reference.size() && reference[next].step == s) {
      const ParticleView p = w.particles();
      const Sample& r = reference[next];
      const double ours_x[3] = {p.pos_x[0], p.pos_y[0], p.pos_z[0]}, ours_v[3] = {p.vel_x[0], p.vel_y[0], p.vel_z[0]};
      const double ours_w[3] = {p.omega_x[0], p.omega_y[0], p.omega_z[0]};
      for (int k = 0; k < 3; ++k) {
        o.max_dx = std::max(o.max_dx, std::abs(ours_x[k] - r.x[k]));
        o.max_dv = std::max(o.max_dv, std::abs(ours_v[k] - r.v[k]));
        o.max_dw = std::max(o.max_dw, std::abs(ours_w[k] - r.w[k]));
      }
    }
  }
  return o;
}

std::string text(const std::vector<std::uint32_t>& ids) {
  std::string s;
  for (std::uint32_t i : ids) s += (s.empty() ? "" : ",") + std::to_string(i);
  return s.empty() ? "-" : s;
}

TEST(LiggghtsMeshContact, SinglePelletOverAStudEdgeAndCornerFollowsLiggghts) {
  constexpr double kMaxDx = 1e-14, kMaxDv = 1e-11, kMaxDw = 1e-9;
  for (const Case& c : kCases) {
    const std::vector<Sample> reference = read_trajectory(c.tag);
    std::vector<Change> theirs = read_changes(c.tag);
    // LIGGGHTS' step 0 is its set-up force evaluation; ours has no contacts before the first step:
    // its set-up contacts count from the first dump after it
    ASSERT_FALSE(theirs.empty());
    if (theirs.size() > 1 && theirs[1].step == 10)
      theirs.erase(theirs.begin());
    else
      theirs[0].step = 10;
    if (theirs[0].triangles.empty()) theirs.erase(theirs.begin());  // none at the start: no change
    ASSERT_GT(reference.size(), 100u) << c.tag;
    const Outcome ours = run(c, MeshContact::liggghts, reference);
    const Outcome patches = run(c, MeshContact::patches, reference);
    std::printf(
        "[mesh] %-28s liggghts mode: max |dx| %.2e m, |dv| %.2e m/s, |dw| %.2e rad/s, %zu contact-set "
        "changes (LIGGGHTS %zu); patch mode: |dx| %.2e m, |dv| %.2e m/s\n",
        c.tag, ours.max_dx, ours.max_dv, ours.max_dw, ours.changes.size(), theirs.size(), patches.max_dx,
        patches.max_dv);
    EXPECT_LT(ours.max_dx, kMaxDx) << c.tag;
    EXPECT_LT(ours.max_dv, kMaxDv) << c.tag;
    EXPECT_LT(ours.max_dw, kMaxDw) << c.tag;
    if (ours.changes.size() != theirs.size())
      for (std::size_t k = 0; k < std::max(ours.changes.size(), theirs.size()); ++k)
        std::printf("  change %zu: ours %s at %ld, LIGGGHTS %s at %ld\n", k,
                    k < ours.changes.size() ? text(ours.changes[k].triangles).c_str() : "",
                    k < ours.changes.size() ? ours.changes[k].step : -1L,
                    k < theirs.size() ? text(theirs[k].triangles).c_str() : "",
                    k < theirs.size() ? theirs[k].step : -1L);
    ASSERT_EQ(ours.changes.size(), theirs.size()) << c.tag;
    for (std::size_t k = 0; k < theirs.size(); ++k) {
      EXPECT_EQ(text(ours.changes[k].triangles), text(theirs[k].triangles)) << c.tag << " change " << k;
      EXPECT_LE(std::abs(ours.changes[k].step - theirs[k].step), 10) << c.tag << " change " << k;
    }
    if (std::string(c.tag) == "a_edge_top_first") {
      EXPECT_GT(patches.max_dx, kMaxDx) << "the patch mode";
    }
  }
}

// The activation rules on the floor-first mesh, by hand from its triangle list
// (tri_ids_floor_first.txt: floor 0-15, stud sides 16-23, top 24-25; edge k = node k to k+1).
// A shared edge between coplanar triangles is inactive on both, any other shared edge active on
// the larger index only, an unshared edge active; a vertex is active on the largest index of its
// fan only, where some edge at it is active and no two edges through it are colinear.
//   24 top a (-2,-2,1) (2,-2,1) (2,2,1): edges to side 17 and side 19 (24 larger: active), the
//      diagonal to 25 (coplanar: inactive) -> 0b011; corners: (2,-2,1) its own (fan 16, 17, 19,
//      24), the others 25's -> 0b010
//   25 top b (-2,-2,1) (2,2,1) (-2,2,1): diagonal inactive, edges to 21 and 23 active -> 0b110;
//      all three corners (fans up to 25, no colinear edges) -> 0b111
//   17 side -y b (-2,-2,0) (2,-2,1) (-2,-2,1): its diagonal (coplanar with 16), the top edge (24
//      larger), the vertical edge (22 larger): none -> 0; no corner
//   0 floor (-10,-10,0) (-2,-10,0) (-2,-2,0): the boundary y = -10 active, the others coplanar ->
//      0b001; corners: (-2,-2,0) lies on the straight line x = -2 of floor edges (colinear), the
//      others on the boundary line or inside the floor -> 0
TEST(LiggghtsMeshContact, EdgeAndCornerActivationFollowTheRules) {
  Result<detail::TriangleMesh> mesh = detail::read_stl(kDir + "stud_floor_first.stl", 1.0);
  ASSERT_TRUE(mesh.ok()) << mesh.status().message;
  const double origin[3] = {0, 0, 0}, axis[3] = {0, 0, 1};
  const detail::MeshBody body(std::move(mesh).value(), origin, axis, 0.0, MeshContact::liggghts);
  ASSERT_EQ(body.triangle_count(), 26u);
  EXPECT_EQ(body.edge_active(24), 0b011);
  EXPECT_EQ(body.corner_active(24), 0b010);
  EXPECT_EQ(body.edge_active(25), 0b110);
  EXPECT_EQ(body.corner_active(25), 0b111);
  EXPECT_EQ(body.edge_active(17), 0);
  EXPECT_EQ(body.corner_active(17), 0);
  EXPECT_EQ(body.edge_active(0), 0b001);
  EXPECT_EQ(body.corner_active(0), 0);
}

// Nothing is left out silently: a sphere resting on 20 separate triangles stacked 1 um apart
// under it (no shared node: no edge, corner or coplanar-neighbour rule applies) touches all 20,
// four more than a sphere can hold; the world counts and warns, naming the wall and the count.
TEST(LiggghtsMeshContact, TouchesBeyondTheCapacityAreWarnedOf) {
  WorldConfig wc;
  wc.time_step = 1e-6;
  wc.gravity = {0, 0, 0};
  World w = must(World::create(wc));
  MaterialDef pellet;
  pellet.density = 1500;
  pellet.contact = liggghts_hooke_law(5e6, 0.3, 5e6, 0.3, 0.25, 1.0);
  const MaterialId m = must(w.add_material(pellet));
  std::vector<Vec3> v;
  std::vector<std::uint32_t> t;
  for (int k = 0; k < 20; ++k) {
    const double z = -0.00099 + 1e-6 * k;
    const auto base = static_cast<std::uint32_t>(v.size());
    v.push_back({-0.001, -0.001, z});
    v.push_back({0.001, -0.001, z});
    v.push_back({0.0, 0.001, z});
    t.insert(t.end(), {base, base + 1, base + 2});
  }
  MeshWallDef mesh;
  mesh.vertices = v.data();
  mesh.vertex_count = v.size();
  mesh.triangles = t.data();
  mesh.triangle_count = 20;
  mesh.material = m;
  mesh.contact = MeshContact::liggghts;
  must(w.add_mesh_wall(mesh));
  must(w.add_sphere({{0, 0, 0}, 0.001, {}, {}, m}));
  ASSERT_TRUE(w.advance_steps(1).ok());
  std::size_t touching = 0;
  for (const ContactView& cv : w.contacts()) touching += cv.kind == ContactKind::particle_wall;
  EXPECT_EQ(touching, 16u);
  bool warned = false;
  for (const std::string& text : w.warnings())
    warned = warned || (text.find("mesh wall 0") != std::string::npos && text.find("4 touching") != std::string::npos);
  EXPECT_TRUE(warned);
}

TEST(LiggghtsMeshContact, AnUnknownModeIsRefusedNamingTheParameter) {
  WorldConfig wc;
  wc.time_step = 1e-6;
  World w = must(World::create(wc));
  MaterialDef pellet;
  const MaterialId m = must(w.add_material(pellet));
  MeshWallDef mesh;
  const std::string stl = kDir + "stud_floor_first.stl";
  mesh.stl_path = stl.c_str();
  mesh.material = m;
  mesh.contact = static_cast<MeshContact>(7);
  const Status bad = w.add_mesh_wall(mesh).status();
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message.find("mesh.contact"), std::string::npos) << bad.message;
}

}  // namespace
}  // namespace dem
