#include "grasp/planner/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "grasp/common/error.h"
#include "grasp/planner/shape_matching.h"

namespace grasp {
namespace {

void RequirePlannerSetting(bool ok, const char* field, double value) {
  RequireSetting(ok, "GraspPlannerSettings", field, value);
}

// A small random rigid motion about the part frame's origin.
Eigen::Isometry3d Perturbation(double sigma_t, double sigma_r, Rng& rng) {
  Eigen::Vector3d t;
  Eigen::Vector3d w;
  for (int a = 0; a < 3; ++a) t[a] = rng.Normal(0.0, sigma_t);
  for (int a = 0; a < 3; ++a) w[a] = rng.Normal(0.0, sigma_r);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double angle = w.norm();
  if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  X.translation() = t;
  return X;
}

}  // namespace

std::string_view ToString(GraspPlanStatus status) {
  switch (status) {
    case GraspPlanStatus::kOk: return "ok";
    case GraspPlanStatus::kEmptyCloud: return "empty_cloud";
    case GraspPlanStatus::kNoCandidate: return "no_candidate";
  }
  return "unknown";
}

void GraspPlannerSettings::Validate() const {
  perception.Validate();
  candidates.Validate();
  RequirePlannerSetting(min_object_points >= 1, "min_object_points", min_object_points);
  RequirePlannerSetting(min_image_points >= 0, "min_image_points", min_image_points);
  RequirePlannerSetting(match_radius_m > 0, "match_radius_m", match_radius_m);
  RequirePlannerSetting(empty_weight >= 0, "empty_weight", empty_weight);
  RequirePlannerSetting(collision_weight >= 0, "collision_weight", collision_weight);
  RequirePlannerSetting(table_clearance_m >= 0, "table_clearance_m", table_clearance_m);
  RequirePlannerSetting(num_refined >= 0, "num_refined", num_refined);
  RequirePlannerSetting(icp_iterations >= 0, "icp_iterations", icp_iterations);
  RequirePlannerSetting(icp_max_distance_m > 0, "icp_max_distance_m", icp_max_distance_m);
  RequirePlannerSetting(num_perturbations >= 0, "num_perturbations", num_perturbations);
  RequirePlannerSetting(perturbation_translation_m >= 0, "perturbation_translation_m",
                        perturbation_translation_m);
  RequirePlannerSetting(perturbation_rotation_rad >= 0, "perturbation_rotation_rad",
                        perturbation_rotation_rad);
  RequirePlannerSetting(std::isfinite(min_score), "min_score", min_score);
}

GraspPlanner::GraspPlanner(PrototypeDictionary dictionary, GraspPlannerSettings settings)
    : dictionary_(std::move(dictionary)),
      settings_(std::move(settings)),
      generator_(dictionary_.hand(), settings_.candidates) {
  settings_.Validate();
}

double GraspPlanner::Score(const PerceivedScene& scene, const PointGrid& objects, int prototype_id,
                           const Eigen::Isometry3d& X_WP) const {
  const Prototype& prototype = dictionary_.prototype(prototype_id);
  const Eigen::Isometry3d X_WA = X_WP * prototype.X_PA;
  const double opening = prototype.preshape_opening_m;
  if (scene.table &&
      generator_.MinHeightAboveTable(X_WA, opening, *scene.table) < settings_.table_clearance_m) {
    return -std::numeric_limits<double>::infinity();
  }
  int explained = 0;
  int empty = 0;
  for (const auto& q_P : prototype.shape_P) {
    const Eigen::Vector3d p_W = X_WP * q_P;
    if (objects.AnyWithin(p_W, settings_.match_radius_m)) {
      ++explained;
    } else if (scene.free_space.IsSeenEmpty(p_W)) {
      ++empty;
    }
  }
  const int collisions = generator_.CountCollisions(scene.objects_W, X_WA, opening);
  return (explained - settings_.empty_weight * empty) /
             static_cast<double>(prototype.shape_P.size()) -
         settings_.collision_weight * collisions;
}

GraspPlanner::Fit GraspPlanner::FitPrototype(const PerceivedScene& scene, const PointGrid& objects,
                                             int prototype_id,
                                             const std::vector<CandidateGrasp>& candidates,
                                             Rng& rng) const {
  const Prototype& prototype = dictionary_.prototype(prototype_id);
  const Eigen::Isometry3d X_AP = prototype.X_PA.inverse();
  // 1. Every candidate hand pose, taken as this prototype's grasp.
  std::vector<Fit> initial;
  initial.reserve(candidates.size());
  for (const CandidateGrasp& c : candidates) {
    const Eigen::Isometry3d X_WP = c.X_WA * X_AP;
    initial.push_back(Fit{Score(scene, objects, prototype_id, X_WP), X_WP});
  }
  std::vector<int> order(initial.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return initial[a].score > initial[b].score; });
  Fit best{-std::numeric_limits<double>::infinity(), Eigen::Isometry3d::Identity()};
  if (!order.empty()) best = initial[order[0]];
  // 2. ICP of the shape onto the cloud from the best few.
  const PointGrid icp_grid(scene.objects_W.points_W, settings_.icp_max_distance_m);
  const int refined = std::min<int>(settings_.num_refined, static_cast<int>(order.size()));
  for (int r = 0; r < refined; ++r) {
    const Fit& start = initial[order[r]];
    if (!std::isfinite(start.score)) break;
    const Eigen::Isometry3d X = AlignIcp(prototype.shape_P, icp_grid, start.X_WP,
                                         settings_.icp_iterations, settings_.icp_max_distance_m);
    const double s = Score(scene, objects, prototype_id, X);
    if (s > best.score) best = Fit{s, X};
  }
  // 3. Seeded local search around the best.
  if (!std::isfinite(best.score)) return best;
  for (int k = 0; k < settings_.num_perturbations; ++k) {
    const Eigen::Isometry3d X = best.X_WP * Perturbation(settings_.perturbation_translation_m,
                                                         settings_.perturbation_rotation_rad, rng);
    const double s = Score(scene, objects, prototype_id, X);
    if (s > best.score) best = Fit{s, X};
  }
  return best;
}

