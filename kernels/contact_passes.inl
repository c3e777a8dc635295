// The passes, written once over a lane policy P (ScalarPolicy for the reference oracle,
// BatchPolicy<Arch> for the wide paths) so every path evaluates the same arithmetic template.
// Included inside an ISA-named namespace after scalar_ops.inl, simd_ops.inl (wide paths only)
// and laws/all.inl (the law parts). No std:: function is called here (see pass_args.hpp).

template <class P>
DEM_KERNEL_INLINE typename P::V gather(const double* base, const typename P::I& idx) {
  return P::gather(base, idx);
}

/// The indices p[0 .. n) as lanes; a short tail repeats its last entry.
template <class P>
DEM_KERNEL_INLINE typename P::I lane_indices(const std::uint32_t* p, std::size_t n) {
  if (n == P::width) return P::load_index(p);
  alignas(64) std::uint32_t pad[P::width < 4 ? 4 : P::width];
  for (std::size_t l = 0; l < P::width; ++l) pad[l] = p[l < n ? l : n - 1];
  return P::load_index(pad);
}

alignas(64) inline constexpr std::uint32_t kZeroIndices[16] = {};
alignas(64) inline constexpr std::uint32_t kLaneOffsets[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};

/// Sorts slot i into began / ended, given whether it touches now.
DEM_KERNEL_INLINE void classify(FilterArgs& f, std::size_t i, bool touching) {
  const std::int32_t row = f.slots.row[i];
  if (touching && row < 0) f.began[f.n_began++] = static_cast<std::uint32_t>(i);
  if (!touching && row >= 0) f.ended[f.n_ended++] = static_cast<std::uint32_t>(row);
}

/// Runs classify over the lanes of one batch when any lane touches or has a live contact.
template <class P>
DEM_KERNEL_INLINE void classify_batch(FilterArgs& f, std::size_t i, std::size_t n, const typename P::M& touch) {
  bool any_live = false;
  for (std::size_t l = 0; l < n; ++l) any_live = any_live || f.slots.row[i + l] >= 0;
  if (!P::any(touch) && !any_live) return;
  alignas(64) double t[P::width];
  P::mask_lanes(touch, t);
  for (std::size_t l = 0; l < n; ++l) classify(f, i + l, t[l] != 0.0);
}

/// As classify_batch where contacts outlive the touch: a slot touching without a row begins one;
/// a row ends where the slot no longer holds (gap > its law's bridge_rupture).
template <class P>
DEM_KERNEL_INLINE void classify_batch_bridging(FilterArgs& f, std::size_t i, std::size_t n, const typename P::M& touch,
                                               const typename P::M& hold) {
  bool any_live = false;
  for (std::size_t l = 0; l < n; ++l) any_live = any_live || f.slots.row[i + l] >= 0;
  if (!P::any(touch) && !any_live) return;
  alignas(64) double t[P::width], h[P::width];
  P::mask_lanes(touch, t);
  P::mask_lanes(hold, h);
  for (std::size_t l = 0; l < n; ++l) {
    const std::int32_t row = f.slots.row[i + l];
    if (t[l] != 0.0 && row < 0) f.began[f.n_began++] = static_cast<std::uint32_t>(i + l);
    if (h[l] == 0.0 && row >= 0) f.ended[f.n_ended++] = static_cast<std::uint32_t>(row);
  }
}

/// Each lane's bridge rupture gap (liquid bridges), from the slots' laws.
template <class P>
DEM_KERNEL_INLINE typename P::V rupture_lanes(const FilterArgs& f, std::size_t i, std::size_t n) {
  const typename P::I lw = P::scale_index(lane_indices<P>(f.slots.law + i, n), static_cast<std::uint32_t>(kLawFields));
  return P::gather(&f.bridging_laws[0].bridge_rupture, lw);
}

/// Pair geometry: a -> b, overlap = r_a + r_b - |x_b - x_a|.
template <class P>
struct PairGeometry {
  using V = typename P::V;
  V dx, dy, dz, d2, rsum;
  DEM_KERNEL_INLINE_CTOR PairGeometry(const ParticleColumns& p, const typename P::I& ia, const typename P::I& ib)
      : dx(gather<P>(p.pos_x, ib) - gather<P>(p.pos_x, ia)),
        dy(gather<P>(p.pos_y, ib) - gather<P>(p.pos_y, ia)),
        dz(gather<P>(p.pos_z, ib) - gather<P>(p.pos_z, ia)),
        d2(dx * dx + dy * dy + dz * dz),
        rsum(gather<P>(p.radius, ia) + gather<P>(p.radius, ib)) {}
  /// coincident centres have no normal: no force
  typename P::M touching() const { return (d2 < rsum * rsum) & (d2 > P::broadcast(0.0)); }
};

template <class P>
void pair_filter(FilterArgs& f) {
  constexpr std::size_t W = P::width;
  for (std::size_t i = f.begin; i < f.end; i += W) {
    const std::size_t n = f.end - i < W ? f.end - i : W;
    if (f.gap_at_rebuild != nullptr) {  // no lane live, every gap wider than can have closed: none touches
      bool apart = true;
      for (std::size_t l = 0; l < n; ++l)
        apart = apart && f.slots.row[i + l] < 0 && f.gap_at_rebuild[i + l] > f.closable;
      if (apart) continue;
    }
    const PairGeometry<P> g(f.particles, lane_indices<P>(f.slots.a + i, n), lane_indices<P>(f.slots.b + i, n));
    if (f.bridging_laws == nullptr) {
      classify_batch<P>(f, i, n, g.touching());
    } else {
      const typename P::V reach = g.rsum + rupture_lanes<P>(f, i, n);
      classify_batch_bridging<P>(f, i, n, g.touching(), (g.d2 < reach * reach) & (g.d2 > P::broadcast(0.0)));
    }
  }
}

