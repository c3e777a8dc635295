// A recording made from another engine's frames (issue 18's proof on flows this engine did not
// make): LIGGGHTS dump frames (`dump ... custom N FILE id x y z vx vy vz ... radius`, units si)
// seen through the same wall camera and noise as the model, as a recording folder the diagnosis
// reads like any other.
#pragma once
#include <cstdint>
#include <string>

#include <dem/status.hpp>

#include "recording.hpp"

namespace diagnose {

struct DumpRecordingOptions {
  double dt = 0;             ///< the dump's time step [s]: a frame's time is its timestep times dt
  double t_plate_start = 0;  ///< the time at which the plate started [s], in the dump's clock
  double z_offset = 0;       ///< added to the dump's z to give the recording's z [m]
  std::uint64_t noise_seed = 1;
};

/// The camera's frames from the dump: frame k is the dump frame whose time (timestep * dt -
/// t_plate_start) lies within half a step of camera.frame_time(k); a frame the dump lacks is an
/// error naming its time and the dump's nearest.
dem::Result<Recording> record_from_liggghts_dump(const std::string& dump, const CameraSpec& camera,
                                                 const DumpRecordingOptions& o);

}  // namespace diagnose
