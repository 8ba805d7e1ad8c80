#include "grasp/stats/mcnemar.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "grasp/stats/binomial.h"

namespace grasp::stats {

double ExactMcNemarPValue(int only_a, int only_b) {
  if (only_a < 0 || only_b < 0) {
    throw std::invalid_argument("ExactMcNemarPValue: discordant counts must be >= 0; got only_a=" +
                                std::to_string(only_a) + " only_b=" + std::to_string(only_b));
  }
  const int n = only_a + only_b;
  if (n == 0) return 1.0;
  return std::min(1.0, 2.0 * BinomialCdf(std::min(only_a, only_b), n, 0.5));
}

McNemarResult ExactMcNemarTest(int both_success, int only_a, int only_b, int both_failure) {
  if (both_success < 0 || both_failure < 0) {
    throw std::invalid_argument(
        "ExactMcNemarTest: counts must be >= 0; got both_success=" + std::to_string(both_success) +
        " both_failure=" + std::to_string(both_failure));
  }
  McNemarResult result;
  result.both_success = both_success;
  result.only_a = only_a;
  result.only_b = only_b;
  result.both_failure = both_failure;
  result.p_value = ExactMcNemarPValue(only_a, only_b);
  return result;
}

McNemarResult ExactMcNemarTest(const std::vector<bool>& success_a,
                               const std::vector<bool>& success_b) {
  if (success_a.size() != success_b.size()) {
    throw std::invalid_argument(
        "ExactMcNemarTest: paired vectors differ in length: " + std::to_string(success_a.size()) +
        " vs " + std::to_string(success_b.size()));
  }
  int both_success = 0, only_a = 0, only_b = 0, both_failure = 0;
  for (std::size_t i = 0; i < success_a.size(); ++i) {
    if (success_a[i] && success_b[i])
      ++both_success;
    else if (success_a[i])
      ++only_a;
    else if (success_b[i])
      ++only_b;
    else
      ++both_failure;
  }
  return ExactMcNemarTest(both_success, only_a, only_b, both_failure);
}

}  // namespace grasp::stats
