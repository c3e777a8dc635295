// The recording's camera on a simulation of the recording's process (issue 18, part 1): the model
// (a `spheronizer run` configuration) with the recording's plate speed, load and start, run from
// filling through settling to the camera's frames, which are taken at the recording's own times
// since the plate started.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "config.hpp"
#include "recording.hpp"

namespace diagnose {

/// Sets the recording's process (ROT, LOAD, the plate's ramp) on the model's configuration;
/// returns one line per value that differed ("ROT 1000 rpm in the model, 750 rpm in the recording: the recording's").
std::vector<std::string> apply_recording_process(spheronizer::Config& c, const CameraSpec& cam);

/// Where the recording's z = 0 lies in the model's frame (stud tops at z = 0): the groove depth
/// below for z_zero = groove_floor on a cross-hatched plate (analytic, or STL with its dz), 0 on a
/// flat plate or with z_zero = stud_tops. Added to the model's z.
double recording_z_offset(const spheronizer::Config& c, const CameraSpec& cam);

struct ModelRecordingOptions {
  std::uint64_t noise_seed = 1;                      ///< the camera's noise (with the recording's stated sigma)
  bool piv_like = false;                             ///< windows as the recording's [piv] (a piv/ recording)
  std::function<void(const std::string&)> progress;  ///< progress lines with ETA (may be empty)
  /// >= 0: take the frames from this time after the plate's start instead of camera.first_frame_s
  /// (a branch from a spun-up state of a steady flow; the frames keep the camera's time labels)
  double frames_from_s = -1.0;
  /// write the state (write_spun_up_state) here when the first frame is taken ("" : not)
  std::string save_state;
};

struct ModelRecording {
  Recording recording;
  std::uint64_t lost_particles = 0;
  std::uint64_t particles = 0;
  double wall_time_s = 0;
};

/// Fills (seed c.seed) or loads c.initial_state, settles c.settle_s on the static plate, starts
/// the plate, and records camera.frames frames at camera.first_frame_s + k * frame_interval_s
/// after the start (each the step nearest that time).
dem::Result<ModelRecording> record_model(const spheronizer::Config& c, const CameraSpec& cam,
                                         const ModelRecordingOptions& o);

}  // namespace diagnose

namespace diagnose {

/// A model recording as bytes and back (the ranks of `mpirun` pass their simulations' results so):
/// every number bit for bit. `camera` is the recording's camera (not in the bytes).
std::string model_recording_bytes(const ModelRecording& m);
dem::Result<ModelRecording> model_recording_from_bytes(const std::string& bytes, const CameraSpec& camera);

}  // namespace diagnose
