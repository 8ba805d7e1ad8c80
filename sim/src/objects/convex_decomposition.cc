#include "grasp_sim/objects/convex_decomposition.h"

#include <HACD/hacdHACD.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
#include "objects/shortest_decimal.h"

namespace grasp::sim {
namespace {

// HACD normalises the mesh so that its longest edge is this long (hacdHACD.cpp NormalizeData).
constexpr double kHacdNormalisedSize = 1000.0;
// A concavity bound no cluster reaches: merge down to the requested count.
constexpr double kUnboundedConcavity = 1e9;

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

}  // namespace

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
  if (parts.empty()) {  // HACD failed, the mesh is too coarse or no part was left: one hull
    const HullMesh hull = ConvexHullMesh(vertices);
    if (hull.triangles.cols() == 0)
      throw InputError(source + ": mesh spans no volume (flat or a point)");
    const Eigen::Matrix3Xd thin = ThinHullVertices(hull.vertices, params.max_part_vertices);
    parts.push_back(ConvexHullMesh(thin).vertices);
  }
  return parts;
}

}  // namespace grasp::sim
