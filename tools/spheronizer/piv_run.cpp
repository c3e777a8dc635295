#include "piv_run.hpp"

#include "atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "piv.hpp"
#include "run.hpp"

namespace spheronizer {

const char* piv_case_toml() {
  return R"(# The case of the seed's PIV comparison (section 3.3, Fig. 12): REF at 750 rpm with 900 g.
[process]
ROT = 750.0
LOAD = 900.0

[analysis]
vtu_interval_s = 0.0

[run]
out_dir = "out/piv"
)";
}

namespace {
std::string curve_name(double delta_r) {
  char b[32];
  std::snprintf(b, sizeof b, "dr%gmm", 1e3 * delta_r);
  return b;
}
}  // namespace

dem::Status run_piv(const Config& c, const std::string& measured_path,
                    const std::function<void(const std::string&)>& progress) {
  if (!c.restart_from.empty())
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "piv: --restart is not supported (the camera frames are not in the restart file); "
                              "run the case again");
  std::optional<MeasuredDistribution> measured;
  if (!measured_path.empty()) {
    auto m = read_measured(measured_path);
    if (!m) return m.status();
    measured = std::move(m).value();
  }
  CameraView cam;
  cam.wall_radius = c.vessel_radius;
  const double centre = c.piv_sector_centre_deg * M_PI / 180.0, half = 0.5 * c.piv_sector_width_deg * M_PI / 180.0;
  cam.theta_min = centre - half;
  cam.theta_max = centre + half;
  cam.quarter_copies = c.quarter_wedge;
  cam.z_min = 0.0;
  cam.z_max = c.piv_z_max;
  cam.z_split = c.piv_z_split;
  cam.first_layer_gap = c.piv_first_layer_gap;
  cam.delta_r = c.piv_delta_r;
  const bool piv_like = c.piv_mode == "piv";
  PivLikeCamera piv(cam, c.piv_window);
  std::vector<SpeedDistribution> curves;
  std::uint64_t frames = 0;
  double first_frame = 0, last_frame = 0;
  std::vector<double> bed_radii;  // the bed's sizes at the first frame (beside the camera's mix)
  FrameObserver camera{1.0 / c.piv_frame_rate, [&](const dem::World& w) {
                         if (frames++ == 0) {
                           first_frame = w.time();
                           const auto radius = w.particles().radius;
                           bed_radii.assign(radius.begin(), radius.end());
                         }
                         last_frame = w.time();
                         if (piv_like)
                           piv.frame(w.time(), w.particles(), curves);
                         else
                           observe(cam, w.particles(), curves);
                       }};
  auto r = run(c, progress, {camera});
  if (!r) return r.status();
  if (!r->finished) return dem::Status::success();
  const double frame_interval = frames > 1 ? (last_frame - first_frame) / static_cast<double>(frames - 1) : 0.0;
  for (SpeedDistribution& d : curves) finish(d, c.piv_bin_width, c.piv_bandwidth);

  // the distributions on the common bin grid
  std::size_t nbins = 0;
  for (const auto& d : curves) nbins = std::max(nbins, d.bin_centre.size());
  {
    dem_tools::AtomicFile f(c.out_dir + "/piv_distribution.csv");
    f << "speed_m_s";
    for (const auto& d : curves) f << ",histogram_" << curve_name(d.delta_r) << ",density_" << curve_name(d.delta_r);
    if (measured) f << ",measured";
    f << "\n";
    for (std::size_t b = 0; b < nbins; ++b) {
      const double v = (b + 0.5) * c.piv_bin_width;
      f << v;
      for (const auto& d : curves)
        f << "," << (b < d.density.size() ? d.density[b] : 0.0) << "," << (b < d.smooth.size() ? d.smooth[b] : 0.0);
      if (measured) {
        double q = 0;
        const auto& s = measured->speed;
        if (v >= s.front() && v <= s.back())
          for (std::size_t j = 1; j < s.size(); ++j)
            if (v <= s[j]) {
              q = measured->density[j - 1] +
                  (v - s[j - 1]) / (s[j] - s[j - 1]) * (measured->density[j] - measured->density[j - 1]);
              break;
            }
        f << "," << q;
      }
      f << "\n";
    }
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  for (const auto& d : curves) {  // each curve alone, in the format --measured reads
    dem_tools::AtomicFile f(c.out_dir + "/piv_curve_" + curve_name(d.delta_r) + ".csv");
    f << "velocity_m_s,density\n";
    for (std::size_t b = 0; b < d.smooth.size(); ++b) f << d.bin_centre[b] << "," << d.smooth[b] << "\n";
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  {
    dem_tools::AtomicFile f(c.out_dir + "/piv_modes.csv");
    f << "curve,delta_r_mm,mode,speed_m_s\n";
    for (const auto& d : curves)
      for (std::size_t k = 0; k < d.modes.size(); ++k)
        f << curve_name(d.delta_r) << "," << 1e3 * d.delta_r << "," << k + 1 << "," << d.modes[k] << "\n";
    if (measured)
      for (std::size_t k = 0; k < measured->modes.size(); ++k)
        f << "measured,," << k + 1 << "," << measured->modes[k] << "\n";
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  {  // where each mode comes from: its basin's speeds by height band (the seed's Fig. 11 areas)
    const double split = std::min(c.piv_z_split, 0.020);  // bands in order whatever the split
    const std::vector<double> edges{-INFINITY, split, 0.020, INFINITY};
    dem_tools::AtomicFile f(c.out_dir + "/piv_mode_origins.csv");
    f << "curve,delta_r_mm,mode,speed_m_s,basin_low_m_s,basin_high_m_s,share_of_speeds,mean_height_mm,"
      << "share_z_below_" << 1e3 * split << "mm,share_z_" << 1e3 * split << "_to_20mm,share_z_above_20mm\n";
    for (const auto& d : curves) {
      const std::vector<ModeOrigin> origins = mode_origins(d, edges);
      for (std::size_t k = 0; k < origins.size(); ++k) {
        const ModeOrigin& o = origins[k];
        f << curve_name(d.delta_r) << "," << 1e3 * d.delta_r << "," << k + 1 << "," << o.mode << "," << o.basin_lo
          << "," << o.basin_hi << "," << o.share << "," << 1e3 * o.mean_height;
        for (double x : o.band_share) f << "," << x;
        f << "\n";
      }
    }
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  const SizeMix mix = size_mix(bed_radii, curves);
  {  // the camera's apparent size mix: the number fraction of each size class seen, beside the bed's
    dem_tools::AtomicFile f(c.out_dir + "/piv_size_mix.csv");
    f << "radius_low_mm,radius_high_mm,bed_number_fraction";
    for (const auto& d : curves) f << ",seen_" << curve_name(d.delta_r);
    f << "\n";
    for (std::size_t b = 0; b < mix.lo.size(); ++b) {
      f << 1e3 * mix.lo[b] << "," << 1e3 * mix.hi[b] << "," << mix.bed[b];
      for (std::size_t k = 0; k < curves.size(); ++k) f << "," << mix.seen[k][b];
      f << "\n";
    }
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  {
    dem_tools::AtomicFile f(c.out_dir + "/piv_summary.json");
    f.stream().precision(6);
    auto list = [&](const std::vector<double>& v) {
      std::ostringstream o;
      o.precision(6);
      o << "[";
      for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
      return o.str() + "]";
    };
    f << "{\n  \"mode\": \"" << c.piv_mode << "\",\n  \"frames\": " << frames
      << ",\n  \"frame_interval_s\": " << frame_interval << ",\n  \"sector_deg\": ["
      << c.piv_sector_centre_deg - 0.5 * c.piv_sector_width_deg << ", "
      << c.piv_sector_centre_deg + 0.5 * c.piv_sector_width_deg << "],\n  \"z_max_mm\": " << 1e3 * c.piv_z_max
      << ",\n  \"z_split_mm\": " << 1e3 * c.piv_z_split
      << ",\n  \"first_layer_gap_mm\": " << 1e3 * c.piv_first_layer_gap << ",\n  \"curves\": [\n";
    for (std::size_t k = 0; k < curves.size(); ++k) {
      const auto& d = curves[k];
      double mean = 0;
      for (double v : d.speeds) mean += v;
      mean /= std::max<std::size_t>(1, d.speeds.size());
      f << "    {\"delta_r_mm\": " << 1e3 * d.delta_r << ", \"samples\": " << d.speeds.size()
        << ", \"mean_speed_m_s\": " << mean << ", \"modes_m_s\": " << list(d.modes)
        << ", \"seen_mean_radius_mm\": " << (k < mix.seen_mean.size() ? 1e3 * mix.seen_mean[k] : 0.0)
        << ", \"seen_per_frame\": "
        << static_cast<double>(d.heights.size()) / static_cast<double>(std::max<std::uint64_t>(1, frames));
      {  // the torus's height at the wall: percentiles of the seen particles' heights
        std::vector<double> z = d.heights;
        std::sort(z.begin(), z.end());
        auto pct = [&](double q) {
          return z.empty() ? 0.0 : 1e3 * z[std::min(z.size() - 1, static_cast<std::size_t>(q * z.size()))];
        };
        f << ", \"seen_height_mm_p10\": " << pct(0.1) << ", \"seen_height_mm_p50\": " << pct(0.5)
          << ", \"seen_height_mm_p90\": " << pct(0.9);
      }
      if (measured) {
        const DistributionDistance dd = compare(d, *measured);
        f << ", \"total_variation_to_measured\": " << dd.total_variation
          << ", \"wasserstein_to_measured_m_s\": " << dd.wasserstein;
      }
      f << "}" << (k + 1 < curves.size() ? "," : "") << "\n";
    }
    f << "  ],\n  \"bed_mean_radius_mm\": " << 1e3 * mix.bed_mean;
    if (measured)
      f << ",\n  \"measured\": {\"file\": \"" << measured->source << "\", \"modes_m_s\": " << list(measured->modes)
        << "}";
    f << ",\n  \"wall_time_s\": " << r->wall_time_s << "\n}\n";
    if (dem::Status s = f.commit(); !s.ok()) return s;
  }
  for (const auto& d : curves)
    progress("piv: delta_r = " + std::to_string(1e3 * d.delta_r).substr(0, 4) +
             " mm: " + std::to_string(d.speeds.size()) + " samples, modes (m/s): " + [&] {
               std::ostringstream o;
               o.precision(3);
               for (double m : d.modes) o << m << " ";
               return o.str();
             }());
  const std::string plot = std::string("/usr/bin/python3 ") + DEM_TOOLS_DIR + "/plot_piv.py '" + c.out_dir + "'";
  if (std::system(plot.c_str()) != 0)
    progress("piv: warning: figure not drawn (needs /usr/bin/python3 with python3-matplotlib)");
  return dem::Status::success();
}

}  // namespace spheronizer
