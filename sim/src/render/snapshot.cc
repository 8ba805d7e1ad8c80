#include "grasp_sim/render/snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "grasp_sim/render/primitive_meshes.h"
#include "render/bitmap_font.h"

namespace grasp::sim {
namespace {

const Eigen::Vector3d kInk{0.05, 0.05, 0.08};
const Eigen::Vector3d kPanel{1.0, 1.0, 1.0};
const Eigen::Vector3d kGrid{0.15, 0.15, 0.15};

// Blends a rectangle toward `rgb` by `alpha` (a translucent label panel).
void BlendRect(int u0, int v0, int w, int h, const Eigen::Vector3d& rgb, double alpha,
               RgbImage* image) {
  for (int v = std::max(v0, 0); v < std::min(v0 + h, image->height); ++v) {
    for (int u = std::max(u0, 0); u < std::min(u0 + w, image->width); ++u) {
      image->Set(u, v, (1.0 - alpha) * image->Get(u, v) + alpha * rgb);
    }
  }
}

std::vector<std::string> LabelLines(const SnapshotLabels& labels) {
  std::vector<std::string> lines;
  if (!labels.object_id.empty()) lines.push_back(labels.object_id);
  if (!labels.phase.empty()) lines.push_back(labels.phase);
  if (labels.stability) {
    char text[64];
    std::snprintf(text, sizeof(text), "P(STABLE) = %.2f", *labels.stability);
    lines.emplace_back(text);
  }
  return lines;
}

}  // namespace

Eigen::Vector3d HotColour(double value) {
  const double x = std::clamp(value, 0.0, 1.0) * 3.0;
  return {std::clamp(x, 0.0, 1.0), std::clamp(x - 1.0, 0.0, 1.0), std::clamp(x - 2.0, 0.0, 1.0)};
}

RgbImage TactileHeatmap(const Eigen::MatrixXd& pad, int cell_px) {
  if (pad.size() == 0) throw std::invalid_argument("TactileHeatmap: empty pad");
  if (!pad.allFinite()) throw std::invalid_argument("TactileHeatmap: non-finite taxel value");
  if (cell_px < 2) {
    throw std::invalid_argument("TactileHeatmap: cell_px = " + std::to_string(cell_px) +
                                " must be >= 2");
  }
  const int rows = static_cast<int>(pad.rows());
  const int cols = static_cast<int>(pad.cols());
  RgbImage image(cols * cell_px + 1, rows * cell_px + 1, kGrid);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      image.FillRect(c * cell_px + 1, r * cell_px + 1, cell_px - 1, cell_px - 1,
                     HotColour(pad(r, c)));
    }
  }
  return image;
}

RgbImage ComposeSnapshot(const RgbImage& scene, const SnapshotLabels& labels,
                         const TactileReading* tactile) {
  if (scene.width < 1 || scene.height < 1)
    throw std::invalid_argument("ComposeSnapshot: empty scene");
  RgbImage out = scene;
  const int scale = std::max(1, scene.width / 320);
  const std::vector<std::string> lines = LabelLines(labels);
  if (!lines.empty()) {
    int width = 0;
    for (const auto& line : lines) width = std::max(width, TextWidth(line, scale));
    const int pad = 4 * scale;
    BlendRect(0, 0, width + 2 * pad, static_cast<int>(lines.size()) * TextHeight(scale) + 2 * pad,
              kPanel, 0.8, &out);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      DrawText(lines[i], pad, pad + static_cast<int>(i) * TextHeight(scale), kInk, scale, &out);
    }
  }
  if (tactile == nullptr || tactile->pads.empty()) return out;
  // Insets along the bottom-right, pad 0 leftmost, each at most a quarter of the scene wide,
  // after a colour scale at the far right: the "hot" map from 0 (no pressure) to 1 (saturation).
  const int n = static_cast<int>(tactile->pads.size());
  const int margin = 6 * scale;
  const int bar_width = 6 * scale, bar_height = 40 * scale;
  const int max_width = std::max(8, (scene.width / 2 - margin * (n + 2) - bar_width) / n);
  int u = scene.width - margin - bar_width;
  {
    const int v0 = scene.height - margin - bar_height;
    const int label_width = TextWidth("1", scale);
    BlendRect(u - 2 - label_width - 2, v0 - TextHeight(scale) - 4, bar_width + label_width + 6,
              bar_height + 2 * TextHeight(scale) + 8, kPanel, 0.8, &out);
    for (int y = 0; y < bar_height; ++y) {
      const Eigen::Vector3d rgb = HotColour(1.0 - static_cast<double>(y) / (bar_height - 1));
      for (int x = 0; x < bar_width; ++x) out.Set(u + x, v0 + y, rgb);
    }
    DrawText("1", u - label_width - 2, v0, kInk, scale, &out);
    DrawText("0", u - label_width - 2, v0 + bar_height - TextHeight(scale), kInk, scale, &out);
    u -= margin + label_width + 2;
  }
  for (int k = n - 1; k >= 0; --k) {
    const Eigen::MatrixXd& pad = tactile->pads[static_cast<std::size_t>(k)];
    const int cell = std::max(
        2, std::min(12 * scale, max_width / std::max<int>(1, static_cast<int>(pad.cols()))));
    const RgbImage inset = TactileHeatmap(pad, cell);
    u -= inset.width;
    const int v = scene.height - margin - inset.height;
    BlendRect(u - 2, v - TextHeight(scale) - 4, inset.width + 4,
              inset.height + TextHeight(scale) + 6, kPanel, 0.8, &out);
    out.Paste(inset, u, v);
    DrawText("PAD " + std::to_string(k), u, v - TextHeight(scale) - 2, kInk, scale, &out);
    u -= margin;
  }
  return out;
}

RgbImage ComposeSheet(const std::vector<RgbImage>& panels, int columns, int gap_px) {
  if (panels.empty()) throw std::invalid_argument("ComposeSheet: no panels");
  if (columns < 1 || gap_px < 0) {
    throw std::invalid_argument("ComposeSheet: columns = " + std::to_string(columns) +
                                ", gap_px = " + std::to_string(gap_px) + " (need >= 1, >= 0)");
  }
  const int w = panels.front().width;
  const int h = panels.front().height;
  const int n = static_cast<int>(panels.size());
  const int cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols;
  RgbImage sheet(cols * w + (cols + 1) * gap_px, rows * h + (rows + 1) * gap_px, {1.0, 1.0, 1.0});
  for (int i = 0; i < n; ++i) {
    const RgbImage& panel = panels[static_cast<std::size_t>(i)];
    if (panel.width < 1 || panel.height < 1) {
      throw std::invalid_argument("ComposeSheet: panel " + std::to_string(i) + " is empty");
    }
    const RgbImage sized = (panel.width == w && panel.height == h) ? panel : panel.Resized(w, h);
    sheet.Paste(sized, gap_px + (i % cols) * (w + gap_px), gap_px + (i / cols) * (h + gap_px));
  }
  return sheet;
}

int AddActionArrow(RenderScene* scene, const Eigen::Vector3d& p_WTail,
                   const Eigen::Vector3d& p_WTip, const Eigen::Vector3d& rgb) {
  const double length = (p_WTip - p_WTail).norm();
  const Eigen::Isometry3d X_WM = ArrowPose(p_WTail, p_WTip);  // throws if they coincide
  const double head = 0.3 * length;
  TriangleMesh arrow = MakeArrowMesh(length, 0.06 * length, 0.15 * length, head, rgb);
  return scene->AddItem("action_arrow", std::move(arrow), X_WM, /*visible_to_depth=*/false);
}

}  // namespace grasp::sim
