#pragma once
/// @file
/// Helpers for the batch-runner tests: a scratch directory and a deterministic trial function.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "batch/batch_runner.h"
#include "grasp/common/atomic_file.h"
#include "grasp/common/random.h"

namespace grasp::testing {

/// A fresh directory under the system temp folder, removed at destruction.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("grasp_test_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The bytes of a file ("" if missing).
inline std::string ReadBytes(const std::filesystem::path& path) {
  return std::filesystem::exists(path) ? ReadWholeFile(path) : std::string();
}

/// A deterministic trial: seeded draws from the key, plus a wall-clock timing field that must
/// not reach the canonical file.
inline nlohmann::json FakeTrial(const cli::TrialKey& key) {
  Rng rng(DeriveSeed(7, key.object, static_cast<std::uint64_t>(key.seed_index)));
  nlohmann::json line;
  line["object"] = key.object;
  line["seed"] = key.seed_index;
  line["status"] = "ok";
  line["initial"]["p"] = rng.Uniform();
  line["noise"] = rng.Normal();
  line["timing"]["started_ns"] = std::chrono::steady_clock::now().time_since_epoch().count();
  return line;
}

}  // namespace grasp::testing
