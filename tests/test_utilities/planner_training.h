#pragma once
/// @file
/// Synthetic grasping experience for planner tests and benchmarks: perceive training cylinders
/// and boxes, generate geometric candidates, and label a candidate successful when its closing
/// line passes close to the object's vertical axis across it (standing in for the simulator's
/// lift test, which is what labels grasps in the real pipeline). GoogleTest-free.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "grasp/perception/scene_perception.h"
#include "grasp/planner/candidate_grasps.h"
#include "grasp/planner/prototype_learner.h"
#include "synthetic_scene.h"  // same folder: also found by the benchmarks

namespace grasp::testing {

/// A compact two-finger hand for the planner's synthetic tests: 140 mm opening, 50 mm fingers,
/// pads 35 mm from the palm face; smaller than the project's hand (HandGeometry's defaults), so
/// that parts of a few centimetres fill its closing region. The tests' expectations are worked
/// out for this hand.
inline HandGeometry CompactTestHand() {
  HandGeometry hand;
  hand.max_opening_m = 0.14;
  hand.finger_width_m = 0.025;
  hand.finger_thickness_m = 0.015;
  hand.finger_reach_m = 0.05;
  hand.pad_center_z_m = 0.035;
  hand.palm_half_length_m = 0.09;
  hand.palm_width_m = 0.05;
  hand.palm_depth_m = 0.04;
  return hand;
}

/// Distance [m] between the hand's closing line (through the pad centres, along x_A) and the
/// vertical line through `axis_xy`.
inline double ClosingLineToAxis(const Eigen::Isometry3d& X_WA, const HandGeometry& hand,
                                const Eigen::Vector2d& axis_xy) {
  const Eigen::Vector3d o = X_WA * Eigen::Vector3d(0, 0, hand.pad_center_z_m);
  const Eigen::Vector3d x = X_WA.linear().col(0);
  const Eigen::Vector3d n = x.cross(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d c(axis_xy.x(), axis_xy.y(), o.z());
  if (n.norm() < 1e-9) return (o - c).norm();  // closing along the axis: not across
  return std::abs((o - c).dot(n.normalized()));
}

/// Perceives `scene` from `X_WC` (TestIntrinsics) with 1 mm depth noise.
inline PerceivedScene PerceiveSynthetic(const SyntheticScene& scene, const Eigen::Isometry3d& X_WC,
                                        std::uint64_t seed) {
  Rng noise(seed);
  const DepthImage image = RenderDepth(scene, X_WC, TestIntrinsics(), 0.001, &noise);
  Rng rng(seed ^ 0x5eedULL);
  return PerceiveScene(image, PerceptionSettings{}, rng);
}

/// Feeds `learner` up to `per_scene` successful grasps from each training scene (cylinders of
/// radius 2.5, 3 and 4 cm, boxes 5 x 7 and 4 x 9 cm, two viewpoints each). Success: closing
/// line within 8 mm of the axis and closing axis within 20 degrees of horizontal.
inline void AddSyntheticExperience(PrototypeLearner& learner, int per_scene, std::uint64_t seed) {
  std::vector<SyntheticScene> scenes;
  for (const double r : {0.025, 0.03, 0.04}) {
    SyntheticScene s;
    s.cylinders.push_back(SceneCylinder{{0.0, 0.0}, r, 0.14});
    scenes.push_back(s);
  }
  for (const Eigen::Vector3d& size :
       {Eigen::Vector3d(0.05, 0.07, 0.12), Eigen::Vector3d(0.04, 0.09, 0.1)}) {
    SyntheticScene s;
    s.boxes.push_back(SceneBox{{0.0, 0.0}, 0.4, size});
    scenes.push_back(s);
  }
  const CandidateGraspGenerator generator{CompactTestHand()};
  std::uint64_t k = seed;
  for (const SyntheticScene& s : scenes) {
    for (const double azimuth : {0.0, 2.0}) {
      const PerceivedScene scene = PerceiveSynthetic(s, StandardCamera(azimuth), ++k);
      Rng rng(++k);
      int added = 0;
      for (const CandidateGrasp& c :
           generator.Generate(scene.objects_W, scene.camera_position_W(), scene.table, rng)) {
        if (added >= per_scene) break;
        const bool across =
            std::abs(c.X_WA.linear().col(0).z()) < std::sin(20.0 * std::numbers::pi / 180);
        if (!across || ClosingLineToAxis(c.X_WA, generator.hand(), {0.0, 0.0}) > 0.008) continue;
        if (learner.AddExample(scene.objects_W, c.X_WA, c.opening_m)) ++added;
      }
    }
  }
}

}  // namespace grasp::testing
