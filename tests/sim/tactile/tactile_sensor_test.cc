// Tactile pads on real Bullet scenes: a fixed-base multibody whose single link carries the pad
// (facing +z_W) slides up on a prismatic joint whose motor presses it, with a known force, against
// a static object; and a dynamic box resting on an upward pad under gravity.
#include "grasp_sim/tactile/tactile_sensor.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <queue>

#include <gtest/gtest.h>

#include "grasp_sim/tactile/tactile_image_io.h"
#include "test_utilities/tactile_scene.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

using testing::TactileScene;

constexpr double kPitch = 0.0034;        // default taxel pitch [m]
constexpr double kPressForce = 10.0;     // motor force pressing the pad [N]
constexpr double kApproachGap = 0.0005;  // object starts this far above the pad [m]
constexpr int kSettleSteps = 150;        // 0.31 s: contact after ~12 steps, then settles
// The bar: the summed pad force agrees with the solver's normal force within 10%.
constexpr double kForceRelTol = 0.10;

struct PressResult {
  Eigen::MatrixXd image;        // normalised counts
  Eigen::MatrixXd compression;  // [m]
  double solver_force_n = 0.0;  // from the manifolds
};

// Presses the pad, its base shifted by p_shift_W, against a static object whose pose relative to
// the pad frame at joint position 0, lifted by kApproachGap, is X_PO.
PressResult Press(std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& X_PO,
                  const Eigen::Vector3d& p_shift_W = Eigen::Vector3d::Zero(),
                  std::uint64_t seed = 1, double force_n = kPressForce) {
  TactileScene scene;
  const Eigen::Isometry3d X_WB{Eigen::Translation3d(p_shift_W)};
  const auto finger = scene.AddFinger(X_WB, force_n, 0.02);
  const TactilePadConfig pad = TactileScene::PadConfig();
  const Eigen::Isometry3d X_WP0 = Eigen::Translation3d(0, 0, kApproachGap) * pad.X_LP;
  const btRigidBody* object = scene.AddBody(std::move(shape), 0.0, X_WP0 * X_PO);
  TactileSensor sensor(pad, scene.world(), finger.collider, TactileScene::kTimeStep);
  sensor.SetObject(object);
  scene.Step(kSettleSteps);
  Rng rng(seed);
  return {sensor.Sense(rng), sensor.ComputeCompression(), sensor.MeasureNormalForce()};
}

// Prints a result (text grid and forces) for the record; with GRASP_TACTILE_DUMP_DIR set, also
// writes <dir>/<name>.png.
void Show(const std::string& name, const PressResult& res) {
  grasp::TactileReading reading;
  reading.pads = {res.image};
  std::cout << "[" << name << "] sensed " << SensedNormalForce(res.image, TactilePadConfig())
            << " N, solver " << res.solver_force_n << " N\n"
            << FormatTactileText(reading);
  if (const char* dir = std::getenv("GRASP_TACTILE_DUMP_DIR"); dir != nullptr && *dir != '\0') {
    WriteTactilePng(reading, std::filesystem::path(dir) / (name + ".png"));
  }
}

Eigen::Vector3d TaxelCentre(int r, int c) { return TactilePadConfig().p_PT(r, c); }

// Zero-mean normalised cross-correlation of two equally sized matrices.
double Ncc(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::ArrayXXd da = a.array() - a.mean();
  const Eigen::ArrayXXd db = b.array() - b.mean();
  return (da * db).sum() / std::sqrt(da.square().sum() * db.square().sum());
}

// Number of 4-connected components of the non-zero taxels.
int CountBlobs(const Eigen::MatrixXd& image) {
  Eigen::MatrixXi label = Eigen::MatrixXi::Zero(image.rows(), image.cols());
  int blobs = 0;
  for (int r = 0; r < image.rows(); ++r) {
    for (int c = 0; c < image.cols(); ++c) {
      if (image(r, c) == 0.0 || label(r, c) != 0) continue;
      ++blobs;
      std::queue<std::pair<int, int>> open;
      open.push({r, c});
      label(r, c) = blobs;
      while (!open.empty()) {
        const auto [i, j] = open.front();
        open.pop();
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int u = i + di[k], v = j + dj[k];
          if (u < 0 || v < 0 || u >= image.rows() || v >= image.cols()) continue;
          if (image(u, v) == 0.0 || label(u, v) != 0) continue;
          label(u, v) = blobs;
          open.push({u, v});
        }
      }
    }
  }
  return blobs;
}