inline constexpr std::uint32_t kWallStride = sizeof(WallGeometry) / sizeof(double);
static_assert(sizeof(WallGeometry) == 13 * sizeof(double));

/// Each lane's wall; `scaled` holds wall index * kWallStride.
template <class P>
struct WallLanes {
  using V = typename P::V;
  V kind, px, py, pz, ax, ay, az, radius, height, angular_velocity, vx, vy, vz;
  DEM_KERNEL_INLINE_CTOR WallLanes(const WallGeometry* walls, const typename P::I& scaled) {
    const double* w = &walls[0].kind;
    kind = gather<P>(w + 0, scaled);
    px = gather<P>(w + 1, scaled);
    py = gather<P>(w + 2, scaled);
    pz = gather<P>(w + 3, scaled);
    ax = gather<P>(w + 4, scaled);
    ay = gather<P>(w + 5, scaled);
    az = gather<P>(w + 6, scaled);
    radius = gather<P>(w + 7, scaled);
    height = gather<P>(w + 8, scaled);
    angular_velocity = gather<P>(w + 9, scaled);
    vx = gather<P>(w + 10, scaled);
    vy = gather<P>(w + 11, scaled);
    vz = gather<P>(w + 12, scaled);
  }
};

template <class V>
struct WallTouchLanes {
  V overlap, nx, ny, nz;
};

/// Overlap (> 0 touching; -1 outside the wall's extent) and unit normal particle -> wall, per
/// lane's wall kind. `margin` widens finite walls (used to find candidates).
template <class P>
DEM_KERNEL_INLINE WallTouchLanes<typename P::V> wall_touch(const WallLanes<P>& w, const typename P::V& x,
                                                           const typename P::V& y, const typename P::V& z,
                                                           const typename P::V& r, const typename P::V& margin) {
  using V = typename P::V;
  using M = typename P::M;
  const V zero = P::broadcast(0.0), none = P::broadcast(-1.0);
  const V rx = x - w.px, ry = y - w.py, rz = z - w.pz;
  const V s = rx * w.ax + ry * w.ay + rz * w.az;  // along the axis / normal
  const V qx = rx - s * w.ax, qy = ry - s * w.ay, qz = rz - s * w.az;
  const V q2 = qx * qx + qy * qy + qz * qz;
  // plane: r - s; disk: the same where the centre projects inside the radius
  const V reach = w.radius + margin;
  const V overlap_disk = vselect(q2 <= reach * reach, r - s, none);
  // cylinder, inner side: |q| + r - R inside the axial extent (no normal on the axis)
  const V q = vsqrt(q2);
  const M has_normal = q > zero;
  const M in_extent = (s >= zero - margin) & (s <= w.height + margin) & has_normal;
  const V safe_q = vselect(has_normal, q, P::broadcast(1.0));
  const V overlap_cylinder = vselect(in_extent, q + r - w.radius, none);
  const M is_plane = w.kind == P::broadcast(kWallPlane), is_cylinder = w.kind == P::broadcast(kWallCylinder);
  WallTouchLanes<V> t;
  t.overlap = vselect(is_plane, r - s, vselect(is_cylinder, overlap_cylinder, overlap_disk));
  t.nx = vselect(is_cylinder, qx / safe_q, zero - w.ax);
  t.ny = vselect(is_cylinder, qy / safe_q, zero - w.ay);
  t.nz = vselect(is_cylinder, qz / safe_q, zero - w.az);
  return t;
}

template <class P>
void wall_filter(FilterArgs& f) {
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = f.particles;
  for (std::size_t i = f.begin; i < f.end; i += W) {
    const std::size_t n = f.end - i < W ? f.end - i : W;
    const typename P::I ia = lane_indices<P>(f.slots.a + i, n);
    const WallLanes<P> w(f.walls, P::scale_index(lane_indices<P>(f.slots.b + i, n), kWallStride));
    const WallTouchLanes<typename P::V> t =
        wall_touch<P>(w, gather<P>(p.pos_x, ia), gather<P>(p.pos_y, ia), gather<P>(p.pos_z, ia),
                      gather<P>(p.radius, ia), P::broadcast(0.0));
    if (f.bridging_laws == nullptr)
      classify_batch<P>(f, i, n, t.overlap > P::broadcast(0.0));
    else  // a gap below the rupture holds; outside a finite wall's extent (overlap -1 m) it does not
      classify_batch_bridging<P>(f, i, n, t.overlap > P::broadcast(0.0),
                                 t.overlap > P::broadcast(0.0) - rupture_lanes<P>(f, i, n));
  }
}

/// The models of kernels/laws/models.hpp as composed laws (their parts' adapters give
/// `needs_radius` and `evaluate`).
template <class Normal, class Tangential>
struct ModelParts {
  template <class Cohesion>
  using with = ComposedLaw<Normal, Tangential, Cohesion>;
};

template <class P>
DEM_KERNEL_INLINE ContactHistory<typename P::V> load_history(const ContactColumns& c, std::size_t r) {
  return {P::load(c.overlap_max + r), P::load(c.spring_x + r), P::load(c.spring_y + r), P::load(c.spring_z + r)};
}

