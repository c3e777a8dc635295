#include "mesh_body.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace dem::detail {

namespace {
using V3 = std::array<double, 3>;
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 axpy(const V3& a, double s, const V3& d) { return {a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]}; }

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
V3 closest_on_triangle(const V3& p, const V3& a, const V3& b, const V3& c) {
  const V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const V3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return axpy(a, d1 / (d1 - d3), ab);
  const V3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return axpy(a, d2 / (d2 - d6), ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return axpy(b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), sub(c, b));
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return axpy(axpy(a, v, ab), w, ac);
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

// LIGGGHTS 3.8's activation of edges and corners (SurfaceMesh::buildNeighbours, handleSharedEdge,
// handleCorner; /work notes of issue 17): rules restated, not its code.
void MeshBody::set_up_liggghts(
    const std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>>& edges) {
  const auto& v = mesh_.vertices;
  const auto& t = mesh_.triangles;
  const std::size_t nt = t.size();
  const double curvature = kLiggghtsCurvature;
  edge_vec_.resize(nt);
  edge_len_.resize(nt);
  obtuse_node_.assign(nt, -1);
  bary_tol_.resize(nt);
  edge_active_.assign(nt, 7);  // every edge and corner active to begin with
  corner_active_.assign(nt, 0);
  for (std::size_t i = 0; i < nt; ++i) {
    V3 c{0, 0, 0};
    for (int e = 0; e < 3; ++e) {
      const V3 d = sub(v[t[i][(e + 1) % 3]], v[t[i][e]]);
      const double len = std::sqrt(dot(d, d));
      edge_len_[i][e] = len;
      for (int a = 0; a < 3; ++a) edge_vec_[i][3 * e + a] = d[a] / len;
      c = axpy(c, 1.0 / 3.0, v[t[i][e]]);
    }
    double rbound = 0.0;  // the largest distance of a node from the centroid
    for (int e = 0; e < 3; ++e) rbound = std::max(rbound, std::sqrt(dot(sub(v[t[i][e]], c), sub(v[t[i][e]], c))));
    bary_tol_[i] = kLiggghtsPrecision / (2.0 * rbound);
    // LIGGGHTS sets the obtuse node for node 0, 1, 2 in turn, each call overwriting the last: only
    // an obtuse angle at node 2 survives
    if (dot(sub(v[t[i][0]], v[t[i][2]]), sub(v[t[i][1]], v[t[i][2]])) < 0.0) obtuse_node_[i] = 2;
  }
  auto edge_index = [&](std::uint32_t tri, std::uint32_t a, std::uint32_t b) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t x = t[tri][e], y = t[tri][(e + 1) % 3];
      if ((x == a && y == b) || (x == b && y == a)) return e;
    }
    return -1;
  };
  auto third = [&](std::uint32_t tri, std::uint32_t a, std::uint32_t b) {
    for (int e = 0; e < 3; ++e)
      if (t[tri][e] != a && t[tri][e] != b) return t[tri][e];
    return t[tri][0];
  };
  // edges: coplanar neighbours (unless folded over each other) make it inactive on both, any other
  // shared edge is active on the larger index only; an unshared edge stays active
  std::vector<std::vector<std::uint32_t>> edge_neighbours(nt);
  for (const auto& [edge, tris] : edges)
    for (std::size_t x = 0; x < tris.size(); ++x)
      for (std::size_t y = x + 1; y < tris.size(); ++y) {
        const std::uint32_t lo = std::min(tris[x], tris[y]), hi = std::max(tris[x], tris[y]);
        edge_neighbours[lo].push_back(hi);
        edge_neighbours[hi].push_back(lo);
        const int elo = edge_index(lo, edge.first, edge.second), ehi = edge_index(hi, edge.first, edge.second);
        const bool coplanar = std::abs(dot(normal_[lo], normal_[hi])) >= curvature;
        bool folded = false;  // the two far nodes on the same side of the edge, in lo's plane
        if (coplanar) {
          const V3 ev = sub(v[edge.second], v[edge.first]);
          const double s1 = dot(cross(ev, sub(v[third(lo, edge.first, edge.second)], v[edge.first])), normal_[lo]);
          const double s2 = dot(cross(ev, sub(v[third(hi, edge.first, edge.second)], v[edge.first])), normal_[lo]);
          folded = s1 * s2 > 0.0;
        }
        edge_active_[lo] = static_cast<std::uint8_t>(edge_active_[lo] & ~(1u << elo));
        if (coplanar && !folded)
          edge_active_[hi] = static_cast<std::uint8_t>(edge_active_[hi] & ~(1u << ehi));
        else
          edge_active_[hi] = static_cast<std::uint8_t>(edge_active_[hi] | (1u << ehi));
      }
  for (auto& n : edge_neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  // corners: the fan of a node (triangles around it joined by shared edges); active on its largest
  // index only, if some edge at the node is active and no two edges through it are colinear
  std::vector<std::uint32_t> fan, stack;
  for (std::uint32_t i = 0; i < nt; ++i)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t node = t[i][k];
      fan.assign(1, i);
      stack.assign(1, i);
      while (!stack.empty()) {
        const std::uint32_t a = stack.back();
        stack.pop_back();
        for (std::uint32_t b : edge_neighbours[a])
          if ((t[b][0] == node || t[b][1] == node || t[b][2] == node) &&
              std::find(fan.begin(), fan.end(), b) == fan.end())
            fan.push_back(b), stack.push_back(b);
      }
      bool any_active = false, colinear = false;
      std::vector<std::pair<V3, std::uint32_t>> rays;  // direction from the node, far node
      for (std::uint32_t a : fan)
        for (int e = 0; e < 3; ++e) {
          const std::uint32_t x = t[a][e], y = t[a][(e + 1) % 3];
          if (x != node && y != node) continue;
          any_active = any_active || (edge_active_[a] >> e & 1u);
          const std::uint32_t far = x == node ? y : x;
          const V3 d = sub(v[far], v[node]);
          const double len = std::sqrt(dot(d, d));
          rays.push_back({{d[0] / len, d[1] / len, d[2] / len}, far});
        }
      for (std::size_t x = 0; x < rays.size() && !colinear; ++x)
        for (std::size_t y = x + 1; y < rays.size() && !colinear; ++y)
          colinear = rays[x].second != rays[y].second && std::abs(dot(rays[x].first, rays[y].first)) > curvature;
      if (!colinear && any_active && i == *std::max_element(fan.begin(), fan.end()))
        corner_active_[i] = static_cast<std::uint8_t>(corner_active_[i] | (1u << k));
    }
  // coplanar neighbours: sharing an edge or a node, |n . n'| > curvature (LIGGGHTS' strict test)
  std::vector<std::vector<std::uint32_t>> at_node(v.size());
  for (std::uint32_t i = 0; i < nt; ++i)
    for (int k = 0; k < 3; ++k) at_node[t[i][k]].push_back(i);
  coplanar_start_.assign(nt + 1, 0);
  coplanar_.clear();
  std::vector<std::uint32_t> near;
  for (std::uint32_t i = 0; i < nt; ++i) {
    near.clear();
    for (int k = 0; k < 3; ++k)
      for (std::uint32_t j : at_node[t[i][k]])
        if (j != i && std::abs(dot(normal_[i], normal_[j])) > curvature) near.push_back(j);
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    coplanar_.insert(coplanar_.end(), near.begin(), near.end());
    coplanar_start_[i + 1] = static_cast<std::uint32_t>(coplanar_.size());
  }
}

