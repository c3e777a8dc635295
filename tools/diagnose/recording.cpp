#include "recording.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "atomic_file.hpp"

namespace diagnose {
namespace {

dem::Status refuse(const std::string& where, const std::string& why) {
  return dem::Status::error(dem::StatusCode::invalid_parameter, where + ": " + why);
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string fmt(double v) { return dem_tools::shortest_decimal(v); }

/// A header cell "name [unit]" split into (name, unit); unit "" when there are no brackets.
std::pair<std::string, std::string> name_and_unit(const std::string& cell) {
  const std::string c = trim(cell);
  const std::size_t open = c.find('[');
  if (open == std::string::npos) return {lower(c), ""};
  const std::size_t close = c.find(']', open);
  const std::string unit = close == std::string::npos ? c.substr(open + 1) : c.substr(open + 1, close - open - 1);
  return {lower(trim(c.substr(0, open))), trim(unit)};
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == sep) {
      out.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur.push_back(ch);
    }
  }
  out.push_back(cur);
  return out;
}

/// A number of a data cell; NaN cells ("NaN", "nan", empty with allow_empty) read as NaN.
std::optional<double> number(const std::string& cell, bool allow_nan) {
  const std::string c = trim(cell);
  if (c.empty()) return allow_nan ? std::optional<double>(std::nan("")) : std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(c.c_str(), &end);
  if (end == c.c_str() || *end != '\0' || errno == ERANGE) return std::nullopt;
  if (std::isnan(v) && !allow_nan) return std::nullopt;
  if (std::isinf(v)) return std::nullopt;
  return v;
}

char separator_of(const std::string& header) {
  if (header.find('\t') != std::string::npos) return '\t';
  if (header.find(';') != std::string::npos) return ';';
  return ',';
}

/// Reads the lines of a text file (a failure names the path).
dem::Status read_lines(const std::string& path, std::vector<std::string>& lines) {
  std::string bytes;
  if (const std::string why = dem_tools::read_whole_file(path, bytes); !why.empty()) return refuse(path, why);
  std::istringstream in(bytes);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return dem::Status::success();
}

struct Column {
  int index = -1;
  double factor = 1;
};

/// Finds each wanted column in the header and its unit's factor. `kind`: 'l' length, 'v' velocity,
/// 't' time, 'n' no unit. Unknown units are refused; unknown column names are refused too (a
/// misspelt optional column must not be dropped silently).
dem::Status header_columns(const std::string& path, const std::vector<std::string>& cells,
                           const std::map<std::string, std::pair<char, bool>>& wanted,
                           const std::map<std::string, std::string>& aliases, std::map<std::string, Column>& out) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    auto [name, unit] = name_and_unit(cells[i]);
    if (auto a = aliases.find(name); a != aliases.end()) name = a->second;
    const auto w = wanted.find(name);
    std::string known;
    for (const auto& [n, k] : wanted) known += (known.empty() ? "" : ", ") + n;
    if (w == wanted.end()) return refuse(path + ":1", "unknown column '" + trim(cells[i]) + "' (known: " + known + ")");
    if (out.count(name)) return refuse(path + ":1", "column '" + name + "' appears twice");
    const char kind = w->second.first;
    double f = 1;
    if (kind == 'n') {
      if (!unit.empty() && unit != "-" && unit != "1")
        return refuse(path + ":1", "column '" + name + "' takes no unit, got [" + unit + "]");
    } else {
      if (unit.empty())
        return refuse(path + ":1", "column '" + name + "' has no unit in brackets, e.g. '" + name +
                                       (kind == 'l'   ? " [mm]'"
                                        : kind == 'v' ? " [m/s]'"
                                                      : " [s]'"));
      f = kind == 'l' ? length_unit(unit) : kind == 'v' ? velocity_unit(unit) : time_unit(unit);
      if (f < 0)
        return refuse(path + ":1", "column '" + name + "': unknown unit [" + unit + "] (" +
                                       (kind == 'l'   ? "m, cm, mm, um"
                                        : kind == 'v' ? "m/s, cm/s, mm/s"
                                                      : "s, ms") +
                                       ")");
    }
    out[name] = Column{static_cast<int>(i), f};
  }
  for (const auto& [n, k] : wanted)
    if (k.second && !out.count(n)) return refuse(path + ":1", "the required column '" + n + "' is missing");
  return dem::Status::success();
}

}  // namespace

