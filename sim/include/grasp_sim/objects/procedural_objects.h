#pragma once
/// @file
/// Procedural training shapes: boxes, cylinders, spheres and ellipsoids of random size within the
/// hand's opening and random density, and long objects with their mass off centre (hammers,
/// weighted bottles and boxes: off_centre_shapes.h). Ids look like "proc_box_0003"; an id alone
/// (with the parameters) determines the object, so object sets can list procedural shapes by id.
///
/// Sizes: the dimensions a grasp closes across (box x and y, cylinder diameter, sphere diameter,
/// ellipsoid x and y) are drawn uniformly in [min_size_m, max_grasp_width_m]; the remaining one
/// (box z, cylinder height, ellipsoid z) in [min_size_m, max_length_m]. The density is drawn
/// uniformly in [min_density_kg_m3, max_density_kg_m3] and mass = density x volume, capped at
/// max_mass_kg (a capped shape is lighter than its drawn density says).

#include <cstdint>
#include <string>
#include <string_view>

#include "grasp/common/random.h"
#include "grasp_sim/objects/object_model.h"

namespace grasp::sim {

/// The shape families. The last three are long objects with their mass off centre, made of parts
/// of different densities (off_centre_shapes.h).
enum class ProceduralKind {
  kBox,
  kCylinder,
  kSphere,
  kEllipsoid,
  kHammer,          ///< a round handle with a dense box head crossing it at one end
  kWeightedBottle,  ///< a lying cylinder of two coaxial sections, one end dense
  kWeightedBox,     ///< a lying box of two sections, one end dense
};

/// Every kind, in the enum's order.
inline constexpr ProceduralKind kProceduralKinds[] = {
    ProceduralKind::kBox,        ProceduralKind::kCylinder, ProceduralKind::kSphere,
    ProceduralKind::kEllipsoid,  ProceduralKind::kHammer,   ProceduralKind::kWeightedBottle,
    ProceduralKind::kWeightedBox};

/// "box", "cylinder", "sphere", "ellipsoid", "hammer", "weighted_bottle", "weighted_box".
std::string_view ProceduralKindName(ProceduralKind kind);
/// Inverse of ProceduralKindName. @throws InputError naming the text and every known kind.
ProceduralKind ParseProceduralKind(std::string_view name);
/// True for the kinds with their mass off centre (hammer, weighted_bottle, weighted_box).
bool IsOffCentreKind(ProceduralKind kind);

/// A closed interval [min, max] a value is drawn from uniformly.
struct UniformRange {
  double min = 0.0;
  double max = 0.0;
};

/// Ranges of the off-centre kinds (docs/objects.md, "Off-centre training shapes", says why each).
/// Lengths run along x_O (the long axis, lying on the table), widths along y_O, heights along z_O.
/// Densities are drawn per part; a total mass outside [min_mass_kg, ProceduralParams::max_mass_kg]
/// is brought into it by scaling both densities alike (which keeps the centre of mass).
struct OffCentreRanges {
  double min_mass_kg = 0.2;  ///< floor: about the lightest heavy test tool (a wrench) [kg]
  // hammer: a round handle, a box head crossing it at the +x end, both resting on the table
  UniformRange handle_length_m{0.150, 0.320};        ///< the handle alone [m]
  double handle_max_diameter_m = 0.045;              ///< diameter in [min_size_m, this] [m]
  UniformRange head_thickness_m{0.020, 0.040};       ///< the head along the handle [m]
  UniformRange head_length_m{0.070, 0.120};          ///< the head across the handle (y) [m]
  UniformRange handle_density_kg_m3{500.0, 1000.0};  ///< wood, plastic [kg/m^3]
  UniformRange head_density_kg_m3{2500.0, 7800.0};   ///< aluminium to steel [kg/m^3]
  // weighted bottle and box: two sections of one cross-section, the dense one at the +x end
  UniformRange bar_length_m{0.150, 0.300};        ///< both sections [m]
  UniformRange bar_width_m{0.050, 0.100};         ///< bottle diameter, box width and height [m]
  UniformRange dense_fraction{0.2, 0.5};          ///< the dense section's share of the length
  UniformRange light_density_kg_m3{50.0, 200.0};  ///< an emptied plastic shell [kg/m^3]
  UniformRange bottle_dense_density_kg_m3{800.0, 1300.0};  ///< liquid settled at one end
  UniformRange box_dense_density_kg_m3{1200.0, 2500.0};    ///< a battery pack or motor
};

/// Ranges of the random draws (defaults: see docs/objects.md for why).
struct ProceduralParams {
  double min_size_m = 0.030;  ///< smallest dimension of any shape [m]
  double max_grasp_width_m =
      0.110;                    ///< largest closing dimension: max opening 140 mm minus margin [m]
  double max_length_m = 0.200;  ///< largest non-closing dimension [m]
  double min_density_kg_m3 = 150.0;   ///< lightest: a packed cardboard box [kg/m^3]
  double max_density_kg_m3 = 1000.0;  ///< heaviest: a full drink bottle [kg/m^3]
  double max_mass_kg = 1.2;           ///< cap: just above the heaviest test object (1.131 kg) [kg]
  double friction = 0.6;              ///< Coulomb friction (ObjectLibrary uses materials.yaml's
                                      ///< "procedural" entry instead)
  int ellipsoid_rings = 8;            ///< hull tessellation of ellipsoids (pole-to-pole bands)
  int ellipsoid_segments = 16;        ///< hull tessellation of ellipsoids (around)
  OffCentreRanges off_centre;         ///< the hammer, weighted bottle and weighted box
  std::uint64_t seed = 20240611;      ///< base seed of id-determined shapes (see below)
};

/// The id "proc_<kind>_<index, 4 digits>".
std::string ProceduralId(ProceduralKind kind, int index);

/// A random shape of `kind` drawn from `rng` (the draw order is fixed, so a seed gives the same
/// object), with id ProceduralId(kind, index). For box, cylinder, sphere and ellipsoid the body
/// frame O is the shape's centre and M = O; ellipsoids are one kHull part (the vertices of a
/// latitude-longitude mesh) with the exact mass properties of that hull. The off-centre kinds
/// are drawn by DrawHammer / DrawWeightedBar (off_centre_shapes.h): O at their centre of mass,
/// M at the centre of their bounding box. Material "procedural".
/// @throws std::invalid_argument if the ranges in `params` are empty or non-positive.
ObjectModel MakeProceduralObject(ProceduralKind kind, Rng& rng, const ProceduralParams& params,
                                 int index = 0);

/// The shape named by `id` ("proc_box_0003", "proc_weighted_bottle_0001"), drawn from
/// Rng(DeriveSeed(params.seed, id, 0)).
/// @throws InputError naming the id when it is not of that form.
ObjectModel MakeProceduralObject(std::string_view id, const ProceduralParams& params);

/// True if `id` starts with "proc_".
bool IsProceduralId(std::string_view id);

}  // namespace grasp::sim
