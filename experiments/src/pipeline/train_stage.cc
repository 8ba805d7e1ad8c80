// Stages 3 and 4 of the reproduction: experience trials on the training objects, then the
// classifiers and predictors with their held-out evaluation (pipeline/stages.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include "grasp/adaption/prediction_metrics.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/parallel_for.h"
#include "grasp/perception/object_shape.h"
#include "grasp/stats/classification_metrics.h"
#include "pipeline/stages.h"
#include "records/calibration_block.h"
#include "records/experience_record.h"
#include "trials/experience_trial.h"
#include "trials/trial_steps.h"

namespace grasp::cli {
namespace {

// The classifier and predictor data of the experience lines.
struct Experience {
  std::vector<StabilitySample> samples;
  std::vector<bool> touching;  ///< per sample: its reading touches with a pad
  std::vector<Transition> transitions;
  std::vector<std::string> transition_objects;
  /// The samples whose grasp has a shape context, x = [reading; ShapeContext features] (the
  /// vision classifier's), and whether each touches with a pad.
  std::vector<StabilitySample> vision_samples;
  std::vector<bool> vision_touching;
  /// The test lifts (docs/test_lift.md): the turn detector's examples (grouped by object), the
  /// object of each and its centre of mass's true side of y_H.
  std::vector<TurnExample> turns;
  std::vector<std::string> turn_objects;
};

void AddSample(Experience& e, const ExperienceRecord& r, const std::optional<LabelledReading>& s) {
  if (!s || s->label == sim::GraspStatus::kSimFault) return;
  e.samples.push_back({r.plan->prototype, s->x.ToFeatureVector(),
                       s->label == sim::GraspStatus::kStable, r.header.object});
  e.touching.push_back(TouchesWithPads(s->x));
  if (s->context) {
    e.vision_samples.push_back(e.samples.back());
    e.vision_samples.back().x = WithContext(e.samples.back().x, *s->context);
    e.vision_touching.push_back(e.touching.back());
  }
}

Experience CollectExperience(const PipelineContext& ctx, const std::vector<nlohmann::json>& lines) {
  const std::string where = (ctx.out_dir / "experience.jsonl").string();
  Experience e;
  std::map<std::string, int> objects;  // the turn examples' groups
  for (const nlohmann::json& line : lines) {
    const ExperienceRecord r = ReadExperienceRecord(line, where);
    if (r.header.status != "ok") continue;
    AddSample(e, r, r.initial);
    AddSample(e, r, r.after);
    if (r.test_lift) {
      const std::vector<double>& z = r.test_lift->z;
      const auto group = objects.emplace(r.header.object, static_cast<int>(objects.size()));
      e.turns.push_back(
          {Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size())),
           r.test_lift->truth.label, group.first->second, r.test_lift->truth.com_side});
      e.turn_objects.push_back(r.header.object);
    }
    if (r.after && r.closed0) {
      const int a = ctx.actions.IndexOf(*r.action);
      e.transitions.push_back({r.initial->x, ctx.actions[a], r.after->x});
      e.transition_objects.push_back(r.header.object);
    }
  }
  return e;
}

// The predictors count contact as the adapter does.
PredictorSettings PredictorSettingsOf(const PipelineContext& ctx) {
  PredictorSettings s;
  s.contact_threshold = ctx.config.adaption.contact_threshold;
  return s;
}

// The classifiers' inputs phi(x) of `set`, the median rule for the kernel width (its grid is of
// multiples of the median distance) and folds that hold out whole objects (docs/stability.md).
PrototypeStabilitySettings StabilitySettings(const PipelineContext& ctx, TactileFeatureSet set) {
  PrototypeStabilitySettings s;
  s.seed = DeriveSeed(ctx.config.base_seed, "klr", 0);
  s.klr.fit.width_rule = KernelWidthRule::kMedianDistance;
  s.klr.num_threads = ResolveJobs(ctx.batch.jobs);  // the same model whatever the number
  s.features =
      TactileFeatureMap(set, ctx.assets.tactile_layout(), ctx.config.adaption.contact_threshold);
  return s;
}

