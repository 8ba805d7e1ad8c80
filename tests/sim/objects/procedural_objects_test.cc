#include "grasp_sim/objects/procedural_objects.h"

#include <cstdio>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp/common/random.h"
#include "grasp_sim/objects/mass_properties.h"
#include "grasp_sim/objects/object_set.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

constexpr ProceduralKind kKinds[] = {ProceduralKind::kBox, ProceduralKind::kCylinder,
                                     ProceduralKind::kSphere, ProceduralKind::kEllipsoid};

TEST(ProceduralObjects, SameSeedSameObject) {
  const ProceduralParams params;
  for (ProceduralKind kind : kKinds) {
    Rng a(42), b(42), c(43);
    const ObjectModel x = MakeProceduralObject(kind, a, params, 3);
    const ObjectModel y = MakeProceduralObject(kind, b, params, 3);
    const ObjectModel z = MakeProceduralObject(kind, c, params, 3);
    EXPECT_EQ(x.mass_kg, y.mass_kg);  // exact: determinism
    EXPECT_EQ(x.I_O, y.I_O);
    EXPECT_EQ(x.CollisionBounds_O()[1], y.CollisionBounds_O()[1]);
    EXPECT_NE(x.mass_kg, z.mass_kg);
  }
  const ObjectModel by_id_1 = MakeProceduralObject("proc_ellipsoid_0007", params);
  const ObjectModel by_id_2 = MakeProceduralObject("proc_ellipsoid_0007", params);
  EXPECT_EQ(by_id_1.id, "proc_ellipsoid_0007");
  EXPECT_EQ(by_id_1.parts[0].points_P, by_id_2.parts[0].points_P);
  EXPECT_NE(MakeProceduralObject("proc_ellipsoid_0008", params).mass_kg, by_id_1.mass_kg);
}

TEST(ProceduralObjects, SizesAndDensitiesStayInRange) {
  const ProceduralParams params;
  // Bounds are computed from the same doubles that were drawn: only rounding separates them.
  constexpr double kRoundingTol = 1e-12;
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const ProceduralKind kind = kKinds[i % 4];
    const ObjectModel model = MakeProceduralObject(kind, rng, params, i);
    EXPECT_EQ(model.id, ProceduralId(kind, i));
    const auto bounds = model.CollisionBounds_O();
    const Eigen::Vector3d size = bounds[1] - bounds[0];
    EXPECT_LE(size.x(), params.max_grasp_width_m + kRoundingTol) << model.id;
    EXPECT_LE(size.y(), params.max_grasp_width_m + kRoundingTol) << model.id;
    EXPECT_LE(size.z(), params.max_length_m + kRoundingTol) << model.id;
    // Ellipsoid hull vertices sit on latitude rings, so its x extent can be a bit under min.
    EXPECT_GE(size.minCoeff(), 0.9 * params.min_size_m) << model.id;
    MassProperties props;
    const ConvexPart& part = model.parts.at(0);
    if (part.kind == ConvexPart::Kind::kBox) props = BoxMassProperties(part.half_extents_m);
    if (part.kind == ConvexPart::Kind::kSphere) props = SphereMassProperties(part.radius_m);
    if (part.kind == ConvexPart::Kind::kCylinder) {
      props = CylinderMassProperties(part.radius_m, part.half_height_m);
    }
    if (part.kind == ConvexPart::Kind::kHull) props = HullMassProperties(part.points_P);
    EXPECT_LE(model.mass_kg, params.max_mass_kg) << model.id;
    const double density = model.mass_kg / props.volume_m3;
    EXPECT_GE(density, params.min_density_kg_m3 * (1 - kRoundingTol)) << model.id;
    EXPECT_LE(density, params.max_density_kg_m3 * (1 + kRoundingTol)) << model.id;
    // The stored inertia is the hull's (exact for the ellipsoid's polyhedron).
    GRASP_EXPECT_MATRIX_NEAR(model.I_O, props.InertiaForMass(model.mass_kg).eval(),
                             1e-9 * model.I_O.norm());
  }
}