// A flat box face over columns 3..10 and rows 1..4 (edges midway between taxels).
std::unique_ptr<btCollisionShape> SmallBox() {
  return std::make_unique<btBoxShape>(btVector3(4 * kPitch, 2 * kPitch, 0.01));
}
Eigen::Isometry3d SmallBoxPose() { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.01)); }

// A 60 mm long square bar lying on one edge, along x_P, above row 2's centre line.
std::unique_ptr<btCollisionShape> Bar() {
  return std::make_unique<btBoxShape>(btVector3(0.03, 0.01, 0.01));
}
Eigen::Isometry3d BarPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, TaxelCentre(2, 0).y(), 0.01 * std::numbers::sqrt2);
  X.linear() = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitX()).matrix();
  return X;
}

constexpr double kSphereRadius = 0.015;  // [m]
Eigen::Isometry3d SphereOver(const Eigen::Vector3d& p_P) {
  return Eigen::Isometry3d(Eigen::Translation3d(p_P + Eigen::Vector3d(0, 0, kSphereRadius)));
}

TEST(TactileSensor, FlatBoxFaceGivesUniformPatch) {
  const PressResult res = Press(SmallBox(), SmallBoxPose());
  Show("flat_box", res);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 14; ++c) {
      const bool under = r >= 1 && r <= 4 && c >= 3 && c <= 10;
      EXPECT_EQ(res.image(r, c) > 0.0, under) << "taxel (" << r << ", " << c << ")";
      if (!under) continue;
      sum += res.image(r, c);
      sum2 += res.image(r, c) * res.image(r, c);
      ++n;
    }
  }
  const double mean = sum / n;
  const double cv = std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
  // 10 N on 32 taxels is ~390 counts a taxel; the 2-count noise alone gives a CV of ~0.5%.
  constexpr double kUniformCv = 0.05;
  EXPECT_LT(cv, kUniformCv) << res.image;
}

TEST(TactileSensor, BoxEdgeAlongLongAxisGivesLine) {
  const PressResult res = Press(Bar(), BarPose());
  Show("box_edge", res);
  const Eigen::VectorXd row_sums = res.image.rowwise().sum();
  // The faces rise at 45 deg, so the neighbouring rows (3.4 mm off the edge) lie beyond the 2 mm
  // layer: the whole image is in row 2, and the bar (longer than the pad) covers every column.
  for (int r = 0; r < 6; ++r) {
    if (r != 2) {
      EXPECT_EQ(row_sums[r], 0.0) << res.image;
    }
  }
  for (int c = 0; c < 14; ++c) EXPECT_GT(res.image(2, c), 0.0) << "column " << c;
  const double mean = res.image.row(2).mean();
  // Every column of the line carries the same load up to noise (~2 counts of ~180).
  constexpr double kLineRelSpread = 0.05;
  EXPECT_LT((res.image.row(2).array() - mean).abs().maxCoeff() / mean, kLineRelSpread);
}

TEST(TactileSensor, SphereGivesOneBlobAtTheRightTaxel) {
  const PressResult res =
      Press(std::make_unique<btSphereShape>(kSphereRadius), SphereOver(TaxelCentre(2, 9)));
  Show("sphere", res);
  Eigen::Index r_max = 0, c_max = 0;
  res.image.maxCoeff(&r_max, &c_max);
  EXPECT_EQ(r_max, 2);
  EXPECT_EQ(c_max, 9);
  EXPECT_EQ(CountBlobs(res.image), 1) << res.image;
  // Compression t - rho^2 / 2R vanishes at rho = sqrt(2 R t) = 7.7 mm: taxels up to two pitches
  // away are loaded, none further.
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 14; ++c) {
      const double rho = (TaxelCentre(r, c) - TaxelCentre(2, 9)).norm();
      if (rho > 7.8e-3) {
        EXPECT_EQ(res.image(r, c), 0.0) << "taxel (" << r << ", " << c << ")";
      } else if (rho < 7.0e-3) {
        EXPECT_GT(res.image(r, c), 0.0) << "taxel (" << r << ", " << c << ")";
      }
    }
  }
}

TEST(TactileSensor, SummedPadForceAgreesWithSolverAndMotor) {
  const TactilePadConfig pad;
  const PressResult results[] = {
      Press(SmallBox(), SmallBoxPose()), Press(Bar(), BarPose()),
      Press(std::make_unique<btSphereShape>(kSphereRadius), SphereOver(TaxelCentre(2, 9)))};
  for (const PressResult& res : results) {
    const double sensed = SensedNormalForce(res.image, pad);
    std::cout << "sensed " << sensed << " N, solver " << res.solver_force_n << " N, motor "
              << kPressForce << " N\n";
    EXPECT_NEAR(sensed, res.solver_force_n, kForceRelTol * res.solver_force_n);
    // The solver's force itself is the motor's (no gravity): an independent check.
    EXPECT_NEAR(sensed, kPressForce, kForceRelTol * kPressForce);
  }
}

