#pragma once
/// @file
/// The test lift as the trials run it (docs/test_lift.md): its settings, one test lift on a
/// scene with what the robot sensed and what the object truly did.

#include "grasp/regrasp/test_lift.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "records/test_lift_record.h"

namespace grasp::cli {

/// The config's `test_lift` block.
struct TestLiftSettings {
  sim::TestLiftConfig lift;  ///< the lift's height, pause and the wrist sensor's errors
  int max_regrasps = 2;      ///< regrasps per trial of a test-lift row, at most
  /// The truth's classes (the detector's labels): a rotation when the object turned at least
  /// this in the hand from rest to the top [deg]; else a translation when its centre of mass
  /// moved at least translation_label_m in the hand [m] or it was no longer held; else no slip.
  double rotation_label_deg = 3.0;
  double translation_label_m = 0.005;
  double min_force_n = 0.5;         ///< below this load the lever is not read [N]
  double contact_threshold = 0.02;  ///< a taxel above this is in a pad's contact patch (the
                                    ///< adapter's: adaption.contact_threshold)
  double regrasp_margin_m = 0.01;   ///< a regrasp stays this far inside the object's ends [m]

  /// The class of what the object did.
  TurnClass LabelOf(const TestLiftTruthRecord& truth) const;
};

/// One test lift: what the robot sensed (the rest reading is the grasp's) and what the object
/// did.
struct TestLiftStep {
  TestLiftReading reading;
  TestLiftTruthRecord truth;
  sim::SimStatus sim_status = sim::SimStatus::kOk;
};

/// Runs the test lift of `settings` on the grasp `rest` (the scene's last reading).
TestLiftStep RunTestLift(sim::GraspScene& scene, const TactileReading& rest,
                         const TestLiftSettings& settings);

}  // namespace grasp::cli
