#include "grasp/adaption/grasp_adapter.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"
#include "grasp/common/random.h"

namespace grasp {

void GraspAdapterSettings::Validate() const {
  const auto fail = [](const std::string& field, double value) {
    throw std::invalid_argument("GraspAdapterSettings." + field + " = " + std::to_string(value) +
                                " is out of range");
  };
  if (!(stable_threshold >= 0.0 && stable_threshold < 1.0))
    fail("stable_threshold", stable_threshold);
  if (num_samples < 0) fail("num_samples", num_samples);
  if (max_iterations < 0) fail("max_iterations", max_iterations);
  if (!(contact_threshold >= 0.0 && contact_threshold < 1.0)) {
    fail("contact_threshold", contact_threshold);
  }
}

std::string ToString(AdaptionStop stop) {
  switch (stop) {
    case AdaptionStop::kStable: return "stable";
    case AdaptionStop::kNoImprovingAction: return "no_improving_action";
    case AdaptionStop::kLostContact: return "lost_contact";
    case AdaptionStop::kIterationCap: return "iteration_cap";
  }
  GRASP_DEMAND(false, "unknown AdaptionStop");
}

AdaptionStop AdaptionStopFromString(const std::string& name) {
  for (const AdaptionStop s : {AdaptionStop::kStable, AdaptionStop::kNoImprovingAction,
                               AdaptionStop::kLostContact, AdaptionStop::kIterationCap}) {
    if (ToString(s) == name) return s;
  }
  throw InputError("unknown adaption stop reason '" + name + "'");
}

GraspAdapter::GraspAdapter(const ActionSet& actions, const ReadingPredictor& predictor,
                           const StabilityEstimator& classifier,
                           const GraspAdapterSettings& settings)
    : actions_(actions), predictor_(predictor), classifier_(classifier), settings_(settings) {
  settings_.Validate();
  if (actions_.size() == 0) throw std::invalid_argument("GraspAdapter: the action set is empty");
  if (classifier_.feature_dim() != predictor_.layout().feature_dim()) {
    throw std::invalid_argument("GraspAdapter: the classifier expects " +
                                std::to_string(classifier_.feature_dim()) +
                                " features, the predictor's layout has " +
                                std::to_string(predictor_.layout().feature_dim()));
  }
}

AdaptionDecision GraspAdapter::Decide(const TactileReading& current, Rng& rng) const {
  const int dim = predictor_.layout().feature_dim();
  const int m = settings_.num_samples;
  const Eigen::MatrixXd z = ReadingPrediction::StandardNormals(dim, m, rng);
  AdaptionDecision decision;
  decision.predicted_p.reserve(static_cast<std::size_t>(actions_.size()));
  for (const Action& action : actions_.actions()) {
    decision.predicted_p.push_back(
        predictor_.Predict(current, action).ExpectedStability(classifier_, z));
  }
  for (int k = 0; k < actions_.size(); ++k) {
    if (decision.best < 0 || decision.predicted_p[k] > decision.best_p) {
      decision.best = k;
      decision.best_p = decision.predicted_p[k];
    }
  }
  return decision;
}

ActionChoice GraspAdapter::ChooseBestPredicted(const TactileReading& current, double p,
                                               int n) const {
  Rng rng(DeriveSeed(settings_.seed, "adaption", static_cast<std::uint64_t>(n)));
  AdaptionDecision decision = Decide(current, rng);
  ActionChoice choice;
  if (decision.best_p > p) {
    choice.action_index = decision.best;
    choice.predicted_p = decision.best_p;
  }
  choice.predicted_p_all = std::move(decision.predicted_p);
  return choice;
}

AdaptionResult GraspAdapter::Run(const TactileReading& initial,
                                 const ExecuteAction& execute) const {
  return Run(initial, execute, [this](const TactileReading& current, double p, int n) {
    return ChooseBestPredicted(current, p, n);
  });
}

AdaptionResult GraspAdapter::Run(const TactileReading& initial, const ExecuteAction& execute,
                                 const ChooseAction& choose) const {
  AdaptionResult result;
  result.seed = settings_.seed;
  TactileReading reading = initial;
  CheckReadingLayout(reading, predictor_.layout(), "GraspAdapter::Run: initial reading");
  double p = classifier_.ProbabilityStable(reading.ToFeatureVector());
  result.initial_p = p;
  for (int n = 0;; ++n) {
    if (p > settings_.stable_threshold) {
      result.stop = AdaptionStop::kStable;
      break;
    }
    if (!reading.AnyPadInContact(settings_.contact_threshold)) {
      result.stop = AdaptionStop::kLostContact;
      break;
    }
    if (n >= settings_.max_iterations) {
      result.stop = AdaptionStop::kIterationCap;
      break;
    }
    ActionChoice choice = choose(reading, p, n);
    if (choice.action_index < 0) {
      result.stop = AdaptionStop::kNoImprovingAction;
      result.rejected_predicted_p = std::move(choice.predicted_p_all);
      break;
    }
    if (choice.action_index >= actions_.size()) {
      throw std::invalid_argument("GraspAdapter::Run: the chooser returned action " +
                                  std::to_string(choice.action_index) + " of " +
                                  std::to_string(actions_.size()));
    }
    const Action& action = actions_[choice.action_index];
    TactileReading next = execute(action);
    CheckReadingLayout(next, predictor_.layout(),
                       "GraspAdapter::Run: reading after '" + action.name + "'");
    const double p_next = classifier_.ProbabilityStable(next.ToFeatureVector());
    result.steps.push_back({p, choice.action_index, action, choice.predicted_p, p_next,
                            std::move(choice.predicted_p_all)});
    reading = std::move(next);
    p = p_next;
  }
  result.final_p = p;
  result.final_reading = std::move(reading);
  return result;
}

void to_json(nlohmann::json& j, const AdaptionStep& s) {
  j = {{"a", s.a},   {"action_index", s.action_index}, {"action", s.action}, {"b1", s.b1},
       {"b2", s.b2}, {"predicted_p", s.predicted_p}};
}

void from_json(const nlohmann::json& j, AdaptionStep& s) {
  try {
    s.a = j.at("a").get<double>();
    s.action_index = j.at("action_index").get<int>();
    s.action = j.at("action").get<Action>();
    s.b1 = j.at("b1").get<double>();
    s.b2 = j.at("b2").get<double>();
    s.predicted_p = j.at("predicted_p").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("adaption step: ") + e.what());
  }
}

