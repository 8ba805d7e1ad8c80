#include "batch/run_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "experiments/batch/batch_test_utilities.h"
#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

using grasp::testing::ScratchDir;

constexpr ShardSpec kWhole{.index = 0, .count = 1};

RunFolderLock LockFolderFor(const ScratchDir& dir, int index, int count) {
  return RunFolderLock::Acquire(dir.path(), "folder", {.index = index, .count = count}, "test");
}

TEST(RunFolderLock, ASecondWriterIsRefusedNamingTheFolderAndTheFirstsPidAndCommand) {
  ScratchDir dir;
  {
    const RunFolderLock first =
        RunFolderLock::Acquire(dir.path(), "folder", kWhole, "grasp reproduce --out x");
    GRASP_EXPECT_THROW_MESSAGE(RunFolderLock::Acquire(dir.path(), "folder", kWhole, "second"),
                               InputError,
                               dir.path().string() + ": run folder is locked by pid " +
                                   std::to_string(::getpid()) + " on ");
    GRASP_EXPECT_THROW_MESSAGE(RunFolderLock::Acquire(dir.path(), "folder", kWhole, "second"),
                               InputError, "(grasp reproduce --out x), which is writing it");
    // Shards cannot join a whole-folder writer either; another resource of the folder is free.
    GRASP_EXPECT_THROW_MESSAGE(LockFolderFor(dir, 0, 2), InputError, "pid");
    const RunFolderLock log = RunFolderLock::Acquire(dir.path(), "trials.log.jsonl", kWhole, "t");
  }
  // Released with the first: the folder can be locked again.
  const RunFolderLock again = RunFolderLock::Acquire(dir.path(), "folder", kWhole, "again");
  EXPECT_TRUE(std::filesystem::exists(again.path()));
}

TEST(RunFolderLock, ShardsOfOneCountShareTheFolderButNotAShardOrAnotherCount) {
  ScratchDir dir;
  const RunFolderLock shard0 = LockFolderFor(dir, 0, 3);
  const RunFolderLock shard1 = LockFolderFor(dir, 1, 3);  // does not block
  const RunFolderLock shard2 = LockFolderFor(dir, 2, 3);
  GRASP_EXPECT_THROW_MESSAGE(LockFolderFor(dir, 1, 3), InputError, "shard-1-of-3");   // twice
  GRASP_EXPECT_THROW_MESSAGE(LockFolderFor(dir, 0, 2), InputError, "locked by pid");  // overlap
  GRASP_EXPECT_THROW_MESSAGE(RunFolderLock::Acquire(dir.path(), "folder", kWhole, "whole"),
                             InputError, "locked by pid");
}

TEST(RunFolderLock, AShardWaitsForNoDeadShardOfAnotherCount) {
  ScratchDir dir;
  { const RunFolderLock old = LockFolderFor(dir, 0, 2); }  // its file stays, unlocked
  const RunFolderLock now = LockFolderFor(dir, 0, 4);
  const RunFolderLock whole = RunFolderLock::Acquire(dir.path(), "log", kWhole, "whole");
  EXPECT_EQ(now.path().filename(), "folder.shard-0-of-4");
}

// A child process takes the lock and is killed with SIGKILL: the lock is held while it lives
// (the message names its pid) and free at once after.
TEST(RunFolderLock, IsFreeAgainWhenItsHolderIsKilled) {
  ScratchDir dir;
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(ready[0]);
    const RunFolderLock held = RunFolderLock::Acquire(dir.path(), "folder", kWhole, "child");
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) std::_Exit(3);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char byte = 0;
  ASSERT_EQ(::read(ready[0], &byte, 1), 1);
  ::close(ready[0]);
  GRASP_EXPECT_THROW_MESSAGE(RunFolderLock::Acquire(dir.path(), "folder", kWhole, "parent"),
                             InputError, "locked by pid " + std::to_string(child) + " on ");
  ASSERT_EQ(::kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  const RunFolderLock after = RunFolderLock::Acquire(dir.path(), "folder", kWhole, "parent");
  EXPECT_TRUE(std::filesystem::exists(after.path()));
}

TEST(RunFolderLock, TheCommandLineIsThisProcesss) {
  EXPECT_NE(CurrentCommandLine("fallback").find("experiments_batch_tests"), std::string::npos);
}

}  // namespace
}  // namespace grasp::cli
