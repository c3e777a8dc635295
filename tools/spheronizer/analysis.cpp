#include "analysis.hpp"

#include "atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <istream>
#include <ostream>

namespace spheronizer {

PoloidalGrid::PoloidalGrid(double c, double r, double z)
    : cell(c), r_max(r), z_max(z), nr(static_cast<int>(std::ceil(r / c))), nz(static_cast<int>(std::ceil(z / c))) {}

int PoloidalGrid::index(double r, double z) const {
  if (!(r >= 0.0 && z >= 0.0)) return -1;
  const int ir = static_cast<int>(r / cell), iz = static_cast<int>(z / cell);
  if (ir >= nr || iz >= nz) return -1;
  return iz * nr + ir;
}

double PoloidalGrid::annulus_area(int ir) const {
  const double r0 = ir * cell, r1 = (ir + 1) * cell;
  return M_PI * (r1 * r1 - r0 * r0);
}

double PoloidalGrid::ring_volume(int ir) const { return annulus_area(ir) * cell; }

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = v.size();
  if (v.empty()) return m;
  double s = 0;
  for (double x : v) s += x;
  m.mean = s / static_cast<double>(v.size());
  double q = 0;
  for (double x : v) q += (x - m.mean) * (x - m.mean);
  m.std = v.size() > 1 ? std::sqrt(q / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

PoloidalFields::PoloidalFields(const PoloidalGrid& g)
    : g_(g),
      count_(static_cast<std::size_t>(g.nr) * g.nz, 0),
      sum_vr_(count_.size(), 0.0),
      sum_vz_(count_.size(), 0.0),
      sum_vt_(count_.size(), 0.0) {}

void PoloidalFields::add(double r, double z, double vr, double vz, double vt) {
  const double sp = std::sqrt(vr * vr + vz * vz);
  sp_sum_ += sp;
  sp_sum2_ += sp * sp;
  vt_sum_ += vt;
  vt_sum2_ += vt * vt;
  ++total_;
  const int c = g_.index(r, z);
  if (c < 0) return;
  ++count_[c];
  sum_vr_[c] += vr;
  sum_vz_[c] += vz;
  sum_vt_[c] += vt;
}

double PoloidalFields::mean_vr(int c) const { return count_[c] ? sum_vr_[c] / static_cast<double>(count_[c]) : 0.0; }
double PoloidalFields::mean_vz(int c) const { return count_[c] ? sum_vz_[c] / static_cast<double>(count_[c]) : 0.0; }
double PoloidalFields::mean_vtheta(int c) const {
  return count_[c] ? sum_vt_[c] / static_cast<double>(count_[c]) : 0.0;
}
double PoloidalFields::residence(int c) const {
  return total_ ? static_cast<double>(count_[c]) / (static_cast<double>(total_) * g_.ring_volume(c % g_.nr)) : 0.0;
}

namespace {
MeanStd from_sums(double s, double s2, std::uint64_t n) {
  MeanStd m;
  m.n = n;
  if (n == 0) return m;
  m.mean = s / static_cast<double>(n);
  const double var = n > 1 ? (s2 - static_cast<double>(n) * m.mean * m.mean) / static_cast<double>(n - 1) : 0.0;
  m.std = var > 0 ? std::sqrt(var) : 0.0;
  return m;
}
}  // namespace

MeanStd PoloidalFields::poloidal_speed() const { return from_sums(sp_sum_, sp_sum2_, total_); }
MeanStd PoloidalFields::toroidal_speed() const { return from_sums(vt_sum_, vt_sum2_, total_); }

namespace {
template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::istream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
  return static_cast<bool>(i);
}
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
bool get_vec(std::istream& i, std::vector<T>& v, std::uint64_t expected = ~std::uint64_t{0}) {
  std::uint64_t n = 0;
  if (!get(i, n) || (expected != ~std::uint64_t{0} && n != expected) || n > (std::uint64_t{1} << 34)) return false;
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  return static_cast<bool>(i);
}
}  // namespace

void RunningMoments::add(double x) {
  ++n_;
  const double t = sum_ + x;  // Neumaier: the low part lost in sum_ + x goes to comp_
  comp_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
  sum_ = t;
  const double d = x - mean_;  // Welford
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
  min_ = x < min_ ? x : min_;
  max_ = x > max_ ? x : max_;
}

MeanStd RunningMoments::result() const {
  MeanStd m;
  m.n = n_;
  if (n_ == 0) return m;
  m.mean = (sum_ + comp_) / static_cast<double>(n_);
  m.std = n_ > 1 && m2_ > 0 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : 0.0;
  return m;
}

void RunningMoments::write(std::ostream& o) const {
  put(o, n_);
  for (double x : {sum_, comp_, mean_, m2_, min_, max_}) put(o, x);
}

bool RunningMoments::read(std::istream& i) {
  return get(i, n_) && get(i, sum_) && get(i, comp_) && get(i, mean_) && get(i, m2_) && get(i, min_) && get(i, max_);
}

LogHistogram::LogHistogram(double lo, int decades, int per_decade)
    : lo_(lo),
      decades_(decades),
      per_decade_(per_decade),
      edges_(static_cast<std::size_t>(decades) * per_decade + 1),
      counts_(edges_.size() + 1, 0) {
  for (std::size_t k = 0; k < edges_.size(); ++k)
    edges_[k] = lo * std::pow(10.0, static_cast<double>(k) / static_cast<double>(per_decade));
}

void LogHistogram::add(double x) {
  // the first edge above x: 0 below the lowest edge, edges_.size() at or above the highest (and NaN)
  ++counts_[static_cast<std::size_t>(std::upper_bound(edges_.begin(), edges_.end(), x) - edges_.begin())];
}

void LogHistogram::write(std::ostream& o) const { put_vec(o, counts_); }
bool LogHistogram::read(std::istream& i) { return get_vec(i, counts_, counts_.size()); }

namespace {
constexpr CollisionQuantityInfo kQuantities[kCollisionQuantities] = {{"max_normal_force", "N", 1e-6, 9, 10},
                                                                     {"duration", "s", 1e-7, 9, 10},
                                                                     {"impact_speed", "m/s", 1e-6, 8, 10},
                                                                     {"dissipated_energy", "J", 1e-16, 16, 10},
                                                                     {"mean_normal_force", "N", 1e-6, 9, 10}};
constexpr char kCollisionMagic[8] = {'S', 'P', 'H', 'C', 'S', 'T', '0', '2'};
}  // namespace

const CollisionQuantityInfo& info(CollisionQuantity q) { return kQuantities[static_cast<int>(q)]; }

const char* name(CollisionClass c) {
  static const char* const names[4] = {"particle", "plate", "wall", "lid"};
  return names[static_cast<int>(c)];
}

CollisionStatistics::CollisionStatistics(const PoloidalGrid& g, double wall_radius, double breakage)
    : g_(g),
      wall_radius_(wall_radius),
      breakage_(breakage),
      cell_n_(static_cast<std::size_t>(g.nr) * g.nz, 0),
      plate_n_(g.nr, 0),
      wall_n_(g.nz, 0),
      cell_f_(cell_n_.size(), 0.0),
      plate_f_(g.nr, 0.0),
      wall_f_(g.nz, 0.0) {
  for (auto& h : hist_)
    for (const CollisionQuantityInfo& q : kQuantities) h.emplace_back(q.lo, q.decades, q.per_decade);
}

void CollisionStatistics::add(CollisionClass c, double r, double z, double f, double duration, double impact,
                              double dissipated, double mean_force) {
  const int k = static_cast<int>(c);
  ++n_[k];
  above_[k] += f > breakage_ ? 1 : 0;
  const double values[kCollisionQuantities] = {f, duration, impact, dissipated, mean_force};
  for (int q = 0; q < kCollisionQuantities; ++q) {
    moments_[k][q].add(values[q]);
    hist_[k][q].add(values[q]);
  }
  switch (c) {
    case CollisionClass::particle: {
      const int cell = g_.index(r, z);
      if (cell >= 0) ++cell_n_[cell], cell_f_[cell] += f;
      break;
    }
    case CollisionClass::plate: {
      const int ir = static_cast<int>(r / g_.cell);
      if (ir >= 0 && ir < g_.nr) ++plate_n_[ir], plate_f_[ir] += f;
      break;
    }
    case CollisionClass::wall: {
      const int iz = static_cast<int>(z / g_.cell);
      if (z >= 0 && iz < g_.nz) ++wall_n_[iz], wall_f_[iz] += f;
      break;
    }
    case CollisionClass::lid:
      break;
  }
}

double CollisionStatistics::particle_rate(int cell, double dt, std::uint64_t np) const {
  return 2.0 * static_cast<double>(cell_n_[cell]) / (g_.ring_volume(cell % g_.nr) * dt * static_cast<double>(np));
}
double CollisionStatistics::plate_rate(int ir, double dt, std::uint64_t np) const {
  return static_cast<double>(plate_n_[ir]) / (g_.annulus_area(ir) * dt * static_cast<double>(np));
}
double CollisionStatistics::wall_rate_as_printed(int iz, double dt, std::uint64_t np) const {
  return static_cast<double>(wall_n_[iz]) / (g_.cell * wall_radius_ * dt * static_cast<double>(np));
}
double CollisionStatistics::wall_rate(int iz, double dt, std::uint64_t np) const {
  return wall_rate_as_printed(iz, dt, np) / (2.0 * M_PI);
}
double CollisionStatistics::mean_particle_force(int c) const {
  return cell_n_[c] ? cell_f_[c] / static_cast<double>(cell_n_[c]) : 0.0;
}
double CollisionStatistics::mean_plate_force(int i) const {
  return plate_n_[i] ? plate_f_[i] / static_cast<double>(plate_n_[i]) : 0.0;
}
double CollisionStatistics::mean_wall_force(int i) const {
  return wall_n_[i] ? wall_f_[i] / static_cast<double>(wall_n_[i]) : 0.0;
}
double CollisionStatistics::fraction_above_breakage(CollisionClass c) const {
  const int k = static_cast<int>(c);
  return n_[k] ? static_cast<double>(above_[k]) / static_cast<double>(n_[k]) : 0.0;
}

void CollisionStatistics::write_distributions(std::ostream& o) const {
  using dem_tools::shortest_decimal;
  o << "class,quantity,unit,bin,bin_low,bin_high,count,fraction\n";
  for (int k = 0; k < 4; ++k)
    for (int q = 0; q < kCollisionQuantities; ++q) {
      const LogHistogram& h = hist_[k][q];
      const RunningMoments& m = moments_[k][q];
      const double n = static_cast<double>(n_[k]);
      const std::string prefix = std::string(name(static_cast<CollisionClass>(k))) + "," + kQuantities[q].name + "," +
                                 kQuantities[q].unit + ",";
      auto row = [&](const std::string& bin, double a, double b, std::uint64_t count) {
        o << prefix << bin << "," << shortest_decimal(a) << "," << shortest_decimal(b) << "," << count << ","
          << shortest_decimal(n > 0 ? static_cast<double>(count) / n : 0.0) << "\n";
      };
      const double lo = h.edge(0), hi = h.edge(h.bins());
      row("below", h.below() ? m.min() : lo, lo, h.below());
      for (int b = 0; b < h.bins(); ++b) row(std::to_string(b), h.edge(b), h.edge(b + 1), h.count(b));
      row("above", hi, h.above() && m.max() >= hi ? m.max() : hi, h.above());
    }
}

TableBins table_bins(const PoloidalFields& f, double pellet_radius, double wall_radius, double fraction) {
  const PoloidalGrid& g = f.grid();
  TableBins b;
  b.sample_fraction = fraction;
  std::vector<int> order(static_cast<std::size_t>(g.nr) * g.nz);
  std::uint64_t total = 0;
  for (int k = 0; k < g.nr * g.nz; ++k) order[k] = k, total += f.samples(k);
  if (total == 0) return b;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return f.samples(x) > f.samples(y); });
  const double wanted = fraction * static_cast<double>(total);
  std::uint64_t held = 0;
  for (int k : order) {
    if (static_cast<double>(held) >= wanted || f.samples(k) == 0) break;
    b.cells.push_back(k);
    held += f.samples(k);
  }
  std::sort(b.cells.begin(), b.cells.end());
  std::vector<char> annulus(g.nr, 0), band(g.nz, 0);
  // in cell units, a cell edge on a limit (a 1 mm grid, r_p = 2 mm) on the outer side of it
  const double plate_layer = 2.0 * pellet_radius / g.cell - 1e-9;
  const double wall_layer = (wall_radius - 2.0 * pellet_radius) / g.cell + 1e-9;
  for (int k : b.cells) {
    const int ir = k % g.nr, iz = k / g.nr;
    if (iz < plate_layer) annulus[ir] = 1;  // the cell reaches below 2 r_p
    if (ir + 1 > wall_layer) band[iz] = 1;  // and beyond r_a - 2 r_p
  }
  for (int ir = 0; ir < g.nr; ++ir)
    if (annulus[ir]) b.annuli.push_back(ir);
  for (int iz = 0; iz < g.nz; ++iz)
    if (band[iz]) b.bands.push_back(iz);
  return b;
}

