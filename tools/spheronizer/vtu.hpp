// Particle snapshots for ParaView: VTK XML UnstructuredGrid (.vtu, one vertex cell per particle,
// point data id, radius [m], velocity [m/s], angular velocity [rad/s]) and a .pvd time series.
// Written by hand: Debian's VTK development package conflicts with ParaView.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <dem/dem.hpp>

namespace spheronizer {

dem::Status write_vtu(const std::string& path, const dem::ParticleView& p);

class PvdSeries {
 public:
  explicit PvdSeries(std::string path) : path_(std::move(path)) {}
  /// Records a snapshot file (relative to the .pvd's folder) at `time` [s] and rewrites the .pvd.
  dem::Status add(double time, const std::string& file);
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }
  void restore(std::vector<std::pair<double, std::string>> e) { entries_ = std::move(e); }

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace spheronizer
