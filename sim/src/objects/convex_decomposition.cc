#include "grasp_sim/objects/convex_decomposition.h"

#include <HACD/hacdHACD.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "grasp/common/atomic_file.h"
#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/common/yaml_map.h"
#include "grasp_sim/objects/mass_properties.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCacheMagic = "grasp-convex-decomposition 1";
// HACD normalises the mesh so that its longest edge is this long (hacdHACD.cpp NormalizeData).
constexpr double kHacdNormalisedSize = 1000.0;
// A concavity bound no cluster reaches: merge down to the requested count.
constexpr double kUnboundedConcavity = 1e9;

std::string ShortestDecimal(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

// The grid-clustered mesh: one point per occupied cell, the cell of every original vertex.
struct ClusteredMesh {
  std::vector<HACD::Vec3<HACD::Real>> points;
  std::vector<HACD::Vec3<long>> triangles;
  std::vector<long> cell_of_vertex;
};

ClusteredMesh ClusterVertices(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                              int grid_cells) {
  const Eigen::Vector3d lo = vertices.rowwise().minCoeff();
  const double extent = (vertices.rowwise().maxCoeff() - lo).maxCoeff();
  const double cell = extent / grid_cells;
  ClusteredMesh out;
  std::map<std::array<long, 3>, long> cell_index;
  std::vector<Eigen::Vector4d> sums;  // (sum of positions, count) per cell
  out.cell_of_vertex.resize(static_cast<std::size_t>(vertices.cols()));
  for (Eigen::Index v = 0; v < vertices.cols(); ++v) {
    std::array<long, 3> key{};
    for (int k = 0; k < 3; ++k) {
      key[k] =
          std::min<long>(grid_cells - 1, std::lround(std::floor((vertices(k, v) - lo[k]) / cell)));
    }
    const auto [it, inserted] = cell_index.emplace(key, static_cast<long>(sums.size()));
    if (inserted) sums.push_back(Eigen::Vector4d::Zero());
    sums[static_cast<std::size_t>(it->second)] +=
        Eigen::Vector4d(vertices(0, v), vertices(1, v), vertices(2, v), 1.0);
    out.cell_of_vertex[static_cast<std::size_t>(v)] = it->second;
  }
  for (const Eigen::Vector4d& s : sums)
    out.points.emplace_back(s[0] / s[3], s[1] / s[3], s[2] / s[3]);
  std::set<std::array<long, 3>> seen;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    std::array<long, 3> tri{};
    for (int k = 0; k < 3; ++k)
      tri[k] = out.cell_of_vertex[static_cast<std::size_t>(triangles(k, t))];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    std::array<long, 3> sorted = tri;
    std::sort(sorted.begin(), sorted.end());
    if (!seen.insert(sorted).second) continue;
    out.triangles.emplace_back(tri[0], tri[1], tri[2]);
  }
  return out;
}

// HACD's partition of the clustered triangles (one cluster index per triangle) and the count.
std::vector<long> RunHacd(ClusteredMesh mesh, const DecompositionParams& p, std::size_t min_parts,
                          double concavity, std::size_t* num_parts) {
  HACD::HACD hacd;
  hacd.SetPoints(mesh.points.data());
  hacd.SetNPoints(mesh.points.size());
  hacd.SetTriangles(mesh.triangles.data());
  hacd.SetNTriangles(mesh.triangles.size());
  hacd.SetCompacityWeight(p.compacity_weight);
  hacd.SetVolumeWeight(p.volume_weight);
  hacd.SetNClusters(min_parts);
  hacd.SetNVerticesPerCH(static_cast<std::size_t>(p.max_hull_vertices));
  hacd.SetConcavity(concavity);
  hacd.SetConnectDist(p.connect_distance * kHacdNormalisedSize);
  hacd.SetAddExtraDistPoints(p.add_extra_distance_points);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(p.add_face_points);
  if (!hacd.Compute()) return {};
  *num_parts = hacd.GetNClusters();
  return std::vector<long>(hacd.GetPartition(), hacd.GetPartition() + mesh.triangles.size());
}