MeshBody::MeshBody(TriangleMesh mesh, const double origin[3], const double axis[3], double angular_velocity,
                   MeshContact contact)
    : FeatureWall(0.0, angular_velocity), mesh_(std::move(mesh)), contact_(contact) {
  for (int k = 0; k < 3; ++k) {
    origin_[k] = origin[k];
    axis_[k] = axis[k];
  }
  const auto& v = mesh_.vertices;
  const auto& t = mesh_.triangles;
  const std::size_t nt = t.size();
  normal_.resize(nt);
  bound_.resize(nt);
  double extent = 0.0;
  for (std::size_t i = 0; i < nt; ++i) {
    const V3 n = cross(sub(v[t[i][1]], v[t[i][0]]), sub(v[t[i][2]], v[t[i][0]]));
    const double len = std::sqrt(dot(n, n));
    normal_[i] = len > 0 ? V3{n[0] / len, n[1] / len, n[2] / len} : V3{0, 0, 0};
    V3 c{0, 0, 0};
    for (int e = 0; e < 3; ++e) c = axpy(c, 1.0 / 3.0, v[t[i][e]]);
    double rad = 0.0;
    for (int e = 0; e < 3; ++e) rad = std::max(rad, std::sqrt(dot(sub(v[t[i][e]], c), sub(v[t[i][e]], c))));
    bound_[i] = {c[0], c[1], c[2], rad * (1.0 + 1e-12)};
    for (int e = 0; e < 3; ++e)
      extent = std::max(extent,
                        std::sqrt(dot(sub(v[t[i][e]], v[t[i][(e + 1) % 3]]), sub(v[t[i][e]], v[t[i][(e + 1) % 3]]))));
  }
  // patches: union across shared edges that are flat or convex (the neighbour's far vertex lies
  // on or below this triangle's plane)
  std::vector<std::uint32_t> parent(nt);
  std::iota(parent.begin(), parent.end(), 0u);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edges;
  for (std::uint32_t i = 0; i < nt; ++i)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = t[i][e], b = t[i][(e + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  const double flat = 1e-9 * std::max(extent, 1e-12);
  for (const auto& [edge, tris] : edges)
    for (std::size_t x = 0; x < tris.size(); ++x)
      for (std::size_t y = x + 1; y < tris.size(); ++y) {
        const std::uint32_t t1 = tris[x], t2 = tris[y];
        std::uint32_t far = t[t2][0];
        for (int e = 0; e < 3; ++e)
          if (t[t2][e] != edge.first && t[t2][e] != edge.second) far = t[t2][e];
        const double side = dot(normal_[t1], sub(v[far], v[edge.first]));
        if (side <= flat) parent[find(parent, t1)] = find(parent, t2);
      }
  if (contact_ == MeshContact::liggghts) set_up_liggghts(edges);
  patch_.resize(nt);
  std::map<std::uint32_t, std::uint32_t> id;
  for (std::uint32_t i = 0; i < nt; ++i) {
    const std::uint32_t root = find(parent, i);
    const auto [it, fresh] = id.emplace(root, static_cast<std::uint32_t>(id.size()));
    patch_[i] = it->second;
  }
  patches_ = static_cast<std::uint32_t>(id.size());
  patch_vertices_.assign(patches_, {});
  for (std::uint32_t i = 0; i < nt; ++i)
    for (int e = 0; e < 3; ++e) patch_vertices_[patch_[i]].push_back(t[i][e]);
  patch_centroid_.assign(patches_, {0, 0, 0});
  patch_height_.assign(patches_, 0.0);
  for (std::uint32_t p = 0; p < patches_; ++p) {
    auto& pv = patch_vertices_[p];
    std::sort(pv.begin(), pv.end());
    pv.erase(std::unique(pv.begin(), pv.end()), pv.end());
    V3 c{0, 0, 0};
    for (std::uint32_t k : pv) c = axpy(c, 1.0 / static_cast<double>(pv.size()), v[k]);
    patch_centroid_[p] = c;
  }
  {  // a patch's height: its extent along the axis (the stud height for a plate's stud)
    std::vector<double> lo(patches_, INFINITY), hi(patches_, -INFINITY);
    for (std::uint32_t p = 0; p < patches_; ++p)
      for (std::uint32_t k : patch_vertices_[p]) {
        const double s = dot(sub(v[k], V3{origin_[0], origin_[1], origin_[2]}), V3{axis_[0], axis_[1], axis_[2]});
        lo[p] = std::min(lo[p], s);
        hi[p] = std::max(hi[p], s);
      }
    for (std::uint32_t p = 0; p < patches_; ++p) patch_height_[p] = hi[p] - lo[p];
  }
  // bounds about the axis
  radial_max_ = 0.0;
  axial_min_ = INFINITY;
  axial_max_ = -INFINITY;
  const V3 o{origin_[0], origin_[1], origin_[2]}, ax{axis_[0], axis_[1], axis_[2]};
  V3 hi{-INFINITY, -INFINITY, -INFINITY};
  for (int k = 0; k < 3; ++k) lo_[k] = INFINITY;
  for (const V3& p : v) {
    const V3 q = sub(p, o);
    const double s = dot(q, ax);
    const V3 radial = axpy(q, -s, ax);
    radial_max_ = std::max(radial_max_, std::sqrt(dot(radial, radial)));
    axial_min_ = std::min(axial_min_, s);
    axial_max_ = std::max(axial_max_, s);
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  // bins: about a typical triangle (the median longest edge), at most 256 per axis
  const double span = std::max({hi[0] - lo_[0], hi[1] - lo_[1], hi[2] - lo_[2], 1e-9});
  std::vector<double> longest(nt);
  for (std::size_t i = 0; i < nt; ++i)
    for (int e = 0; e < 3; ++e) {
      const V3 d = sub(v[t[i][e]], v[t[i][(e + 1) % 3]]);
      longest[i] = std::max(longest[i], std::sqrt(dot(d, d)));
    }
  std::nth_element(longest.begin(), longest.begin() + static_cast<std::ptrdiff_t>(nt / 2), longest.end());
  cell_ = std::max(span / 256.0, longest[nt / 2]);
  for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo_[k]) / cell_)) + 1);
  const std::size_t ncell = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  auto cell_range = [&](std::uint32_t i, int lo_c[3], int hi_c[3]) {
    for (int k = 0; k < 3; ++k) {
      double a = INFINITY, b = -INFINITY;
      for (int e = 0; e < 3; ++e) {
        a = std::min(a, v[t[i][e]][k]);
        b = std::max(b, v[t[i][e]][k]);
      }
      lo_c[k] = std::clamp(static_cast<int>(std::floor((a - lo_[k]) / cell_)), 0, dims_[k] - 1);
      hi_c[k] = std::clamp(static_cast<int>(std::floor((b - lo_[k]) / cell_)), 0, dims_[k] - 1);
    }
  };
  bin_start_.assign(ncell + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < ncell; ++c) bin_start_[c + 1] += bin_start_[c];
      bin_tri_.resize(bin_start_[ncell]);
      fill.assign(bin_start_.begin(), bin_start_.end() - 1);
    }
    for (std::uint32_t i = 0; i < nt; ++i) {
      int a[3], b[3];
      cell_range(i, a, b);
      const V3 &p0 = v[t[i][0]], &p1 = v[t[i][1]], &p2 = v[t[i][2]];
      const double reach2 = 0.75 * cell_ * cell_ * (1.0 + 1e-9);  // (half the cell diagonal)^2
      auto visit = [&](int x, int y, int z) {
        // long thin triangles (a floor fan) cross few of their bounding box's cells: a cell can
        // meet the triangle only if its centre lies within half a diagonal of it
        const V3 centre{lo_[0] + (x + 0.5) * cell_, lo_[1] + (y + 0.5) * cell_, lo_[2] + (z + 0.5) * cell_};
        const V3 d = sub(centre, closest_on_triangle(centre, p0, p1, p2));
        if (dot(d, d) > reach2) return;
        const std::size_t c = static_cast<std::size_t>(x) + dims_[0] * (static_cast<std::size_t>(y) + dims_[1] * z);
        if (pass == 0)
          ++bin_start_[c + 1];
        else
          bin_tri_[fill[c]++] = i;
      };
      // Only the cells whose centre is within the reach of the triangle's plane can pass the test
      // above: along the axis k the normal points most along, each column of the other two axes
      // holds a few such cells, so a large tilted triangle costs its projected area, not its
      // bounding box's volume (which made a few large triangles among tiny ones take minutes).
      // The test itself decides, so the bins are the same as a sweep of the whole box.
      const V3 n = cross(sub(p1, p0), sub(p2, p0));
      const double nn = std::sqrt(dot(n, n));
      int k = 0;
      for (int q = 1; q < 3; ++q)
        if (std::abs(n[q]) > std::abs(n[k])) k = q;
      const int u = (k + 1) % 3, w = (k + 2) % 3;
      const double slab = std::sqrt(reach2) * nn / std::max(std::abs(n[k]), 1e-300) + cell_;  // one cell margin
      int cell[3];
      for (cell[u] = a[u]; cell[u] <= b[u]; ++cell[u])
        for (cell[w] = a[w]; cell[w] <= b[w]; ++cell[w]) {
          int k_lo = a[k], k_hi = b[k];
          if (nn > 0.0 && std::isfinite(slab)) {
            const double cu = lo_[u] + (cell[u] + 0.5) * cell_, cw = lo_[w] + (cell[w] + 0.5) * cell_;
            const double on_plane = p0[k] - (n[u] * (cu - p0[u]) + n[w] * (cw - p0[w])) / n[k];
            k_lo = std::max(k_lo, static_cast<int>(std::floor((on_plane - slab - lo_[k]) / cell_ - 0.5)));
            k_hi = std::min(k_hi, static_cast<int>(std::ceil((on_plane + slab - lo_[k]) / cell_ - 0.5)));
          }
          for (cell[k] = k_lo; cell[k] <= k_hi; ++cell[k]) visit(cell[0], cell[1], cell[2]);
        }
    }
  }
}

