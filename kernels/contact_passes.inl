// The passes, written once over a lane policy P (ScalarPolicy for the reference oracle,
// BatchPolicy<Arch> for the wide paths) so every path evaluates the same arithmetic template.
// Included inside an ISA-named namespace after scalar_ops.inl, simd_ops.inl (wide paths only)
// and walton_braun_kernel.inl. No std:: function is called here (see pass_args.hpp).

template <class P>
inline typename P::V gather(const double* base, const typename P::I& idx) {
  return P::gather(base, idx);
}

template <class P>
inline void scatter(double* base, const typename P::I& idx, const typename P::V& v) {
  P::scatter(base, idx, v);
}

/// The indices p[0 .. n) as lanes; a short tail repeats its last entry.
template <class P>
inline typename P::I lane_indices(const std::uint32_t* p, std::size_t n) {
  if (n == P::width) return P::load_index(p);
  alignas(64) std::uint32_t pad[P::width < 4 ? 4 : P::width];
  for (std::size_t l = 0; l < P::width; ++l) pad[l] = p[l < n ? l : n - 1];
  return P::load_index(pad);
}

/// First touch: a fresh history. The impact speed is set by the first law evaluation (NaN marks it).
inline void begin_contact(const SlotColumns& s, std::uint32_t i, std::uint64_t step) {
  s.active[i] = 1;
  s.overlap_max[i] = 0.0;
  s.spring_x[i] = s.spring_y[i] = s.spring_z[i] = 0.0;
  s.start_step[i] = step;
  s.max_normal_force[i] = 0.0;
  s.work[i] = 0.0;
  s.impact_speed[i] = __builtin_nan("");
}

inline void classify(FilterArgs& f, std::uint32_t i, bool touching) {
  const SlotColumns& s = f.slots;
  if (touching) {
    if (!s.active[i]) {
      begin_contact(s, i, f.step);
      f.began[f.n_began++] = i;
    }
    f.touching[f.n_touching++] = i;
  } else if (s.active[i]) {
    s.active[i] = 0;
    f.ended[f.n_ended++] = i;
  }
}

template <class P>
void pair_filter(FilterArgs& f) {
  using V = typename P::V;
  using M = typename P::M;
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = f.particles;
  const SlotColumns& s = f.slots;
  for (std::size_t i = f.begin; i < f.end; i += W) {
    const std::size_t n = f.end - i < W ? f.end - i : W;
    const typename P::I ia = lane_indices<P>(s.a + i, n), ib = lane_indices<P>(s.b + i, n);
    bool any_active = false;
    for (std::size_t l = 0; l < n; ++l) any_active = any_active || s.active[i + l];
    const V dx = gather<P>(p.pos_x, ib) - gather<P>(p.pos_x, ia);
    const V dy = gather<P>(p.pos_y, ib) - gather<P>(p.pos_y, ia);
    const V dz = gather<P>(p.pos_z, ib) - gather<P>(p.pos_z, ia);
    const V d2 = dx * dx + dy * dy + dz * dz;
    const V rsum = gather<P>(p.radius, ia) + gather<P>(p.radius, ib);
    // coincident centres have no normal: no force
    const M touch = (d2 < rsum * rsum) & (d2 > P::broadcast(0.0));
    if (!P::any(touch) && !any_active) continue;
    alignas(64) double t[W];
    P::mask_lanes(touch, t);
    for (std::size_t l = 0; l < n; ++l) classify(f, static_cast<std::uint32_t>(i + l), t[l] != 0.0);
  }
}

template <class V>
struct WallTouchLanes {
  V overlap, nx, ny, nz;
};

