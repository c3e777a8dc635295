#include "stl_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace dem::detail {

namespace {
Status bad(const std::string& name, const std::string& what) {
  return Status::error(StatusCode::invalid_parameter, "STL '" + name + "': " + what);
}

struct VertexMerge {
  std::map<std::array<double, 3>, std::uint32_t> index;
  TriangleMesh* mesh;
  std::uint32_t add(const std::array<double, 3>& v) {
    const auto [it, fresh] = index.emplace(v, static_cast<std::uint32_t>(mesh->vertices.size()));
    if (fresh) mesh->vertices.push_back(v);
    return it->second;
  }
};

/// Empty if the vertex is usable, else why not (non-finite, or beyond kStlMaxCoordinate).
std::string check_vertex(const std::array<double, 3>& v) {
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(v[k]) <= kStlMaxCoordinate)) {
      std::ostringstream m;
      m.precision(17);
      m << "vertex coordinate "
        << "xyz"[k] << " = " << v[k] << " m after the scale";
      return m.str() + (std::isfinite(v[k]) ? " is beyond 1e6 m (units or a corrupt file?)" : " is not finite");
    }
  return {};
}

/// Appends the triangle unless its area is zero (then counts it).
void add_triangle(TriangleMesh& mesh, VertexMerge& merge, const std::array<std::array<double, 3>, 3>& v) {
  const double e1[3] = {v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
  const double e2[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
  const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0) {
    ++mesh.dropped_degenerate;
    return;
  }
  mesh.triangles.push_back({merge.add(v[0]), merge.add(v[1]), merge.add(v[2])});
}

Result<TriangleMesh> parse_binary(const std::string& b, const std::string& name, double scale) {
  std::uint32_t count = 0;
  std::memcpy(&count, b.data() + 80, 4);
  TriangleMesh mesh;
  VertexMerge merge{{}, &mesh};
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* rec = b.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::array<std::array<double, 3>, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);
      tri[k] = {scale * xyz[0], scale * xyz[1], scale * xyz[2]};
      if (const std::string why = check_vertex(tri[k]); !why.empty())
        return bad(name, "triangle " + std::to_string(t) + ", vertex " + std::to_string(k) + ": " + why);
    }
    add_triangle(mesh, merge, tri);
  }
  return mesh;
}

Result<TriangleMesh> parse_ascii(const std::string& b, const std::string& name, double scale) {
  std::istringstream in(b);
  TriangleMesh mesh;
  VertexMerge merge{{}, &mesh};
  std::string line;
  int line_no = 0;
  std::array<std::array<double, 3>, 3> tri{};
  int in_loop = -1;  // vertices read in the current loop, -1 outside a loop
  bool solid = false, ended = false;
  std::size_t facets = 0;  // triangles read so far (the file's numbering, from 0)
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    auto where = [&] { return "line " + std::to_string(line_no) + ": "; };
    if (word == "solid") {
      solid = true;
    } else if (word == "facet" || word == "endfacet") {
      continue;
    } else if (word == "outer") {
      if (in_loop >= 0) return bad(name, where() + "'outer loop' inside a loop");
      in_loop = 0;
    } else if (word == "vertex") {
      if (in_loop < 0) return bad(name, where() + "'vertex' outside 'outer loop'");
      if (in_loop >= 3) return bad(name, where() + "more than three vertices in a facet");
      std::array<double, 3> v{};
      if (!(words >> v[0] >> v[1] >> v[2])) return bad(name, where() + "'vertex' needs three numbers");
      for (double& c : v) c *= scale;
      if (const std::string why = check_vertex(v); !why.empty())
        return bad(name, where() + "triangle " + std::to_string(facets) + ": " + why);
      tri[static_cast<std::size_t>(in_loop++)] = v;
    } else if (word == "endloop") {
      if (in_loop != 3) return bad(name, where() + "a facet needs exactly three vertices");
      add_triangle(mesh, merge, tri);
      ++facets;
      in_loop = -1;
    } else if (word == "endsolid") {
      ended = true;
      break;
    } else {
      return bad(name, where() + "unknown keyword '" + word + "'");
    }
  }
  if (!solid) return bad(name, "not an STL file (no 'solid' and not a binary STL of consistent size)");
  if (in_loop >= 0) return bad(name, "ends inside a facet (line " + std::to_string(line_no) + ")");
  if (!ended) return bad(name, "no 'endsolid' (truncated?)");
  return mesh;
}
/// A parsed mesh must keep a triangle.
Result<TriangleMesh> finish(Result<TriangleMesh> out, const std::string& name) {
  if (!out.ok() || !out->triangles.empty()) return out;
  if (out->dropped_degenerate > 0)
    return bad(name, "all " + std::to_string(out->dropped_degenerate) + " triangles have zero area");
  return bad(name, "no triangles");
}
}  // namespace