/// Everything after the law: total force on a, torques about the shared contact point, the
/// statistics; stored to rows [r, r + W) (the caller pads short tails, see law_rows).
///
/// Rolling: whether the world runs a rolling pass, the only reader of the elastic force and the
/// stiffnesses (they are stored only then); the cohesion force is stored only by a law with
/// cohesion (a row without keeps its fresh 0; the host zeroes the column when the laws change).
template <class P, bool Rolling, bool Cohesion, bool OverlapPeak>
DEM_KERNEL_INLINE void finish_rows(const ContactColumns& c, std::size_t r, const ContactKinematics<typename P::V>& k,
                                   const ContactForce<typename P::V>& f, const ContactHistory<typename P::V>& h,
                                   const typename P::V& lever_a, const typename P::V& lever_b, const typename P::V& dt,
                                   const typename P::V& ax, const typename P::V& ay, const typename P::V& az) {
  using V = typename P::V;
  // where the normal force peaks: the contact point x_a + lever_a n (the collision's location)
  const V old_max = P::load(c.max_normal_force + r);
  const typename P::M peak = f.normal > old_max;
  P::store(c.peak_x + r, vselect(peak, ax + lever_a * k.nx, P::load(c.peak_x + r)));
  P::store(c.peak_y + r, vselect(peak, ay + lever_a * k.ny, P::load(c.peak_y + r)));
  P::store(c.peak_z + r, vselect(peak, az + lever_a * k.nz, P::load(c.peak_z + r)));
  const V fx = f.tx - f.normal * k.nx, fy = f.ty - f.normal * k.ny, fz = f.tz - f.normal * k.nz;
  // torque = lever * (n x F_t) on both bodies
  const V cx = k.ny * f.tz - k.nz * f.ty, cy = k.nz * f.tx - k.nx * f.tz, cz = k.nx * f.ty - k.ny * f.tx;
  const V impact = P::load(c.impact_speed + r);
  P::store(c.impact_speed + r, vselect(P::is_nan(impact), f.approach_speed, impact));
  P::store(c.max_normal_force + r, vmax(P::load(c.max_normal_force + r), f.normal));
  P::store(c.work + r, P::load(c.work + r) - (fx * k.vx + fy * k.vy + fz * k.vz) * dt);
  P::store(c.force_time + r, P::load(c.force_time + r) + vselect(f.normal > P::broadcast(0.0), dt, P::broadcast(0.0)));
  P::store(c.impulse + r, P::load(c.impulse + r) + f.normal * dt);
  P::store(c.overlap_max + r, h.overlap_max);
  // a law whose history delta_max moves back (hooke_hysteresis' adhesive branch) keeps the true peak
  // for the statistics apart; for the others delta_max is the peak
  if constexpr (OverlapPeak) P::store(c.overlap_peak + r, vmax(P::load(c.overlap_peak + r), k.overlap));
  P::store(c.spring_x + r, h.sx);
  P::store(c.spring_y + r, h.sy);
  P::store(c.spring_z + r, h.sz);
  P::store(c.overlap + r, k.overlap);
  P::store(c.nx + r, k.nx);
  P::store(c.ny + r, k.ny);
  P::store(c.nz + r, k.nz);
  P::store(c.normal_force + r, f.normal);
  if constexpr (Rolling) {
    P::store(c.elastic_force + r, f.elastic);
    P::store(c.normal_stiffness + r, f.normal_stiffness);
    P::store(c.tangential_stiffness + r, f.tangential_stiffness);
  }
  if constexpr (Cohesion) P::store(c.cohesion_force + r, f.cohesion);
  P::store(c.fa_x + r, fx);
  P::store(c.fa_y + r, fy);
  P::store(c.fa_z + r, fz);
  P::store(c.ta_x + r, lever_a * cx);
  P::store(c.ta_y + r, lever_a * cy);
  P::store(c.ta_z + r, lever_a * cz);
  P::store(c.tb_x + r, lever_b * cx);
  P::store(c.tb_y + r, lever_b * cy);
  P::store(c.tb_z + r, lever_b * cz);
  P::store(c.vr_x + r, k.vx);
  P::store(c.vr_y + r, k.vy);
  P::store(c.vr_z + r, k.vz);
}

template <class P, class Model, bool Rolling>
DEM_BATCH_FUNCTION void pair_law_batch(const LawArgs& g, std::size_t r, const typename P::I& ia,
                                       const typename P::I& ib, const typename P::I& lw) {
  using V = typename P::V;
  const ParticleColumns& p = g.particles;
  const V dt = P::broadcast(g.dt), half = P::broadcast(0.5);
  const PairGeometry<P> geo(p, ia, ib);
  const V d = vsqrt(geo.d2);
  ContactKinematics<V> k;
  k.overlap = geo.rsum - d;
  k.nx = geo.dx / d;
  k.ny = geo.dy / d;
  k.nz = geo.dz / d;
  const V lever_a = gather<P>(p.radius, ia) - half * k.overlap, lever_b = gather<P>(p.radius, ib) - half * k.overlap;
  // v_a + w_a x (lever_a n) - v_b - w_b x (-lever_b n)
  const V wx = lever_a * gather<P>(p.omega_x, ia) + lever_b * gather<P>(p.omega_x, ib);
  const V wy = lever_a * gather<P>(p.omega_y, ia) + lever_b * gather<P>(p.omega_y, ib);
  const V wz = lever_a * gather<P>(p.omega_z, ia) + lever_b * gather<P>(p.omega_z, ib);
  k.vx = gather<P>(p.vel_x, ia) - gather<P>(p.vel_x, ib) + (wy * k.nz - wz * k.ny);
  k.vy = gather<P>(p.vel_y, ia) - gather<P>(p.vel_y, ib) + (wz * k.nx - wx * k.nz);
  k.vz = gather<P>(p.vel_z, ia) - gather<P>(p.vel_z, ib) + (wx * k.ny - wy * k.nx);
  const V ma = gather<P>(p.mass, ia), mb = gather<P>(p.mass, ib);
  k.m_eff = ma * mb / (ma + mb);
  k.sqrt_m_eff = vsqrt(k.m_eff);
  k.r_eff = P::broadcast(0.0);
  if constexpr (Model::needs_radius) {
    const V ra = gather<P>(p.radius, ia), rb = gather<P>(p.radius, ib);
    k.r_eff = ra * rb / (ra + rb);
  }
  if constexpr (Model::needs_radii) k.ra = gather<P>(p.radius, ia), k.rb = gather<P>(p.radius, ib);
  ContactHistory<V> h = load_history<P>(g.rows, r);
  const ContactForce<V> f = Model::template force<P, true>(g.laws, lw, k, h, dt, g.hooke_iterations);
  finish_rows<P, Rolling, Model::has_cohesion, Model::keeps_overlap_peak>(
      g.rows, r, k, f, h, lever_a, lever_b, dt, gather<P>(p.pos_x, ia), gather<P>(p.pos_y, ia), gather<P>(p.pos_z, ia));
}