double length_unit(const std::string& u) {
  const std::string l = lower(trim(u));
  if (l == "m") return 1.0;
  if (l == "cm") return 1e-2;
  if (l == "mm") return 1e-3;
  if (l == "um" || l == "µm" || l == "micron") return 1e-6;
  return -1.0;
}
double velocity_unit(const std::string& u) {
  const std::string l = lower(trim(u));
  if (l == "m/s" || l == "m s^-1" || l == "m s-1") return 1.0;
  if (l == "cm/s") return 1e-2;
  if (l == "mm/s" || l == "mm s^-1" || l == "mm s-1") return 1e-3;
  return -1.0;
}
double time_unit(const std::string& u) {
  const std::string l = lower(trim(u));
  if (l == "s") return 1.0;
  if (l == "ms") return 1e-3;
  return -1.0;
}

double CameraSpec::sector_rad() const { return (sector_to_deg - sector_from_deg) * M_PI / 180.0; }
double CameraSpec::arc_length() const { return wall_radius * sector_rad(); }

dem::Result<CameraSpec> read_camera(const std::string& path) {
  std::string text;
  if (const std::string why = dem_tools::read_whole_file(path, text); !why.empty()) return refuse(path, why);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    return refuse(path + ":" + std::to_string(e.source().begin.line), std::string(e.description()));
  }
  CameraSpec c;
  c.path = path;
  static const std::set<std::string> known{
      "process.ROT_rpm",       "process.LOAD_g",          "process.plate_start",           "camera.sector_deg",
      "camera.wall_radius_mm", "camera.depth_of_view_mm", "camera.frame_interval_s",       "camera.first_frame_s",
      "camera.frames",         "camera.z_zero",           "camera.velocity_noise_abs_m_s", "camera.velocity_noise_rel",
      "piv.window_mm",         "piv.field_of_view_mm",    "piv.first_frame_number"};
  for (const auto& [section, node] : root) {
    const toml::table* t = node.as_table();
    if (!t) return refuse(path, "'" + std::string(section.str()) + "' must be a [table]");
    for (const auto& [name, value] : *t) {
      const std::string key = std::string(section.str()) + "." + std::string(name.str());
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        return refuse(path + ":" + std::to_string(value.source().begin.line),
                      "unknown key '" + key + "' (known: " + list + ")");
      }
    }
  }
  auto line_of = [&](const char* sec, const char* key) {
    const toml::node* n = root[sec][key].node();
    return path + ":" + std::to_string(n ? n->source().begin.line : 0) + ": " + sec + "." + key;
  };
  auto need = [&](const char* sec, const char* key, double lo, double hi, double& out) -> dem::Status {
    const toml::node* n = root[sec][key].node();
    if (!n) return refuse(path, std::string("missing key ") + sec + "." + key);
    const std::optional<double> v = n->value<double>();
    if (!v) return refuse(line_of(sec, key), "must be a number");
    if (!(*v >= lo && *v <= hi))
      return refuse(line_of(sec, key), "= " + fmt(*v) + " outside [" + fmt(lo) + ", " + fmt(hi) + "]");
    out = *v;
    return dem::Status::success();
  };
  double mm = 0;
  if (auto s = need("process", "ROT_rpm", 1.0, 1e4, c.rot_rpm); !s.ok()) return s;
  if (auto s = need("process", "LOAD_g", 1.0, 1e5, c.load_g); !s.ok()) return s;
  if (const toml::node* n = root["process"]["plate_start"].node()) {
    const std::optional<std::string> v = n->value<std::string>();
    if (!v)
      return refuse(line_of("process", "plate_start"), "must be text, e.g. \"full speed from rest\" or \"ramp 2 s\"");
    c.plate_start = *v;
    const std::string l = lower(*v);
    std::smatch m;
    if (std::regex_search(l, m, std::regex(R"(ramp[^0-9]*([0-9]*\.?[0-9]+(e-?[0-9]+)?)\s*(ms|s)\b)"))) {
      c.ramp_s = std::stod(m[1].str()) * (m[3].str() == "ms" ? 1e-3 : 1.0);
    } else if (l.find("ramp") != std::string::npos) {
      return refuse(line_of("process", "plate_start"), "a ramp needs its duration, e.g. \"ramp 2 s\"");
    } else if (l.find("full") == std::string::npos && l.find("rest") == std::string::npos) {
      return refuse(line_of("process", "plate_start"),
                    "'" + *v + "' is neither full speed from rest nor a ramp (\"ramp 2 s\")");
    }
  } else {
    c.plate_start = "full speed from rest";
  }
  {
    const toml::node* n = root["camera"]["sector_deg"].node();
    const toml::array* a = n ? n->as_array() : nullptr;
    if (!n) return refuse(path, "missing key camera.sector_deg");
    if (!a || a->size() != 2 || !(*a)[0].value<double>() || !(*a)[1].value<double>())
      return refuse(line_of("camera", "sector_deg"), "must be [from, to] in degrees");
    c.sector_from_deg = *(*a)[0].value<double>();
    c.sector_to_deg = *(*a)[1].value<double>();
    if (!(c.sector_to_deg > c.sector_from_deg) || c.sector_to_deg - c.sector_from_deg > 360.0 ||
        std::abs(c.sector_from_deg) > 360.0 || std::abs(c.sector_to_deg) > 720.0)
      return refuse(line_of("camera", "sector_deg"),
                    "[" + fmt(c.sector_from_deg) + ", " + fmt(c.sector_to_deg) +
                        "]: need from < to, at most 360 degrees apart, from within [-360, 360]");
  }
  if (auto s = need("camera", "wall_radius_mm", 1.0, 1e4, mm); !s.ok()) return s;
  c.wall_radius = 1e-3 * mm;
  if (auto s = need("camera", "depth_of_view_mm", 1e-3, c.wall_radius * 1e3, mm); !s.ok()) return s;
  c.depth_of_view = 1e-3 * mm;
  if (auto s = need("camera", "frame_interval_s", 1e-7, 10.0, c.frame_interval); !s.ok()) return s;
  if (auto s = need("camera", "first_frame_s", 0.0, 1e5, c.first_frame); !s.ok()) return s;
  double frames = 0;
  if (auto s = need("camera", "frames", 1.0, 1e7, frames); !s.ok()) return s;
  if (frames != std::floor(frames)) return refuse(line_of("camera", "frames"), "must be a whole number");
  c.frames = static_cast<std::uint32_t>(frames);
  {
    const toml::node* n = root["camera"]["z_zero"].node();
    if (!n) return refuse(path, "missing key camera.z_zero (\"groove_floor\" or \"stud_tops\")");
    const std::optional<std::string> v = n->value<std::string>();
    if (v && *v == "groove_floor")
      c.z_zero = ZZero::groove_floor;
    else if (v && *v == "stud_tops")
      c.z_zero = ZZero::stud_tops;
    else
      return refuse(line_of("camera", "z_zero"), "must be \"groove_floor\" or \"stud_tops\"");
  }
  const bool has_abs = root["camera"]["velocity_noise_abs_m_s"].node() != nullptr;
  const bool has_rel = root["camera"]["velocity_noise_rel"].node() != nullptr;
  if (has_abs)
    if (auto s = need("camera", "velocity_noise_abs_m_s", 0.0, 100.0, c.noise_abs); !s.ok()) return s;
  if (has_rel)
    if (auto s = need("camera", "velocity_noise_rel", 0.0, 10.0, c.noise_rel); !s.ok()) return s;
  c.noise_known = has_abs || has_rel;
  if (root["piv"].as_table()) {
    c.has_piv = true;
    if (auto s = need("piv", "window_mm", 1e-3, 1e3, mm); !s.ok()) return s;
    c.window = 1e-3 * mm;
    const toml::node* n = root["piv"]["field_of_view_mm"].node();
    const toml::table* t = n ? n->as_table() : nullptr;
    if (!t)
      return refuse(n ? line_of("piv", "field_of_view_mm") : path,
                    "piv.field_of_view_mm must be { s = [a, b], z = [c, d] }");
    auto pair = [&](const char* axis, double& lo, double& hi) -> dem::Status {
      const toml::array* a = (*t)[axis].as_array();
      if (!a || a->size() != 2 || !(*a)[0].value<double>() || !(*a)[1].value<double>())
        return refuse(line_of("piv", "field_of_view_mm"), std::string(axis) + " must be [low, high] in mm");
      lo = 1e-3 * *(*a)[0].value<double>();
      hi = 1e-3 * *(*a)[1].value<double>();
      if (!(hi > lo)) return refuse(line_of("piv", "field_of_view_mm"), std::string(axis) + ": need low < high");
      return dem::Status::success();
    };
    if (root["piv"]["first_frame_number"].node()) {
      double first = 0;
      if (auto s = need("piv", "first_frame_number", 0.0, 1e9, first); !s.ok()) return s;
      if (first != std::floor(first)) return refuse(line_of("piv", "first_frame_number"), "must be a whole number");
      c.first_frame_number = static_cast<std::uint32_t>(first);
    }
    if (auto s = pair("s", c.fov_s_lo, c.fov_s_hi); !s.ok()) return s;
    if (auto s = pair("z", c.fov_z_lo, c.fov_z_hi); !s.ok()) return s;
    const double arc = c.arc_length();
    if (c.fov_s_lo < -1e-9 || c.fov_s_hi > arc + 1e-9)
      return refuse(line_of("piv", "field_of_view_mm"), "s = [" + fmt(1e3 * c.fov_s_lo) + ", " + fmt(1e3 * c.fov_s_hi) +
                                                            "] mm lies outside the sector's arc [0, " + fmt(1e3 * arc) +
                                                            "] mm");
    if (c.fov_z_lo < -0.05)
      return refuse(line_of("piv", "field_of_view_mm"), "z starts " + fmt(1e3 * c.fov_z_lo) + " mm: below the plate");
  }
  return c;
}