// The vision classifier's candidate inputs: the pad summary with these shape context features
// (ShapeContext::Names()) after the reading; chosen on the held-out objects (VisionEvaluation).
const std::vector<std::pair<std::string, std::vector<std::string>>>& VisionCandidates() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> candidates = {
      {"tactile", {}},
      {"tactile+lever", {"lever_m", "offset_y_m", "volume_l", "torque_l_m"}},
      {"tactile+shape", ShapeContext::Names()},
  };
  return candidates;
}

// The samples of `samples` (x = [reading; every shape context feature]) with only the context
// features named in `names` kept after the reading.
std::vector<StabilitySample> KeepContext(const std::vector<StabilitySample>& samples,
                                         int reading_dim, const std::vector<std::string>& names) {
  std::vector<int> keep;
  const std::vector<std::string> all = ShapeContext::Names();
  for (const std::string& n : names)
    keep.push_back(static_cast<int>(std::find(all.begin(), all.end(), n) - all.begin()));
  std::vector<StabilitySample> out = samples;
  for (StabilitySample& s : out) {
    Eigen::VectorXd x(reading_dim + static_cast<int>(keep.size()));
    x.head(reading_dim) = s.x.head(reading_dim);
    for (std::size_t i = 0; i < keep.size(); ++i)
      x[reading_dim + static_cast<Eigen::Index>(i)] = s.x[reading_dim + keep[i]];
    s.x = std::move(x);
  }
  return out;
}

// The settings of a vision classifier with context `names`: the pad summary, then those.
PrototypeStabilitySettings VisionSettings(const PipelineContext& ctx,
                                          const std::vector<std::string>& names) {
  PrototypeStabilitySettings s = StabilitySettings(ctx, TactileFeatureSet::kPadSummary);
  s.seed = DeriveSeed(ctx.config.base_seed, "klr-vision", 0);
  s.features = TactileFeatureMap(TactileFeatureSet::kPadSummary, ctx.assets.tactile_layout(),
                                 ctx.config.adaption.contact_threshold, names);
  return s;
}

// The feature set used when there are no held-out samples to choose by.
constexpr TactileFeatureSet kDefaultFeatures = TactileFeatureSet::kPadSummary;

// The held-out objects' samples (by pointer into the experience) and whether each touches with
// a pad (TactileReading::TouchesWithPads, the one definition of "touching").
struct HeldOutSamples {
  std::vector<const StabilitySample*> samples;
  std::vector<bool> touching;
};

// The estimates of the held-out samples by a model, their labels and whether they touch.
struct HeldOutEstimates {
  std::vector<double> p;
  std::vector<bool> stable, touching;

  HeldOutEstimates(const PrototypeStabilityModel& model, const HeldOutSamples& test)
      : touching(test.touching) {
    for (const StabilitySample* s : test.samples) {
      p.push_back(model.ForPrototype(s->prototype_id).ProbabilityStable(s->x));
      stable.push_back(s->stable);
    }
  }
  // The touching samples' estimates and labels.
  std::pair<std::vector<double>, std::vector<bool>> Touching() const {
    std::pair<std::vector<double>, std::vector<bool>> t;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!touching[i]) continue;
      t.first.push_back(p[i]);
      t.second.push_back(stable[i]);
    }
    return t;
  }
};

