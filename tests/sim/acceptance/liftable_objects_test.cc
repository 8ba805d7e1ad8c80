// Acceptance of the hand and the objects (issues 2 and 16, docs/acceptance.md): at least 40 of the
// 42 test objects can each be lifted by at least one hand pose from a small fixed set built from
// the object's true pose and geometry (scripted_grasps.h). Run alone with
//   ctest --test-dir build -R Acceptance --output-on-failure
// or build/tests/sim_acceptance_tests (from the source tree, GRASP_YCB_DIR set).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/hand/hand.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/objects/object_set.h"
#include "grasp_sim/scene/grasp_executor.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "grasp_sim/scene/sim_config.h"
#include "scripted_grasps.h"
#include "test_utilities/hand_scene.h"

namespace grasp::sim {
namespace {

using grasp::testing::ScriptedGrasp;
using grasp::testing::ScriptedGrasps;

// Free space wanted between each open pad and the object: narrower gaps make the approach brush
// the object [m].
constexpr double kFingerMarginM = 0.005;
// Gap between the hand and the object's top or near side, and between fingertips and table: small,
// so that flat objects (screwdrivers, scissors) are reached low on the pads [m].
constexpr double kClearanceM = 0.005;
// Gap between the open fingertips and the table in a top grasp: a pinch from the table takes
// objects a few millimetres thick only this low (the approach stops at the table anyway) [m].
constexpr double kTipClearanceM = 0.0015;
// The bar (issue 16): this many of the 42 test objects must lift.
constexpr int kRequiredLiftable = 40;

// The object dropped from its lowest point touching the table and left until it is at rest, as a
// GraspScene does (scene.yaml's placement settings): the poses are built from where it really
// rests (a standing 022_windex_bottle topples within the first second).
Eigen::Isometry3d SettledPose(World& world, ObjectHandle object) {
  static const PlacementConfig placement =
      SceneAssets::LoadDefaults(grasp::testing::SourceDir() / "assets").placement;
  SettleObject(world, object, placement);
  return world.object_pose(object);
}

// One whole trial (place, approach, close, settle, lift, hold, shake) of `grasp` on a fresh world.
GraspTrialResult RunCandidate(const ObjectModel& model, const SimConfig& config,
                              const HandDescription& description, const ScriptedGrasp& grasp) {
  World world(config.physics);
  const ObjectHandle object = world.AddObject(model, grasp::testing::RestingPose(model, 0, 0));
  SettledPose(world, object);
  const Eigen::Isometry3d X_WH_pre =
      grasp.X_WH * Eigen::Translation3d(0, 0, -config.executor.pregrasp_distance_m);
  Hand hand(world, description, X_WH_pre, grasp.preshape_rad);
  GraspExecutor executor(world, hand, object, config.executor);
  return executor.Run(grasp.X_WH, grasp.preshape_rad, {}, grasp.max_wrist_travel_m);
}

// The candidates of `model` from the pose it settles in (the same settling as RunCandidate's, so
// the same bits: the world is deterministic).
std::vector<ScriptedGrasp> ScriptedGraspsFor(const ObjectModel& model, const SimConfig& config,
                                             const HandDescription& description) {
  World world(config.physics);
  const ObjectHandle object = world.AddObject(model, grasp::testing::RestingPose(model, 0, 0));
  return ScriptedGrasps(model, SettledPose(world, object), description, kFingerMarginM, kClearanceM,
                        kTipClearanceM);
}

// What the search found for one object.
struct ObjectResult {
  std::string id;
  double mass_kg = 0.0;
  double friction = 0.0;
  int num_candidates = 0;
  std::vector<std::string> tried;  // "name:status"
  std::string first_stable;        // empty if none
  double wall_s = 0.0;
  std::string error;  // load error, if any
};

ObjectResult SearchObject(const ObjectLibrary& library, const std::string& id,
                          const SimConfig& config, const HandDescription& description) {
  ObjectResult r;
  r.id = id;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const ObjectModel model = library.Load(id);
    r.mass_kg = model.mass_kg;
    r.friction = model.friction;
    const std::vector<ScriptedGrasp> candidates = ScriptedGraspsFor(model, config, description);
    r.num_candidates = static_cast<int>(candidates.size());
    for (const ScriptedGrasp& c : candidates) {
      const GraspTrialResult out = RunCandidate(model, config, description, c);
      r.tried.push_back(c.name + ":" + ToString(out.status()));
      if (out.status() == GraspStatus::kStable) {
        r.first_stable = c.name;
        break;
      }
    }
  } catch (const InputError& e) {
    r.error = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void PrintHeader() {
  std::printf("%-26s %7s %4s %5s %-9s %6s  %s\n", "object", "mass_kg", "mu", "poses", "stable_at",
              "wall_s", "tried (pose:status)");
}

// One row of the table, printed as soon as the object is done (a slow run shows its progress).
void PrintRow(const ObjectResult& r) {
  std::ostringstream tried;
  for (const std::string& t : r.tried) tried << t << ' ';
  if (!r.error.empty()) tried << "LOAD ERROR: " << r.error;
  std::printf("%-26s %7.3f %4.2f %2zu/%-2d %-9s %6.1f  %s\n", r.id.c_str(), r.mass_kg, r.friction,
              r.tried.size(), r.num_candidates,
              r.first_stable.empty() ? "-" : r.first_stable.c_str(), r.wall_s, tried.str().c_str());
  std::fflush(stdout);
}

TEST(Acceptance, AtLeast40Of42TestObjectsCanBeLifted) {
  const auto ycb = grasp::testing::YcbDir();
  if (!ycb) GTEST_SKIP() << "GRASP_YCB_DIR is not set (or has no manifest.tsv)";
  const ObjectSet set = LoadObjectSet(grasp::testing::SourceDir() / "assets/objects/test_set.yaml");
  const std::vector<std::string> ids = set.ids();
  ASSERT_EQ(ids.size(), 42u);
  const ObjectLibrary library(*ycb, grasp::testing::SourceDir() / "assets/objects");
  const SimConfig config = LoadSimConfig(grasp::testing::SimYaml());
  const HandDescription description = LoadHandDescription(grasp::testing::HandYaml());

  PrintHeader();
  int liftable = 0;
  for (const std::string& id : ids) {
    const ObjectResult r = SearchObject(library, id, config, description);
    PrintRow(r);
    EXPECT_TRUE(r.error.empty()) << id << ": " << r.error;
    if (!r.first_stable.empty()) ++liftable;
  }
  std::printf("liftable: %d of %zu test objects\n", liftable, ids.size());
  EXPECT_GE(liftable, kRequiredLiftable);
}

// Without the mirror: the pose builder on a box, and one real trial of each pose kind.
TEST(Acceptance, CandidatesOfABoxAreNarrowestFirstTopBeforeSide) {
  const HandDescription description = LoadHandDescription(grasp::testing::HandYaml());
  const ObjectModel box = MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8);
  const Eigen::Isometry3d X_WO = grasp::testing::RestingPose(box, 0, 0);
  const std::vector<ScriptedGrasp> c =
      ScriptedGrasps(box, X_WO, description, kFingerMarginM, kClearanceM, kTipClearanceM);
  ASSERT_EQ(c.size(), 12u);  // all four axes fit: 50 mm and 71 mm (diagonal) < 146 - 10 mm
  EXPECT_EQ(c[0].name, "top@0");
  EXPECT_EQ(c[1].name, "side@0+");
  EXPECT_EQ(c[2].name, "side@0-");
  EXPECT_EQ(c[3].name, "top@90");
  EXPECT_EQ(c[6].name, "top@45");         // the diagonals (71 mm) come last
  constexpr double kGeometryTolM = 1e-9;  // exact arithmetic on a box centred on O
  EXPECT_NEAR(c[0].width_m, 0.05, kGeometryTolM);
  EXPECT_NEAR(c[6].width_m, 0.05 * std::sqrt(2.0), kGeometryTolM);
  EXPECT_NEAR(c[0].X_WH.linear().col(2).z(), -1.0, kGeometryTolM);  // top: z_H = -z_W
  EXPECT_NEAR(c[1].X_WH.linear().col(2).z(), 0.0, kGeometryTolM);   // side: z_H horizontal
  EXPECT_GT(c[0].X_WH.translation().z(), 0.10);                     // palm above the box top
  // Too wide for the open hand along every axis: only rim grasps, one per axis.
  const ObjectModel slab = MakeBoxModel("slab", {0.20, 0.20, 0.03}, 0.3, 0.8);
  const std::vector<ScriptedGrasp> rims =
      ScriptedGrasps(slab, grasp::testing::RestingPose(slab, 0, 0), description, kFingerMarginM,
                     kClearanceM, kTipClearanceM);
  ASSERT_EQ(rims.size(), 4u);
  for (const ScriptedGrasp& rim : rims) EXPECT_EQ(rim.name.substr(0, 4), "rim@");
}

TEST(Acceptance, TopAndSideCandidatesLiftABox) {
  const SimConfig config = LoadSimConfig(grasp::testing::SimYaml());
  const HandDescription description = LoadHandDescription(grasp::testing::HandYaml());
  const ObjectModel box = MakeBoxModel("box", {0.05, 0.05, 0.10}, 0.3, 0.8);
  const std::vector<ScriptedGrasp> c = ScriptedGraspsFor(box, config, description);
  ASSERT_GE(c.size(), 2u);
  for (int i : {0, 1}) {  // top@0, side@0+
    const GraspTrialResult out = RunCandidate(box, config, description, c[static_cast<size_t>(i)]);
    EXPECT_EQ(ToString(out.status()), "stable") << c[static_cast<size_t>(i)].name;
  }
}

}  // namespace
}  // namespace grasp::sim
