#pragma once
/// @file
/// An 8-bit RGB image in memory, top row first (the layout of PNG files).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace grasp::sim {

/// width x height pixels, 3 bytes each, row-major from the top-left pixel (u right, v down).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> data;  ///< size 3 * width * height

  RgbImage() = default;
  /// A width x height image filled with `rgb` (components in [0, 1]).
  /// Throws std::invalid_argument for a negative size.
  RgbImage(int width, int height, const Eigen::Vector3d& rgb = {0, 0, 0});

  /// Pointer to the 3 bytes of pixel (u, v); no bounds check.
  std::uint8_t* at(int u, int v) {
    return &data[3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(u))];
  }
  const std::uint8_t* at(int u, int v) const {
    return &data[3 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(u))];
  }
  /// Sets pixel (u, v) if it lies inside the image; `rgb` in [0, 1] (clamped).
  void Set(int u, int v, const Eigen::Vector3d& rgb);
  /// Pixel (u, v) as [0, 1] components.
  Eigen::Vector3d Get(int u, int v) const;
  /// Fills the rectangle [u0, u0 + w) x [v0, v0 + h), clipped to the image.
  void FillRect(int u0, int v0, int w, int h, const Eigen::Vector3d& rgb);
  /// Copies `src` with its top-left corner at (u0, v0), clipped to this image.
  void Paste(const RgbImage& src, int u0, int v0);
  /// Nearest-neighbour or box-filtered resize to new_width x new_height (>= 1).
  RgbImage Resized(int new_width, int new_height) const;

  bool operator==(const RgbImage&) const = default;
};

}  // namespace grasp::sim
