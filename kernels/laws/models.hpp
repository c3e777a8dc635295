// The contact models, listed once. A model is composed of parts (kernels/laws/*.inl, each part's
// equations; core/src/laws/*.cpp, each model's host side: validation, its law record, its stiffest
// mode for the time step). This list drives the law passes' dispatch (contact_passes.inl), the
// model codes the core hands over (pass_args.hpp), and the names of ContactModel
// (core/include/dem/config.hpp, checked against this list) and of the configuration.
//
// X(name, normal part, tangential part): the parts are the adapter structs at the end of each
// part's file.
#pragma once
#include <cstdint>

#define DEM_CONTACT_MODELS(X)                                 \
  X(walton_braun, WaltonBraunNormal, CundallStrackTangential) \
  X(hooke, HookeNormal, HistoryTangential)

// The rolling-resistance models (a pass after the law, kernels/laws/rolling.inl), X(name, part);
// `none` runs no pass. RollingModel in config.hpp follows this list.
#define DEM_ROLLING_MODELS(X) \
  X(none, NoRolling)          \
  X(cdt, CdtRolling)          \
  X(epsd, EpsdRolling)        \
  X(epsd2, Epsd2Rolling)

// The cohesion models (a part of the law after the tangential one, kernels/laws/cohesion.inl),
// X(name, part); each contact model is instantiated with each. CohesionModel in config.hpp
// follows this list.
#define DEM_COHESION_MODELS(X) \
  X(none, NoCohesion)          \
  X(sjkr, SjkrCohesion)        \
  X(sjkr2, Sjkr2Cohesion)      \
  X(liquid_bridge, LiquidBridgeCohesion)

namespace dem::kernels {
enum CohesionCode : unsigned {
#define DEM_COHESION_X(name, part) kCohesion_##name,
  DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X
      kCohesionModels
};
inline constexpr const char* kCohesionNames[kCohesionModels] = {
#define DEM_COHESION_X(name, part) #name,
    DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X
};
enum RollingCode : unsigned {
#define DEM_ROLLING_X(name, part) kRolling_##name,
  DEM_ROLLING_MODELS(DEM_ROLLING_X)
#undef DEM_ROLLING_X
      kRollingModels
};
inline constexpr const char* kRollingNames[kRollingModels] = {
#define DEM_ROLLING_X(name, part) #name,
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
#define DEM_MODEL_X(name, normal, tangential) kModel_##name,
  DEM_CONTACT_MODELS(DEM_MODEL_X)
#undef DEM_MODEL_X
      kModels
};
inline constexpr const char* kModelNames[kModels] = {
#define DEM_MODEL_X(name, normal, tangential) #name,
    DEM_CONTACT_MODELS(DEM_MODEL_X)
#undef DEM_MODEL_X
};
}  // namespace dem::kernels
