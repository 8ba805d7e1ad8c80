#include "grasp_sim/objects/ycb_manifest.h"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "grasp/common/error.h"
#include "objects/tsv_table.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRequiredColumns[] = {
    "id",        "mass_kg",     "bbox_x_m",       "bbox_y_m",    "bbox_z_m",
    "triangles", "visual_file", "collision_file", "source_repo", "source_commit"};

// Makes a path from the manifest absolute and checks that the file exists.
fs::path MeshPath(const TsvRow& row, const std::string& column, const std::string& relative) {
  if (relative.empty()) row.Fail(column, relative, "empty file name");
  const fs::path path = row.table->file.parent_path() / relative;
  std::error_code error;  // e.g. a name too long for the file system: bad input, not a crash
  const fs::file_status status = fs::status(path, error);
  if (error && status.type() != fs::file_type::not_found) {
    row.Fail(column, relative,
             "cannot check the mesh file " + path.string() + ": " + error.message());
  }
  if (!fs::is_regular_file(status)) {
    row.Fail(column, relative, "mesh file not found: " + path.string());
  }
  return path;
}

YcbManifestEntry ParseManifestEntry(const TsvRow& row) {
  YcbManifestEntry e;
  e.line = row.line;
  e.id = row.Text("id");
  if (e.id.empty()) row.Fail("id", e.id, "empty id");
  // An empty or '-' mass means "not published": the loader uses volume x material density.
  const std::string& mass = row.Text("mass_kg");
  e.mass_kg = (mass.empty() || mass == "-") ? 0.0 : row.PositiveNumber("mass_kg");
  e.bbox_m = {row.PositiveNumber("bbox_x_m"), row.PositiveNumber("bbox_y_m"),
              row.PositiveNumber("bbox_z_m")};
  const double triangles = row.PositiveNumber("triangles");
  if (triangles > std::numeric_limits<int>::max()) {  // before the cast: out of range is UB
    row.Fail("triangles", row.Text("triangles"), "too large");
  }
  if (triangles != static_cast<double>(static_cast<int>(triangles))) {
    row.Fail("triangles", row.Text("triangles"), "not an integer");
  }
  e.triangles = static_cast<int>(triangles);
  e.visual_file = MeshPath(row, "visual_file", row.Text("visual_file"));
  // An empty or '-' list means "no convex parts": the loader decomposes the visual mesh.
  const std::string& collision = row.Text("collision_file");
  std::stringstream parts(collision == "-" ? std::string() : collision);
  for (std::string part; std::getline(parts, part, ';');) {
    e.collision_files.push_back(MeshPath(row, "collision_file", part));
  }
  e.source_repo = row.Text("source_repo");
  e.source_commit = row.Text("source_commit");
  return e;
}

}  // namespace

YcbManifest YcbManifest::Load(const fs::path& dir) {
  const fs::path file = dir / "manifest.tsv";
  if (!fs::is_directory(dir)) {
    throw InputError("YCB directory " + dir.string() + " does not exist (from --ycb-dir or " +
                     kYcbDirEnvVar + ")");
  }
  if (!fs::is_regular_file(file)) {
    throw InputError(file.string() + ": no manifest.tsv in the YCB directory " + dir.string());
  }
  const TsvTable table = ReadTsv(file, kRequiredColumns);
  YcbManifest manifest;
  manifest.dir_ = dir;
  std::set<std::string> seen;
  for (const TsvRow& row : table.rows) {
    YcbManifestEntry entry = ParseManifestEntry(row);
    if (!seen.insert(entry.id).second) row.Fail("id", entry.id, "id listed twice");
    manifest.entries_.push_back(std::move(entry));
  }
  if (manifest.entries_.empty()) throw InputError(file.string() + ": no objects listed");
  return manifest;
}

std::vector<std::string> YcbManifest::ids() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const YcbManifestEntry& e : entries_) out.push_back(e.id);
  return out;
}

const YcbManifestEntry* YcbManifest::FindOrNull(std::string_view id) const {
  for (const YcbManifestEntry& e : entries_) {
    if (e.id == id) return &e;
  }
  return nullptr;
}

const YcbManifestEntry& YcbManifest::Find(std::string_view id) const {
  const YcbManifestEntry* e = FindOrNull(id);
  if (e == nullptr) {
    throw InputError("unknown object id '" + std::string(id) + "': not listed in " +
                     (dir_ / "manifest.tsv").string());
  }
  return *e;
}

std::optional<fs::path> ResolveYcbDir(const std::optional<std::string>& flag_value) {
  if (flag_value && !flag_value->empty()) return fs::path(*flag_value);
  const char* env = std::getenv(kYcbDirEnvVar);
  if (env != nullptr && *env != '\0') return fs::path(env);
  return std::nullopt;
}

}  // namespace grasp::sim
