// Steady-state analysis in the poloidal cut (r-z plane): fields per cell and collision
// statistics per class (seed eq. 5-7). Fed with particle samples and contact end events; knows
// nothing of the engine's internals.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace spheronizer {

enum class CollisionClass { particle = 0, plate = 1, wall = 2, lid = 3 };

/// A regular grid over 0 <= r < r_max, 0 <= z < z_max with square cells.
struct PoloidalGrid {
  double cell, r_max, z_max;
  int nr, nz;
  PoloidalGrid(double cell, double r_max, double z_max);
  /// Cell index of (r, z), or -1 outside.
  [[nodiscard]] int index(double r, double z) const;
  /// Volume of the ring cell (ir, iz) [m^3]: pi (r_i^2 - r_{i-1}^2) dz.
  [[nodiscard]] double ring_volume(int ir) const;
  /// Area of the plate annulus ir [m^2].
  [[nodiscard]] double annulus_area(int ir) const;
};

struct MeanStd {
  double mean = 0, std = 0;
  std::uint64_t n = 0;
};
MeanStd mean_std(const std::vector<double>& values);

class PoloidalFields {
 public:
  explicit PoloidalFields(const PoloidalGrid& g);
  /// One particle centre sample at (r, z) with velocity components (v_r, v_z, v_theta).
  void add(double r, double z, double vr, double vz, double vtheta);
  [[nodiscard]] const PoloidalGrid& grid() const { return g_; }
  [[nodiscard]] std::uint64_t samples(int cell) const { return count_[cell]; }
  [[nodiscard]] double mean_vr(int cell) const;
  [[nodiscard]] double mean_vz(int cell) const;
  [[nodiscard]] double mean_vtheta(int cell) const;
  /// Residence probability density: samples / (all samples x ring-cell volume) [1/m^3]
  [[nodiscard]] double residence(int cell) const;
  /// Over all samples: poloidal speed sqrt(v_r^2 + v_z^2) and toroidal speed v_theta [m/s].
  [[nodiscard]] MeanStd poloidal_speed() const;
  [[nodiscard]] MeanStd toroidal_speed() const;
  void write(std::ostream& out) const;
  bool read(std::istream& in);  ///< false if truncated or of another grid

 private:
  PoloidalGrid g_;
  std::vector<std::uint64_t> count_;
  std::vector<double> sum_vr_, sum_vz_, sum_vt_;
  double sp_sum_ = 0, sp_sum2_ = 0, vt_sum_ = 0, vt_sum2_ = 0;
  std::uint64_t total_ = 0;
};

/// Collisions (whole contact lifetimes) binned where their normal force peaked: particle
/// collisions per poloidal cell, plate and lid collisions per annulus, wall collisions per band.
class CollisionStatistics {
 public:
  CollisionStatistics(const PoloidalGrid& g, double wall_radius, double breakage_force);
  /// duration_s: time with a non-zero normal force; mean_force: impulse / that time [N]
  void add(CollisionClass c, double r, double z, double max_force, double duration_s, double impact_speed,
           double dissipated, double mean_force);
  /// eq. 5: 2 N / (dz pi (r_i^2 - r_{i-1}^2) dt N_p) per cell [1/(s m^3)]
  [[nodiscard]] double particle_rate(int cell, double window_s, std::uint64_t particles) const;
  /// eq. 6: N / (pi (r_i^2 - r_{i-1}^2) dt N_p) per plate annulus [1/(s m^2)]
  [[nodiscard]] double plate_rate(int ir, double window_s, std::uint64_t particles) const;
  /// eq. 7 as printed: N / ((z_i - z_{i-1}) r_a dt N_p) per wall band [1/(s m^2)]; the true
  /// per-area rate divides by 2 pi in addition.
  [[nodiscard]] double wall_rate_as_printed(int iz, double window_s, std::uint64_t particles) const;
  [[nodiscard]] std::uint64_t count(CollisionClass c) const { return n_[static_cast<int>(c)]; }
  [[nodiscard]] std::uint64_t particle_count(int cell) const { return cell_n_[cell]; }
  [[nodiscard]] std::uint64_t plate_count(int ir) const { return plate_n_[ir]; }
  [[nodiscard]] std::uint64_t wall_count(int iz) const { return wall_n_[iz]; }
  [[nodiscard]] double mean_particle_force(int cell) const;
  [[nodiscard]] double mean_plate_force(int ir) const;
  [[nodiscard]] double mean_wall_force(int iz) const;
  [[nodiscard]] const std::vector<double>& forces(CollisionClass c) const { return forces_[static_cast<int>(c)]; }
  [[nodiscard]] double fraction_above_breakage(CollisionClass c) const;
  /// Per class, over the collisions: time with a non-zero normal force [s], normal impact speed
  /// [m/s], energy the contact took out [J], mean normal force over that time [N].
  [[nodiscard]] MeanStd duration(CollisionClass c) const { return mean_std(duration_[static_cast<int>(c)]); }
  [[nodiscard]] MeanStd impact_speed(CollisionClass c) const { return mean_std(impact_[static_cast<int>(c)]); }
  [[nodiscard]] MeanStd dissipated(CollisionClass c) const { return mean_std(dissipated_[static_cast<int>(c)]); }
  [[nodiscard]] MeanStd mean_force(CollisionClass c) const { return mean_std(mean_force_[static_cast<int>(c)]); }
  void write(std::ostream& out) const;
  bool read(std::istream& in);

 private:
  PoloidalGrid g_;
  double wall_radius_, breakage_;
  std::uint64_t n_[4] = {0, 0, 0, 0};
  std::vector<std::uint64_t> cell_n_, plate_n_, wall_n_;
  std::vector<double> cell_f_, plate_f_, wall_f_;
  std::vector<double> forces_[4], duration_[4], impact_[4], dissipated_[4], mean_force_[4];
};

/// The Tables 3-4 means of one set of statistics gathered over `window_s` with `particles`
/// pellets: v_poloidal, v_toroidal [m/s]; Ncp [1e-4 /(s mm^3)], Ncf, Ncw (eq. 7 as printed)
/// [1e-4 /(s mm^2)], each the mean over the bins with at least one collision; Fcp, Fcf, Fcw [N],
/// the mean over collisions. The same conventions as summary.json.
std::map<std::string, double> table_means(const PoloidalFields& f, const CollisionStatistics& c, double window_s,
                                          std::uint64_t particles);

}  // namespace spheronizer
