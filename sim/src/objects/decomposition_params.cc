#include "grasp_sim/objects/decomposition_params.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "grasp/common/error.h"
#include "grasp_sim/common/yaml_map.h"
#include "objects/decomposition_file.h"
#include "objects/shortest_decimal.h"

namespace grasp::sim {

namespace fs = std::filesystem;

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

std::string DecompositionParams::CanonicalText() const {
  std::ostringstream out;
  out << "grid_cells=" << grid_cells << ";max_concavity=" << ShortestDecimal(max_concavity)
      << ";min_parts=" << min_parts << ";max_parts=" << max_parts
      << ";max_hull_vertices=" << max_hull_vertices << ";max_part_vertices=" << max_part_vertices
      << ";compacity_weight=" << ShortestDecimal(compacity_weight)
      << ";volume_weight=" << ShortestDecimal(volume_weight)
      << ";connect_distance=" << ShortestDecimal(connect_distance)
      << ";add_extra_distance_points=" << add_extra_distance_points
      << ";add_face_points=" << add_face_points << ";" << kDecompositionFileMagic;
  return out.str();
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

}  // namespace grasp::sim
