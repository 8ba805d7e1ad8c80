#include "grasp/common/parallel_for.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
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

#if defined(__SANITIZE_ADDRESS__)
#define GRASP_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRASP_TEST_UNDER_ASAN 1
#endif
#endif

// In a child process whose address space has no room for another thread's stack, std::thread
// throws std::system_error: the loop must still call every index once, on the calling thread.
TEST(ParallelFor, RunsOnFewerThreadsWhenTheSystemRefusesOne) {
#ifdef GRASP_TEST_UNDER_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves the address space this test limits";
#else
  std::vector<int> calls(100, 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;  // the address space in use, in pages
    const auto in_use = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE));
    const rlimit limit{in_use + (rlim_t{1} << 18), in_use + (rlim_t{1} << 18)};  // 256 kB spare
    if (pages <= 0 || setrlimit(RLIMIT_AS, &limit) != 0) _exit(3);
    // glibc reuses the stacks of joined threads: hold threads unjoined until none is left.
    std::vector<std::thread> held;
    held.reserve(64);
    bool refused = false;
    try {
      while (held.size() < 64) held.emplace_back([] {});
    } catch (const std::system_error&) {
      refused = true;
    }
    if (!refused) _exit(4);  // the limit did not take: nothing to test
    try {
      ParallelFor(100, 4, [&](int i) { calls[static_cast<std::size_t>(i)] += i + 1; });
    } catch (...) {
      _exit(2);
    }
    for (std::thread& t : held) t.join();
    for (int i = 0; i < 100; ++i) {
      if (calls[static_cast<std::size_t>(i)] != i + 1) _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child died (signal " << WTERMSIG(status) << ")";
  if (WEXITSTATUS(status) == 4) GTEST_SKIP() << "64 threads fit in a 256 kB address-space margin";
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "1: an index was not called once; 2: it threw; 3: no limit set";
#endif
}

TEST(ParallelFor, ResolveThreads) {
  EXPECT_EQ(ResolveThreads(3), 3);
  EXPECT_GE(ResolveThreads(0), 1);
  EXPECT_GE(ResolveThreads(-1), 1);
}

}  // namespace
}  // namespace grasp