// Chooses the classifiers' inputs by the held-out log loss of the touching samples: models
// trained on the objects not held out, scored on the held-out ones. With one class among those
// samples the log loss rewards confidence, not discrimination, so the default set stays.
// Returns the chosen set's model (trained on the objects not held out).
PrototypeStabilityModel SelectFeatures(const PipelineContext& ctx,
                                       const std::vector<StabilitySample>& train,
                                       const HeldOutSamples& test, TactileFeatureSet& best,
                                       nlohmann::json& report) {
  nlohmann::json& selection = report["feature_selection"];
  std::map<TactileFeatureSet, PrototypeStabilityModel> models;
  best = kDefaultFeatures;
  double best_loss = std::numeric_limits<double>::infinity();
  bool both_classes = false;
  for (TactileFeatureSet set : {TactileFeatureSet::kPadSummary, TactileFeatureSet::kRawTaxels}) {
    const auto& model =
        models.emplace(set, PrototypeStabilityModel::Train(train, StabilitySettings(ctx, set)))
            .first->second;
    const HeldOutEstimates held(model, test);
    const auto [p, y] = held.Touching();
    const long stable = std::count(y.begin(), y.end(), true);
    both_classes = stable > 0 && stable < static_cast<long>(y.size());
    const double loss = y.empty() ? std::numeric_limits<double>::quiet_NaN() : stats::LogLoss(p, y);
    if (both_classes && loss < best_loss) {
      best = set;
      best_loss = loss;
    }
    selection["candidates"][ToString(set)] =
        CalibrationSetsJson(held.p, held.stable, held.touching);
    selection["candidates"][ToString(set)]["touching_log_loss"] =
        std::isfinite(loss) ? nlohmann::json(loss) : nlohmann::json();
  }
  selection["criterion"] = both_classes ? "held-out log loss of the touching samples"
                                        : "default (the held-out touching samples have one class)";
  selection["chosen"] = ToString(best);
  std::fprintf(stderr, "grasp: classifier inputs (%s): %s\n",
               selection["criterion"].get<std::string>().c_str(), ToString(best).c_str());
  return std::move(models.at(best));
}

// The classifier's figures on the held-out samples: overall, calibration, per prototype.
void ReportClassifier(const PrototypeStabilityModel& model, const HeldOutSamples& test,
                      nlohmann::json& report) {
  const HeldOutEstimates estimates(model, test);
  const std::vector<double>& p = estimates.p;
  const std::vector<bool>& y = estimates.stable;
  std::map<int, std::pair<std::vector<double>, std::vector<bool>>> per_prototype;
  for (std::size_t i = 0; i < test.samples.size(); ++i) {
    per_prototype[test.samples[i]->prototype_id].first.push_back(p[i]);
    per_prototype[test.samples[i]->prototype_id].second.push_back(y[i]);
  }
  const stats::ClassificationSummary overall = stats::Summarize(p, y);
  std::fprintf(stderr, "%s\n",
               overall.ToString("held-out classifier (objects not trained on)").c_str());
  report["classifier"] = overall;
  report["calibration"] = CalibrationSetsJson(p, y, estimates.touching);
  for (const auto& [id, py] : per_prototype) {
    report["per_prototype"][std::to_string(id)] = stats::Summarize(py.first, py.second);
  }
}

// The predictors against the truth on the held-out transitions, scored with `pooled`: the
// shift, naive and residual predictors, then the residual predictor's settings grid
// (docs/prediction.md). Every evaluation is independent: on the batch's threads, each into its
// slot, reported in the grid's order.
void ReportPredictors(const PipelineContext& ctx, const std::vector<Transition>& train_t,
                      const std::vector<Transition>& test_t, const StabilityEstimator& pooled,
                      nlohmann::json& report) {
  const TactileLayout layout = ctx.assets.tactile_layout();
  const auto shift = TactilePredictor::Train(layout, train_t, PredictorSettingsOf(ctx));
  const auto naive = NaivePredictor::Train(layout, train_t, PredictorSettingsOf(ctx));
  const auto residual = ResidualPredictor::Train(layout, train_t, PredictorSettingsOf(ctx));
  const std::uint64_t seed = DeriveSeed(ctx.config.base_seed, "predictor-eval", 0);
  const int m = ctx.config.adaption.num_samples;
  std::vector<std::pair<int, double>> grid;
  for (const int k : {5, 10, 20}) {
    for (const double w : {0.0, 2.0, 8.0}) grid.emplace_back(k, w);
  }
  const ReadingPredictor* const named[] = {&shift, &naive, &residual};  // then the grid
  const std::size_t num_named = std::size(named);
  std::vector<PredictionSummary> summaries(num_named + grid.size());
  ParallelFor(static_cast<int>(summaries.size()), ResolveJobs(ctx.batch.jobs), [&](int i) {
    const auto u = static_cast<std::size_t>(i);
    if (u < num_named) {
      summaries[u] = EvaluatePredictor(*named[u], test_t, pooled, m, seed);
      return;
    }
    const auto& [k, w] = grid[u - num_named];
    const auto r = ResidualPredictor::Train(layout, train_t, PredictorSettingsOf(ctx), {k, w});
    summaries[u] = EvaluatePredictor(r, test_t, pooled, m, seed);
  });
  report["predictor"] = {
      {"shift", summaries[0]}, {"naive", summaries[1]}, {"residual", summaries[2]}};
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const PredictionSummary& s = summaries[num_named + g];
    report["residual_settings"].push_back({{"num_neighbours", grid[g].first},
                                           {"loss_prior_weight", grid[g].second},
                                           {"mean_p_error", s.mean_p_error},
                                           {"mean_abs_p_error", s.mean_abs_p_error},
                                           {"corr_p_predicted_truth", s.corr_p_predicted_truth}});
  }
}