Result<TriangleMesh> parse_stl(const std::string& b, const std::string& name, double scale) {
  if (!(std::isfinite(scale) && scale > 0))
    return Status::error(StatusCode::invalid_parameter, "parameter 'scale' must be > 0");
  // binary: an 80-byte header, a count, 50 bytes per triangle. ASCII files start with "solid",
  // but so do the headers of some binary writers: the size decides, then the bytes.
  const bool solid = b.rfind("solid", 0) == 0;
  std::uint32_t count = 0;
  if (b.size() >= 84) {
    std::memcpy(&count, b.data() + 80, 4);
    if (b.size() == 84 + 50 * static_cast<std::size_t>(count)) return finish(parse_binary(b, name, scale), name);
  }
  // text has no NUL or control bytes but whitespace; a binary header, count or record usually has
  const bool text = std::none_of(b.begin(), b.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\f' && u != '\v';
  });
  if (!solid || !text) {
    const std::string size = std::to_string(b.size()) + " bytes";
    const std::string header = solid ? " (its header begins with 'solid')" : "";
    const std::string needs = "its count of " + std::to_string(count) + " triangles needs 84 + 50 * " +
                              std::to_string(count) + " = " +
                              std::to_string(84 + 50 * static_cast<std::size_t>(count)) + " bytes";
    if (b.size() >= 84 && text)
      return bad(
          name, "not an STL file (text without 'solid' at the start; read as binary, " + needs + ", not " + size + ")");
    if (b.size() >= 84)
      return bad(name, "binary STL of inconsistent size" + header + ": " + size + ", but " + needs + " (truncated?)");
    if (b.size() >= 80)
      return bad(name, "binary STL header without a triangle count (" + size +
                           "; a binary STL is an 80-byte header, a 4-byte count and 50 bytes per triangle)");
    if (!text)
      return bad(name, "too short for a binary STL (" + size + "; its header alone is 80 bytes) and not ASCII");
    return bad(name, "not an STL file (no 'solid' and too short for a binary STL: " + size + ")");
  }
  Result<TriangleMesh> ascii = parse_ascii(b, name, scale);
  if (!ascii.ok() && b.size() >= 80 && b.size() < 84) {  // pure text of a header's size: say both
    const std::string prefix = "STL '" + name + "': ", why = ascii.status().message;
    return bad(name, "binary STL header without a triangle count (" + std::to_string(b.size()) +
                         " bytes; a binary STL is an 80-byte header, a 4-byte count and 50 bytes per triangle), "
                         "or an ASCII STL: " +
                         (why.rfind(prefix, 0) == 0 ? why.substr(prefix.size()) : why));
  }
  return finish(std::move(ascii), name);
}

Result<TriangleMesh> read_stl(const std::string& path, double scale) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error(StatusCode::invalid_parameter, "STL '" + path + "': cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return parse_stl(s.str(), path, scale);
}

}  // namespace dem::detail
