#include "ranks.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <thread>

#ifdef DEM_HAVE_MPI
#include <mpi.h>
#endif

namespace dem_tools {
namespace {

/// The rank count mpirun (Open MPI, or a PMI launcher) gave this process; 0 if not launched so.
int launched_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 0;
}

#ifdef DEM_HAVE_MPI
/// Waits for a non-blocking operation with short sleeps (Open MPI's blocking calls spin a core).
void wait(MPI_Request& r) {
  for (int done = 0;;) {
    MPI_Test(&r, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
#endif

}  // namespace

Ranks::Ranks() {
#ifdef DEM_HAVE_MPI
  if (launched_size() > 0) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    started_ = true;
  }
#endif
}

Ranks::~Ranks() {
#ifdef DEM_HAVE_MPI
  if (started_) MPI_Finalize();
#endif
}

Ranks& Ranks::world() {
  static Ranks r;
  return r;
}

std::string Ranks::launch_problem() {
#ifdef DEM_HAVE_MPI
  return "";
#else
  if (launched_size() > 1)
    return "launched as one of " + std::to_string(launched_size()) +
           " MPI ranks, but this build has no MPI (install libopenmpi-dev and rebuild, or run without mpirun)";
  return "";
#endif
}

void Ranks::broadcast(std::string& bytes, int from) {
#ifdef DEM_HAVE_MPI
  if (size_ == 1) return;
  std::uint64_t n = rank_ == from ? bytes.size() : 0;
  MPI_Request r;
  MPI_Ibcast(&n, 1, MPI_UINT64_T, from, MPI_COMM_WORLD, &r);
  wait(r);
  if (rank_ != from) bytes.assign(n, '\0');
  for (std::uint64_t done = 0; done < n;) {  // in pieces below 2^31 bytes (MPI's int count)
    const int piece = static_cast<int>(std::min<std::uint64_t>(n - done, 1u << 30));
    MPI_Ibcast(bytes.data() + done, piece, MPI_CHAR, from, MPI_COMM_WORLD, &r);
    wait(r);
    done += static_cast<std::uint64_t>(piece);
  }
#else
  (void)bytes;
  (void)from;
#endif
}

bool Ranks::all(bool ok) {
#ifdef DEM_HAVE_MPI
  if (size_ == 1) return ok;
  int mine = ok ? 1 : 0, every = 0;
  MPI_Request r;
  MPI_Iallreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &r);
  wait(r);
  return every == 1;
#else
  return ok;
#endif
}

void Ranks::abort_all(int code) {
#ifdef DEM_HAVE_MPI
  if (started_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

std::string rank_prefix() {
  const Ranks& r = Ranks::world();
  return r.size() > 1 && !r.root() ? "rank " + std::to_string(r.rank()) + " of " + std::to_string(r.size()) + ": "
                                   : std::string();
}

}  // namespace dem_tools
