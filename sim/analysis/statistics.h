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
// samples per batch. Too small when the batches are shorter than a few correlation times (they
// are then correlated); correlated_mean chooses its window from the series itself.
double batch_se(const std::vector<double>& v, int batches);

// Mean of a correlated series and its standard error corrected for the autocorrelation
// (Sokal's automatic windowing). With rho_k the normalised autocovariance (1/n sums about the
// mean), tau_int(M) = 1/2 + sum_{k=1..M} rho_k, in samples; the window M is the first with
// M >= c tau_int(M). Then se = sd sqrt(2 tau_int / n) and n_eff = n / (2 tau_int), sd the sample
// standard deviation. tau_int below 1/2 (an anticorrelated series) is raised to 1/2: the error is
// never quoted below the independent-samples one. Cost O(n M), direct sums.
// Too short a series for its own correlation time: when no window up to n / 4 satisfies
// M >= c tau_int, or one is found but n < 50 tau_int, `reliable` is false. The first is Sokal's
// failure; the second guards against its blind spot: on a series only a few correlation times
// long the autocorrelation about the sample mean dips below zero early, a window is "found" and
// tau_int comes out several times too small (AR(1) with tau_int = 200 samples and n = 400-1000:
// 8-36% of series pass the window test alone, none both). At n = 50 tau_int the estimate of
// tau_int scatters by ~70% (Sokal: var ~ 2 (2M + 1) tau^2 / n), the se by ~35%. When unreliable,
// tau_int is raised to at least n / (4 c) (the series vouches for no more than n_eff = 2 c
// independent samples) and se is the larger of sd sqrt(2 tau_int / n) and the two-halves error
// |mean(first half) - mean(second half)| / 2 (which also catches a drift): at least
// sd / sqrt(2 c), never a small number, though a window shorter than the slowest oscillation
// cannot show it and the true error may be larger still. Fewer than 2 samples: sd, se, tau_int and
// n_eff NaN (mean NaN when empty), unreliable; so too with a non-finite sample. A constant series
// has se = 0, tau_int = 1/2, reliable.
struct CorrelatedMean {
  double mean = 0;         // of all samples
  double sd = 0;           // sample standard deviation (n - 1)
  double se = 0;           // standard error of the mean
  double tau_int = 0;      // integrated autocorrelation time, samples (the one used for se)
  double n_eff = 0;        // n / (2 tau_int)
  std::size_t window = 0;  // M, the last lag summed
  bool reliable = false;   // a window M >= c tau_int below n / 4, and n >= 50 tau_int
};
CorrelatedMean correlated_mean(const std::vector<double>& v, double c = 6.0);

// Mean of v (NaN when empty); *sd (if given) its sample standard deviation (NaN below 2 values).
double mean_sd(const std::vector<double>& v, double* sd);

// The two-sided 95% quantile of Student's t with `dof` degrees of freedom, t_0.975(dof): the
// half-width of a 95% confidence interval of a mean of dof + 1 samples, in standard errors
// (12.71 at 1, 4.30 at 2, 2.78 at 4, 2.09 at 19; tabulated to 30, then Cornish-Fisher's
// expansion about 1.96, within 0.001 of the exact value). NaN for dof < 1.
double student_t_975(int dof);

}  // namespace sim
