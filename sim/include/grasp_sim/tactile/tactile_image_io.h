#pragma once
/// @file
/// Looking at a tactile reading: a PNG heatmap and a text grid (`grasp trial --dump-tactile`).
///
/// Both draw each pad as seen from the object, looking down -z_P: x_P (columns, toward the finger
/// tip) to the right and y_P (rows) up, so taxel row rows-1 is the top line and row 0 the bottom.

#include <filesystem>
#include <string>

#include "grasp/tactile/tactile_reading.h"

namespace grasp::sim {

/// Options of WriteTactilePng.
struct TactilePngOptions {
  int taxel_px = 16;  ///< side of one taxel's square [px], 1..256
  int gap_px = 8;     ///< background between pads and around the image [px], 0..256
};

/// Writes the pads of `reading` side by side (pad 0 on the left) as an 8-bit RGB heatmap
/// (black 0 -> red -> yellow -> white 1, the "hot" colour map) with a one-pixel grid between
/// taxels. Throws std::invalid_argument for a reading without pads, pads of different sizes,
/// values outside [0, 1] or NaN, or bad options; InputError naming `path` if it cannot be written.
void WriteTactilePng(const grasp::TactileReading& reading, const std::filesystem::path& path,
                     const TactilePngOptions& options = {});

/// A text grid of every pad: a header line per pad ("pad k: rows x cols, sum = ..."), then one
/// line per taxel row (top line = row rows-1) of counts (value * max_count, rounded, 4 wide),
/// "." for 0; then the proprioception vector if any. Throws std::invalid_argument if
/// max_count < 1.
std::string FormatTactileText(const grasp::TactileReading& reading, int max_count = 4095);

}  // namespace grasp::sim
