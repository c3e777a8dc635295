// Results that are never lost: a file is written whole to a temporary beside it, flushed to the
// disk (fsync) and renamed over the old one, so a reader sees the old file or the new one, never
// half of either. Every failure is an error naming the path and the OS reason.
#pragma once
#include <sstream>
#include <string>
#include <string_view>

#include <dem/status.hpp>

namespace dem_tools {

/// Writes `content` to `path` atomically (temporary `path.tmp.<pid>`, fsync, rename, fsync of
/// the folder). On failure the old file at `path` is left as it was and the temporary removed.
[[nodiscard]] dem::Status write_file_atomically(const std::string& path, std::string_view content);

/// A text or binary file assembled in memory and written atomically by commit().
class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)) {}
  std::ostream& stream() { return text_; }
  template <class T>
  AtomicFile& operator<<(const T& v) {
    text_ << v;
    return *this;
  }
  [[nodiscard]] dem::Status commit() const { return write_file_atomically(path_, text_.view()); }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ostringstream text_;
};

/// Reads the whole file at `path` into `bytes`. Returns "" on success, else why not, in words
/// for a message ("cannot open: No such file or directory", "is a folder, not a file", ...).
std::string read_whole_file(const std::string& path, std::string& bytes);

/// The shortest decimal that reads back to the same double (0.28, not 0.28000000000000003).
std::string shortest_decimal(double v);

}  // namespace dem_tools