namespace {
/// Where the cumulative count of `n` (bins of width `cell`, walked from bin 0) reaches `q` of its
/// total, samples spread evenly within a bin: the distance from the start of bin 0 [m]; 0 if empty.
double quantile_along(const std::vector<double>& n, double cell, double q) {
  double total = 0;
  for (double x : n) total += x;
  if (total <= 0) return 0.0;
  const double wanted = q * total;
  double held = 0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (held + n[k] >= wanted && n[k] > 0) return (static_cast<double>(k) + (wanted - held) / n[k]) * cell;
    held += n[k];
  }
  return static_cast<double>(n.size()) * cell;
}
}  // namespace

TorusShape torus_shape(const PoloidalFields& f, const TableBins& bins, double pellet_radius, double wall_radius,
                       double q) {
  const PoloidalGrid& g = f.grid();
  const double plate_layer = 2.0 * pellet_radius / g.cell - 1e-9;
  const double wall_layer = (wall_radius - 2.0 * pellet_radius) / g.cell + 1e-9;
  std::vector<double> up(g.nz, 0.0), in(g.nr, 0.0);  // wall layer by height; plate layer from the wall inwards
  for (int iz = 0; iz < g.nz; ++iz)
    for (int ir = 0; ir < g.nr; ++ir) {
      const auto n = static_cast<double>(f.samples(iz * g.nr + ir));
      if (ir + 1 > wall_layer) up[iz] += n;
      if (iz < plate_layer) in[g.nr - 1 - ir] += n;
    }
  TorusShape s;
  s.height_at_wall = quantile_along(up, g.cell, q);
  // the walk inwards starts at the grid's outer edge r_max (= r_a for the vessel's grid)
  s.width_at_plate = quantile_along(in, g.cell, q) - (g.nr * g.cell - wall_radius);
  s.area = static_cast<double>(bins.cells.size()) * g.cell * g.cell;
  return s;
}

