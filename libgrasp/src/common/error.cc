#include "grasp/common/error.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace grasp {

void RequireSetting(bool ok, const char* settings, const char* field, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << settings << ": bad " << field << " = " << value;
  throw std::invalid_argument(msg.str());
}

namespace internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "grasp: internal error at %s:%d: %s (%s)\n", file, line, message.c_str(),
               condition);
  std::abort();
}

}  // namespace internal
}  // namespace grasp
