// Stage 1 of the reproduction: one exploration trial (trials/exploration_trial.h).
#include "trials/exploration_trial.h"

#include <algorithm>
#include <optional>

#include "grasp/common/random.h"
#include "grasp/planner/candidate_grasps.h"
#include "records/exploration_record.h"
#include "trials/trial_steps.h"

namespace grasp::cli {

nlohmann::json ExplorationTrial(const TrialSetup& setup, const TrialKey& key, int num_grasps) {
  const std::uint64_t seed = StageSeed(setup, "explore", key);
  const sim::ObjectModel model = setup.library.Load(key.object);
  std::vector<CandidateGrasp> candidates;
  std::optional<sim::SceneState> placed;  // the settled placement every candidate starts from
  {
    sim::GraspScene scene(setup.assets, model, seed);
    placed = scene.Save();
    const PerceivedScene view = ObserveScene(setup, scene);
    Rng rng(DeriveSeed(seed, "candidates", 0));
    candidates = CandidateGraspGenerator(setup.planner_hand())
                     .Generate(view.objects_W, view.camera_position_W(), view.table, rng);
    // A seeded Fisher-Yates shuffle: which candidates are tried does not favour one kind.
    for (std::size_t i = candidates.size(); i > 1; --i) {
      std::swap(candidates[i - 1], candidates[rng.UniformInt(i)]);
    }
  }
  ExplorationRecord record{MakeLineHeader(key, seed), candidates.size(), {}};
  const auto n = std::min<std::size_t>(candidates.size(), static_cast<std::size_t>(num_grasps));
  for (std::size_t i = 0; i < n; ++i) {
    sim::GraspScene scene(setup.assets, model, *placed);  // the identical state for every candidate
    const auto& c = candidates[i];
    const sim::GraspAttempt attempt =
        scene.Grasp(setup.hand_frame.HandPose(c.X_WA), setup.planner_hand().max_opening_m,
                    c.max_wrist_travel_m);
    record.grasps.push_back({PoseRecord::Of(c.X_WA), c.opening_m, c.type, c.max_wrist_travel_m,
                             LiftIfHeld(scene, attempt.closing)});
  }
  return record;
}

}  // namespace grasp::cli