void to_json(nlohmann::json& j, const AdaptionResult& r) {
  j = {{"seed", r.seed},
       {"initial_p", r.initial_p},
       {"final_p", r.final_p},
       {"stop", ToString(r.stop)},
       {"num_iterations", r.num_iterations()},
       {"steps", r.steps},
       {"rejected_predicted_p", r.rejected_predicted_p},
       {"final_reading", r.final_reading}};
}

void from_json(const nlohmann::json& j, AdaptionResult& r) {
  try {
    r.seed = j.at("seed").get<std::uint64_t>();
    r.initial_p = j.at("initial_p").get<double>();
    r.final_p = j.at("final_p").get<double>();
    r.stop = AdaptionStopFromString(j.at("stop").get<std::string>());
    r.steps = j.at("steps").get<std::vector<AdaptionStep>>();
    r.rejected_predicted_p = j.at("rejected_predicted_p").get<std::vector<double>>();
    r.final_reading = j.at("final_reading").get<TactileReading>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("adaption result: ") + e.what());
  }
}

void to_json(nlohmann::json& j, const GraspAdapterSettings& s) {
  j = {{"stable_threshold", s.stable_threshold},
       {"num_samples", s.num_samples},
       {"max_iterations", s.max_iterations},
       {"contact_threshold", s.contact_threshold},
       {"seed", s.seed}};
}

}  // namespace grasp
