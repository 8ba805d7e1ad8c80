#include "grasp_sim/objects/off_centre_shapes.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "grasp/common/error.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/object_set.h"
#include "grasp_sim/scene/grasp_scene.h"
#include "grasp_sim/scene/scene_assets.h"
#include "grasp_sim/world/world.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim {
namespace {

// Closed-form masses and centres against the same sums done by the library: only the rounding of
// a few dozen flops separates them.
constexpr double kExactTol = 1e-12;
constexpr double kPi = std::numbers::pi;

constexpr ProceduralKind kOffCentreKinds[] = {
    ProceduralKind::kHammer, ProceduralKind::kWeightedBottle, ProceduralKind::kWeightedBox};

// A 200 mm x 30 mm round handle of 600 kg/m^3 and a 30 x 100 x 30 mm head of 6000 kg/m^3.
HammerShape HandHammer() {
  return {.handle_length_m = 0.2,
          .handle_diameter_m = 0.03,
          .head_size_m = {0.03, 0.1, 0.03},
          .handle_density_kg_m3 = 600.0,
          .head_density_kg_m3 = 6000.0};
}

TEST(OffCentreShapes, HammerMassSitsWhereThePartsPutIt) {
  const ObjectModel m = MakeHammerObject("proc_hammer_9000", HandHammer(), 0.6);
  // By hand, in M (the bounding box's centre; x from -0.115 at the handle's end to +0.115 at the
  // head's face): the handle's centre at x = -0.115 + 0.1, the head's at 0.115 - 0.015.
  const double m_handle = 600.0 * kPi * 0.015 * 0.015 * 0.2;  // 0.0848 kg
  const double m_head = 6000.0 * 0.03 * 0.1 * 0.03;           // 0.54 kg
  const double x_handle = -0.015, x_head = 0.1;
  const double mass = m_handle + m_head;
  const double x_com = (m_handle * x_handle + m_head * x_head) / mass;  // 0.0844 m
  EXPECT_NEAR(m.mass_kg, mass, kExactTol);
  // Both parts are 30 mm high and rest on the table, so the centre of mass is at mid-height.
  GRASP_EXPECT_MATRIX_NEAR(m.p_MOcm, Eigen::Vector3d(x_com, 0, 0), kExactTol);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].kind, ConvexPart::Kind::kCylinder);
  EXPECT_EQ(m.parts[1].kind, ConvexPart::Kind::kBox);
  GRASP_EXPECT_MATRIX_NEAR(m.parts[0].X_OP.translation(), Eigen::Vector3d(x_handle - x_com, 0, 0),
                           kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(m.parts[1].X_OP.translation(), Eigen::Vector3d(x_head - x_com, 0, 0),
                           kExactTol);
  // The handle's axis (z of its part frame) runs along x_O.
  GRASP_EXPECT_MATRIX_NEAR(m.parts[0].X_OP.linear().col(2).eval(), Eigen::Vector3d::UnitX(),
                           kExactTol);
  // Inertia about the vertical through the COM: each part's own plus m d^2.
  const double r = 0.015;
  const double izz =
      m_handle * (3 * r * r + 0.2 * 0.2) / 12.0 + m_handle * std::pow(x_handle - x_com, 2) +
      m_head * (0.03 * 0.03 + 0.1 * 0.1) / 12.0 + m_head * std::pow(x_head - x_com, 2);
  EXPECT_NEAR(m.I_O(2, 2), izz, kExactTol);
  EXPECT_NEAR(m.I_O(0, 0), m_handle * r * r / 2.0 + m_head * (0.1 * 0.1 + 0.03 * 0.03) / 12.0,
              kExactTol);
  // The collision bounds are the bounding box, centred on M.
  const auto bounds = m.CollisionBounds_O();
  GRASP_EXPECT_MATRIX_NEAR((0.5 * (bounds[0] + bounds[1])).eval(), (-m.p_MOcm).eval(), kExactTol);
  GRASP_EXPECT_MATRIX_NEAR((bounds[1] - bounds[0]).eval(), Eigen::Vector3d(0.23, 0.1, 0.03),
                           kExactTol);
}

