// Means and standard errors of sample series (the experiments' held levels and mixing series).
// NaN where a value cannot be formed; no exceptions.
#pragma once

#include <cstddef>
#include <vector>

namespace sim {

// Mean of v[a, b) (NaN when b <= a).
double mean_of(const std::vector<double>& v, std::size_t a, std::size_t b);

// Mean of the finite values of v[a, b) (NaN when there are none).
double finite_mean(const std::vector<double>& v, std::size_t a, std::size_t b);

// Standard error of the mean of a correlated series by batch means: the series cut into
// max(2, batches) equal batches, the standard error of their means. NaN with fewer than two
// samples per batch.
double batch_se(const std::vector<double>& v, int batches);

// Mean of v (NaN when empty); *sd (if given) its sample standard deviation (NaN below 2 values).
double mean_sd(const std::vector<double>& v, double* sd);

}  // namespace sim
