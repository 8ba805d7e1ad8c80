#pragma once
/// @file
/// The Bullet shape of one convex part (private to grasp_sim): objects (world.cc) and the hand's
/// non-box collision geometry (hand.cc) share it.

#include <memory>
#include <string>

#include <btBulletCollisionCommon.h>

#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// A btConvexHullShape, btBoxShape, btSphereShape or btCylinderShapeZ of `part` in its own frame
/// P, with collision margin `margin_m` (spheres keep their radius as the margin). Throws
/// InputError "<where>: ..." for a hull of fewer than 4 finite points or non-positive sizes.
std::unique_ptr<btCollisionShape> MakePartShape(const ConvexPart& part, double margin_m,
                                                const std::string& where);

}  // namespace grasp::sim
