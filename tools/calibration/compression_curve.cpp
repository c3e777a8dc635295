#include "compression_curve.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace calibration {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\"'");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\"'\r");
  return s.substr(a, b - a + 1);
}
std::vector<std::string> split(const std::string& line) {
  const char sep = line.find('\t') != std::string::npos ? '\t' : line.find(';') != std::string::npos ? ';' : ',';
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, sep);) out.push_back(trim(cell));
  return out;
}
bool number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && trim(end).empty();
}
/// The unit of a column name: "Force (N)", "force [N]", "force_N", "Distance (mm)".
std::string unit_of(const std::string& name) {
  for (auto [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
    const auto a = name.rfind(open), b = name.rfind(close);
    if (a != std::string::npos && b != std::string::npos && b > a) return trim(name.substr(a + 1, b - a - 1));
  }
  const auto u = name.rfind('_');
  if (u != std::string::npos) return name.substr(u + 1);
  const auto sp = name.rfind(' ');
  if (sp != std::string::npos) return name.substr(sp + 1);
  return "";
}

}  // namespace

bool length_in_metres(const std::string& unit, double& scale) {
  const std::string u = lower(trim(unit));
  if (u == "m")
    scale = 1.0;
  else if (u == "mm")
    scale = 1e-3;
  else if (u == "cm")
    scale = 1e-2;
  else if (u == "um" || u == "µm" || u == "micron" || u == "microns")
    scale = 1e-6;
  else
    return false;
  return true;
}
bool force_in_newtons(const std::string& unit, double& scale) {
  const std::string u = lower(trim(unit));
  if (u == "n")
    scale = 1.0;
  else if (u == "mn")
    scale = 1e-3;
  else if (u == "kn")
    scale = 1e3;
  else if (u == "g" || u == "gf")
    scale = 9.80665e-3;  // the analyser's "g" is gram-force
  else if (u == "kg" || u == "kgf")
    scale = 9.80665;
  else
    return false;
  return true;
}
bool time_in_seconds(const std::string& unit, double& scale) {
  const std::string u = lower(trim(unit));
  if (u == "s" || u == "sec" || u == "secs")
    scale = 1.0;
  else if (u == "ms")
    scale = 1e-3;
  else if (u == "min")
    scale = 60.0;
  else
    return false;
  return true;
}

dem::Result<CompressionCurve> read_compression_curve(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return dem::Status::error(dem::StatusCode::invalid_parameter, path + ": cannot open");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return dem::Status::error(dem::StatusCode::invalid_parameter, path + ": cannot read");
  return parse_compression_curve(bytes.str(), path);
}

