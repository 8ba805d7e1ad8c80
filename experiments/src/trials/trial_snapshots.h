#pragma once
/// @file
/// The snapshot sheet of one trial (grasp_sim/render/snapshot.h), shared by `grasp trial
/// --snapshots` and `grasp reproduce --snapshots`: each Take renders the scene's current state into
/// a panel (object id, phase, estimated stability, tactile insets, the next action's arrow), writes
/// it as <dir>/<index>_<name>.png, and WriteSheet tiles the panels into <dir>/sheet.png. A panel
/// with a reading also gets <dir>/<index>_<name>_closeup.png: the camera at the hand, looking
/// between the fingers (GraspScene::RenderCloseUp), with the same insets; it is not in the sheet.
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

/// Writes `reading` as <stem>.png (a heat map of the pads) and <stem>.txt (its counts).
/// @throws InputError if a file cannot be written.
void WriteReadingFiles(const TactileReading& reading, const std::filesystem::path& stem);

/// Records the panels of one trial; with an empty `dir` every call does nothing.
class TrialSnapshots {
 public:
  /// Creates `dir` and `tactile_dir` (unless empty). With a `tactile_dir`, every panel that
  /// shows a reading also writes it there as <index>_<name>.png and .txt (tactile_image_io.h).
  TrialSnapshots(std::filesystem::path dir, std::string object_id,
                 std::filesystem::path tactile_dir = {});

  /// True when snapshots or readings are written.
  bool enabled() const { return !dir_.empty() || !tactile_dir_.empty(); }

  /// Renders `scene` now as panel `<index>_<name>.png` labelled with `phase`, the estimate
  /// `stability` if given, the pads of `reading` if given, and an arrow along `action_p_H`
  /// (hand frame [m]) if given; writes `reading` into the tactile folder if there is one.
  void Take(sim::GraspScene& scene, const std::string& name, const std::string& phase,
            const TactileReading* reading, std::optional<double> stability = std::nullopt,
            const std::optional<Eigen::Vector3d>& action_p_H = std::nullopt);

  /// Writes <dir>/sheet.png from the panels taken so far (nothing if there are none), `columns`
  /// panels per row (0 = one row).
  void WriteSheet(int columns = 0) const;

 private:
  std::filesystem::path dir_;
  std::string object_;
  std::filesystem::path tactile_dir_;
  int num_taken_ = 0;
  std::vector<sim::RgbImage> panels_;
};

}  // namespace grasp::cli
