#include "grasp_sim/render/texture_io.h"

#include <array>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>

// jpeglib.h needs size_t and FILE declared before it.
#include <jpeglib.h>
#include <png.h>

#include "grasp/common/error.h"
#include "grasp_sim/render/png_io.h"

namespace grasp::sim {
namespace {

namespace fs = std::filesystem;

// libjpeg's error manager with a way back: error_exit (and, to refuse damaged files, every
// warning) formats the message and jumps back to the setjmp of the call that began the work.
struct JpegErrorManager {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void OnJpegError(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrorManager*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

void OnJpegMessage(j_common_ptr info, int level) {
  if (level < 0) OnJpegError(info);  // a warning: corrupt or truncated data
}

// A FILE* closed on scope exit.
class CFile {
 public:
  CFile(const fs::path& file, const char* mode) : file_(std::fopen(file.c_str(), mode)) {}
  ~CFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  CFile(const CFile&) = delete;
  CFile& operator=(const CFile&) = delete;
  std::FILE* get() const { return file_; }

 private:
  std::FILE* file_;
};

// Decodes the JPEG in `in`: only the header when `image` is null, else the pixels too (into
// `image`, already sized by the caller from a first header-only pass). Returns false with the
// decoder's message in `message` on any error or warning. No C++ object with a destructor lives
// in this frame, so that the longjmp back to it skips none.
bool DecodeJpeg(std::FILE* in, int* width, int* height, RgbImage* image,
                char (&message)[JMSG_LENGTH_MAX]) {
  jpeg_decompress_struct info;
  JpegErrorManager errors;
  info.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = OnJpegError;
  errors.manager.emit_message = OnJpegMessage;
  if (setjmp(errors.jump) != 0) {
    jpeg_destroy_decompress(&info);
    std::memcpy(message, errors.message, sizeof(message));
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, in);
  jpeg_read_header(&info, TRUE);
  *width = static_cast<int>(info.image_width);
  *height = static_cast<int>(info.image_height);
  if (image != nullptr) {
    if (image->width != *width || image->height != *height) {
      std::snprintf(errors.message, sizeof(errors.message), "changed size while read");
      std::longjmp(errors.jump, 1);
    }
    info.out_color_space = JCS_RGB;
    jpeg_start_decompress(&info);
    while (info.output_scanline < info.output_height) {
      JSAMPROW row = image->at(0, static_cast<int>(info.output_scanline));
      jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
  }
  jpeg_destroy_decompress(&info);
  return true;
}

// The JPEG's size from its header. @throws InputError naming the file.
std::array<int, 2> JpegSize(const fs::path& file) {
  const CFile in(file, "rb");
  if (in.get() == nullptr) throw InputError(file.string() + ": cannot open the JPEG file");
  int width = 0, height = 0;
  char message[JMSG_LENGTH_MAX] = "";
  if (!DecodeJpeg(in.get(), &width, &height, nullptr, message)) {
    throw InputError(file.string() + ": not a readable JPEG: " + message);
  }
  return {width, height};
}

// The first bytes of `file`'s content (fewer for a short file).
std::string Signature(const fs::path& file) {
  const CFile in(file, "rb");
  if (in.get() == nullptr) throw InputError(file.string() + ": cannot open the texture file");
  char bytes[8] = {};
  const std::size_t n = std::fread(bytes, 1, sizeof(bytes), in.get());
  return std::string(bytes, n);
}

constexpr char kPngSignature[] = "\x89PNG\r\n\x1a\n";

TextureFormat FormatOf(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": texture file not found");
  const std::string head = Signature(file);
  if (head == std::string(kPngSignature, 8)) return TextureFormat::kPng;
  if (head.size() >= 3 && head.compare(0, 3, "\xff\xd8\xff") == 0) return TextureFormat::kJpeg;
  throw InputError(file.string() + ": texture format not supported (" +
                   std::to_string(head.size()) +
                   "-byte signature is neither PNG nor JPEG; textures are read as PNG or JPEG "
                   "only)");
}

}  // namespace

TextureInfo CheckTexture(const fs::path& file) {
  TextureInfo info;
  info.format = FormatOf(file);
  if (info.format == TextureFormat::kJpeg) {
    const std::array<int, 2> size = JpegSize(file);
    info.width = size[0];
    info.height = size[1];
  } else {
    png_image png;
    std::memset(&png, 0, sizeof(png));
    png.version = PNG_IMAGE_VERSION;
    const int ok = png_image_begin_read_from_file(&png, file.c_str());
    const std::string message = png.message;
    info.width = static_cast<int>(png.width);
    info.height = static_cast<int>(png.height);
    png_image_free(&png);
    if (ok == 0) throw InputError(file.string() + ": not a readable PNG: " + message);
  }
  if (info.width < 1 || info.height < 1) {
    throw InputError(file.string() + ": texture has no pixels (" + std::to_string(info.width) +
                     " x " + std::to_string(info.height) + ")");
  }
  return info;
}

RgbImage ReadTexture(const fs::path& file) {
  return FormatOf(file) == TextureFormat::kJpeg ? ReadJpeg(file) : ReadPng(file);
}

RgbImage ReadJpeg(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError(file.string() + ": JPEG file not found");
  const std::array<int, 2> size = JpegSize(file);
  RgbImage image(size[0], size[1]);
  const CFile in(file, "rb");
  if (in.get() == nullptr) throw InputError(file.string() + ": cannot open the JPEG file");
  int width = 0, height = 0;
  char message[JMSG_LENGTH_MAX] = "";
  if (!DecodeJpeg(in.get(), &width, &height, &image, message)) {
    throw InputError(file.string() + ": corrupt JPEG: " + message);
  }
  return image;
}

namespace {

// Encodes `image` into `out`; false with the encoder's message on an error (see DecodeJpeg).
bool EncodeJpeg(std::FILE* out, const RgbImage& image, int quality,
                char (&message)[JMSG_LENGTH_MAX]) {
  jpeg_compress_struct info;
  JpegErrorManager errors;
  info.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = OnJpegError;
  errors.manager.emit_message = OnJpegMessage;
  if (setjmp(errors.jump) != 0) {
    jpeg_destroy_compress(&info);
    std::memcpy(message, errors.message, sizeof(message));
    return false;
  }
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, out);
  info.image_width = static_cast<JDIMENSION>(image.width);
  info.image_height = static_cast<JDIMENSION>(image.height);
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    // libjpeg takes non-const rows; it only reads them.
    JSAMPROW row = const_cast<JSAMPROW>(image.at(0, static_cast<int>(info.next_scanline)));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
  return true;
}

}  // namespace

void WriteJpeg(const fs::path& file, const RgbImage& image, int quality) {
  if (image.width < 1 || image.height < 1 ||
      image.data.size() !=
          3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw InputError(file.string() + ": cannot write an empty or inconsistent image (" +
                     std::to_string(image.width) + " x " + std::to_string(image.height) + ")");
  }
  if (quality < 1 || quality > 100) {
    throw InputError(file.string() + ": JPEG quality " + std::to_string(quality) +
                     " is not in 1-100");
  }
  char message[JMSG_LENGTH_MAX] = "";
  bool ok = false;
  {
    const CFile out(file, "wb");
    if (out.get() == nullptr) throw InputError(file.string() + ": cannot open for writing");
    ok = EncodeJpeg(out.get(), image, quality, message) && std::ferror(out.get()) == 0;
  }
  if (!ok) throw InputError(file.string() + ": cannot write JPEG: " + message);
}

}  // namespace grasp::sim
