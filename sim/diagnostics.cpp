#include "sim/diagnostics.h"

#include "sim/angles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sim {

BedProfile bed_profile(const std::vector<double>& z, const std::vector<double>& radius,
                       const Box& box) {
  BedProfile b;
  if (z.empty()) return b;
  double rmin = radius[0];
  for (double r : radius) rmin = std::min(rmin, r);
  b.slab = rmin;
  const int ns = std::max(1, static_cast<int>(std::ceil(box.lz / b.slab)));
  b.fraction.assign(static_cast<std::size_t>(ns), 0.0);
  // Volume of a sphere (radius r, centre 0) below height t: pi (r^2 t - t^3/3 + 2 r^3/3).
  auto below = [](double r, double t) {
    t = std::clamp(t, -r, r);
    return kPi * (r * r * t - t * t * t / 3.0 + 2.0 * r * r * r / 3.0);
  };
  double ztop = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double r = radius[i], zc = z[i];
    ztop = std::max(ztop, zc + r);
    const int s0 = std::clamp(static_cast<int>((zc - r) / b.slab), 0, ns - 1);
    const int s1 = std::clamp(static_cast<int>((zc + r) / b.slab), 0, ns - 1);
    for (int s = s0; s <= s1; ++s)
      b.fraction[static_cast<std::size_t>(s)] +=
          below(r, (s + 1) * b.slab - zc) - below(r, s * b.slab - zc);
  }
  const double slab_volume = b.slab * box.lx * box.ly;
  for (double& f : b.fraction) f /= slab_volume;
  // Bulk: median over the slabs from 2 d above the floor (wall ordering) up to 60% of the top.
  std::vector<double> core;
  for (int s = 0; s < ns; ++s) {
    const double zmid = (s + 0.5) * b.slab;
    if (zmid > 4 * rmin && zmid < 0.6 * ztop)
      core.push_back(b.fraction[static_cast<std::size_t>(s)]);
  }
  if (core.empty())
    for (int s = 0; s < ns && (s + 0.5) * b.slab < ztop; ++s)
      core.push_back(b.fraction[static_cast<std::size_t>(s)]);
  std::nth_element(core.begin(), core.begin() + static_cast<std::ptrdiff_t>(core.size() / 2),
                   core.end());
  b.bulk_fraction = core[core.size() / 2];
  const double half = 0.5 * b.bulk_fraction;
  for (int s = ns - 1; s >= 0; --s) {
    const double f = b.fraction[static_cast<std::size_t>(s)];
    if (f >= half) {
      // Linear interpolation between slab centres s and s+1.
      const double f_up = s + 1 < ns ? b.fraction[static_cast<std::size_t>(s + 1)] : 0.0;
      const double w = (f - half) / std::max(1e-300, f - f_up);
      b.height = (s + 0.5 + std::clamp(w, 0.0, 1.0)) * b.slab;
      break;
    }
  }
  return b;
}

Diagnostics compute_diagnostics(const State& s) {
  const Particles& p = s.particles;
  Diagnostics d;
  d.time = s.time;
  d.step = s.step;
  double mass = 0, max2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = 1.0 / p.inv_mass[i], inertia = 1.0 / p.inv_inertia[i];
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    d.kinetic_energy += 0.5 * m * v2;
    d.rotational_energy +=
        0.5 * inertia * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
    d.rms_speed += v2;
    max2 = std::max(max2, v2);
    mass += m;
    d.com_x += m * p.x[i];
    d.com_y += m * p.y[i];
    d.com_z += m * p.z[i];
    d.momentum_x += m * p.vx[i];
    d.momentum_y += m * p.vy[i];
    d.momentum_z += m * p.vz[i];
  }
  if (p.size() > 0) {
    d.rms_speed = std::sqrt(d.rms_speed / static_cast<double>(p.size()));
    d.com_x /= mass;
    d.com_y /= mass;
    d.com_z /= mass;
  }
  d.max_speed = std::sqrt(max2);
  d.contacts = s.contact_stats.pp_contacts;
  d.wall_contacts = s.contact_stats.pw_contacts;
  d.max_overlap = s.contact_stats.max_overlap;
  // Mean overlap of the bottom contacts (the bed's weight compresses them most).
  const NeighborList& nl = s.neighbors;
  double sum = 0;
  std::size_t count = 0;
  if (nl.row_start.size() == p.size() + 1) {
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
        const std::uint32_t j = nl.partner[k];
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
        const double rs = p.radius[i] + p.radius[j];
        const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (dist < rs && 0.5 * (p.z[i] + p.z[j]) < 5.0 * rs) {
          sum += (rs - dist) / rs;
          ++count;
        }
      }
  }
  d.bottom_overlap = count ? sum / static_cast<double>(count) : 0.0;
  const BedProfile b = bed_profile(p.z, p.radius, s.box);
  d.bed_height = b.height;
  d.solid_fraction = b.bulk_fraction;
  d.voidage = 1.0 - b.bulk_fraction;
  d.list_builds = nl.builds;
  if (s.gas_on) {
    const GasStats& g = s.gas.stats;
    d.inlet_velocity = s.controls.inlet_velocity;
    d.pressure_drop = g.pressure_drop;
    d.eps_mean = g.eps_mean;
    d.eps_min = g.eps_min;
    d.floor_cells = g.floor_cells;
    d.mass_residual = g.mass_residual;
    d.gas_momentum_y = g.momentum_y;
    d.gas_momentum_z = g.momentum_z;
    d.drag_y = g.drag_y;
    d.drag_z = g.drag_z;
  }
  return d;
}

std::string diagnostics_csv_header() {
  // Each name with its unit in brackets; counts and fractions have none (overlaps are in
  // diameters).
  return "time [s],step,kinetic_energy [J],rotational_energy [J],rms_speed [m/s],"
         "max_speed [m/s],contacts,wall_contacts,max_overlap [d],bottom_overlap [d],"
         "bed_height [m],solid_fraction,voidage,com_x [m],com_y [m],com_z [m],"
         "momentum_x [kg m/s],momentum_y [kg m/s],momentum_z [kg m/s],list_builds,"
         "inlet_velocity [m/s],pressure_drop [Pa],eps_mean,eps_min,floor_cells,mass_residual,"
         "gas_momentum_y [kg m/s],gas_momentum_z [kg m/s],drag_y [N],drag_z [N]";
}

std::string diagnostics_csv_row(const Diagnostics& d) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%.6f,%lld,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%.9g,%.9g,%.9g,"
                "%.9g,%.9g,%.9g,%lld,%.6g,%.9g,%.6g,%.6g,%d,%.3g,%.9g,%.9g,%.9g,%.9g",
                d.time, static_cast<long long>(d.step), d.kinetic_energy, d.rotational_energy,
                d.rms_speed, d.max_speed, d.contacts, d.wall_contacts, d.max_overlap,
                d.bottom_overlap, d.bed_height, d.solid_fraction, d.voidage, d.com_x, d.com_y,
                d.com_z, d.momentum_x, d.momentum_y, d.momentum_z,
                static_cast<long long>(d.list_builds), d.inlet_velocity, d.pressure_drop,
                d.eps_mean, d.eps_min, d.floor_cells, d.mass_residual, d.gas_momentum_y,
                d.gas_momentum_z, d.drag_y, d.drag_z);
  return buf;
}

}  // namespace sim
