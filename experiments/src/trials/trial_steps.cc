#include "trials/trial_steps.h"

#include <stdexcept>

#include "grasp/common/random.h"

namespace grasp::cli {

PerceivedScene ObserveScene(const TrialSetup& setup, sim::GraspScene& scene, int view) {
  const DepthImage image = scene.Observe();
  Rng rng(DeriveSeed(scene.seed(), "perception", static_cast<std::uint64_t>(view)));
  return PerceiveScene(image, setup.perception, rng);
}

ShapeContext ViewShapeContext(const TrialSetup& setup, const PerceivedScene& view) {
  if (!view.table) return {};
  return ShapeContext(EstimateObjectShape(view.objects_W, *view.table, setup.perception.voxel_m));
}

Eigen::Isometry3d BelievedHandPose(const Eigen::Isometry3d& X_WH_planned,
                                   const Eigen::Isometry3d& X_WH_commanded,
                                   const Eigen::Isometry3d& X_WH_measured) {
  return X_WH_planned * X_WH_commanded.inverse() * X_WH_measured;
}

Eigen::VectorXd GraspContext(const ShapeContext& context, const Eigen::Isometry3d& X_WH_planned,
                             const Eigen::Isometry3d& X_WH_commanded,
                             const sim::GraspAttempt& attempt) {
  return context.Features(
      BelievedHandPose(X_WH_planned, X_WH_commanded, attempt.closing.X_WH_reading),
      GraspCentre_H(attempt.reading));
}

LineHeader MakeLineHeader(const TrialKey& key, std::uint64_t seed) {
  LineHeader header;
  header.key = key.key;
  header.object = key.object;
  header.seed_index = key.seed_index;
  header.seed = seed;
  return header;
}

namespace {
thread_local GraspCounts thread_grasps;
}  // namespace

GraspCounts ThreadGraspCounts() { return thread_grasps; }

void CountReusedGrasp() { ++thread_grasps.judged; }

std::optional<sim::LiftResult> LiftIfTouching(sim::GraspScene& scene,
                                              const sim::ClosingResult& closing) {
  return LiftIfTouching(&scene, closing);
}

std::optional<sim::LiftResult> LiftIfTouching(sim::GraspScene* scene,
                                              const sim::ClosingResult& closing) {
  ++thread_grasps.judged;
  ++thread_grasps.simulated;
  if (!closing.touching()) return std::nullopt;
  if (scene == nullptr)
    throw std::invalid_argument("LiftIfTouching: a touching grasp needs its scene");
  return scene->Lift();
}

sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing) {
  const std::optional<sim::LiftResult> lift = LiftIfTouching(scene, closing);
  return lift ? lift->status : closing.UnliftedOutcome();
}

}  // namespace grasp::cli
