// Particle velocity profiles and field (docs/model.md section 5, seed Figs. 4 and 5): time
// averages with their standard errors over the snapshots fed. See sim/analysis.h.
#pragma once

#include "sim/snapshot.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sim {

// --- Particle velocity profiles and field (docs/model.md section 5, seed Figs. 4 and 5) ---

// Mean and standard error of v_y, v_z in one bin over the snapshots fed. The mean pools every
// particle sample (sum v / sum n: a particle-weighted time average); the error is that of a
// ratio estimator with the snapshots as the independent samples:
//   se^2 = S/(S-1) sum_s (V_s - mean n_s)^2 / (sum_s n_s)^2,
// V_s, n_s the velocity sum and count of snapshot s, S snapshots (those with n_s = 0 included).
// For equal n_s it is the usual sd/sqrt(S) of the snapshot means.
struct BinStats {
  double mean_vy = 0, se_vy = 0;  // m/s (NaN when the bin never held a particle; se: S < 2)
  double mean_vz = 0, se_vz = 0;  // m/s
  std::int64_t count = 0;         // particle samples over all snapshots
};

// The accumulator behind the profile and the field: per-bin sums of the snapshot sums.
class VelocityBins {
 public:
  explicit VelocityBins(std::size_t bins = 0) : bins_(bins) {}
  // One snapshot: per bin its particle count and the sums of v_y and v_z (all the same length).
  void add_snapshot(const std::vector<std::int64_t>& count, const std::vector<double>& sum_vy,
                    const std::vector<double>& sum_vz);
  BinStats stats(std::size_t bin) const;
  std::size_t size() const { return bins_.size(); }
  std::int64_t snapshots() const { return snapshots_; }

 private:
  // One velocity component; sums of V' = V - shift n (shift: the first snapshot mean of the bin,
  // against cancellation when the spread is small against the mean).
  struct Component {
    bool has_shift = false;
    double shift = 0, sum = 0, sum_sq = 0, sum_cross = 0;
    void add(double v_sum, double n);
  };
  struct Bin {
    double count = 0, count_sq = 0;
    Component vy, vz;
  };
  std::vector<Bin> bins_;
  std::int64_t snapshots_ = 0;
};

struct ProfileBin {
  double y = 0;  // bin centre, m
  BinStats stats;
};

// Time-averaged particle v_y, v_z against Y in the slab |z - height| <= half_thickness (column Z;
// the paper's "H = 0.09, 0.49, 0.69 m"), in `bins` equal bins across W. Fig. 4.
class VelocityProfile {
 public:
  VelocityProfile(double height, double half_thickness, int bins);
  void add(const Snapshot& s);  // the width must not change between calls
  std::vector<ProfileBin> bins() const;
  std::int64_t snapshots() const { return acc_.snapshots(); }

 private:
  double height_, half_thickness_;
  int bins_;
  double width_ = 0;
  VelocityBins acc_;
};

struct FieldCell {
  double y = 0, z = 0;  // cell centre, m
  BinStats stats;
};

// Time-averaged particle velocity on ny x nz cells of the whole column (index k * ny + j, as
// GasField), for the circulation arrows of Fig. 5.
class VelocityField {
 public:
  VelocityField(int ny, int nz);
  void add(const Snapshot& s);  // the box must not change between calls
  std::vector<FieldCell> cells() const;
  std::int64_t snapshots() const { return acc_.snapshots(); }

 private:
  int ny_, nz_;
  double ly_ = 0, lz_ = 0;
  VelocityBins acc_;
};

}  // namespace sim
