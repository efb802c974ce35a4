// The mean of a correlated series (a run's n_{i,l}(t), uniformly sampled) and its
// standard error by batch means: the series is cut into batches longer than its
// correlations, and the spread of the batch averages gives the error of the mean.
// (A block bootstrap of the mean resamples the same batches: its variance is the batch
// means' one up to (batches - 1) / batches, plus resampling noise, so it buys nothing
// here.) The batch length is chosen from the integrated autocorrelation time.
#pragma once

#include <cstddef>
#include <span>

namespace granclock {

struct MeanEstimate {
    double mean = 0;
    double error = 0;                // standard error of the mean; 0 with fewer than 2 batches
    double autocorrelation_time = 0; // integrated, in samples: 1/2 + sum of rho_k
    std::size_t batch_length = 0;    // samples per batch
    std::size_t batches = 0;         // whole batches used (a trailing remainder is left out)
};

// tau = 1/2 + sum_{k=1..M} rho_k, summed up to the first lag M >= 5 tau(M) (Sokal's
// automatic window), at most to a tenth of the series; 1/2 for uncorrelated samples, so
// that the variance of the mean of n samples is 2 tau sigma^2 / n.
double integrated_autocorrelation_time(std::span<const double> x);

// Batch means with batches of `batch_length` samples.
MeanEstimate batch_means(std::span<const double> x, std::size_t batch_length);

// Batch means with batches of 10 tau samples (their averages then correlate by a few per
// cent), and at least `min_batch_length`: callers pass one period of an oscillating
// series, so that every batch holds whole swings.
MeanEstimate estimate_mean(std::span<const double> x, std::size_t min_batch_length = 1);

} // namespace granclock
