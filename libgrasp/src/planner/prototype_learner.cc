#include "grasp/planner/prototype_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "grasp/common/error.h"
#include "grasp/common/parallel_for.h"
#include "grasp/planner/shape_matching.h"

namespace grasp {
namespace {

void RequireLearnerSetting(bool ok, const char* field, double value) {
  RequireSetting(ok, "PrototypeLearnerSettings", field, value);
}

std::vector<Eigen::Vector3d> Downsample(const std::vector<Eigen::Vector3d>& points, double voxel) {
  PointCloud cloud;
  for (const auto& p : points) cloud.Append(p, Eigen::Vector3d::UnitZ());
  return VoxelDownsample(cloud, voxel).points_W;
}

Eigen::Vector3d Centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : points) c += p;
  return c / static_cast<double>(points.size());
}

using DistanceMatrix = std::vector<std::vector<double>>;

// k-means++ style start: first medoid uniform, then each next with probability ~ d^2.
std::vector<int> SeedMedoids(const DistanceMatrix& D, int k, Rng& rng) {
  const int n = static_cast<int>(D.size());
  std::vector<int> medoids{static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(n)))};
  std::vector<double> nearest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  while (static_cast<int>(medoids.size()) < k) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      nearest[i] = std::min(nearest[i], D[i][medoids.back()]);
      total += nearest[i] * nearest[i];
    }
    int pick = -1;
    if (total > 0) {
      double u = rng.Uniform() * total;
      for (int i = 0; i < n && pick < 0; ++i) {
        u -= nearest[i] * nearest[i];
        if (u < 0 && nearest[i] > 0) pick = i;
      }
    }
    // Duplicates only (or rounding at the end): the lowest-index example not yet chosen.
    for (int i = 0; i < n && pick < 0; ++i) {
      if (std::find(medoids.begin(), medoids.end(), i) == medoids.end()) pick = i;
    }
    medoids.push_back(pick);
  }
  return medoids;
}

// Alternating k-medoids from `medoids`; returns the cost and fills `assign` (cluster index).
double RunKMedoids(const DistanceMatrix& D, std::vector<int>& medoids, std::vector<int>& assign,
                   int max_iterations) {
  const int n = static_cast<int>(D.size());
  const int k = static_cast<int>(medoids.size());
  assign.assign(static_cast<std::size_t>(n), 0);
  double cost = 0.0;
  for (int it = 0; it < max_iterations; ++it) {
    cost = 0.0;
    for (int i = 0; i < n; ++i) {
      assign[i] = 0;
      for (int c = 1; c < k; ++c) {
        if (D[i][medoids[c]] < D[i][medoids[assign[i]]]) assign[i] = c;
      }
      // A medoid always belongs to its own cluster (matters for duplicate examples).
      for (int c = 0; c < k; ++c) {
        if (medoids[c] == i) assign[i] = c;
      }
      cost += D[i][medoids[assign[i]]];
    }
    // The medoid of each cluster: the member with the least sum of distances to the members.
    // Summing over the members only, in index order, gives the same doubles as summing over all
    // examples with 0 for the others (x + 0.0 == x), in 1/k of the time.
    std::vector<std::vector<int>> members(static_cast<std::size_t>(k));
    for (int i = 0; i < n; ++i) members[static_cast<std::size_t>(assign[i])].push_back(i);
    bool changed = false;
    for (int c = 0; c < k; ++c) {
      int best = medoids[c];
      double best_sum = std::numeric_limits<double>::infinity();
      for (const int m : members[static_cast<std::size_t>(c)]) {
        double sum = 0.0;
        for (const int i : members[static_cast<std::size_t>(c)]) sum += D[i][m];
        if (sum < best_sum) {
          best_sum = sum;
          best = m;
        }
      }
      changed |= best != medoids[c];
      medoids[c] = best;
    }
    if (!changed) break;
  }
  return cost;
}

}  // namespace