std::map<std::string, std::vector<double>> table_rates(const CollisionStatistics& c, double window, std::uint64_t np,
                                                       const TableBins& b) {
  std::map<std::string, std::vector<double>> r;
  for (int k : b.cells) r["Ncp"].push_back(c.particle_rate(k, window, np) * 1e-9 / 1e-4);
  for (int ir : b.annuli) r["Ncf"].push_back(c.plate_rate(ir, window, np) * 1e-6 / 1e-4);
  for (int iz : b.bands) r["Ncw"].push_back(c.wall_rate(iz, window, np) * 1e-6 / 1e-4);
  return r;
}

std::map<std::string, double> table_means(const PoloidalFields& f, const CollisionStatistics& c, double window,
                                          std::uint64_t np, const TableBins& bins) {
  auto rates = table_rates(c, window, np, bins);
  const double ncw = mean_std(rates["Ncw"]).mean;
  return {{"v_poloidal", f.poloidal_speed().mean},
          {"v_toroidal", f.toroidal_speed().mean},
          {"Ncp", mean_std(rates["Ncp"]).mean},
          {"Ncf", mean_std(rates["Ncf"]).mean},
          {"Ncw", ncw},
          {"Ncw_eq7_as_printed", 2.0 * M_PI * ncw},
          {"Fcp", c.force(CollisionClass::particle).mean},
          {"Fcf", c.force(CollisionClass::plate).mean},
          {"Fcw", c.force(CollisionClass::wall).mean}};
}

