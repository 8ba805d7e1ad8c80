#pragma once
/// @file
/// The one parser of the program's integer options (--seed, --jobs, --shard's i and N,
/// --snapshots' count, ...): a decimal number in a range, or an InputError that names the option
/// and the text. Nothing else is accepted: no sign on an unsigned option, no empty text, no
/// leading '+' or blank, no trailing junk ("12abc"), no value outside the range (no silent
/// wrap-around of "-1" or "99999999999999999999").

#include <concepts>
#include <cstdint>
#include <limits>
#include <string>

namespace grasp::cli {

/// `text` as a decimal integer in [min, max]. `what` names the input in the message, e.g.
/// "grasp trial: --seed", giving "grasp trial: --seed: '-1' is not a non-negative integer" or
/// "grasp trial: --seed: '99999999999999999999' is out of range (at most 18446744073709551615)".
/// @throws InputError for anything else.
std::uint64_t ParseUnsignedText(const std::string& what, const std::string& text, std::uint64_t min,
                                std::uint64_t max);
/// As ParseUnsignedText for a signed range; with min >= 0 the messages are the unsigned ones.
std::int64_t ParseSignedText(const std::string& what, const std::string& text, std::int64_t min,
                             std::int64_t max);

/// The integer of type T that `text` spells, in [min, max] (default: all of T); the one entry
/// point for every integer option.
/// @throws InputError naming `what` and `text` otherwise.
template <std::integral T>
T ParseIntegerText(const std::string& what, const std::string& text,
                   T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) {
  if constexpr (std::is_signed_v<T>) {
    return static_cast<T>(ParseSignedText(what, text, min, max));
  } else {
    return static_cast<T>(ParseUnsignedText(what, text, min, max));
  }
}

}  // namespace grasp::cli
