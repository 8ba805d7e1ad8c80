#include "grasp_sim/render/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <GL/gl.h>

#include "render/gl_context.h"
#include "render/gl_draw.h"

namespace grasp::sim {
namespace {

void RequireCameraSetting(bool ok, const std::string& where, const std::string& field, double value,
                          const std::string& rule) {
  if (!ok) {
    throw std::invalid_argument(where + ": " + field + " = " + std::to_string(value) + ": " + rule);
  }
}

}  // namespace

void DepthNoiseConfig::Validate(const std::string& where) const {
  RequireCameraSetting(std::isfinite(sigma_constant_m) && sigma_constant_m >= 0.0, where,
                       "sigma_constant_m", sigma_constant_m, "must be >= 0");
  RequireCameraSetting(std::isfinite(sigma_quadratic_per_m) && sigma_quadratic_per_m >= 0.0, where,
                       "sigma_quadratic_per_m", sigma_quadratic_per_m, "must be >= 0");
  RequireCameraSetting(grazing_start_deg >= 0.0 && grazing_start_deg <= 90.0, where,
                       "grazing_start_deg", grazing_start_deg, "must be in [0, 90]");
  RequireCameraSetting(grazing_full_deg > grazing_start_deg && grazing_full_deg <= 90.0, where,
                       "grazing_full_deg", grazing_full_deg, "must be in (grazing_start_deg, 90]");
  RequireCameraSetting(random_dropout_probability >= 0.0 && random_dropout_probability <= 1.0,
                       where, "random_dropout_probability", random_dropout_probability,
                       "must be in [0, 1]");
}

void DepthCameraConfig::Validate(const std::string& where) const {
  const CameraIntrinsics& k = intrinsics;
  const int max_size = 16384;
  RequireCameraSetting(k.width >= 1 && k.width <= max_size, where, "intrinsics.width", k.width,
                       "must be in [1, 16384]");
  RequireCameraSetting(k.height >= 1 && k.height <= max_size, where, "intrinsics.height", k.height,
                       "must be in [1, 16384]");
  RequireCameraSetting(std::isfinite(k.fx) && k.fx > 0.0, where, "intrinsics.fx", k.fx,
                       "must be > 0");
  RequireCameraSetting(std::isfinite(k.fy) && k.fy > 0.0, where, "intrinsics.fy", k.fy,
                       "must be > 0");
  RequireCameraSetting(std::isfinite(k.cx), where, "intrinsics.cx", k.cx, "must be finite");
  RequireCameraSetting(std::isfinite(k.cy), where, "intrinsics.cy", k.cy, "must be finite");
  RequireCameraSetting(std::isfinite(k.near_m) && k.near_m > 0.0, where, "intrinsics.near_m",
                       k.near_m, "must be > 0");
  RequireCameraSetting(std::isfinite(k.far_m) && k.far_m > k.near_m, where, "intrinsics.far_m",
                       k.far_m, "must exceed near_m");
  if (!X_WC.matrix().allFinite()) throw std::invalid_argument(where + ": pose is not finite");
  noise.Validate(where + ": noise");
}

double DepthNoiseSigma(const DepthNoiseConfig& noise, double z_m) {
  return noise.sigma_constant_m + noise.sigma_quadratic_per_m * z_m * z_m;
}

double GrazingDropoutProbability(const DepthNoiseConfig& noise, double cos_incidence) {
  const double theta_deg =
      std::acos(std::clamp(cos_incidence, 0.0, 1.0)) * 180.0 / std::numbers::pi;
  if (theta_deg <= noise.grazing_start_deg) return 0.0;
  if (theta_deg >= noise.grazing_full_deg) return 1.0;
  return (theta_deg - noise.grazing_start_deg) / (noise.grazing_full_deg - noise.grazing_start_deg);
}

DepthImage ApplyDepthNoise(const DepthTruth& truth, const DepthNoiseConfig& noise, Rng& rng) {
  DepthImage out = truth.depth;
  const CameraIntrinsics& k = out.intrinsics;
  for (Eigen::Index v = 0; v < out.depth_m.rows(); ++v) {
    for (Eigen::Index u = 0; u < out.depth_m.cols(); ++u) {
      const double z = truth.depth.depth_m(v, u);
      if (z <= 0.0) continue;
      const double random_draw = rng.Uniform();
      const double grazing_draw = rng.Uniform();
      const double gauss = rng.Normal();
      const double noisy = z + DepthNoiseSigma(noise, z) * gauss;
      const bool dropped =
          random_draw < noise.random_dropout_probability ||
          grazing_draw < GrazingDropoutProbability(noise, truth.cos_incidence(v, u)) ||
          noisy < k.near_m || noisy > k.far_m;
      out.depth_m(v, u) = dropped ? 0.0f : static_cast<float>(noisy);
    }
  }
  return out;
}

DepthCamera::DepthCamera(const DepthCameraConfig& config) : config_(config) { config_.Validate(); }

DepthCamera::~DepthCamera() = default;

DepthTruth DepthCamera::RenderTruth(const RenderScene& scene) {
  const CameraIntrinsics& k = config_.intrinsics;
  if (context_ == nullptr) context_ = std::make_unique<GlContext>(k.width, k.height);
  if (context_->width() != k.width || context_->height() != k.height) {
    context_->Resize(k.width, k.height);
  }
  context_->MakeCurrent();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  internal::LoadCamera(k, config_.X_WC);
  internal::DrawNormalsAndLabels(scene, config_.X_WC);
  glFinish();
  std::vector<float> depth;
  std::vector<unsigned char> rgba;
  internal::ReadDepth(k.width, k.height, &depth);
  internal::ReadRgba(k.width, k.height, &rgba);

  DepthTruth truth;
  truth.depth.intrinsics = k;
  truth.depth.X_WC = config_.X_WC;
  truth.depth.depth_m.setZero(k.height, k.width);
  truth.cos_incidence.setZero(k.height, k.width);
  truth.labels.setZero(k.height, k.width);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                            static_cast<std::size_t>(u);
      const unsigned char* c = &rgba[4 * i];
      if (depth[i] >= 1.0f || c[3] == 0) continue;  // cleared: no surface in range
      truth.depth.depth_m(v, u) =
          static_cast<float>(internal::LineariseDepth(depth[i], k.near_m, k.far_m));
      truth.labels(v, u) = c[3];
      const Eigen::Vector3d n_C = (Eigen::Vector3d(c[0], c[1], c[2]) / 127.5).array() - 1.0;
      const Eigen::Vector3d ray_C = truth.depth.Unproject(u, v, 1.0).normalized();
      const double norm = n_C.norm();
      truth.cos_incidence(v, u) =
          norm > 0.0 ? static_cast<float>(std::abs(n_C.dot(ray_C)) / norm) : 0.0f;
    }
  }
  return truth;
}

DepthImage DepthCamera::Render(const RenderScene& scene, Rng& rng) {
  DepthTruth truth = RenderTruth(scene);
  if (!config_.noise.enabled) return std::move(truth.depth);
  return ApplyDepthNoise(truth, config_.noise, rng);
}

}  // namespace grasp::sim