void PoloidalFields::write(std::ostream& o) const {
  put_vec(o, count_);
  put_vec(o, sum_vr_);
  put_vec(o, sum_vz_);
  put_vec(o, sum_vt_);
  for (double x : {sp_sum_, sp_sum2_, vt_sum_, vt_sum2_}) put(o, x);
  put(o, total_);
}

bool PoloidalFields::read(std::istream& i) {
  const std::uint64_t n = count_.size();
  return get_vec(i, count_, n) && get_vec(i, sum_vr_, n) && get_vec(i, sum_vz_, n) && get_vec(i, sum_vt_, n) &&
         get(i, sp_sum_) && get(i, sp_sum2_) && get(i, vt_sum_) && get(i, vt_sum2_) && get(i, total_);
}

void CollisionStatistics::write(std::ostream& o) const {
  o.write(kCollisionMagic, 8);
  put(o, static_cast<std::int64_t>(g_.nr));
  put(o, static_cast<std::int64_t>(g_.nz));
  for (double x : {g_.cell, g_.r_max, g_.z_max, wall_radius_, breakage_}) put(o, x);
  put(o, static_cast<std::int64_t>(kCollisionQuantities));
  for (const CollisionQuantityInfo& q : kQuantities) {
    put(o, q.lo);
    put(o, static_cast<std::int64_t>(q.decades));
    put(o, static_cast<std::int64_t>(q.per_decade));
  }
  for (std::uint64_t x : n_) put(o, x);
  for (std::uint64_t x : above_) put(o, x);
  put_vec(o, cell_n_);
  put_vec(o, plate_n_);
  put_vec(o, wall_n_);
  put_vec(o, cell_f_);
  put_vec(o, plate_f_);
  put_vec(o, wall_f_);
  for (int k = 0; k < 4; ++k)
    for (int q = 0; q < kCollisionQuantities; ++q) {
      moments_[k][q].write(o);
      hist_[k][q].write(o);
    }
}

