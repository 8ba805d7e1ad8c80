#include "grasp/common/error.h"

#include <cstdio>
#include <cstdlib>

namespace grasp::internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "grasp: internal error at %s:%d: %s (%s)\n", file, line, message.c_str(),
               condition);
  std::abort();
}

}  // namespace grasp::internal
