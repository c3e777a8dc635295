// Steady-state analysis in the poloidal cut (r-z plane): fields per cell and collision
// statistics per class (seed eq. 5-7). Fed with particle samples and contact end events; knows
// nothing of the engine's internals.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <limits>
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
/// Two passes over the values: the mean, then the sample standard deviation (n - 1).
MeanStd mean_std(const std::vector<double>& values);

/// Count, mean, sample standard deviation and extremes of a stream of values, without keeping
/// them: the sum compensated (Neumaier) for the mean, Welford's update for the sum of squared
/// deviations. The same values in the same order give the same bits, so a run continued from a
/// restart agrees with the uninterrupted one.
class RunningMoments {
 public:
  void add(double x);
  [[nodiscard]] MeanStd result() const;
  [[nodiscard]] std::uint64_t n() const { return n_; }
  [[nodiscard]] double min() const { return min_; }  ///< +inf if empty
  [[nodiscard]] double max() const { return max_; }  ///< -inf if empty
  void write(std::ostream& out) const;
  bool read(std::istream& in);

 private:
  std::uint64_t n_ = 0;
  double sum_ = 0, comp_ = 0, mean_ = 0, m2_ = 0;
  double min_ = std::numeric_limits<double>::infinity(), max_ = -std::numeric_limits<double>::infinity();
};

/// Counts in log-spaced bins: bin k holds edge(k) <= x < edge(k + 1), edge(k) = lo 10^(k / per_decade),
/// k = 0 .. bins() - 1, bins() = decades x per_decade; below() counts x < lo (zero and negative
/// values included), above() counts x >= edge(bins()) and NaN.
class LogHistogram {
 public:
  LogHistogram(double lo, int decades, int per_decade);
  void add(double x);
  [[nodiscard]] int bins() const { return static_cast<int>(edges_.size()) - 1; }
  [[nodiscard]] double edge(int k) const { return edges_[k]; }
  [[nodiscard]] std::uint64_t count(int k) const { return counts_[k + 1]; }
  [[nodiscard]] std::uint64_t below() const { return counts_.front(); }
  [[nodiscard]] std::uint64_t above() const { return counts_.back(); }
  [[nodiscard]] double lo() const { return lo_; }
  [[nodiscard]] int decades() const { return decades_; }
  [[nodiscard]] int per_decade() const { return per_decade_; }
  void write(std::ostream& out) const;  ///< the counts only; the bins are the reader's own
  bool read(std::istream& in);

 private:
  double lo_;
  int decades_, per_decade_;
  std::vector<double> edges_;          // bins() + 1 edges
  std::vector<std::uint64_t> counts_;  // below, bins() bins, above
};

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

/// What CollisionStatistics keeps per collision class, each as moments and a log histogram.
enum class CollisionQuantity { max_force = 0, duration = 1, impact_speed = 2, dissipated = 3, mean_force = 4 };
constexpr int kCollisionQuantities = 5;
/// Name, unit and bins of each quantity's histogram (10 bins per decade):
///   max_force      "max_normal_force"  N    1e-6 .. 1e3
///   duration       "duration"          s    1e-7 .. 1e2
///   impact_speed   "impact_speed"      m/s  1e-6 .. 1e2
///   dissipated     "dissipated_energy" J    1e-16 .. 1
///   mean_force     "mean_normal_force" N    1e-6 .. 1e3
struct CollisionQuantityInfo {
  const char* name;
  const char* unit;
  double lo;
  int decades, per_decade;
};
const CollisionQuantityInfo& info(CollisionQuantity q);
const char* name(CollisionClass c);

