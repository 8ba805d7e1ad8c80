// libFuzzer harness: the YCB mirror's manifest.tsv (sim: YcbManifest::Load, through ReadTsv).
//
// The input is the manifest of a scratch mirror that holds two mesh files, obj/textured.obj and
// obj/textured_coacd_0.stl (empty: the manifest loader only checks that listed files exist), so
// that entries naming them get past the existence check. Every rejection must be an InputError
// naming manifest.tsv; an accepted manifest has unique, non-empty ids with positive sizes.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

#include "fuzz_support.h"
#include "grasp_sim/objects/ycb_manifest.h"

namespace {

namespace fs = std::filesystem;

// The scratch mirror, created once per process.
const fs::path& MirrorDir() {
  static const fs::path dir = [] {
    const fs::path d = grasp::fuzz::ScratchPath("_ycb");
    fs::create_directories(d / "obj");
    for (const char* mesh : {"obj/textured.obj", "obj/textured_coacd_0.stl"}) {
      std::ofstream(d / mesh).put('\n');
    }
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path manifest_file = MirrorDir() / "manifest.tsv";
  {
    std::ofstream out(manifest_file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) grasp::fuzz::Finding("cannot write " + manifest_file.string());
  }
  std::optional<grasp::sim::YcbManifest> manifest;
  if (!grasp::fuzz::AcceptsOrRejectsCleanly(
          [&] { manifest.emplace(grasp::sim::YcbManifest::Load(MirrorDir())); },
          manifest_file.string())) {
    return 0;
  }
  std::set<std::string> ids;
  for (const grasp::sim::YcbManifestEntry& e : manifest->entries()) {
    grasp::fuzz::Check(!e.id.empty() && ids.insert(e.id).second, "empty or repeated id");
    grasp::fuzz::Check(e.mass_kg >= 0.0 && std::isfinite(e.mass_kg), "bad mass");
    for (double b : e.bbox_m) grasp::fuzz::Check(b > 0.0 && std::isfinite(b), "bad bbox");
    grasp::fuzz::Check(e.triangles > 0, "non-positive triangle count");
    grasp::fuzz::Check(manifest->Contains(e.id), "listed id not found");
  }
  return 0;
}