dem::Status check_against_vessel(const CameraSpec& c, double vessel_radius, double lid_height) {
  if (std::abs(c.wall_radius - vessel_radius) > 0.01 * vessel_radius)
    return refuse(c.path, "camera.wall_radius_mm = " + fmt(1e3 * c.wall_radius) + " is not the vessel's wall (" +
                              fmt(1e3 * vessel_radius) + " mm in the model; within 1 %)");
  if (c.has_piv && c.fov_z_hi > lid_height)
    return refuse(c.path, "piv.field_of_view_mm z reaches " + fmt(1e3 * c.fov_z_hi) + " mm, above the lid (" +
                              fmt(1e3 * lid_height) + " mm)");
  return dem::Status::success();
}

namespace {

/// The camera's frames, empty, each at its time (a recording's frame may stay empty).
std::vector<Frame> camera_frames(const CameraSpec& c) {
  std::vector<Frame> f(c.frames);
  for (std::uint32_t k = 0; k < c.frames; ++k) f[k].t = c.frame_time(k);
  return f;
}

/// A data row's cells; a row with another column count than the header's is refused at `where`.
dem::Status row_cells(const std::string& where, const std::string& line, char sep, std::size_t columns,
                      std::vector<std::string>& cells) {
  cells = split(line, sep);
  if (cells.size() != columns)
    return refuse(where, std::to_string(cells.size()) + " columns, the header has " + std::to_string(columns));
  return dem::Status::success();
}

dem::Status read_tracks(Recording& r, const std::string& path) {
  std::vector<std::string> lines;
  if (auto s = read_lines(path, lines); !s.ok()) return s;
  if (lines.empty()) return refuse(path, "empty: needs a header line");
  const char sep = separator_of(lines[0]);
  const std::vector<std::string> head = split(lines[0], sep);
  std::map<std::string, Column> col;
  const std::map<std::string, std::pair<char, bool>> wanted{
      {"t", {'t', true}},       {"s", {'l', true}},       {"z", {'l', true}},
      {"u_theta", {'v', true}}, {"u_z", {'v', true}},     {"depth", {'l', false}},
      {"u_r", {'v', false}},    {"radius", {'l', false}}, {"track", {'n', false}}};
  const std::map<std::string, std::string> aliases{{"track_id", "track"}, {"id", "track"}, {"time", "t"}};
  if (auto s = header_columns(path, head, wanted, aliases, col); !s.ok()) return s;
  r.has_depth = col.count("depth");
  r.has_u_r = col.count("u_r");
  r.has_radius = col.count("radius");
  r.has_track = col.count("track");
  const CameraSpec& c = r.camera;
  r.frames = camera_frames(c);
  double last_t = -INFINITY;
  const double arc = c.arc_length();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    if (trim(lines[i]).empty()) continue;
    std::vector<std::string> cells;
    if (auto st = row_cells(where, lines[i], sep, head.size(), cells); !st.ok()) return st;
    auto get = [&](const char* name, double& out) -> dem::Status {
      const Column& k = col.at(name);
      const std::optional<double> v = number(cells[static_cast<std::size_t>(k.index)], false);
      if (!v)
        return refuse(where, std::string("column '") + name + "': '" + trim(cells[static_cast<std::size_t>(k.index)]) +
                                 "' is not a finite number");
      out = *v * k.factor;
      return dem::Status::success();
    };
    double t = 0;
    Seen o;
    for (auto [name, out] : {std::pair{"t", &t}, {"s", &o.s}, {"z", &o.z}, {"u_theta", &o.u_theta}, {"u_z", &o.u_z}})
      if (auto s = get(name, *out); !s.ok()) return s;
    if (r.has_depth)
      if (auto s = get("depth", o.depth); !s.ok()) return s;
    if (r.has_u_r)
      if (auto s = get("u_r", o.u_r); !s.ok()) return s;
    if (r.has_radius)
      if (auto s = get("radius", o.radius); !s.ok()) return s;
    if (r.has_track) {
      double id = 0;
      if (auto s = get("track", id); !s.ok()) return s;
      if (id < 0 || id != std::floor(id)) return refuse(where, "track id " + fmt(id) + " is not a whole number >= 0");
      o.track = static_cast<std::int64_t>(id);
    }
    if (t < last_t)
      return refuse(where, "t = " + fmt(t) + " s goes back in time (the line before: " + fmt(last_t) + " s)");
    last_t = t;
    const double k = std::round((t - c.first_frame) / c.frame_interval);
    if (k < 0 || k >= static_cast<double>(c.frames))
      return refuse(where, "t = " + fmt(t) + " s is outside the camera's frames (" + fmt(c.first_frame) + " s + " +
                               std::to_string(c.frames) + " x " + fmt(c.frame_interval) + " s)");
    const std::uint32_t frame = static_cast<std::uint32_t>(k);
    if (std::abs(t - c.frame_time(frame)) > 0.01 * c.frame_interval)
      return refuse(where, "t = " + fmt(t) + " s is not a frame time (nearest " + fmt(c.frame_time(frame)) +
                               " s; frames every " + fmt(c.frame_interval) + " s from " + fmt(c.first_frame) + " s)");
    const double tol = 0.5 * (c.has_piv ? c.window : 0.0) + 1e-6;
    if (o.s < -tol || o.s > arc + tol)
      return refuse(where,
                    "s = " + fmt(1e3 * o.s) + " mm lies outside the sector's arc [0, " + fmt(1e3 * arc) + "] mm");
    if (r.has_depth && (o.depth < -1e-6 || o.depth > c.depth_of_view * 1.001 + 1e-6))
      return refuse(where, "depth = " + fmt(1e3 * o.depth) + " mm outside the depth of view [0, " +
                               fmt(1e3 * c.depth_of_view) + "] mm");
    if (r.has_radius && !(o.radius > 0)) return refuse(where, "radius must be > 0");
    r.frames[frame].seen.push_back(o);
  }
  return dem::Status::success();
}

