#include "trial_steps.h"

#include "grasp/common/random.h"

namespace grasp::cli {

std::uint64_t StageSeed(const PipelineContext& ctx, const std::string& stage, const TrialKey& key) {
  return DeriveSeed(ctx.config.base_seed, stage + "/" + key.object,
                    static_cast<std::uint64_t>(key.seed_index));
}

PerceivedScene ObserveScene(const PipelineContext& ctx, sim::GraspScene& scene) {
  const DepthImage image = scene.Observe();
  Rng rng(DeriveSeed(scene.seed(), "perception", 0));
  return PerceiveScene(image, ctx.perception, rng);
}

nlohmann::json TrialLineHeader(const TrialKey& key, std::uint64_t seed) {
  return TrialLineHeader(key.key, key.object, key.seed_index, seed);
}

sim::GraspStatus LiftIfHeld(sim::GraspScene& scene, const sim::ClosingResult& closing) {
  return closing.touching() ? scene.Lift().status : closing.UnliftedOutcome();
}

}  // namespace grasp::cli
