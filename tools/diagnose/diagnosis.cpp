#include "diagnosis.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>

#include <unistd.h>

#include "atomic_file.hpp"
#include "ranks.hpp"
#include "candidates.hpp"
#include "explain.hpp"
#include "line_search.hpp"
#include "locate.hpp"
#include "model_recording.hpp"
#include "observables.hpp"

namespace diagnose {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) { return std::isfinite(v) ? dem_tools::shortest_decimal(v) : std::string("null"); }
std::string js(const std::string& s) {  // a JSON string: quotes, backslashes and control characters escaped
  std::string o = "\"";
  for (char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (u < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", u);
      o += b;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

/// Observables of a set of frames with their bootstrap sd.
struct Side {
  ObservableSet obs;
  std::vector<double> sd;
};

/// The frames [from, to) of a recording, as their own series.
std::vector<Frame> slice(const std::vector<Frame>& f, std::size_t from, std::size_t to) {
  return {f.begin() + static_cast<std::ptrdiff_t>(from), f.begin() + static_cast<std::ptrdiff_t>(to)};
}

/// Mean square z of the recording `r` against one model run `m` (its spread per observable
/// `model_sd`, the located rows' one-replica sd) over the observables both have.
double misfit(const Side& r, const ObservableSet& m, const std::vector<double>& model_sd, std::size_t* used = nullptr) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.obs.items.size() && i < m.items.size(); ++i) {
    const double a = r.obs.items[i].value, b = m.items[i].value;
    const double sig = std::sqrt(r.sd[i] * r.sd[i] + model_sd[i] * model_sd[i]);
    if (!std::isfinite(a) || !std::isfinite(b) || !(sig > 0)) continue;
    s += (a - b) * (a - b) / (sig * sig);
    ++n;
  }
  if (used) *used = n;
  return n ? s / static_cast<double>(n) : kNaN;
}

/// The far end's half way: the branch of a signature.
double signature_value(const Candidate& k) {
  const double far = (k.high - k.baseline) >= (k.baseline - k.low) ? k.high : k.low;
  return k.baseline + 0.5 * (far - k.baseline);
}

struct Fitted {
  std::vector<Candidate> candidates;
  std::vector<double> values, sd;                    ///< fitted, and the curvature's standard deviation
  double misfit_fit = kNaN;                          ///< on the fit frames
  double misfit_before = kNaN, misfit_after = kNaN;  ///< on the check frames (unused by the fit)
  ObservableSet model_after;                         ///< the fitted model's run
  std::vector<std::array<double, 3>> trials;         ///< (coordinate, its value, misfit_fit): every search point
  bool at_bound = false;                             ///< a fitted value is on its prior range's bound
};

}  // namespace