TEST(OffCentreShapes, WeightedBottleMassSitsWhereTheSectionsPutIt) {
  const WeightedBarShape shape{.round = true,
                               .length_m = 0.2,
                               .width_m = 0.08,
                               .height_m = 0.08,
                               .dense_fraction = 0.25,
                               .light_density_kg_m3 = 100.0,
                               .dense_density_kg_m3 = 1000.0};
  const ObjectModel m = MakeWeightedBarObject("proc_weighted_bottle_9001", shape, 0.6);
  // By hand: 150 mm light from x = -0.1, 50 mm dense to x = +0.1.
  const double area = kPi * 0.04 * 0.04;
  const double m_light = 100.0 * area * 0.15, m_dense = 1000.0 * area * 0.05;
  const double x_light = -0.025, x_dense = 0.075;
  const double x_com = (m_light * x_light + m_dense * x_dense) / (m_light + m_dense);  // 0.052 m
  EXPECT_NEAR(m.mass_kg, m_light + m_dense, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(m.p_MOcm, Eigen::Vector3d(x_com, 0, 0), kExactTol);
  ASSERT_EQ(m.parts.size(), 2u);
  for (const ConvexPart& part : m.parts) {
    EXPECT_EQ(part.kind, ConvexPart::Kind::kCylinder);
    EXPECT_DOUBLE_EQ(part.radius_m, 0.04);
  }
  GRASP_EXPECT_MATRIX_NEAR(m.parts[1].X_OP.translation(), Eigen::Vector3d(x_dense - x_com, 0, 0),
                           kExactTol);
  // About the bottle's own axis the inertia is m r^2 / 2 whatever the densities.
  EXPECT_NEAR(m.I_O(0, 0), m.mass_kg * 0.04 * 0.04 / 2.0, kExactTol);
  EXPECT_NEAR(m.I_O(0, 1), 0.0, kExactTol);
}

TEST(OffCentreShapes, WeightedBoxIsTwoBoxSections) {
  const WeightedBarShape shape{.round = false,
                               .length_m = 0.2,
                               .width_m = 0.06,
                               .height_m = 0.05,
                               .dense_fraction = 0.5,
                               .light_density_kg_m3 = 100.0,
                               .dense_density_kg_m3 = 300.0};
  const ObjectModel m = MakeWeightedBarObject("proc_weighted_box_9002", shape, 0.6);
  // Two equal halves, 1 : 3 by mass, centred at -0.05 and +0.05: the COM at +0.025.
  EXPECT_NEAR(m.mass_kg, 400.0 * 0.1 * 0.06 * 0.05, kExactTol);
  GRASP_EXPECT_MATRIX_NEAR(m.p_MOcm, Eigen::Vector3d(0.025, 0, 0), kExactTol);
  ASSERT_EQ(m.parts.size(), 2u);
  EXPECT_EQ(m.parts[0].kind, ConvexPart::Kind::kBox);
  GRASP_EXPECT_MATRIX_NEAR(m.parts[0].half_extents_m, Eigen::Vector3d(0.05, 0.03, 0.025),
                           kExactTol);
}

TEST(OffCentreShapes, BadShapesAreRejected) {
  HammerShape hammer = HandHammer();
  hammer.head_density_kg_m3 = 0.0;
  GRASP_EXPECT_THROW_MESSAGE(MakeHammerObject("h", hammer, 0.6), std::invalid_argument,
                             "head_density_kg_m3");
  WeightedBarShape bar{.round = true,
                       .length_m = 0.2,
                       .width_m = 0.08,
                       .height_m = 0.05,
                       .dense_fraction = 0.25,
                       .light_density_kg_m3 = 100.0,
                       .dense_density_kg_m3 = 1000.0};
  GRASP_EXPECT_THROW_MESSAGE(MakeWeightedBarObject("b", bar, 0.6), std::invalid_argument,
                             "must equal its width_m");
  bar.height_m = bar.width_m;
  bar.dense_fraction = 1.0;
  GRASP_EXPECT_THROW_MESSAGE(MakeWeightedBarObject("b", bar, 0.6), std::invalid_argument,
                             "dense_fraction");
}

TEST(OffCentreShapes, DrawnShapesStayInRangeWithTheMassOffCentre) {
  const ProceduralParams params;
  const OffCentreRanges& r = params.off_centre;
  // The mass scaling multiplies the drawn densities, and bounds come from the drawn doubles.
  constexpr double kRoundingTol = 1e-12;
  Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    const ProceduralKind kind = kOffCentreKinds[i % 3];
    const ObjectModel m = MakeProceduralObject(kind, rng, params, i);
    EXPECT_EQ(m.id, ProceduralId(kind, i));
    EXPECT_GE(m.mass_kg, r.min_mass_kg * (1 - kRoundingTol)) << m.id;
    EXPECT_LE(m.mass_kg, params.max_mass_kg * (1 + kRoundingTol)) << m.id;
    const auto bounds = m.CollisionBounds_O();
    const Eigen::Vector3d size = bounds[1] - bounds[0];
    // O at the centre of mass, M at the bounding box's centre.
    GRASP_EXPECT_MATRIX_NEAR((0.5 * (bounds[0] + bounds[1])).eval(), (-m.p_MOcm).eval(),
                             kRoundingTol);
    // The dense end is +x: the centre of mass lies toward it, by at least a twentieth of the
    // length (the smallest offsets the ranges allow: 9% for the lightest head on the longest,
    // thickest, densest handle; 15% for a bottle of the lightest contents in the densest shell).
    EXPECT_GT(m.p_MOcm.x(), 0.05 * size.x()) << m.id;
    EXPECT_NEAR(m.p_MOcm.y(), 0.0, kRoundingTol) << m.id;
    if (kind == ProceduralKind::kHammer) {
      const double handle_d = 2.0 * m.parts.at(0).radius_m;
      EXPECT_GE(handle_d, params.min_size_m - kRoundingTol) << m.id;
      EXPECT_LE(handle_d, r.handle_max_diameter_m + kRoundingTol) << m.id;
      EXPECT_GE(size.x(), r.handle_length_m.min + r.head_thickness_m.min - kRoundingTol);
      EXPECT_LE(size.x(), r.handle_length_m.max + r.head_thickness_m.max + kRoundingTol);
    } else {
      EXPECT_GE(size.x(), r.bar_length_m.min - kRoundingTol) << m.id;
      EXPECT_LE(size.x(), r.bar_length_m.max + kRoundingTol) << m.id;
      EXPECT_GE(size.tail<2>().minCoeff(), r.bar_width_m.min - kRoundingTol) << m.id;
      EXPECT_LE(size.tail<2>().maxCoeff(), r.bar_width_m.max + kRoundingTol) << m.id;
      if (kind == ProceduralKind::kWeightedBottle) {
        EXPECT_NEAR(size.y(), size.z(), kRoundingTol);
      }
    }
    // The closing dimensions (the handle's or bar's width and height) fit the opening.
    EXPECT_LE(std::min(size.y(), size.z()), params.max_grasp_width_m) << m.id;
  }
}

