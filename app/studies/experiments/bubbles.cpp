// The bubbles experiment (paper Fig. 3): where the voids rise, what they look like, pictures.
#include "sim/analysis.h"
#include "sim/step.h"

#include "render/chart.h"
#include "render/scene.h"

#include "app/studies/experiments.h"
#include "app/studies/experiments/internal.h"
#include "app/studies/experiments/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace app {

using namespace detail;

namespace detail {

void bubbles_section(Report& r, const sim::Case& bed, const std::vector<FluidizedAngle>& results) {
  // Pictures, on this thread (one GL context).
  render::ViewOptions view;
  view.group_names = sim::tracer_group_names(bed);
  view.width = 960;
  view.height = 540;
  render::Scene scene(view);
  std::vector<std::vector<std::string>> names(results.size());
  for (std::size_t a = 0; a < results.size(); ++a)
    for (std::size_t k = 0; k < results[a].pictures.size(); ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "bubbles_%gdeg_%zu.png", results[a].angle_deg, k);
      render::write_png(scene.render(*results[a].pictures[k]), r.dir / name);
      names[a].push_back(name);
      r.figures.push_back(name);
    }
  nlohmann::json bubbles = nlohmann::json::array();
  for (const FluidizedAngle& a : results)
    bubbles.push_back({{"angle_deg", a.angle_deg},
                       {"upper_to_lower_voidage_ratio", finite_or_null(a.side.ratio)},
                       {"ratio_uncertainty", finite_or_null(a.side.ratio_se)},
                       {"upper_voidage", a.side.upper_voidage},
                       {"lower_voidage", a.side.lower_voidage},
                       {"bubble_area_upper_share", finite_or_null(a.side.bubble_upper_share)},
                       {"snapshots", a.snapshots},
                       {"snapshots_with_bubbles", a.bubbles},
                       {"snapshots_with_slugs", a.slugs},
                       {"snapshots_with_plugs", a.plugs},
                       {"snapshots_without_voids", a.none},
                       {"wall_seconds", a.wall_seconds}});
  r.json["bubbles"] = bubbles;

  std::ostringstream& md = r.md;
  md << "## Where the voids rise (paper Fig. 3)\n\n"
     << "The upper-to-lower ratio is the time-averaged void fraction of the bed in the "
        "upper-wall half (Y < W/2) over that of the lower-wall half, cells below the naturally "
        "level bed surface only: > 1 puts the voids on the upper-wall side (the paper at 30 deg), "
        "~1 central (the paper at 0 deg). A snapshot's voids (connected cells with eps >= 0.8 in "
        "the bed) are a plug when one spans >= 0.9 W and touches the distributor, a slug when one "
        "spans >= 0.6 W, else bubbles.\n\n"
     << "| angle | upper / lower voidage | upper half | lower half | bubble area on the upper "
        "side | snapshots: bubbles / slugs / plugs / none |\n|---|---|---|---|---|---|\n";
  for (const FluidizedAngle& a : results)
    md << "| " << a.angle_deg << " | " << fixed(a.side.ratio, 3) << " +- "
       << fixed(a.side.ratio_se, 3) << " | " << fixed(a.side.upper_voidage, 3) << " | "
       << fixed(a.side.lower_voidage, 3) << " | " << fixed(a.side.bubble_upper_share, 2) << " | "
       << a.bubbles << " / " << a.slugs << " / " << a.plugs << " / " << a.none << " |\n";
  md << "\n";
  for (std::size_t a = 0; a < results.size(); ++a) {
    md << "**" << results[a].angle_deg << " deg:**";
    for (const auto& n : names[a]) md << " ![" << n << "](" << n << ")";
    md << "\n\n";
  }
}

}  // namespace detail

int experiment_bubbles(const sim::Case& bed, const ExperimentOptions& options,
                       const std::filesystem::path& out_dir) {
  return fluidized_experiment(
      bed, options, out_dir, 1, "Where the voids rise", "bubbles",
      [&bed](Report& r, const std::vector<FluidizedAngle>& results, const FluidizedRun&) {
        bubbles_section(r, bed, results);
        for (const FluidizedAngle& a : results)
          std::fprintf(stderr,
                       "  %4.0f deg: upper/lower voidage %.3f +- %.3f; snapshots bubbles %d, "
                       "slugs %d, plugs %d, none %d\n",
                       a.angle_deg, a.side.ratio, a.side.ratio_se, a.bubbles, a.slugs, a.plugs,
                       a.none);
      });
}

}  // namespace app
