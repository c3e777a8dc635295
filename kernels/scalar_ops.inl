// Scalar meanings of the kernel primitives, matching the vector instructions bit for bit
// (maxpd/minpd return the second operand when either is NaN or both are zero).
// Included inside an ISA-named namespace, like the kernels.
inline double vmax(double a, double b) { return a > b ? a : b; }
inline double vmin(double a, double b) { return a < b ? a : b; }
inline double vselect(bool m, double a, double b) { return m ? a : b; }
inline double vsqrt(double a) { return __builtin_sqrt(a); }  // no std:: inline (COMDAT) in ISA files

/// Lane policy of the reference path: one contact at a time.
struct ScalarPolicy {
  using V = double;
  using M = bool;
  static constexpr std::size_t width = 1;
  using I = std::uint32_t;
  static I load_index(const std::uint32_t* p) { return *p; }
  static I gather_index(const std::uint32_t* base, I idx) { return base[idx]; }
  static I scale_index(I idx, std::uint32_t k) { return idx * k; }
  static V gather(const double* base, I idx) { return base[idx]; }
  static void scatter(double* base, I idx, V v) { base[idx] = v; }
  static V broadcast(double x) { return x; }
  static V load(const double* p) { return *p; }
  static void store(double* p, V v) { *p = v; }
  static V from_lanes(const double* lanes) { return lanes[0]; }
  static void to_lanes(double* lanes, V v) { lanes[0] = v; }
  static bool any(M m) { return m; }
  static void mask_lanes(M m, double* lanes) { lanes[0] = m ? 1.0 : 0.0; }
  static std::uint64_t mask_bits(M m) { return m ? 1u : 0u; }
  static M is_nan(V v) { return !(v == v); }
};