// Trains on the objects not held out and reports metrics on the held-out ones; sets `features`
// to the inputs chosen there.
nlohmann::json HeldOutEvaluation(const PipelineContext& ctx, const Experience& e,
                                 TactileFeatureSet& features) {
  const std::set<std::string> held = ctx.HeldOutObjects();
  std::vector<StabilitySample> train;
  HeldOutSamples test;
  for (std::size_t i = 0; i < e.samples.size(); ++i) {
    if (held.count(e.samples[i].group)) {
      test.samples.push_back(&e.samples[i]);
      test.touching.push_back(e.touching[i]);
    } else {
      train.push_back(e.samples[i]);
    }
  }
  nlohmann::json report = {{"held_out_objects", held},
                           {"train_samples", train.size()},
                           {"test_samples", test.samples.size()}};
  features = kDefaultFeatures;
  if (train.empty() || test.samples.empty()) return report;
  const PrototypeStabilityModel model = SelectFeatures(ctx, train, test, features, report);
  ReportClassifier(model, test, report);
  std::vector<Transition> train_t, test_t;
  for (std::size_t i = 0; i < e.transitions.size(); ++i) {
    (held.count(e.transition_objects[i]) ? test_t : train_t).push_back(e.transitions[i]);
  }
  report["train_transitions"] = train_t.size();
  report["test_transitions"] = test_t.size();
  if (!train_t.empty() && !test_t.empty()) {
    ReportPredictors(ctx, train_t, test_t, model.ForPrototype(-1), report);
  }
  return report;
}