void PrototypeLearnerSettings::Validate() const {
  RequireLearnerSetting(shape_margin_x_m >= 0, "shape_margin_x_m", shape_margin_x_m);
  RequireLearnerSetting(shape_half_width_y_m > 0, "shape_half_width_y_m", shape_half_width_y_m);
  RequireLearnerSetting(shape_margin_z_m >= 0, "shape_margin_z_m", shape_margin_z_m);
  RequireLearnerSetting(shape_voxel_m > 0, "shape_voxel_m", shape_voxel_m);
  RequireLearnerSetting(min_shape_points >= 3, "min_shape_points", min_shape_points);
  RequireLearnerSetting(chamfer_cap_m > 0, "chamfer_cap_m", chamfer_cap_m);
  RequireLearnerSetting(grasp_weight >= 0, "grasp_weight", grasp_weight);
  RequireLearnerSetting(type_distance_m >= 0, "type_distance_m", type_distance_m);
  RequireLearnerSetting(restarts >= 1, "restarts", restarts);
  RequireLearnerSetting(max_iterations >= 1, "max_iterations", max_iterations);
  RequireLearnerSetting(merge_icp_iterations >= 0, "merge_icp_iterations", merge_icp_iterations);
  RequireLearnerSetting(merge_icp_max_distance_m > 0, "merge_icp_max_distance_m",
                        merge_icp_max_distance_m);
  RequireLearnerSetting(num_threads >= 0, "num_threads", num_threads);
}

PrototypeLearner::PrototypeLearner(HandGeometry hand, PrototypeLearnerSettings settings)
    : hand_(hand), settings_(settings) {
  hand_.Validate();
  settings_.Validate();
}

bool PrototypeLearner::AddExample(const PointCloud& objects_W, const Eigen::Isometry3d& X_WA,
                                  double opening_m, GraspType type) {
  objects_W.Validate();
  if (!(opening_m > 0) || opening_m > hand_.max_opening_m) {
    std::ostringstream msg;
    msg << "PrototypeLearner::AddExample: opening_m = " << opening_m << " is outside (0, "
        << hand_.max_opening_m << "]";
    throw std::invalid_argument(msg.str());
  }
  const Eigen::Matrix3d R = X_WA.linear();
  if (!X_WA.matrix().allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6) {
    throw std::invalid_argument("PrototypeLearner::AddExample: X_WA is not a rigid transform");
  }
  const Eigen::Isometry3d X_AW = X_WA.inverse();
  const double half_x = opening_m / 2 + hand_.finger_thickness_m + settings_.shape_margin_x_m;
  std::vector<Eigen::Vector3d> local_A;
  for (const auto& p_W : objects_W.points_W) {
    const Eigen::Vector3d p_A = X_AW * p_W;
    if (std::abs(p_A.x()) <= half_x && std::abs(p_A.y()) <= settings_.shape_half_width_y_m &&
        p_A.z() >= -settings_.shape_margin_z_m &&
        p_A.z() <= hand_.finger_reach_m + settings_.shape_margin_z_m) {
      local_A.push_back(p_A);
    }
  }
  if (static_cast<int>(local_A.size()) < settings_.min_shape_points) return false;
  local_A = Downsample(local_A, settings_.shape_voxel_m);
  const Eigen::Vector3d c_A = Centroid(local_A);
  PrototypeExample example;
  for (const auto& p_A : local_A) example.shape_P.push_back(p_A - c_A);
  example.X_PA = Eigen::Translation3d(-c_A) * Eigen::Isometry3d::Identity();
  example.opening_m = opening_m;
  example.type = type;
  // Cells of a third of the cap: a near match is found after a few cells, and a point without
  // one scans a ball of the cap instead of up to 27 cells of it.
  grids_.emplace_back(example.shape_P, settings_.chamfer_cap_m / 3.0);
  examples_.push_back(std::move(example));
  return true;
}

double PrototypeLearner::ExampleDistance(int i, int j) const {
  const auto& a = examples_.at(static_cast<std::size_t>(i));
  const auto& b = examples_.at(static_cast<std::size_t>(j));
  const double cap = settings_.chamfer_cap_m;
  const double shape =
      0.5 * (MeanCappedDistance(a.shape_P, grids_[static_cast<std::size_t>(j)], cap) +
             MeanCappedDistance(b.shape_P, grids_[static_cast<std::size_t>(i)], cap));
  const double grasp =
      (a.X_PA.translation() - b.X_PA.translation()).norm() + std::abs(a.opening_m - b.opening_m);
  return shape + settings_.grasp_weight * grasp +
         (a.type != b.type ? settings_.type_distance_m : 0);
}

