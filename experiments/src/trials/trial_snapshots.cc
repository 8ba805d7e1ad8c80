#include "trials/trial_snapshots.h"

#include <fstream>
#include <utility>

#include "grasp/common/error.h"
#include "grasp_sim/render/png_io.h"
#include "grasp_sim/render/snapshot.h"
#include "grasp_sim/tactile/tactile_image_io.h"

namespace grasp::cli {

void WriteReadingFiles(const TactileReading& reading, const std::filesystem::path& stem) {
  sim::WriteTactilePng(reading, stem.string() + ".png");
  const std::filesystem::path txt = stem.string() + ".txt";
  std::ofstream text(txt);
  text << sim::FormatTactileText(reading);
  if (!text) throw InputError(txt.string() + ": cannot be written");
}

TrialSnapshots::TrialSnapshots(std::filesystem::path dir, std::string object_id,
                               std::filesystem::path tactile_dir)
    : dir_(std::move(dir)), object_(std::move(object_id)), tactile_dir_(std::move(tactile_dir)) {
  if (!dir_.empty()) std::filesystem::create_directories(dir_);
  if (!tactile_dir_.empty()) std::filesystem::create_directories(tactile_dir_);
}

void TrialSnapshots::Take(sim::GraspScene& scene, const std::string& name, const std::string& phase,
                          const TactileReading* reading, std::optional<double> stability,
                          const std::optional<Eigen::Vector3d>& action_p_H) {
  const std::string stem = std::to_string(num_taken_++) + "_" + name;
  if (!tactile_dir_.empty() && reading != nullptr) WriteReadingFiles(*reading, tactile_dir_ / stem);
  if (dir_.empty()) return;
  const sim::RgbImage image =
      sim::ComposeSnapshot(scene.RenderColour(action_p_H), {object_, phase, stability}, reading);
  sim::WritePng(dir_ / (stem + ".png"), image);
  panels_.push_back(image);
  if (reading != nullptr) {
    sim::WritePng(dir_ / (stem + "_closeup.png"),
                  sim::ComposeSnapshot(scene.RenderCloseUp(action_p_H),
                                       {object_, phase + " (close-up)", stability}, reading));
  }
}

void TrialSnapshots::WriteSheet(int columns) const {
  if (dir_.empty() || panels_.empty()) return;
  const int n = static_cast<int>(panels_.size());
  sim::WritePng(dir_ / "sheet.png", sim::ComposeSheet(panels_, columns > 0 ? columns : n));
}

}  // namespace grasp::cli
