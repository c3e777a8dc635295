// The recording's camera on the simulation (issue 18, part 1): what camera.toml describes, looking
// at the model's particles, giving the same kind of numbers as the recording: every particle whose
// centre lies within the depth of view of the wall inside the sector (tracks), or those particles'
// velocities averaged in the interrogation windows of the field of view (PIV-like), with the
// recording's velocity noise added (sigma = abs + rel |component|, Gaussian, drawn in particle-id
// or window order from a seed, so a frame's noise depends on nothing but the seed and the frame).
#pragma once
#include <cstdint>

#include <dem/views.hpp>

#include "recording.hpp"

namespace diagnose {

class WallCamera {
 public:
  /// `z_offset` [m] is added to the model's z (stud tops at 0) to give the recording's z: the
  /// groove depth for z_zero = groove_floor, 0 for stud_tops. `piv_like`: windows (needs [piv]).
  /// `quarter_copies`: the particles are a quarter wedge's, each standing for itself and its three
  /// quarter-turn copies; the camera sees the first copy inside its sector (a sector of 90 degrees
  /// at most holds one but on its edges: record_model checks), as the track id | k << 30. Frame by
  /// frame that is the whole vessel; a track is not: when the engine folds a pellet back into the
  /// wedge its copy in the sector gets another k, so the track id changes mid-track (nothing in
  /// the diagnosis reads track ids).
  WallCamera(CameraSpec camera, double z_offset, std::uint64_t noise_seed, bool piv_like, bool quarter_copies = false);
  /// Frame number `k` (its time is the camera's) of the particles `p`.
  Frame observe(std::uint32_t k, const dem::ParticleView& p) const;
  /// The same frame without noise (the truth the noise is drawn around).
  Frame observe_exact(std::uint32_t k, const dem::ParticleView& p) const;
  const CameraSpec& camera() const { return cam_; }

 private:
  Frame look(std::uint32_t k, const dem::ParticleView& p, bool noisy) const;
  CameraSpec cam_;
  double z_offset_;
  std::uint64_t seed_;
  bool piv_like_;
  bool quarter_copies_;
};

/// A standard normal number from (seed, stream, index): counter-based (SplitMix64 + Box-Muller),
/// the same on every platform and standard library.
double standard_normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);
/// A uniform number in (0, 1) from (seed, stream, index), the same way.
double uniform_open(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace diagnose
