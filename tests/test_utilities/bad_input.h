#pragma once
/// @file
/// Helpers for the *_bad_input_test.cc files: scratch files holding one bad input each, and an
/// expectation that a loader's message names both the file and the offending field.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace grasp::testing {

/// A file under the test's temporary directory that is removed again at the end of the scope.
/// The name carries the test name so that parallel ctest runs never share a file.
class ScratchFile {
 public:
  /// Writes `contents` (any bytes) to a new file called `<test name>_<name>`.
  ScratchFile(const std::string& name, const std::string& contents) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test = info ? std::string(info->test_suite_name()) + "_" + info->name() : "t";
    path_ = std::filesystem::temp_directory_path() / (test + "_" + name);
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << contents;
  }
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// EXPECT that `statement` throws `exception_type` whose message contains both `file` (the
/// path as a string) and `field`.
#define GRASP_EXPECT_THROW_NAMING(statement, exception_type, file, field)              \
  do {                                                                                 \
    try {                                                                              \
      statement;                                                                       \
      ADD_FAILURE() << "expected " #exception_type " from " #statement;                \
    } catch (const exception_type& e) {                                                \
      const std::string message = e.what();                                            \
      EXPECT_NE(message.find(file), std::string::npos) << "no file in: " << message;   \
      EXPECT_NE(message.find(field), std::string::npos) << "no field in: " << message; \
    }                                                                                  \
  } while (false)

}  // namespace grasp::testing
