#pragma once

#include <random>
#include <vector>

/// @file
/// Particle weights: normalisation of log weights with GMapping's gain, the effective sample
/// size and low-variance (systematic) resampling.

namespace asl::mapping {

/// Normalised weights from log weights: w_i ∝ exp((l_i - max l) / (ogain · N)), Σ w_i = 1.
/// @pre log_weights is not empty and ogain > 0.
std::vector<double> NormalizeLogWeights(const std::vector<double>& log_weights, double ogain);

/// N_eff = 1 / Σ w_i² of normalised weights (N for uniform weights, 1 for a single particle).
double EffectiveSampleSize(const std::vector<double>& weights);

/// Low-variance resampling: N indices into `weights` (normalised), drawn with one random offset
/// and N equally spaced pointers, so particle i is kept ⌊N·w_i⌋ or ⌈N·w_i⌉ times.
std::vector<int> LowVarianceResample(const std::vector<double>& weights, std::mt19937_64& rng);

}  // namespace asl::mapping