// At most `max_points` of the hull vertices `points`: the six axis extremes (the bounding box is
// kept), then farthest-point sampling (each next point the one farthest from those chosen).
Eigen::Matrix3Xd ThinHullVertices(const Eigen::Matrix3Xd& points, int max_points) {
  if (points.cols() <= max_points) return points;
  std::vector<Eigen::Index> chosen;
  Eigen::VectorXd distance = Eigen::VectorXd::Constant(points.cols(), 1e300);
  auto choose = [&](Eigen::Index i) {
    if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) return;
    chosen.push_back(i);
    distance = distance.cwiseMin((points.colwise() - points.col(i)).colwise().norm().transpose());
  };
  for (int k = 0; k < 3; ++k) {
    Eigen::Index lo = 0, hi = 0;
    points.row(k).minCoeff(&lo);
    points.row(k).maxCoeff(&hi);
    choose(lo);
    choose(hi);
  }
  while (static_cast<int>(chosen.size()) < max_points) {
    Eigen::Index far = 0;
    distance.maxCoeff(&far);
    choose(far);
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t i = 0; i < chosen.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = points.col(chosen[i]);
  return out;
}

// The hull vertices of the original vertices whose cells the triangles of each cluster touch.
std::vector<Eigen::Matrix3Xd> PartsFromPartition(const Eigen::Matrix3Xd& vertices,
                                                 const ClusteredMesh& mesh,
                                                 const std::vector<long>& partition,
                                                 std::size_t num_parts, int max_part_vertices) {
  std::vector<std::set<long>> cells(num_parts);
  for (std::size_t t = 0; t < partition.size(); ++t) {
    const auto c = static_cast<std::size_t>(partition[t]);
    if (c >= num_parts) continue;
    const HACD::Vec3<long>& tri = mesh.triangles[t];
    cells[c].insert({tri.X(), tri.Y(), tri.Z()});
  }
  std::vector<Eigen::Matrix3Xd> parts;
  for (const std::set<long>& part_cells : cells) {
    std::vector<Eigen::Index> members;
    for (Eigen::Index v = 0; v < vertices.cols(); ++v) {
      if (part_cells.count(mesh.cell_of_vertex[static_cast<std::size_t>(v)]) > 0)
        members.push_back(v);
    }
    Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(members.size()));
    for (std::size_t i = 0; i < members.size(); ++i) {
      points.col(static_cast<Eigen::Index>(i)) = vertices.col(members[i]);
    }
    HullMesh hull = ConvexHullMesh(points);
    if (hull.triangles.cols() == 0) continue;
    hull = ConvexHullMesh(ThinHullVertices(hull.vertices, max_part_vertices));
    if (hull.triangles.cols() == 0) continue;
    if (!(MeshMassProperties(hull.vertices, hull.triangles).volume_m3 > 0.0)) continue;
    parts.push_back(hull.vertices);
  }
  return parts;
}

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

DecompositionParams DecompositionParams::Load(const fs::path& file) {
  YamlMap root = YamlMap::LoadFile(file);
  YamlMap node = root.Map("decomposition");
  root.RejectUnknownKeys();
  DecompositionParams p;
  p.grid_cells = node.Get<int>("grid_cells");
  p.max_concavity = node.Get<double>("max_concavity");
  p.min_parts = node.Get<int>("min_parts");
  p.max_parts = node.Get<int>("max_parts");
  p.max_hull_vertices = node.Get<int>("max_hull_vertices");
  p.max_part_vertices = node.Get<int>("max_part_vertices");
  p.compacity_weight = node.Get<double>("compacity_weight");
  p.volume_weight = node.Get<double>("volume_weight");
  p.connect_distance = node.Get<double>("connect_distance");
  p.add_extra_distance_points = node.Get<bool>("add_extra_distance_points");
  p.add_face_points = node.Get<bool>("add_face_points");
  p.min_extent_m = node.GetPositive("min_extent_m");
  p.max_extent_m = node.GetPositive("max_extent_m");
  const auto cache = node.GetOr<std::string>("cache_dir", "");
  node.RejectUnknownKeys();
  if (!cache.empty())
    p.cache_dir = fs::path(cache).is_absolute() ? fs::path(cache) : file.parent_path() / cache;
  p.Validate(file.string());
  return p;
}

