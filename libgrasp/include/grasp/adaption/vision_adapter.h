#pragma once
/// @file
/// The `vision` method (issue 28; docs/vision.md): the paper's adaption loop (grasp_adapter.h,
/// eq. 4 and 5, the same stop rules) guided by the single view, as the paper's future work plans
/// ("integrate vision ... to help guide grasp adaptations in a more global way").
///
/// - Its estimate is p(stable | x, s): a classifier of the reading x and the grasp's shape context
///   s (perception/object_shape.h) at the hand pose the robot believes it has.
/// - Its actions are the paper's set A, then object-scale moves along y_H toward the view's
///   centroid (each fraction of the centroid's offset, e.g. all of it and half of it), then a
///   deeper approach along z_H (a pinch becomes an encompassing grasp). Each is executed like the
///   paper's: open, translate, close.
/// - Its prediction of an action carries the context exactly (the hand moves by p_H relative to
///   the view) beside the predicted reading: A's actions with the method's predictor g(x, alpha);
///   the view's moves with `far_predictor` (the naive one: the hand closes again on the same
///   object at another place, and no training transition says more about how that reads).
///
/// Eq. 4 averages the classifier over the predicted readings with the action's context; the
/// draws of decision n come from Rng(DeriveSeed(seed, "adaption", n)) and are shared by every
/// action (common random numbers), as in GraspAdapter.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/grasp_adapter.h"
#include "grasp/adaption/reading_predictor.h"
#include "grasp/common/random.h"
#include "grasp/perception/object_shape.h"
#include "grasp/stability/stability_estimator.h"

namespace grasp {

/// Settings of the vision method's actions (the loop's own: GraspAdapterSettings).
struct VisionActionSettings {
  /// Moves along y_H by these fractions of the view centroid's offset (toward it).
  std::vector<double> centroid_fractions = {1.0, 0.5};
  double min_move_m = 0.004;         ///< a centroid move shorter than this is left out [m]
  double max_move_m = 0.15;          ///< ... and one longer is cut to this [m]
  double deeper_approach_m = 0.025;  ///< the deeper approach along +z_H [m]; 0 = none

  /// Throws std::invalid_argument naming the field and value.
  void Validate() const;
};

/// p(stable | x, s) as a classifier of x alone, for one context s: what eq. 4 scores a predicted
/// reading with.
class ContextEstimator final : public StabilityEstimator {
 public:
  /// `classifier` takes [x; s] (WithContext); it must outlive this.
  ContextEstimator(const StabilityEstimator& classifier, Eigen::VectorXd s)
      : classifier_(classifier), s_(std::move(s)) {}
  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    return classifier_.ProbabilityStable(WithContext(x, s_));
  }
  int feature_dim() const override {
    return classifier_.feature_dim() - static_cast<int>(s_.size());
  }

 private:
  const StabilityEstimator& classifier_;
  Eigen::VectorXd s_;
};

/// What the hand holds after an action: the reading and the hand pose the robot believes.
struct VisionGrasp {
  TactileReading reading;
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
};

/// Executes an action on the world and returns the new grasp.
using ExecuteVisionAction = std::function<VisionGrasp(const Action&)>;

/// The vision method's loop. References its models, which must outlive it; const and thread-safe.
class VisionAdapter {
 public:
  /// `classifier` takes [x; the context features named by `context_names`] (a subset of
  /// ShapeContext::Names(), in any order; empty: x alone). Throws std::invalid_argument when a
  /// name is unknown, the classifier's size does not match, or the settings are bad.
  VisionAdapter(const ActionSet& actions, const ReadingPredictor& predictor,
                const ReadingPredictor& far_predictor, const StabilityEstimator& classifier,
                std::vector<std::string> context_names, ShapeContext view,
                const GraspAdapterSettings& loop, const VisionActionSettings& moves = {});

  /// The classifier's context at hand pose X_WH for `reading` (its grasp centre).
  Eigen::VectorXd Context(const TactileReading& reading, const Eigen::Isometry3d& X_WH) const;
  /// p(stable | x, s).
  double Estimate(const TactileReading& reading, const Eigen::Isometry3d& X_WH) const;
  /// The actions of a decision at `grasp`: A, then the view's moves (names like
  /// "centroid1.00:+42mm", "deeper+25mm"). The first actions().size() are A's.
  std::vector<Action> Candidates(const VisionGrasp& grasp) const;

  /// The loop from `initial` (stop rules as GraspAdapter::Run); `execute` is called once per
  /// executed action. Steps name the executed action; predicted_p holds every candidate's score.
  AdaptionResult Run(const VisionGrasp& initial, const ExecuteVisionAction& execute) const;
  /// The random baseline of this loop: the same stop rules 1-3 and candidates, each decision a
  /// uniformly random candidate from Rng(seed) (never stop 4; b1 is NaN, no scores).
  AdaptionResult RunRandom(const VisionGrasp& initial, const ExecuteVisionAction& execute,
                           std::uint64_t seed) const;

 private:
  const ActionSet& actions_;
  // The loop with eq. 5, or with random choices from `random` when it is not null.
  AdaptionResult Loop(const VisionGrasp& initial, const ExecuteVisionAction& execute,
                      Rng* random) const;

  const ReadingPredictor& predictor_;
  const ReadingPredictor& far_predictor_;
  const StabilityEstimator& classifier_;
  std::vector<int> context_index_;  // into ShapeContext::Features
  ShapeContext view_;
  GraspAdapterSettings loop_;
  VisionActionSettings moves_;
};

}  // namespace grasp