double MeshBody::feature_height(std::uint32_t feature) const {
  if (contact_ == MeshContact::liggghts)  // a feature is a triangle: its patch's height
    feature = feature < patch_.size() ? patch_[feature] : patches_;
  const double h = feature < patches_ ? patch_height_[feature] : 0.0;
  return h > 0.0 ? h : INFINITY;  // a flat patch (a floor) has no stud height
}

bool MeshBody::near(const double x[3], double r, double margin) const {
  const V3 q{x[0] - origin_[0], x[1] - origin_[1], x[2] - origin_[2]};
  const V3 ax{axis_[0], axis_[1], axis_[2]};
  const double s = dot(q, ax);
  const V3 radial = axpy(q, -s, ax);
  const double reach = radial_max_ + r + margin;
  return s > axial_min_ - r - margin && s < axial_max_ + r + margin && dot(radial, radial) < reach * reach;
}

template <class Visit>
void MeshBody::for_each_binned(const double p[3], double reach, Visit&& visit) const {
  int lo_c[3], hi_c[3];
  for (int a = 0; a < 3; ++a) {
    lo_c[a] = std::clamp(static_cast<int>(std::floor((p[a] - reach - lo_[a]) / cell_)), 0, dims_[a] - 1);
    hi_c[a] = std::clamp(static_cast<int>(std::floor((p[a] + reach - lo_[a]) / cell_)), 0, dims_[a] - 1);
  }
  for (int z = lo_c[2]; z <= hi_c[2]; ++z)
    for (int y = lo_c[1]; y <= hi_c[1]; ++y)
      for (int x = lo_c[0]; x <= hi_c[0]; ++x) {
        const std::size_t cell = static_cast<std::size_t>(x) + dims_[0] * (static_cast<std::size_t>(y) + dims_[1] * z);
        for (std::uint32_t b = bin_start_[cell]; b < bin_start_[cell + 1]; ++b) visit(bin_tri_[b]);
      }
}

