#pragma once
/// @file
/// Reading a hand: its URDF (through urdfdom) and its hand-level YAML (actuator, pads) into a
/// Bullet-independent HandDescription. Every problem is an InputError naming the file and what is
/// wrong ("hand.urdf: joint 'j1': revolute joint without <limit>").
///
/// Supported URDF subset: a tree of links joined by revolute joints (fixed joints are rejected),
/// inertial origins without rotation and with a diagonal inertia, collision geometry of boxes.
/// `<mimic>` is honoured: the description records each follower joint's leader, multiplier and
/// offset (q_follower = multiplier * q_leader + offset).

#include <filesystem>
#include <string>

#include "grasp_sim/hand/hand_description.h"

namespace grasp::sim {

/// Parses a URDF document (the text, `source` names it in messages). Pads and actuator are left
/// empty. Throws InputError on malformed XML, a missing joint limit, an unknown mimic target, a
/// mimic cycle, unsupported joint types or geometry, and bad inertials.
HandDescription ParseHandUrdf(const std::string& urdf_text, const std::string& source);

/// Loads a hand from its YAML description (which names its URDF relative to itself).
/// Throws InputError naming the file and field on any problem.
HandDescription LoadHandDescription(const std::filesystem::path& yaml_file);

}  // namespace grasp::sim
