#pragma once
/// @file
/// The grasp adaption loop of the paper's section III-C (eq. 4 and 5).
///
/// For every action alpha in A the predictor gives f(x_{n+1}) = g(x_n, alpha); m samples x_i are
/// drawn and scored by the prototype's classifier: p(stable | x_n, alpha) = 1/m sum_i p(x_i)
/// (eq. 4). The best action (eq. 5) is executed only if its score beats the current estimate
/// p(stable | x_n). The loop stops, checked in this order before each decision, when
///   1. p(stable | x_n) > stable_threshold                        (kStable),
///   2. no pad has a taxel above contact_threshold (the grasp lost the object; one pad in
///      contact can still be corrected)                          (kLostContact),
///   3. max_iterations actions have been executed                 (kIterationCap),
///   4. the action chooser executes none: with eq. 5, no action's score beats the current
///      estimate                                                  (kNoImprovingAction).
/// All actions of one decision share the same standard normal draws (common random numbers), so
/// their scores differ by the actions, not by sampling luck; the draws of decision n come from
/// Rng(DeriveSeed(seed, "adaption", n)), so the same seed gives the same decisions.
///
/// The stop rules exist once, here: a baseline that chooses its actions otherwise (e.g.
/// RandomActionChooser) passes its own ChooseAction to Run and keeps rules 1-3.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/reading_predictor.h"
#include "grasp/stability/stability_estimator.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp {

/// Settings of the adaption loop.
struct GraspAdapterSettings {
  double stable_threshold = 0.5;  ///< stop when p(stable | x_n) > this (paper: 0.5)
  /// m, samples per action (eq. 4); 0 scores the predicted mean reading instead of averaging
  /// over draws (docs/prediction.md: the draws' independent per-cell noise takes them away
  /// from every training reading, where the RBF classifier falls back to its bias).
  int num_samples = 100;
  int max_iterations = 5;           ///< cap on executed actions
  double contact_threshold = 0.02;  ///< a pad is in contact if a taxel exceeds this [0, 1]
  std::uint64_t seed = 0;           ///< base seed of the samples (logged in the result)

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// Why the loop stopped.
enum class AdaptionStop { kStable, kNoImprovingAction, kLostContact, kIterationCap };
/// "stable", "no_improving_action", "lost_contact", "iteration_cap".
std::string ToString(AdaptionStop stop);
/// Inverse of ToString; throws InputError on an unknown name.
AdaptionStop AdaptionStopFromString(const std::string& name);

/// One decision of eq. 5: every action's score and the best one.
struct AdaptionDecision {
  std::vector<double> predicted_p;  ///< eq. 4 for every action, in ActionSet order
  int best = -1;                    ///< argmax of predicted_p (first on ties)
  double best_p = 0.0;              ///< predicted_p[best]
};

/// One executed action: the paper's Fig. 6 quantities.
struct AdaptionStep {
  double a = 0.0;                   ///< p(stable | x_n), the estimate before the action
  int action_index = -1;            ///< index in the ActionSet
  Action action;                    ///< the chosen action
  double b1 = 0.0;                  ///< its predicted p(stable | x_n, alpha) (eq. 4)
  double b2 = 0.0;                  ///< p(stable | x_{n+1}) on the reading after executing it
  std::vector<double> predicted_p;  ///< every action's eq. 4 score
};

/// The record of one adaption run.
struct AdaptionResult {
  std::uint64_t seed = 0;
  double initial_p = 0.0;           ///< p(stable | x_0)
  double final_p = 0.0;             ///< p(stable) of the final reading
  std::vector<AdaptionStep> steps;  ///< executed actions, in order
  AdaptionStop stop = AdaptionStop::kStable;
  /// Scores of the last decision that was not executed (kNoImprovingAction), else empty.
  std::vector<double> rejected_predicted_p;
  TactileReading final_reading;  ///< x_n at the stop

  int num_iterations() const { return static_cast<int>(steps.size()); }
};

void to_json(nlohmann::json& j, const AdaptionStep& step);
void to_json(nlohmann::json& j, const AdaptionResult& result);
/// Throws InputError on a malformed record.
void from_json(const nlohmann::json& j, AdaptionStep& step);
void from_json(const nlohmann::json& j, AdaptionResult& result);
void to_json(nlohmann::json& j, const GraspAdapterSettings& settings);

/// What an action chooser decided at one step of the loop.
struct ActionChoice {
  int action_index = -1;  ///< the action to execute (index in the ActionSet); -1: none (stop 4)
  /// The chooser's prediction of p(stable) after the action (b1, eq. 4); NaN when it makes none.
  double predicted_p = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> predicted_p_all;  ///< every action's score (eq. 4), empty when none
};

/// Chooses the action of decision `n` (0, 1, ...) from the current reading x_n and its estimate
/// p = p(stable | x_n). GraspAdapter::Run calls it only when stop rules 1-3 let the loop go on.
using ChooseAction = std::function<ActionChoice(const TactileReading& current, double p, int n)>;

/// Executes an action on the world (open to the preshape, translate by p_H, close) and returns
/// the reading of the new grasp.
using ExecuteAction = std::function<TactileReading(const Action&)>;

/// The adapter: references an action set, a predictor and the prototype's classifier, which
/// must outlive it. Const and thread-safe (each Run has its own generators).
class GraspAdapter {
 public:
  /// Throws std::invalid_argument if the settings are bad, the action set is empty or the
  /// classifier's feature_dim() differs from the predictor's layout.
  GraspAdapter(const ActionSet& actions, const ReadingPredictor& predictor,
               const StabilityEstimator& classifier, const GraspAdapterSettings& settings = {});

  /// Eq. 4 for every action from `current`, with draws from `rng`.
  /// Throws std::invalid_argument if `current` does not have the predictor's layout.
  AdaptionDecision Decide(const TactileReading& current, Rng& rng) const;

  /// Eq. 5 at decision `n`: the action of the best eq. 4 score (draws from
  /// Rng(DeriveSeed(seed, "adaption", n))) if that score beats `p`, else none.
  ActionChoice ChooseBestPredicted(const TactileReading& current, double p, int n) const;

  /// The loop from `initial` with eq. 5 (ChooseBestPredicted); `execute` is called once per
  /// executed action. Throws std::invalid_argument if a reading does not have the predictor's
  /// layout.
  AdaptionResult Run(const TactileReading& initial, const ExecuteAction& execute) const;
  /// The same loop and stop rules with another action chooser (a baseline): stop 4 when `choose`
  /// returns no action. Throws std::invalid_argument as above, or if `choose` returns an index
  /// outside the action set.
  AdaptionResult Run(const TactileReading& initial, const ExecuteAction& execute,
                     const ChooseAction& choose) const;

  const GraspAdapterSettings& settings() const { return settings_; }

 private:
  const ActionSet& actions_;
  const ReadingPredictor& predictor_;
  const StabilityEstimator& classifier_;
  GraspAdapterSettings settings_;
};

}  // namespace grasp