/// Overlap (> 0 touching; -1 outside the wall's extent) and unit normal particle -> wall.
template <class P>
inline WallTouchLanes<typename P::V> wall_touch(const WallGeometry& w, const typename P::V& x,
                                                const typename P::V& y, const typename P::V& z,
                                                const typename P::V& r, double margin) {
  using V = typename P::V;
  using M = typename P::M;
  const V ax = P::broadcast(w.axis[0]), ay = P::broadcast(w.axis[1]), az = P::broadcast(w.axis[2]);
  const V rx = x - P::broadcast(w.point[0]), ry = y - P::broadcast(w.point[1]), rz = z - P::broadcast(w.point[2]);
  const V s = rx * ax + ry * ay + rz * az;  // along the axis / normal
  const V none = P::broadcast(-1.0), zero = P::broadcast(0.0);
  WallTouchLanes<V> t{none, zero - ax, zero - ay, zero - az};
  if (w.kind == WallKind::plane) {
    t.overlap = r - s;
    return t;
  }
  const V qx = rx - s * ax, qy = ry - s * ay, qz = rz - s * az;
  const V q2 = qx * qx + qy * qy + qz * qz;
  if (w.kind == WallKind::disk) {
    const double reach = w.radius + margin;
    t.overlap = vselect(q2 <= P::broadcast(reach * reach), r - s, none);
    return t;
  }
  // cylinder, inner side
  const V q = vsqrt(q2);
  const M has_normal = q > zero;  // on the axis: no defined normal (and far from the wall)
  const M in_extent = (s >= P::broadcast(-margin)) & (s <= P::broadcast(w.height + margin)) & has_normal;
  const V safe_q = vselect(has_normal, q, P::broadcast(1.0));
  t.overlap = vselect(in_extent, q + r - P::broadcast(w.radius), none);
  t.nx = qx / safe_q;
  t.ny = qy / safe_q;
  t.nz = qz / safe_q;
  return t;
}

template <class P>
void wall_filter(FilterArgs& f) {
  using V = typename P::V;
  using M = typename P::M;
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = f.particles;
  const SlotColumns& s = f.slots;
  for (std::size_t i = f.begin; i < f.end; i += W) {
    const std::size_t n = f.end - i < W ? f.end - i : W;
    const typename P::I ia = lane_indices<P>(s.a + i, n);
    bool any_active = false;
    for (std::size_t l = 0; l < n; ++l) any_active = any_active || s.active[i + l];
    const WallTouchLanes<V> t = wall_touch<P>(*f.wall, gather<P>(p.pos_x, ia), gather<P>(p.pos_y, ia),
                                              gather<P>(p.pos_z, ia), gather<P>(p.radius, ia), 0.0);
    const M touch = t.overlap > P::broadcast(0.0);
    if (!P::any(touch) && !any_active) continue;
    alignas(64) double m[W], ov[W], nx[W], ny[W], nz[W];
    P::mask_lanes(touch, m);
    P::to_lanes(ov, t.overlap);
    P::to_lanes(nx, t.nx);
    P::to_lanes(ny, t.ny);
    P::to_lanes(nz, t.nz);
    for (std::size_t l = 0; l < n; ++l) {
      const auto slot = static_cast<std::uint32_t>(i + l);
      if (m[l] != 0.0) {  // the law reads the geometry from here
        s.overlap[slot] = ov[l];
        s.nx[slot] = nx[l]; s.ny[slot] = ny[l]; s.nz[slot] = nz[l];
      }
      classify(f, slot, m[l] != 0.0);
    }
  }
}

/// The law of each lane; `scaled` holds law index * kLawFields.
template <class P>
inline LawLanes<typename P::V> gather_law(const LawRecord* laws, const typename P::I& scaled) {
  const double* base = &laws[0].k_load;
  return {gather<P>(base + 0, scaled), gather<P>(base + 1, scaled), gather<P>(base + 2, scaled),
          gather<P>(base + 3, scaled), gather<P>(base + 4, scaled), gather<P>(base + 5, scaled),
          gather<P>(base + 6, scaled), gather<P>(base + 7, scaled), gather<P>(base + 8, scaled)};
}

/// A double field of each lane's wall; `scaled` holds wall index * (sizeof(WallGeometry) / 8).
template <class P>
inline typename P::V gather_wall(const WallGeometry* walls, std::size_t byte_offset, const typename P::I& scaled) {
  return gather<P>(reinterpret_cast<const double*>(reinterpret_cast<const char*>(walls) + byte_offset), scaled);
}
inline constexpr std::uint32_t kWallStride = sizeof(WallGeometry) / sizeof(double);
static_assert(sizeof(WallGeometry) % sizeof(double) == 0);