dem::Status read_piv(Recording& r, const std::string& folder) {
  std::vector<std::pair<long, std::string>> files;
  const std::regex name(R"(frame_([0-9]+)\.txt)");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) files.emplace_back(std::stol(m[1].str()), e.path().string());
  }
  if (ec) return refuse(folder, ec.message());
  if (files.empty()) return refuse(folder, "no frame_NNNN.txt files");
  std::sort(files.begin(), files.end());
  const CameraSpec& c = r.camera;
  // frame_NNNN.txt is frame NNNN - piv.first_frame_number (a missing file is an empty frame)
  const long first = static_cast<long>(c.first_frame_number);
  for (const auto& [number, path] : files)
    if (number < first || number - first >= static_cast<long>(c.frames))
      return refuse(path, "frame number " + std::to_string(number) + " lies outside the camera's frames " +
                              std::to_string(first) + " to " + std::to_string(first + static_cast<long>(c.frames) - 1) +
                              " (piv.first_frame_number, camera.frames)");
  r.frames = camera_frames(c);
  std::size_t columns = 0;
  std::string first_header;
  for (const auto& [number_in_name, path] : files) {
    std::vector<std::string> lines;
    if (auto s = read_lines(path, lines); !s.ok()) return s;
    if (lines.empty()) return refuse(path, "empty: needs a header line");
    const char sep = separator_of(lines[0]);
    const std::vector<std::string> head = split(lines[0], sep);
    if (first_header.empty()) {
      first_header = lines[0];
      columns = head.size();
    } else if (head.size() != columns) {
      return refuse(path + ":1",
                    std::to_string(head.size()) + " columns, the first frame's header has " + std::to_string(columns));
    }
    std::map<std::string, Column> col;
    const std::map<std::string, std::pair<char, bool>> wanted{
        {"s", {'l', true}}, {"z", {'l', true}}, {"u", {'v', true}}, {"v", {'v', true}}, {"valid", {'n', false}}};
    if (auto s = header_columns(path, head, wanted, {}, col); !s.ok()) return s;
    Frame& fr = r.frames[static_cast<std::size_t>(number_in_name - first)];
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::string where = path + ":" + std::to_string(i + 1);
      if (trim(lines[i]).empty()) continue;
      std::vector<std::string> cells;
      if (auto st = row_cells(where, lines[i], sep, head.size(), cells); !st.ok()) return st;
      double v[4];
      const char* names[4] = {"s", "z", "u", "v"};
      for (int k = 0; k < 4; ++k) {
        const Column& cc = col.at(names[k]);
        const std::optional<double> x = number(cells[static_cast<std::size_t>(cc.index)], k >= 2);
        if (!x)
          return refuse(where, std::string("column '") + names[k] + "': '" +
                                   trim(cells[static_cast<std::size_t>(cc.index)]) + "' is not a number");
        v[k] = *x * cc.factor;
      }
      bool valid = std::isfinite(v[2]) && std::isfinite(v[3]);
      if (col.count("valid")) {
        const std::optional<double> x = number(cells[static_cast<std::size_t>(col.at("valid").index)], true);
        if (!x || (!std::isnan(*x) && *x != 0 && *x != 1)) return refuse(where, "column 'valid' must be 0 or 1");
        valid = valid && *x == 1;
      }
      if (!valid) continue;
      Seen o;
      o.s = v[0], o.z = v[1], o.u_theta = v[2], o.u_z = v[3];
      const double arc = c.arc_length();
      if (o.s < -c.window || o.s > arc + c.window)
        return refuse(where,
                      "s = " + fmt(1e3 * o.s) + " mm lies outside the sector's arc [0, " + fmt(1e3 * arc) + "] mm");
      fr.seen.push_back(o);
    }
  }
  return dem::Status::success();
}

}  // namespace

