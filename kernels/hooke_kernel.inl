// LIGGGHTS 3.8's linear spring-dashpot (`model hooke tangential history`, default settings), as
// a contact law of ours for like-for-like comparisons with the peer (shared/peers/liggghts §2b).
// Generic over V like walton_braun_kernel.inl, included inside the ISA-named namespace, only
// + - * / sqrt compare and select: the same bits on every path.
//
//   kn = 16/15 sqrt(R) Y (15 m v_c^2 / (16 sqrt(R) Y))^(1/5) = A (R^2 m)^(1/5),
//        A = 16/15 Y^(4/5) (15 v_c^2 / 16)^(1/5) per law; the fifth root by Newton's iteration
//        y <- (4 y + q / y^4) / 5 from the law's start, as many steps as the world's size range
//        needs (counted on the host), R = R_eff, m = m_eff (a wall: R = r, m = m)
//   kt = kn, gamma_n = gamma_t = g sqrt(m kn), g = 2 / sqrt(1 + (pi / ln e)^2)
//   F_n = kn delta + gamma_n v_n       v_n > 0 approaching; not clipped (pulls near the end)
//   s += v_t dt, s -= (s . n) n       projected, not rotated back to full length
//   F_t = -kt s; |F_t| > mu |F_n|: F_t *= mu |F_n| / |F_t|, s = -F_t / kt (no damping)
//                otherwise F_t -= gamma_t v_t

template <class V>
struct HookeLanes {
  V prefactor, root_start, damping, friction;
};

template <class V>
inline V fifth_root(const V q, const V start, const int iterations) {
  V y = start;
  for (int i = 0; i < iterations; ++i) {
    const V y2 = y * y;
    y = (V(4.0) * y + q / (y2 * y2)) / V(5.0);
  }
  return y;
}

template <class V>
inline ContactForce<V> hooke_contact(const HookeLanes<V>& p, const ContactKinematics<V>& k, ContactHistory<V>& h,
                                     const V r_eff, const V m_eff, const V dt, const int iterations) {
  const V zero(0.0);
  ContactForce<V> out;
  const V vn = k.vx * k.nx + k.vy * k.ny + k.vz * k.nz;
  out.approach_speed = vn;
  const V kn = p.prefactor * fifth_root(r_eff * r_eff * m_eff, p.root_start, iterations);
  const V gamma = p.damping * vsqrt(m_eff * kn);
  const V fn = kn * k.overlap + gamma * vn;
  out.normal = fn;
  h.overlap_max = vmax(h.overlap_max, k.overlap);  // kept for the statistics

  const V vtx = k.vx - vn * k.nx, vty = k.vy - vn * k.ny, vtz = k.vz - vn * k.nz;
  V sx = h.sx + vtx * dt, sy = h.sy + vty * dt, sz = h.sz + vtz * dt;
  const V s_n = sx * k.nx + sy * k.ny + sz * k.nz;
  sx = sx - s_n * k.nx, sy = sy - s_n * k.ny, sz = sz - s_n * k.nz;
  V tx = zero - kn * sx, ty = zero - kn * sy, tz = zero - kn * sz;
  const V t2 = tx * tx + ty * ty + tz * tz;
  const V fn_abs = vmax(fn, zero - fn);
  const V limit = p.friction * fn_abs;
  const auto slip = t2 > limit * limit;
  const V ratio = limit / vsqrt(vselect(slip, t2, V(1.0)));
  const V inv_kn = V(1.0) / kn;
  // slipping: scaled to the limit, the spring follows; sticking: the dashpot is added
  tx = vselect(slip, tx * ratio, tx - gamma * vtx);
  ty = vselect(slip, ty * ratio, ty - gamma * vty);
  tz = vselect(slip, tz * ratio, tz - gamma * vtz);
  h.sx = vselect(slip, zero - tx * inv_kn, sx);
  h.sy = vselect(slip, zero - ty * inv_kn, sy);
  h.sz = vselect(slip, zero - tz * inv_kn, sz);
  out.tx = tx, out.ty = ty, out.tz = tz;
  return out;
}