void DecompositionParams::Validate(const std::string& source) const {
  auto fail = [&](const std::string& field, const std::string& value, const std::string& rule) {
    throw InputError(source + ": field 'decomposition." + field + "' = " + value + " " + rule);
  };
  if (grid_cells < 4 || grid_cells > 256)
    fail("grid_cells", std::to_string(grid_cells), "must be in [4, 256]");
  if (!(max_concavity > 0.0) || !std::isfinite(max_concavity)) {
    fail("max_concavity", ShortestDecimal(max_concavity), "must be a positive fraction");
  }
  if (min_parts < 1) fail("min_parts", std::to_string(min_parts), "must be >= 1");
  if (max_parts < min_parts) fail("max_parts", std::to_string(max_parts), "must be >= min_parts");
  if (max_hull_vertices < 4)
    fail("max_hull_vertices", std::to_string(max_hull_vertices), "must be >= 4");
  if (max_part_vertices < 8)
    fail("max_part_vertices", std::to_string(max_part_vertices), "must be >= 8");
  if (!(compacity_weight >= 0.0))
    fail("compacity_weight", ShortestDecimal(compacity_weight), "must be >= 0");
  if (!(volume_weight >= 0.0))
    fail("volume_weight", ShortestDecimal(volume_weight), "must be >= 0");
  if (!(connect_distance >= 0.0) || !std::isfinite(connect_distance)) {
    fail("connect_distance", ShortestDecimal(connect_distance), "must be >= 0");
  }
  if (!(min_extent_m > 0.0) || !(max_extent_m > min_extent_m) || !std::isfinite(max_extent_m)) {
    fail("max_extent_m", ShortestDecimal(max_extent_m), "must be finite and > min_extent_m > 0");
  }
}

void CheckObjectExtent(const Eigen::Matrix3Xd& vertices, const DecompositionParams& params,
                       const std::string& source) {
  const double extent = (vertices.rowwise().maxCoeff() - vertices.rowwise().minCoeff()).maxCoeff();
  if (extent >= params.min_extent_m && extent <= params.max_extent_m) return;
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", extent);
  throw InputError(source + ": the object is " + std::string(text) +
                   " m across (longest bounding-box edge, after scaling), outside the plausible [" +
                   ShortestDecimal(params.min_extent_m) + ", " +
                   ShortestDecimal(params.max_extent_m) +
                   "] m (decomposition.min_extent_m / max_extent_m); check the mesh's unit and "
                   "the scale (e.g. 0.001 for a mesh in millimetres)");
}

std::string DecompositionParams::CanonicalText() const {
  std::ostringstream out;
  out << "grid_cells=" << grid_cells << ";max_concavity=" << ShortestDecimal(max_concavity)
      << ";min_parts=" << min_parts << ";max_parts=" << max_parts
      << ";max_hull_vertices=" << max_hull_vertices << ";max_part_vertices=" << max_part_vertices
      << ";compacity_weight=" << ShortestDecimal(compacity_weight)
      << ";volume_weight=" << ShortestDecimal(volume_weight)
      << ";connect_distance=" << ShortestDecimal(connect_distance)
      << ";add_extra_distance_points=" << add_extra_distance_points
      << ";add_face_points=" << add_face_points << ";" << kCacheMagic;
  return out.str();
}

fs::path DefaultDecompositionCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return fs::path(xdg) / "grasp" / "decomposition";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return fs::path(home) / ".cache" / "grasp" / "decomposition";
  }
  return fs::temp_directory_path() / "grasp" / "decomposition";
}

void ValidateMesh(const Eigen::Matrix3Xd& vertices, const Eigen::Matrix3Xi& triangles,
                  const std::string& source) {
  if (triangles.cols() == 0) throw InputError(source + ": mesh has no triangles");
  for (Eigen::Index v = 0; v < vertices.cols(); ++v) {
    if (!vertices.col(v).allFinite()) {
      throw InputError(source + ": vertex " + std::to_string(v) + " is not finite (" +
                       ShortestDecimal(vertices(0, v)) + ", " + ShortestDecimal(vertices(1, v)) +
                       ", " + ShortestDecimal(vertices(2, v)) + ")");
    }
  }
  if (triangles.minCoeff() < 0 || triangles.maxCoeff() >= vertices.cols()) {
    throw InputError(source + ": a triangle index is out of range (" +
                     std::to_string(vertices.cols()) + " vertices)");
  }
}

