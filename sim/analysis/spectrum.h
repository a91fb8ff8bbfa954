// The dominant frequency of a uniformly sampled series (the bed pressure drop's slugging or
// bubbling period): the peak of its Hann-windowed periodogram on a grid of frequencies.
#pragma once

#include <vector>

namespace sim {

struct SpectralPeak {
  double frequency = 0;    // Hz, the grid frequency of the largest power (NaN: see below)
  double power_share = 0;  // that bin's power / the sum over the grid, - (how sharp the peak is)
};

// v sampled every sample_dt seconds; `bins` frequencies evenly over [f_lo, f_hi] Hz. The mean is
// removed first. NaN frequency when the series spans fewer than 2 periods of f_lo or is constant.
// Direct sums: O(n bins). Throws std::invalid_argument for sample_dt <= 0, bins < 2 or
// 0 <= f_lo < f_hi violated.
SpectralPeak dominant_frequency(const std::vector<double>& v, double sample_dt, double f_lo,
                                double f_hi, int bins = 200);

}  // namespace sim
