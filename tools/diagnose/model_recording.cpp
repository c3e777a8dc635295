#include "model_recording.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atomic_file.hpp"
#include "run.hpp"
#include "wall_camera.hpp"

namespace diagnose {
namespace {
std::string fmt(double v) { return dem_tools::shortest_decimal(v); }
}  // namespace

std::vector<std::string> apply_recording_process(spheronizer::Config& c, const CameraSpec& cam) {
  std::vector<std::string> out;
  if (c.plate_rpm != cam.rot_rpm)
    out.push_back("ROT " + fmt(c.plate_rpm) + " rpm in the model, " + fmt(cam.rot_rpm) +
                  " rpm in the recording: the recording's");
  if (std::abs(1e3 * c.load_kg - cam.load_g) > 1e-9)
    out.push_back("LOAD " + fmt(1e3 * c.load_kg) + " g in the model, " + fmt(cam.load_g) +
                  " g in the recording: the recording's");
  if (c.ramp_s != cam.ramp_s)
    out.push_back("plate start: " + (c.ramp_s > 0 ? "a " + fmt(c.ramp_s) + " s ramp" : std::string("full speed")) +
                  " in the model, '" + cam.plate_start + "' in the recording: the recording's");
  c.plate_rpm = cam.rot_rpm;
  c.load_kg = 1e-3 * cam.load_g;
  c.ramp_s = cam.ramp_s;
  return out;
}

double recording_z_offset(const spheronizer::Config& c, const CameraSpec& cam) {
  if (cam.z_zero == ZZero::stud_tops) return 0.0;
  switch (c.plate) {
    case spheronizer::PlateKind::hatched:
      return c.groove_depth;
    case spheronizer::PlateKind::stl:
      return -c.plate_stl_dz;
    default:
      return 0.0;
  }
}

dem::Result<ModelRecording> record_model(const spheronizer::Config& c, const CameraSpec& cam,
                                         const ModelRecordingOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto say = [&](const std::string& m) {
    if (o.progress) o.progress(m);
  };
  if (auto s = check_against_vessel(cam, c.vessel_radius, c.lid_height + recording_z_offset(c, cam)); !s.ok()) return s;
  if (o.piv_like && !cam.has_piv)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              cam.path + ": a PIV-like camera needs the [piv] table");
  // a wedge's pellet stands for four; the camera sees the copy in its sector, one at most
  if (c.quarter_wedge && !(cam.sector_to_deg - cam.sector_from_deg <= 90.0))
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "key 'geometry.quarter_wedge': the recording's camera sector_deg = [" +
                                  fmt(cam.sector_from_deg) + ", " + fmt(cam.sector_to_deg) + "] (" + cam.path +
                                  ") must span 90 degrees at most in the quarter wedge (set it to 0 to "
                                  "run the whole vessel)");
  auto built = spheronizer::build_vessel(c);
  if (!built) return built.status();
  spheronizer::Vessel v = std::move(built).value();
  dem::World& w = v.world;
  if (dem::Status s = c.initial_state.empty() ? spheronizer::fill(v, c) : spheronizer::load_initial_state(v, c, say);
      !s.ok())
    return s;
  if (const dem::StepStatus s0 = w.advance_steps(0); !s0.ok()) return s0.status;
  const double dt = w.time_step();
  auto steps_of = [&](double seconds) { return static_cast<std::uint64_t>(std::llround(seconds / dt)); };
  ModelRecording out;
  out.particles = w.particles().size();
  const double omega = c.plate_rpm * 2.0 * M_PI / 60.0;
  const std::uint64_t settle = steps_of(c.settle_s);
  const double t_first = o.frames_from_s >= 0 ? o.frames_from_s : cam.first_frame;
  auto frame_step = [&](std::uint32_t k) {
    return settle + steps_of(t_first + cam.frame_interval * static_cast<double>(k));
  };
  const std::uint64_t last_frame = frame_step(cam.frames - 1);
  // the plate: at rest while settling, then at full speed, or ramped up in steps every 100 steps
  const std::uint64_t ramp = c.ramp_s > 0 ? std::max<std::uint64_t>(1, steps_of(c.ramp_s)) : 0;
  auto omega_at = [&](std::uint64_t step) {
    if (step < settle) return 0.0;
    if (ramp == 0) return omega;
    const std::uint64_t k = (step - settle) / 100;
    return omega * std::min(1.0, static_cast<double>(100 * k) / static_cast<double>(ramp));
  };
  auto last_report = Clock::now();
  double omega_set = -1;
  auto advance_to = [&](std::uint64_t target) -> dem::Status {
    while (w.step() < target) {
      if (const double om = omega_at(w.step()); om != omega_set) {
        if (auto s = w.set_wall_angular_velocity(v.plate, om); !s.ok()) return s;
        omega_set = om;
      }
      std::uint64_t chunk = std::min<std::uint64_t>(target - w.step(), 2000);
      if (w.step() < settle)
        chunk = std::min(chunk, settle - w.step());
      else if (ramp && w.step() - settle < ramp)
        chunk = std::min<std::uint64_t>(chunk, 100 - (w.step() - settle) % 100);
      const dem::StepStatus s = w.advance_steps(chunk);
      out.lost_particles += s.lost_particles;
      if (!s.ok()) return s.status;
      const auto now = Clock::now();
      if (o.progress && now - last_report > std::chrono::seconds(10)) {
        last_report = now;
        const double spent = std::chrono::duration<double>(now - t0).count();
        const double left = spent * static_cast<double>(last_frame - w.step()) /
                            static_cast<double>(std::max<std::uint64_t>(w.step(), 1));
        const char* phase = w.step() < settle ? "settling" : w.step() < frame_step(0) ? "spin-up" : "frames";
        char b[160];
        std::snprintf(b, sizeof b, "  %s: t = %.3f s of %.3f s, ETA %.0f s", phase, w.time(),
                      static_cast<double>(last_frame) * dt, left);
        say(b);
      }
    }
    return dem::Status::success();
  };
  const WallCamera camera(cam, recording_z_offset(c, cam), o.noise_seed, o.piv_like, c.quarter_wedge);
  Recording& r = out.recording;
  r.camera = cam;
  r.kind = o.piv_like ? RecordingKind::piv : RecordingKind::tracks;
  r.has_depth = r.has_u_r = r.has_radius = r.has_track = !o.piv_like;
  r.frames.resize(cam.frames);
  for (std::uint32_t k = 0; k < cam.frames; ++k) {
    if (auto s = advance_to(frame_step(k)); !s.ok()) return s;
    if (k == 0 && !o.save_state.empty())
      if (auto s = spheronizer::write_spun_up_state(o.save_state, v); !s.ok()) return s;
    r.frames[k] = camera.observe(k, w.particles());
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace diagnose

namespace diagnose {
namespace {

template <class T>
void put(std::string& b, const T& v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof v);
}

struct Reader {
  const std::string& b;
  std::size_t at = 0;
  bool ok = true;
  template <class T>
  T get() {
    T v{};
    if (at + sizeof v > b.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, b.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
};

}  // namespace

std::string model_recording_bytes(const ModelRecording& m) {
  std::string b;
  const Recording& r = m.recording;
  put(b, m.lost_particles);
  put(b, m.particles);
  put(b, m.wall_time_s);
  put(b, static_cast<std::uint8_t>(r.kind == RecordingKind::piv));
  for (bool f : {r.has_depth, r.has_u_r, r.has_radius, r.has_track}) put(b, static_cast<std::uint8_t>(f));
  put(b, static_cast<std::uint64_t>(r.frames.size()));
  for (const Frame& f : r.frames) {
    put(b, f.t);
    put(b, static_cast<std::uint64_t>(f.seen.size()));
    for (const Seen& s : f.seen) {
      for (double v : {s.s, s.z, s.u_theta, s.u_z, s.depth, s.u_r, s.radius}) put(b, v);
      put(b, s.track);
    }
  }
  return b;
}

dem::Result<ModelRecording> model_recording_from_bytes(const std::string& bytes, const CameraSpec& camera) {
  Reader in{bytes};
  ModelRecording m;
  Recording& r = m.recording;
  r.camera = camera;
  m.lost_particles = in.get<std::uint64_t>();
  m.particles = in.get<std::uint64_t>();
  m.wall_time_s = in.get<double>();
  r.kind = in.get<std::uint8_t>() ? RecordingKind::piv : RecordingKind::tracks;
  for (bool* f : {&r.has_depth, &r.has_u_r, &r.has_radius, &r.has_track}) *f = in.get<std::uint8_t>() != 0;
  const std::uint64_t frames = in.get<std::uint64_t>();
  if (!in.ok || frames > bytes.size()) in.ok = false;
  for (std::uint64_t k = 0; in.ok && k < frames; ++k) {
    Frame f;
    f.t = in.get<double>();
    const std::uint64_t n = in.get<std::uint64_t>();
    if (!in.ok || n > bytes.size()) break;
    f.seen.resize(n);
    for (Seen& s : f.seen) {
      for (double* v : {&s.s, &s.z, &s.u_theta, &s.u_z, &s.depth, &s.u_r, &s.radius}) *v = in.get<double>();
      s.track = in.get<std::int64_t>();
    }
    r.frames.push_back(std::move(f));
  }
  if (!in.ok || in.at != bytes.size() || r.frames.size() != frames)
    return dem::Status::error(dem::StatusCode::invalid_parameter,
                              "a simulation's result passed between ranks is cut short or malformed (" +
                                  std::to_string(bytes.size()) + " bytes)");
  return m;
}

}  // namespace diagnose