dem::Result<Recording> read_recording(const std::string& dir) {
  Recording r;
  r.dir = dir;
  if (!std::filesystem::is_directory(dir)) return refuse(dir, "not a folder");
  auto cam = read_camera((std::filesystem::path(dir) / "camera.toml").string());
  if (!cam) return cam.status();
  r.camera = *cam;
  const std::string tracks = (std::filesystem::path(dir) / "tracks.csv").string();
  const std::string piv = (std::filesystem::path(dir) / "piv").string();
  const bool has_tracks = std::filesystem::exists(tracks), has_piv = std::filesystem::is_directory(piv);
  if (has_tracks && has_piv) return refuse(dir, "holds both tracks.csv and piv/: keep one");
  if (!has_tracks && !has_piv) return refuse(dir, "holds neither tracks.csv nor piv/frame_NNNN.txt");
  if (has_tracks) {
    r.kind = RecordingKind::tracks;
    if (auto s = read_tracks(r, tracks); !s.ok()) return s;
  } else {
    r.kind = RecordingKind::piv;
    if (!r.camera.has_piv)
      return refuse(r.camera.path, "a piv/ recording needs the [piv] table (window_mm, field_of_view_mm)");
    if (auto s = read_piv(r, piv); !s.ok()) return s;
  }
  return r;
}