// The vision classifier (docs/vision.md): each candidate of VisionCandidates trained on the
// objects not held out and scored on the held-out ones' touching samples; the lowest log loss
// wins (with one class among them, the one with every shape feature). Returns the chosen
// candidate's context names; fills report["vision"].
std::vector<std::string> VisionEvaluation(const PipelineContext& ctx, const Experience& e,
                                          nlohmann::json& report) {
  const int reading_dim = ctx.assets.tactile_layout().feature_dim();
  const std::set<std::string> held = ctx.HeldOutObjects();
  std::vector<StabilitySample> train, test;
  std::vector<bool> test_touching;
  for (std::size_t i = 0; i < e.vision_samples.size(); ++i) {
    if (held.count(e.vision_samples[i].group)) {
      test.push_back(e.vision_samples[i]);
      test_touching.push_back(e.vision_touching[i]);
    } else {
      train.push_back(e.vision_samples[i]);
    }
  }
  nlohmann::json& vision = report["vision"];
  vision["train_samples"] = train.size();
  vision["test_samples"] = test.size();
  std::vector<std::string> chosen = VisionCandidates().back().second;
  vision["chosen"] = VisionCandidates().back().first;
  vision["criterion"] = "default (no held-out samples of both classes)";
  if (train.empty() || test.empty()) return chosen;
  double best_loss = std::numeric_limits<double>::infinity();
  for (const auto& [name, names] : VisionCandidates()) {
    const PrototypeStabilityModel model = PrototypeStabilityModel::Train(
        KeepContext(train, reading_dim, names), VisionSettings(ctx, names));
    const std::vector<StabilitySample> held_out = KeepContext(test, reading_dim, names);
    std::vector<double> p, pt;
    std::vector<bool> y, yt;
    for (std::size_t i = 0; i < held_out.size(); ++i) {
      p.push_back(model.ForPrototype(held_out[i].prototype_id).ProbabilityStable(held_out[i].x));
      y.push_back(held_out[i].stable);
      if (!test_touching[i]) continue;
      pt.push_back(p.back());
      yt.push_back(y.back());
    }
    nlohmann::json& c = vision["candidates"][name];
    c["context"] = names;
    c["all"] = stats::Summarize(p, y);
    c["touching"] = stats::Summarize(pt, yt);
    const long stable = std::count(yt.begin(), yt.end(), true);
    if (stable == 0 || stable == static_cast<long>(yt.size())) continue;
    const double loss = stats::LogLoss(pt, yt);
    std::fprintf(stderr, "grasp: vision candidate %s: held-out touching AUC %.3f, log loss %.3f\n",
                 name.c_str(), stats::RocAuc(pt, yt).value_or(NAN), loss);
    vision["criterion"] = "held-out log loss of the touching samples";
    if (loss < best_loss) {
      best_loss = loss;
      chosen = names;
      vision["chosen"] = name;
    }
  }
  std::fprintf(stderr, "grasp: vision classifier inputs: %s\n",
               vision["chosen"].get<std::string>().c_str());
  return chosen;
}

// Whether the config lists a row that needs the turn detector (a test-lift row).
bool NeedsTurnDetector(const PipelineContext& ctx) {
  return std::any_of(ctx.config.methods.begin(), ctx.config.methods.end(),
                     [](const MethodRow& row) { return row.policy == RowPolicy::kTestLift; });
}

// The turn detector's settings: the test lift's contact threshold and load floor, the median
// rule for the kernel width and folds that hold out whole objects, as the classifiers'.
TurnDetectorSettings TurnSettings(const PipelineContext& ctx) {
  TurnDetectorSettings s;
  s.contact_threshold = ctx.config.adaption.contact_threshold;
  s.min_force_n = ctx.config.test_lift.min_force_n;
  s.klr.fit.width_rule = KernelWidthRule::kMedianDistance;
  s.klr.fit.seed = DeriveSeed(ctx.config.base_seed, "klr-turn", 0);
  s.klr.num_threads = ResolveJobs(ctx.batch.jobs);
  return s;
}

// The turn detector on the held-out objects (docs/test_lift.md): trained on the others, each
// held-out test lift classified against the truth's class; the confusion matrix (rows: truth,
// columns: the detector, in TurnClass order), accuracy and the F-score of "rotation"; and the
// sense of each detected rotation against the centre of mass's true side.
// One candidate detector's figures on the held-out test lifts `test` (indices into e.turns):
// the confusion matrix (rows: truth, columns: detector, in TurnClass order), accuracy, the
// precision, recall and F-score of "rotation", the log loss of p(rotation), and the sense of each
// detected rotation against the centre of mass's true side.
nlohmann::json HeldOutTurnFigures(const TurnDetector& detector, const Experience& e,
                                  const std::vector<std::size_t>& test, double& log_loss) {
  TurnConfusion confusion;
  int sensed = 0, sense_right = 0;
  std::vector<double> p;
  std::vector<bool> rotated;
  for (std::size_t i : test) {
    const TurnEstimate estimate = detector.Classify(e.turns[i].z);
    confusion.Add(e.turns[i].truth, estimate.turn);
    p.push_back(estimate.p_rotation);
    rotated.push_back(e.turns[i].truth == TurnClass::kRotation);
    if (estimate.turn == TurnClass::kRotation && e.turns[i].truth == TurnClass::kRotation) {
      ++sensed;
      sense_right += estimate.sense == e.turns[i].com_side;
    }
  }
  const auto figure = [](std::optional<double> v) {
    return v ? nlohmann::json(*v) : nlohmann::json();
  };
  nlohmann::json figures;
  figures["confusion"] = confusion.ToJson();
  figures["accuracy"] = figure(confusion.accuracy());
  figures["rotation_precision"] = figure(confusion.rotation_precision());
  figures["rotation_recall"] = figure(confusion.rotation_recall());
  figures["rotation_f1"] = figure(confusion.rotation_f1());
  figures["sense_accuracy"] =
      sensed > 0 ? nlohmann::json(1.0 * sense_right / sensed) : nlohmann::json();
  log_loss = stats::LogLoss(p, rotated);
  figures["rotation_log_loss"] = log_loss;
  return figures;
}

