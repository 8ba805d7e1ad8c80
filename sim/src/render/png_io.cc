#include "grasp_sim/render/png_io.h"

#include <cstring>
#include <string>

#include <png.h>

#include "grasp/common/error.h"

namespace grasp::sim {

void WritePng(const std::filesystem::path& file, const RgbImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.data.size() !=
          3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw InputError(file.string() + ": cannot write an empty or inconsistent image (" +
                     std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_file(&png, file.c_str(), 0, image.data.data(),
                                         static_cast<png_int_32>(3 * image.width), nullptr);
  if (ok == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(file.string() + ": cannot write PNG: " + message);
  }
}

RgbImage ReadPng(const std::filesystem::path& file) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": PNG file not found");
  }
  if (png_image_begin_read_from_file(&png, file.c_str()) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(file.string() + ": not a readable PNG: " + message);
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.data.data(),
                            static_cast<png_int_32>(3 * image.width), nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw InputError(file.string() + ": corrupt PNG: " + message);
  }
  return image;
}

}  // namespace grasp::sim
