// The profiles experiment (paper Figs. 4, 5): particle velocity profiles across the column and the
// time-averaged velocity field.
#include "sim/analysis.h"

#include "render/chart.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

using namespace detail;

namespace detail {

namespace {

// The time-averaged particle velocity field as arrows over the column (paper Fig. 5).
render::Chart velocity_field_chart(const FluidizedAngle& a) {
  render::Chart chart;
  chart.title = "Time-averaged particle velocity, " + angle_name(a.angle_deg);
  chart.x_label = "Y, m (0: upper wall)";
  chart.y_label = "Z, m";
  chart.width = 560;
  chart.height = 1000;
  chart.x_from_zero = chart.y_from_zero = true;
  double z_top = 0, v_max = 0;
  for (const auto& c : a.field)
    if (c.stats.count > 0 && std::isfinite(c.stats.mean_vy) && std::isfinite(c.stats.mean_vz)) {
      z_top = std::max(z_top, c.z);
      v_max = std::max(v_max, std::hypot(c.stats.mean_vy, c.stats.mean_vz));
    }
  const double cell_y = a.width / std::max(1, a.field_ny);
  const double cell_z = z_top > 0 ? 2 * cell_y : 0.02;
  // Arrow length: the fastest cell gets 1.8 cells; heads drawn in screen-like units (the plot's
  // Y and Z scales differ, so the head is built in pixels of the chart's size and mapped back).
  const double scale = v_max > 0 ? 1.8 * cell_y / v_max : 0;
  const double px_y = (chart.width - 140) / std::max(a.width, 1e-9);
  const double px_z = (chart.height - 140) / std::max(z_top + cell_z, 1e-9);
  render::Series arrows;
  arrows.segments = true;
  arrows.colour = 4;
  char label[64];
  std::snprintf(label, sizeof label, "longest arrow %.2f m/s", v_max);
  arrows.label = label;
  for (const auto& c : a.field) {
    if (c.stats.count < 10 || !std::isfinite(c.stats.mean_vy)) continue;
    const double ty = c.y + scale * c.stats.mean_vy, tz = c.z + scale * c.stats.mean_vz;
    arrows.x.insert(arrows.x.end(), {c.y, ty});
    arrows.y.insert(arrows.y.end(), {c.z, tz});
    // Head: two strokes of 30% of the arrow's pixel length (at most 8 px), +-25 degrees.
    const double dy = (ty - c.y) * px_y, dz = (tz - c.z) * px_z;
    const double len = std::hypot(dy, dz);
    if (len < 1.5) continue;
    const double head = std::min(8.0, 0.3 * len);
    for (double turn : {0.436, -0.436}) {
      const double ux = -dy / len, uz = -dz / len;
      const double hx = std::cos(turn) * ux - std::sin(turn) * uz;
      const double hz = std::sin(turn) * ux + std::cos(turn) * uz;
      arrows.x.insert(arrows.x.end(), {ty, ty + head * hx / px_y});
      arrows.y.insert(arrows.y.end(), {tz, tz + head * hz / px_z});
    }
  }
  // The column walls as the frame of the field.
  render::Series walls;
  walls.segments = true;
  walls.colour = 7;
  walls.x = {0, 0, a.width, a.width};
  walls.y = {0, z_top + cell_z, 0, z_top + cell_z};
  chart.series = {walls, arrows};
  return chart;
}

void profiles_section(Report& r, const FluidizedAngle& a) {
  nlohmann::json per_height = nlohmann::json::array();
  for (std::size_t h = 0; h < a.heights.size(); ++h) {
    nlohmann::json y, vy, vy_se, vz, vz_se, count;
    for (const auto& b : a.profiles[h]) {
      y.push_back(b.y);
      vy.push_back(finite_or_null(b.stats.mean_vy));
      vy_se.push_back(finite_or_null(b.stats.se_vy));
      vz.push_back(finite_or_null(b.stats.mean_vz));
      vz_se.push_back(finite_or_null(b.stats.se_vz));
      count.push_back(b.stats.count);
    }
    per_height.push_back({{"height", a.heights[h]},
                          {"y", y},
                          {"vy", vy},
                          {"vy_se", vy_se},
                          {"vz", vz},
                          {"vz_se", vz_se},
                          {"count", count}});
  }
  nlohmann::json field = nlohmann::json::array();
  for (const auto& c : a.field)
    if (c.stats.count > 0)
      field.push_back({{"y", c.y},
                       {"z", c.z},
                       {"vy", finite_or_null(c.stats.mean_vy)},
                       {"vz", finite_or_null(c.stats.mean_vz)},
                       {"count", c.stats.count}});
  if (!r.json.contains("profiles")) r.json["profiles"] = nlohmann::json::array();
  r.json["profiles"].push_back({{"angle_deg", a.angle_deg},
                                {"snapshots", a.snapshots},
                                {"heights", per_height},
                                {"field_cells", {a.field_ny, a.field_nz}},
                                {"field", field},
                                {"wall_seconds", a.wall_seconds}});
}

}  // namespace

void profiles_report(Report& r, const std::vector<const FluidizedAngle*>& results,
                     double diameter) {
  for (const FluidizedAngle* a : results) profiles_section(r, *a);
  // Figures: v_z and v_y against Y, one curve per height and angle (paper Fig. 4).
  for (const bool vertical : {true, false}) {
    render::Chart chart;
    chart.title = vertical ? "Particle v_z against Y (time-averaged)"
                           : "Particle v_y against Y (time-averaged)";
    chart.x_label = "Y, m (0: upper wall)";
    chart.y_label = vertical ? "v_z, m/s" : "v_y, m/s";
    int colour = 0;
    for (const FluidizedAngle* a : results)
      for (std::size_t h = 0; h < a->heights.size(); ++h) {
        render::Series s;
        char name[48];
        std::snprintf(name, sizeof name, "%g deg, H = %.2f m", a->angle_deg, a->heights[h]);
        s.label = name;
        s.colour = curve_colour(colour++);
        for (const auto& b : a->profiles[h]) {
          const double v = vertical ? b.stats.mean_vz : b.stats.mean_vy;
          const double e = vertical ? b.stats.se_vz : b.stats.se_vy;
          if (!std::isfinite(v)) continue;
          s.x.push_back(b.y);
          s.y.push_back(v);
          s.y_error.push_back(std::isfinite(e) ? e : 0.0);
        }
        chart.series.push_back(s);
      }
    r.figure(chart, vertical ? "profile_vz.png" : "profile_vy.png");
  }
  std::vector<std::string> fields;
  for (const FluidizedAngle* a : results) {
    char name[64];
    std::snprintf(name, sizeof name, "velocity_field_%gdeg.png", a->angle_deg);
    r.figure(velocity_field_chart(*a), name);
    fields.push_back(name);
  }

  std::ostringstream& md = r.md;
  md << "## Particle velocity profiles and circulation (paper Figs. 4, 5)\n\n"
     << "Time-averaged particle velocities in slabs of +-" << 1.5 * diameter
     << " m around each height (column Z), 15 bins across W; standard errors treat each "
        "snapshot as one sample (snapshots 0.02 s apart are correlated: read them as lower "
        "bounds). The field (10 x 20 mm cells, arrows where a cell held >= 10 particle samples) "
        "is in results.json.\n\n"
     << "![v_z against Y](profile_vz.png)\n![v_y against Y](profile_vy.png)\n";
  for (const auto& f : fields) md << "![velocity field](" << f << ")";
  md << "\n\n| angle | H | mean v_z, upper-wall third | middle third | lower-wall third | "
        "particles "
        "sampled |\n|---|---|---|---|---|---|\n";
  for (const FluidizedAngle* a : results)
    for (std::size_t h = 0; h < a->heights.size(); ++h) {
      double sum[3] = {0, 0, 0};
      std::int64_t n[3] = {0, 0, 0}, total = 0;
      const auto& bins = a->profiles[h];
      for (std::size_t b = 0; b < bins.size(); ++b) {
        const std::size_t third = std::min<std::size_t>(2, 3 * b / bins.size());
        if (bins[b].stats.count > 0 && std::isfinite(bins[b].stats.mean_vz)) {
          sum[third] += bins[b].stats.mean_vz * static_cast<double>(bins[b].stats.count);
          n[third] += bins[b].stats.count;
        }
        total += bins[b].stats.count;
      }
      md << "| " << a->angle_deg << " | " << a->heights[h];
      for (int t = 0; t < 3; ++t)
        md << " | " << (n[t] > 0 ? fixed(sum[t] / static_cast<double>(n[t]), 3) : "-");
      md << " | " << total << " |\n";
    }
  md << "\n";
}

}  // namespace detail

int experiment_profiles(const sim::Case& bed, const ExperimentOptions& options,
                        const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, 1, "Particle velocity profiles", "profiles",
      [&](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun&) {
        std::vector<const FluidizedAngle*> all;
        for (const auto& a : results) all.push_back(&a);
        profiles_report(r, all, bed.particles.diameter);
      });
}

}  // namespace app
