// Rolling-resistance parts, as LIGGGHTS 3.8 defines them (rolling_model_cdt.h, _epsd.h, _epsd2.h;
// default settings: torsionTorque off). They run as a pass after the law, on the rows the law has
// evaluated, and add a torque of their own; they read the relative spin, the normal, the overlap
// and what the normal and tangential parts left in the row (F_n, the elastic F_n, kn, kt).
//   wr = w_a - w_b (pairs: the spins as they are); a wall: wr = w_a (r - delta/2)/(r - delta),
//        the wall's own spin not subtracted (LIGGGHTS' surface model)
//   R* = r_a r_b/(r_a + r_b), a wall: r_a; x_t = x - (x . n) n (the torsion part removed)
//   the torque T is parallel to wr: a gets -T, b gets +T (a wall only acts on a)
// cdt (constant directional torque):  T = mu_r F_el R* wr/|wr| (0 where wr = 0), then T_t;
//   F_el = the normal force without its dashpot (LIGGGHTS' kn delta; Walton-Braun: F_ep)
// epsd (Ai et al. 2011, elastic-plastic spring-dashpot): w_t = (wr)_t, kr = 2.25 kn mu_r^2 R*^2,
//   M = M_old + kr dt w_t; if |M| > M_max = mu_r R* |F_n|: M scaled to M_max, T = M; else
//   T = M + C_r w_t, C_r = eta_r 2 sqrt(I_r kr), I_r = 1.4 (m_a r_a^2 m_b r_b^2)/(m_a r_a^2 +
//   m_b r_b^2) (a wall: 1.4 m r^2); M kept (history, in the lab frame, not turned with n)
// epsd2 (Iwashita & Oda): kr = kt R*^2, M as epsd's with the same cap, no dashpot: T = M.
// kn: the hooke part's kn; Walton-Braun: K1. kt: the tangential part's (hooke: kn; the seed's: k_t).
// Host side: core/src/laws/rolling.cpp.

template <class V>
struct RollingInputs {
  V wx, wy, wz;     // relative spin wr [rad/s]
  V nx, ny, nz;     // unit normal
  V r_eff;          // R* [m]
  V inertia;        // I_r [kg m^2]
  V normal_force;   // F_n [N]
  V elastic_force;  // F_n without the dashpot [N]
  V kn, kt;         // [N/m]
};

template <class V>
struct RollingLanes {
  V friction, damping;  // mu_r, eta_r [-]
};

template <class V>
struct RollingTorque {
  V x, y, z;  // T, the torque b gets (a gets -T) [N m]
};

template <class V>
DEM_KERNEL_INLINE RollingTorque<V> cdt_rolling(const RollingLanes<V>& p, const RollingInputs<V>& in, V (&)[3],
                                               const V) {
  const V zero(0.0);
  const V w2 = in.wx * in.wx + in.wy * in.wy + in.wz * in.wz;
  const auto spinning = w2 > zero;
  const V inv = vselect(spinning, V(1.0) / vsqrt(vselect(spinning, w2, V(1.0))), zero);
  const V s = p.friction * in.elastic_force * in.r_eff * inv;
  const V tx = s * in.wx, ty = s * in.wy, tz = s * in.wz;
  const V tn = tx * in.nx + ty * in.ny + tz * in.nz;
  return {tx - tn * in.nx, ty - tn * in.ny, tz - tn * in.nz};
}

/// epsd's and epsd2's spring: M += kr dt w_t, capped at mu_r R* |F_n|; returns whether it was capped.
template <class V>
DEM_KERNEL_INLINE auto rolling_spring(const RollingLanes<V>& p, const RollingInputs<V>& in, V (&m)[3], const V kr,
                                      const V dt, V (&wt)[3]) {
  const V zero(0.0);
  const V wn = in.wx * in.nx + in.wy * in.ny + in.wz * in.nz;
  wt[0] = in.wx - wn * in.nx, wt[1] = in.wy - wn * in.ny, wt[2] = in.wz - wn * in.nz;
  for (int d = 0; d < 3; ++d) m[d] = m[d] + kr * dt * wt[d];
  const V fn_abs = vmax(in.normal_force, zero - in.normal_force);
  const V limit = p.friction * in.r_eff * fn_abs;
  const V m2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2];
  const auto capped = m2 > limit * limit;
  const V ratio = vselect(capped, limit / vsqrt(vselect(capped, m2, V(1.0))), V(1.0));
  for (int d = 0; d < 3; ++d) m[d] = m[d] * ratio;
  return capped;
}

template <class V>
DEM_KERNEL_INLINE RollingTorque<V> epsd_rolling(const RollingLanes<V>& p, const RollingInputs<V>& in, V (&m)[3],
                                                const V dt) {
  const V kr = V(2.25) * in.kn * p.friction * p.friction * in.r_eff * in.r_eff;
  V wt[3];
  const auto capped = rolling_spring(p, in, m, kr, dt, wt);
  const V c = p.damping * V(2.0) * vsqrt(in.inertia * kr);
  return {vselect(capped, m[0], m[0] + c * wt[0]), vselect(capped, m[1], m[1] + c * wt[1]),
          vselect(capped, m[2], m[2] + c * wt[2])};
}

template <class V>
DEM_KERNEL_INLINE RollingTorque<V> epsd2_rolling(const RollingLanes<V>& p, const RollingInputs<V>& in, V (&m)[3],
                                                 const V dt) {
  const V kr = in.kt * in.r_eff * in.r_eff;
  V wt[3];
  rolling_spring(p, in, m, kr, dt, wt);
  return {m[0], m[1], m[2]};
}

// adapters: whether the part needs I_r, and its torque from the lanes of its law
#define DEM_ROLLING_PART(Name, function, uses_inertia)                                                               \
  struct Name {                                                                                                      \
    static constexpr bool needs_inertia = uses_inertia;                                                              \
    template <class P>                                                                                               \
    DEM_KERNEL_INLINE static RollingTorque<typename P::V> evaluate(const LawRecord* laws, const typename P::I& lw,   \
                                                                   const RollingInputs<typename P::V>& in,           \
                                                                   typename P::V (&m)[3], const typename P::V& dt) { \
      const RollingLanes<typename P::V> p{law_field<P>(laws, &LawRecord::rolling_friction, lw),                      \
                                          law_field<P>(laws, &LawRecord::rolling_damping, lw)};                      \
      return function(p, in, m, dt);                                                                                 \
    }                                                                                                                \
  };
DEM_ROLLING_PART(CdtRolling, cdt_rolling, false)
DEM_ROLLING_PART(EpsdRolling, epsd_rolling, true)
DEM_ROLLING_PART(Epsd2Rolling, epsd2_rolling, false)
#undef DEM_ROLLING_PART
struct NoRolling {};

// each code's adapter (dem/contact_models.hpp lists the codes)
template <>
struct RollingPart<::dem::kernels::kRolling_none> {
  using type = NoRolling;
};
template <>
struct RollingPart<::dem::kernels::kRolling_cdt> {
  using type = CdtRolling;
};
template <>
struct RollingPart<::dem::kernels::kRolling_epsd> {
  using type = EpsdRolling;
};
template <>
struct RollingPart<::dem::kernels::kRolling_epsd2> {
  using type = Epsd2Rolling;
};