// Everything the model carries, as bytes, for exact comparison.
std::string ModelBytes(const ObjectModel& m) {
  std::string bytes = m.id;
  const auto add = [&](const auto& values) {
    bytes.append(reinterpret_cast<const char*>(values.data()),
                 sizeof(values.data()[0]) * static_cast<std::size_t>(values.size()));
  };
  add(Eigen::Vector2d(m.mass_kg, m.friction));
  add(m.p_MOcm);
  add(m.I_O);
  for (const ConvexPart& p : m.parts) {
    add(p.X_OP.matrix());
    add(p.half_extents_m);
    add(Eigen::Vector3d(static_cast<double>(p.kind), p.radius_m, p.half_height_m));
  }
  add(m.visual.vertices_O);
  add(m.visual.triangles);
  return bytes;
}

TEST(OffCentreShapes, AnIdAloneGivesTheSameBytes) {
  const ProceduralParams params;
  for (const char* id : {"proc_hammer_0000", "proc_weighted_bottle_0001", "proc_weighted_box_0002",
                         "proc_hammer_0021"}) {
    const ObjectModel a = MakeProceduralObject(id, params);
    const ObjectModel b = MakeProceduralObject(id, params);
    EXPECT_EQ(a.id, id);
    EXPECT_EQ(ModelBytes(a), ModelBytes(b)) << id;  // exact: determinism
  }
  EXPECT_NE(ModelBytes(MakeProceduralObject("proc_hammer_0003", params)),
            ModelBytes(MakeProceduralObject("proc_hammer_0006", params)));
  ProceduralParams other_seed;
  other_seed.seed = params.seed + 1;
  EXPECT_NE(MakeProceduralObject("proc_hammer_0000", other_seed).mass_kg,
            MakeProceduralObject("proc_hammer_0000", params).mass_kg);
}

