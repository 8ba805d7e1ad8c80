#include "objects/decomposition_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "objects/shortest_decimal.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void FailCacheFile(const fs::path& file, int line, const std::string& problem) {
  throw InputError(file.string() + ":" + std::to_string(line) + ": " + problem);
}

double ParseDouble(const std::string& token, const fs::path& file, int line) {
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size() ||
      !std::isfinite(value)) {
    FailCacheFile(file, line, "bad number '" + token + "'");
  }
  return value;
}

}  // namespace

void WriteDecompositionFile(const fs::path& file, const std::vector<Eigen::Matrix3Xd>& parts) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec)
    throw InputError(file.parent_path().string() + ": cannot create cache folder: " + ec.message());
  std::ostringstream text;
  text << kDecompositionFileMagic << "\nparts " << parts.size() << "\n";
  for (const Eigen::Matrix3Xd& part : parts) {
    text << "points " << part.cols() << "\n";
    for (Eigen::Index i = 0; i < part.cols(); ++i) {
      text << ShortestDecimal(part(0, i)) << ' ' << ShortestDecimal(part(1, i)) << ' '
           << ShortestDecimal(part(2, i)) << "\n";
    }
  }
  text << "end\n";
  // Readers (concurrent batch workers) see all of the file or none of it.
  WriteFileAtomically(file, text.str());
}

std::vector<Eigen::Matrix3Xd> ReadDecompositionFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read decomposition cache file");
  std::string line;
  int line_no = 1;
  if (!std::getline(in, line) || line != kDecompositionFileMagic)
    FailCacheFile(file, line_no, "not a decomposition file");
  auto header = [&](const std::string& word) {
    ++line_no;
    std::string got;
    long count = -1;
    if (!std::getline(in, line) || !(std::istringstream(line) >> got >> count) || got != word ||
        count < 0) {
      FailCacheFile(file, line_no, "expected '" + word + " <count>'");
    }
    return count;
  };
  const long num_parts = header("parts");
  std::vector<Eigen::Matrix3Xd> parts;
  for (long p = 0; p < num_parts; ++p) {
    Eigen::Matrix3Xd points(3, header("points"));
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      ++line_no;
      std::string x, y, z;
      if (!std::getline(in, line) || !(std::istringstream(line) >> x >> y >> z)) {
        FailCacheFile(file, line_no, "expected three numbers");
      }
      points.col(i) << ParseDouble(x, file, line_no), ParseDouble(y, file, line_no),
          ParseDouble(z, file, line_no);
    }
    parts.push_back(std::move(points));
  }
  if (!std::getline(in, line) || line != "end")
    FailCacheFile(file, line_no + 1, "truncated (no 'end')");
  if (parts.empty()) FailCacheFile(file, 2, "no parts");
  return parts;
}

}  // namespace grasp::sim