dem::Status write_recording(const Recording& r, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return refuse(dir, "cannot create: " + ec.message());
  const CameraSpec& c = r.camera;
  {
    dem_tools::AtomicFile f((std::filesystem::path(dir) / "camera.toml").string());
    f << "[process]\nROT_rpm = " << fmt(c.rot_rpm) << "\nLOAD_g = " << fmt(c.load_g) << "\nplate_start = \""
      << (c.ramp_s > 0 ? "ramp " + fmt(c.ramp_s) + " s" : std::string("full speed from rest")) << "\"\n\n[camera]\n"
      << "sector_deg = [" << fmt(c.sector_from_deg) << ", " << fmt(c.sector_to_deg) << "]\n"
      << "wall_radius_mm = " << fmt(1e3 * c.wall_radius) << "\ndepth_of_view_mm = " << fmt(1e3 * c.depth_of_view)
      << "\nframe_interval_s = " << fmt(c.frame_interval) << "\nfirst_frame_s = " << fmt(c.first_frame)
      << "\nframes = " << c.frames << "\nz_zero = \""
      << (c.z_zero == ZZero::groove_floor ? "groove_floor" : "stud_tops") << "\"\n";
    if (c.noise_known)
      f << "velocity_noise_abs_m_s = " << fmt(c.noise_abs) << "\nvelocity_noise_rel = " << fmt(c.noise_rel) << "\n";
    if (c.has_piv)
      f << "\n[piv]\nfirst_frame_number = 0\nwindow_mm = " << fmt(1e3 * c.window) << "\nfield_of_view_mm = { s = ["
        << fmt(1e3 * c.fov_s_lo) << ", " << fmt(1e3 * c.fov_s_hi) << "], z = [" << fmt(1e3 * c.fov_z_lo) << ", "
        << fmt(1e3 * c.fov_z_hi) << "] }\n";
    if (auto s = f.commit(); !s.ok()) return s;
  }
  if (r.kind == RecordingKind::tracks) {
    dem_tools::AtomicFile f((std::filesystem::path(dir) / "tracks.csv").string());
    f << "t [s],s [mm],z [mm],u_theta [m/s],u_z [m/s]";
    if (r.has_depth) f << ",depth [mm]";
    if (r.has_u_r) f << ",u_r [m/s]";
    if (r.has_radius) f << ",radius [mm]";
    if (r.has_track) f << ",track";
    f << "\n";
    for (const Frame& fr : r.frames)
      for (const Seen& o : fr.seen) {
        f << fmt(fr.t) << "," << fmt(1e3 * o.s) << "," << fmt(1e3 * o.z) << "," << fmt(o.u_theta) << "," << fmt(o.u_z);
        if (r.has_depth) f << "," << fmt(1e3 * o.depth);
        if (r.has_u_r) f << "," << fmt(o.u_r);
        if (r.has_radius) f << "," << fmt(1e3 * o.radius);
        if (r.has_track) f << "," << o.track;
        f << "\n";
      }
    return f.commit();
  }
  const std::string piv = (std::filesystem::path(dir) / "piv").string();
  std::filesystem::create_directories(piv, ec);
  if (ec) return refuse(piv, "cannot create: " + ec.message());
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.txt", k);
    dem_tools::AtomicFile f((std::filesystem::path(piv) / name).string());
    f << "s [mm]\tz [mm]\tu [m/s]\tv [m/s]\tvalid\n";
    for (const Seen& o : r.frames[k].seen)
      f << fmt(1e3 * o.s) << "\t" << fmt(1e3 * o.z) << "\t" << fmt(o.u_theta) << "\t" << fmt(o.u_z) << "\t1\n";
    if (auto s = f.commit(); !s.ok()) return s;
  }
  return dem::Status::success();
}

}  // namespace diagnose
