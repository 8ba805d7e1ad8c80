// Stage 1 of the reproduction: one exploration trial (trial_functions.h).
#include <algorithm>

#include "grasp/common/random.h"
#include "grasp/planner/candidate_grasps.h"
#include "trial_functions.h"
#include "trial_steps.h"

namespace grasp::cli {

nlohmann::json ExplorationTrial(const PipelineContext& ctx, const TrialKey& key) {
  const std::uint64_t seed = StageSeed(ctx, "explore", key);
  const sim::ObjectModel model = ctx.library->Load(key.object);
  std::vector<CandidateGrasp> candidates;
  {
    sim::GraspScene scene(ctx.assets, model, seed);
    const PerceivedScene view = ObserveScene(ctx, scene);
    Rng rng(DeriveSeed(seed, "candidates", 0));
    candidates = CandidateGraspGenerator(ctx.planner_hand())
                     .Generate(view.objects_W, view.camera_position_W(), view.table, rng);
    // A seeded Fisher-Yates shuffle: which candidates are tried does not favour one kind.
    for (std::size_t i = candidates.size(); i > 1; --i) {
      std::swap(candidates[i - 1], candidates[rng.UniformInt(i)]);
    }
  }
  nlohmann::json line = TrialLineHeader(key, seed);
  line["num_candidates"] = candidates.size();
  nlohmann::json grasps = nlohmann::json::array();
  const auto n = std::min<std::size_t>(candidates.size(), ctx.config.exploration_grasps);
  for (std::size_t i = 0; i < n; ++i) {
    sim::GraspScene scene(ctx.assets, model, seed);  // the identical state for every candidate
    const auto& c = candidates[i];
    const sim::GraspAttempt attempt = scene.Grasp(
        ctx.hand_frame.HandPose(c.X_WA), ctx.planner_hand().max_opening_m, c.max_wrist_travel_m);
    const sim::GraspStatus outcome = LiftIfHeld(scene, attempt.closing);
    grasps.push_back({{"X_WH", PoseJson(c.X_WA)},
                      {"opening_m", c.opening_m},
                      {"grasp_type", ToString(c.type)},
                      {"wrist_travel_m", c.max_wrist_travel_m},
                      {"outcome", sim::ToString(outcome)}});
  }
  line["grasps"] = std::move(grasps);
  return line;
}

}  // namespace grasp::cli