TEST(ProceduralObjects, BadIdsAndParams) {
  const ProceduralParams params;
  for (const char* id : {"proc_box", "proc_cube_0001", "proc_box_3", "proc_box_00x1", "box_0001"}) {
    GRASP_EXPECT_THROW_MESSAGE(MakeProceduralObject(id, params), InputError, id);
  }
  ProceduralParams bad;
  bad.min_size_m = 0.2;  // above max_grasp_width_m
  Rng rng(1);
  EXPECT_THROW(MakeProceduralObject(ProceduralKind::kBox, rng, bad), std::invalid_argument);
  GRASP_EXPECT_THROW_MESSAGE(ParseProceduralKind("torus"), InputError, "'torus'");
}

// Appends the bytes of `values` (doubles or ints) to `bytes`.
template <typename Matrix>
void AppendBytes(const Matrix& values, std::string* bytes) {
  bytes->append(reinterpret_cast<const char*>(values.data()),
                sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(values.size()));
}

// FNV-1a of every number the model carries (mass properties, parts, visual), as hex.
std::string ModelFingerprint(const ObjectModel& m) {
  std::string bytes = m.id;
  AppendBytes(Eigen::Matrix<double, 1, 1>(m.mass_kg), &bytes);
  AppendBytes(m.p_MOcm, &bytes);
  AppendBytes(m.I_O, &bytes);
  for (const ConvexPart& part : m.parts) {
    AppendBytes(Eigen::Matrix<int, 1, 1>(static_cast<int>(part.kind)), &bytes);
    AppendBytes(part.X_OP.matrix(), &bytes);
    AppendBytes(part.points_P, &bytes);
    AppendBytes(part.half_extents_m, &bytes);
    AppendBytes(Eigen::Vector2d(part.radius_m, part.half_height_m), &bytes);
  }
  AppendBytes(m.visual.vertices_O, &bytes);
  AppendBytes(m.visual.triangles, &bytes);
  AppendBytes(m.visual.rgb, &bytes);
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(HashString(bytes)));  // NOLINT(runtime/int)
  return hex;
}

// The training set's 40 centred procedural shapes must stay the same bytes whatever kinds are
// added (the trained models' experience on them is only valid so): their ids and one fingerprint
// over all 40, recorded before the off-centre kinds existed (commit 64b59c7).
TEST(ProceduralObjects, TheTrainingSetsCentredShapesAreUnchanged) {
  const ObjectSet training =
      LoadObjectSet(grasp::testing::SourceDir() / "assets/objects/training_set.yaml");
  // The centred kinds by their names, as the test was written before the off-centre kinds.
  const auto centred = [](std::string_view id) {
    for (const char* prefix : {"proc_box_", "proc_cylinder_", "proc_sphere_", "proc_ellipsoid_"}) {
      if (id.starts_with(prefix)) return true;
    }
    return false;
  };
  std::vector<std::string> ids;
  for (const ObjectSetEntry& e : training.entries) {
    if (e.procedural && centred(e.id)) ids.push_back(e.id);
  }
  ASSERT_EQ(ids.size(), 40u);
  EXPECT_EQ(ids[0], "proc_box_0000");
  EXPECT_EQ(ids[1], "proc_cylinder_0001");
  EXPECT_EQ(ids[2], "proc_sphere_0002");
  EXPECT_EQ(ids[3], "proc_ellipsoid_0003");
  EXPECT_EQ(ids[39], "proc_ellipsoid_0039");
  const ProceduralParams params;
  std::string all;
  for (const std::string& id : ids) all += ModelFingerprint(MakeProceduralObject(id, params));
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(HashString(all)));  // NOLINT(runtime/int)
  EXPECT_EQ(std::string(hex), "5995575b922d33b9");
  EXPECT_EQ(ModelFingerprint(MakeProceduralObject("proc_box_0000", params)), "94f10ef56d87ff22");
}

}  // namespace
}  // namespace grasp::sim
