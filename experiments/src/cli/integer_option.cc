#include "cli/integer_option.h"

namespace grasp::cli {

std::string OptionContext(const CLI::App& command, const std::string& option) {
  return "grasp " + command.get_name() + ": " + option;
}

}  // namespace grasp::cli
