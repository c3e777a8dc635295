// Plain data handed from the core to the passes: raw pointers only (no std:: templates are
// instantiated in the per-ISA files, so no inline function can leak between ISAs at link time).
#pragma once
#include <cstddef>
#include <cstdint>

#include "contact_row_columns.hpp"
#include "laws/models.hpp"

// The per-batch helpers of the passes (a law part's equations, the kinematics, the row outputs)
// are always inlined into the row loop: called out of line, their batch arguments go through
// memory (seen at 6-9 % of REF's step when GCC stopped inlining them as the parts multiplied).
// Under AddressSanitizer (the sanitized and fuzz builds) they are left to the compiler: forced into
// every instantiation there, the instrumented kernel files took over 10 minutes each to compile.
#if defined(__SANITIZE_ADDRESS__)
#define DEM_KERNEL_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DEM_KERNEL_SANITIZED 1
#endif
#endif
#ifdef DEM_KERNEL_SANITIZED
#define DEM_KERNEL_INLINE inline
#define DEM_KERNEL_INLINE_CTOR
#else
#define DEM_KERNEL_INLINE [[gnu::always_inline]] inline
#define DEM_KERNEL_INLINE_CTOR [[gnu::always_inline]]
#endif
// One batch of rows (a law's whole arithmetic) is a function of its own, called from the row loop,
// as before the laws were split into parts (the pair law then executes 1.6 % more instructions
// than before the split: callgrind, avx2 path, BM_ContactForce).
#define DEM_BATCH_FUNCTION [[gnu::noinline]] inline

