#pragma once
/// @file
/// Progress of a batch on stderr: a redrawn bar with rate and ETA when stderr is a terminal,
/// otherwise (a log file, a Slurm job) sparse plain lines, at most one per 10% of the work or per
/// minute. Progress output never goes into any results file.

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace grasp::cli {

/// How progress is shown.
enum class ProgressStyle {
  kAuto,  ///< kBar when the stream is a terminal, else kLog.
  kBar,   ///< A single line redrawn with '\r'.
  kLog,   ///< Plain lines, at most one per 10% of the work or per 60 s.
  kNone,  ///< Nothing.
};

/// Parses "auto", "bar", "log" or "none".
/// @throws InputError naming the value otherwise.
ProgressStyle ParseProgressStyle(const std::string& text);

/// A duration for humans: "42s", "3m05s", "2h07m".
std::string FormatDuration(double seconds);

/// One progress line: "[#####.....]  57/210 (27%)  3.1 trials/min  ETA 49m12s"; `done` counts
/// the trials finished in this session plus `skipped` (done by an earlier run), the rate and ETA
/// use only this session's trials. `bar_width` 0 leaves the bar out.
std::string FormatProgressLine(int done, int total, int skipped, double elapsed_s, int bar_width);

/// Thread-safe progress reporter for one batch.
class ProgressReporter {
 public:
  /// `total` trials of which `skipped` were done before this run.
  ProgressReporter(int total, int skipped, ProgressStyle style, std::FILE* stream = stderr);

  /// Records one more finished trial and redraws or logs when due.
  void Tick();

  /// Prints the final line (and ends the bar's line).
  void Finish();

 private:
  void Print(bool final_line);

  int total_;
  int skipped_;
  int done_;
  ProgressStyle style_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  int last_logged_decile_{-1};
  std::mutex mutex_;
};

}  // namespace grasp::cli
