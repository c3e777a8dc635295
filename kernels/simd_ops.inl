// Vector meanings of the kernel primitives for xsimd::batch<double, A>, matching scalar_ops.inl
// bit for bit: max/min are written as compare + select (not maxpd), like the scalar versions.
// Included inside an ISA-named namespace after <xsimd/xsimd.hpp>.
template <class A>
inline xsimd::batch<double, A> vmax(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b) {
  return xsimd::select(a > b, a, b);
}
template <class A>
inline xsimd::batch<double, A> vmin(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b) {
  return xsimd::select(a < b, a, b);
}
template <class A>
inline xsimd::batch<double, A> vselect(const xsimd::batch_bool<double, A>& m, const xsimd::batch<double, A>& a,
                                       const xsimd::batch<double, A>& b) {
  return xsimd::select(m, a, b);
}
template <class A>
inline xsimd::batch<double, A> vsqrt(const xsimd::batch<double, A>& a) {
  // AVX-512: the same vsqrtpd on all lanes, merged into a zeroed source (GCC 12's
  // _mm512_sqrt_pd passes an uninitialised one, which -Wall reports at every inlined call)
  if constexpr (xsimd::batch<double, A>::size == 8)
    return xsimd::batch<double, A>(_mm512_mask_sqrt_pd(_mm512_setzero_pd(), static_cast<__mmask8>(0xFF), a));
  else
    return xsimd::sqrt(a);
}

struct IndexPair {
  std::uint32_t v[2];
};

/// The index register of a width (a specialisation, not std::conditional_t: an intrinsic vector
/// type as a template argument loses its attributes, which GCC warns about).
template <std::size_t W>
struct IndexLanes {
  using type = IndexPair;
};
template <>
struct IndexLanes<4> {
  using type = __m128i;
};
template <>
struct IndexLanes<8> {
  using type = __m256i;
};

/// Lane policy of the wide paths: W doubles per batch, W 32-bit indices in I. Gathers and
/// scatters use the hardware instructions where the ISA has them (xsimd 8.1's batch::gather is
/// emulated and wants 64-bit indices); building a vector from scalar stores would stall on store
/// forwarding. Padded tail lanes repeat the last slot, so they compute and store the same bits.
template <class A>
struct BatchPolicy {
  using V = xsimd::batch<double, A>;
  using M = xsimd::batch_bool<double, A>;
  static constexpr std::size_t width = V::size;
  using I = typename IndexLanes<width>::type;

  static I load_index(const std::uint32_t* p) {
    if constexpr (width == 8)
      return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
    else if constexpr (width == 4)
      return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    else
      return IndexPair{{p[0], p[1]}};
  }
  /// base[idx[l]] of 32-bit values
  static I gather_index(const std::uint32_t* base, const I& idx) {
    if constexpr (width == 8)
      return _mm256_i32gather_epi32(reinterpret_cast<const int*>(base), idx, 4);
    else if constexpr (width == 4)
      return _mm_i32gather_epi32(reinterpret_cast<const int*>(base), idx, 4);
    else
      return IndexPair{{base[idx.v[0]], base[idx.v[1]]}};
  }
  static I scale_index(const I& idx, std::uint32_t k) {
    if constexpr (width == 8)
      return _mm256_mullo_epi32(idx, _mm256_set1_epi32(static_cast<int>(k)));
    else if constexpr (width == 4)
      return _mm_mullo_epi32(idx, _mm_set1_epi32(static_cast<int>(k)));
    else
      return IndexPair{{idx.v[0] * k, idx.v[1] * k}};
  }
  static V gather(const double* base, const I& idx) {
    if constexpr (width == 8) {
      // the masked form with a zeroed source: all eight lanes are gathered (the same bits as
      // _mm512_i32gather_pd), and GCC 12's header no longer reads an uninitialised register
      return V(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), static_cast<__mmask8>(0xFF), idx, base, 8));
    } else if constexpr (width == 4) {
      alignas(16) std::uint32_t at[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(at), idx);
      return V(_mm256_set_pd(base[at[3]], base[at[2]], base[at[1]], base[at[0]]));
    } else {
      return V(_mm_set_pd(base[idx.v[1]], base[idx.v[0]]));
    }
  }
  static void scatter(double* base, const I& idx, const V& v) {
    if constexpr (width == 8) {
      _mm512_i32scatter_pd(base, idx, v, 8);
    } else {
      alignas(64) double lanes[width];
      alignas(64) std::uint32_t at[width < 4 ? 4 : width];
      v.store_aligned(lanes);
      if constexpr (width == 4)
        _mm_store_si128(reinterpret_cast<__m128i*>(at), idx);
      else
        at[0] = idx.v[0], at[1] = idx.v[1];
      for (std::size_t l = 0; l < width; ++l) base[at[l]] = lanes[l];
    }
  }
  static V broadcast(double x) { return V(x); }
  static V load(const double* p) { return V::load_unaligned(p); }
  static void store(double* p, const V& v) { v.store_unaligned(p); }
  static V from_lanes(const double* lanes) { return V::load_aligned(lanes); }
  static void to_lanes(double* lanes, const V& v) { v.store_aligned(lanes); }
  static bool any(const M& m) { return xsimd::any(m); }
  static void mask_lanes(const M& m, double* lanes) { xsimd::select(m, V(1.0), V(0.0)).store_aligned(lanes); }
  /// bit l set for each true lane l
  static std::uint64_t mask_bits(const M& m) {
    if constexpr (width == 8)
      return static_cast<std::uint64_t>(static_cast<__mmask8>(m));
    else if constexpr (width == 4)
      return static_cast<std::uint64_t>(_mm256_movemask_pd(static_cast<__m256d>(m)));
    else
      return static_cast<std::uint64_t>(_mm_movemask_pd(static_cast<__m128d>(m)));
  }
  // not v != v: AVX compares with _CMP_NEQ_OQ (false for NaN), SSE2 cmpneq is unordered (true)
  static M is_nan(const V& v) { return !(v == v); }
};
