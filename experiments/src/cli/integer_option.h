#pragma once
/// @file
/// How a subcommand declares an integer option: every one goes through ParseIntegerText
/// (batch/integer_text.h), so "-1" for an unsigned option, "99999999999999999999", "" and "12abc"
/// are each one error line naming the command, the option and the text (exit status 2), not a
/// wrapped-around or default value.

#include <concepts>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "batch/integer_text.h"

namespace grasp::cli {

/// "grasp <command>: <option>", how the error messages of `command`'s options begin.
std::string OptionContext(const CLI::App& command, const std::string& option);

/// Adds the integer option `names` (e.g. "--jobs,-j") to `command`, parsed into `value` (which
/// must outlive the parse) by ParseIntegerText in [min, max]; its current value is shown as the
/// default in --help.
template <std::integral T>
CLI::Option* AddIntegerOption(CLI::App& command, const std::string& names, T& value,
                              const std::string& description, T min = std::numeric_limits<T>::min(),
                              T max = std::numeric_limits<T>::max()) {
  // The long name for the messages ("--jobs" of "--jobs,-j").
  const std::string option = names.substr(0, names.find(','));
  const std::string what = OptionContext(command, option);
  CLI::Option* added = command.add_option_function<std::string>(
      names,
      [&value, what, min, max](const std::string& text) {
        value = ParseIntegerText<T>(what, text, min, max);
      },
      description);
  added->default_str(std::to_string(value))->type_name(std::is_signed_v<T> ? "INT" : "UINT");
  return added;
}

}  // namespace grasp::cli
