#include "grasp/planner/shape_matching.h"

#include <algorithm>

#include <Eigen/SVD>

#include "grasp/common/error.h"

namespace grasp {

Eigen::Isometry3d KabschAlign(const std::vector<Eigen::Vector3d>& source,
                              const std::vector<Eigen::Vector3d>& target) {
  GRASP_DEMAND(source.size() == target.size() && !source.empty(), "KabschAlign: bad sizes");
  Eigen::Vector3d mean_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_t = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) {
    mean_s += source[i];
    mean_t += target[i];
  }
  mean_s /= static_cast<double>(source.size());
  mean_t /= static_cast<double>(source.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) {
    H += (source[i] - mean_s) * (target[i] - mean_t).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  X.translation() = mean_t - X.linear() * mean_s;
  return X;
}

Eigen::Isometry3d AlignIcp(const std::vector<Eigen::Vector3d>& source, const PointGrid& target,
                           const Eigen::Isometry3d& X_init, int iterations, double max_distance_m) {
  Eigen::Isometry3d X = X_init;
  std::vector<Eigen::Vector3d> src;
  std::vector<Eigen::Vector3d> dst;
  for (int it = 0; it < iterations; ++it) {
    src.clear();
    dst.clear();
    for (const auto& s : source) {
      const Eigen::Vector3d p = X * s;
      const int j = target.Nearest(p, max_distance_m);
      if (j < 0) continue;
      src.push_back(s);
      dst.push_back(target.point(j));
    }
    if (src.size() < 3) break;
    X = KabschAlign(src, dst);
  }
  return X;
}

double MeanCappedDistance(const std::vector<Eigen::Vector3d>& a, const PointGrid& b, double cap_m) {
  if (a.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : a) {
    double d = cap_m;
    b.Nearest(p, cap_m, &d);
    sum += std::min(d, cap_m);
  }
  return sum / static_cast<double>(a.size());
}

}  // namespace grasp