TEST(TactileSensor, BoxRestingOnPadWeighsItsWeight) {
  constexpr double kGravity = 9.81, kMass = 0.5;
  TactileScene scene(kGravity);
  const auto finger = scene.AddFinger(Eigen::Isometry3d::Identity(), 200.0, 0.0);  // holds still
  const TactilePadConfig pad = TactileScene::PadConfig();
  const btRigidBody* box = scene.AddBody(
      std::make_unique<btBoxShape>(btVector3(0.012, 0.006, 0.01)), kMass,
      Eigen::Isometry3d(Eigen::Translation3d(0.005, 0.002, pad.X_LP.translation().z() + 0.0105)));
  TactileSensor sensor(pad, scene.world(), finger.collider, TactileScene::kTimeStep);
  sensor.SetObject(box);
  scene.Step(240);  // 0.5 s: the box drops 0.5 mm and comes to rest
  Rng rng(3);
  const double weight = kMass * kGravity;
  const double sensed = SensedNormalForce(sensor.Sense(rng), pad);
  std::cout << "resting box: sensed " << sensed << " N, solver " << sensor.MeasureNormalForce()
            << " N, weight " << weight << " N\n";
  EXPECT_NEAR(sensed, weight, kForceRelTol * weight);
}

TEST(TactileSensor, NoContactGivesAllZeros) {
  TactileScene scene;
  const auto finger = scene.AddFinger(Eigen::Isometry3d::Identity(), 50.0, 0.0);
  const TactilePadConfig pad = TactileScene::PadConfig();
  // 1 mm above the pad: inside the 2 mm layer's reach, but not touching.
  const btRigidBody* box =
      scene.AddBody(SmallBox(), 0.0, Eigen::Translation3d(0, 0, 0.001) * pad.X_LP * SmallBoxPose());
  TactileSensor sensor(pad, scene.world(), finger.collider, TactileScene::kTimeStep);
  sensor.SetObject(box);
  scene.Step(50);
  EXPECT_GT(sensor.ComputeCompression().maxCoeff(), 0.0);  // the geometry alone would respond
  EXPECT_EQ(sensor.MeasureNormalForce(), 0.0);
  Rng rng(5);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(sensor.Sense(rng).cwiseAbs().maxCoeff(), 0.0);
  sensor.SetObject(nullptr);
  EXPECT_EQ(sensor.Sense(rng).cwiseAbs().maxCoeff(), 0.0);
}

TEST(TactileSensor, MovingThePadOnePitchShiftsTheImageOneTaxel) {
  // An off-grid contact so the test does not rely on a blob centred on a taxel.
  const Eigen::Vector3d p_P = TaxelCentre(2, 6) + Eigen::Vector3d(0.0011, 0.0006, 0);
  auto press = [&](const Eigen::Vector3d& shift) {
    return Press(std::make_unique<btSphereShape>(kSphereRadius), SphereOver(p_P), shift).image;
  };
  const Eigen::MatrixXd a = press(Eigen::Vector3d::Zero());
  const Eigen::MatrixXd bx = press(Eigen::Vector3d(kPitch, 0, 0));  // pad +x: image one column -x
  const Eigen::MatrixXd by = press(Eigen::Vector3d(0, kPitch, 0));  // pad +y: image one row -y
  constexpr double kMinShiftNcc = 0.9;                              // the bar
  std::cout << "shift x: NCC " << Ncc(a.rightCols(13), bx.leftCols(13)) << " (unshifted "
            << Ncc(a.rightCols(13), bx.rightCols(13)) << "); shift y: NCC "
            << Ncc(a.bottomRows(5), by.topRows(5)) << " (unshifted "
            << Ncc(a.bottomRows(5), by.bottomRows(5)) << ")\n";
  EXPECT_GE(Ncc(a.rightCols(13), bx.leftCols(13)), kMinShiftNcc);
  EXPECT_GE(Ncc(a.bottomRows(5), by.topRows(5)), kMinShiftNcc);
  // Without undoing the shift the images do not match that well: the check has power.
  EXPECT_LT(Ncc(a.rightCols(13), bx.rightCols(13)), kMinShiftNcc);
  EXPECT_LT(Ncc(a.bottomRows(5), by.bottomRows(5)), kMinShiftNcc);
}

