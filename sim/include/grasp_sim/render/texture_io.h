#pragma once
/// @file
/// Texture images: PNG through libpng (png_io.h) and JPEG through libjpeg-turbo (Debian
/// libjpeg62-turbo-dev, pkg-config `libjpeg`), told apart by the file's first bytes, not its name.
/// The object loader checks a texture's header when it loads the object (CheckTexture), the
/// renderer reads the whole image when it first draws it (ReadTexture).

#include <filesystem>

#include "grasp_sim/render/rgb_image.h"

namespace grasp::sim {

/// The image formats a texture may have.
enum class TextureFormat { kPng, kJpeg };

/// What a texture's header says.
struct TextureInfo {
  TextureFormat format = TextureFormat::kPng;
  int width = 0;
  int height = 0;
};

/// The format and size of the image `file` from its header (no pixels are decoded).
/// @throws InputError naming the file when it is missing, is neither PNG nor JPEG (its first
///   bytes are not a PNG or JPEG signature), or its header is not a readable PNG or JPEG header.
TextureInfo CheckTexture(const std::filesystem::path& file);

/// The image `file`, PNG or JPEG (by its first bytes), as 8-bit RGB, top row first.
/// @throws InputError naming the file as CheckTexture, or when its image data are corrupt.
RgbImage ReadTexture(const std::filesystem::path& file);

/// A baseline JPEG's pixels as 8-bit RGB (greyscale is expanded; a CMYK JPEG is an error). Every
/// warning of the decoder (e.g. "Premature end of JPEG file", extraneous bytes) is an error: a
/// damaged image is never drawn half grey.
/// @throws InputError naming the file when it is missing or not a readable, undamaged JPEG.
RgbImage ReadJpeg(const std::filesystem::path& file);

/// Writes `image` as a baseline JPEG of `quality` (1-100).
/// @throws InputError naming the file if the image is empty or the file cannot be written.
void WriteJpeg(const std::filesystem::path& file, const RgbImage& image, int quality = 95);

}  // namespace grasp::sim
