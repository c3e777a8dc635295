#include "analysis.hpp"

#include <cmath>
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

CollisionStatistics::CollisionStatistics(const PoloidalGrid& g, double wall_radius, double breakage)
    : g_(g),
      wall_radius_(wall_radius),
      breakage_(breakage),
      cell_n_(static_cast<std::size_t>(g.nr) * g.nz, 0),
      plate_n_(g.nr, 0),
      wall_n_(g.nz, 0),
      cell_f_(cell_n_.size(), 0.0),
      plate_f_(g.nr, 0.0),
      wall_f_(g.nz, 0.0) {}

void CollisionStatistics::add(CollisionClass c, double r, double z, double f, double duration, double impact,
                              double dissipated, double mean_force) {
  const int k = static_cast<int>(c);
  ++n_[k];
  forces_[k].push_back(f);
  duration_[k].push_back(duration);
  impact_[k].push_back(impact);
  dissipated_[k].push_back(dissipated);
  mean_force_[k].push_back(mean_force);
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
  const auto& f = forces_[static_cast<int>(c)];
  if (f.empty()) return 0.0;
  std::uint64_t above = 0;
  for (double x : f) above += x > breakage_ ? 1 : 0;
  return static_cast<double>(above) / static_cast<double>(f.size());
}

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

std::map<std::string, double> table_means(const PoloidalFields& f, const CollisionStatistics& c, double window,
                                          std::uint64_t np) {
  const PoloidalGrid& g = f.grid();
  std::vector<double> ncp, ncf, ncw;
  for (int k = 0; k < g.nr * g.nz; ++k)
    if (c.particle_count(k) > 0) ncp.push_back(c.particle_rate(k, window, np) * 1e-9 / 1e-4);
  for (int ir = 0; ir < g.nr; ++ir)
    if (c.plate_count(ir) > 0) ncf.push_back(c.plate_rate(ir, window, np) * 1e-6 / 1e-4);
  for (int iz = 0; iz < g.nz; ++iz)
    if (c.wall_count(iz) > 0) ncw.push_back(c.wall_rate_as_printed(iz, window, np) * 1e-6 / 1e-4);
  return {{"v_poloidal", f.poloidal_speed().mean},
          {"v_toroidal", f.toroidal_speed().mean},
          {"Ncp", mean_std(ncp).mean},
          {"Ncf", mean_std(ncf).mean},
          {"Ncw", mean_std(ncw).mean},
          {"Fcp", mean_std(c.forces(CollisionClass::particle)).mean},
          {"Fcf", mean_std(c.forces(CollisionClass::plate)).mean},
          {"Fcw", mean_std(c.forces(CollisionClass::wall)).mean}};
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
  for (std::uint64_t x : n_) put(o, x);
  put_vec(o, cell_n_);
  put_vec(o, plate_n_);
  put_vec(o, wall_n_);
  put_vec(o, cell_f_);
  put_vec(o, plate_f_);
  put_vec(o, wall_f_);
  for (const auto* list : {&forces_, &duration_, &impact_, &dissipated_, &mean_force_})
    for (const auto& f : *list) put_vec(o, f);
}

bool CollisionStatistics::read(std::istream& i) {
  for (std::uint64_t& x : n_)
    if (!get(i, x)) return false;
  bool ok = get_vec(i, cell_n_, cell_n_.size()) && get_vec(i, plate_n_, plate_n_.size()) &&
            get_vec(i, wall_n_, wall_n_.size()) && get_vec(i, cell_f_, cell_f_.size()) &&
            get_vec(i, plate_f_, plate_f_.size()) && get_vec(i, wall_f_, wall_f_.size());
  for (auto* list : {&forces_, &duration_, &impact_, &dissipated_, &mean_force_})
    for (auto& f : *list) ok = ok && get_vec(i, f);
  return ok;
}

}  // namespace spheronizer
