#include "trial_snapshots.h"

#include <utility>

#include "grasp_sim/render/png_io.h"
#include "grasp_sim/render/snapshot.h"

namespace grasp::cli {

TrialSnapshots::TrialSnapshots(std::filesystem::path dir, std::string object_id, int columns)
    : dir_(std::move(dir)), object_(std::move(object_id)), columns_(columns) {
  if (!dir_.empty()) std::filesystem::create_directories(dir_);
}

void TrialSnapshots::Take(sim::GraspScene& scene, const std::string& name, const std::string& phase,
                          const TactileReading* reading, std::optional<double> stability,
                          const std::optional<Eigen::Vector3d>& action_p_H) {
  if (dir_.empty()) return;
  const sim::RgbImage image =
      sim::ComposeSnapshot(scene.RenderColour(action_p_H), {object_, phase, stability}, reading);
  sim::WritePng(dir_ / (std::to_string(panels_.size()) + "_" + name + ".png"), image);
  panels_.push_back(image);
}

void TrialSnapshots::WriteSheet() const {
  if (dir_.empty() || panels_.empty()) return;
  const int n = static_cast<int>(panels_.size());
  sim::WritePng(dir_ / "sheet.png", sim::ComposeSheet(panels_, columns_ > 0 ? columns_ : n));
}

}  // namespace grasp::cli
