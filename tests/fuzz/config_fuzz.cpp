// The spheronizer configuration: TOML over the embedded defaults, then --set assignments.
// Input: TOML text (over the embedded REF case, as the tool reads it), optionally followed by a line "#--set" and one
// KEY=VALUE per line. Properties: no crash; a configuration that was accepted is written by to_toml as TOML that
// apply_toml accepts again (the documented round trip of config.toml).
#include <sstream>
#include <string>

#include "config.hpp"
#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string marker = "#--set\n";
  const std::size_t at = input.rfind(marker, 0) == 0 ? 0 : input.find("\n" + marker);
  const std::string toml = at == std::string::npos ? input : input.substr(0, at);
  static const spheronizer::Config ref = [] {  // as the tool: the embedded REF case first
    spheronizer::Config c;
    const dem::Status s = spheronizer::apply_toml(c, spheronizer::ref_toml(), "REF");
    DEM_FUZZ_CHECK(s.ok(), s.message);
    return c;
  }();
  spheronizer::Config c = ref;
  if (!spheronizer::apply_toml(c, toml, "fuzz.toml").ok()) return 0;
  if (at != std::string::npos) {
    std::istringstream sets(input.substr(at + (at == 0 ? marker.size() : marker.size() + 1)));
    for (std::string line; std::getline(sets, line);)
      if (!spheronizer::apply_set(c, line).ok()) return 0;
  }
  const std::string written = spheronizer::to_toml(c);
  spheronizer::Config again = ref;
  const dem::Status s = spheronizer::apply_toml(again, written, "written.toml");
  DEM_FUZZ_CHECK(s.ok(), s.message + "\n--- to_toml wrote:\n" + written);
  return 0;
}
