#include "grasp_sim/tactile/tactile_sensor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <btBulletCollisionCommon.h>

#include "world/bullet_conversions.h"

namespace grasp::sim {

TactileSensor::TactileSensor(TactilePadConfig config, btCollisionWorld* world,
                             const btCollisionObject* pad_collider, double time_step_s,
                             const Eigen::Isometry3d& X_CL)
    : config_(std::move(config)),
      world_(world),
      pad_collider_(pad_collider),
      time_step_s_(time_step_s),
      X_CP_(X_CL * config_.X_LP) {
  config_.Validate("TactileSensor");
  if (world == nullptr) throw std::invalid_argument("TactileSensor: world is null");
  if (pad_collider == nullptr) throw std::invalid_argument("TactileSensor: pad_collider is null");
  if (!(time_step_s > 0.0)) {
    throw std::invalid_argument("TactileSensor: time_step_s = " + std::to_string(time_step_s) +
                                " must be positive");
  }
  const int n = config_.rows * config_.cols;
  taxel_x_P_.resize(n);
  taxel_y_P_.resize(n);
  for (int r = 0; r < config_.rows; ++r) {
    for (int c = 0; c < config_.cols; ++c) {
      const Eigen::Vector3d p = config_.p_PT(r, c);
      taxel_x_P_[r * config_.cols + c] = p.x();
      taxel_y_P_[r * config_.cols + c] = p.y();
    }
  }
}

void TactileSensor::SetObject(const btCollisionObject* object) {
  object_ = object;
  target_.reset();
  if (object != nullptr) target_.emplace(object);
}

Eigen::Isometry3d TactileSensor::X_WP() const {
  return ToEigen(pad_collider_->getWorldTransform()) * X_CP_;
}

double TactileSensor::MeasureNormalForce() const {
  if (object_ == nullptr) return 0.0;
  btDispatcher* dispatcher = world_->getDispatcher();
  btVector3 impulse_on_pad(0, 0, 0);
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    double sign = 0.0;  // +1 when the pad is body A: the impulse on A is along normalWorldOnB
    if (manifold->getBody0() == pad_collider_ && manifold->getBody1() == object_) sign = 1.0;
    if (manifold->getBody0() == object_ && manifold->getBody1() == pad_collider_) sign = -1.0;
    if (sign == 0.0) continue;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      impulse_on_pad += sign * point.getAppliedImpulse() * point.m_normalWorldOnB;
    }
  }
  const Eigen::Vector3d z_WP = X_WP().linear().col(2);
  const double pressing = -(impulse_on_pad.x() * z_WP.x() + impulse_on_pad.y() * z_WP.y() +
                            impulse_on_pad.z() * z_WP.z());
  return std::max(0.0, pressing) / time_step_s_;
}

Eigen::MatrixXd TactileSensor::ComputeCompression() const {
  const double t_out = config_.layer_thickness_m, t_in = config_.skin_depth_m;
  Eigen::ArrayXd d = Eigen::ArrayXd::Zero(taxel_x_P_.size());
  if (target_) {
    const Eigen::ArrayXd g = target_->FirstEntry(X_WP(), taxel_x_P_, taxel_y_P_, -t_in, t_out);
    d = (t_out - g).max(0.0).min(t_out + t_in);  // g = +inf (a miss) gives 0
  }
  // d is indexed r * cols + c: a row-major rows x cols matrix.
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      d.data(), config_.rows, config_.cols);
}

Eigen::MatrixXd TactileSensor::ComputePressure() const {
  Eigen::MatrixXd pressure = Eigen::MatrixXd::Zero(config_.rows, config_.cols);
  const double force_n = MeasureNormalForce();
  if (!(force_n > 0.0)) return pressure;  // no force: skip the geometry
  Eigen::MatrixXd w = ComputeCompression();
  if (config_.pressure_exponent != 1.0) w = w.array().pow(config_.pressure_exponent).matrix();
  const double sum = w.sum();
  if (!(sum > 0.0)) return pressure;  // force outside the sensed area
  return w * (force_n / (sum * config_.taxel_area_m2()));
}

Eigen::MatrixXd TactileSensor::Digitise(const Eigen::MatrixXd& pressure_pa, Rng& rng) const {
  if (pressure_pa.rows() != config_.rows || pressure_pa.cols() != config_.cols) {
    throw std::invalid_argument(
        "TactileSensor::Digitise: pressure is " + std::to_string(pressure_pa.rows()) + " x " +
        std::to_string(pressure_pa.cols()) + ", pad '" + config_.name + "' is " +
        std::to_string(config_.rows) + " x " + std::to_string(config_.cols));
  }
  const double max_count = config_.max_count();
  const double counts_per_pa = max_count / config_.saturation_pressure_pa;
  const double sigma = config_.noise_stddev_counts;
  Eigen::MatrixXd image(config_.rows, config_.cols);
  const int n = config_.rows * config_.cols;
  double spare = 0.0;  // the sine branch of the last Box-Muller pair
  for (int i = 0; i < n; ++i) {
    double z = spare;
    if (i % 2 == 0) {  // a fresh pair: cos for this taxel, sin for the next
      const double radius = std::sqrt(-2.0 * std::log(1.0 - rng.Uniform()));
      const double angle = 2.0 * std::numbers::pi * rng.Uniform();
      z = radius * std::cos(angle);
      spare = radius * std::sin(angle);
    }
    const int r = i / config_.cols, c = i % config_.cols;
    double counts = std::round(pressure_pa(r, c) * counts_per_pa + sigma * z);
    counts = std::clamp(counts, 0.0, max_count);
    if (counts <= config_.deadband_counts) counts = 0.0;
    image(r, c) = counts / max_count;
  }
  return image;
}

Eigen::MatrixXd TactileSensor::Sense(Rng& rng) const { return Digitise(ComputePressure(), rng); }

double SensedNormalForce(const Eigen::MatrixXd& image, const TactilePadConfig& config) {
  return image.sum() * config.saturation_pressure_pa * config.taxel_area_m2();
}

}  // namespace grasp::sim
