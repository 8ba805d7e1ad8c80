#pragma once
/// @file
/// A built-in 5 x 7 pixel bitmap font for labels on snapshots (no font files needed).
/// Covers digits, letters (lower case is drawn as upper case), space and . , : ; - + = % ( ) / _
/// ' ! ? # < > *; any other character is drawn as a hollow box.

#include <string_view>

#include <Eigen/Core>

#include "grasp_sim/render/rgb_image.h"

namespace grasp::sim {

/// Glyph cell: 5 x 7 pixels plus 1 column and 1 row of spacing, times `scale`.
constexpr int kGlyphWidth = 6;
constexpr int kGlyphHeight = 8;

/// Width and height [px] of `text` drawn at `scale` (>= 1), one line.
int TextWidth(std::string_view text, int scale = 1);
inline int TextHeight(int scale = 1) { return kGlyphHeight * scale; }

/// Draws `text` with its top-left corner at (u, v), clipped to the image; each font pixel becomes
/// a scale x scale square of `rgb`.
void DrawText(std::string_view text, int u, int v, const Eigen::Vector3d& rgb, int scale,
              RgbImage* image);

}  // namespace grasp::sim
