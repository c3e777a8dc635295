// The spheronizer's restart file: a checked envelope around the run's state. It carries a
// format version, the layout signature of what it holds, the resolved configuration (as TOML,
// so that a continuation with another one is refused naming the keys), a digest of the keys that
// determine the dynamics, and a checksum over everything after the header; it is written
// atomically, so the last good restart survives a crash or a full disk.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include <dem/status.hpp>

namespace spheronizer {

struct Config;

inline constexpr std::uint32_t kRestartFormatVersion = 2;

struct RestartContents {
  std::string config_toml;            ///< to_toml(config, false) of the run that wrote it
  std::string payload;                ///< the run's state (phase, statistics, the world's state)
  std::uint64_t dynamics_digest = 0;  ///< dynamics_digest() of the configuration that wrote it
};

/// FNV-1a, 64 bit, over bytes (a checksum against damage, not against an adversary).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 1469598103934665603ull);
/// The digest of the keys that determine the dynamics (every key but keys_free_on_continuation()).
std::uint64_t dynamics_digest(const Config& c);
/// `layout` names what the payload holds (sections and their versions); its hash is stored and
/// checked, so a file of another layout is refused before anything is parsed.
[[nodiscard]] dem::Status write_restart_file(const std::string& path, const Config& c, std::string_view layout,
                                             std::string_view payload);
/// Reads and checks a restart file: errors name the file and say what is wrong (missing, not a
/// restart file, of another format version or layout, truncated, damaged).
dem::Result<RestartContents> read_restart_file(const std::string& path, std::string_view layout);
/// The same from bytes in memory (`name` in messages).
dem::Result<RestartContents> parse_restart_file(std::string_view bytes, const std::string& name,
                                                std::string_view layout);
/// Checks that `now` may continue the run that wrote `restart`: an error lists every key that
/// differs, with both values, and the keys that may differ; then the dynamics digests must agree.
[[nodiscard]] dem::Status check_continuation(const RestartContents& restart, const Config& now,
                                             const std::string& name);
/// The key-by-key part alone, on a configuration as to_toml(c, false) wrote it.
[[nodiscard]] dem::Status check_continuation(const std::string& restart_config_toml, const Config& now,
                                             const std::string& name);

}  // namespace spheronizer