dem::Result<CompressionCurve> parse_compression_curve(const std::string& bytes, const std::string& path) {
  auto error = [&](std::size_t line, const std::string& why) {
    return dem::Status::error(
        dem::StatusCode::invalid_parameter,
        path + (line ? std::string(":").append(std::to_string(line)) : std::string()) + ": " + why);
  };
  std::istringstream in(bytes);
  CompressionCurve c;
  c.source = path;
  int col_force = -1, col_disp = -1, col_time = -1;
  double s_force = 1, s_disp = 1, s_time = 1;
  bool have_header = false;
  std::string raw;
  for (std::size_t n = 1; std::getline(in, raw); ++n) {
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::string line = trim(raw);
    if (line.empty()) continue;
    if (!have_header) {
      // settings lines: "# diameter = 1.8 mm", "Sample Diameter: 1.80 mm", "Test Speed<TAB>0.10 mm/sec"
      std::string text = line[0] == '#' ? trim(line.substr(1)) : line;
      auto sep = text.find_first_of(":=");
      if (sep == std::string::npos) {  // "key<TAB>value unit" with a number as the value
        const std::vector<std::string> cells = split(text);
        double v = 0, k0 = 0;
        std::stringstream first(cells.size() >= 2 ? cells[1] : "");
        if (cells.size() >= 2 && !number(cells[0], k0) && (first >> v)) sep = text.find_first_of("\t,;");
      }
      if (sep != std::string::npos) {
        // the unit may follow the key in brackets ("Pellet diameter (mm): 1.199", "Test speed
        // [mm/s]: 0.05") or the value ("Sample Diameter: 1.80 mm"); "diameter_mm: 1.8" as well
        std::string key = lower(trim(text.substr(0, sep))), key_unit;
        if (!key.empty() && (key.back() == ')' || key.back() == ']')) {
          const auto open = key.rfind(key.back() == ')' ? '(' : '[');
          if (open != std::string::npos) {
            key_unit = trim(key.substr(open + 1, key.size() - open - 2));
            key = trim(key.substr(0, open));
          }
        }
        const bool is_diameter = key.find("diameter") != std::string::npos, is_speed = key == "test speed";
        bool unit_in_brackets = !key_unit.empty();
        if (!unit_in_brackets && is_diameter) {  // "diameter_mm": the value's own unit, if any, wins
          const auto u = key.rfind('_');
          double sc = 0;
          if (u != std::string::npos && length_in_metres(key.substr(u + 1), sc)) key_unit = key.substr(u + 1);
        }
        if (is_diameter || is_speed) {
          std::string rest = trim(text.substr(sep + 1));
          std::replace(rest.begin(), rest.end(), '\t', ' ');
          std::replace(rest.begin(), rest.end(), ',', ' ');
          std::stringstream value(rest);
          double v = 0;
          std::string unit;
          if (!(value >> v)) return error(n, "expected 'name: value unit' or 'name (unit): value', got '" + line + "'");
          value >> unit;
          if (unit_in_brackets && !unit.empty() && lower(unit) != key_unit)
            return error(n, "two units: '" + key_unit + "' after the name and '" + unit + "' after the value");
          if (unit.empty()) unit = key_unit;
          if (!std::isfinite(v)) return error(n, "non-finite value in '" + line + "'");
          if (is_diameter) {
            double sc = 0;
            if (!length_in_metres(unit, sc))
              return error(n, "diameter: unknown or missing length unit '" + unit +
                                  "' (mm, um, m; after the value or in brackets after the name)");
            if (!(v > 0)) return error(n, "diameter must be > 0");
            c.diameter = v * sc;
          } else {
            const auto slash = unit.find('/');
            double sl = 0, st = 0;
            if (slash == std::string::npos || !length_in_metres(unit.substr(0, slash), sl) ||
                !time_in_seconds(unit.substr(slash + 1), st))
              return error(n, "test speed: unknown or missing unit '" + unit +
                                  "' (e.g. mm/s; after the value or in brackets after the name)");
            if (!(v > 0)) return error(n, "test speed must be > 0");
            c.test_speed = v * sl / st;
          }
        }
        continue;  // another setting of the export
      }
      if (line[0] == '#') continue;
      const std::vector<std::string> cells = split(line);
      double dummy = 0;
      if (cells.empty() || number(cells[0], dummy))
        return error(n, "data before the column header (need names with units, e.g. 'displacement (mm), force (N)')");
      bool is_columns = false;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const std::string name = lower(cells[k]);
        const bool f = name.find("force") != std::string::npos || name.find("load") != std::string::npos;
        const bool d = name.find("displacement") != std::string::npos || name.find("distance") != std::string::npos ||
                       name.find("deformation") != std::string::npos || name.find("travel") != std::string::npos;
        const bool t = name.find("time") != std::string::npos;
        if (!f && !d && !t) continue;
        is_columns = true;
        const std::string unit = unit_of(cells[k]);
        if (unit.empty() || lower(unit) == lower(cells[k])) return error(n, "column '" + cells[k] + "' has no unit");
        double s = 0;
        if (f) {
          if (!force_in_newtons(unit, s))
            return error(n, "column '" + cells[k] + "': unknown force unit '" + unit + "' (N, mN, g, kg)");
          col_force = static_cast<int>(k), s_force = s;
        } else if (d) {
          if (!length_in_metres(unit, s))
            return error(n, "column '" + cells[k] + "': unknown length unit '" + unit + "' (mm, um, m)");
          col_disp = static_cast<int>(k), s_disp = s;
        } else {
          if (!time_in_seconds(unit, s))
            return error(n, "column '" + cells[k] + "': unknown time unit '" + unit + "' (s, ms)");
          col_time = static_cast<int>(k), s_time = s;
        }
      }
      if (!is_columns) continue;  // another settings line of the export
      if (col_force < 0) return error(n, "no force column");
      if (col_disp < 0) return error(n, "no displacement column");
      have_header = true;
      continue;
    }
    const std::vector<std::string> cells = split(line);
    double f = 0, d = 0, t = 0;
    const int need = std::max({col_force, col_disp, col_time});
    if (static_cast<int>(cells.size()) <= need) return error(n, "too few columns");
    if (!number(cells[col_force], f) || !number(cells[col_disp], d) || (col_time >= 0 && !number(cells[col_time], t)))
      return error(n, "not a number in '" + line + "'");
    if (!std::isfinite(f) || !std::isfinite(d) || !std::isfinite(t)) return error(n, "non-finite value");
    c.force.push_back(f * s_force);
    c.displacement.push_back(d * s_disp);
    if (col_time >= 0) c.time.push_back(t * s_time);
    c.line.push_back(n);
  }
  if (!have_header) return error(0, "no column header with force and displacement (and their units)");
  if (c.force.size() < 10) return error(0, "fewer than 10 data lines");
  return c;
}

}  // namespace calibration
