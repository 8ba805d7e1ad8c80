#pragma once
/// @file
/// Error handling for the whole project.
///
/// - Bad input (a file, a config value, a function argument) throws `InputError` (or
///   `std::invalid_argument` for plain argument checks) with a message naming the file, field and
///   value. The `grasp` program turns an `InputError` into one error line and exit status 2.
/// - A broken internal invariant aborts through `GRASP_DEMAND`.
/// - Expected outcomes (no grasp found, lost contact, simulation fault) are status values.

#include <stdexcept>
#include <string>

namespace grasp {

/// Bad user input: a malformed or missing file, an unknown id, an out-of-range config value.
/// The message is complete and user facing, e.g. "assets/hands/x.urdf: joint 'j1': no <limit>".
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// Settings validation: throws std::invalid_argument "<settings>: bad <field> = <value>" unless
/// `ok`, e.g. RequireSetting(n >= 1, "GraspPlannerSettings", "num_refined", n).
void RequireSetting(bool ok, const char* settings, const char* field, double value);

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);
}  // namespace internal

}  // namespace grasp

/// Aborts with file, line and message when `condition` is false. For invariants only: never for
/// input that a user can get wrong.
#define GRASP_DEMAND(condition, message)                                          \
  do {                                                                            \
    if (!(condition)) {                                                           \
      ::grasp::internal::DemandFailed(#condition, __FILE__, __LINE__, (message)); \
    }                                                                             \
  } while (false)
