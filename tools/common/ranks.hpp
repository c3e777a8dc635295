// The MPI ranks a tool runs among (issue 18, part 6): `mpirun -np N spheronizer diagnose|sweep ...`
// spreads their independent simulations over N processes, each with its own TBB threads. Built
// with Debian's Open MPI when CMake finds it; MPI is started only when the process was launched by
// mpirun (so a plain run never touches it). Waiting ranks poll with sleeps instead of spinning, so
// a rank that waits leaves its core to the ranks that work.
#pragma once
#include <string>

namespace dem_tools {

class Ranks {
 public:
  /// The process's ranks, started on first use (MPI_Init under mpirun, else one rank alone).
  static Ranks& world();
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  /// Every rank gets rank `from`'s `bytes` (the others' content is replaced).
  void broadcast(std::string& bytes, int from);
  /// True on every rank if `ok` is true on every rank.
  bool all(bool ok);
  /// A message if this process was launched as one of several ranks but cannot be one (built
  /// without MPI), else "".
  static std::string launch_problem();
  /// Ends every rank (a rank that failed while the others wait in a collective), with `code`.
  [[noreturn]] void abort_all(int code);
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

 private:
  Ranks();
  int rank_ = 0, size_ = 1;
  bool started_ = false;
};

/// "rank K of N: " on a rank other than the root, "" on the root or alone (for progress lines).
std::string rank_prefix();

}  // namespace dem_tools
