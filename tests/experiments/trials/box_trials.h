#pragma once
/// @file
/// The trials of experiments/src/trials on one box, with the project's assets and a method
/// learned the way the pipeline learns it, in miniature: exploration trials on the box give the
/// prototype dictionary, experience trials with it give the predictors' transitions. The
/// classifier is a constant: PrototypeStabilityModel::Train on samples of one class is the
/// constant p = (n_stable + 1) / (n + 2) (klr_classifier.h, "Degenerate data"), so 8 stable
/// samples give p = 0.9 and 8 unstable ones p = 0.1, whatever the reading.
///
/// The box: an ObjectLibrary loads YCB ids (their primitive stand-ins without a mirror) and
/// procedural ids, not sim::BuiltInObject's names ("box" is special-cased by `grasp trial`
/// alone), so the trials grasp the stand-in of 004_sugar_box, a solid box of 4.95 x 9.42 x
/// 17.6 cm and 0.514 kg (assets/objects/stand_ins.tsv). The library has no YCB directory, so
/// GRASP_YCB_DIR does not matter.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/naive_predictor.h"
#include "grasp/adaption/tactile_predictor.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp/planner/grasp_planner.h"
#include "grasp/planner/prototype_learner.h"
#include "grasp/stability/prototype_stability_model.h"
#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/objects/object_library.h"
#include "grasp_sim/scene/scene_assets.h"
#include "records/experience_record.h"
#include "records/exploration_record.h"
#include "test_utilities/test_utilities.h"
#include "trials/experience_trial.h"
#include "trials/exploration_trial.h"
#include "trials/paired_trial.h"
#include "trials/trial_setup.h"
#include "trials/trial_steps.h"

namespace grasp::testing {

/// The object every trial test grasps (see the file comment).
inline constexpr const char* kBoxId = "004_sugar_box";

/// Candidates executed per exploration trial (both are stable at the fixture's seed): each is a
/// grasp and a lift, and every test process pays for the fixture.
inline constexpr int kExplorationGrasps = 2;
/// Experience trials on the box: their transition (x0, action, x1) trains the shift and naive
/// predictors (one transition has enough entering cells for TactilePredictor::Train).
inline constexpr int kExperienceTrials = 1;

/// The adaption settings of the trial tests: the quick config's (assets/configs/reproduce.yaml,
/// `quick:` adaption: 50 samples, 3 iterations), with the cap lowered to 2 actions so that a
/// branch that executes every action it may stays cheap.
inline GraspAdapterSettings TestAdaptionSettings() {
  GraspAdapterSettings s;
  s.num_samples = 50;
  s.max_iterations = 2;
  return s;
}

/// A constant classifier of readings of `layout`: Train on `n` samples of one class, all
/// `stable` or all not; p = (n_stable + 1) / (n + 2).
inline PrototypeStabilityModel ConstantStabilityModel(const TactileLayout& layout, bool stable,
                                                      int n = 8) {
  std::vector<StabilitySample> samples;
  for (int i = 0; i < n; ++i) {
    samples.push_back({0, Eigen::VectorXd::Zero(layout.feature_dim()), stable, ""});
  }
  return PrototypeStabilityModel::Train(samples, PrototypeStabilitySettings{});
}

/// The box's world and trained method, built once per test process (BoxTrials::Get).
class BoxTrials {
 public:
  /// The one instance of the process (built on first use).
  static const BoxTrials& Get() {
    static const BoxTrials instance;
    return instance;
  }

  /// The setup every trial shares (base seed 2016, as the reproduce config's).
  cli::TrialSetup setup() const {
    return {.assets = assets_,
            .library = library_,
            .hand_frame = hand_frame_,
            .actions = actions_,
            .perception = cli::PlannerSettings().perception,
            .base_seed = kBaseSeed,
            .test_lift = {}};
  }
  const sim::SceneAssets& assets() const { return assets_; }
  const ActionSet& actions() const { return actions_; }
  /// The dictionary learned from the exploration line.
  const PrototypeDictionary& dictionary() const { return *dictionary_; }
  /// The planner of the reproduction's test stage (PlannerSettings) on that dictionary.
  const GraspPlanner& planner() const { return *planner_; }
  const TactilePredictor& shift() const { return *shift_; }
  const NaivePredictor& naive() const { return *naive_; }
  /// The exploration line the dictionary was learned from.
  const nlohmann::json& exploration_line() const { return exploration_line_; }
  /// The experience lines the predictors were trained on.
  const std::vector<nlohmann::json>& experience_lines() const { return experience_lines_; }

