#include "batch/trial_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"

namespace grasp::cli {
namespace {

std::string ErrnoText() { return std::strerror(errno); }

nlohmann::json ParseLine(const std::filesystem::path& path, int line_number,
                         const std::string& text) {
  const std::string where = path.string() + ":" + std::to_string(line_number);
  nlohmann::json line = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (line.is_discarded()) throw InputError(where + ": not valid JSON");
  if (!line.is_object()) throw InputError(where + ": a trial line must be a JSON object");
  const auto key = line.find(kKeyField);
  if (key == line.end() || !key->is_string() || key->get<std::string>().empty()) {
    throw InputError(where + ": missing or empty string field \"key\"");
  }
  return line;
}

// Adds `line` under its key unless an equal (canonical) line is there; throws on disagreement.
void AddUnique(std::map<std::string, nlohmann::json>& trials, nlohmann::json line,
               const std::string& where, const std::map<std::string, std::string>& origins) {
  const std::string key = line[kKeyField].get<std::string>();
  const auto it = trials.find(key);
  if (it == trials.end()) {
    trials.emplace(key, std::move(line));
    return;
  }
  if (CanonicalTrial(it->second) != CanonicalTrial(line)) {
    const auto origin = origins.find(key);
    throw InputError(where + ": trial \"" + key + "\" disagrees with its earlier line" +
                     (origin != origins.end() ? " in " + origin->second : std::string()));
  }
}

void WriteAll(int fd, const std::string& data, const std::filesystem::path& path) {
  std::size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path.string() + ": write failed: " + ErrnoText());
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

nlohmann::json CanonicalTrial(const nlohmann::json& line) {
  nlohmann::json canonical = line;
  if (canonical.is_object()) canonical.erase(kTimingField);
  return canonical;
}

TrialLogContents ReadTrialLog(const std::filesystem::path& path) {
  TrialLogContents contents;
  if (!std::filesystem::exists(path)) return contents;
  const std::string text = ReadWholeFile(path);
  std::map<std::string, std::string> origins;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {  // A write cut by a kill: not a finished trial.
      contents.dropped_partial_line = true;
      break;
    }
    ++line_number;
    const std::string where = path.string() + ":" + std::to_string(line_number);
    const std::string line_text = text.substr(begin, end - begin);
    if (line_text.find_first_not_of(" \t\r") != std::string::npos) {
      nlohmann::json line = ParseLine(path, line_number, line_text);
      const std::string key = line[kKeyField].get<std::string>();
      AddUnique(contents.trials, std::move(line), where, origins);
      origins.emplace(key, where);
    }
    begin = end + 1;
    contents.valid_bytes = begin;
  }
  return contents;
}

void WriteCanonicalFile(const std::filesystem::path& path,
                        const std::map<std::string, nlohmann::json>& trials) {
  std::string data;
  for (const auto& [key, line] : trials) data += CanonicalTrial(line).dump() + "\n";
  WriteFileAtomically(path, data);
}

void WriteMergedLog(const std::filesystem::path& path,
                    const std::map<std::string, nlohmann::json>& trials) {
  std::string data;
  for (const auto& [key, line] : trials) data += line.dump() + "\n";
  WriteFileAtomically(path, data);
}

std::map<std::string, nlohmann::json> MergeTrialFiles(
    const std::vector<std::filesystem::path>& paths) {
  std::map<std::string, nlohmann::json> merged;
  std::map<std::string, std::string> origins;
  for (const std::filesystem::path& path : paths) {
    if (!std::filesystem::is_regular_file(path)) {
      throw InputError(path.string() + ": no such trial file");
    }
    TrialLogContents contents = ReadTrialLog(path);
    if (contents.dropped_partial_line) {
      throw InputError(path.string() +
                       ": ends in a partial line (an interrupted shard?); "
                       "resume that shard before merging");
    }
    for (auto& [key, line] : contents.trials) {
      AddUnique(merged, std::move(line), path.string(), origins);
      origins.emplace(key, path.string());
    }
  }
  return merged;
}

TrialLogWriter::TrialLogWriter(const std::filesystem::path& path, std::uintmax_t valid_bytes,
                               bool sync)
    : path_(path), sync_(sync) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const bool existed = std::filesystem::exists(path);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path.string() + ": cannot open for appending: " + ErrnoText());
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0) {
    const std::string error = ErrnoText();
    ::close(fd_);
    throw InputError(path.string() + ": cannot truncate the partial last line: " + error);
  }
  if (!existed) FsyncDirectoryOf(path);
}

TrialLogWriter::~TrialLogWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialLogWriter::Append(const nlohmann::json& line) {
  const std::string data = line.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  WriteAll(fd_, data, path_);
  if (sync_ && ::fsync(fd_) != 0)
    throw InputError(path_.string() + ": fsync failed: " + ErrnoText());
}

std::vector<nlohmann::json> ReadTrialLines(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": no such trials file");
  TrialLogContents contents = ReadTrialLog(path);
  if (contents.dropped_partial_line) {
    throw InputError(path.string() +
                     ": ends in a partial line (an interrupted run?); resume it first");
  }
  std::vector<nlohmann::json> lines;
  for (auto& entry : contents.trials) lines.push_back(std::move(entry.second));
  return lines;
}

}  // namespace grasp::cli
