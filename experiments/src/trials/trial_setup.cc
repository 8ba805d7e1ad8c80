#include "trials/trial_setup.h"

#include "grasp/common/random.h"

namespace grasp::cli {

GraspPlannerSettings PlannerSettings() {
  GraspPlannerSettings s;
  s.min_score = -1e9;  // below any fit score (scores are fractions minus penalties)
  return s;
}

std::uint64_t StageSeed(const TrialSetup& setup, const std::string& stage, const TrialKey& key) {
  return DeriveSeed(setup.base_seed, stage + "/" + key.object,
                    static_cast<std::uint64_t>(key.seed_index));
}

}  // namespace grasp::cli
