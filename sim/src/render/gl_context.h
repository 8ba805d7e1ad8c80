#pragma once
/// @file
/// A headless OpenGL context on OSMesa: software rasterisation into memory, no display, no GPU.

#include <memory>
#include <string>

namespace grasp::sim {

/// An OSMesa OpenGL (compatibility profile) context that owns its RGBA8 colour buffer and a 24-bit
/// depth buffer of `width` x `height` pixels.
///
/// Threading: a GL context is current in at most one thread at a time. Use one GlContext per
/// rendering thread (DepthCamera and Renderer each own one and call MakeCurrent() before every
/// frame, so several of them may share a thread). Not copyable or movable.
class GlContext {
 public:
  /// Creates the context and makes it current in the calling thread.
  /// Throws std::invalid_argument if a size is not in [1, max_size()], std::runtime_error naming
  /// OSMesa if the context cannot be created or bound.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Binds the context and its buffer to the calling thread. Throws std::runtime_error on failure.
  void MakeCurrent();
  /// Reallocates the framebuffer (contents are lost) and makes the context current.
  /// Throws like the constructor.
  void Resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  /// GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 ...".
  std::string Description();
  /// Largest width or height OSMesa accepts [px].
  static int max_size();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace grasp::sim