/// A particle against a surface whose overlap, normal (particle -> wall) and velocity at the
/// contact point are known: kinematics, the law, the outputs.
template <class P, class Model, bool Rolling>
DEM_KERNEL_INLINE void surface_contact(const LawArgs& g, std::size_t r, const typename P::I& ia,
                                       const typename P::I& lw, ContactKinematics<typename P::V>& k,
                                       const typename P::V& lever, const typename P::V& uwx, const typename P::V& uwy,
                                       const typename P::V& uwz) {
  using V = typename P::V;
  const ParticleColumns& p = g.particles;
  const V dt = P::broadcast(g.dt);
  const V wx = lever * gather<P>(p.omega_x, ia), wy = lever * gather<P>(p.omega_y, ia),
          wz = lever * gather<P>(p.omega_z, ia);
  k.vx = gather<P>(p.vel_x, ia) + (wy * k.nz - wz * k.ny) - uwx;
  k.vy = gather<P>(p.vel_y, ia) + (wz * k.nx - wx * k.nz) - uwy;
  k.vz = gather<P>(p.vel_z, ia) + (wx * k.ny - wy * k.nx) - uwz;
  k.m_eff = gather<P>(p.mass, ia);  // a wall: m_eff = m, R_eff = r
  k.sqrt_m_eff = vsqrt(k.m_eff);
  k.r_eff = Model::needs_radius ? gather<P>(p.radius, ia) : P::broadcast(0.0);
  if constexpr (Model::needs_radii) k.ra = gather<P>(p.radius, ia), k.rb = k.ra;
  ContactHistory<V> h = load_history<P>(g.rows, r);
  const ContactForce<V> f = Model::template force<P, false>(g.laws, lw, k, h, dt, g.hooke_iterations);
  finish_rows<P, Rolling, Model::has_cohesion, Model::keeps_overlap_peak>(
      g.rows, r, k, f, h, lever, P::broadcast(0.0), dt, gather<P>(p.pos_x, ia), gather<P>(p.pos_y, ia),
      gather<P>(p.pos_z, ia));
}

template <class P, class Model, bool Rolling>
DEM_BATCH_FUNCTION void wall_law_batch(const LawArgs& g, std::size_t r, const typename P::I& ia,
                                       const typename P::I& wi, const typename P::I& lw) {
  using V = typename P::V;
  const ParticleColumns& p = g.particles;
  const V half = P::broadcast(0.5);
  const WallLanes<P> w(g.walls, P::scale_index(wi, kWallStride));
  const V x = gather<P>(p.pos_x, ia), y = gather<P>(p.pos_y, ia), z = gather<P>(p.pos_z, ia);
  const V radius = gather<P>(p.radius, ia);
  const WallTouchLanes<V> t = wall_touch<P>(w, x, y, z, radius, P::broadcast(0.0));
  ContactKinematics<V> k;
  k.overlap = t.overlap;
  k.nx = t.nx;
  k.ny = t.ny;
  k.nz = t.nz;
  const V lever = radius - half * k.overlap;
  // contact point c = x + lever n; wall surface velocity there = v_w + w_w axis x (c - point)
  const V cx = x + lever * k.nx - w.px, cy = y + lever * k.ny - w.py, cz = z + lever * k.nz - w.pz;
  const V ox = w.angular_velocity * w.ax, oy = w.angular_velocity * w.ay, oz = w.angular_velocity * w.az;
  const V uwx = w.vx + (oy * cz - oz * cy), uwy = w.vy + (oz * cx - ox * cz), uwz = w.vz + (ox * cy - oy * cx);
  surface_contact<P, Model, Rolling>(g, r, ia, lw, k, lever, uwx, uwy, uwz);
}

/// Rows whose geometry a geometry pass (the hatched plate's) already stored.
template <class P, class Model, bool Rolling>
DEM_BATCH_FUNCTION void surface_law_batch(const LawArgs& g, std::size_t r, const typename P::I& ia,
                                          const typename P::I&, const typename P::I& lw) {
  using V = typename P::V;
  const ContactColumns& c = g.rows;
  ContactKinematics<V> k;
  k.overlap = P::load(c.overlap + r);
  k.nx = P::load(c.nx + r);
  k.ny = P::load(c.ny + r);
  k.nz = P::load(c.nz + r);
  const V lever = gather<P>(g.particles.radius, ia) - P::broadcast(0.5) * k.overlap;
  surface_contact<P, Model, Rolling>(g, r, ia, lw, k, lever, P::load(c.uw_x + r), P::load(c.uw_y + r),
                                     P::load(c.uw_z + r));
}

