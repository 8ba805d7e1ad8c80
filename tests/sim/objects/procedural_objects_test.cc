#include "grasp_sim/objects/procedural_objects.h"

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/mass_properties.h"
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

}  // namespace
}  // namespace grasp::sim
