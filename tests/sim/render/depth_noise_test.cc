#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "grasp_sim/render/depth_camera.h"
#include "test_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

// A synthetic noise-free rendering: every pixel sees a surface at z_m with the given incidence.
DepthTruth FlatTruth(double z_m, double incidence_deg, int width = 200, int height = 150) {
  DepthTruth truth;
  truth.depth.intrinsics.width = width;
  truth.depth.intrinsics.height = height;
  truth.depth.depth_m.setConstant(height, width, static_cast<float>(z_m));
  truth.cos_incidence.setConstant(
      height, width, static_cast<float>(std::cos(incidence_deg * std::numbers::pi / 180)));
  truth.labels.setOnes(height, width);
  return truth;
}

struct Stats {
  double valid_fraction = 0;
  double mean_error = 0;
  double std_error = 0;
};

Stats Measure(const DepthImage& noisy, double z_m) {
  double n = 0, sum = 0, sum2 = 0;
  for (Eigen::Index i = 0; i < noisy.depth_m.size(); ++i) {
    const double z = noisy.depth_m.data()[i];
    if (z <= 0) continue;
    ++n;
    sum += z - z_m;
    sum2 += (z - z_m) * (z - z_m);
  }
  const double mean = sum / n;
  return {n / static_cast<double>(noisy.depth_m.size()), mean, std::sqrt(sum2 / n - mean * mean)};
}

constexpr int kPixels = 200 * 150;

TEST(DepthNoise, DepthNoiseStdFollowsTheConfig) {
  DepthNoiseConfig noise;
  noise.random_dropout_probability = 0.0;
  for (const double z : {0.5, 1.0, 2.0}) {
    Rng rng(7);
    const Stats s = Measure(ApplyDepthNoise(FlatTruth(z, 0.0), noise, rng), z);
    const double sigma = noise.sigma_constant_m + noise.sigma_quadratic_per_m * z * z;
    EXPECT_DOUBLE_EQ(DepthNoiseSigma(noise, z), sigma);
    // Sample std of N = 30000 normals has relative standard error 1/sqrt(2N) = 0.4%; allow 2%.
    EXPECT_NEAR(s.std_error, sigma, 0.02 * sigma) << "z = " << z;
    // Sample mean has standard error sigma/sqrt(N) = 0.6% of sigma; allow 3%.
    EXPECT_NEAR(s.mean_error, 0.0, 0.03 * sigma) << "z = " << z;
    EXPECT_DOUBLE_EQ(s.valid_fraction, 1.0);
  }
}

TEST(DepthNoise, RandomAndGrazingDropoutFollowTheConfig) {
  DepthNoiseConfig noise;
  noise.random_dropout_probability = 0.1;
  // Binomial standard error of a fraction over 30000 pixels is <= 0.3%; allow 1.5%.
  const double kFractionTolerance = 0.015;
  Rng rng(11);
  EXPECT_NEAR(Measure(ApplyDepthNoise(FlatTruth(0.7, 30.0), noise, rng), 0.7).valid_fraction, 0.9,
              kFractionTolerance);
  noise.random_dropout_probability = 0.0;
  const double midway = 0.5 * (noise.grazing_start_deg + noise.grazing_full_deg);
  EXPECT_NEAR(Measure(ApplyDepthNoise(FlatTruth(0.7, midway), noise, rng), 0.7).valid_fraction, 0.5,
              kFractionTolerance);
  EXPECT_DOUBLE_EQ(
      Measure(ApplyDepthNoise(FlatTruth(0.7, noise.grazing_start_deg - 1), noise, rng), 0.7)
          .valid_fraction,
      1.0);
  const DepthImage edge_on =
      ApplyDepthNoise(FlatTruth(0.7, noise.grazing_full_deg + 1), noise, rng);
  EXPECT_EQ((edge_on.depth_m.array() > 0).count(), 0);
  EXPECT_EQ(kPixels, edge_on.depth_m.size());
}

TEST(DepthNoise, RenderedIncidenceMatchesTheGeometry) {
  // The table seen by the 45 degree camera: the incidence at the image centre is 45 degrees.
  auto s = testing::MakeBoxScene();
  DepthCameraConfig config = testing::NoiseFreeCamera();
  config.X_WC = LookAt(OrbitEye({0.2, 0.2, 0}, 0.7, 0.0, std::numbers::pi / 4), {0.2, 0.2, 0});
  DepthCamera camera(config);
  const DepthTruth truth = camera.RenderTruth(s.scene);
  ASSERT_EQ(truth.labels(240, 320), s.table + 1);
  // 8-bit normal encoding resolves the normal to ~0.4 degrees; allow 0.01 in the cosine.
  EXPECT_NEAR(truth.cos_incidence(240, 320), std::cos(std::numbers::pi / 4), 0.01);
}

TEST(DepthNoise, SameSeedGivesTheSameImage) {
  auto s = testing::MakeBoxScene();
  DepthCameraConfig config = testing::NoiseFreeCamera(320, 240);
  config.noise.enabled = true;
  DepthCamera camera(config);
  Rng a(42), b(42), c(43);
  const DepthImage first = camera.Render(s.scene, a);
  const DepthImage second = camera.Render(s.scene, b);
  const DepthImage other = camera.Render(s.scene, c);
  EXPECT_TRUE(first.depth_m == second.depth_m);
  EXPECT_FALSE(first.depth_m == other.depth_m);
}

TEST(DepthNoise, NoisyBoxStaysNearItsFaces) {
  // With noise on, no pixel is ever further than a few sigma from the true surface.
  auto s = testing::MakeBoxScene();
  DepthCameraConfig config = testing::NoiseFreeCamera();
  config.noise.enabled = true;
  DepthCamera camera(config);
  Rng rng(3);
  const DepthTruth truth = camera.RenderTruth(s.scene);
  const DepthImage noisy = ApplyDepthNoise(truth, config.noise, rng);
  const double sigma_max = DepthNoiseSigma(config.noise, 1.2);  // the farthest table corner
  for (Eigen::Index i = 0; i < noisy.depth_m.size(); ++i) {
    if (noisy.depth_m.data()[i] == 0) continue;
    // 6 sigma: a 1e-9 tail event over 3e5 pixels.
    ASSERT_NEAR(noisy.depth_m.data()[i], truth.depth.depth_m.data()[i], 6 * sigma_max);
  }
  EXPECT_LT((noisy.depth_m.array() > 0).count(), (truth.depth.depth_m.array() > 0).count());
}

TEST(DepthNoise, RejectsBadConfig) {
  DepthCameraConfig config = testing::NoiseFreeCamera();
  config.noise.grazing_full_deg = 60.0;
  GRASP_EXPECT_THROW_MESSAGE(DepthCamera{config}, std::invalid_argument, "grazing_full_deg = 60");
  config = testing::NoiseFreeCamera();
  config.intrinsics.far_m = 0.05;
  GRASP_EXPECT_THROW_MESSAGE(DepthCamera{config}, std::invalid_argument, "intrinsics.far_m");
  config = testing::NoiseFreeCamera();
  config.noise.random_dropout_probability = 1.5;
  GRASP_EXPECT_THROW_MESSAGE(DepthCamera{config}, std::invalid_argument,
                             "random_dropout_probability");
}

}  // namespace
}  // namespace grasp::sim
