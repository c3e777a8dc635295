// The model codes and names of the kernels and the host, made from the one list of the law parts
// (core/include/dem/contact_models.hpp). Each part file maps its code to its adapter struct
// (ContactModelParts, RollingPart, CohesionPart in kernels/laws/law_lanes.inl); the law passes'
// dispatch runs over these lists (contact_passes.inl). ContactModel, RollingModel and CohesionModel
// (dem/config.hpp) are made from the same lists.
#pragma once
#include <cstdint>

#include "dem/contact_models.hpp"

namespace dem::kernels {
enum CohesionCode : unsigned {
#define DEM_COHESION_X(name) kCohesion_##name,
  DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X
      kCohesionModels
};
inline constexpr const char* kCohesionNames[kCohesionModels] = {
#define DEM_COHESION_X(name) #name,
    DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X
};
enum RollingCode : unsigned {
#define DEM_ROLLING_X(name) kRolling_##name,
  DEM_ROLLING_MODELS(DEM_ROLLING_X)
#undef DEM_ROLLING_X
      kRollingModels
};
inline constexpr const char* kRollingNames[kRollingModels] = {
#define DEM_ROLLING_X(name) #name,
    DEM_ROLLING_MODELS(DEM_ROLLING_X)
#undef DEM_ROLLING_X
};

/// A law's three models in one code (LawArgs::law_models): the contact model, its cohesion and its
/// rolling model; rows are grouped by it, and a law pass runs one instantiation per run of rows.
inline constexpr std::uint32_t pack_models(std::uint32_t model, std::uint32_t cohesion, std::uint32_t rolling) {
  return model | cohesion << 8 | rolling << 16;
}
inline constexpr std::uint32_t packed_contact_model(std::uint32_t code) { return code & 0xffu; }
inline constexpr std::uint32_t packed_cohesion_model(std::uint32_t code) { return code >> 8 & 0xffu; }
inline constexpr std::uint32_t packed_rolling_model(std::uint32_t code) { return code >> 16 & 0xffu; }

enum ModelCode : unsigned {
#define DEM_MODEL_X(name) kModel_##name,
  DEM_CONTACT_MODELS(DEM_MODEL_X)
#undef DEM_MODEL_X
      kModels
};
inline constexpr const char* kModelNames[kModels] = {
#define DEM_MODEL_X(name) #name,
    DEM_CONTACT_MODELS(DEM_MODEL_X)
#undef DEM_MODEL_X
};
}  // namespace dem::kernels