// The turn detector on the held-out objects (docs/test_lift.md): each candidate input
// (TurnInputs) trained on the other objects and scored on the held-out ones' test lifts; the
// lowest log loss of p(rotation) wins, its figures are the report's. Sets `inputs` to it.
nlohmann::json TurnEvaluation(const PipelineContext& ctx, const Experience& e, TurnInputs& inputs) {
  const std::set<std::string> held = ctx.HeldOutObjects();
  std::vector<TurnExample> train;
  std::vector<std::size_t> test;
  for (std::size_t i = 0; i < e.turns.size(); ++i) {
    if (held.count(e.turn_objects[i])) {
      test.push_back(i);
    } else {
      train.push_back(e.turns[i]);
    }
  }
  nlohmann::json report;
  report["train_examples"] = train.size();
  report["test_examples"] = test.size();
  std::array<int, 3> truth_counts{};
  for (const TurnExample& t : e.turns) ++truth_counts[static_cast<std::size_t>(t.truth)];
  report["classes"]["no_slip"] = truth_counts[0];
  report["classes"]["rotation"] = truth_counts[1];
  report["classes"]["translation"] = truth_counts[2];
  inputs = TurnDetectorSettings{}.inputs;
  report["inputs"] = ToString(inputs);
  report["criterion"] = "default (no held-out test lifts)";
  if (train.empty() || test.empty()) return report;
  report["criterion"] = "held-out log loss of p(rotation)";
  double best = std::numeric_limits<double>::infinity();
  for (const TurnInputs candidate : {TurnInputs::kSigned, TurnInputs::kWithMagnitudes}) {
    TurnDetectorSettings settings = TurnSettings(ctx);
    settings.inputs = candidate;
    double loss = 0.0;
    nlohmann::json figures =
        HeldOutTurnFigures(TurnDetector::Train(train, settings), e, test, loss);
    std::fprintf(stderr,
                 "grasp: turn detector (%s) on held-out objects: %zu test lifts, accuracy %s, "
                 "rotation F1 %s, log loss %.3f\n",
                 ToString(candidate).c_str(), test.size(), figures["accuracy"].dump().c_str(),
                 figures["rotation_f1"].dump().c_str(), loss);
    if (loss < best) {
      best = loss;
      inputs = candidate;
      report["inputs"] = ToString(candidate);
      for (const auto& [key, value] : figures.items()) report[key] = value;
    }
    report["candidates"][ToString(candidate)] = std::move(figures);
  }
  return report;
}

}  // namespace

std::vector<nlohmann::json> ExperienceStage(const PipelineContext& ctx,
                                            const PrototypeDictionary& dictionary, bool sharded) {
  const GraspPlanner planner(dictionary, PlannerSettings());
  return RunStage(
      ctx, "experience", MakeTrialKeys(ctx.training_objects, ctx.config.experience_placements),
      [&](const TrialKey& key) { return ExperienceTrial(ctx.trial_setup(), planner, key); },
      sharded);
}

