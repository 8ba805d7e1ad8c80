#include "grasp_sim/tactile/tactile_image_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <png.h>

#include "grasp/common/error.h"

namespace grasp::sim {
namespace {

void CheckReading(const grasp::TactileReading& reading) {
  if (reading.pads.empty()) throw std::invalid_argument("tactile image: reading has no pads");
  for (std::size_t k = 0; k < reading.pads.size(); ++k) {
    const Eigen::MatrixXd& pad = reading.pads[k];
    if (pad.rows() != reading.pads[0].rows() || pad.cols() != reading.pads[0].cols() ||
        pad.size() == 0) {
      throw std::invalid_argument("tactile image: pad " + std::to_string(k) +
                                  " is empty or differs in size from pad 0");
    }
    if (!(pad.array() >= 0.0 && pad.array() <= 1.0).all()) {
      throw std::invalid_argument("tactile image: pad " + std::to_string(k) +
                                  " has values outside [0, 1] or NaN");
    }
  }
}

// The "hot" colour map: black -> red -> yellow -> white.
std::array<png_byte, 3> Hot(double v) {
  auto channel = [](double x) {
    return static_cast<png_byte>(std::lround(255.0 * std::clamp(x, 0.0, 1.0)));
  };
  return {channel(3.0 * v), channel(3.0 * v - 1.0), channel(3.0 * v - 2.0)};
}

using Rgb = std::vector<png_byte>;

// Renders the reading into a packed RGB buffer of width x height.
Rgb Render(const grasp::TactileReading& reading, const TactilePngOptions& o, int* width,
           int* height) {
  const int rows = static_cast<int>(reading.pads[0].rows());
  const int cols = static_cast<int>(reading.pads[0].cols());
  const int num_pads = static_cast<int>(reading.pads.size());
  const int pad_w = cols * o.taxel_px;
  *width = num_pads * pad_w + (num_pads + 1) * o.gap_px;
  *height = rows * o.taxel_px + 2 * o.gap_px;
  Rgb rgb(static_cast<std::size_t>(*width) * *height * 3, 64);  // dark grey background
  for (int k = 0; k < num_pads; ++k) {
    const int x0 = o.gap_px + k * (pad_w + o.gap_px);
    for (int py = 0; py < rows * o.taxel_px; ++py) {
      const int r = rows - 1 - py / o.taxel_px;  // row rows-1 on top: y_P up
      for (int px = 0; px < pad_w; ++px) {
        const int c = px / o.taxel_px;
        const bool grid = o.taxel_px >= 4 && (py % o.taxel_px == 0 || px % o.taxel_px == 0);
        std::array<png_byte, 3> colour = Hot(reading.pads[k](r, c));
        if (grid) colour = {32, 32, 32};
        const std::size_t at = (static_cast<std::size_t>(o.gap_px + py) * *width + x0 + px) * 3;
        std::copy(colour.begin(), colour.end(), rgb.begin() + static_cast<std::ptrdiff_t>(at));
      }
    }
  }
  return rgb;
}

}  // namespace

void WriteTactilePng(const grasp::TactileReading& reading, const std::filesystem::path& path,
                     const TactilePngOptions& options) {
  CheckReading(reading);
  if (options.taxel_px < 1 || options.taxel_px > 256 || options.gap_px < 0 ||
      options.gap_px > 256) {
    throw std::invalid_argument(
        "WriteTactilePng: taxel_px must be in [1, 256], gap_px in [0, 256]");
  }
  int width = 0;
  int height = 0;
  const Rgb rgb = Render(reading, options, &width, &height);
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw InputError(path.string() + ": cannot open for writing the tactile image");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw InputError(path.string() + ": libpng could not start writing");
  }
  std::vector<png_bytep> row_pointers(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    row_pointers[y] = const_cast<png_bytep>(rgb.data() + static_cast<std::size_t>(y) * width * 3);
  }
  if (setjmp(png_jmpbuf(png))) {  // libpng reports errors by longjmp; only PODs live here
    png_destroy_write_struct(&png, &info);
    throw InputError(path.string() + ": libpng failed writing the tactile image");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, row_pointers.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) throw InputError(path.string() + ": write failed");
}

std::string FormatTactileText(const grasp::TactileReading& reading, int max_count) {
  if (max_count < 1) throw std::invalid_argument("FormatTactileText: max_count must be >= 1");
  std::ostringstream out;
  for (std::size_t k = 0; k < reading.pads.size(); ++k) {
    const Eigen::MatrixXd& pad = reading.pads[k];
    out << "pad " << k << ": " << pad.rows() << " x " << pad.cols() << ", sum = " << std::fixed
        << std::setprecision(4) << pad.sum() << " (top line = row " << pad.rows() - 1
        << ", columns toward the tip)\n";
    for (Eigen::Index r = pad.rows() - 1; r >= 0; --r) {
      out << "  r" << std::setw(2) << std::left << r << std::right << " |";
      for (Eigen::Index c = 0; c < pad.cols(); ++c) {
        const long count = std::lround(pad(r, c) * max_count);
        out << std::setw(5) << (count == 0 ? std::string(".") : std::to_string(count));
      }
      out << '\n';
    }
  }
  if (reading.proprioception.size() > 0) {
    out << "proprioception:";
    for (Eigen::Index i = 0; i < reading.proprioception.size(); ++i) {
      out << ' ' << std::defaultfloat << std::setprecision(6) << reading.proprioception[i];
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace grasp::sim
