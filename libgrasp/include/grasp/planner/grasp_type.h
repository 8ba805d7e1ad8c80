#pragma once
/// @file
/// The kinds of grasp the planner places and its prototypes keep (Detry et al. 2013 keep a grasp
/// type and a preshape with every prototype).

#include <string_view>

namespace grasp {

/// The kinds of grasp the adaptive hand makes (docs/planner.md "Grasp types").
enum class GraspType {
  /// The pads close on the part's middle along the approach, the palm away from it; on a part
  /// lower than the fingers' reach, the fingertips go down to the table (a pinch from the table).
  kPinch,
  /// The palm at palm_clearance_m from the part's first point: the fingers wrap around the part
  /// (the proximal phalanges and their pads touch it too).
  kEncompass,
};

/// "pinch", "encompass".
std::string_view ToString(GraspType type);
/// The inverse of ToString; throws InputError naming `text` for an unknown type.
GraspType GraspTypeFromString(std::string_view text);

}  // namespace grasp
