#pragma once
/// @file
/// The snapshot sheet of one trial (grasp_sim/render/snapshot.h), shared by `grasp trial
/// --snapshots` and `grasp reproduce --snapshots`: each Take renders the scene's current state into
/// a panel (object id, phase, estimated stability, tactile insets, the next action's arrow), writes
/// it as <dir>/<index>_<name>.png, and WriteSheet tiles the panels into <dir>/sheet.png.
///
/// Rendering only reads the scene (poses, joint angles) and draws no random numbers, so taking
/// snapshots never changes a trial's result.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/render/rgb_image.h"
#include "grasp_sim/scene/grasp_scene.h"

namespace grasp::cli {

/// Records the panels of one trial; with an empty `dir` every call does nothing.
class TrialSnapshots {
 public:
  /// Creates `dir` (unless empty). `columns`: panels per row of the sheet; 0 = one row.
  TrialSnapshots(std::filesystem::path dir, std::string object_id, int columns = 0);

  /// True when snapshots are written.
  bool enabled() const { return !dir_.empty(); }

  /// Renders `scene` now as panel `<index>_<name>.png` labelled with `phase`, the estimate
  /// `stability` if given, the pads of `reading` if given, and an arrow along `action_p_H`
  /// (hand frame [m]) if given.
  void Take(sim::GraspScene& scene, const std::string& name, const std::string& phase,
            const TactileReading* reading, std::optional<double> stability = std::nullopt,
            const std::optional<Eigen::Vector3d>& action_p_H = std::nullopt);

  /// Writes <dir>/sheet.png from the panels taken so far (nothing if there are none).
  void WriteSheet() const;

 private:
  std::filesystem::path dir_;
  std::string object_;
  int columns_;
  std::vector<sim::RgbImage> panels_;
};

}  // namespace grasp::cli