/// Runs Batch over rows [begin, end): full batches in place; a short tail through a padded copy
/// of its rows (padding repeats the last row, whose results are then simply not copied back).
template <class P, class Batch>
inline void law_rows(const LawArgs& g, Batch batch) {
  constexpr std::size_t W = P::width;
  const ContactColumns& c = g.rows;
  std::size_t r = g.begin;
  const std::uint32_t fields = static_cast<std::uint32_t>(kLawFields);
  for (; r + W <= g.end; r += W)
    batch(g, r, P::load_index(c.a + r), P::load_index(c.b + r), P::scale_index(P::load_index(c.law + r), fields));
  if (r == g.end) return;
  const std::size_t n = g.end - r;
  // the tail: copy the rows' columns into W-wide scratch, run, copy the n results back (the
  // columns the law writes; contact_row_columns.hpp says which)
  alignas(64) std::uint32_t a[W < 4 ? 4 : W], b[W < 4 ? 4 : W], law[W < 4 ? 4 : W];
  alignas(64) double cols[kLawRowColumns][W];
  double* const src[kLawRowColumns] = {
#define DEM_ROW_X(name, role, initial, what) c.name,
      DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
  };
  for (std::size_t l = 0; l < W; ++l) {
    const std::size_t from = r + (l < n ? l : n - 1);
    a[l] = c.a[from];
    b[l] = c.b[from];
    law[l] = c.law[from];
    for (std::size_t q = 0; q < kLawRowColumns; ++q) cols[q][l] = src[q][from];
  }
  LawArgs t = g;
  t.rows.a = a;
  t.rows.b = b;
  t.rows.law = law;
#define DEM_ROW_X(name, role, initial, what) t.rows.name = cols[kRow_##name];
  DEM_LAW_ROW_COLUMNS(DEM_ROW_X)
#undef DEM_ROW_X
  batch(t, 0, P::load_index(a), P::load_index(b), P::scale_index(P::load_index(law), fields));
  for (std::size_t q = 0; q < kLawRowColumns; ++q)
    if (kLawWritesRowColumn[q])
      for (std::size_t l = 0; l < n; ++l) src[q][r + l] = cols[q][l];
}

template <class M>
struct ModelTag {
  using type = M;
};

/// Calls f(ModelTag<composed law>) for the model and cohesion codes (the host checked them:
/// kernels/laws/models.hpp).
template <class Parts, class F>
inline void with_cohesion(std::uint32_t cohesion, F&& f) {
  switch (cohesion) {
#define DEM_COHESION_X(name)                                                                                     \
  case kCohesion_##name:                                                                                         \
    f(ModelTag<typename Parts::template with<typename CohesionPart<::dem::kernels::kCohesion_##name>::type>>{}); \
    return;
    DEM_COHESION_MODELS(DEM_COHESION_X)
#undef DEM_COHESION_X
    default:
      return;
  }
}
template <class F>
inline void with_model(std::uint32_t model, std::uint32_t cohesion, F&& f) {
  switch (model) {
#define DEM_MODEL_X(name)                                                                                          \
  case kModel_##name:                                                                                              \
    with_cohesion<ModelParts<typename ContactModelParts<::dem::kernels::kModel_##name>::normal,                    \
                             typename ContactModelParts<::dem::kernels::kModel_##name>::tangential>>(cohesion, f); \
    return;
    DEM_CONTACT_MODELS(DEM_MODEL_X)
#undef DEM_MODEL_X
    default:
      return;
  }
}

/// Calls f(args) once per run of rows in [begin, end) whose laws have the same models, with that
/// run's models (rows are grouped by their models at each re-sort, so runs are long: only rows that
/// began since may start short ones). No inner loop branches on a model. A world whose laws share
/// their models: one call over the whole range.
template <class F>
inline void for_model_runs(const LawArgs& g, F&& f) {
  if (g.law_models == nullptr) return f(g);
  std::size_t r = g.begin;
  while (r < g.end) {
    const std::uint32_t code = g.law_models[g.rows.law[r]];
    std::size_t e = r + 1;
    while (e < g.end && g.law_models[g.rows.law[e]] == code) ++e;
    LawArgs run = g;
    run.begin = r, run.end = e;
    run.model = packed_contact_model(code);
    run.cohesion_model = packed_cohesion_model(code);
    run.rolling_model = packed_rolling_model(code);
    run.law_models = nullptr;
    f(run);
    r = e;
  }
}

// The law passes: one instantiation per model (normal + tangential + cohesion), chosen per run.
#define DEM_LAW_PASS(name, batch)                                                                        \
  template <class P, class Model, bool Rolling>                                                          \
  void name##_of(const LawArgs& g) {                                                                     \
    law_rows<P>(g, [](const LawArgs& a, std::size_t r, const typename P::I& ia, const typename P::I& ib, \
                      const typename P::I& lw) { batch<P, Model, Rolling>(a, r, ia, ib, lw); });         \
  }                                                                                                      \
  template <class P>                                                                                     \
  void name(const LawArgs& all) {                                                                        \
    for_model_runs(all, [](const LawArgs& g) {                                                           \
      with_model(g.model, g.cohesion_model, [&](auto tag) {                                              \
        using Model = typename decltype(tag)::type;                                                      \
        if (g.rolling_model == kRolling_none)                                                            \
          name##_of<P, Model, false>(g);                                                                 \
        else                                                                                             \
          name##_of<P, Model, true>(g);                                                                  \
      });                                                                                                \
    });                                                                                                  \
  }