TEST(OffCentreShapes, IdsAndKindNamesRoundTrip) {
  for (ProceduralKind kind : kProceduralKinds) {
    EXPECT_EQ(ParseProceduralKind(ProceduralKindName(kind)), kind);
  }
  for (ProceduralKind kind : kOffCentreKinds) EXPECT_TRUE(IsOffCentreKind(kind));
  EXPECT_FALSE(IsOffCentreKind(ProceduralKind::kEllipsoid));
  EXPECT_EQ(ProceduralId(ProceduralKind::kHammer, 12), "proc_hammer_0012");
  EXPECT_EQ(ProceduralId(ProceduralKind::kWeightedBottle, 1), "proc_weighted_bottle_0001");
  EXPECT_EQ(ProceduralId(ProceduralKind::kWeightedBox, 2), "proc_weighted_box_0002");
  const ProceduralParams params;
  EXPECT_EQ(MakeProceduralObject("proc_weighted_bottle_0001", params).parts.size(), 2u);
  // The class of each kind (object_set.h), whether or not a set lists the id.
  EXPECT_EQ(FindObjectClass({}, "proc_hammer_0012"), ObjectClass::kFlatTool);
  EXPECT_EQ(FindObjectClass({}, "proc_weighted_bottle_0001"), ObjectClass::kCylinder);
  EXPECT_EQ(FindObjectClass({}, "proc_weighted_box_0002"), ObjectClass::kBox);
}

TEST(OffCentreShapes, UnknownKindsFailNamingTheKnownOnes) {
  GRASP_EXPECT_THROW_MESSAGE(ParseProceduralKind("hammers"), InputError,
                             "'hammers' (expected one of box, cylinder, sphere, ellipsoid, "
                             "hammer, weighted_bottle, weighted_box)");
  const ProceduralParams params;
  for (const char* id : {"proc_weighted_0001", "proc_weighted_bottle_1", "proc_hammer"}) {
    GRASP_EXPECT_THROW_MESSAGE(MakeProceduralObject(id, params), InputError, id);
  }
  GRASP_EXPECT_THROW_MESSAGE(MakeProceduralObject("proc_sledge_0001", params), InputError,
                             "weighted_bottle");
}

// The assets are loaded once: they are immutable and shared, as in a batch run.
const SceneAssets& Assets() {
  static const SceneAssets assets =
      SceneAssets::LoadDefaults(grasp::testing::SourceDir() / "assets");
  return assets;
}

// Dropped at a random pose (GraspScene's placement), a hammer and a weighted bottle come to rest
// lying on the table: on it (not through it), within the placement box, the long axis level, and
// still when simulated on from there.
TEST(OffCentreShapes, SettleLyingOnTheTable) {
  const ProceduralParams params;
  // Bullet's contact penetration and the collision margin: the object sits within 1 mm of the
  // table's surface.
  constexpr double kRestToleranceM = 0.001;
  // A level axis within 3 degrees.
  constexpr double kLevelRad = 0.05;
  // Simulated on for 0.5 s from the settled pose, a resting object moves less than this.
  constexpr double kStillM = 0.001;
  for (const char* id : {"proc_hammer_0000", "proc_hammer_0003", "proc_weighted_bottle_0001"}) {
    const ObjectModel model = MakeProceduralObject(id, params);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(std::string(id) + " seed " + std::to_string(seed));
      GraspScene scene(Assets(), model, seed);
      const Eigen::Isometry3d X_WO = scene.X_WO_initial();
      ASSERT_TRUE(X_WO.matrix().allFinite());
      const Eigen::Vector3d down_O = X_WO.linear().transpose() * -Eigen::Vector3d::UnitZ();
      const double lowest_z = X_WO.translation().z() - ExtentAlongAxis(model, down_O);
      EXPECT_NEAR(lowest_z, 0.0, kRestToleranceM);
      const PlacementConfig& p = Assets().placement;
      // The centre of mass may roll a little beyond the box in which it was dropped.
      EXPECT_LE(std::abs(X_WO.translation().x()), p.x_range_m + 0.02);
      EXPECT_LE(std::abs(X_WO.translation().y()), p.y_range_m + 0.02);
      EXPECT_LT(std::abs(X_WO.linear().col(0).z()), std::sin(kLevelRad));  // x_O level
      if (model.parts[1].kind == ConvexPart::Kind::kBox) {
        EXPECT_GT(X_WO.linear()(2, 2), std::cos(kLevelRad));  // the hammer lies on its bottom
      }
      World world(Assets().sim.physics);
      const ObjectHandle handle = world.AddObject(model, X_WO);
      ASSERT_EQ(world.StepN(std::lround(0.5 / world.time_step_s())), SimStatus::kOk);
      EXPECT_LT((world.object_pose(handle).translation() - X_WO.translation()).norm(), kStillM);
    }
  }
}

}  // namespace
}  // namespace grasp::sim
