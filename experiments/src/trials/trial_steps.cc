#include "trials/trial_steps.h"

#include "grasp/common/random.h"

namespace grasp::cli {

PerceivedScene ObserveScene(const TrialSetup& setup, sim::GraspScene& scene) {
  const DepthImage image = scene.Observe();
  Rng rng(DeriveSeed(scene.seed(), "perception", 0));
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

sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing) {
  return closing.touching() ? scene.Lift().status : closing.UnliftedOutcome();
}

}  // namespace grasp::cli
