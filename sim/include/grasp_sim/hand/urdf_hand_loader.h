#pragma once
/// @file
/// Reading a hand: its URDF (through urdfdom) and its hand-level YAML (actuator, pads) into a
/// Bullet-independent HandDescription. Every problem is an InputError naming the file and what is
/// wrong ("hand.urdf: joint 'j1': revolute joint without <limit>").
///
/// What a URDF may hold (docs/hand.md, "What a hand URDF may contain"): a tree of links joined by
/// revolute, prismatic and fixed joints. A link on a fixed joint is merged into its parent (mass,
/// inertia and collision geometry combined; pads may still name it); an inertial may be rotated
/// and its tensor full (diagonalised into principal axes, HandLink::R_LI); a link without an
/// <inertial> is allowed only when it is merged. Collision geometry: boxes, spheres, cylinders
/// and meshes (STL, DAE, OBJ: anything assimp reads; COLLADA's <unit> honoured), a mesh by a
/// relative path, a file:// URI or a package://NAME/... URI resolved on a package search path
/// (like ROS_PACKAGE_PATH: `grasp trial --package-path`, else GRASP_PACKAGE_PATH) and split into
/// convex parts by the objects' decomposition and its cache; a mesh whose size after its scale
/// is implausible for a hand link (a unit error) is refused naming the link and the file.
/// `<mimic>` is honoured with any multiplier and offset (q_follower = multiplier * q_leader +
/// offset); a follower whose own <limit> excludes where its leader puts it is not clamped to it,
/// as ROS tools do (HandJoint::limit_enforced, with a note in HandDescription::notes).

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
/// The root link's frame is the hand frame H (the hand YAML's `palm_frame` may move it).
HandDescription ParseHandUrdf(const std::string& urdf_text, const std::string& source,
                              const HandMeshLoader& load_mesh = {});

/// Checks the <mimic> couplings of `hand` (chains of leaders end, finite non-zero multipliers,
/// leader and follower of one kind) and sets each follower's `limit_enforced`, with a note for
/// each one that is not. Throws InputError naming the joint; `source` names the file.
void CheckMimicCouplings(HandDescription& hand, const std::string& source);

/// The folders GRASP_PACKAGE_PATH names (':'-separated, empty entries dropped).
std::vector<std::filesystem::path> PackagePathFromEnvironment();

/// The file a URDF mesh filename names: package://NAME/REST is <root>/NAME/REST for the first
/// root of `package_path` where it exists (or <root>/REST when the root itself is a folder named
/// NAME); file:///ABS is /ABS; anything else is relative to `base_dir`. Throws InputError naming
/// the URI (and the roots searched) when the package is not found, and the package's folder and
/// the missing path when the package is found but the file is not in it.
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
