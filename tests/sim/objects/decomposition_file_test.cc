#include "objects/decomposition_file.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "test_utilities/object_test_utilities.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;
using grasp::testing::ScopedTempDir;

TEST(DecompositionFile, RoundTripsExactlyAndRejectsCorruptFiles) {
  ScopedTempDir tmp;
  Eigen::Matrix3Xd a(3, 2), b(3, 1);
  a << 0.1, 1.0 / 3.0, -2e-17, 5.0, 7.25, 1e-300;
  b << -0.0, 123456.789, 2.0 / 7.0;
  WriteDecompositionFile(tmp.path() / "x.parts", {a, b});
  const auto read = ReadDecompositionFile(tmp.path() / "x.parts");
  ASSERT_EQ(read.size(), 2u);
  EXPECT_TRUE(read[0] == a);  // exact: shortest round-trip decimals
  EXPECT_TRUE(read[1] == b);
  // The format, byte for byte (the cache key names it: a change needs a new magic line).
  EXPECT_EQ(ReadWholeFile(tmp.path() / "x.parts"),
            "grasp-convex-decomposition 1\nparts 2\npoints 2\n0.1 -2e-17 7.25\n"
            "0.3333333333333333 5 1e-300\npoints 1\n-0 123456.789 0.2857142857142857\nend\n");
  grasp::testing::WriteTextFile(tmp.path() / "bad.parts",
                                "grasp-convex-decomposition 1\nparts 1\npoints 2\n1 2 3\n");
  GRASP_EXPECT_THROW_MESSAGE(ReadDecompositionFile(tmp.path() / "bad.parts"), InputError,
                             "bad.parts:5: expected three numbers");
  // No temporary files are left behind by the atomic write.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace grasp::sim
