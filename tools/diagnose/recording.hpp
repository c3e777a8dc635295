// A recording of the spheronizer's wall (issue 18): what a camera looking through the wall saw,
// read from a folder: camera.toml (the process and the camera), and either tracks.csv (one row per
// seen particle per frame: particle tracking, PEPT) or piv/frame_NNNN.txt (one vector field per
// frame: PIVlab / OpenPIV style). Units are read from the column headers and converted to SI;
// everything the reader refuses names the file, the line and the reason.
//
// The recording's frame of reference: theta counter-clockwise from +x seen from above, the plate
// turning towards +theta; s the arc length along the wall from the sector's start; z the height
// above `z_zero` (the groove floor or the stud tops of the cross-hatch).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <dem/status.hpp>

namespace diagnose {

enum class ZZero { groove_floor, stud_tops };
enum class RecordingKind { tracks, piv };

/// camera.toml, in SI.
struct CameraSpec {
  std::string path;  ///< where it was read from (for messages)
  // [process]
  double rot_rpm = 0;       ///< plate speed [rpm]
  double load_g = 0;        ///< pellet mass [g]
  std::string plate_start;  ///< how the plate started (full speed from rest, or a ramp), as written
  double ramp_s = 0;        ///< the ramp's duration read from plate_start ("ramp 2 s"); 0: full speed from rest
  // [camera]
  double sector_from_deg = 0, sector_to_deg = 0;  ///< counter-clockwise from +x seen from above
  double wall_radius = 0;                         ///< [m]
  double depth_of_view = 0;                       ///< centres within this distance of the wall are seen [m]
  double frame_interval = 0;                      ///< [s]
  double first_frame = 0;                         ///< since the plate started [s]
  std::uint32_t frames = 0;
  ZZero z_zero = ZZero::groove_floor;
  double noise_abs = 0;      ///< velocity noise sigma = noise_abs + noise_rel |component| [m/s]
  double noise_rel = 0;      ///< [-]
  bool noise_known = false;  ///< both noise keys given
  // [piv] (only for piv/ recordings, or to run the model's camera PIV-like)
  bool has_piv = false;
  double window = 0;                  ///< interrogation window edge [m]
  double fov_s_lo = 0, fov_s_hi = 0;  ///< field of view along the wall [m]
  double fov_z_lo = 0, fov_z_hi = 0;  ///< and in height [m]
  std::uint32_t first_frame_number = 0;  ///< piv/frame_NNNN.txt is frame NNNN minus this (PIVlab counts from 1)

  double sector_rad() const;  ///< the sector's width [rad]
  double arc_length() const;  ///< the sector's arc along the wall [m]
  double frame_time(std::uint32_t k) const { return first_frame + frame_interval * static_cast<double>(k); }
};

/// One thing seen in a frame: a particle (tracks) or an interrogation window's vector (piv).
struct Seen {
  double s = 0, z = 0;                                       ///< [m], the recording's coordinates
  double u_theta = 0, u_z = 0;                               ///< [m/s]
  double depth = std::numeric_limits<double>::quiet_NaN();   ///< centre's distance from the wall [m], if given
  double u_r = std::numeric_limits<double>::quiet_NaN();     ///< radial velocity [m/s], if given
  double radius = std::numeric_limits<double>::quiet_NaN();  ///< [m], if given
  std::int64_t track = -1;                                   ///< track id, if given
};

struct Frame {
  double t = 0;  ///< since the plate started [s]
  std::vector<Seen> seen;
};

struct Recording {
  CameraSpec camera;
  RecordingKind kind = RecordingKind::tracks;
  std::string dir;
  std::vector<Frame> frames;  ///< camera.frames of them, in time order; a frame may be empty
  bool has_depth = false, has_u_r = false, has_radius = false, has_track = false;
};

/// Reads and checks camera.toml (keys, ranges, the sector, the field of view within the sector).
dem::Result<CameraSpec> read_camera(const std::string& path);

/// Reads a recording folder: camera.toml and tracks.csv or piv/frame_*.txt (not both).
dem::Result<Recording> read_recording(const std::string& dir);

/// A length, velocity or time unit's factor to SI, or a negative number if it is not one of the
/// accepted ones (length: m, cm, mm, um; velocity: m/s, cm/s, mm/s; time: s, ms).
double length_unit(const std::string& u);
double velocity_unit(const std::string& u);
double time_unit(const std::string& u);

/// The recording's checks that need the model: the camera's wall is the vessel's wall (within
/// 1 %), and what it sees lies below the lid. `vessel_radius` [m], `lid_height` [m] in the
/// recording's z (the model's lid height plus recording_z_offset).
dem::Status check_against_vessel(const CameraSpec& c, double vessel_radius, double lid_height);

/// Writes a recording folder (camera.toml and tracks.csv or piv/), for the generator and tests.
dem::Status write_recording(const Recording& r, const std::string& dir);

}  // namespace diagnose
