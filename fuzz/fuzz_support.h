#pragma once
/// @file
/// Helpers shared by the libFuzzer harnesses in fuzz/.
///
/// The contract every harness checks: a parser either accepts its input or rejects it cleanly,
/// by throwing grasp::InputError, std::invalid_argument or nlohmann::json::exception. Anything
/// else is a finding: a crash, an abort, a sanitizer report, a hang, an escaping exception of
/// another type (reported here with its type and message, then aborted so that libFuzzer saves
/// the input), or a rejection from a file loader whose message does not name the file.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <typeinfo>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "grasp/common/error.h"

namespace grasp::fuzz {

/// Prints `what` as a finding and aborts (libFuzzer then writes the crashing input).
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "grasp fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Aborts with `what` unless `condition` holds: for properties of an accepted input.
inline void Check(bool condition, const std::string& what) {
  if (!condition) Finding(what);
}

/// The input as a string (it may hold any bytes, including NUL).
inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// `grasp_fuzz_<pid><suffix>` in the temporary directory, removed (with its contents, if a
/// folder) when the process exits normally, as libFuzzer does at the end of -max_total_time.
/// Call once per suffix: each call registers one removal.
inline std::filesystem::path ScratchPath(const std::string& suffix) {
  static std::vector<std::filesystem::path> paths;
  if (paths.empty()) {
    std::atexit([] {
      std::error_code ignored;
      for (const auto& p : paths) std::filesystem::remove_all(p, ignored);
    });
  }
  paths.push_back(std::filesystem::temp_directory_path() /
                  ("grasp_fuzz_" + std::to_string(::getpid()) + suffix));
  return paths.back();
}

/// A per-process scratch file ScratchPath(suffix), rewritten with each input: the loaders under
/// test read files, not buffers.
inline std::filesystem::path WriteScratchFile(std::string_view bytes, const std::string& suffix) {
  static const std::filesystem::path path = ScratchPath(suffix);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) Finding("cannot write the scratch file " + path.string());
  return path;
}

/// Runs `parse()`; a clean rejection returns false, acceptance true, anything else aborts.
/// `must_name` (if not empty) has to appear in every rejection message: the file the loader read.
template <typename F>
bool AcceptsOrRejectsCleanly(F&& parse, const std::string& must_name = {}) {
  const auto check_message = [&](const char* kind, const char* message) {
    if (!must_name.empty() && std::string_view(message).find(must_name) == std::string_view::npos) {
      Finding(std::string(kind) + " does not name the file '" + must_name + "': " + message);
    }
  };
  try {
    parse();
    return true;
  } catch (const InputError& e) {
    check_message("InputError", e.what());
  } catch (const std::invalid_argument& e) {
    check_message("std::invalid_argument", e.what());
  } catch (const nlohmann::json::exception& e) {
    // A raw JSON exception is a clean rejection only for the from_json entry points; a file
    // loader must have wrapped it (must_name is set for those).
    check_message("nlohmann::json::exception", e.what());
  } catch (const std::exception& e) {
    Finding(std::string("escaped exception of type ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    Finding("escaped exception of a non-std type");
  }
  return false;
}

}  // namespace grasp::fuzz