TEST(TactileSensor, SaturatesAtFullScale) {
  const PressResult res = Press(std::make_unique<btSphereShape>(kSphereRadius),
                                SphereOver(TaxelCentre(2, 9)), Eigen::Vector3d::Zero(), 1, 400.0);
  EXPECT_EQ(res.image.maxCoeff(), 1.0);
  EXPECT_GE(res.image.minCoeff(), 0.0);
  // Clipped counts are lost: the image under-reports a saturating load.
  EXPECT_LT(SensedNormalForce(res.image, TactilePadConfig()), res.solver_force_n);
}

TEST(TactileSensor, NoiseStatisticsMatchTheConfiguration) {
  TactilePadConfig pad = TactileScene::PadConfig();
  pad.noise_stddev_counts = 8.0;
  pad.deadband_counts = 0.0;
  TactileScene scene;
  const auto finger = scene.AddFinger(Eigen::Isometry3d::Identity(), 1.0, 0.0);
  const TactileSensor sensor(pad, scene.world(), finger.collider, TactileScene::kTimeStep);
  // 40% of full scale everywhere, so no draw is clipped.
  const double level = 0.4 * pad.max_count();
  const Eigen::MatrixXd pressure =
      Eigen::MatrixXd::Constant(6, 14, 0.4 * pad.saturation_pressure_pa);
  Rng rng(21);
  constexpr int kDraws = 200;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kDraws; ++i) {
    const Eigen::ArrayXXd counts = sensor.Digitise(pressure, rng).array() * pad.max_count();
    sum += (counts - level).sum();
    sum2 += (counts - level).square().sum();
  }
  const double n = kDraws * 84.0;
  const double mean = sum / n, stddev = std::sqrt(sum2 / n - mean * mean);
  // Rounding adds a uniform error of variance 1/12 count^2.
  const double expected = std::sqrt(8.0 * 8.0 + 1.0 / 12.0);
  // 16800 draws: standard errors 8 / sqrt(n) = 0.06 on the mean, 8 / sqrt(2 n) = 0.04 on the
  // standard deviation; allow 4 of them.
  EXPECT_NEAR(mean, 0.0, 4 * 8.0 / std::sqrt(n));
  EXPECT_NEAR(stddev, expected, 4 * 8.0 / std::sqrt(2 * n));
}

TEST(TactileSensor, NoiseOnARealContactHasTheConfiguredSpread) {
  // The default pad (2 counts of noise), pressed by the flat box and read 300 times.
  TactileScene scene;
  const auto finger = scene.AddFinger(Eigen::Isometry3d::Identity(), kPressForce, 0.02);
  const TactilePadConfig pad = TactileScene::PadConfig();
  const btRigidBody* box = scene.AddBody(
      SmallBox(), 0.0, Eigen::Translation3d(0, 0, kApproachGap) * pad.X_LP * SmallBoxPose());
  TactileSensor sensor(pad, scene.world(), finger.collider, TactileScene::kTimeStep);
  sensor.SetObject(box);
  scene.Step(kSettleSteps);
  const Eigen::MatrixXd truth =
      sensor.ComputePressure() * (pad.max_count() / pad.saturation_pressure_pa);
  Rng rng(8);
  constexpr int kReads = 300;
  double sum2 = 0;
  int n = 0;
  for (int i = 0; i < kReads; ++i) {
    const Eigen::MatrixXd counts = sensor.Sense(rng) * pad.max_count();
    for (int k = 0; k < counts.size(); ++k) {
      if (truth(k) == 0.0) continue;
      sum2 += std::pow(counts(k) - truth(k), 2);
      ++n;
    }
  }
  const double rms = std::sqrt(sum2 / n);
  // Noise plus rounding; 9600 draws give a standard error of 2 / sqrt(2 n) = 0.015 count.
  EXPECT_NEAR(rms, std::sqrt(4.0 + 1.0 / 12.0), 4 * 2.0 / std::sqrt(2.0 * n));
}

TEST(TactileSensor, SameSeedSameImage) {
  auto sphere = [] { return std::make_unique<btSphereShape>(kSphereRadius); };
  const Eigen::MatrixXd a =
      Press(sphere(), SphereOver(TaxelCentre(3, 4)), Eigen::Vector3d::Zero(), 11).image;
  const Eigen::MatrixXd b =
      Press(sphere(), SphereOver(TaxelCentre(3, 4)), Eigen::Vector3d::Zero(), 11).image;
  const Eigen::MatrixXd c =
      Press(sphere(), SphereOver(TaxelCentre(3, 4)), Eigen::Vector3d::Zero(), 12).image;
  EXPECT_TRUE(a == b);  // exact: determinism
  EXPECT_FALSE(a == c);
}

}  // namespace
}  // namespace grasp::sim