DEM_LAW_PASS(pair_law, pair_law_batch)
DEM_LAW_PASS(surface_law, surface_law_batch)
DEM_LAW_PASS(wall_law, wall_law_batch)
#undef DEM_LAW_PASS

/// Rolling resistance (kernels/laws/rolling.inl) of the rows [r, r + W) the law has evaluated:
/// the relative spin and R* (pairs, or a particle on a wall), the part's torque T (a gets -T, b +T)
/// added to the rows' torques and kept in rolling_torque (on a); the part's spring in rolling_*.
template <class P, class Part, bool Pair>
DEM_BATCH_FUNCTION void rolling_batch(const LawArgs& g, std::size_t r, const typename P::I& ia, const typename P::I& ib,
                                      const typename P::I& lw) {
  using V = typename P::V;
  const ContactColumns& c = g.rows;
  const ParticleColumns& p = g.particles;
  RollingInputs<V> in;
  in.nx = P::load(c.nx + r), in.ny = P::load(c.ny + r), in.nz = P::load(c.nz + r);
  // the cap's normal force: the normal part's alone, or with tangential_reduce with cohesion
  const V total = P::load(c.normal_force + r);
  in.normal_force = vselect(law_field<P>(g.laws, &LawRecord::cohesion_reduce, lw) > P::broadcast(0.0), total,
                            total - P::load(c.cohesion_force + r));
  in.elastic_force = P::load(c.elastic_force + r);
  in.kn = P::load(c.normal_stiffness + r);
  in.kt = P::load(c.tangential_stiffness + r);
  const V ra = gather<P>(p.radius, ia), ma = gather<P>(p.mass, ia);
  const V wax = gather<P>(p.omega_x, ia), way = gather<P>(p.omega_y, ia), waz = gather<P>(p.omega_z, ia);
  in.inertia = P::broadcast(0.0);
  if constexpr (Pair) {
    const V rb = gather<P>(p.radius, ib), mb = gather<P>(p.mass, ib);
    in.r_eff = ra * rb / (ra + rb);
    in.wx = wax - gather<P>(p.omega_x, ib), in.wy = way - gather<P>(p.omega_y, ib),
    in.wz = waz - gather<P>(p.omega_z, ib);
    if constexpr (Part::needs_inertia) {
      const V ia2 = ma * ra * ra, ib2 = mb * rb * rb;
      in.inertia = P::broadcast(1.4) * (ia2 * ib2) / (ia2 + ib2);
    }
  } else {
    const V overlap = P::load(c.overlap + r);
    const V factor = (ra - P::broadcast(0.5) * overlap) / (ra - overlap);
    in.r_eff = ra;
    in.wx = wax * factor, in.wy = way * factor, in.wz = waz * factor;
    if constexpr (Part::needs_inertia) in.inertia = P::broadcast(1.4) * ma * ra * ra;
  }
  V m[3] = {P::load(c.rolling_x + r), P::load(c.rolling_y + r), P::load(c.rolling_z + r)};
  RollingTorque<V> t = Part::template evaluate<P>(g.laws, lw, in, m, P::broadcast(g.dt));
  // across a gap (a liquid bridge's contact outlives the touch): no rolling torque, no spring
  const typename P::M touching = P::load(c.overlap + r) > P::broadcast(0.0);
  t.x = vselect(touching, t.x, P::broadcast(0.0)), t.y = vselect(touching, t.y, P::broadcast(0.0));
  t.z = vselect(touching, t.z, P::broadcast(0.0));
  for (int d = 0; d < 3; ++d) m[d] = vselect(touching, m[d], P::broadcast(0.0));
  P::store(c.rolling_x + r, m[0]);
  P::store(c.rolling_y + r, m[1]);
  P::store(c.rolling_z + r, m[2]);
  const V zero = P::broadcast(0.0);
  P::store(c.rolling_torque_x + r, zero - t.x);
  P::store(c.rolling_torque_y + r, zero - t.y);
  P::store(c.rolling_torque_z + r, zero - t.z);
  P::store(c.ta_x + r, P::load(c.ta_x + r) - t.x);
  P::store(c.ta_y + r, P::load(c.ta_y + r) - t.y);
  P::store(c.ta_z + r, P::load(c.ta_z + r) - t.z);
  if constexpr (Pair) {
    P::store(c.tb_x + r, P::load(c.tb_x + r) + t.x);
    P::store(c.tb_y + r, P::load(c.tb_y + r) + t.y);
    P::store(c.tb_z + r, P::load(c.tb_z + r) + t.z);
  }
}

template <class P, bool Pair, class Part>
void rolling_rows(const LawArgs& g) {
  law_rows<P>(g, [](const LawArgs& a, std::size_t r, const typename P::I& ia, const typename P::I& ib,
                    const typename P::I& lw) { rolling_batch<P, Part, Pair>(a, r, ia, ib, lw); });
}

template <class P, bool Pair>
inline void rolling_of(const LawArgs&, NoRolling*) {}
template <class P, bool Pair, class Part>
inline void rolling_of(const LawArgs& g, Part*) {
  rolling_rows<P, Pair, Part>(g);
}

