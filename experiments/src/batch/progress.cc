#include "batch/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "grasp/common/error.h"

namespace grasp::cli {

ProgressStyle ParseProgressStyle(const std::string& text) {
  if (text == "auto") return ProgressStyle::kAuto;
  if (text == "bar") return ProgressStyle::kBar;
  if (text == "log") return ProgressStyle::kLog;
  if (text == "none") return ProgressStyle::kNone;
  throw InputError("--progress: unknown style '" + text + "' (expected auto, bar, log or none)");
}

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long total = std::lround(seconds);
  char buffer[32];
  if (total < 60) {
    std::snprintf(buffer, sizeof(buffer), "%lds", total);
  } else if (total < 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", total / 3600, (total % 3600) / 60);
  }
  return buffer;
}

std::string FormatProgressLine(int done, int total, int skipped, double elapsed_s, int bar_width) {
  const double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
  std::string line;
  if (bar_width > 0) {
    const int filled = std::clamp(static_cast<int>(fraction * bar_width), 0, bar_width);
    line.reserve(static_cast<std::size_t>(bar_width) + 3);
    line.push_back('[');
    line.append(static_cast<std::size_t>(filled), '#');
    line.append(static_cast<std::size_t>(bar_width - filled), '.');
    line.append("] ");
  }
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), "%d/%d (%d%%)", done, total,
                static_cast<int>(std::floor(100.0 * fraction)));
  line += buffer;
  const int ran = done - skipped;
  if (ran > 0 && elapsed_s > 0.0) {
    const double per_trial_s = elapsed_s / ran;
    std::snprintf(buffer, sizeof(buffer), "  %.1f trials/min", 60.0 / per_trial_s);
    line += buffer;
    line += "  ETA " + FormatDuration(per_trial_s * (total - done));
  }
  line += "  elapsed " + FormatDuration(elapsed_s);
  return line;
}

ProgressReporter::ProgressReporter(int total, int skipped, ProgressStyle style, std::FILE* stream)
    : total_(total),
      skipped_(skipped),
      done_(skipped),
      style_(style),
      stream_(stream),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {
  if (style_ == ProgressStyle::kAuto) {
    style_ = ::isatty(::fileno(stream_)) ? ProgressStyle::kBar : ProgressStyle::kLog;
  }
  if (style_ == ProgressStyle::kLog) {
    std::fprintf(stream_, "batch: %d trials, %d already done, %d to run\n", total_, skipped_,
                 total_ - skipped_);
    std::fflush(stream_);
  }
}

void ProgressReporter::Tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  Print(false);
}

void ProgressReporter::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  Print(true);
}

void ProgressReporter::Print(bool final_line) {
  if (style_ == ProgressStyle::kNone) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (style_ == ProgressStyle::kBar) {
    // Redraw at most 10 times a second (plus the last line) to keep the terminal cheap.
    if (!final_line && now - last_print_ < std::chrono::milliseconds(100)) return;
    std::fprintf(stream_, "\r%s\033[K%s",
                 FormatProgressLine(done_, total_, skipped_, elapsed_s, 30).c_str(),
                 final_line ? "\n" : "");
  } else {
    const int decile = total_ > 0 ? 10 * done_ / total_ : 10;
    const bool due = decile > last_logged_decile_ || now - last_print_ > std::chrono::seconds(60);
    if (!final_line && !due) return;
    last_logged_decile_ = decile;
    std::fprintf(stream_, "batch: %s\n",
                 FormatProgressLine(done_, total_, skipped_, elapsed_s, 0).c_str());
  }
  last_print_ = now;
  std::fflush(stream_);
}

}  // namespace grasp::cli
