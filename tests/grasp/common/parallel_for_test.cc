#include "grasp/common/parallel_for.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace grasp {
namespace {

TEST(ParallelFor, CallsEveryIndexOnceIntoItsSlot) {
  for (const int threads : {1, 2, 3, 8, 0}) {
    std::vector<int> calls(100, 0);
    ParallelFor(100, threads, [&](int i) { calls[static_cast<std::size_t>(i)] += i + 1; });
    for (int i = 0; i < 100; ++i) ASSERT_EQ(calls[static_cast<std::size_t>(i)], i + 1) << threads;
  }
  int called = 0;
  ParallelFor(0, 4, [&](int) { ++called; });
  EXPECT_EQ(called, 0);
}

TEST(ParallelFor, RethrowsTheLowestThrowingIndex) {
  for (const int threads : {1, 2, 4}) {
    try {
      ParallelFor(10, threads, [](int i) {
        if (i == 3 || i == 7) throw std::runtime_error("item " + std::to_string(i));
      });
      FAIL() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      // With threads item 7 may throw first; item 3 was handed out before it, so it runs too
      // and wins.
      EXPECT_EQ(std::string(e.what()), "item 3") << threads << " threads";
    }
  }
}

TEST(ParallelFor, ResolveThreads) {
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_GE(ResolveThreads(-1), 1);
}

}  // namespace
}  // namespace grasp
