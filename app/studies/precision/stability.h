// `fluidbed stability CASE --out DIR`: the stability map. The case's bed, settled once at the
// resolved step, is run at every point of dt x stiffness x restitution (DEM only) and of
// gas_every x U (the coupled gas) and of U about the lid limit (a bed held on the lid, at the
// case's own dt); each point is classified (ok, blows up, gains energy, loses the
// rotational mode) and set beside what `fluidbed check` says of the same settings (refused,
// warned, accepted). Writes DIR/stability.json and DIR/stability.md.
#pragma once

#include "sim/case.h"

#include <filesystem>

namespace app {

struct StabilityOptions {
  bool quick = false;  // a coarser grid, shorter runs (CI)
  bool progress = true;
};

// Returns 0, or 3 when a point that `check` accepts blew up (the refusal limit is wrong).
int stability_map(const sim::Case& bed, const StabilityOptions& options,
                  const std::filesystem::path& out_dir);

}  // namespace app
