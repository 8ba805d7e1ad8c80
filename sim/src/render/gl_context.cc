#include "render/gl_context.h"

#include <stdexcept>
#include <vector>

#include <GL/osmesa.h>

namespace grasp::sim {
namespace {
// OSMesa's compile-time limit (SWRAST_MAX_WIDTH / llvmpipe's max texture size is larger).
constexpr int kMaxSize = 16384;
}  // namespace

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // RGBA8, bottom row first
};

int GlContext::max_size() { return kMaxSize; }

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw std::invalid_argument("GlContext: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside [1, " +
                                std::to_string(kMaxSize) + "]");
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error(
        "GlContext: OSMesaCreateContextAttribs failed (RGBA, 24-bit depth, compatibility "
        "profile); is libOSMesa (Debian libosmesa6) installed and working?");
  }
  Resize(width, height);
}

GlContext::~GlContext() {
  if (impl_ != nullptr && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void GlContext::Resize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw std::invalid_argument("GlContext::Resize: size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is outside [1, " +
                                std::to_string(kMaxSize) + "]");
  }
  width_ = width;
  height_ = height;
  impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  MakeCurrent();
}

void GlContext::MakeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("GlContext: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                             " x " + std::to_string(height_) + " RGBA8 buffer");
  }
}

std::string GlContext::Description() {
  MakeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer != nullptr ? renderer : "?") + " / " +
         (version != nullptr ? version : "?");
}

}  // namespace grasp::sim
