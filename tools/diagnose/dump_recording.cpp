#include "dump_recording.hpp"

#include <cmath>
#include <cstdio>

#include "liggghts_dump.hpp"
#include "wall_camera.hpp"

namespace diagnose {

dem::Result<Recording> record_from_liggghts_dump(const std::string& dump, const CameraSpec& camera,
                                                 const DumpRecordingOptions& o) {
  auto bad = [](const std::string& m) { return dem::Status::error(dem::StatusCode::invalid_parameter, m); };
  if (!(o.dt > 0) || !std::isfinite(o.dt)) return bad("the dump's time step must be > 0 s");
  auto frames = spheronizer::read_liggghts_dump(dump);
  if (!frames) return frames.status();
  if (frames->empty()) return bad(dump + ": no frames");
  const WallCamera cam(camera, o.z_offset, o.noise_seed, false);
  Recording r;
  r.camera = camera;
  r.kind = RecordingKind::tracks;
  r.has_depth = r.has_u_r = r.has_radius = r.has_track = true;
  r.frames.resize(camera.frames);
  std::size_t next = 0;  // the dump's frames are in time order: a forward scan
  for (std::uint32_t k = 0; k < camera.frames; ++k) {
    const double want = camera.frame_time(k);
    auto time_of = [&](std::size_t i) { return static_cast<double>((*frames)[i].timestep) * o.dt - o.t_plate_start; };
    while (next + 1 < frames->size() && time_of(next) < want - 0.5 * o.dt) ++next;
    if (std::abs(time_of(next) - want) > 0.5 * o.dt) {
      char b[256];
      std::snprintf(b, sizeof b,
                    "%s: camera frame %u at t = %.9g s has no dump frame (nearest: timestep %llu, t = %.9g s)",
                    dump.c_str(), k, want, static_cast<unsigned long long>((*frames)[next].timestep), time_of(next));
      return bad(b);
    }
    const auto& atoms = (*frames)[next].atoms;
    const std::size_t n = atoms.size();
    std::vector<std::uint32_t> id(n), material(n, 0);
    std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n), wx(n), wy(n), wz(n), rad(n), zero(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const spheronizer::DumpAtom& a = atoms[i];
      if (a.id > 0xffffffffull) return bad(dump + ": atom id " + std::to_string(a.id) + " beyond 2^32 - 1");
      id[i] = static_cast<std::uint32_t>(a.id);
      x[i] = a.position.x, y[i] = a.position.y, z[i] = a.position.z;
      vx[i] = a.velocity.x, vy[i] = a.velocity.y, vz[i] = a.velocity.z;
      wx[i] = a.angular_velocity.x, wy[i] = a.angular_velocity.y, wz[i] = a.angular_velocity.z;
      rad[i] = a.radius;
    }
    dem::ParticleView p{id, x, y, z, vx, vy, vz, wx, wy, wz, zero, zero, zero, rad, zero, material};
    r.frames[k] = cam.observe(k, p);
  }
  return r;
}

}  // namespace diagnose