/// Everything after the law: total force on a, torques about the shared contact point, the
/// statistics, and the stores of the first n lanes.
template <class P>
inline void finish_slots(const SlotColumns& s, const typename P::I& slot,
                         const ContactKinematics<typename P::V>& k, const ContactForce<typename P::V>& f,
                         const ContactHistory<typename P::V>& h, const typename P::V& lever_a,
                         const typename P::V& lever_b, const typename P::V& dt) {
  using V = typename P::V;
  const V fx = f.tx - f.normal * k.nx, fy = f.ty - f.normal * k.ny, fz = f.tz - f.normal * k.nz;
  // torque = lever * (n x F_t) on both bodies
  const V cx = k.ny * f.tz - k.nz * f.ty, cy = k.nz * f.tx - k.nx * f.tz, cz = k.nx * f.ty - k.ny * f.tx;
  const V impact = gather<P>(s.impact_speed, slot);
  const V max_fn = vmax(gather<P>(s.max_normal_force, slot), f.normal);
  const V work = gather<P>(s.work, slot) - (fx * k.vx + fy * k.vy + fz * k.vz) * dt;
  scatter<P>(s.impact_speed, slot, vselect(P::is_nan(impact), f.approach_speed, impact));
  scatter<P>(s.max_normal_force, slot, max_fn);
  scatter<P>(s.work, slot, work);
  scatter<P>(s.overlap_max, slot, h.overlap_max);
  scatter<P>(s.spring_x, slot, h.sx);
  scatter<P>(s.spring_y, slot, h.sy);
  scatter<P>(s.spring_z, slot, h.sz);
  scatter<P>(s.overlap, slot, k.overlap);
  scatter<P>(s.nx, slot, k.nx);
  scatter<P>(s.ny, slot, k.ny);
  scatter<P>(s.nz, slot, k.nz);
  scatter<P>(s.normal_force, slot, f.normal);
  scatter<P>(s.fa_x, slot, fx);
  scatter<P>(s.fa_y, slot, fy);
  scatter<P>(s.fa_z, slot, fz);
  scatter<P>(s.ta_x, slot, lever_a * cx);
  scatter<P>(s.ta_y, slot, lever_a * cy);
  scatter<P>(s.ta_z, slot, lever_a * cz);
  scatter<P>(s.tb_x, slot, lever_b * cx);
  scatter<P>(s.tb_y, slot, lever_b * cy);
  scatter<P>(s.tb_z, slot, lever_b * cz);
  scatter<P>(s.vr_x, slot, k.vx);
  scatter<P>(s.vr_y, slot, k.vy);
  scatter<P>(s.vr_z, slot, k.vz);
}

template <class P>
void pair_law(const LawArgs& g) {
  using V = typename P::V;
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = g.particles;
  const SlotColumns& s = g.slots;
  const V dt = P::broadcast(g.dt), half = P::broadcast(0.5);
  for (std::size_t j = 0; j < g.count; j += W) {
    const std::size_t n = g.count - j < W ? g.count - j : W;
    const typename P::I slot = lane_indices<P>(g.list + j, n);
    const typename P::I ia = P::gather_index(s.a, slot), ib = P::gather_index(s.b, slot);
    const typename P::I lw = P::scale_index(P::gather_index(s.law, slot), static_cast<std::uint32_t>(kLawFields));
    const V ra = gather<P>(p.radius, ia), rb = gather<P>(p.radius, ib);
    const V dx = gather<P>(p.pos_x, ib) - gather<P>(p.pos_x, ia);
    const V dy = gather<P>(p.pos_y, ib) - gather<P>(p.pos_y, ia);
    const V dz = gather<P>(p.pos_z, ib) - gather<P>(p.pos_z, ia);
    const V d = vsqrt(dx * dx + dy * dy + dz * dz);
    ContactKinematics<V> k;
    k.overlap = (ra + rb) - d;
    k.nx = dx / d; k.ny = dy / d; k.nz = dz / d;
    const V lever_a = ra - half * k.overlap, lever_b = rb - half * k.overlap;
    // v_a + w_a x (lever_a n) - v_b - w_b x (-lever_b n)
    const V wx = lever_a * gather<P>(p.omega_x, ia) + lever_b * gather<P>(p.omega_x, ib);
    const V wy = lever_a * gather<P>(p.omega_y, ia) + lever_b * gather<P>(p.omega_y, ib);
    const V wz = lever_a * gather<P>(p.omega_z, ia) + lever_b * gather<P>(p.omega_z, ib);
    k.vx = gather<P>(p.vel_x, ia) - gather<P>(p.vel_x, ib) + (wy * k.nz - wz * k.ny);
    k.vy = gather<P>(p.vel_y, ia) - gather<P>(p.vel_y, ib) + (wz * k.nx - wx * k.nz);
    k.vz = gather<P>(p.vel_z, ia) - gather<P>(p.vel_z, ib) + (wx * k.ny - wy * k.nx);
    const V ma = gather<P>(p.mass, ia), mb = gather<P>(p.mass, ib);
    k.sqrt_m_eff = vsqrt(ma * mb / (ma + mb));
    ContactHistory<V> h{gather<P>(s.overlap_max, slot), gather<P>(s.spring_x, slot), gather<P>(s.spring_y, slot),
                        gather<P>(s.spring_z, slot)};
    const ContactForce<V> f = walton_braun_contact(gather_law<P>(g.laws, lw), k, h, dt);
    finish_slots<P>(s, slot, k, f, h, lever_a, lever_b, dt);
  }
}

