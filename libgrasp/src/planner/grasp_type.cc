#include "grasp/planner/grasp_type.h"

#include <string>

#include "grasp/common/error.h"

namespace grasp {

std::string_view ToString(GraspType type) {
  switch (type) {
    case GraspType::kPinch: return "pinch";
    case GraspType::kEncompass: return "encompass";
  }
  return "unknown";
}

GraspType GraspTypeFromString(std::string_view text) {
  for (const GraspType t : {GraspType::kPinch, GraspType::kEncompass}) {
    if (text == ToString(t)) return t;
  }
  throw InputError("unknown grasp type '" + std::string(text) +
                   "' (expected \"pinch\" or \"encompass\")");
}

}  // namespace grasp
