#include "batch/integer_text.h"

#include <algorithm>
#include <charconv>
#include <system_error>

#include "grasp/common/error.h"

namespace grasp::cli {
namespace {

bool AllDigits(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

[[noreturn]] void NotAnInteger(const std::string& what, const std::string& text,
                               bool non_negative) {
  throw InputError(what + ": '" + text + "' is not " +
                   (non_negative ? "a non-negative integer" : "an integer"));
}

// `bound` is "at least <min>" or "at most <max>".
[[noreturn]] void OutOfRange(const std::string& what, const std::string& text,
                             const std::string& bound) {
  throw InputError(what + ": '" + text + "' is out of range (" + bound + ")");
}

}  // namespace

std::uint64_t ParseUnsignedText(const std::string& what, const std::string& text, std::uint64_t min,
                                std::uint64_t max) {
  if (!AllDigits(text)) NotAnInteger(what, text, true);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range || (error == std::errc{} && value > max)) {
    OutOfRange(what, text, "at most " + std::to_string(max));
  }
  if (error != std::errc{} || end != text.data() + text.size()) NotAnInteger(what, text, true);
  if (value < min) OutOfRange(what, text, "at least " + std::to_string(min));
  return value;
}

std::int64_t ParseSignedText(const std::string& what, const std::string& text, std::int64_t min,
                             std::int64_t max) {
  if (min >= 0) {
    return static_cast<std::int64_t>(ParseUnsignedText(what, text, static_cast<std::uint64_t>(min),
                                                       static_cast<std::uint64_t>(max)));
  }
  const bool negative = !text.empty() && text[0] == '-';
  if (!AllDigits(negative ? text.substr(1) : text)) NotAnInteger(what, text, false);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range) {
    OutOfRange(what, text,
               negative ? "at least " + std::to_string(min) : "at most " + std::to_string(max));
  }
  if (error != std::errc{} || end != text.data() + text.size()) NotAnInteger(what, text, false);
  if (value < min) OutOfRange(what, text, "at least " + std::to_string(min));
  if (value > max) OutOfRange(what, text, "at most " + std::to_string(max));
  return value;
}

}  // namespace grasp::cli
