#pragma once
/// @file
/// Synthetic classification data for the stability tests and benchmarks (seeded, grasp::Rng only).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grasp/common/random.h"

namespace grasp::testing {

/// Labelled examples: one per row of X.
struct LabelledData {
  Eigen::MatrixXd X;
  std::vector<bool> stable;
};

/// n points uniform in the square [-1, 1]^2, stable iff inside the circle of radius
/// `radius` about the origin (a boundary no linear classifier can draw). No label noise.
inline LabelledData CircleData(int n, std::uint64_t seed, double radius = 0.7) {
  Rng rng(seed);
  LabelledData d{Eigen::MatrixXd(n, 2), std::vector<bool>(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    d.X(i, 0) = rng.Uniform(-1.0, 1.0);
    d.X(i, 1) = rng.Uniform(-1.0, 1.0);
    d.stable[static_cast<std::size_t>(i)] = d.X.row(i).norm() < radius;
  }
  return d;
}

/// Tactile-like data of dimension `dim`: values in [0, 1] (a contact blob whose strength and
/// centre vary), stable iff the total pressure exceeds a threshold up to 10% label noise.
/// Only for timing and smoke checks: it is not a model of the simulator's pads.
inline LabelledData TactileLikeData(int n, int dim, std::uint64_t seed) {
  Rng rng(seed);
  LabelledData d{Eigen::MatrixXd(n, dim), std::vector<bool>(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const double strength = rng.Uniform();
    const double centre = rng.Uniform(0.0, dim);
    for (int k = 0; k < dim; ++k) {
      const double u = (k - centre) / (0.1 * dim);
      const double v = strength * std::exp(-u * u) + 0.02 * rng.Normal();
      d.X(i, k) = std::clamp(v, 0.0, 1.0);
    }
    const bool flip = rng.Uniform() < 0.1;
    d.stable[static_cast<std::size_t>(i)] = (strength > 0.45) != flip;
  }
  return d;
}

/// Row i of X as a vector.
inline Eigen::VectorXd Row(const Eigen::MatrixXd& X, Eigen::Index i) {
  return X.row(i).transpose();
}

}  // namespace grasp::testing