bool MeshBody::behind(const WallFrame& f, const double x[3], double r, std::uint32_t& feature,
                      double& depth_behind) const {
  const V3 o{origin_[0], origin_[1], origin_[2]}, k{axis_[0], axis_[1], axis_[2]};
  const V3 q = sub(V3{x[0], x[1], x[2]}, o);  // into the mesh frame, as touches() does
  const double c = f.cos_theta, s = -f.sin_theta;
  const V3 kq = cross(k, q);
  const double kd = dot(k, q);
  const V3 p{o[0] + q[0] * c + kq[0] * s + k[0] * kd * (1 - c), o[1] + q[1] * c + kq[1] * s + k[1] * kd * (1 - c),
             o[2] + q[2] * c + kq[2] * s + k[2] * kd * (1 - c)};
  // per patch within r: whether the centre is in front of any of its triangles within r, and
  // how far behind the closest one it is (a patch with none in front has the centre inside it)
  std::map<std::uint32_t, std::pair<bool, double>> patch;  // patch -> (any in front, closest distance)
  const auto& v = mesh_.vertices;
  const auto& t = mesh_.triangles;
  for_each_binned(p.data(), r, [&](std::uint32_t i) {
    const V3 d = sub(p, closest_on_triangle(p, v[t[i][0]], v[t[i][1]], v[t[i][2]]));
    const double d2 = dot(d, d);
    if (!(d2 < r * r)) return;
    const bool front = dot(sub(p, v[t[i][0]]), normal_[i]) >= 0.0;
    auto [it, fresh] = patch.emplace(patch_[i], std::pair<bool, double>{front, std::sqrt(d2)});
    if (!fresh) {
      it->second.first = it->second.first || front;
      it->second.second = std::min(it->second.second, std::sqrt(d2));
    }
  });
  for (const auto& [id, e] : patch)  // the lowest patch index first
    if (!e.first) {
      feature = id;
      depth_behind = e.second;
      return true;
    }
  return false;
}

