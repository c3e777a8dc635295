#include "stl_reader.hpp"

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

bool finite3(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Result<TriangleMesh> parse_binary(const std::string& b, const std::string& name, double scale) {
  std::uint32_t count = 0;
  std::memcpy(&count, b.data() + 80, 4);
  TriangleMesh mesh;
  VertexMerge merge{{}, &mesh};
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* rec = b.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * k, 12);
      const std::array<double, 3> v{scale * xyz[0], scale * xyz[1], scale * xyz[2]};
      if (!finite3(v)) return bad(name, "triangle " + std::to_string(t) + " has a non-finite vertex");
      tri[k] = merge.add(v);
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

Result<TriangleMesh> parse_ascii(const std::string& b, const std::string& name, double scale) {
  std::istringstream in(b);
  TriangleMesh mesh;
  VertexMerge merge{{}, &mesh};
  std::string line;
  int line_no = 0;
  std::array<std::uint32_t, 3> tri{};
  int in_loop = -1;  // vertices read in the current loop, -1 outside a loop
  bool solid = false, ended = false;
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
      if (!finite3(v)) return bad(name, where() + "non-finite vertex");
      tri[static_cast<std::size_t>(in_loop++)] = merge.add(v);
    } else if (word == "endloop") {
      if (in_loop != 3) return bad(name, where() + "a facet needs exactly three vertices");
      mesh.triangles.push_back(tri);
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
}  // namespace

Result<TriangleMesh> parse_stl(const std::string& b, const std::string& name, double scale) {
  if (!(std::isfinite(scale) && scale > 0))
    return Status::error(StatusCode::invalid_parameter, "parameter 'scale' must be > 0");
  Result<TriangleMesh> out = Status::error(StatusCode::internal_error, "");
  // binary: an 80-byte header, a count, 50 bytes per triangle; ASCII files may also start with
  // "solid", so the size decides
  if (b.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, b.data() + 80, 4);
    if (b.size() == 84 + 50 * static_cast<std::size_t>(count)) out = parse_binary(b, name, scale);
  }
  if (!out.ok() && out.status().code == StatusCode::internal_error) {
    if (b.rfind("solid", 0) != 0 && b.size() >= 84)
      return bad(name, "binary STL of inconsistent size (" + std::to_string(b.size()) + " bytes)");
    out = parse_ascii(b, name, scale);
  }
  if (out.ok() && out->triangles.empty()) return bad(name, "no triangles");
  return out;
}

Result<TriangleMesh> read_stl(const std::string& path, double scale) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::error(StatusCode::invalid_parameter, "STL '" + path + "': cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return parse_stl(s.str(), path, scale);
}

}  // namespace dem::detail
