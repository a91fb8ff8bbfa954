// Bubbles one by one: the voids of each snapshot, followed from snapshot to
// snapshot, with their births, coalescences, splits and eruptions and their rise velocities.
// See sim/analysis.h for the conventions; voids.h has the bed-wide void classifier.
//
// --- What a bubble is ---
// A bubble is a region of gas cells with eps >= bubble_eps, joined across cell faces
// (label_regions, regions.h), that the particles close off from the freeboard:
//  * The freeboard is the gas connected to the top row of the grid. In each column j it holds the
//    column's top run of cells with eps >= bubble_eps (the free surface of column j is the lowest
//    cell above which eps stays >= bubble_eps up to the top), and with it every void that reaches
//    that run directly or through a neighbouring column. The free surface is thus found from the
//    field itself, cell by cell, not from a plane: a tilted bed's surface, a dome over a rising
//    bubble and a crater left by an eruption are all where the gas says they are.
//  * A void that has joined the freeboard has reached the surface: an eruption, not a bubble.
//  * A closed-off region lying wholly above the naturally level surface z_s(y) = h + (y - W/2)
//    tan(theta) (h the snapshot's bed_height, its lowest cell face above z_s at the region's
//    centroid y) is gas caught between particles thrown into the freeboard, not a bubble in the
//    bed: counted as a pocket, not reported.
//  * A closed-off region spanning >= 0.6 W is a slug, >= 0.9 W on the distributor a plug, as
//    classify_voids rates them (void_kind, voids.h): flagged in the frame, not a bubble.
//
// --- Tracking ---
// Snapshots come in time order. Each bubble is linked to the nearest bubble of the previous
// snapshot within the search radius R = max(radius_cells * max(dy, dz), radius_diameters *
// (D_prev + D_now) / 2) of its centroid. Defaults 2 cells and 1.5 D_b: a bubble of D_b = 30 mm
// rises at ~0.5 (g D_b)^0.5 ~ 0.27 m/s (2-D, Davidson and Harrison), so at output.every = 0.01 s it
// moves ~0.1 D_b between snapshots; 1.5 D_b holds it even when snapshots are 10x further apart,
// while two bubbles' centroids closer than ~1 D_b belong to bubbles that are already coalescing.
// The pair's mean D_b, not the larger: a small bubble swallowed by a large one ends up within
// ~(D_small + D_large) / 2 of the merged centroid, so it still links, but a large bubble that
// leaves (erupts, turns into a slug) does not hand its track to a one-cell void across the column
// (seen on the demo_5k bed with max: an 80 mm bubble's track jumped 0.11 m to a distributor void).
// The floor of two cells covers a bubble of a few cells whose centroid jumps by a cell as cells
// cross bubble_eps. Then, with succ(p) the nearest current bubble within R of previous bubble p
// and pred(c) the nearest previous bubble within R of current bubble c:
//  * a current bubble that is succ of one previous bubble continues its track;
//  * one that is succ of several is a coalescence (merges += n - 1): it keeps the track of the
//    largest by area, the others' tracks end;
//  * one that is succ of none but has a pred split off that bubble (splits): a new track;
//  * one with no previous bubble within R is born (births): a new track;
//  * a previous bubble with no current bubble within R is lost: an eruption when a freeboard cell
//    of the new snapshot lies within its own R (the pair being itself: max(2 cells, 1.5 D_b); it
//    opened to the surface, or was about to: a bubble that collapses within ~1 D_b of the surface
//    counts here too), else a disappearance (collapsed below bubble_eps, grew into a slug, or
//    moved further than R).
// Equal areas in a coalescence: the older track (lower id) goes on.
// Rise velocity: the least-squares slope of the centroid's z (along the column axis) against time
// over a track's snapshots off the distributor, for tracks with >= 3 of them. A void on the
// distributor is still forming: its centroid climbs as it grows, which is not a rise.

#pragma once

#include "sim/analysis/voids.h"
#include "sim/snapshot.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

// --- Detection ---

struct Bubble {
  double area = 0;           // Y-Z plane area, cells * dy * dz, m^2
  double diameter = 0;       // equivalent diameter D_b = sqrt(4 A / pi) (pseudo-2-D), m
  double y = 0, z = 0;       // centroid (mean of the cell centres), m
  double aspect = 0;         // height / width of the bounding box of the cells, - (> 1: tall)
  int cells = 0;             // -
  bool wall = false;         // touches a side wall (column j = 0 or ny - 1)
  bool distributor = false;  // touches the distributor (row k = 0)
  int track = -1;            // track id (BubbleTracker); -1 from detect_bubbles
  // A 3-D gas: the volume of the 3-D void holding it (measure_volumes, bubble_volume.h), m^3; NaN
  // where that void is open to the freeboard through the depth; 0 for a depth-averaged gas.
  double volume = 0;
};

struct BubbleFrame {
  std::vector<Bubble> bubbles;          // in the order of their lowest-then-leftmost cell
  VoidKind kind = VoidKind::none;       // worst kind over the closed-off regions (not pockets)
  int pockets = 0;                      // closed-off regions above the level surface
  int ny = 0, nz = 0;                   // the grid
  double dy = 0, dz = 0;                // m
  std::vector<std::uint8_t> freeboard;  // per cell (k * ny + j): 1 for gas joined to the top
  bool slug() const { return kind == VoidKind::slug || kind == VoidKind::plug; }
};

