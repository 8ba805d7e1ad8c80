#include "trials/test_lift_steps.h"

#include <cmath>

namespace grasp::cli {

TurnClass TestLiftSettings::LabelOf(const TestLiftTruthRecord& truth) const {
  if (truth.held && truth.rotation_deg >= rotation_label_deg) return TurnClass::kRotation;
  if (!truth.held || truth.translation_m >= translation_label_m) return TurnClass::kTranslation;
  return TurnClass::kNoSlip;
}

TestLiftStep RunTestLift(sim::GraspScene& scene, const TactileReading& rest,
                         const TestLiftSettings& settings) {
  const sim::TestLiftObservation seen = scene.TestLift(settings.lift);
  TestLiftStep step;
  step.sim_status = seen.truth.sim_status;
  step.reading = {rest, seen.top, seen.wrench_top};
  const sim::TestLiftResult& t = seen.truth;
  const Eigen::AngleAxisd turn(t.X_HO_top.linear() * t.X_HO_before.linear().transpose());
  step.truth.rotation_deg = turn.angle() * 180.0 / M_PI;
  step.truth.translation_m = (t.X_HO_top.translation() - t.X_HO_before.translation()).norm();
  step.truth.held = t.held_at_top;
  step.truth.com_side = t.X_HO_before.translation().y() >= 0.0 ? 1 : -1;
  step.truth.label = settings.LabelOf(step.truth);
  return step;
}

}  // namespace grasp::cli