template <class P>
void wall_law(const LawArgs& g) {
  using V = typename P::V;
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = g.particles;
  const SlotColumns& s = g.slots;
  const V dt = P::broadcast(g.dt), half = P::broadcast(0.5);
  for (std::size_t j = 0; j < g.count; j += W) {
    const std::size_t n = g.count - j < W ? g.count - j : W;
    const typename P::I slot = lane_indices<P>(g.list + j, n);
    const typename P::I ia = P::gather_index(s.a, slot);
    const typename P::I wi = P::scale_index(P::gather_index(s.b, slot), kWallStride);
    const typename P::I lw = P::scale_index(P::gather_index(s.law, slot), static_cast<std::uint32_t>(kLawFields));
    auto wall = [&](std::size_t byte_offset) { return gather_wall<P>(g.walls, byte_offset, wi); };
    ContactKinematics<V> k;
    k.overlap = gather<P>(s.overlap, slot);  // geometry from the filter
    k.nx = gather<P>(s.nx, slot); k.ny = gather<P>(s.ny, slot); k.nz = gather<P>(s.nz, slot);
    const V x = gather<P>(p.pos_x, ia), y = gather<P>(p.pos_y, ia), z = gather<P>(p.pos_z, ia);
    const V lever = gather<P>(p.radius, ia) - half * k.overlap;
    // contact point c = x + lever n; wall surface velocity there = v_w + w_w axis x (c - point)
    const V cx = x + lever * k.nx - wall(offsetof(WallGeometry, point));
    const V cy = y + lever * k.ny - wall(offsetof(WallGeometry, point) + 8);
    const V cz = z + lever * k.nz - wall(offsetof(WallGeometry, point) + 16);
    const V omega = wall(offsetof(WallGeometry, angular_velocity));
    const V ox = omega * wall(offsetof(WallGeometry, axis));
    const V oy = omega * wall(offsetof(WallGeometry, axis) + 8);
    const V oz = omega * wall(offsetof(WallGeometry, axis) + 16);
    const V uwx = wall(offsetof(WallGeometry, velocity)) + (oy * cz - oz * cy);
    const V uwy = wall(offsetof(WallGeometry, velocity) + 8) + (oz * cx - ox * cz);
    const V uwz = wall(offsetof(WallGeometry, velocity) + 16) + (ox * cy - oy * cx);
    const V wx = lever * gather<P>(p.omega_x, ia), wy = lever * gather<P>(p.omega_y, ia),
            wz = lever * gather<P>(p.omega_z, ia);
    k.vx = gather<P>(p.vel_x, ia) + (wy * k.nz - wz * k.ny) - uwx;
    k.vy = gather<P>(p.vel_y, ia) + (wz * k.nx - wx * k.nz) - uwy;
    k.vz = gather<P>(p.vel_z, ia) + (wx * k.ny - wy * k.nx) - uwz;
    k.sqrt_m_eff = vsqrt(gather<P>(p.mass, ia));
    ContactHistory<V> h{gather<P>(s.overlap_max, slot), gather<P>(s.spring_x, slot), gather<P>(s.spring_y, slot),
                        gather<P>(s.spring_z, slot)};
    const ContactForce<V> f = walton_braun_contact(gather_law<P>(g.laws, lw), k, h, dt);
    finish_slots<P>(s, slot, k, f, h, lever, P::broadcast(0.0), dt);
  }
}

