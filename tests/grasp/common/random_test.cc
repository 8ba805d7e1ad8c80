#include "grasp/common/random.h"

#include <cmath>

#include <gtest/gtest.h>

namespace grasp {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b());
}

TEST(Rng, DifferentSeedsDiffer) {
  Rng a(1), b(2);
  EXPECT_NE(a(), b());
}

TEST(Rng, NormalMomentsMatch) {
  Rng rng(7);
  constexpr int kN = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = rng.Normal();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / kN;
  const double var = sum2 / kN - mean * mean;
  // Standard error of the mean is 1/sqrt(kN) = 0.0022; 5 sigma bounds.
  EXPECT_NEAR(mean, 0.0, 0.011);
  EXPECT_NEAR(var, 1.0, 0.016);
}

TEST(Rng, UniformIntIsInRange) {
  Rng rng(3);
  for (int i = 0; i < 10000; ++i) ASSERT_LT(rng.UniformInt(7), 7u);
}

TEST(DeriveSeed, DependsOnEveryPart) {
  const auto s = DeriveSeed(1, "006_mustard_bottle", 0);
  EXPECT_EQ(s, DeriveSeed(1, "006_mustard_bottle", 0));
  EXPECT_NE(s, DeriveSeed(2, "006_mustard_bottle", 0));
  EXPECT_NE(s, DeriveSeed(1, "005_tomato_soup_can", 0));
  EXPECT_NE(s, DeriveSeed(1, "006_mustard_bottle", 1));
}

TEST(HashString, IsFnv1a64AndChains) {
  // Published FNV-1a 64-bit test vectors.
  EXPECT_EQ(HashString(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(HashString("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(HashString("foobar"), 0x85944171f73967e8ULL);
  // Continuing from a hash is hashing the concatenation.
  EXPECT_EQ(HashString("bar", HashString("foo")), HashString("foobar"));
}

}  // namespace
}  // namespace grasp