/// Collisions (whole contact lifetimes) binned where their normal force peaked: particle
/// collisions per poloidal cell, plate and lid collisions per annulus, wall collisions per band.
/// Per class, every quantity is kept as streaming moments and a histogram, and the collisions above
/// the breakage force are counted as they come: the size in memory and in write() is set by the
/// grid alone, not by the number of collisions or the length of the window.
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
  /// eq. 7 as printed: N / ((z_i - z_{i-1}) r_a dt N_p) per wall band [1/(s m^2)]: per area per
  /// radian of the wall, 2 pi times the rate per area.
  [[nodiscard]] double wall_rate_as_printed(int iz, double window_s, std::uint64_t particles) const;
  /// eq. 7 per true area, as the seed's words ("per area of the wall") and eq. 5 and 6 read:
  /// N / ((z_i - z_{i-1}) 2 pi r_a dt N_p) per wall band [1/(s m^2)].
  [[nodiscard]] double wall_rate(int iz, double window_s, std::uint64_t particles) const;
  [[nodiscard]] std::uint64_t count(CollisionClass c) const { return n_[static_cast<int>(c)]; }
  [[nodiscard]] std::uint64_t particle_count(int cell) const { return cell_n_[cell]; }
  [[nodiscard]] std::uint64_t plate_count(int ir) const { return plate_n_[ir]; }
  [[nodiscard]] std::uint64_t wall_count(int iz) const { return wall_n_[iz]; }
  [[nodiscard]] double mean_particle_force(int cell) const;
  [[nodiscard]] double mean_plate_force(int ir) const;
  [[nodiscard]] double mean_wall_force(int iz) const;
  /// Per class, over the collisions: the maximum normal force [N] (Tables 3-4 F_c), time with a
  /// non-zero normal force [s], normal impact speed [m/s], energy the contact took out [J], mean
  /// normal force over that time [N].
  [[nodiscard]] MeanStd force(CollisionClass c) const { return moments(c, CollisionQuantity::max_force).result(); }
  [[nodiscard]] MeanStd duration(CollisionClass c) const { return moments(c, CollisionQuantity::duration).result(); }
  [[nodiscard]] MeanStd impact_speed(CollisionClass c) const {
    return moments(c, CollisionQuantity::impact_speed).result();
  }
  [[nodiscard]] MeanStd dissipated(CollisionClass c) const {
    return moments(c, CollisionQuantity::dissipated).result();
  }
  [[nodiscard]] MeanStd mean_force(CollisionClass c) const {
    return moments(c, CollisionQuantity::mean_force).result();
  }
  [[nodiscard]] const RunningMoments& moments(CollisionClass c, CollisionQuantity q) const {
    return moments_[static_cast<int>(c)][static_cast<int>(q)];
  }
  [[nodiscard]] const LogHistogram& histogram(CollisionClass c, CollisionQuantity q) const {
    return hist_[static_cast<int>(c)][static_cast<int>(q)];
  }
  /// Collisions whose maximum normal force exceeded the breakage force (strictly), and their fraction.
  [[nodiscard]] std::uint64_t above_breakage(CollisionClass c) const { return above_[static_cast<int>(c)]; }
  [[nodiscard]] double fraction_above_breakage(CollisionClass c) const;
  [[nodiscard]] double breakage_force() const { return breakage_; }
  /// The histograms as CSV (header row, then one row per bin): class, quantity, unit, bin ("below",
  /// 0, 1, ..., "above"), bin_low, bin_high, count, fraction (of the class's collisions). The
  /// "below" row spans [smallest value seen, lowest edge), the "above" row [highest edge, largest
  /// value seen] (the edge itself where the row is empty).
  void write_distributions(std::ostream& out) const;
  /// Binary, with a header of the grid, wall radius, breakage force and bins: read() returns false
  /// (and leaves the statistics as they were) on a stream of another format, grid or setup, or a
  /// truncated one.
  void write(std::ostream& out) const;
  bool read(std::istream& in);

 private:
  PoloidalGrid g_;
  double wall_radius_, breakage_;
  std::uint64_t n_[4] = {0, 0, 0, 0};
  std::uint64_t above_[4] = {0, 0, 0, 0};
  std::vector<std::uint64_t> cell_n_, plate_n_, wall_n_;
  std::vector<double> cell_f_, plate_f_, wall_f_;
  RunningMoments moments_[4][kCollisionQuantities];
  std::vector<LogHistogram> hist_[4];  // per class, indexed by CollisionQuantity
};

/// The bins the Tables 3-4 collision rates are averaged over: fixed by the geometry and the
/// time-averaged flow (where the torus is), not by where collisions happened to land, so a longer
/// window reaches no further bins and moves no mean beyond its standard error.
///   cells  (eq. 5): the torus, the fewest poloidal cells that hold `sample_fraction` of the
///          particle-centre samples (most visited first, ties by cell index);
///   annuli (eq. 6): the plate annuli under the torus, those with a torus cell in the first pellet
///          diameter above the plate (0 <= z < 2 r_p, z = 0 at the stud tops);
///   bands  (eq. 7): the wall bands beside the torus, those with a torus cell within a pellet
///          diameter of the wall (r > r_a - 2 r_p).
/// Each list ascending.
struct TableBins {
  std::vector<int> cells, annuli, bands;
  double sample_fraction = 0;
};
/// The seed's torus: 99 % of the samples (the rest are pellets thrown clear of it).
constexpr double kTorusSampleFraction = 0.99;
TableBins table_bins(const PoloidalFields& f, double pellet_radius, double wall_radius,
                     double sample_fraction = kTorusSampleFraction);

/// The torus's shape in the poloidal cut from the pellet-centre samples, in the seed's words for
/// Tables 3-4 ("the axial expansion of the torus near the wall", "the radial expansion near the
/// plate", "slimmer and higher", "wider"); samples spread evenly over their cell:
///   height_at_wall: the height below which `quantile` of the samples in the wall layer (cells
///                   reaching beyond r_a - 2 r_p, the bands' rule) lie [m above the stud tops]
///   width_at_plate: r_a minus the radius beyond which `quantile` of the samples in the plate
///                   layer (cells reaching below 2 r_p, the annuli's rule) lie [m]
///   area:           the torus cells' poloidal cross-section [m^2] (its volume / 2 pi r)
struct TorusShape {
  double height_at_wall = 0, width_at_plate = 0, area = 0;
};
TorusShape torus_shape(const PoloidalFields& f, const TableBins& bins, double pellet_radius, double wall_radius,
                       double quantile = 0.95);

/// The Tables 3-4 means of one set of statistics gathered over `window_s` with `particles`
/// pellets: v_poloidal, v_toroidal [m/s] over all samples; Ncp [1e-4 /(s mm^3)], Ncf, Ncw (eq. 7
/// per true area) [1e-4 /(s mm^2)], each the mean over `bins` (every bin counts, with or without
/// collisions), and Ncw_eq7_as_printed (2 pi Ncw); Fcp, Fcf, Fcw [N], the mean over collisions.
/// The same conventions as summary.json.
std::map<std::string, double> table_means(const PoloidalFields& f, const CollisionStatistics& c, double window_s,
                                          std::uint64_t particles, const TableBins& bins);
/// The rates of `bins` as the means run over them, in the tables' units: "Ncp" per torus cell,
/// "Ncf" per annulus, "Ncw" per band (per true area).
std::map<std::string, std::vector<double>> table_rates(const CollisionStatistics& c, double window_s,
                                                       std::uint64_t particles, const TableBins& bins);

}  // namespace spheronizer