  /// The key of the box's trial `seed_index`.
  static cli::TrialKey Key(int seed_index) {
    return {kBoxId, seed_index, cli::MakeTrialKey(kBoxId, seed_index)};
  }

  static constexpr std::uint64_t kBaseSeed = 2016;

 private:
  BoxTrials()
      : assets_(sim::SceneAssets::LoadDefaults(SourceDir() / "assets")),
        library_(std::nullopt, SourceDir() / "assets" / "objects"),
        hand_frame_(assets_.hand) {
    // Stage 1-2 in miniature: the stable exploration grasps, each with the view it was planned
    // on (re-observed from the trial's seed, as SuccessfulExplorationGrasps does).
    const cli::TrialSetup s = setup();
    exploration_line_ = cli::ExplorationTrial(s, Key(0), kExplorationGrasps);
    const cli::ExplorationRecord record =
        cli::ReadExplorationRecord(exploration_line_, "box exploration");
    PrototypeLearner learner(s.planner_hand());
    const sim::ObjectModel model = library_.Load(kBoxId);
    sim::GraspScene scene(assets_, model, record.header.seed);
    const PointCloud view = cli::ObserveScene(s, scene).objects_W;
    for (const cli::ExplorationGraspRecord& g : record.grasps) {
      if (g.outcome != sim::GraspStatus::kStable) continue;
      (void)learner.AddExample(view, g.X_WA.ToIsometry(), g.opening_m, g.grasp_type);
    }
    GRASP_DEMAND(learner.num_examples() >= 1, "BoxTrials: no stable exploration grasp");
    Rng rng(DeriveSeed(kBaseSeed, "prototypes", 0));
    dictionary_.emplace(learner.Learn(1, rng).dictionary);
    planner_.emplace(*dictionary_, cli::PlannerSettings());

    // Stage 3 in miniature: the transitions of experience trials with that planner.
    std::vector<Transition> transitions;
    for (int i = 0; i < kExperienceTrials; ++i) {
      experience_lines_.push_back(cli::ExperienceTrial(s, *planner_, Key(i)));
      const cli::ExperienceRecord r =
          cli::ReadExperienceRecord(experience_lines_.back(), "box experience");
      if (r.header.status != "ok" || !r.after || !r.closed0) continue;
      transitions.push_back({r.initial->x, actions_[actions_.IndexOf(*r.action)], r.after->x});
    }
    GRASP_DEMAND(!transitions.empty(), "BoxTrials: no experience transition");
    PredictorSettings predictor;
    predictor.contact_threshold = TestAdaptionSettings().contact_threshold;
    shift_.emplace(TactilePredictor::Train(assets_.tactile_layout(), transitions, predictor));
    naive_.emplace(NaivePredictor::Train(assets_.tactile_layout(), transitions, predictor));
  }

  sim::SceneAssets assets_;
  sim::ObjectLibrary library_;
  sim::PalmFaceFrame hand_frame_;
  ActionSet actions_;
  nlohmann::json exploration_line_;
  std::vector<nlohmann::json> experience_lines_;
  std::optional<PrototypeDictionary> dictionary_;
  std::optional<GraspPlanner> planner_;
  std::optional<TactilePredictor> shift_;
  std::optional<NaivePredictor> naive_;
};

/// The method of a test trial: the box's planner and predictors (the shift predictor as the
/// method's g, as `adaption.predictor: shift` does) and `stability`, the vision rows'
/// classifier `vision` and the test-lift rows' detector `turn` (none by default).
inline cli::TestMethod BoxMethod(const PrototypeStabilityModel& stability,
                                 const GraspPlanner& planner = BoxTrials::Get().planner(),
                                 const PrototypeStabilityModel* vision = nullptr,
                                 const TurnDetector* turn = nullptr) {
  const BoxTrials& box = BoxTrials::Get();
  return {planner, stability, box.shift(), box.shift(), box.naive(), vision, turn};
}

}  // namespace grasp::testing
