#include "restart_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"
#include "config.hpp"

namespace spheronizer {

namespace {
constexpr char kMagic[8] = {'S', 'P', 'H', 'R', 'S', 'T', '0', '2'};
constexpr char kMagicV1[8] = {'S', 'P', 'H', 'R', 'S', 'T', '0', '1'};

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t layout;
  std::uint64_t digest;
  std::uint64_t config_bytes;
  std::uint64_t payload_bytes;
  std::uint64_t checksum;  ///< over the configuration text and the payload
};
static_assert(sizeof(Header) == 56);

dem::Status bad(const std::string& name, const std::string& why) {
  return dem::Status::error(dem::StatusCode::invalid_parameter, "restart '" + name + "': " + why);
}
}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t dynamics_digest(const Config& c) {
  const auto& free = keys_free_on_continuation();
  std::istringstream text(to_toml(c, false));
  std::string section, kept;
  for (std::string line; std::getline(text, line);) {
    if (!line.empty() && line[0] == '[') section = line.substr(1, line.find(']') - 1);
    const std::string key = section + "." + line.substr(0, line.find(" = "));
    if (std::find(free.begin(), free.end(), key) == free.end()) kept += line + "\n";
  }
  return fnv1a64(kept);
}

dem::Status write_restart_file(const std::string& path, const Config& c, std::string_view layout,
                               std::string_view payload) {
  const std::string config = to_toml(c, false);
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kRestartFormatVersion;
  h.layout = fnv1a64(layout);
  h.digest = dynamics_digest(c);
  h.config_bytes = config.size();
  h.payload_bytes = payload.size();
  h.checksum = fnv1a64(payload, fnv1a64(config));
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  bytes.reserve(sizeof h + config.size() + payload.size());
  bytes += config;
  bytes += payload;
  return dem_tools::write_file_atomically(path, bytes);
}

dem::Result<RestartContents> parse_restart_file(std::string_view bytes, const std::string& name,
                                                std::string_view layout) {
  Header h{};
  if (bytes.size() >= sizeof kMagicV1 && std::memcmp(bytes.data(), kMagicV1, sizeof kMagicV1) == 0)
    return bad(name, "written by an older version of this tool (restart format 1, this one reads " +
                         std::to_string(kRestartFormatVersion) + "); start the run anew");
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return bad(name, "not a spheronizer restart file (no SPHRST header)");
  if (bytes.size() < sizeof h)
    return bad(name, "truncated: " + std::to_string(bytes.size()) + " bytes, shorter than its header");
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.version != kRestartFormatVersion)
    return bad(name, "restart format " + std::to_string(h.version) + ", this tool reads " +
                         std::to_string(kRestartFormatVersion));
  if (h.layout != fnv1a64(layout))
    return bad(name, "holds another state layout than this build writes (a build of another version)");
  const std::uint64_t body = bytes.size() - sizeof h;
  if (h.config_bytes > body || h.payload_bytes != body - h.config_bytes)
    return bad(name, "truncated or padded: the header announces " + std::to_string(h.config_bytes + h.payload_bytes) +
                         " bytes after it, the file has " + std::to_string(body));
  RestartContents out;
  out.config_toml.assign(bytes.substr(sizeof h, h.config_bytes));
  out.payload.assign(bytes.substr(sizeof h + h.config_bytes));
  out.dynamics_digest = h.digest;
  if (fnv1a64(out.payload, fnv1a64(out.config_toml)) != h.checksum)
    return bad(name, "damaged: its checksum does not match its contents (the file changed after it was written)");
  return out;
}

dem::Result<RestartContents> read_restart_file(const std::string& path, std::string_view layout) {
  std::string bytes;
  if (const std::string why = dem_tools::read_whole_file(path, bytes); !why.empty()) return bad(path, why);
  return parse_restart_file(bytes, path, layout);
}

dem::Status check_continuation(const RestartContents& restart, const Config& now, const std::string& name) {
  if (dem::Status s = check_continuation(restart.config_toml, now, name); !s.ok()) return s;
  if (restart.dynamics_digest != dynamics_digest(now))  // the keys agree: only a change in how they print
    return bad(name, "the digest of its dynamics keys differs from this run's (written by another version?)");
  return dem::Status::success();
}

dem::Status check_continuation(const std::string& restart_config_toml, const Config& now, const std::string& name) {
  Config then;
  if (dem::Status s = apply_toml(then, restart_config_toml, name + " (its configuration)"); !s.ok()) return s;
  const std::vector<std::string> diff = differing_keys(then, now);
  if (diff.empty()) return dem::Status::success();
  std::string m = "was written with another configuration; a continuation must use the same one. Differing:";
  for (const std::string& d : diff) m += "\n  " + d;
  m += "\n(keys that may change on continuation:";
  for (const std::string& k : keys_free_on_continuation()) m += " " + k;
  return bad(name, m + ")");
}

}  // namespace spheronizer
