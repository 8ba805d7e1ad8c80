#pragma once
/// @file
/// Seeded randomness. There is no global generator: every function that draws takes an `Rng&`.
/// The distributions are written here (not std::normal_distribution) so that the same seed gives
/// the same numbers with any standard library.

#include <cstdint>
#include <string_view>

#include <Eigen/Core>

namespace grasp {

/// The project's pseudo-random generator: SplitMix64-seeded xoshiro256**. Small, fast, and its
/// output is fully specified (unlike std::mt19937's distributions across libraries).
class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t operator()();
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  /// Uniform in [0, 1).
  double Uniform();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  /// Uniform integer in [0, n); n > 0.
  std::uint64_t UniformInt(std::uint64_t n);
  /// Standard normal (Box-Muller, no cached second value so draws stay independent of history).
  double Normal();
  /// Normal with the given mean and standard deviation.
  double Normal(double mean, double stddev);
  /// A vector of independent standard normals.
  Eigen::VectorXd NormalVector(int size);

 private:
  std::uint64_t s_[4];
};

/// SplitMix64 finaliser: a well-mixed 64-bit hash of `x`.
std::uint64_t Mix64(std::uint64_t x);

/// Seed of one trial, derived from (base seed, object id, trial index); stable across versions
/// and platforms so that it can be written into results and replayed.
std::uint64_t DeriveSeed(std::uint64_t base_seed, std::string_view object_id,
                         std::uint64_t trial_index);

/// The FNV-1a 64-bit offset basis: HashString's starting value.
inline constexpr std::uint64_t kFnv1aOffsetBasis = 0xcbf29ce484222325ULL;

/// FNV-1a 64-bit hash of `text`, continuing from `hash` (pass one call's result to the next to
/// hash several pieces as one): the project's one hash, used for seeds, shards, config hashes
/// and cache file names.
std::uint64_t HashString(std::string_view text, std::uint64_t hash = kFnv1aOffsetBasis);

}  // namespace grasp
