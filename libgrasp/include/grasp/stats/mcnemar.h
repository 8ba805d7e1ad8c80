#pragma once
/// @file
/// The exact McNemar test for paired binary outcomes (the same trial run with and without
/// corrections). Only the discordant pairs carry information: with b = pairs where only A
/// succeeded and c = pairs where only B succeeded, under H0 (both methods equally good)
/// b ~ Binomial(b + c, 1/2). The two-sided exact p-value is
///   p = min(1, 2 * P(X <= min(b, c))),  X ~ Binomial(b + c, 1/2),
/// and p = 1 when there are no discordant pairs.

#include <vector>

namespace grasp::stats {

/// The 2x2 table of paired outcomes of methods A and B and the exact McNemar p-value.
struct McNemarResult {
  int both_success{0};  ///< Pairs where A and B both succeeded.
  int only_a{0};        ///< Pairs where only A succeeded (discordant, b).
  int only_b{0};        ///< Pairs where only B succeeded (discordant, c).
  int both_failure{0};  ///< Pairs where both failed.
  double p_value{1.0};  ///< Two-sided exact p-value.

  /// Number of pairs in the table.
  int num_pairs() const { return both_success + only_a + only_b + both_failure; }
};

/// Two-sided exact McNemar p-value from the discordant counts only.
/// @throws std::invalid_argument if a count is negative.
double ExactMcNemarPValue(int only_a, int only_b);

/// Exact McNemar test from the full 2x2 table.
/// @throws std::invalid_argument if a count is negative.
McNemarResult ExactMcNemarTest(int both_success, int only_a, int only_b, int both_failure);

/// Exact McNemar test from paired outcome vectors (success_a[i] and success_b[i] belong to the
/// same pair).
/// @throws std::invalid_argument if the vectors differ in length.
McNemarResult ExactMcNemarTest(const std::vector<bool>& success_a,
                               const std::vector<bool>& success_b);

}  // namespace grasp::stats
