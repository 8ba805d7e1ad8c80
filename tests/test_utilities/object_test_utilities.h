#pragma once
/// @file
/// Test helpers for the object loaders: a scratch directory and small file writers.

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <gtest/gtest.h>
#include <unistd.h>

namespace grasp::testing {

/// A fresh directory under the system temp folder, removed with its contents on destruction.
/// Named after the running test and the process id, so parallel ctest runs do not collide.
class ScopedTempDir {
 public:
  ScopedTempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "grasp_test_";
    if (info != nullptr) name += std::string(info->test_suite_name()) + "_" + info->name();
    // Appended piecewise: "_" + std::string trips GCC 12's -Wrestrict false positive (PR 105329).
    name += '_';
    name += std::to_string(::getpid());
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScopedTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to `file`, creating parent folders.
inline void WriteTextFile(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  out << text;
}

}  // namespace grasp::testing