dem::Status run_diagnosis(const Recording& rec, const spheronizer::Config& model, const std::vector<std::string>& notes,
                          const DiagnosisOptions& o) {
  const auto t0 = Clock::now();
  auto say = [&](const std::string& m) {
    if (o.progress) o.progress(dem_tools::rank_prefix() + m);
  };
  auto bad = [](const std::string& m) { return dem::Status::error(dem::StatusCode::invalid_parameter, m); };
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return bad("--out '" + o.out + "': " + ec.message());
  const CameraSpec& cam = rec.camera;
  const double interval = cam.frame_interval;
  if (rec.frames.size() < 20)
    return bad(rec.dir + ": " + std::to_string(rec.frames.size()) + " frames; the diagnosis needs at least 20");

  ObservableOptions opt;
  opt.bands = default_bands(cam, 1e-3 * o.band_mm);
  if (!cam.has_piv) {  // tracks: the bands reach up to where 99 % of the recording's pellets were seen
    std::vector<double> z;
    for (const Frame& f : rec.frames)
      for (const Seen& s : f.seen) z.push_back(s.z);
    if (!z.empty()) {
      std::sort(z.begin(), z.end());
      const double top =
          std::min(model.lid_height, z[static_cast<std::size_t>(0.99 * static_cast<double>(z.size() - 1))]);
      const double w = 1e-3 * o.band_mm;
      while (opt.bands.edges.back() + 1e-12 < top) opt.bands.edges.push_back(opt.bands.edges.back() + w);
      // pellets below z = 0 (in the grooves, z_zero = stud_tops): bands down to them
      const double bottom = z[static_cast<std::size_t>(0.01 * static_cast<double>(z.size() - 1))];
      while (opt.bands.edges.front() - 1e-12 > bottom)
        opt.bands.edges.insert(opt.bands.edges.begin(), opt.bands.edges.front() - w);
    }
  }
  auto side = [&](const std::vector<Frame>& f, std::uint64_t seed) {
    const std::uint32_t block = static_cast<std::uint32_t>(std::ceil(2.0 * integrated_correlation_frames(f)));
    return Side{compute_observables(f, interval, opt), bootstrap_sd(f, interval, opt, block, 200, seed)};
  };
  const std::size_t half = rec.frames.size() / 2;
  const Side rec_all = side(rec.frames, 1);
  const Side rec_fit = side(slice(rec.frames, 0, half), 2);
  const Side rec_check = side(slice(rec.frames, half, rec.frames.size()), 3);

  // the simulations, counted, timed and held to the budget
  int simulations = 0;
  double sim_seconds = 0;
  const std::vector<Candidate> library = candidate_library(model);
  int planned = o.replicas + (o.explain ? 1 + static_cast<int>(library.size()) + 8 : 0);
  std::string budget_note;  // a stage left out for the budget
  // the ranks (mpirun): every rank walks the same steps; a batch's simulations are shared out (the
  // i-th to rank i mod N), their results passed to every rank, and every decision that reads the
  // clock is the root's: the result is that of one process
  dem_tools::Ranks& ranks = dem_tools::Ranks::world();
  auto root_decides = [&](bool mine) {
    std::string b(1, mine ? '1' : '0');
    ranks.broadcast(b, 0);
    return b == "1";
  };
  // `shared` more simulations in batches over the ranks, then `serial` ones one after another
  auto fits_budget = [&](int shared, int serial, const char* stage) {
    const int more = shared + serial;
    const double spent = std::chrono::duration<double>(Clock::now() - t0).count();
    const double each = simulations ? sim_seconds / simulations : 0.0;
    const double rounds = std::ceil(static_cast<double>(shared) / static_cast<double>(ranks.size())) + serial;
    if (root_decides(spent + each * rounds <= 60.0 * o.budget_min)) return true;
    budget_note = std::string(stage) + " left out: " + std::to_string(more) + " more simulations of about " +
                  num(std::round(each)) + " s would pass the budget of " + num(o.budget_min) + " min (--budget-min)";
    say("diagnose: " + budget_note);
    return false;
  };
  std::uint64_t lost = 0;
  std::string state = o.out + "/packing1_state.dump";  // the branch point (a rank's own copy off the root)
  struct RemovedAtEnd {  // a rank's copy of the branch point, removed however the diagnosis ends
    std::string path;
    ~RemovedAtEnd() {
      std::error_code e;
      if (!path.empty()) std::filesystem::remove(path, e);
    }
  } rank_copy;
  struct Task {
    spheronizer::Config config;
    bool branch = false;
    std::string what, save_state;
  };
  auto simulate_all = [&](const std::vector<Task>& tasks) -> dem::Result<std::vector<ModelRecording>> {
    const double spent = std::chrono::duration<double>(Clock::now() - t0).count();
    // a hard stop at 1.5 budgets (the stages are started only if their predicted cost fits in one)
    if (!root_decides(spent <= 90.0 * o.budget_min))
      return bad("the budget of " + num(o.budget_min) + " min is overrun by half (" + std::to_string(simulations) +
                 " simulations) before " + tasks.front().what + "; rerun with a larger --budget-min");
    std::vector<std::string> bytes(tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      if (static_cast<int>(i % static_cast<std::size_t>(ranks.size())) != ranks.rank()) continue;
      const Task& t = tasks[i];
      const double each = simulations ? sim_seconds / simulations : 0.0;
      const int number = simulations + static_cast<int>(i) + 1;
      say("diagnose: simulation " + std::to_string(number) + " of about " + std::to_string(planned) + ": " + t.what +
          (simulations ? ", about " + num(std::round(each)) + " s each, ETA " +
                             num(std::round(each * std::max(0, planned - number + 1) / ranks.size())) + " s"
                       : std::string()));
      spheronizer::Config ck = t.config;
      ModelRecordingOptions mo;
      mo.noise_seed = 1000;  // one camera noise for every model run: it cancels in a signature's difference
      mo.progress = [&](const std::string& line) { say("  " + t.what + ":" + line); };
      mo.piv_like = rec.kind == RecordingKind::piv;
      mo.save_state = t.save_state;
      if (t.branch) {
        ck.initial_state = state;
        ck.initial_state_check = "warn";
        ck.initial_state_max_overlap = 1.0;
        ck.settle_s = 0.0;
        ck.ramp_s = 0.0;
        mo.frames_from_s = o.relax_s;
      }
      auto m = record_model(ck, cam, mo);
      bytes[i] = m ? "R" + model_recording_bytes(*m) : "E" + m.status().message;
    }
    std::vector<ModelRecording> out;
    std::string error;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      ranks.broadcast(bytes[i], static_cast<int>(i % static_cast<std::size_t>(ranks.size())));
      if (bytes[i].empty() || bytes[i][0] != 'R') {
        if (error.empty())
          error = tasks[i].what + ": " + (bytes[i].empty() ? std::string("no result") : bytes[i].substr(1));
        continue;
      }
      auto m = model_recording_from_bytes(bytes[i].substr(1), cam);
      if (!m) return m.status();
      ++simulations;
      lost += m->lost_particles;
      sim_seconds += m->wall_time_s;
      out.push_back(std::move(*m));
    }
    if (!error.empty()) return bad(error);
    return out;
  };
  auto simulate = [&](const spheronizer::Config& c, bool branch,
                      const std::string& what) -> dem::Result<ModelRecording> {
    auto r = simulate_all({Task{c, branch, what, ""}});
    if (!r) return r.status();
    return std::move(r->front());
  };

  // 1. locate: the packings
  std::vector<ObservableSet> model_obs;
  std::vector<std::vector<double>> model_sd;
  std::optional<ObservableSet> packing1;
  {
    std::vector<Task> tasks;
    for (int k = 0; k < o.replicas; ++k) {
      spheronizer::Config ck = model;
      ck.seed = model.seed + static_cast<unsigned>(k);
      // packing 1's state at its first frame is the branch point of the signatures and the fit
      tasks.push_back(Task{ck, false, "packing " + std::to_string(k + 1) + " of " + std::to_string(o.replicas),
                           k == 0 ? state : std::string()});
    }
    auto runs = simulate_all(tasks);
    if (!runs) return runs.status();
    for (int k = 0; k < o.replicas; ++k) {
      const ModelRecording& m = (*runs)[static_cast<std::size_t>(k)];
      const Side s = side(m.recording.frames, 10 + static_cast<std::uint64_t>(k));
      model_obs.push_back(s.obs);
      model_sd.push_back(s.sd);
      if (k == 0) packing1 = s.obs;
      if (ranks.root())
        if (auto st = write_recording(m.recording, o.out + "/replica_" + std::to_string(k + 1)); !st.ok()) return st;
    }
    if (ranks.size() > 1) {  // the branch point to every rank (no shared file system needed for it)
      std::string bytes;
      if (ranks.root()) {
        std::ifstream f(state, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
      }
      ranks.broadcast(bytes, 0);
      if (!ranks.root()) {
        state = (std::filesystem::temp_directory_path() /
                 ("dem_diagnose_rank" + std::to_string(ranks.rank()) + "_" + std::to_string(::getpid()) + ".dump"))
                    .string();
        rank_copy.path = state;
        std::ofstream f(state, std::ios::binary);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!f) return bad("rank " + std::to_string(ranks.rank()) + ": cannot write the branch point to " + state);
      }
    }
  }
  auto located = locate(rec_all.obs, rec_all.sd, model_obs, model_sd, o.z_threshold);
  if (!located) return located.status();
  if (ranks.root())
    if (auto s = write_located_csv(*located, o.out + "/located.csv"); !s.ok()) return s;
  std::vector<double> one_replica_sd;
  for (const Comparison& c : located->rows) one_replica_sd.push_back(c.model_sd);
  const bool clean = located->clean();

  // 2. explain
  std::vector<Signature> signatures;
  Explanation explanation;
  std::optional<Fitted> fitted;
  std::optional<ObservableSet> baseline_branch;
  if (!clean && o.explain && fits_budget(1 + static_cast<int>(library.size()), 8, "the explanation")) {
    // the baseline's branch and every signature: one batch
    std::vector<Task> tasks{Task{model, true, "the baseline continued from the branch point", ""}};
    std::vector<double> p1s;
    for (const Candidate& k : library) {
      const double p1 = signature_value(k);
      auto ck = with_candidate(model, k, p1);
      if (!ck) return ck.status();
      p1s.push_back(p1);
      tasks.push_back(
          Task{*ck, !k.needs_refill, "signature of " + k.effect + " (" + k.parameter + " = " + num(p1) + ")", ""});
    }
    auto runs = simulate_all(tasks);
    if (!runs) return runs.status();
    baseline_branch = compute_observables((*runs)[0].recording.frames, interval, opt);
    for (std::size_t i = 0; i < library.size(); ++i) {
      const Candidate& k = library[i];
      Signature s;
      s.candidate = k;
      s.p0 = k.baseline;
      s.p1 = p1s[i];
      s.at_p0 = k.needs_refill ? *packing1 : *baseline_branch;
      s.at_p1 = compute_observables((*runs)[i + 1].recording.frames, interval, opt);
      signatures.push_back(std::move(s));
    }
    explanation = explain(*located, signatures);

    // 3. fit the leader (or the leading pair) with real runs on the fit frames
    std::vector<Candidate> lead;
    std::vector<double> start;
    auto find = [&](const std::string& e) -> const Signature* {
      for (const Signature& s : signatures)
        if (s.candidate.effect == e) return &s;
      return nullptr;
    };
    if (!explanation.pairs.empty() &&
        explanation.pairs[0].explained_fraction > explanation.ranked[0].explained_fraction) {
      lead = {find(explanation.pairs[0].first)->candidate, find(explanation.pairs[0].second)->candidate};
      start = {explanation.pairs[0].estimate_first, explanation.pairs[0].estimate_second};
    } else if (!explanation.ranked.empty()) {
      lead = {explanation.ranked[0].candidate};
      start = {explanation.ranked[0].estimate};
    }
    if (!lead.empty() && fits_budget(0, (lead.size() == 1 ? 6 : 8) + 2, "the fit")) {
      Fitted f;
      f.candidates = lead;
      f.values = start;
      f.sd.assign(lead.size(), kNaN);
      auto evaluate = [&](const std::vector<double>& v) -> dem::Result<std::pair<double, ObservableSet>> {
        spheronizer::Config c = model;
        bool refill = false;
        std::string what;
        for (std::size_t j = 0; j < lead.size(); ++j) {
          auto cj = with_candidate(c, lead[j], v[j]);
          if (!cj) return cj.status();
          c = *cj;
          refill = refill || lead[j].needs_refill;
          what += (j ? ", " : "") + lead[j].parameter + " = " + num(v[j]);
        }
        auto m = simulate(c, !refill, "fit: " + what);
        if (!m) return m.status();
        ObservableSet obs = compute_observables(m->recording.frames, interval, opt);
        return std::pair<double, ObservableSet>{misfit(rec_fit, obs, one_replica_sd), std::move(obs)};
      };
      auto best = evaluate(f.values);
      if (!best) return best.status();
      double best_misfit = best->first;
      ObservableSet best_obs = best->second;
      // one bounded line search per coordinate; a single leader reuses the runs the explanation
      // already made (the baseline's branch and the signature's), so its search starts bracketed
      const int per_coordinate = lead.size() == 1 ? 6 : 4;
      for (std::size_t j = 0; j < lead.size(); ++j) {
        const Candidate& k = lead[j];
        // a misfit with no usable observable counts as the worst
        auto worst_if_nan = [](double y) { return std::isnan(y) ? std::numeric_limits<double>::infinity() : y; };
        struct Run {
          double x, y;
          const ObservableSet* obs;
        };
        const ObservableSet start_obs = best_obs;
        std::vector<Run> runs{{f.values[j], worst_if_nan(best_misfit), &start_obs}};
        std::vector<LinePoint> known{{f.values[j], worst_if_nan(best_misfit)}};
        if (lead.size() == 1)
          if (const Signature* sg = find(k.effect))
            for (const auto& [x, obs] : {std::pair{sg->p0, &sg->at_p0}, std::pair{sg->p1, &sg->at_p1}}) {
              const double y = worst_if_nan(misfit(rec_fit, *obs, one_replica_sd));
              known.push_back({x, y});
              runs.push_back({x, y, obs});
            }
        std::vector<ObservableSet> made;  // the search's runs, kept for the best one's observables
        made.reserve(static_cast<std::size_t>(per_coordinate));
        auto line = line_minimum(known, {k.low, k.high, per_coordinate, 0.0}, [&](double x) -> dem::Result<double> {
          std::vector<double> v = f.values;
          v[j] = x;
          auto e = evaluate(v);
          if (!e) return e.status();
          made.push_back(std::move(e->second));
          runs.push_back({x, worst_if_nan(e->first), &made.back()});
          return e->first;
        });
        if (!line) return line.status();
        for (const Run& r : runs)  // the run the search kept (the lower of two at one x)
          if (r.x == line->x && r.y == line->y) {
            best_obs = *r.obs;
            break;
          }
        f.values[j] = line->x;
        best_misfit = line->y;
        if (std::isfinite(line->curvature)) {  // the curvature's sd (the observables taken as independent)
          std::size_t used = 0;
          (void)misfit(rec_fit, best_obs, one_replica_sd, &used);
          const double nobs = static_cast<double>(std::max<std::size_t>(used, 1));
          // chi^2 = n misfit, sigma^2 = 2 / chi'' scaled by the reduced chi^2 (the best misfit, at
          // least 1): a lower bound where the observables correlate
          f.sd[j] = std::sqrt(2.0 * std::max(1.0, line->y) / (line->curvature * nobs));
        }
        f.at_bound = f.at_bound || line->at_bound;
        for (const LinePoint& q : line->points) f.trials.push_back({static_cast<double>(j), q.x, q.y});
      }
      f.misfit_fit = best_misfit;
      // the improved model run as a user runs it (filled, settled, spun up: packing 1's seed),
      // against packing 1 of the baseline, on the frames the fit did not use
      spheronizer::Config improved = model;
      for (std::size_t j = 0; j < lead.size(); ++j) {
        auto cj = with_candidate(improved, lead[j], f.values[j]);
        if (!cj) return cj.status();
        improved = *cj;
      }
      // paths absolute, so that the TOML works from its own folder (run --config reads them relative to it)
      for (std::string* path : {&improved.plate_stl, &improved.initial_state})
        if (!path->empty()) *path = std::filesystem::absolute(*path).lexically_normal().string();
      auto after = simulate(improved, false, "the improved model, filled anew");
      if (!after) return after.status();
      f.model_after = compute_observables(after->recording.frames, interval, opt);
      f.misfit_before = misfit(rec_check, *packing1, one_replica_sd);
      f.misfit_after = misfit(rec_check, f.model_after, one_replica_sd);
      fitted = f;
      std::string toml = "# The model improved by `spheronizer diagnose` of " + rec.dir + ":";
      for (std::size_t j = 0; j < lead.size(); ++j)
        toml += " " + lead[j].effect + " (" + lead[j].parameter + " = " + num(f.values[j]) + ")";
      toml += "\n" + spheronizer::to_toml(improved, false);
      if (ranks.root())
        if (auto s = dem_tools::write_file_atomically(o.out + "/improved_model.toml", toml); !s.ok()) return s;
    }
  }

  // 4. outputs: the root's
  if (!ranks.root()) return dem::Status::success();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  {  // before/after per observable (check frames): recording, baseline, fitted
    dem_tools::AtomicFile f(o.out + "/before_after.csv");
    f << "observable,band,unit,recording_check,recording_check_sd,model_sd,baseline,fitted\n";
    for (std::size_t i = 0; i < rec_check.obs.items.size(); ++i) {
      const Observable& it = rec_check.obs.items[i];
      const ObservableSet* before = &*packing1;
      f << it.name << "," << it.band << "," << it.unit << "," << num(it.value) << "," << num(rec_check.sd[i]) << ","
        << num(one_replica_sd[i]) << "," << num(before->items[i].value) << ","
        << (fitted ? num(fitted->model_after.items[i].value) : std::string("")) << "\n";
    }
    if (auto s = f.commit(); !s.ok()) return s;
  }
  {
    dem_tools::AtomicFile f(o.out + "/speed_distribution.csv");
    f << "speed_m_s,recording";
    for (std::size_t k = 0; k < model_obs.size(); ++k) f << ",model_" << k + 1;
    if (fitted) f << ",fitted";
    f << "\n";
    std::size_t n = rec_all.obs.speed_density.size();
    for (const auto& m : model_obs) n = std::max(n, m.speed_density.size());
    if (fitted) n = std::max(n, fitted->model_after.speed_density.size());
    auto at = [](const ObservableSet& s, std::size_t b) {
      return b < s.speed_density.size() ? s.speed_density[b] : 0.0;
    };
    for (std::size_t b = 0; b < n; ++b) {
      f << num((static_cast<double>(b) + 0.5) * opt.speed_bin) << "," << num(at(rec_all.obs, b));
      for (const auto& m : model_obs) f << "," << num(at(m, b));
      if (fitted) f << "," << num(at(fitted->model_after, b));
      f << "\n";
    }
    if (auto s = f.commit(); !s.ok()) return s;
  }
  {
    dem_tools::AtomicFile f(o.out + "/diagnosis.json");
    f << "{\n  \"verdict\": \"" << (clean ? "clean" : "mismatch") << "\",\n  \"z_threshold\": " << num(o.z_threshold)
      << ",\n  \"recording\": " << js(rec.dir) << ",\n  \"model\": " << js(o.model_path)
      << ",\n  \"process_from_recording\": [";
    for (std::size_t i = 0; i < notes.size(); ++i) f << (i ? ", " : "") << js(notes[i]);
    f << "],\n  \"located\": [";
    bool first = true;
    for (const Comparison& r : located->rows) {
      if (!r.differs) continue;
      f << (first ? "\n" : ",\n") << "    {\"observable\": " << js(r.name) << ", \"band\": " << js(r.band)
        << ", \"unit\": " << js(r.unit) << ", \"recording\": " << num(r.recording) << ", \"model\": " << num(r.model)
        << ", \"sigma\": " << num(r.sigma) << ", \"z\": " << num(r.z) << "}";
      first = false;
    }
    f << (first ? "" : "\n  ") << "],\n  \"observables_compared\": " << located->rows.size()
      << ",\n  \"candidates\": [";
    for (std::size_t r = 0; r < explanation.ranked.size(); ++r) {
      const RankedCandidate& c = explanation.ranked[r];
      double value = c.estimate, lo = kNaN, hi = kNaN, before = c.misfit_before, after = c.misfit_after;
      bool is_fitted = false;
      if (fitted)
        for (std::size_t j = 0; j < fitted->candidates.size(); ++j)
          if (fitted->candidates[j].effect == c.candidate.effect) {
            is_fitted = true;
            value = fitted->values[j];
            lo = std::isfinite(fitted->sd[j]) ? std::max(c.candidate.low, value - fitted->sd[j]) : kNaN;
            hi = std::isfinite(fitted->sd[j]) ? std::min(c.candidate.high, value + fitted->sd[j]) : kNaN;
            before = fitted->misfit_before;
            after = fitted->misfit_after;
          }
      f << (r ? ",\n" : "\n") << "    {\"rank\": " << r + 1 << ", \"effect\": " << js(c.candidate.effect)
        << ", \"kind\": \"" << kind_name(c.candidate.kind) << "\", \"parameter\": " << js(c.candidate.parameter)
        << ", \"unit\": " << js(c.candidate.unit) << ", \"baseline\": " << num(c.candidate.baseline)
        << ", \"value\": " << num(value) << ", \"low\": " << num(lo) << ", \"high\": " << num(hi) << ", \"prior\": ["
        << num(c.candidate.low) << ", " << num(c.candidate.high) << "], \"fitted\": " << (is_fitted ? "true" : "false")
        << ", \"misfit_before\": " << num(before) << ", \"misfit_after\": " << num(after) << ", \"misfit_basis\": \""
        << (is_fitted ? "real runs, the recording's unused frames" : "linear signature, all frames, the locate sigma")
        << "\""
        << ", \"explained_fraction\": " << num(c.explained_fraction) << ", \"indistinguishable_from\": [";
      for (std::size_t k = 0; k < c.indistinguishable_from.size(); ++k)
        f << (k ? ", " : "") << js(c.indistinguishable_from[k]);
      f << "]}";
    }
    f << (explanation.ranked.empty() ? "" : "\n  ") << "],\n  \"pairs\": [";
    for (std::size_t r = 0; r < explanation.pairs.size(); ++r) {
      const PairedCandidates& p = explanation.pairs[r];
      f << (r ? ", " : "") << "{\"effects\": [" << js(p.first) << ", " << js(p.second) << "], \"values\": ["
        << num(p.estimate_first) << ", " << num(p.estimate_second)
        << "], \"explained_fraction\": " << num(p.explained_fraction) << "}";
    }
    f << "],\n  \"fit\": ";
    if (fitted) {
      f << "{\"effects\": [";
      for (std::size_t j = 0; j < fitted->candidates.size(); ++j)
        f << (j ? ", " : "") << js(fitted->candidates[j].effect);
      f << "], \"values\": [";
      for (std::size_t j = 0; j < fitted->values.size(); ++j) f << (j ? ", " : "") << num(fitted->values[j]);
      f << "], \"sd\": [";
      for (std::size_t j = 0; j < fitted->sd.size(); ++j) f << (j ? ", " : "") << num(fitted->sd[j]);
      f << "], \"misfit_fit_frames\": " << num(fitted->misfit_fit)
        << ", \"misfit_before_unused_frames\": " << num(fitted->misfit_before)
        << ", \"misfit_after_unused_frames\": " << num(fitted->misfit_after)
        << ", \"misfit_drop\": " << num(1.0 - fitted->misfit_after / fitted->misfit_before)
        << ", \"before\": \"packing 1 of the baseline\", \"after\": \"the improved model filled anew (packing 1's "
           "seed)\""
        << ", \"at_bound\": " << (fitted->at_bound ? "true" : "false") << ", \"search\": [";
      for (std::size_t i = 0; i < fitted->trials.size(); ++i)
        f << (i ? ", " : "") << "[" << num(fitted->trials[i][0]) << ", " << num(fitted->trials[i][1]) << ", "
          << num(fitted->trials[i][2]) << "]";
      f << "], \"search_columns\": [\"coordinate\", \"value\", \"misfit_fit_frames\"]"
        << ", \"improved_model\": \"improved_model.toml\"}";
    } else {
      f << "null";
    }
    f << ",\n  \"budget\": " << (budget_note.empty() ? std::string("null") : js(budget_note));
    f << ",\n  \"simulations\": " << simulations << ",\n  \"lost_particles\": " << lost
      << ",\n  \"wall_time_s\": " << num(wall) << "\n}\n";
    if (auto s = f.commit(); !s.ok()) return s;
  }
  {
    dem_tools::AtomicFile f(o.out + "/report.md");
    f << "# Diagnosis of " << rec.dir << " against " << o.model_path
      << "\n\n**Verdict: " << (clean ? "clean" : "mismatch") << "**: " << located->differing() << " of "
      << located->rows.size() << " observables differ beyond |z| > " << num(o.z_threshold) << ".\n\n";
    for (const std::string& line : notes) f << "- " << line << "\n";
    f << "- Model: " << o.replicas << " packings (seeds " << model.seed << "-" << model.seed + o.replicas - 1
      << ") with the recording's camera and noise; " << simulations << " simulations, " << lost << " pellets lost, "
      << num(std::round(wall)) << " s wall time.\n\n";
    if (!budget_note.empty()) f << "**Budget:** " << budget_note << ".\n\n";
    if (clean) {
      f << "Nothing differs beyond the uncertainty: nothing is named.\n";
    } else {
      f << "## Where\n\n| observable | band | recording | model | sigma | z |\n|---|---|---|---|---|---|\n";
      for (const Comparison& r : located->rows)
        if (r.differs)
          f << "| " << r.name << " | " << r.band << " | " << num(r.recording) << " | " << num(r.model) << " | "
            << num(r.sigma) << " | " << num(std::round(r.z * 100) / 100) << " |\n";
      if (!explanation.ranked.empty()) {
        f << "\n## Why: the candidates, ranked by the share of the discrepancy their signature explains\n\n"
          << "| rank | effect | kind | parameter | baseline | estimate | explained | cannot be told from "
             "|\n|---|---|---|---|---|---|---|---|\n";
        for (std::size_t r = 0; r < explanation.ranked.size(); ++r) {
          const RankedCandidate& c = explanation.ranked[r];
          std::string same;
          for (const auto& e : c.indistinguishable_from) same += (same.empty() ? "" : ", ") + e;
          f << "| " << r + 1 << " | " << c.candidate.effect << " | " << kind_name(c.candidate.kind) << " | "
            << c.candidate.parameter << " [" << c.candidate.unit << "] | " << num(c.candidate.baseline) << " | "
            << num(c.estimate) << " | " << num(std::round(1000 * c.explained_fraction) / 10) << " % | " << same
            << " |\n";
        }
        for (const PairedCandidates& p : explanation.pairs)
          f << "\nTwo effects at once: " << p.first << " (" << num(p.estimate_first) << ") and " << p.second << " ("
            << num(p.estimate_second) << ") explain " << num(std::round(1000 * p.explained_fraction) / 10) << " %.\n";
      }
      if (fitted) {
        f << "\n## The model, fitted with real runs on the first half of the frames\n\n";
        for (std::size_t j = 0; j < fitted->candidates.size(); ++j)
          f << "- " << fitted->candidates[j].effect << ": " << fitted->candidates[j].parameter << " = "
            << num(fitted->values[j]) << " ± " << num(fitted->sd[j]) << " " << fitted->candidates[j].unit
            << " (baseline " << num(fitted->candidates[j].baseline) << ")\n";
        f << "- Misfit (mean square z) on the second half, which the fit did not use: " << num(fitted->misfit_before)
          << " before, " << num(fitted->misfit_after) << " after ("
          << num(std::round(1000 * (1 - fitted->misfit_after / fitted->misfit_before)) / 10)
          << " % lower; both full runs with packing 1's seed, the improved one filled anew)"
          << (fitted->misfit_after < fitted->misfit_before
                  ? std::string(".\n")
                  : std::string(": **not confirmed**, the fitted model does no better on the frames the fit did not "
                                "use.\n"))
          << (fitted->at_bound ? "- A fitted value lies on its prior range's bound: the effect may reach beyond the "
                                 "library's range, or another effect is at work.\n"
                               : "")
          << "- The search: " << fitted->trials.size()
          << " points (diagnosis.json, fit.search).\n- The improved model: "
             "improved_model.toml (`spheronizer run --config "
             "improved_model.toml`).\n";
      }
    }
    f << "\nAll observables: located.csv, before_after.csv; figures: fig_located.png, fig_before_after.png.\n";
    if (auto s = f.commit(); !s.ok()) return s;
  }
  const std::string plot = std::string("/usr/bin/python3 ") + DEM_TOOLS_DIR + "/plot_diagnosis.py '" + o.out + "'";
  if (std::system(plot.c_str()) != 0) say("spheronizer: warning: the figures were not drawn; the results are complete");
  say("diagnose: " + std::string(clean ? "clean" : "mismatch") + ", " + std::to_string(located->differing()) +
      " observables differ" +
      (fitted
           ? "; " + fitted->candidates[0].effect +
                 (fitted->candidates.size() > 1 ? " + " + fitted->candidates[1].effect : std::string()) +
                 " fitted, misfit on unused frames " + num(fitted->misfit_before) + " -> " + num(fitted->misfit_after)
           : std::string()) +
      "; " + std::to_string(simulations) + " simulations, " + num(std::round(wall)) + " s; results in " + o.out);
  return dem::Status::success();
}

}  // namespace diagnose
