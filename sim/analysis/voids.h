// Where the voids rise (docs/model.md section 5, "Bubbles"): the upper- against the lower-wall
// half of the bed, and what the voids of one snapshot look like. See sim/analysis.h.
#pragma once

#include "sim/analysis/regions.h"
#include "sim/snapshot.h"

#include <vector>

namespace sim {

// --- Where bubbles rise (docs/model.md section 5, "Bubbles") ---

// Which gas cells are inside the bed, given its mean height h:
//   flat:  below z = h (the surface square to the column axis);
//   level: below the naturally horizontal plane through (W/2, h), z_s(y) = h + (y - W/2)
//          tan(theta). A tilted bed's surface is roughly level, so at 30 deg it stands ~W tan(30)
//          = 0.087 m higher at the lower wall than at the upper one: "flat" would count freeboard
//          cells on the upper-wall side as bed and report bubbles there that are not. Default.
// A cell counts with the fraction of its height below the surface at its centre's y.
enum class BedSurface { flat, level };

struct WallSideVoidage {
  int snapshots = 0;              // snapshots used (those with bed on both sides)
  double upper_voidage = 0;       // time-averaged mean eps of the bed in the upper-wall half, -
  double lower_voidage = 0;       // ... in the lower-wall half (y > W/2), -
  double ratio = 0;               // upper_voidage / lower_voidage
  double ratio_se = 0;            // its standard error over snapshots (delta method; NaN: S < 2)
  double upper_bubble_area = 0;   // time-averaged area of cells with eps >= bubble_eps, m^2
  double lower_bubble_area = 0;   //   (Y-Z plane area, per half)
  double bubble_upper_share = 0;  // upper / (upper + lower) bubble area; NaN with no bubble
};

// The upper-wall half (0 <= y < W/2) against the lower-wall half of the bed, time-averaged over
// the GasFields fed: > 1 means the voids sit on the upper-wall side (the paper at 30 deg), ~1
// central (0 deg). Each snapshot's half-means are area-weighted over the in-bed cells (a cell
// straddling y = W/2 is split between the halves); the time average gives each snapshot one vote.
class WallSideVoidageAccumulator {
 public:
  explicit WallSideVoidageAccumulator(BedSurface surface = BedSurface::level,
                                      double bubble_eps = 0.8);
  void add(const GasField& gas, double bed_height, double angle_deg);
  void add(const Snapshot& s);  // s.gas, s.diagnostics.bed_height, s.angle_deg
  WallSideVoidage result() const;

 private:
  BedSurface surface_;
  double bubble_eps_;
  std::vector<double> upper_, lower_;            // per snapshot mean eps
  std::vector<double> upper_area_, lower_area_;  // per snapshot bubble area, m^2
};

// What the voids of one snapshot look like: connected regions (4-neighbours) of cells with
// eps >= bubble_eps below the naturally level bed surface z = h + (y - W/2) tan(theta). A region
// as wide as the column (>= 0.9 W) that touches the distributor has lifted the bed off it: a plug;
// >= 0.6 W: a slug; narrower: a bubble. The worst kind over the regions; none for an empty field.
enum class VoidKind { none, bubbles, slug, plug };
VoidKind classify_voids(const GasField& gas, double bed_height, double angle_deg, double width,
                        double bubble_eps = 0.8);

// Of four counters of snapshots by kind, the one `kind` adds to: ++counter_of(kind, ...).
template <class T>
T& counter_of(VoidKind kind, T& none, T& bubbles, T& slugs, T& plugs) {
  switch (kind) {
    case VoidKind::bubbles:
      return bubbles;
    case VoidKind::slug:
      return slugs;
    case VoidKind::plug:
      return plugs;
    case VoidKind::none:
      break;
  }
  return none;
}

// The kind of one region as classify_voids rates it, on a grid ny cells across W (the bubble
// tracker, bubbles.h, uses the same rule for the voids it finds).
VoidKind void_kind(const CellRegion& region, int ny);

}  // namespace sim
