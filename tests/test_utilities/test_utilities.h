#pragma once
/// @file
/// Shared test helpers: matrix and transform comparison, throws-with-message, the YCB directory.

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::testing {

/// Max-norm distance between two matrices, or +inf when their shapes differ.
template <typename A, typename B>
double MaxAbsDiff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  return (a - b).cwiseAbs().maxCoeff();
}

/// EXPECT that two matrices agree entrywise within `tol`.
#define GRASP_EXPECT_MATRIX_NEAR(a, b, tol) \
  EXPECT_LE(::grasp::testing::MaxAbsDiff((a), (b)), (tol)) << "a =\n" << (a) << "\nb =\n" << (b)

/// EXPECT that two poses agree: translation within `tol_m`, rotation angle within `tol_rad`.
inline ::testing::AssertionResult PosesNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                            double tol_m, double tol_rad) {
  const double dp = (a.translation() - b.translation()).norm();
  const double da = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  if (dp <= tol_m && da <= tol_rad) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "poses differ by " << dp << " m and " << da << " rad";
}

/// EXPECT that `statement` throws `exception_type` whose what() contains `substring`.
#define GRASP_EXPECT_THROW_MESSAGE(statement, exception_type, substring)  \
  do {                                                                    \
    try {                                                                 \
      statement;                                                          \
      ADD_FAILURE() << "expected " #exception_type " from " #statement;   \
    } catch (const exception_type& e) {                                   \
      EXPECT_NE(std::string(e.what()).find(substring), std::string::npos) \
          << "message was: " << e.what();                                 \
    }                                                                     \
  } while (false)

/// The YCB mirror from GRASP_YCB_DIR, or nullopt (tests that need it then GTEST_SKIP).
inline std::optional<std::filesystem::path> YcbDir() {
  const char* dir = std::getenv("GRASP_YCB_DIR");
  if (dir == nullptr || *dir == '\0') return std::nullopt;
  if (!std::filesystem::exists(std::filesystem::path(dir) / "manifest.tsv")) return std::nullopt;
  return std::filesystem::path(dir);
}

/// Root of the source tree (tests run with it as working directory; see tests/CMakeLists.txt).
inline std::filesystem::path SourceDir() { return std::filesystem::current_path(); }

}  // namespace grasp::testing
