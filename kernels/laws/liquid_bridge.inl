// Liquid bridge between wet pellets: a cohesion model that acts from first touch until the gap S
// between the surfaces exceeds the rupture distance (the filter keeps the contact so long), in
// the normal direction, after the tangential part (which sees the normal part's force alone).
//   capillary force, Willett et al. (2000) closed form for equal spheres of radius R, with
//   R = 2 R* (Derjaguin; a wall: R* = r):
//     F_cap = -2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2),  S+ = (S / 2) sqrt(R / V)
//     (touching, S = 0: the largest pull, 4 pi R* gamma cos(theta))
//   rupture, Lian et al. (1993): S_c = (1 + theta / 2) V^(1/3)
//   viscous force (optional), lubrication between spheres (Adams & Perchard 1985; Pitois et al.
//     2000): F_vis = 6 pi eta R*^2 v_n / max(S, S_min), repulsive while approaching
// V the bridge volume [m^3], gamma the surface tension [N/m], theta the contact angle [rad],
// eta the liquid's viscosity [Pa s], S_min the smallest gap of the viscous term (asperities) [m].
// Host side: core/src/laws/cohesion.cpp.

struct LiquidBridgeCohesion {
  static constexpr bool acts = true;
  template <class P, bool Pair>
  DEM_KERNEL_INLINE static typename P::V force(const LawRecord* laws, const typename P::I& lw,
                                               const ContactKinematics<typename P::V>& k) {
    using V = typename P::V;
    const V zero(0.0);
    const V tension = law_field<P>(laws, &LawRecord::bridge_tension, lw);
    const V inv_volume = law_field<P>(laws, &LawRecord::bridge_inv_volume, lw);
    const V viscous = law_field<P>(laws, &LawRecord::bridge_viscous, lw);
    const V min_gap = law_field<P>(laws, &LawRecord::bridge_min_gap, lw);
    const V r_star = Pair ? k.ra * k.rb / (k.ra + k.rb) : k.ra;
    const V gap = vmax(zero - k.overlap, zero);
    const V s_plus = V(0.5) * gap * vsqrt(V(2.0) * r_star * inv_volume);
    const V capillary = zero - tension * r_star / (V(1.0) + V(2.1) * s_plus + V(10.0) * s_plus * s_plus);
    const V vn = k.vx * k.nx + k.vy * k.ny + k.vz * k.nz;
    return capillary + viscous * r_star * r_star * vn / vmax(gap, min_gap);
  }
};
template <>
struct CohesionPart<::dem::kernels::kCohesion_liquid_bridge> {
  using type = LiquidBridgeCohesion;
};
