#include "batch/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "grasp/common/error.h"
#include "test_utilities/test_utilities.h"

namespace grasp::cli {
namespace {

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(FormatDuration(42.4), "42s");
  EXPECT_EQ(FormatDuration(185), "3m05s");
  EXPECT_EQ(FormatDuration(7625), "2h07m");
  EXPECT_EQ(FormatDuration(-1), "?");
}

TEST(Progress, EtaUsesOnlyThisSessionsTrials) {
  // 10 skipped (resumed), 20 run in 60 s: 3 s a trial, 70 left -> ETA 3m30s.
  const std::string line = FormatProgressLine(30, 100, 10, 60.0, 10);
  EXPECT_EQ(line, "[###.......] 30/100 (30%)  20.0 trials/min  ETA 3m30s  elapsed 1m00s");
  EXPECT_EQ(FormatProgressLine(0, 5, 0, 0.0, 0), "0/5 (0%)  elapsed 0s");
}

TEST(Progress, LogStyleWritesSparseLines) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  {
    ProgressReporter progress(100, 0, ProgressStyle::kLog, stream);
    for (int i = 0; i < 100; ++i) progress.Tick();
    progress.Finish();
  }
  std::rewind(stream);
  int lines = 0;
  for (int c = std::fgetc(stream); c != EOF; c = std::fgetc(stream)) lines += c == '\n' ? 1 : 0;
  std::fclose(stream);
  // A header, one line per decile reached (0%..100%: 11) and the final line.
  EXPECT_EQ(lines, 13);
}

TEST(Progress, ParsesStyles) {
  EXPECT_EQ(ParseProgressStyle("bar"), ProgressStyle::kBar);
  GRASP_EXPECT_THROW_MESSAGE(ParseProgressStyle("fancy"), InputError, "unknown style 'fancy'");
}

}  // namespace
}  // namespace grasp::cli
