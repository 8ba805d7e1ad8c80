#pragma once
/// @file
/// Reading a hand: its URDF (through urdfdom) and its hand-level YAML (actuator, pads) into a
/// Bullet-independent HandDescription. Every problem is an InputError naming the file and what is
/// wrong ("hand.urdf: joint 'j1': revolute joint without <limit>").
///
/// Supported URDF subset: a tree of links joined by revolute joints (fixed joints are rejected),
/// inertial origins without rotation and with a diagonal inertia; collision geometry of boxes,
/// spheres, cylinders and meshes (STL, DAE, OBJ: anything assimp reads), a mesh by a relative
/// path, a file:// URI or a package://NAME/... URI resolved on a package search path (like
/// ROS_PACKAGE_PATH: `grasp trial --package-path`, else GRASP_PACKAGE_PATH) and split into convex
/// parts by the objects' decomposition and its cache.
/// `<mimic>` is honoured: the description records each follower joint's leader, multiplier and
/// offset (q_follower = multiplier * q_leader + offset).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "grasp_sim/hand/hand_description.h"

namespace grasp::sim {

/// The convex parts (in the mesh's frame, scaled) of the mesh `filename` of a <collision> with
/// `scale`; `where` names the link for messages. Throws InputError.
using HandMeshLoader = std::function<std::vector<ConvexPart>(
    const std::string& filename, const Eigen::Vector3d& scale, const std::string& where)>;

/// Parses a URDF document (the text, `source` names it in messages). Pads and actuator are left
/// empty. Throws InputError on malformed XML, a missing joint limit, an unknown mimic target, a
/// mimic cycle, unsupported joint types or geometry, and bad inertials. Mesh geometry goes
/// through `load_mesh`; without one it is an InputError.
HandDescription ParseHandUrdf(const std::string& urdf_text, const std::string& source,
                              const HandMeshLoader& load_mesh = {});

/// The folders GRASP_PACKAGE_PATH names (':'-separated, empty entries dropped).
std::vector<std::filesystem::path> PackagePathFromEnvironment();

/// The file a URDF mesh filename names: package://NAME/REST is <root>/NAME/REST for the first
/// root of `package_path` where it exists (or <root>/REST when the root itself is a folder named
/// NAME); file:///ABS is /ABS; anything else is relative to `base_dir`. Throws InputError naming
/// the URI (and the roots searched) when the file does not exist.
std::filesystem::path ResolveMeshFilename(const std::string& filename,
                                          const std::filesystem::path& base_dir,
                                          const std::vector<std::filesystem::path>& package_path);

/// Loads a hand from its YAML description (which names its URDF relative to itself). Meshes are
/// resolved with ResolveMeshFilename (relative to the URDF's folder, package:// URIs on
/// `package_path`, else on PackagePathFromEnvironment()) and decomposed with the default
/// DecompositionParams into the default cache folder.
/// Throws InputError naming the file and field on any problem.
HandDescription LoadHandDescription(const std::filesystem::path& yaml_file,
                                    const std::vector<std::filesystem::path>& package_path = {});

}  // namespace grasp::sim