bool CollisionStatistics::read(std::istream& i) {
  char magic[8];
  if (!i.read(magic, 8) || std::memcmp(magic, kCollisionMagic, 8) != 0) return false;
  auto same_int = [&](std::int64_t expected) {
    std::int64_t v = 0;
    return get(i, v) && v == expected;
  };
  auto same_double = [&](double expected) {  // bit for bit: the same configuration gives the same bits
    double v = 0;
    return get(i, v) && std::memcmp(&v, &expected, sizeof v) == 0;
  };
  if (!same_int(g_.nr) || !same_int(g_.nz)) return false;
  for (double x : {g_.cell, g_.r_max, g_.z_max, wall_radius_, breakage_})
    if (!same_double(x)) return false;
  if (!same_int(kCollisionQuantities)) return false;
  for (const CollisionQuantityInfo& q : kQuantities)
    if (!same_double(q.lo) || !same_int(q.decades) || !same_int(q.per_decade)) return false;
  CollisionStatistics t(g_, wall_radius_, breakage_);  // read aside: a failed read changes nothing
  for (std::uint64_t& x : t.n_)
    if (!get(i, x)) return false;
  for (std::uint64_t& x : t.above_)
    if (!get(i, x)) return false;
  bool ok = get_vec(i, t.cell_n_, t.cell_n_.size()) && get_vec(i, t.plate_n_, t.plate_n_.size()) &&
            get_vec(i, t.wall_n_, t.wall_n_.size()) && get_vec(i, t.cell_f_, t.cell_f_.size()) &&
            get_vec(i, t.plate_f_, t.plate_f_.size()) && get_vec(i, t.wall_f_, t.wall_f_.size());
  for (int k = 0; k < 4 && ok; ++k)
    for (int q = 0; q < kCollisionQuantities && ok; ++q) ok = t.moments_[k][q].read(i) && t.hist_[k][q].read(i);
  if (!ok) return false;
  *this = std::move(t);
  return true;
}

}  // namespace spheronizer
