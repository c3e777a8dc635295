#include "liggghts_dump.hpp"

#include "atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace spheronizer {

dem::Result<std::vector<DumpFrame>> read_liggghts_dump(const std::string& path) {
  std::ifstream in(path);
  auto error = [&](std::size_t line, const std::string& why) {
    return dem::Status::error(
        dem::StatusCode::invalid_parameter,
        "dump '" + path + "'" + (line ? std::string(":") + std::to_string(line) : "") + ": " + why);
  };
  if (!in) return error(0, "cannot open");
  std::vector<DumpFrame> frames;
  std::string line;
  std::size_t n = 0;
  auto next = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  while (next()) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) return error(n, "expected 'ITEM: TIMESTEP', got '" + line + "'");
    DumpFrame f;
    if (!next()) return error(n, "truncated after ITEM: TIMESTEP");
    f.timestep = std::strtoull(line.c_str(), nullptr, 10);
    if (!next() || line.rfind("ITEM: NUMBER OF ATOMS", 0) != 0) return error(n, "expected 'ITEM: NUMBER OF ATOMS'");
    if (!next()) return error(n, "truncated");
    const long count = std::strtol(line.c_str(), nullptr, 10);
    if (count < 0 || count > 100000000) return error(n, "bad atom count '" + line + "'");
    if (!next() || line.rfind("ITEM: BOX BOUNDS", 0) != 0) return error(n, "expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k)
      if (!next()) return error(n, "truncated box bounds");
    if (!next() || line.rfind("ITEM: ATOMS", 0) != 0) return error(n, "expected 'ITEM: ATOMS ...'");
    std::map<std::string, int> col;
    {
      std::istringstream h(line.substr(11));
      std::string name;
      for (int k = 0; h >> name; ++k)  // a name twice would make a row shorter than its columns' indices
        if (!col.emplace(name, k).second) return error(n, "the ATOMS line has the column '" + name + "' twice");
    }
    for (const char* need : {"id", "x", "y", "z", "radius"})
      if (!col.count(need)) return error(n, std::string("the ATOMS line has no '") + need + "' column");
    auto at = [&](const std::vector<double>& v, const char* name) {
      const auto it = col.find(name);
      return it == col.end() ? 0.0 : v[static_cast<std::size_t>(it->second)];
    };
    // the header's count is not trusted for memory: a 40-byte claim of 1e8 atoms must not allocate 10 GB
    f.atoms.reserve(static_cast<std::size_t>(std::min<long>(count, 65536)));
    for (long a = 0; a < count; ++a) {
      if (!next()) return error(n, "truncated: " + std::to_string(a) + " of " + std::to_string(count) + " atoms");
      std::istringstream row(line);
      std::vector<double> v;
      for (double x; row >> x;) v.push_back(x);
      if (v.size() < col.size() || !row.eof()) return error(n, "expected " + std::to_string(col.size()) + " numbers");
      for (double x : v)
        if (!std::isfinite(x)) return error(n, "non-finite value");
      DumpAtom d;
      const double id = at(v, "id");  // a negative or too large id does not convert (UB): refused
      if (!(id >= 0 && id < 18446744073709551616.0) || id != std::floor(id))
        return error(n, "id must be a non-negative integer");
      d.id = static_cast<std::uint64_t>(id);
      d.position = {at(v, "x"), at(v, "y"), at(v, "z")};
      d.velocity = {at(v, "vx"), at(v, "vy"), at(v, "vz")};
      d.angular_velocity = {at(v, "omegax"), at(v, "omegay"), at(v, "omegaz")};
      d.radius = at(v, "radius");
      if (!(d.radius > 0)) return error(n, "radius must be > 0");
      f.atoms.push_back(d);
    }
    std::sort(f.atoms.begin(), f.atoms.end(), [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
    frames.push_back(std::move(f));
  }
  if (frames.empty()) return error(0, "no frame");
  return frames;
}

dem::Status write_liggghts_dump(const std::string& path, const dem::ParticleView& p, std::uint64_t timestep,
                                double dz) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line,
                "ITEM: TIMESTEP\n%llu\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n",
                static_cast<unsigned long long>(timestep), p.size());
  text += line;
  text += "ITEM: ATOMS id x y z vx vy vz omegax omegay omegaz radius\n";
  for (std::size_t i : order) {
    std::snprintf(line, sizeof line, "%u %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p.id[i] + 1,
                  p.pos_x[i], p.pos_y[i], p.pos_z[i] + dz, p.vel_x[i], p.vel_y[i], p.vel_z[i], p.omega_x[i],
                  p.omega_y[i], p.omega_z[i], p.radius[i]);
    text += line;
  }
  return dem_tools::write_file_atomically(path, text);  // checked: a failure names the path and the reason
}

}  // namespace spheronizer
