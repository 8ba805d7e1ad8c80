#pragma once
/// @file
/// Procedural training shapes: boxes, cylinders, spheres and ellipsoids of random size within the
/// hand's opening and random density. Ids look like "proc_box_0003"; an id alone (with the
/// parameters) determines the object, so object sets can list procedural shapes by id.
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

/// The shape families.
enum class ProceduralKind { kBox, kCylinder, kSphere, kEllipsoid };

/// "box", "cylinder", "sphere", "ellipsoid".
std::string_view ProceduralKindName(ProceduralKind kind);
/// Inverse of ProceduralKindName. @throws InputError naming the text.
ProceduralKind ParseProceduralKind(std::string_view name);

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
  std::uint64_t seed = 20240611;      ///< base seed of id-determined shapes (see below)
};

/// The id "proc_<kind>_<index, 4 digits>".
std::string ProceduralId(ProceduralKind kind, int index);

/// A random shape of `kind` drawn from `rng` (the draw order is fixed, so a seed gives the same
/// object), with id ProceduralId(kind, index). The body frame O is the shape's centre; M = O.
/// Ellipsoids are one kHull part (the vertices of a latitude-longitude mesh); their mass
/// properties are the exact ones of that hull. Material "procedural".
/// @throws std::invalid_argument if the ranges in `params` are empty or non-positive.
ObjectModel MakeProceduralObject(ProceduralKind kind, Rng& rng, const ProceduralParams& params,
                                 int index = 0);

/// The shape named by `id` ("proc_box_0003"), drawn from Rng(DeriveSeed(params.seed, id, 0)).
/// @throws InputError naming the id when it is not of that form.
ObjectModel MakeProceduralObject(std::string_view id, const ProceduralParams& params);

/// True if `id` starts with "proc_".
bool IsProceduralId(std::string_view id);

}  // namespace grasp::sim