int MeshBody::touches(const WallFrame& f, const double x[3], double r, const FrozenSide& frozen, FeatureTouch* out,
                      int capacity, double gap) const {
  const V3 o{origin_[0], origin_[1], origin_[2]}, k{axis_[0], axis_[1], axis_[2]};
  // into the mesh frame: rotate x - o by -theta about the axis (Rodrigues)
  const V3 q = sub(V3{x[0], x[1], x[2]}, o);
  const double c = f.cos_theta, s = -f.sin_theta;
  const V3 kq = cross(k, q);
  const double kd = dot(k, q);
  const V3 p{o[0] + q[0] * c + kq[0] * s + k[0] * kd * (1 - c), o[1] + q[1] * c + kq[1] * s + k[1] * kd * (1 - c),
             o[2] + q[2] * c + kq[2] * s + k[2] * kd * (1 - c)};
  if (contact_ == MeshContact::liggghts) return touches_triangles(f, x, p.data(), r, frozen, out, capacity, gap);
  // candidate triangles from the bins; per patch, the closest point
  const double rg = r + gap;  // the reach: touching, or within a liquid bridge's gap
  // per patch: the closest point over the triangles the centre is in front of, and whether the
  // centre is in front of any queried triangle at all (if not, it lies inside the patch)
  struct Best {
    std::uint32_t patch, triangle;
    double d2;
    V3 point;
    bool any_front;
  };
  Best best[64];
  int nbest = 0;
  bool overflow = false;
  thread_local std::vector<std::uint32_t> seen;
  thread_local std::uint32_t epoch = 0;
  if (seen.size() < mesh_.triangles.size()) seen.assign(mesh_.triangles.size(), 0);
  if (++epoch == 0) std::fill(seen.begin(), seen.end(), 0u), epoch = 1;
  const auto& v = mesh_.vertices;
  const auto& t = mesh_.triangles;
  for_each_binned(p.data(), rg, [&](std::uint32_t i) {
    if (seen[i] == epoch) return;  // a triangle in several cells is tested once
    seen[i] = epoch;
    // far triangles first by their bounding sphere; a live contact's patch is always tested
    // (its inside test needs every nearby face)
    const V3 bc{bound_[i][0], bound_[i][1], bound_[i][2]};
    const double reach = bound_[i][3] + rg;
    const V3 dc = sub(p, bc);
    if (dot(dc, dc) > reach * reach) {
      double unused[3];
      if (!frozen.of(patch_[i], unused)) return;
    }
    const V3 cp = closest_on_triangle(p, v[t[i][0]], v[t[i][1]], v[t[i][2]]);
    const V3 d = sub(p, cp);
    const double d2 = dot(d, d);
    const bool front = dot(sub(p, v[t[i][0]]), normal_[i]) >= 0.0;  // the centre's side of the plane
    int slot = -1;
    for (int m = 0; m < nbest; ++m)
      if (best[m].patch == patch_[i]) slot = m;
    if (slot < 0) {
      if (nbest == 64) {  // more patches near one sphere than it can follow: counted once
        overflow = true;
        return;
      }
      slot = nbest++;
      best[slot] = {patch_[i], i, INFINITY, cp, false};
    }
    Best& e = best[slot];
    e.any_front = e.any_front || front;
    if (front && (d2 < e.d2 || (d2 == e.d2 && i < e.triangle))) {
      e.triangle = i;
      e.d2 = d2;
      e.point = cp;
    }
    if (!front && e.d2 == INFINITY) e.triangle = std::min(e.triangle, i);  // a face of an inside patch
  });
  if (overflow) dropped_.fetch_add(1, std::memory_order_relaxed);
  int count = 0;
  const V3 omega{omega_ * axis_[0], omega_ * axis_[1], omega_ * axis_[2]};
  for (int m = 0; m < nbest; ++m) {
    const Best& b = best[m];
    double side[3];
    const bool known = frozen.of(b.patch, side);
    V3 mo{0, 0, 0};  // outward normal of the acting surface, mesh frame
    double overlap;
    bool tunnelled = false;
    if (b.d2 < rg * rg && b.d2 > 0.0) {  // outside the patch (within the gap): its closest point decides
      const double dist = std::sqrt(b.d2);
      const V3 d = sub(p, b.point);
      mo = {d[0] / dist, d[1] / dist, d[2] / dist};
      overlap = r - dist;
      if (!known) side[0] = mo[0], side[1] = mo[1], side[2] = mo[2];
    } else if (!b.any_front && known) {  // inside the patch, a live contact: the frozen side's plane
      mo = {side[0], side[1], side[2]};
      double support = -INFINITY;
      for (std::uint32_t vk : patch_vertices_[b.patch]) support = std::max(support, dot(mo, v[vk]));
      overlap = r - (dot(mo, p) - support);
      if (overlap <= 0.0) continue;
      tunnelled = dot(mo, sub(p, patch_centroid_[b.patch])) < 0.0;
    } else {
      continue;
    }
    if (count == capacity) {  // counted, reported by the world as a warning
      dropped_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    FeatureTouch& tch = out[count++];
    tch.feature = b.patch;
    tch.overlap = overlap;
    tch.tunnelled = tunnelled;
    tch.inherit = kNoFeature;
    for (int a = 0; a < 3; ++a) tch.frozen[a] = side[a];
    // outward normal back to the lab (rotate by +theta), the contact normal points particle -> wall
    const V3 kn = cross(k, mo);
    const double kdn = dot(k, mo);
    const double cs = f.cos_theta, sn = f.sin_theta;
    for (int a = 0; a < 3; ++a) tch.normal[a] = 0.0 - (mo[a] * cs + kn[a] * sn + k[a] * kdn * (1 - cs));
    const double lever = r - 0.5 * overlap;
    const V3 cpt{x[0] + lever * tch.normal[0] - o[0], x[1] + lever * tch.normal[1] - o[1],
                 x[2] + lever * tch.normal[2] - o[2]};
    const V3 u = cross(omega, cpt);
    for (int a = 0; a < 3; ++a) tch.velocity[a] = u[a];
  }
  return count;
}

bool MeshBody::liggghts_closest(std::uint32_t i, const double pc[3], double q[3], bool& face) const {
  // TriMesh::resolveTriSphereContactBary: the region of the centre's projection by its
  // barycentric coordinates, then the closest point of that face, edge or corner
  const auto& v = mesh_.vertices;
  const auto& t = mesh_.triangles;
  const V3 c{pc[0], pc[1], pc[2]};
  const auto& ev = edge_vec_[i];
  auto edge = [&](int e) { return V3{ev[3 * e], ev[3 * e + 1], ev[3 * e + 2]}; };
  auto node = [&](int k) { return v[t[i][((k % 3) + 3) % 3]]; };
  const V3 e0 = edge(0), e2 = edge(2), rel = sub(c, node(0));
  const double a = dot(rel, e0), b = dot(rel, e2), c02 = dot(e0, e2);
  const double b1 = (a - b * c02) / (edge_len_[i][0] * (1.0 - c02 * c02));
  const double b2 = (a * c02 - b) / (edge_len_[i][2] * (1.0 - c02 * c02));
  const double b0 = 1.0 - b1 - b2;
  const double tol = -bary_tol_[i];
  const int sign = (b0 > tol ? 1 : 0) + (b1 > tol ? 2 : 0) + (b2 > tol ? 4 : 0);
  constexpr double kClamp = 1e-10;  // LIGGGHTS' SMALL_TRIMESH [m]
  auto at_node = [&](int k) {
    const int kk = ((k % 3) + 3) % 3;
    if (!(corner_active_[i] >> kk & 1u)) return false;
    const V3 n = node(kk);
    q[0] = n[0], q[1] = n[1], q[2] = n[2];
    return true;
  };
  auto on_edge = [&](int e, const V3& from, double s) {
    const int ee = ((e % 3) + 3) % 3;
    if (!(edge_active_[i] >> ee & 1u)) return false;
    const V3 d = edge(ee);
    q[0] = from[0] + s * d[0], q[1] = from[1] + s * d[1], q[2] = from[2] + s * d[2];
    return true;
  };
  face = sign == 7;
  if (face) {  // the projection on the plane
    const double h = dot(rel, normal_[i]);
    q[0] = c[0] - h * normal_[i][0], q[1] = c[1] - h * normal_[i][1], q[2] = c[2] - h * normal_[i][2];
    return true;
  }
  int e = -1, k = -1;
  if (sign == 3) e = 0;
  if (sign == 6) e = 1;
  if (sign == 5) e = 2;
  if (sign == 1) k = 0;
  if (sign == 2) k = 1;
  if (sign == 4) k = 2;
  if (e >= 0) {
    const double s = dot(sub(c, node(e)), edge(e));
    if (s < -kClamp) return at_node(e);
    if (s > edge_len_[i][e] + kClamp) return at_node(e + 1);
    return on_edge(e, node(e), s);
  }
  if (k < 0) return false;  // cannot happen (b0 + b1 + b2 = 1)
  if (obtuse_node_[i] != k) return at_node(k);
  // an obtuse corner: the edge coming in (k-1 -> k), then the edge going out (k -> k+1)
  const V3 nk = node(k);
  const int in = (k + 2) % 3;
  const double s_in = dot(sub(c, nk), edge(in));
  if (s_in < kClamp) return s_in > -edge_len_[i][in] ? on_edge(in, nk, s_in) : at_node(k - 1);
  const double s_out = dot(sub(c, nk), edge(k));
  if (s_out > -kClamp) return s_out < edge_len_[i][k] ? on_edge(k, nk, s_out) : at_node(k + 1);
  return at_node(k);
}

int MeshBody::touches_triangles(const WallFrame& f, const double x[3], const double pc[3], double r,
                                const FrozenSide& frozen, FeatureTouch* out, int capacity, double gap) const {
  const V3 o{origin_[0], origin_[1], origin_[2]}, k{axis_[0], axis_[1], axis_[2]};
  const V3 p{pc[0], pc[1], pc[2]};
  const double rg = r + gap;
  // the triangles near the sphere, in index order (LIGGGHTS' order of evaluation, which its
  // suppression of a second face contact depends on)
  thread_local std::vector<std::uint32_t> seen, near;
  thread_local std::uint32_t epoch = 0;
  if (seen.size() < mesh_.triangles.size()) seen.assign(mesh_.triangles.size(), 0);
  if (++epoch == 0) std::fill(seen.begin(), seen.end(), 0u), epoch = 1;
  near.clear();
  for_each_binned(pc, rg, [&](std::uint32_t i) {
    if (seen[i] == epoch) return;  // a triangle in several cells is tested once
    seen[i] = epoch;
    const V3 dc = sub(p, V3{bound_[i][0], bound_[i][1], bound_[i][2]});
    const double reach = bound_[i][3] + rg;
    if (dot(dc, dc) <= reach * reach) near.push_back(i);
  });
  std::sort(near.begin(), near.end());
  const V3 omega{omega_ * axis_[0], omega_ * axis_[1], omega_ * axis_[2]};
  const double cs = f.cos_theta, sn = f.sin_theta;
  int count = 0;
  double unused[3];
  for (std::uint32_t i : near) {
    double qa[3];
    bool face = false;
    if (!liggghts_closest(i, p.data(), qa, face)) continue;  // on an inactive edge or corner: no contact
    const V3 q{qa[0], qa[1], qa[2]};
    const V3 d = sub(p, q);
    const double dist = std::sqrt(dot(d, d));
    if (!(dist < rg) || dist == 0.0) continue;
    const bool live = frozen.of(i, unused);
    std::uint32_t inherit = kNoFeature;
    if (!live && face) {
      // a new face contact: dropped if a coplanar neighbour already touches in this step (found
      // earlier in this loop); else it takes over the history of a coplanar neighbour's live
      // contact (LIGGGHTS takes the last in its list; here the largest index)
      bool taken = false;
      for (std::uint32_t c = coplanar_start_[i]; c < coplanar_start_[i + 1] && !taken; ++c)
        for (int m = 0; m < count && !taken; ++m) taken = out[m].overlap > 0.0 && out[m].feature == coplanar_[c];
      if (taken) continue;
      for (std::uint32_t c = coplanar_start_[i]; c < coplanar_start_[i + 1]; ++c)
        if (frozen.of(coplanar_[c], unused)) inherit = coplanar_[c];
    }
    if (count == capacity) {  // counted, reported by the world as a warning
      dropped_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    FeatureTouch& tch = out[count++];
    tch.feature = i;
    tch.overlap = r - dist;
    tch.tunnelled = false;  // two-sided: the normal follows the centre
    tch.inherit = inherit;
    const V3 mo{d[0] / dist, d[1] / dist, d[2] / dist};  // closest point -> centre, mesh frame
    for (int a = 0; a < 3; ++a) tch.frozen[a] = mo[a];
    // back to the lab (rotate by +theta); the contact normal points particle -> wall
    const V3 kn = cross(k, mo);
    const double kdn = dot(k, mo);
    for (int a = 0; a < 3; ++a) tch.normal[a] = 0.0 - (mo[a] * cs + kn[a] * sn + k[a] * kdn * (1 - cs));
    // the wall's velocity at the closest point (LIGGGHTS: the nodes' velocities interpolated there)
    const V3 cpt{x[0] + dist * tch.normal[0] - o[0], x[1] + dist * tch.normal[1] - o[1],
                 x[2] + dist * tch.normal[2] - o[2]};
    const V3 u = cross(omega, cpt);
    for (int a = 0; a < 3; ++a) tch.velocity[a] = u[a];
  }
  return count;
}

}  // namespace dem::detail