Prototype PrototypeLearner::MergeCluster(int medoid, const std::vector<int>& members,
                                         int id) const {
  const PrototypeExample& m = examples_[static_cast<std::size_t>(medoid)];
  const PointGrid medoid_grid(m.shape_P, settings_.merge_icp_max_distance_m);
  std::vector<Eigen::Vector3d> merged = m.shape_P;
  for (const int i : members) {
    if (i == medoid) continue;
    const auto& shape = examples_[static_cast<std::size_t>(i)].shape_P;
    const Eigen::Isometry3d X =
        AlignIcp(shape, medoid_grid, Eigen::Isometry3d::Identity(), settings_.merge_icp_iterations,
                 settings_.merge_icp_max_distance_m);
    for (const auto& p : shape) merged.push_back(X * p);
  }
  merged = Downsample(merged, settings_.shape_voxel_m);
  const Eigen::Vector3d c = Centroid(merged);
  Prototype prototype;
  prototype.id = id;
  for (const auto& p : merged) prototype.shape_P.push_back(p - c);
  prototype.X_PA = Eigen::Translation3d(-c) * m.X_PA;
  prototype.preshape_opening_m = m.opening_m;
  prototype.grasp_type = m.type;
  prototype.num_members = static_cast<int>(members.size());
  return prototype;
}

LearnedPrototypes PrototypeLearner::Learn(int num_prototypes, Rng& rng) const {
  const int n = num_examples();
  if (num_prototypes < 1 || num_prototypes > n) {
    throw std::invalid_argument(
        "PrototypeLearner::Learn: num_prototypes = " + std::to_string(num_prototypes) +
        " must be in [1, " + std::to_string(n) + "] (the number of examples)");
  }
  // Every entry is independent: rows in parallel (row i holds j > i), then mirrored.
  const int threads = settings_.num_threads;
  DistanceMatrix D(static_cast<std::size_t>(n),
                   std::vector<double>(static_cast<std::size_t>(n), 0.0));
  ParallelFor(n, threads, [&](int i) {
    for (int j = i + 1; j < n; ++j) D[i][j] = ExampleDistance(i, j);
  });
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) D[j][i] = D[i][j];
  }
  // The starts draw from `rng` in restart order; the runs are independent, and the first run of
  // least cost wins as in a serial loop.
  const int restarts = settings_.restarts;
  std::vector<std::vector<int>> medoids(static_cast<std::size_t>(restarts));
  for (auto& m : medoids) m = SeedMedoids(D, num_prototypes, rng);
  std::vector<std::vector<int>> assign(static_cast<std::size_t>(restarts));
  std::vector<double> cost(static_cast<std::size_t>(restarts));
  ParallelFor(restarts, threads, [&](int r) {
    const auto s = static_cast<std::size_t>(r);
    cost[s] = RunKMedoids(D, medoids[s], assign[s], settings_.max_iterations);
  });
  std::size_t best = 0;
  for (std::size_t r = 1; r < cost.size(); ++r) {
    if (cost[r] < cost[best]) best = r;
  }
  const std::vector<int>& best_medoids = medoids[best];
  const std::vector<int>& best_assign = assign[best];
  const double best_cost = cost[best];
  // Prototype ids in the order of their medoids' example index.
  std::vector<int> order(static_cast<std::size_t>(num_prototypes));
  for (int c = 0; c < num_prototypes; ++c) order[c] = c;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return best_medoids[a] < best_medoids[b]; });
  std::vector<int> id_of_cluster(static_cast<std::size_t>(num_prototypes));
  for (int id = 0; id < num_prototypes; ++id) id_of_cluster[order[id]] = id;
  std::vector<Prototype> prototypes(static_cast<std::size_t>(num_prototypes));
  ParallelFor(num_prototypes, threads, [&](int id) {
    std::vector<int> members;
    for (int i = 0; i < n; ++i)
      if (best_assign[i] == order[id]) members.push_back(i);
    prototypes[static_cast<std::size_t>(id)] = MergeCluster(best_medoids[order[id]], members, id);
  });
  std::vector<int> example_prototype;
  for (int i = 0; i < n; ++i) example_prototype.push_back(id_of_cluster[best_assign[i]]);
  return LearnedPrototypes{PrototypeDictionary(std::move(prototypes), hand_),
                           std::move(example_prototype), best_cost};
}

}  // namespace grasp
