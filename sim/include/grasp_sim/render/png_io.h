#pragma once
/// @file
/// PNG files through libpng (simplified API: no setjmp, errors come back as messages).

#include <filesystem>

#include "grasp_sim/render/rgb_image.h"

namespace grasp::sim {

/// Writes `image` as an 8-bit RGB PNG (no timestamp: the same image gives the same bytes).
/// Throws InputError naming the file if the image is empty or the file cannot be written.
void WritePng(const std::filesystem::path& file, const RgbImage& image);

/// Reads any PNG (grey, palette, alpha, 16-bit are converted; alpha is composited on black) as
/// 8-bit RGB. Throws InputError naming the file if it is missing or not a valid PNG.
RgbImage ReadPng(const std::filesystem::path& file);

}  // namespace grasp::sim