MethodModels TrainStage(const PipelineContext& ctx, const PrototypeDictionary& dictionary) {
  const auto stability_path = ctx.out_dir / "stability_model.json";
  const auto predictor_path = ctx.out_dir / "predictor.json";
  const auto naive_path = ctx.out_dir / "naive_predictor.json";
  const auto residual_path = ctx.out_dir / "residual_predictor.json";
  const auto vision_path = ctx.out_dir / "vision_stability_model.json";
  const auto turn_path = ctx.out_dir / "turn_detector.json";
  MethodModels models;
  models.dictionary = dictionary;
  if (std::filesystem::exists(stability_path) && std::filesystem::exists(predictor_path) &&
      std::filesystem::exists(naive_path) && std::filesystem::exists(residual_path) &&
      std::filesystem::exists(vision_path) &&
      (!NeedsTurnDetector(ctx) || std::filesystem::exists(turn_path))) {
    models.stability = PrototypeStabilityModel::Load(stability_path);
    models.predictor = TactilePredictor::Load(predictor_path);
    models.residual = ResidualPredictor::Load(residual_path);
    models.naive = NaivePredictor::Load(naive_path);
    models.vision = PrototypeStabilityModel::Load(vision_path);
    if (std::filesystem::exists(turn_path)) models.turn = TurnDetector::Load(turn_path);
    return models;
  }
  const auto lines = ExperienceStage(ctx, dictionary, false);
  const Experience e = CollectExperience(ctx, lines);
  std::fprintf(stderr, "grasp: experience: %zu classifier samples, %zu transitions\n",
               e.samples.size(), e.transitions.size());
  if (e.samples.empty() || e.transitions.empty()) {
    throw InputError(
        "the experience stage produced no usable samples or transitions; "
        "raise training.experience_placements or the number of training objects");
  }
  TactileFeatureSet features = kDefaultFeatures;
  nlohmann::json report = HeldOutEvaluation(ctx, e, features);
  models.stability = PrototypeStabilityModel::Train(e.samples, StabilitySettings(ctx, features));
  const TactileLayout layout = ctx.assets.tactile_layout();
  models.predictor = TactilePredictor::Train(layout, e.transitions, PredictorSettingsOf(ctx));
  models.residual = ResidualPredictor::Train(layout, e.transitions, PredictorSettingsOf(ctx));
  models.naive = NaivePredictor::Train(layout, e.transitions, PredictorSettingsOf(ctx));
  if (e.vision_samples.empty()) {
    throw InputError(
        "the experience lines carry no shape context (written before the vision method, or no "
        "support plane was ever seen): delete " +
        (ctx.out_dir / "experience.jsonl").string() + " and its log to collect them again");
  }
  const std::vector<std::string> context = VisionEvaluation(ctx, e, report);
  models.vision = PrototypeStabilityModel::Train(
      KeepContext(e.vision_samples, layout.feature_dim(), context), VisionSettings(ctx, context));
  if (e.turns.empty() && NeedsTurnDetector(ctx)) {
    throw InputError(
        "the experience lines carry no test lifts (written before the test lift, or no grasp "
        "touched) and test.methods lists a test-lift row: delete " +
        (ctx.out_dir / "experience.jsonl").string() + " and its log to collect them again");
  }
  if (!e.turns.empty()) {
    TurnDetectorSettings turn_settings = TurnSettings(ctx);
    report["turn_detection"] = TurnEvaluation(ctx, e, turn_settings.inputs);
    models.turn = TurnDetector::Train(e.turns, turn_settings);
  }
  report["final_samples"] = e.samples.size();
  report["final_vision_samples"] = e.vision_samples.size();
  report["final_transitions"] = e.transitions.size();
  WriteFileAtomically(ctx.out_dir / "training_report.json", report.dump(2) + "\n");
  models.stability->Save(stability_path);
  models.predictor->Save(predictor_path);
  models.residual->Save(residual_path);
  models.naive->Save(naive_path);
  models.vision->Save(vision_path);
  if (models.turn) models.turn->Save(turn_path);
  return models;
}

}  // namespace grasp::cli
