#pragma once
/// @file
/// Long training objects with their mass off centre (docs/objects.md, "Off-centre training
/// shapes"): a hammer (a light handle with a dense head at one end) and a weighted bar (a lying
/// cylinder or box of two sections, one end dense, like liquid settled in a bottle or a drill's
/// battery). Held away from the centre of mass they turn in the hand when lifted, as the heavy
/// test tools and bottles do; the training set needs such grasps and their failures.
///
/// Frames: M is the construction frame, at the centre of the parts' bounding box, x_M along the
/// long axis toward the dense end, z_M up (the object lies on the face z_M = min). O is the body
/// frame, at the centre of mass with axes parallel to M, so p_MOcm says how far off centre the
/// mass sits. Every part is a primitive ConvexPart posed in O (X_OP); the visual is the parts'
/// meshes.
///
/// Mass properties are exact: each part's unit-density integrals (mass_properties.h) times its
/// density, combined by mass (CombineBodyMasses), the parts being disjoint.

#include <string>

#include <Eigen/Core>

#include "grasp/common/random.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/objects/procedural_objects.h"

namespace grasp::sim {

/// A hammer: a round handle (a cylinder about x) from x_M = min, and a box head at its +x end
/// crossing it (centred on the handle's axis in y), both resting on z_M = min. The handle is round
/// as a real one is: a box handle held askew between the flat pads is twisted into line with them
/// by the closing, which a round one is not.
struct HammerShape {
  double handle_length_m = 0.0;          ///< [m]
  double handle_diameter_m = 0.0;        ///< [m]
  Eigen::Vector3d head_size_m{0, 0, 0};  ///< thickness along the handle (x), length (y), z [m]
  double handle_density_kg_m3 = 0.0;
  double head_density_kg_m3 = 0.0;
};

/// A lying bar of two sections of one cross-section along x: the light one from x_M = min, the
/// dense one to x_M = max.
struct WeightedBarShape {
  bool round = true;            ///< a cylinder about x (diameter width_m) or a box
  double length_m = 0.0;        ///< both sections [m]
  double width_m = 0.0;         ///< the diameter (round), else the width along y [m]
  double height_m = 0.0;        ///< the height along z (a box; equal to width_m when round) [m]
  double dense_fraction = 0.0;  ///< the dense section's share of the length, in (0, 1)
  double light_density_kg_m3 = 0.0;
  double dense_density_kg_m3 = 0.0;
};

/// The hammer `shape` as an object `id` (material "procedural", friction `friction`).
/// @throws std::invalid_argument if a size or density is not finite and > 0.
ObjectModel MakeHammerObject(const std::string& id, const HammerShape& shape, double friction);

/// The weighted bar `shape` as an object `id` (material "procedural", friction `friction`).
/// @throws std::invalid_argument if a size or density is not finite and > 0, the dense fraction
///   is not in (0, 1), or a round bar's height differs from its width.
ObjectModel MakeWeightedBarObject(const std::string& id, const WeightedBarShape& shape,
                                  double friction);

/// A random hammer from `params.off_centre`. Draw order: handle length, diameter, head thickness,
/// head length, handle density, head density (the head is as high as the handle is thick).
/// The densities are then scaled alike into [min_mass_kg, max_mass_kg] of total mass.
HammerShape DrawHammer(Rng& rng, const ProceduralParams& params);

/// A random weighted bar, `round` (bottle) or not (box), from `params.off_centre`. Draw order:
/// length, width, height (drawn for a round bar too, then unused), dense fraction, light
/// density, dense density (the bottle's or the box's range); the densities are then scaled alike
/// into the mass range.
WeightedBarShape DrawWeightedBar(Rng& rng, const ProceduralParams& params, bool round);

}  // namespace grasp::sim
