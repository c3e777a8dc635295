#include "locate.hpp"

#include <cmath>
#include <limits>

#include "atomic_file.hpp"

namespace diagnose {

bool Located::clean() const { return differing() == 0; }

std::size_t Located::differing() const {
  std::size_t n = 0;
  for (const Comparison& c : rows) n += c.differs ? 1 : 0;
  return n;
}

dem::Result<Located> locate(const ObservableSet& recording, const std::vector<double>& recording_sd,
                            const std::vector<ObservableSet>& replicas,
                            const std::vector<std::vector<double>>& replica_sd, double z_threshold) {
  auto bad = [](const std::string& m) {
    return dem::Status::error(dem::StatusCode::invalid_parameter, "locate: " + m);
  };
  if (replicas.empty()) return bad("needs at least one model replica");
  if (replica_sd.size() != replicas.size()) return bad("one bootstrap sd list per replica");
  const std::size_t n = recording.items.size();
  if (recording_sd.size() != n) return bad("the recording's bootstrap sd has the wrong length");
  for (std::size_t r = 0; r < replicas.size(); ++r)
    if (replicas[r].items.size() != n || replica_sd[r].size() != n)
      return bad("replica " + std::to_string(r) + " has other observables than the recording");
  if (!(z_threshold > 0)) return bad("z_threshold must be > 0");
  Located out;
  out.z_threshold = z_threshold;
  const double nr = static_cast<double>(replicas.size());
  for (std::size_t i = 0; i < n; ++i) {
    Comparison c;
    c.name = recording.items[i].name;
    c.band = recording.items[i].band;
    c.unit = recording.items[i].unit;
    c.recording = recording.items[i].value;
    c.recording_sd = recording_sd[i];
    double s = 0, boot2 = 0;
    bool finite = std::isfinite(c.recording) && std::isfinite(c.recording_sd);
    for (std::size_t r = 0; r < replicas.size(); ++r) {
      const double v = replicas[r].items[i].value, b = replica_sd[r][i];
      finite = finite && std::isfinite(v) && std::isfinite(b) && replicas[r].items[i].name == c.name &&
               replicas[r].items[i].band == c.band;
      s += v;
      boot2 += b * b;
    }
    c.model = s / nr;
    boot2 /= nr;
    double spread2 = 0;
    for (std::size_t r = 0; r < replicas.size(); ++r) {
      const double d = replicas[r].items[i].value - c.model;
      spread2 += d * d;
    }
    spread2 = replicas.size() > 1 ? spread2 / (nr - 1) : boot2;
    const double one_replica2 = std::max(spread2, boot2);
    c.model_sd = std::sqrt(one_replica2);
    const double excess2 = std::max(0.0, spread2 - boot2);
    c.sigma = std::sqrt(c.recording_sd * c.recording_sd + excess2 + one_replica2 / nr);
    if (!finite || !(c.sigma > 0)) {
      c.z = std::numeric_limits<double>::quiet_NaN();
    } else {
      c.z = (c.recording - c.model) / c.sigma;
      c.differs = std::abs(c.z) > z_threshold;
    }
    out.rows.push_back(c);
  }
  return out;
}

dem::Status write_located_csv(const Located& l, const std::string& path) {
  dem_tools::AtomicFile f(path);
  f << "observable,band,unit,recording,recording_sd,model,model_sd,sigma,z,differs\n";
  auto num = [](double v) { return std::isfinite(v) ? dem_tools::shortest_decimal(v) : std::string("nan"); };
  for (const Comparison& c : l.rows)
    f << c.name << "," << c.band << "," << c.unit << "," << num(c.recording) << "," << num(c.recording_sd) << ","
      << num(c.model) << "," << num(c.model_sd) << "," << num(c.sigma) << "," << num(c.z) << "," << (c.differs ? 1 : 0)
      << "\n";
  return f.commit();
}

}  // namespace diagnose