namespace dem::kernels {

/// One material pair's contact law, precomputed on the scalar side (sqrt and 1/e^2 done once);
/// doubles only, gathered by field name in the wide passes (law_field in kernels/laws/law_lanes.inl).
struct LawRecord {
  double k_load, k_unload, plastic_fraction;
  double damping_load, damping_unload;
  double k_tangential, inv_k_tangential, damping_tangential;
  double friction;
  // model hooke: kn = hooke_prefactor (R_eff^2 m_eff)^(1/5), the fifth root by Newton from
  // hooke_root_start; gamma = hooke_damping sqrt(m_eff kn)
  double hooke_prefactor, hooke_root_start, hooke_damping;
  // the other parts' fields (dem/contact_models.hpp: DEM_PART_RECORD_FIELDS)
#define DEM_RECORD_X(name, what) double name;
  DEM_PART_RECORD_FIELDS(DEM_RECORD_X)
#undef DEM_RECORD_X
};
inline constexpr std::size_t kLawFields = sizeof(LawRecord) / sizeof(double);

struct ParticleColumns {
  const double *pos_x, *pos_y, *pos_z, *vel_x, *vel_y, *vel_z, *omega_x, *omega_y, *omega_z;
  const double *radius, *mass;
};

/// Candidate slots: every pair (or particle-wall) within the search range, rebuilt with the
/// neighbour list. `row` is the slot's live contact, -1 when it is not touching.
struct CandidateColumns {
  const std::uint32_t *a, *b;  ///< particle indices; for wall slots b is the wall index
  std::int32_t* row;
  const std::uint32_t* law;  ///< index into the law table
};

/// Live contacts: one dense row per contact, in no particular order (every row's arithmetic is
/// independent of the others); the law's columns as contact_row_columns.hpp lists them.
struct ContactColumns {
  const std::uint32_t *a, *b, *law;
#define DEM_ROW_X(name, role, initial, what) double* name;
  DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
};

/// An analytic wall at the current time, all doubles so that the wide passes gather its fields:
/// `kind` 0 plane, 1 cylinder (inner side), 2 disk; `point` its reference point (plane point,
/// cylinder base, disk centre) moved by its velocity; `axis` its normal (plane, disk) or axis.
struct WallGeometry {
  double kind;
  double point[3];
  double axis[3];
  double radius, height;
  double angular_velocity;  ///< about `axis` [rad/s]
  double velocity[3];       ///< [m/s]
};
inline constexpr double kWallPlane = 0.0, kWallCylinder = 1.0, kWallDisk = 2.0;
/// Feature walls (hatched plates, meshes; kind >= this) have their own geometry pass.
inline constexpr double kWallFeatures = 3.0;

/// Filter over candidate slots [begin, end): a slot touching (overlap > 0) without a row begins
/// a contact; a slot with a row no longer touching ends it. Lists preallocated to (end - begin).
struct FilterArgs {
  ParticleColumns particles;
  CandidateColumns slots;
  const WallGeometry* walls;  ///< wall filters: indexed by the slot's b
  std::size_t begin, end;
  std::uint32_t* began;  ///< slots
  std::size_t n_began;
  std::uint32_t* ended;  ///< rows
  std::size_t n_ended;
  /// Laws whose contacts outlive the touch (liquid bridges): a live contact then ends only where
  /// the gap exceeds its law's bridge_rupture; null when no law of the world has one.
  const LawRecord* bridging_laws = nullptr;
  /// Pair filters: each slot's gap at the last rebuild (centre distance - r_a - r_b) and the most
  /// two particles can have closed a gap since (the two largest displacements' sum, with a
  /// rounding margin): a batch of slots none of which is live and all of whose gaps exceed it
  /// cannot touch, and is passed over. Null: every slot is tested.
  const double* gap_at_rebuild = nullptr;
  double closable = 0.0;
};

/// Contact law over live rows [begin, end).
struct LawArgs {
  ParticleColumns particles;
  ContactColumns rows;
  const LawRecord* laws;
  const WallGeometry* walls;  ///< wall laws: indexed by the row's b
  double dt;
  std::size_t begin, end;
  std::uint32_t model = kModel_walton_braun;      ///< the rows' contact model (laws/models.hpp)
  int hooke_iterations = 10;                      ///< Newton steps of the hooke law's fifth root
  std::uint32_t rolling_model = kRolling_none;    ///< the rows' rolling model (laws/models.hpp)
  std::uint32_t cohesion_model = kCohesion_none;  ///< the rows' cohesion model (laws/models.hpp)
  /// Per law index its models (pack_models), when the world's laws differ in them: the passes then
  /// run each run of rows with equal codes as one model (the three fields above are ignored). Null
  /// when every law has the same models (then the three fields give them).
  const std::uint32_t* law_models = nullptr;
};

/// v += dt/2 F/m, w += dt/2 T/I. With `new_forces` the force is first completed from this step's
/// contact sums: F = contact + m g (the form every path and the set-up use), and stored.
struct KickArgs {
  double *vel_x, *vel_y, *vel_z, *omega_x, *omega_y, *omega_z;
  double *force_x, *force_y, *force_z;
  const double *contact_x, *contact_y, *contact_z, *mass;
  const double *torque_x, *torque_y, *torque_z, *inv_mass, *inv_inertia;
  double gravity[3];
  double half_dt;
  bool new_forces;
  std::size_t begin, end;
};

struct DriftArgs {
  double *pos_x, *pos_y, *pos_z;
  const double *vel_x, *vel_y, *vel_z, *ref_x, *ref_y, *ref_z;
  double dt;
  double lo[3], hi[3];  ///< domain box
  std::size_t begin, end;
  /// when `turn_reference`, displacements are measured from the reference positions moved
  /// rigidly, x_ref -> reference_shift + reference_turn x_ref (row-major 3x3): the skin frame
  bool turn_reference = false;
  double reference_turn[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double reference_shift[3] = {0, 0, 0};
  /// out (if set): the second largest |x - x_ref|^2 of the range (of another particle than the
  /// largest, which drift returns): the rebuild's trigger is the two largest displacements' sum
  double* second_largest = nullptr;
};

/// Candidate search of one wall over particles [begin, end): indices of those with
/// overlap > -margin (margin widens finite walls too) go to `out`; returns their number.
struct WallCandidateArgs {
  ParticleColumns particles;
  const WallGeometry* wall;
  double margin;
  std::size_t begin, end;
  std::uint32_t* out;
};

/// Candidate pairs of the neighbour search between two ranges of particles that are contiguous in
/// memory (a cell and a row of cells): i in [i_begin, i_end) against j in [j_begin, j_end), or
/// against j in (i, i_end) when `same_range` (a cell with itself). A pair whose centres are closer
/// than r_i + r_j + extra is appended at out_a/out_b[count ...], a being the one of lower stable id,
/// in (i, j) ascending order; returns the new count. The caller leaves room for every pair.
struct PairCandidateArgs {
  const double *pos_x, *pos_y, *pos_z, *radius;
  const std::uint32_t* id;  ///< stable ids
  double extra;
  std::uint32_t i_begin, i_end, j_begin, j_end;
  bool same_range;
  std::uint32_t *out_a, *out_b;
  std::size_t count;
  /// out (if set): each candidate's gap, centre distance - r_a - r_b [m]
  double* out_gap = nullptr;
};

/// One implementation of every pass, for one instruction set.
struct KernelTable {
  const char* name;
  void (*pair_filter)(FilterArgs&);
  void (*pair_law)(const LawArgs&);
  void (*wall_filter)(FilterArgs&);
  void (*wall_law)(const LawArgs&);
  bool (*kick)(const KickArgs&);  ///< true if a velocity became non-finite
  /// x += dt v; returns max |x - x_ref|^2 over the range, +inf if a centre left the domain.
  double (*drift)(const DriftArgs&);
  std::size_t (*wall_candidates)(const WallCandidateArgs&);
  /// Contact law of surface rows whose geometry (overlap, normal, surface velocity) is given.
  void (*surface_law)(const LawArgs&);
  std::size_t (*pair_candidates)(const PairCandidateArgs&);
  /// Rolling resistance of rows the law has evaluated (LawArgs::rolling_model): adds its torque
  /// to the rows' torques. Pairs, and particle-wall rows (analytic walls and surfaces alike).
  void (*pair_rolling)(const LawArgs&);
  void (*wall_rolling)(const LawArgs&);
};

/// Signed overlap of a sphere with a wall (> 0 touching) and the unit normal particle -> wall;
/// `margin` widens the wall's finite extent (used to find candidates). Reference arithmetic.
struct WallTouch {
  double overlap;
  double nx, ny, nz;
};
WallTouch wall_touch_reference(const WallGeometry& w, double x, double y, double z, double r, double margin);

}  // namespace dem::kernels
