#pragma once
// A synthetic world for the adaption tests and benchmark: a fixed object touches each pad in one
// contact point c_H (hand frame); a pad renders a Gaussian pressure blob around the projection of
// that point, plus seeded noise. Translating the hand by p_H moves every contact point by -p_H
// in H (the object does not move). No gtest here so that the benchmark can use it too.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/adaption/action_set.h"
#include "grasp/adaption/reading_predictor.h"
#include "grasp/common/random.h"
#include "grasp/stability/stability_estimator.h"
#include "grasp/tactile/tactile_reading.h"

namespace grasp::testing {

/// The default layout with one proprioception value (the opening [m]).
inline TactileLayout WorldLayout() {
  TactileLayout layout;
  layout.num_proprioception = 1;
  return layout;
}

/// Pad poses of a parallel grasp, written exactly (no trigonometric round-off): pad 0 at +x_H
/// with normal -x_H, pad 1 at -x_H with normal +x_H; both x_P along the approach axis z_H.
inline std::vector<Eigen::Isometry3d> ParallelPadPoses(double half_opening_m = 0.03) {
  Eigen::Isometry3d X0 = Eigen::Isometry3d::Identity();
  X0.linear() << 0, 0, -1,  //
      0, 1, 0,              //
      1, 0, 0;              // columns x_P = z_H, y_P = y_H, z_P = -x_H
  X0.translation() << half_opening_m, 0, 0.1;
  Eigen::Isometry3d X1 = Eigen::Isometry3d::Identity();
  X1.linear() << 0, 0, 1,  //
      0, -1, 0,            //
      1, 0, 0;             // columns x_P = z_H, y_P = -y_H, z_P = +x_H
  X1.translation() << -half_opening_m, 0, 0.1;
  return {X0, X1};
}

class BlobWorld {
 public:
  /// Contact points on the pad surfaces at in-plane offset (x_P, y_P) [m] of pad 0 (pad 1 gets
  /// the mirrored point, i.e. the same offset along z_H and y_H).
  BlobWorld(double offset_x_P_m, double offset_y_P_m, std::uint64_t seed, double noise = 0.01)
      : X_HP_(ParallelPadPoses()), rng_(seed), noise_(noise) {
    const Eigen::Vector3d p_P(offset_x_P_m, offset_y_P_m, 0.0);
    c_H_.push_back(X_HP_[0] * p_P);
    c_H_.push_back(X_HP_[1] * Eigen::Vector3d(offset_x_P_m, -offset_y_P_m, 0.0));
  }

  TactileReading Read() {
    const TactileLayout layout = WorldLayout();
    TactileReading reading = TactileReading::Zero(layout);
    reading.X_HP = X_HP_;
    for (int k = 0; k < layout.num_pads; ++k) {
      const Eigen::Vector3d p_P = X_HP_[k].inverse() * c_H_[k];
      const double col = p_P.x() / layout.pitch_m + (layout.cols - 1) / 2.0;
      const double row = p_P.y() / layout.pitch_m + (layout.rows - 1) / 2.0;
      for (int r = 0; r < layout.rows; ++r) {
        for (int c = 0; c < layout.cols; ++c) {
          const double d2 = (r - row) * (r - row) + (c - col) * (c - col);
          const double v = kAmplitude * std::exp(-d2 / (2 * kSigmaTaxels * kSigmaTaxels));
          reading.pads[k](r, c) = std::clamp(v + noise_ * rng_.Normal(), 0.0, 1.0);
        }
      }
    }
    reading.proprioception[0] = 0.06 + 0.0005 * rng_.Normal();
    return reading;
  }

  /// Translates the hand by p_H (the object stays), returns the new reading.
  TactileReading Execute(const Action& action) {
    for (auto& c : c_H_) c -= action.p_H;
    return Read();
  }

  static constexpr double kAmplitude = 0.8;    // peak pressure, normalised
  static constexpr double kSigmaTaxels = 1.5;  // blob radius [taxels]

 private:
  std::vector<Eigen::Isometry3d> X_HP_;
  std::vector<Eigen::Vector3d> c_H_;
  Rng rng_;
  double noise_;
};

/// Transitions in blob worlds: random contact offsets over the pad, random actions of `actions`.
inline std::vector<Transition> BlobTransitions(const ActionSet& actions, int count,
                                               std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Transition> data;
  const TactileLayout layout = WorldLayout();
  const double half_x = (layout.cols - 1) / 2.0 * layout.pitch_m;
  const double half_y = (layout.rows - 1) / 2.0 * layout.pitch_m;
  for (int i = 0; i < count; ++i) {
    BlobWorld world(rng.Uniform(-half_x, half_x), rng.Uniform(-half_y, half_y), rng());
    Transition t;
    t.before = world.Read();
    t.action =
        actions[static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(actions.size())))];
    t.after = world.Execute(t.action);
    data.push_back(std::move(t));
  }
  return data;
}

/// A classifier that favours contact at the pad centres: p = sigmoid(bias - D / scale), D the
/// mean distance [m] of the pads' pressure centroids from the pad centres; p = 0 on an empty pad.
class CentredContactClassifier final : public StabilityEstimator {
 public:
  explicit CentredContactClassifier(double bias = 0.85, double scale_m = 0.003)
      : bias_(bias), scale_m_(scale_m) {}

  double ProbabilityStable(const Eigen::VectorXd& x) const override {
    const TactileReading r = TactileReading::FromFeatureVector(x, WorldLayout());
    const TactileLayout layout = WorldLayout();
    double distance = 0.0;
    for (const auto& pad : r.pads) {
      const double sum = pad.sum();
      if (!(sum > 1e-6)) return 0.0;  // no contact on this pad
      double row = 0.0, col = 0.0;
      for (int i = 0; i < layout.rows; ++i) {
        for (int j = 0; j < layout.cols; ++j) {
          row += i * pad(i, j);
          col += j * pad(i, j);
        }
      }
      const double dr = row / sum - (layout.rows - 1) / 2.0;
      const double dc = col / sum - (layout.cols - 1) / 2.0;
      distance += std::hypot(dr, dc) * layout.pitch_m / static_cast<double>(r.pads.size());
    }
    return 1.0 / (1.0 + std::exp(-(bias_ - distance / scale_m_)));
  }
  int feature_dim() const override { return WorldLayout().feature_dim(); }

 private:
  double bias_;
  double scale_m_;
};

}  // namespace grasp::testing