std::vector<Eigen::Matrix3Xd> DecomposeConvex(const Eigen::Matrix3Xd& vertices,
                                              const Eigen::Matrix3Xi& triangles,
                                              const DecompositionParams& params,
                                              const std::string& source) {
  ValidateMesh(vertices, triangles, source);
  params.Validate(source);
  const ClusteredMesh mesh = ClusterVertices(vertices, triangles, params.grid_cells);
  std::vector<Eigen::Matrix3Xd> parts;
  if (mesh.triangles.size() >= 4) {
    std::size_t count = 0;
    std::vector<long> partition = RunHacd(mesh, params, static_cast<std::size_t>(params.min_parts),
                                          params.max_concavity * kHacdNormalisedSize, &count);
    if (count > static_cast<std::size_t>(params.max_parts)) {
      partition = RunHacd(mesh, params, static_cast<std::size_t>(params.max_parts),
                          kUnboundedConcavity, &count);
    }
    if (!partition.empty()) {
      parts = PartsFromPartition(vertices, mesh, partition, count, params.max_part_vertices);
    }
  }
  if (parts.empty()) {  // HACD failed or the mesh is too coarse: one hull of everything
    const HullMesh hull = ConvexHullMesh(vertices);
    if (hull.triangles.cols() == 0)
      throw InputError(source + ": mesh spans no volume (flat or a point)");
    const Eigen::Matrix3Xd thin = ThinHullVertices(hull.vertices, params.max_part_vertices);
    parts.push_back(ConvexHullMesh(thin).vertices);
  }
  return parts;
}

DecompositionCache::DecompositionCache(DecompositionParams params)
    : params_(std::move(params)),
      dir_(params_.cache_dir.empty() ? DefaultDecompositionCacheDir() : params_.cache_dir) {
  params_.Validate("decomposition parameters");
}

fs::path DecompositionCache::CacheFileFor(const fs::path& mesh_file) const {
  const std::uint64_t hash =
      HashString(params_.CanonicalText(), HashString(ReadWholeFile(mesh_file)));
  char name[32];
  std::snprintf(name, sizeof(name), "%016llx.parts", static_cast<unsigned long long>(hash));
  return dir_ / name;
}

std::vector<Eigen::Matrix3Xd> DecompositionCache::Parts(const fs::path& mesh_file,
                                                        const Eigen::Matrix3Xd& vertices,
                                                        const Eigen::Matrix3Xi& triangles) const {
  const fs::path cache_file = CacheFileFor(mesh_file);
  std::error_code ec;
  if (fs::is_regular_file(cache_file, ec)) {
    try {
      std::vector<Eigen::Matrix3Xd> parts = ReadDecompositionFile(cache_file);
      ++cache_hits_;
      return parts;
    } catch (const InputError&) {
      // A corrupt cache file (e.g. from another version) is recomputed and replaced below.
    }
  }
  std::vector<Eigen::Matrix3Xd> parts =
      DecomposeConvex(vertices, triangles, params_, mesh_file.string());
  ++decompositions_;
  WriteDecompositionFile(cache_file, parts);
  return parts;
}

void WriteDecompositionFile(const fs::path& file, const std::vector<Eigen::Matrix3Xd>& parts) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec)
    throw InputError(file.parent_path().string() + ": cannot create cache folder: " + ec.message());
  std::ostringstream text;
  text << kCacheMagic << "\nparts " << parts.size() << "\n";
  for (const Eigen::Matrix3Xd& part : parts) {
    text << "points " << part.cols() << "\n";
    for (Eigen::Index i = 0; i < part.cols(); ++i) {
      text << ShortestDecimal(part(0, i)) << ' ' << ShortestDecimal(part(1, i)) << ' '
           << ShortestDecimal(part(2, i)) << "\n";
    }
  }
  text << "end\n";
  // Unique temporary name in the same folder, then rename: readers see all or nothing.
  static std::atomic<unsigned> counter{0};
  const fs::path tmp =
      file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text.str();
    if (!out.flush()) throw InputError(tmp.string() + ": cannot write decomposition cache file");
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(file.string() + ": cannot write decomposition cache file");
  }
}

std::vector<Eigen::Matrix3Xd> ReadDecompositionFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read decomposition cache file");
  std::string line;
  int line_no = 1;
  if (!std::getline(in, line) || line != kCacheMagic)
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
