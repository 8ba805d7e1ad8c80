#include "grasp_sim/render/rgb_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace grasp::sim {
namespace {
std::uint8_t ToByte(double x) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0));
}
}  // namespace

RgbImage::RgbImage(int w, int h, const Eigen::Vector3d& rgb) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("RgbImage: negative size " + std::to_string(w) + " x " +
                                std::to_string(h));
  }
  data.resize(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (std::size_t i = 0; i < data.size(); i += 3) {
    for (int c = 0; c < 3; ++c) data[i + static_cast<std::size_t>(c)] = ToByte(rgb[c]);
  }
}

void RgbImage::Set(int u, int v, const Eigen::Vector3d& rgb) {
  if (u < 0 || v < 0 || u >= width || v >= height) return;
  std::uint8_t* p = at(u, v);
  for (int c = 0; c < 3; ++c) p[c] = ToByte(rgb[c]);
}

Eigen::Vector3d RgbImage::Get(int u, int v) const {
  const std::uint8_t* p = at(u, v);
  return Eigen::Vector3d(p[0], p[1], p[2]) / 255.0;
}

void RgbImage::FillRect(int u0, int v0, int w, int h, const Eigen::Vector3d& rgb) {
  for (int v = std::max(v0, 0); v < std::min(v0 + h, height); ++v) {
    for (int u = std::max(u0, 0); u < std::min(u0 + w, width); ++u) Set(u, v, rgb);
  }
}

void RgbImage::Paste(const RgbImage& src, int u0, int v0) {
  for (int v = std::max(0, -v0); v < src.height && v + v0 < height; ++v) {
    for (int u = std::max(0, -u0); u < src.width && u + u0 < width; ++u) {
      if (u + u0 < 0 || v + v0 < 0) continue;
      std::copy_n(src.at(u, v), 3, at(u + u0, v + v0));
    }
  }
}

RgbImage RgbImage::Resized(int new_width, int new_height) const {
  if (new_width < 1 || new_height < 1 || width < 1 || height < 1) {
    throw std::invalid_argument("RgbImage::Resized: cannot resize " + std::to_string(width) +
                                " x " + std::to_string(height) + " to " +
                                std::to_string(new_width) + " x " + std::to_string(new_height));
  }
  RgbImage out(new_width, new_height);
  // Box filter over the source pixels each output pixel covers (nearest when enlarging).
  for (int v = 0; v < new_height; ++v) {
    const int v0 = v * height / new_height;
    const int v1 = std::max(v0 + 1, (v + 1) * height / new_height);
    for (int u = 0; u < new_width; ++u) {
      const int u0 = u * width / new_width;
      const int u1 = std::max(u0 + 1, (u + 1) * width / new_width);
      int sum[3] = {0, 0, 0};
      for (int y = v0; y < v1; ++y) {
        for (int x = u0; x < u1; ++x) {
          for (int c = 0; c < 3; ++c) sum[c] += at(x, y)[c];
        }
      }
      const int n = (v1 - v0) * (u1 - u0);
      for (int c = 0; c < 3; ++c) out.at(u, v)[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace grasp::sim
