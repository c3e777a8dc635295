// The contact law of one contact, generic over V (double for the reference oracle, an xsimd
// batch for the wide paths). No #include here: this file is included inside an ISA-named
// namespace (dem::kernels::<isa>) so that every instantiation has its own symbol.
//
// Requires in the enclosing namespace, for V and its mask type:
//   vmax(a, b), vmin(a, b)  written as a > b ? a : b (the vector instructions' semantics)
//   vselect(mask, a, b), vsqrt(a)
// Only + - * / sqrt compare and select are used: the result is bitwise identical on every path.
//
// Normal force, the seed's eq. 3 (Walton & Braun), written branch-free:
//   delta_max = max(delta_max, delta)                         history, updated before the force
//   delta_0   = delta_max (1 - K1/K2)                          residual overlap
//   F_ep      = max(0, min(K1 delta, K2 (delta - delta_0)))    loading line K1, unloading line K2
//   eq. 4: e = sqrt(K1/K2), i.e. K2 = K1 / e^2.
// Reloading inside the residual overlap follows K2 from delta_0 up to the loading line, then K1.
// Viscous term (seed sec. 2.2): F_d = 2 zeta sqrt(m_eff K) v_n, K the active branch's stiffness,
//   v_n = approach speed (> 0 while approaching). Acts only while F_ep > 0; F_n = max(0, F_ep + F_d).
// Tangential (Cundall & Strack): spring s rotated into the current tangent plane keeping |s|,
//   s += v_t dt, F_t = -k_t s - gamma_t v_t, gamma_t = 2 zeta_t sqrt(m_eff k_t); Coulomb limit:
//   if |F_t| > mu F_n then F_t = mu F_n F_t/|F_t| and s = -F_t / k_t (so s = 0 where F_n = 0).

template <class V>
struct LawLanes {
  V k_load, k_unload, plastic_fraction;  // K1, K2 [N/m], 1 - K1/K2 [-]
  V damping_load, damping_unload;        // 2 zeta sqrt(K1), 2 zeta sqrt(K2) [sqrt(N/m)]
  V k_tangential, inv_k_tangential;      // k_t [N/m], 1/k_t
  V damping_tangential;                  // 2 zeta_t sqrt(k_t)
  V friction;                            // mu
};

template <class V>
struct ContactKinematics {
  V overlap;     // delta > 0 [m]
  V nx, ny, nz;  // unit normal a -> b
  V vx, vy, vz;  // v_a - v_b at the contact point [m/s]
  V sqrt_m_eff;  // sqrt(m_eff) [sqrt(kg)]
};

template <class V>
struct ContactHistory {
  V overlap_max, sx, sy, sz;
};

template <class V>
struct ContactForce {
  V normal;          // F_n >= 0, repulsive [N]
  V tx, ty, tz;      // tangential force on a [N]
  V approach_speed;  // v_n [m/s]
};

template <class V>
inline ContactForce<V> walton_braun_contact(const LawLanes<V>& p, const ContactKinematics<V>& k, ContactHistory<V>& h,
                                            const V dt) {
  const V zero(0.0);
  ContactForce<V> out;
  const V vn = k.vx * k.nx + k.vy * k.ny + k.vz * k.nz;
  out.approach_speed = vn;

  // ---- normal: eq. 3 with the viscous term ----
  h.overlap_max = vmax(h.overlap_max, k.overlap);
  const V overlap_0 = h.overlap_max * p.plastic_fraction;
  const V f_load = p.k_load * k.overlap;
  const V f_unload = p.k_unload * (k.overlap - overlap_0);
  // on the loading line exactly when the overlap is at its maximum: comparing f_load with f_unload
  // there would leave the branch (and so the damping's K) to rounding, as the two are equal
  const auto on_loading_line = k.overlap >= h.overlap_max;
  const V f_ep = vmax(vmin(f_load, f_unload), zero);
  const V damping = vselect(on_loading_line, p.damping_load, p.damping_unload) * k.sqrt_m_eff;
  const V fn_total = vmax(f_ep + damping * vn, zero);
  const auto pushing = f_ep > zero;
  out.normal = vselect(pushing, fn_total, zero);

  // ---- tangential spring, rotated into the current tangent plane ----
  const V vtx = k.vx - vn * k.nx, vty = k.vy - vn * k.ny, vtz = k.vz - vn * k.nz;
  const V s_n = h.sx * k.nx + h.sy * k.ny + h.sz * k.nz;
  const V px = h.sx - s_n * k.nx, py = h.sy - s_n * k.ny, pz = h.sz - s_n * k.nz;
  const V old2 = h.sx * h.sx + h.sy * h.sy + h.sz * h.sz;
  const V new2 = px * px + py * py + pz * pz;
  const auto has_spring = new2 > zero;
  const V scale = vselect(has_spring, vsqrt(old2 / vselect(has_spring, new2, V(1.0))), zero);
  V sx = px * scale + vtx * dt, sy = py * scale + vty * dt, sz = pz * scale + vtz * dt;

  const V gamma_t = p.damping_tangential * k.sqrt_m_eff;
  V tx = zero - p.k_tangential * sx - gamma_t * vtx;
  V ty = zero - p.k_tangential * sy - gamma_t * vty;
  V tz = zero - p.k_tangential * sz - gamma_t * vtz;
  const V t2 = tx * tx + ty * ty + tz * tz;
  const V limit = p.friction * out.normal;
  const auto slipping = t2 > limit * limit;
  const V ratio = vselect(slipping, limit / vsqrt(vselect(slipping, t2, V(1.0))), V(1.0));
  tx = tx * ratio;
  ty = ty * ratio;
  tz = tz * ratio;
  sx = vselect(slipping, zero - tx * p.inv_k_tangential, sx);
  sy = vselect(slipping, zero - ty * p.inv_k_tangential, sy);
  sz = vselect(slipping, zero - tz * p.inv_k_tangential, sz);
  h.sx = sx;
  h.sy = sy;
  h.sz = sz;
  out.tx = tx;
  out.ty = ty;
  out.tz = tz;
  return out;
}