// The bubbles of one gas field (see the top of this file). width is W (m), used only for the
// level surface; angle_deg the inclination. Throws std::invalid_argument on unusable input.
BubbleFrame detect_bubbles(const GasField& gas, double bed_height, double angle_deg, double width,
                           double bubble_eps = 0.8);

// --- Tracking ---

struct BubbleTrackerSettings {
  double bubble_eps = 0.8;        // void fraction of a bubble cell, in (0, 1]
  double radius_cells = 2;        // search radius at least this many cells, > 0
  double radius_diameters = 1.5;  // ... and at least this many of the pair's mean D_b, > 0
  int first_track = 0;            // id of the first track, >= 0 (a resumed run numbers on)
};

struct BubbleRecord {  // one bubble of one snapshot, with its track id
  double time = 0;     // s
  Bubble bubble;
  bool slugging = false;  // its snapshot holds a slug or a plug (the bed moves with it)
};

struct BubbleTrack {
  int id = 0;
  int points = 0;                  // snapshots it was seen in
  double t_first = 0, t_last = 0;  // s
  double mean_diameter = 0;        // m
  double rise_velocity = 0;  // dz/dt of the centroid off the distributor, m/s; NaN: < 3 points
  bool slug = false;         // seen in a slugging snapshot (beside a slug or a plug: carried by it)
};

// Counts and statistics of the bubbles: voids narrower than the column. Slugs and plugs (voids
// that span it) are no bubbles; the bubbles seen in a slugging snapshot, whose rise is the slug's
// (a 2.9 m/s "bubble", rise coefficient 6, in the default run), are counted apart and left out of
// the diameters and the rise statistics.
struct BubbleSummary {
  int snapshots = 0;                // fed
  int bubbles = 0;                  // bubble observations in snapshots without a slug or a plug
  int slug_observations = 0;        // bubble observations in slugging snapshots
  double bubbles_per_snapshot = 0;  // mean count of bubbles, -
  double mean_diameter = 0;         // mean D_b over the bubble observations, m; NaN with none
  int tracks = 0;                   // - (bubbles' and slugs')
  int slug_tracks = 0;              // tracks seen in a slugging snapshot
  int births = 0, merges = 0, splits = 0, eruptions = 0, disappearances = 0;  // events, -
  int pockets = 0;      // gas pockets above the surface, summed over snapshots
  int rise_tracks = 0;  // bubble tracks with a rise velocity (>= 3 points off the distributor)
  double rise_velocity_mean = 0;  // mean over those tracks, m/s; NaN with none
  double rise_velocity_sd = 0;    // their sample standard deviation, m/s; NaN with < 2
  // The same tracks' u_rise / sqrt(g D_b), D_b the track's mean (g = 9.81 m/s^2, not its
  // component along a tilted column's axis): ~0.5 for 2-D bubbles (Kunii and Levenspiel,
  // Fluidization Engineering, ch. 6). Mean and sample standard deviation; NaN as above.
  double rise_coefficient_mean = 0, rise_coefficient_sd = 0;
  double bubbling_fraction = 0;  // share of snapshots with bubbles and no slug or plug, -
  double slug_fraction = 0;      // share with a slug or a plug, -
};

class BubbleTracker {
 public:
  explicit BubbleTracker(BubbleTrackerSettings settings = {});
  // Detects the bubbles of a snapshot, links them to the previous one's and returns them with
  // their track ids. Times must increase.
  // With a 3-D gas (gas3 not null nor empty) each bubble's volume is measured (bubble_volume.h).
  const std::vector<BubbleRecord>& add(double time, const GasField& gas, double bed_height,
                                       double angle_deg, double width,
                                       const GasField3* gas3 = nullptr);
  // Time since the gas went on (s.time_since_gas_on: step x dt, no summation drift; s.time
  // before), s.gas, s.diagnostics.bed_height, s.angle_deg, W = s.box.ly, s.gas3.
  const std::vector<BubbleRecord>& add(const Snapshot& s);

  const std::vector<BubbleRecord>& records() const { return records_; }  // all, in time order
  double last_time() const { return last_time_; }  // of the last snapshot added, s (0: none)
  int snapshots() const { return snapshots_; }     // added so far
  std::vector<BubbleTrack> tracks() const;         // by id
  BubbleSummary summary() const;

  // The whole tracker as text (its settings, counts and records, doubles exact), for a checkpoint:
  // a tracker read back by from_text goes on exactly as this one would. Throws
  // std::invalid_argument on text it did not write. (bubble_state.cpp)
  std::string to_text() const;
  static BubbleTracker from_text(const std::string& text);

 private:
  double radius(double d_prev, double d_now) const;

  BubbleTrackerSettings settings_;
  std::vector<BubbleRecord> records_, current_;
  std::vector<Bubble> previous_;  // the last snapshot's bubbles, with their track ids
  double cell_ = 0;               // max(dy, dz) of the last grid, m
  double last_time_ = 0;
  int snapshots_ = 0, next_id_ = 0, pockets_ = 0, bubbling_ = 0, slugs_ = 0;
  int births_ = 0, merges_ = 0, splits_ = 0, eruptions_ = 0, disappearances_ = 0;
};

// The paths (all their centroids so far) of the bubbles the tracker saw in its last snapshot, by
// track id: what a frame draws over the map.
std::vector<BubblePath> live_paths(const BubbleTracker& tracker);

}  // namespace sim
