#include "trials/trial_steps.h"

#include "grasp/common/random.h"

namespace grasp::cli {

PerceivedScene ObserveScene(const TrialSetup& setup, sim::GraspScene& scene, int view) {
  const DepthImage image = scene.Observe();
  Rng rng(DeriveSeed(scene.seed(), "perception", static_cast<std::uint64_t>(view)));
  return PerceiveScene(image, setup.perception, rng);
}

LineHeader MakeLineHeader(const TrialKey& key, std::uint64_t seed) {
  LineHeader header;
  header.key = key.key;
  header.object = key.object;
  header.seed_index = key.seed_index;
  header.seed = seed;
  return header;
}

std::optional<sim::LiftResult> LiftIfTouching(sim::GraspScene& scene,
                                              const sim::ClosingResult& closing) {
  if (!closing.touching()) return std::nullopt;
  return scene.Lift();
}

sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing) {
  const std::optional<sim::LiftResult> lift = LiftIfTouching(scene, closing);
  return lift ? lift->status : closing.UnliftedOutcome();
}

}  // namespace grasp::cli