/// One run of rows of one rolling model (kernels/laws/models.hpp); none runs nothing.
template <class P, bool Pair>
void rolling_run(const LawArgs& g) {
  switch (g.rolling_model) {
#define DEM_ROLLING_X(name) \
  case kRolling_##name:     \
    return rolling_of<P, Pair>(g, static_cast<typename RollingPart<::dem::kernels::kRolling_##name>::type*>(nullptr));
    DEM_ROLLING_MODELS(DEM_ROLLING_X)
#undef DEM_ROLLING_X
    default:
      return;
  }
}

/// The rolling pass: each run of rows of its rolling model (kernels/laws/models.hpp); none runs nothing.
template <class P, bool Pair>
void rolling_pass(const LawArgs& all) {
  for_model_runs(all, [](const LawArgs& g) { rolling_run<P, Pair>(g); });
}

template <class P>
void pair_rolling(const LawArgs& g) {
  rolling_pass<P, true>(g);
}
template <class P>
void wall_rolling(const LawArgs& g) {
  rolling_pass<P, false>(g);
}

/// v += dt/2 F/m, w += dt/2 T/I for one batch at i; the mask flags a non-finite velocity.
template <class L>
DEM_KERNEL_INLINE typename L::M kick_lanes(const KickArgs& k, std::size_t i) {
  using V = typename L::V;
  const V h = L::broadcast(k.half_dt);
  const V a = h * L::load(k.inv_mass + i), b = h * L::load(k.inv_inertia + i);
  V fx, fy, fz;
  if (k.new_forces) {
    const V m = L::load(k.mass + i);
    fx = L::load(k.contact_x + i) + m * L::broadcast(k.gravity[0]);
    fy = L::load(k.contact_y + i) + m * L::broadcast(k.gravity[1]);
    fz = L::load(k.contact_z + i) + m * L::broadcast(k.gravity[2]);
    L::store(k.force_x + i, fx);
    L::store(k.force_y + i, fy);
    L::store(k.force_z + i, fz);
  } else {
    fx = L::load(k.force_x + i);
    fy = L::load(k.force_y + i);
    fz = L::load(k.force_z + i);
  }
  const V vx = L::load(k.vel_x + i) + a * fx;
  const V vy = L::load(k.vel_y + i) + a * fy;
  const V vz = L::load(k.vel_z + i) + a * fz;
  const V wx = L::load(k.omega_x + i) + b * L::load(k.torque_x + i);
  const V wy = L::load(k.omega_y + i) + b * L::load(k.torque_y + i);
  const V wz = L::load(k.omega_z + i) + b * L::load(k.torque_z + i);
  L::store(k.vel_x + i, vx);
  L::store(k.vel_y + i, vy);
  L::store(k.vel_z + i, vz);
  L::store(k.omega_x + i, wx);
  L::store(k.omega_y + i, wy);
  L::store(k.omega_z + i, wz);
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

/// x += dt v for one batch at i; returns |x - x_ref|^2 (x_ref moved by the skin frame when Turn),
/// or +inf where a centre left the domain.
template <class L, bool Turn = false>
DEM_KERNEL_INLINE typename L::V drift_lanes(const DriftArgs& d, std::size_t i) {
  using V = typename L::V;
  using M = typename L::M;
  const V h = L::broadcast(d.dt);
  const V x = L::load(d.pos_x + i) + h * L::load(d.vel_x + i);
  const V y = L::load(d.pos_y + i) + h * L::load(d.vel_y + i);
  const V z = L::load(d.pos_z + i) + h * L::load(d.vel_z + i);
  L::store(d.pos_x + i, x);
  L::store(d.pos_y + i, y);
  L::store(d.pos_z + i, z);
  V rx = L::load(d.ref_x + i), ry = L::load(d.ref_y + i), rz = L::load(d.ref_z + i);
  if constexpr (Turn) {
    const double* m = d.reference_turn;
    const V tx = L::broadcast(d.reference_shift[0]) + L::broadcast(m[0]) * rx + L::broadcast(m[1]) * ry +
                 L::broadcast(m[2]) * rz;
    const V ty = L::broadcast(d.reference_shift[1]) + L::broadcast(m[3]) * rx + L::broadcast(m[4]) * ry +
                 L::broadcast(m[5]) * rz;
    const V tz = L::broadcast(d.reference_shift[2]) + L::broadcast(m[6]) * rx + L::broadcast(m[7]) * ry +
                 L::broadcast(m[8]) * rz;
    rx = tx;
    ry = ty;
    rz = tz;
  }
  const V dx = x - rx, dy = y - ry, dz = z - rz;
  const V d2 = dx * dx + dy * dy + dz * dz;
  const M inside = (x >= L::broadcast(d.lo[0])) & (x <= L::broadcast(d.hi[0])) & (y >= L::broadcast(d.lo[1])) &
                   (y <= L::broadcast(d.hi[1])) & (z >= L::broadcast(d.lo[2])) & (z <= L::broadcast(d.hi[2]));
  return vselect(inside, d2, L::broadcast(__builtin_inf()));
}

template <class P, bool Turn>
double drift_range(const DriftArgs& d) {
  using V = typename P::V;
  std::size_t i = d.begin;
  // per lane the largest and the second largest value (max and min are exact: any order gives them)
  V m1 = P::broadcast(0.0), m2 = P::broadcast(0.0);
  for (; i + P::width <= d.end; i += P::width) {
    const V v = drift_lanes<P, Turn>(d, i);
    m2 = vmax(m2, vmin(m1, v));
    m1 = vmax(m1, v);
  }
  alignas(64) double first[P::width], second[P::width];
  P::to_lanes(first, m1);
  P::to_lanes(second, m2);
  double out = 0.0, next = 0.0;  // the two largest of the range
  auto take = [&](double v) {
    if (v > out) {
      next = out;
      out = v;
    } else if (v > next) {
      next = v;
    }
  };
  for (std::size_t l = 0; l < P::width; ++l) {
    take(first[l]);
    take(second[l]);
  }
  for (; i < d.end; ++i) take(drift_lanes<ScalarPolicy, Turn>(d, i));
  if (d.second_largest) *d.second_largest = next;
  return out;
}

template <class P>
double drift(const DriftArgs& d) {
  return d.turn_reference ? drift_range<P, true>(d) : drift_range<P, false>(d);
}

template <class P>
std::size_t wall_candidates(const WallCandidateArgs& a) {
  constexpr std::size_t W = P::width;
  const ParticleColumns& p = a.particles;
  const WallLanes<P> w(a.wall, P::scale_index(P::load_index(kZeroIndices), kWallStride));
  const typename P::V margin = P::broadcast(a.margin);
  std::size_t count = 0;
  for (std::size_t i = a.begin; i < a.end; i += W) {
    const std::size_t n = a.end - i < W ? a.end - i : W;
    const typename P::I ia = lane_indices<P>(kLaneOffsets, n);  // i + lane, via the base pointers below
    const WallTouchLanes<typename P::V> t =
        wall_touch<P>(w, gather<P>(p.pos_x + i, ia), gather<P>(p.pos_y + i, ia), gather<P>(p.pos_z + i, ia),
                      gather<P>(p.radius + i, ia), margin);
    const typename P::M near = t.overlap > P::broadcast(0.0) - margin;
    if (!P::any(near)) continue;
    alignas(64) double m[W];
    P::mask_lanes(near, m);
    for (std::size_t l = 0; l < n; ++l)
      if (m[l] != 0.0) a.out[count++] = static_cast<std::uint32_t>(i + l);
  }
  return count;
}

/// The candidate test every path shares: |x_j - x_i|^2 < (r_i + extra + r_j)^2, per lane. On the
/// wide paths a j range shorter than a batch, or its tail, is read as the batch that ends at j_end
/// (lanes before j masked off), so no scalar remainder loop runs; ranges are a few cells long.
template <class P>
std::size_t pair_candidates(const PairCandidateArgs& a) {
  using V = typename P::V;
  constexpr std::size_t W = P::width;
  const double* __restrict px = a.pos_x, * __restrict py = a.pos_y, * __restrict pz = a.pos_z, * __restrict rad = a.radius;
  const std::uint32_t* __restrict id = a.id;
  std::uint32_t* __restrict out_a = a.out_a, * __restrict out_b = a.out_b;
  double* __restrict out_gap = a.out_gap;
  const double extra = a.extra;
  const std::uint32_t i_begin = a.i_begin, i_end = a.i_end, row_begin = a.j_begin, row_end = a.j_end;
  const bool same = a.same_range;
  std::size_t count = a.count;
  auto emit = [&](std::uint32_t i, std::uint32_t j, double d2) {
    const bool i_first = id[i] < id[j];
    out_a[count] = i_first ? i : j;
    out_b[count] = i_first ? j : i;
    if (out_gap) out_gap[count] = __builtin_sqrt(d2) - (rad[i] + rad[j]);
    ++count;
  };
  for (std::uint32_t i = i_begin; i < i_end; ++i) {
    const double xi = px[i], yi = py[i], zi = pz[i], ri = rad[i] + extra;
    const std::uint32_t j_end = same ? i_end : row_end;
    std::uint32_t j = same ? i + 1 : row_begin;
    if constexpr (W > 1) {
      if (j_end >= W) {  // else too few particles in the world for one batch: the scalar loop below
        const V x = P::broadcast(xi), y = P::broadcast(yi), z = P::broadcast(zi), r = P::broadcast(ri);
        while (j < j_end) {
          const std::uint32_t at = j + W <= j_end ? j : j_end - static_cast<std::uint32_t>(W);
          const V dx = P::load(px + at) - x, dy = P::load(py + at) - y, dz = P::load(pz + at) - z;
          const V reach = r + P::load(rad + at);
          const V d2 = dx * dx + dy * dy + dz * dz;
          std::uint64_t bits = P::mask_bits(d2 < reach * reach);
          bits &= ~((std::uint64_t{1} << (j - at)) - 1);  // lanes before j were done (or are not ours)
          if (bits != 0) {
            alignas(64) double d2_lanes[W];
            P::to_lanes(d2_lanes, d2);
            for (; bits != 0; bits &= bits - 1) {
              const auto l = static_cast<std::uint32_t>(__builtin_ctzll(bits));
              emit(i, at + l, d2_lanes[l]);
            }
          }
          j = at + static_cast<std::uint32_t>(W);
        }
      }
    }
    for (; j < j_end; ++j) {
      const double dx = px[j] - xi, dy = py[j] - yi, dz = pz[j] - zi;
      const double reach = ri + rad[j];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < reach * reach) emit(i, j, d2);
    }
  }
  return count;
}

template <class P>
constexpr KernelTable make_table(const char* name) {
  return {name,      &pair_filter<P>,     &pair_law<P>,    &wall_filter<P>,     &wall_law<P>,     &kick<P>,
          &drift<P>, &wall_candidates<P>, &surface_law<P>, &pair_candidates<P>, &pair_rolling<P>, &wall_rolling<P>};
}
