// The vision method's adaption loop (adaption/vision_adapter.h).
#include "grasp/adaption/vision_adapter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "grasp/common/random.h"

namespace grasp {

void VisionActionSettings::Validate() const {
  const auto fail = [](const std::string& field, double value) {
    throw std::invalid_argument("VisionActionSettings." + field + " = " + std::to_string(value) +
                                " is out of range");
  };
  for (double f : centroid_fractions) {
    if (!(f > 0.0 && f <= 1.0)) fail("centroid_fractions", f);
  }
  if (!(min_move_m >= 0.0)) fail("min_move_m", min_move_m);
  if (!(max_move_m > min_move_m)) fail("max_move_m", max_move_m);
  if (!(deeper_approach_m >= 0.0 && deeper_approach_m <= max_move_m))
    fail("deeper_approach_m", deeper_approach_m);
}

VisionAdapter::VisionAdapter(const ActionSet& actions, const ReadingPredictor& predictor,
                             const ReadingPredictor& far_predictor,
                             const StabilityEstimator& classifier,
                             std::vector<std::string> context_names, ShapeContext view,
                             const GraspAdapterSettings& loop, const VisionActionSettings& moves)
    : actions_(actions),
      predictor_(predictor),
      far_predictor_(far_predictor),
      classifier_(classifier),
      view_(std::move(view)),
      loop_(loop),
      moves_(moves) {
  loop_.Validate();
  moves_.Validate();
  const std::vector<std::string> names = ShapeContext::Names();
  for (const std::string& n : context_names) {
    const auto it = std::find(names.begin(), names.end(), n);
    if (it == names.end())
      throw std::invalid_argument("VisionAdapter: unknown shape context feature '" + n + "'");
    context_index_.push_back(static_cast<int>(it - names.begin()));
  }
  const int reading_dim = predictor_.layout().feature_dim();
  if (classifier_.feature_dim() != reading_dim + static_cast<int>(context_index_.size())) {
    throw std::invalid_argument("VisionAdapter: the classifier expects " +
                                std::to_string(classifier_.feature_dim()) +
                                " features, the reading " + "has " + std::to_string(reading_dim) +
                                " and the context " + std::to_string(context_index_.size()));
  }
  if (far_predictor_.layout().feature_dim() != reading_dim)
    throw std::invalid_argument("VisionAdapter: the predictors' layouts differ");
}

Eigen::VectorXd VisionAdapter::Context(const TactileReading& reading,
                                       const Eigen::Isometry3d& X_WH) const {
  const Eigen::VectorXd all = view_.Features(X_WH, GraspCentre_H(reading));
  Eigen::VectorXd s(static_cast<Eigen::Index>(context_index_.size()));
  for (std::size_t i = 0; i < context_index_.size(); ++i)
    s[static_cast<Eigen::Index>(i)] = all[context_index_[i]];
  return s;
}

double VisionAdapter::Estimate(const TactileReading& reading, const Eigen::Isometry3d& X_WH) const {
  return classifier_.ProbabilityStable(
      WithContext(reading.ToFeatureVector(), Context(reading, X_WH)));
}

std::vector<Action> VisionAdapter::Candidates(const VisionGrasp& grasp) const {
  std::vector<Action> candidates = actions_.actions();
  const double dy = view_.SignedOffsetY(grasp.X_WH, GraspCentre_H(grasp.reading));
  char name[64];
  for (double f : moves_.centroid_fractions) {
    double move = f * dy;
    if (std::abs(move) < moves_.min_move_m) continue;
    move = std::clamp(move, -moves_.max_move_m, moves_.max_move_m);
    std::snprintf(name, sizeof(name), "centroid%.2f:%+.0fmm", f, move * 1e3);
    candidates.push_back({name, Eigen::Vector3d(0.0, move, 0.0)});
  }
  if (moves_.deeper_approach_m > 0.0) {
    std::snprintf(name, sizeof(name), "deeper%+.0fmm", moves_.deeper_approach_m * 1e3);
    candidates.push_back({name, Eigen::Vector3d(0.0, 0.0, moves_.deeper_approach_m)});
  }
  return candidates;
}

AdaptionResult VisionAdapter::Run(const VisionGrasp& initial,
                                  const ExecuteVisionAction& execute) const {
  return Loop(initial, execute, nullptr);
}

AdaptionResult VisionAdapter::RunRandom(const VisionGrasp& initial,
                                        const ExecuteVisionAction& execute,
                                        std::uint64_t seed) const {
  Rng random(seed);
  return Loop(initial, execute, &random);
}

AdaptionResult VisionAdapter::Loop(const VisionGrasp& initial, const ExecuteVisionAction& execute,
                                   Rng* random) const {
  AdaptionResult result;
  result.seed = loop_.seed;
  VisionGrasp grasp = initial;
  CheckReadingLayout(grasp.reading, predictor_.layout(), "VisionAdapter::Run: initial reading");
  double p = Estimate(grasp.reading, grasp.X_WH);
  result.initial_p = p;
  const int dim = predictor_.layout().feature_dim();
  for (int n = 0;; ++n) {
    if (p > loop_.stable_threshold) {
      result.stop = AdaptionStop::kStable;
      break;
    }
    if (!grasp.reading.AnyPadInContact(loop_.contact_threshold)) {
      result.stop = AdaptionStop::kLostContact;
      break;
    }
    if (n >= loop_.max_iterations) {
      result.stop = AdaptionStop::kIterationCap;
      break;
    }
    const std::vector<Action> candidates = Candidates(grasp);
    if (random != nullptr) {
      const auto k = static_cast<int>(random->UniformInt(candidates.size()));
      const Action& action = candidates[static_cast<std::size_t>(k)];
      VisionGrasp next = execute(action);
      const double p_next = Estimate(next.reading, next.X_WH);
      result.steps.push_back({p, k, action, std::numeric_limits<double>::quiet_NaN(), p_next, {}});
      grasp = std::move(next);
      p = p_next;
      continue;
    }
    // Eq. 4 for every candidate with its exact context, eq. 5 on the best.
    Rng rng(DeriveSeed(loop_.seed, "adaption", static_cast<std::uint64_t>(n)));
    const Eigen::MatrixXd z = ReadingPrediction::StandardNormals(dim, loop_.num_samples, rng);
    std::vector<double> scores;
    int best = -1;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const Action& a = candidates[k];
      const ReadingPredictor& g =
          static_cast<int>(k) < actions_.size() ? predictor_ : far_predictor_;
      Eigen::Isometry3d moved = grasp.X_WH;
      moved.translate(a.p_H);
      const ContextEstimator scored(classifier_, Context(grasp.reading, moved));
      scores.push_back(g.Predict(grasp.reading, a).ExpectedStability(scored, z));
      if (best < 0 || scores.back() > scores[static_cast<std::size_t>(best)])
        best = static_cast<int>(k);
    }
    if (!(scores[static_cast<std::size_t>(best)] > p)) {
      result.stop = AdaptionStop::kNoImprovingAction;
      result.rejected_predicted_p = std::move(scores);
      break;
    }
    const Action& action = candidates[static_cast<std::size_t>(best)];
    VisionGrasp next = execute(action);
    CheckReadingLayout(next.reading, predictor_.layout(),
                       "VisionAdapter::Run: reading after '" + action.name + "'");
    const double p_next = Estimate(next.reading, next.X_WH);
    const double b1 = scores[static_cast<std::size_t>(best)];
    result.steps.push_back({p, best, action, b1, p_next, std::move(scores)});
    grasp = std::move(next);
    p = p_next;
  }
  result.final_p = p;
  result.final_reading = std::move(grasp.reading);
  return result;
}

}  // namespace grasp
