#pragma once
/// @file
/// What the scene tests (tests/sim/scene/) share: the default assets, loaded once, and the
/// objects they grasp.

#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/off_centre_shapes.h"
#include "grasp_sim/scene/scene_assets.h"
#include "test_utilities/test_utilities.h"

namespace grasp::sim::scene_tests {

// The assets are immutable and shared, as in a batch run.
inline const SceneAssets& Assets() {
  static const SceneAssets assets =
      SceneAssets::LoadDefaults(grasp::testing::SourceDir() / "assets");
  return assets;
}

// The built-in 5 x 5 x 10 cm, 0.3 kg box.
inline const ObjectModel& Box() {
  static const ObjectModel box = BuiltInObject("box");
  return box;
}

// A 24 cm lying box bar, 4 x 4 cm, its +x 40% dense: 0.51 kg, the centre of mass 6.5 cm from
// the middle toward +x. Held off its centre of mass it turns in the hand when lifted.
inline const ObjectModel& WeightedBar() {
  static const ObjectModel bar = MakeWeightedBarObject("bar",
                                                       {.round = false,
                                                        .length_m = 0.24,
                                                        .width_m = 0.04,
                                                        .height_m = 0.04,
                                                        .dense_fraction = 0.4,
                                                        .light_density_kg_m3 = 200.0,
                                                        .dense_density_kg_m3 = 3000.0},
                                                       0.8);
  return bar;
}

}  // namespace grasp::sim::scene_tests
