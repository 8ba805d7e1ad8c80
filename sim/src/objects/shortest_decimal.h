#pragma once
// Private helper of the convex decomposition (its parameters, messages and cache files): the
// shortest decimal text that reads back as the same double.

#include <array>
#include <charconv>
#include <string>

namespace grasp::sim {

// `value` as the shortest decimal that round-trips exactly (std::to_chars), e.g. "0.1", "1e-300".
inline std::string ShortestDecimal(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace grasp::sim