/// v += dt/2 F/m, w += dt/2 T/I for one batch at i; the mask flags a non-finite velocity.
template <class L>
inline typename L::M kick_lanes(const KickArgs& k, std::size_t i) {
  using V = typename L::V;
  const V h = L::broadcast(k.half_dt);
  const V a = h * L::load(k.inv_mass + i), b = h * L::load(k.inv_inertia + i);
  const V vx = L::load(k.vel_x + i) + a * L::load(k.force_x + i);
  const V vy = L::load(k.vel_y + i) + a * L::load(k.force_y + i);
  const V vz = L::load(k.vel_z + i) + a * L::load(k.force_z + i);
  const V wx = L::load(k.omega_x + i) + b * L::load(k.torque_x + i);
  const V wy = L::load(k.omega_y + i) + b * L::load(k.torque_y + i);
  const V wz = L::load(k.omega_z + i) + b * L::load(k.torque_z + i);
  L::store(k.vel_x + i, vx); L::store(k.vel_y + i, vy); L::store(k.vel_z + i, vz);
  L::store(k.omega_x + i, wx); L::store(k.omega_y + i, wy); L::store(k.omega_z + i, wz);
  const V sum = vx + vy + vz + wx + wy + wz;
  return !((sum - sum) == L::broadcast(0.0));  // NaN for an Inf or NaN anywhere; == is ordered on every ISA
}

template <class P>
bool kick(const KickArgs& k) {
  std::size_t i = k.begin;
  bool bad = false;
  for (; i + P::width <= k.end; i += P::width) bad = P::any(kick_lanes<P>(k, i)) || bad;
  for (; i < k.end; ++i) bad = kick_lanes<ScalarPolicy>(k, i) || bad;
  return bad;
}

/// x += dt v for one batch at i; returns |x - x_ref|^2, or +inf where a centre left the domain.
template <class L>
inline typename L::V drift_lanes(const DriftArgs& d, std::size_t i) {
  using V = typename L::V;
  using M = typename L::M;
  const V h = L::broadcast(d.dt);
  const V x = L::load(d.pos_x + i) + h * L::load(d.vel_x + i);
  const V y = L::load(d.pos_y + i) + h * L::load(d.vel_y + i);
  const V z = L::load(d.pos_z + i) + h * L::load(d.vel_z + i);
  L::store(d.pos_x + i, x); L::store(d.pos_y + i, y); L::store(d.pos_z + i, z);
  const V dx = x - L::load(d.ref_x + i), dy = y - L::load(d.ref_y + i), dz = z - L::load(d.ref_z + i);
  const V d2 = dx * dx + dy * dy + dz * dz;
  const M inside = (x >= L::broadcast(d.lo[0])) & (x <= L::broadcast(d.hi[0])) & (y >= L::broadcast(d.lo[1])) &
                   (y <= L::broadcast(d.hi[1])) & (z >= L::broadcast(d.lo[2])) & (z <= L::broadcast(d.hi[2]));
  return vselect(inside, d2, L::broadcast(__builtin_inf()));
}

template <class P>
double drift(const DriftArgs& d) {
  using V = typename P::V;
  std::size_t i = d.begin;
  V m = P::broadcast(0.0);
  for (; i + P::width <= d.end; i += P::width) m = vmax(m, drift_lanes<P>(d, i));
  alignas(64) double lanes[P::width];
  P::to_lanes(lanes, m);
  double out = 0.0;
  for (std::size_t l = 0; l < P::width; ++l) out = lanes[l] > out ? lanes[l] : out;  // max: order-free
  for (; i < d.end; ++i) {
    const double v = drift_lanes<ScalarPolicy>(d, i);
    out = v > out ? v : out;
  }
  return out;
}

template <class P>
constexpr KernelTable make_table(const char* name) {
  return {name, &pair_filter<P>, &pair_law<P>, &wall_filter<P>, &wall_law<P>, &kick<P>, &drift<P>};
}
