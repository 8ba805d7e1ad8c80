#pragma once
/// @file
/// Trial snapshots like the paper's Fig. 1: a rendered scene with the tactile images as heatmap
/// insets, text labels (object id, phase, estimated stability) and, during adaption, the chosen
/// action as a 3D arrow in the scene; and a sheet that tiles the snapshots of a whole trial.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "grasp/tactile/tactile_reading.h"
#include "grasp_sim/render/render_scene.h"
#include "grasp_sim/render/rgb_image.h"

namespace grasp::sim {

/// The text of one snapshot.
struct SnapshotLabels {
  std::string object_id;            ///< e.g. "035_power_drill"
  std::string phase;                ///< e.g. "initial grasp", "correction 2", "final: stable"
  std::optional<double> stability;  ///< estimated p(stable | x), printed as "P(STABLE) = 0.62"
};

/// A heatmap of one pad: taxel (r, c) is a cell_px square at column c, row r (columns run along
/// the finger, x_P). Values in [0, 1] map black -> red -> yellow -> white ("hot"), with a 1 px
/// dark grid between cells. Throws std::invalid_argument for an empty pad, a non-finite value
/// or cell_px < 2.
RgbImage TactileHeatmap(const Eigen::MatrixXd& pad, int cell_px = 8);

/// The "hot" colour of a value in [0, 1] (clamped).
Eigen::Vector3d HotColour(double value);

/// The scene image with the labels in a panel at the top-left and, if `tactile` is given, one
/// heatmap inset per pad along the bottom-right (pad 0 leftmost, each captioned "PAD k").
/// Throws std::invalid_argument if `scene` is empty or a pad is invalid (see TactileHeatmap).
RgbImage ComposeSnapshot(const RgbImage& scene, const SnapshotLabels& labels,
                         const TactileReading* tactile = nullptr);

/// Tiles `panels` row by row, `columns` per row, on a white sheet with `gap_px` between panels.
/// Panels of other sizes are resized to the first panel's size. Throws std::invalid_argument if
/// there are no panels, a panel is empty, or columns < 1.
RgbImage ComposeSheet(const std::vector<RgbImage>& panels, int columns, int gap_px = 8);

/// Adds an arrow for an action (e.g. a hand translation) from `p_WTail` to `p_WTip` [m], hidden
/// from the depth camera, and returns its item index. Shaft and head scale with the length.
/// Throws std::invalid_argument if the points coincide.
int AddActionArrow(RenderScene* scene, const Eigen::Vector3d& p_WTail,
                   const Eigen::Vector3d& p_WTip, const Eigen::Vector3d& rgb = {0.9, 0.1, 0.1});

}  // namespace grasp::sim