GraspPlan GraspPlanner::Plan(const DepthImage& image, Rng& rng) const {
  const PerceivedScene scene = PerceiveScene(image, settings_.perception, rng);
  return PlanInScene(scene, rng);
}

GraspPlan GraspPlanner::PlanInScene(const PerceivedScene& scene, Rng& rng) const {
  GraspPlan plan;
  plan.num_object_points = static_cast<int>(scene.objects_W.size());
  if (static_cast<int>(scene.cloud_W.size()) < settings_.min_image_points) {
    plan.status = GraspPlanStatus::kEmptyCloud;
    return plan;
  }
  if (plan.num_object_points < settings_.min_object_points) return plan;  // kNoCandidate
  const std::vector<CandidateGrasp> candidates =
      generator_.Generate(scene.objects_W, scene.camera_position_W(), scene.table, rng);
  plan.num_candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) return plan;
  const PointGrid objects(scene.objects_W.points_W, settings_.match_radius_m);
  Fit best{-std::numeric_limits<double>::infinity(), Eigen::Isometry3d::Identity()};
  int best_id = -1;
  for (int id = 0; id < dictionary_.size(); ++id) {
    const Fit fit = FitPrototype(scene, objects, id, candidates, rng);
    if (fit.score > best.score) {
      best = fit;
      best_id = id;
    }
  }
  plan.score = std::isfinite(best.score) ? best.score : 0.0;
  if (best_id < 0 || best.score < settings_.min_score) return plan;
  const Prototype& prototype = dictionary_.prototype(best_id);
  plan.status = GraspPlanStatus::kOk;
  plan.prototype_id = best_id;
  plan.X_WA = best.X_WP * prototype.X_PA;
  plan.preshape_opening_m = prototype.preshape_opening_m;
  plan.grasp_type = prototype.grasp_type;
  plan.max_wrist_travel_m =
      generator_.WristTravel(scene.objects_W, plan.X_WA, prototype.preshape_opening_m);
  return plan;
}

}  // namespace grasp
