#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "grasp_sim/objects/off_centre_shapes.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace test_lift {

using grasp::testing::SourceDir;

const SceneAssets& Assets() {
  static const SceneAssets assets = SceneAssets::LoadDefaults(SourceDir() / "assets");
  return assets;
}

// A 24 cm lying box bar, 4 x 4 cm, its +x 40% dense: 0.9 kg, the centre of mass 6 cm toward +x.
const ObjectModel& Bar() {
  static const ObjectModel bar = MakeWeightedBarObject("bar",
                                                       {.round = false,
                                                        .length_m = 0.24,
                                                        .width_m = 0.04,
                                                        .height_m = 0.04,
                                                        .dense_fraction = 0.4,
                                                        .light_density_kg_m3 = 200.0,
                                                        .dense_density_kg_m3 = 3000.0},
                                                       0.8);
  return bar;
}

// A top-down grasp across the bar `offset_m` from its centre of mass along its axis: the closing
// axis x_H across the bar, y_H along it.
Eigen::Isometry3d AcrossBar(const GraspScene& scene, double offset_m) {
  const Eigen::Isometry3d X_WO = scene.X_WO_true();
  Eigen::Isometry3d X_WH = TopDownGraspPose(Bar(), X_WO, Assets().hand, -1.0, 0.004);
  X_WH.linear() = X_WH.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d axis = X_WO.linear().col(0);
  axis.z() = 0;
  X_WH.translation() += offset_m * axis.normalized();
  return X_WH;
}

TEST(TestLift, Explore) {
  for (double offset : {-0.12, -0.08, -0.04, 0.0, 0.04}) {
    GraspScene scene(Assets(), Bar(), 3);
    const GraspAttempt a = scene.Grasp(AcrossBar(scene, offset), 0.07, 0.05);
    ASSERT_TRUE(a.closing.touching())
        << ToString(a.closing.status) << "\nRO " << scene.X_WO_true().linear() << "\nRH "
        << scene.X_WH().linear() << "\n pH " << scene.X_WH().translation().transpose() << " open "
        << a.reading.proprioception.transpose() << " " << a.closing.phases.size() << " "
        << a.closing.stalled << " " << a.closing.phases.back().name
        << a.closing.phases.back().sim_time_s << " "
        << AcrossBar(scene, offset).translation().transpose() << " "
        << scene.X_WO_true().translation().transpose();
    const TestLiftObservation t = scene.TestLift({});
    const Eigen::AngleAxisd turn(t.truth.X_HO_top.linear() *
                                 t.truth.X_HO_before.linear().transpose());
    const Wrench d = t.truth.wrench_top;
    const Eigen::Vector3d f = d.head<3>(), tau = d.tail<3>();
    const Eigen::Vector3d r = f.cross(tau) / f.squaredNorm();
    std::cout << "offset " << offset << " rest " << t.truth.wrench_rest.transpose() << "\n top "
              << t.truth.wrench_top.transpose() << "\n turn " << turn.angle() * 180 / M_PI
              << " axis " << turn.axis().transpose() << " held " << t.truth.held_at_top << " r_H "
              << r.transpose() << " true com_H " << t.truth.X_HO_before.translation().transpose()
              << " top " << t.truth.X_HO_top.translation().transpose() << "\n";
    {
      const Eigen::Isometry3d X_WH = scene.X_WH();
      const Eigen::Vector3d r_W = X_WH.linear() * t.truth.X_HO_top.translation();
      const Eigen::Vector3d w_W(0, 0, -9.81 * Bar().mass_kg);
      std::cout << " expected load W: " << w_W.transpose() << " | " << r_W.cross(w_W).transpose()
                << "\n expected load H: " << (X_WH.linear().transpose() * w_W).transpose() << " | "
                << (X_WH.linear().transpose() * r_W.cross(w_W)).transpose() << "\n";
    }
    const LiftResult lift = scene.Lift();
    std::cout << " lift " << ToString(lift.status) << " disp " << lift.displacement_m << "\n";
  }
}

}  // namespace test_lift
}  // namespace grasp::sim
