// The reference contact passes: plain scalar code, one contact at a time. The regression oracle
// of every fast path: those must reproduce these bits.
#include <cmath>

#include "pass_args.hpp"

namespace dem::kernels {
namespace reference {
#include "scalar_ops.inl"
#include "walton_braun_kernel.inl"
}  // namespace reference

namespace {

using reference::ContactHistory;
using reference::ContactKinematics;
using reference::LawLanes;

LawLanes<double> lanes_of(const LawRecord& r) {
  return {r.k_load,      r.k_unload,         r.plastic_fraction,   r.damping_load,
          r.damping_unload, r.k_tangential, r.inv_k_tangential, r.damping_tangential,
          r.friction};
}

/// Evaluates the law for slot i with the given kinematics and writes force, torques and
/// statistics; `lever_a`, `lever_b` are the distances from the centres to the contact point.
void evaluate_slot(const PassArgs& args, std::size_t i, const ContactKinematics<double>& k,
                   double lever_a, double lever_b) {
  detail::ContactSlots& s = *args.slots;
  if (!s.active[i]) {  // first touch: fresh history
    s.active[i] = 1;
    s.overlap_max[i] = 0.0;
    s.spring_x[i] = s.spring_y[i] = s.spring_z[i] = 0.0;
    s.start_step[i] = args.step;
    s.max_normal_force[i] = 0.0;
    s.work[i] = 0.0;
    s.impact_speed[i] = k.vx * k.nx + k.vy * k.ny + k.vz * k.nz;
    args.began->push_back(static_cast<std::uint32_t>(i));
  }
  ContactHistory<double> h{s.overlap_max[i], s.spring_x[i], s.spring_y[i], s.spring_z[i]};
  const auto f = reference::walton_braun_contact(lanes_of(args.laws[s.law[i]]), k, h, args.dt);
  s.overlap_max[i] = h.overlap_max;
  s.spring_x[i] = h.sx; s.spring_y[i] = h.sy; s.spring_z[i] = h.sz;

  const double fx = f.tx - f.normal * k.nx, fy = f.ty - f.normal * k.ny, fz = f.tz - f.normal * k.nz;
  // torque = lever * (n x F_t); both bodies turn about the same contact point.
  const double cx = k.ny * f.tz - k.nz * f.ty, cy = k.nz * f.tx - k.nx * f.tz, cz = k.nx * f.ty - k.ny * f.tx;
  s.overlap[i] = k.overlap;
  s.nx[i] = k.nx; s.ny[i] = k.ny; s.nz[i] = k.nz;
  s.normal_force[i] = f.normal;
  s.fa_x[i] = fx; s.fa_y[i] = fy; s.fa_z[i] = fz;
  s.ta_x[i] = lever_a * cx; s.ta_y[i] = lever_a * cy; s.ta_z[i] = lever_a * cz;
  s.tb_x[i] = lever_b * cx; s.tb_y[i] = lever_b * cy; s.tb_z[i] = lever_b * cz;
  s.vr_x[i] = k.vx; s.vr_y[i] = k.vy; s.vr_z[i] = k.vz;
  s.max_normal_force[i] = reference::vmax(s.max_normal_force[i], f.normal);
  s.work[i] = s.work[i] - (fx * k.vx + fy * k.vy + fz * k.vz) * args.dt;
}

void end_if_active(const PassArgs& args, std::size_t i) {
  if (args.slots->active[i]) {
    args.slots->active[i] = 0;
    args.ended->push_back(static_cast<std::uint32_t>(i));
  }
}

}  // namespace

void pair_pass_reference(const PassArgs& args) {
  const ParticleColumns& p = args.particles;
  detail::ContactSlots& s = *args.slots;
  for (std::size_t i = args.begin; i < args.end; ++i) {
    const std::uint32_t a = s.a[i], b = s.b[i];
    const double dx = p.pos_x[b] - p.pos_x[a], dy = p.pos_y[b] - p.pos_y[a], dz = p.pos_z[b] - p.pos_z[a];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double rsum = p.radius[a] + p.radius[b];
    if (!(d2 < rsum * rsum) || !(d2 > 0.0)) {  // coincident centres have no normal: no force
      end_if_active(args, i);
      continue;
    }
    const double d = std::sqrt(d2);
    const double overlap = rsum - d;
    ContactKinematics<double> k;
    k.overlap = overlap;
    k.nx = dx / d; k.ny = dy / d; k.nz = dz / d;
    const double lever_a = p.radius[a] - 0.5 * overlap, lever_b = p.radius[b] - 0.5 * overlap;
    // v_a + w_a x (lever_a n) - v_b - w_b x (-lever_b n)
    const double wx = lever_a * p.omega_x[a] + lever_b * p.omega_x[b];
    const double wy = lever_a * p.omega_y[a] + lever_b * p.omega_y[b];
    const double wz = lever_a * p.omega_z[a] + lever_b * p.omega_z[b];
    k.vx = p.vel_x[a] - p.vel_x[b] + (wy * k.nz - wz * k.ny);
    k.vy = p.vel_y[a] - p.vel_y[b] + (wz * k.nx - wx * k.nz);
    k.vz = p.vel_z[a] - p.vel_z[b] + (wx * k.ny - wy * k.nx);
    k.sqrt_m_eff = std::sqrt(p.mass[a] * p.mass[b] / (p.mass[a] + p.mass[b]));
    evaluate_slot(args, i, k, lever_a, lever_b);
  }
}

WallTouch wall_touch_reference(const WallGeometry& w, double x, double y, double z, double r) {
  const double rx = x - w.point[0], ry = y - w.point[1], rz = z - w.point[2];
  const double s = rx * w.axis[0] + ry * w.axis[1] + rz * w.axis[2];  // along the axis/normal
  WallTouch t{-1.0, 0.0, 0.0, 0.0};
  switch (w.kind) {
    case WallKind::plane:
      t = {r - s, -w.axis[0], -w.axis[1], -w.axis[2]};
      break;
    case WallKind::disk: {
      const double qx = rx - s * w.axis[0], qy = ry - s * w.axis[1], qz = rz - s * w.axis[2];
      if (qx * qx + qy * qy + qz * qz <= w.radius * w.radius) t = {r - s, -w.axis[0], -w.axis[1], -w.axis[2]};
      break;
    }
    case WallKind::cylinder: {
      if (!(s >= 0.0 && s <= w.height)) break;
      const double qx = rx - s * w.axis[0], qy = ry - s * w.axis[1], qz = rz - s * w.axis[2];
      const double q = std::sqrt(qx * qx + qy * qy + qz * qz);
      if (!(q > 0.0)) break;  // on the axis: no defined normal, and far from the wall anyway
      t = {q + r - w.radius, qx / q, qy / q, qz / q};
      break;
    }
  }
  return t;
}

void wall_pass_reference(const PassArgs& args) {
  const ParticleColumns& p = args.particles;
  detail::ContactSlots& s = *args.slots;
  for (std::size_t i = args.begin; i < args.end; ++i) {
    const std::uint32_t a = s.a[i];
    const WallGeometry& w = args.walls[s.b[i]];
    const WallTouch t = wall_touch_reference(w, p.pos_x[a], p.pos_y[a], p.pos_z[a], p.radius[a]);
    if (!(t.overlap > 0.0)) {
      end_if_active(args, i);
      continue;
    }
    ContactKinematics<double> k;
    k.overlap = t.overlap;
    k.nx = t.nx; k.ny = t.ny; k.nz = t.nz;
    const double lever = p.radius[a] - 0.5 * t.overlap;
    // contact point c = x + lever n; wall surface velocity there = v_w + w_w axis x (c - point)
    const double cx = p.pos_x[a] + lever * k.nx - w.point[0];
    const double cy = p.pos_y[a] + lever * k.ny - w.point[1];
    const double cz = p.pos_z[a] + lever * k.nz - w.point[2];
    const double ox = w.angular_velocity * w.axis[0], oy = w.angular_velocity * w.axis[1],
                 oz = w.angular_velocity * w.axis[2];
    const double uwx = w.velocity[0] + (oy * cz - oz * cy);
    const double uwy = w.velocity[1] + (oz * cx - ox * cz);
    const double uwz = w.velocity[2] + (ox * cy - oy * cx);
    const double wx = lever * p.omega_x[a], wy = lever * p.omega_y[a], wz = lever * p.omega_z[a];
    k.vx = p.vel_x[a] + (wy * k.nz - wz * k.ny) - uwx;
    k.vy = p.vel_y[a] + (wz * k.nx - wx * k.nz) - uwy;
    k.vz = p.vel_z[a] + (wx * k.ny - wy * k.nx) - uwz;
    k.sqrt_m_eff = std::sqrt(p.mass[a]);
    evaluate_slot(args, i, k, lever, 0.0);
  }
}

}  // namespace dem::kernels
