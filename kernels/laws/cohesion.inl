// Cohesion parts, as LIGGGHTS 3.8 defines them (cohesion_model_sjkr.h, cohesion_model_sjkr2.h;
// default tangential_reduce off): a normal force F_coh = -k A, k the cohesion energy density
// [J/m^3] and A a contact area from the overlap, added to the normal force after the tangential
// part (so the Coulomb limit and the rolling limit see the normal part's F_n alone), applied in
// full while the spheres overlap, also where the normal part's force is 0; nothing before touch.
//   sjkr,  pair: A = pi a^2, a the radius of the two spheres' intersection circle,
//               A = -pi/4 (d - r_a - r_b)(d + r_a - r_b)(d - r_a + r_b)(d + r_a + r_b) / d^2,
//               d = r_a + r_b - delta the centre distance (equal spheres: pi (R delta - delta^2/4))
//          wall: A = pi (r^2 - d^2) = pi (2 r delta - delta^2), d = r - delta
//   sjkr2, pair: A = 2 pi (2 r_a r_b / (r_a + r_b)) delta = 4 pi R* delta
//          wall: A = 2 pi r delta (LIGGGHTS': half the pair formula's large-radius limit)
// Host side: core/src/laws/cohesion.cpp.

template <class V>
DEM_KERNEL_INLINE V sjkr_area(const V ra, const V rb, const V overlap, const bool pair) {
  const V pi(3.14159265358979323846);
  if (pair) {
    const V d = ra + rb - overlap;
    return V(-0.25) * pi * ((d - ra - rb) * (d + ra - rb) * (d - ra + rb) * (d + ra + rb)) / (d * d);
  }
  return pi * (V(2.0) * ra * overlap - overlap * overlap);
}

template <class V>
DEM_KERNEL_INLINE V sjkr2_area(const V ra, const V rb, const V overlap, const bool pair) {
  const V pi(3.14159265358979323846);
  if (pair) return V(2.0) * pi * (V(2.0) * ra * rb / (ra + rb)) * overlap;
  return V(2.0) * pi * ra * overlap;
}

// adapters: `force` gives F_coh (<= 0, attractive) for the lanes' laws
#define DEM_COHESION_PART(Name, area)                                                                    \
  struct Name {                                                                                          \
    static constexpr bool acts = true;                                                                   \
    template <class P, bool Pair>                                                                        \
    DEM_KERNEL_INLINE static typename P::V force(const LawRecord* laws, const typename P::I& lw,         \
                                                 const ContactKinematics<typename P::V>& k) {            \
      const typename P::V energy_density = law_field<P>(laws, &LawRecord::cohesion_energy_density, lw);  \
      const typename P::V zero(0.0);                                                                     \
      return vselect(k.overlap > zero, zero - energy_density * area(k.ra, k.rb, k.overlap, Pair), zero); \
    }                                                                                                    \
  };
DEM_COHESION_PART(SjkrCohesion, sjkr_area)
DEM_COHESION_PART(Sjkr2Cohesion, sjkr2_area)
#undef DEM_COHESION_PART
struct NoCohesion {
  static constexpr bool acts = false;
  template <class P, bool Pair>
  DEM_KERNEL_INLINE static typename P::V force(const LawRecord*, const typename P::I&,
                                               const ContactKinematics<typename P::V>&) {
    return typename P::V(0.0);
  }
};

// each code's adapter (dem/contact_models.hpp lists the codes)
template <>
struct CohesionPart<::dem::kernels::kCohesion_none> {
  using type = NoCohesion;
};
template <>
struct CohesionPart<::dem::kernels::kCohesion_sjkr> {
  using type = SjkrCohesion;
};
template <>
struct CohesionPart<::dem::kernels::kCohesion_sjkr2> {
  using type = Sjkr2Cohesion;
};
