#include "grasp_sim/render/renderer.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include <GL/gl.h>

#include "grasp/common/error.h"
#include "grasp_sim/render/depth_camera.h"
#include "grasp_sim/render/texture_io.h"
#include "render/gl_context.h"
#include "render/gl_draw.h"

namespace grasp::sim {
namespace {

constexpr int kMaxLights = 8;  // fixed-function GL guarantees GL_LIGHT0..GL_LIGHT7

void RequireUnitColour(const Eigen::Vector3d& rgb, const std::string& where,
                       const std::string& field) {
  if (!rgb.allFinite() || rgb.minCoeff() < 0.0 || rgb.maxCoeff() > 1.0) {
    throw std::invalid_argument(where + ": " + field + " must have components in [0, 1]");
  }
}

// Intrinsics of the s-times larger image whose s x s pixel blocks average to one output pixel.
CameraIntrinsics Supersampled(const CameraIntrinsics& k, int s) {
  CameraIntrinsics hi = k;
  hi.width = k.width * s;
  hi.height = k.height * s;
  hi.fx = k.fx * s;
  hi.fy = k.fy * s;
  hi.cx = s * (k.cx + 0.5) - 0.5;
  hi.cy = s * (k.cy + 0.5) - 0.5;
  return hi;
}

void SetUpLights(const ColorCameraConfig& camera) {
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat ambient[] = {static_cast<GLfloat>(camera.ambient_rgb.x()),
                             static_cast<GLfloat>(camera.ambient_rgb.y()),
                             static_cast<GLfloat>(camera.ambient_rgb.z()), 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  for (int i = 0; i < kMaxLights; ++i) glDisable(GL_LIGHT0 + static_cast<GLenum>(i));
  for (std::size_t i = 0; i < camera.lights.size(); ++i) {
    const GLenum light = GL_LIGHT0 + static_cast<GLenum>(i);
    const Eigen::Vector3d d = camera.lights[i].direction_W.normalized();
    const Eigen::Vector3d& c = camera.lights[i].rgb;
    // Directional (w = 0), given while the model-view holds the view so it is fixed in W.
    const GLfloat position[] = {static_cast<GLfloat>(d.x()), static_cast<GLfloat>(d.y()),
                                static_cast<GLfloat>(d.z()), 0.0f};
    const GLfloat diffuse[] = {static_cast<GLfloat>(c.x()), static_cast<GLfloat>(c.y()),
                               static_cast<GLfloat>(c.z()), 1.0f};
    const GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glLightfv(light, GL_POSITION, position);
    glLightfv(light, GL_DIFFUSE, diffuse);
    glLightfv(light, GL_AMBIENT, black);
    glLightfv(light, GL_SPECULAR, black);
    glEnable(light);
  }
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glShadeModel(GL_SMOOTH);
}

// Averages s x s blocks of a top-down RGBA8 buffer into an RgbImage.
RgbImage Downsample(const std::vector<unsigned char>& rgba, int width, int height, int s) {
  RgbImage out(width, height);
  const auto hi_width = static_cast<std::size_t>(width * s);
  const int n = s * s;
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < s; ++dy) {
        const std::size_t row = static_cast<std::size_t>(v * s + dy) * hi_width;
        for (int dx = 0; dx < s; ++dx) {
          const unsigned char* p = &rgba[4 * (row + static_cast<std::size_t>(u * s + dx))];
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      for (int c = 0; c < 3; ++c) out.at(u, v)[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

}  // namespace

void ColorCameraConfig::Validate(const std::string& where) const {
  DepthCameraConfig geometry;  // the same pinhole checks as the depth camera
  geometry.intrinsics = intrinsics;
  geometry.X_WC = X_WC;
  geometry.Validate(where);
  if (supersampling < 1 || supersampling > 8) {
    throw std::invalid_argument(where + ": supersampling = " + std::to_string(supersampling) +
                                ": must be in [1, 8]");
  }
  if (intrinsics.width * supersampling > GlContext::max_size() ||
      intrinsics.height * supersampling > GlContext::max_size()) {
    throw std::invalid_argument(where + ": image size x supersampling exceeds " +
                                std::to_string(GlContext::max_size()) + " px");
  }
  RequireUnitColour(background_rgb, where, "background_rgb");
  RequireUnitColour(ambient_rgb, where, "ambient_rgb");
  if (lights.size() > static_cast<std::size_t>(kMaxLights)) {
    throw std::invalid_argument(where + ": " + std::to_string(lights.size()) +
                                " lights; at most 8 are supported");
  }
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string field = "lights[" + std::to_string(i) + "]";
    RequireUnitColour(lights[i].rgb, where, field + ".rgb");
    if (!lights[i].direction_W.allFinite() || !(lights[i].direction_W.norm() > 0.0)) {
      throw std::invalid_argument(where + ": " + field + ".direction must be a non-zero vector");
    }
  }
}

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  std::map<std::string, GLuint> textures;  // file path -> GL texture name

  GLuint Texture(const RenderItem& item);
  void DrawItem(const RenderItem& item);
};

GLuint Renderer::Impl::Texture(const RenderItem& item) {
  const std::string& file = item.mesh->texture_file;
  if (auto it = textures.find(file); it != textures.end()) return it->second;
  RgbImage image;
  try {
    image = ReadTexture(file);
  } catch (const InputError& e) {
    throw InputError("render item '" + item.name + "': texture: " + e.what());
  }
  // Image rows run top-down; GL texture row 0 is t = 0, and mesh uv put v = 0 at the image bottom.
  std::vector<std::uint8_t> bottom_up(image.data.size());
  const auto row_bytes = 3 * static_cast<std::size_t>(image.width);
  for (int v = 0; v < image.height; ++v) {
    std::copy_n(&image.data[static_cast<std::size_t>(v) * row_bytes], row_bytes,
                &bottom_up[static_cast<std::size_t>(image.height - 1 - v) * row_bytes]);
  }
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
               bottom_up.data());
  if (glGetError() != GL_NO_ERROR) {
    glDeleteTextures(1, &name);
    throw InputError("render item '" + item.name + "': texture " + file + ": OpenGL rejected the " +
                     std::to_string(image.width) + " x " + std::to_string(image.height) + " image");
  }
  textures.emplace(file, name);
  return name;
}

void Renderer::Impl::DrawItem(const RenderItem& item) {
  const TriangleMesh& mesh = *item.mesh;
  if (mesh.triangles.cols() == 0) return;
  const bool textured = !mesh.texture_file.empty();
  if (textured) {
    glBindTexture(GL_TEXTURE_2D, Texture(item));
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3d(1.0, 1.0, 1.0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_DOUBLE, 0, mesh.uv.data());
  } else {
    glDisable(GL_TEXTURE_2D);
    glColor3d(mesh.rgb.x(), mesh.rgb.y(), mesh.rgb.z());
  }
  glPushMatrix();
  internal::MultPose(item.X_WM);
  glVertexPointer(3, GL_DOUBLE, 0, mesh.vertices_O.data());
  glNormalPointer(GL_DOUBLE, 0, item.geometry->vertex_normals_M.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * mesh.triangles.cols()), GL_UNSIGNED_INT,
                 mesh.triangles.data());
  glPopMatrix();
  if (textured) {
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
  }
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer() {
  if (impl_->context != nullptr && !impl_->textures.empty()) {
    impl_->context->MakeCurrent();
    for (const auto& [file, name] : impl_->textures) glDeleteTextures(1, &name);
  }
}

int Renderer::num_cached_textures() const { return static_cast<int>(impl_->textures.size()); }

RgbImage Renderer::Render(const RenderScene& scene, const ColorCameraConfig& camera) {
  camera.Validate();
  const int s = camera.supersampling;
  const CameraIntrinsics hi = Supersampled(camera.intrinsics, s);
  if (impl_->context == nullptr) impl_->context = std::make_unique<GlContext>(hi.width, hi.height);
  if (impl_->context->width() != hi.width || impl_->context->height() != hi.height) {
    impl_->context->Resize(hi.width, hi.height);
  }
  impl_->context->MakeCurrent();
  const Eigen::Vector3d& bg = camera.background_rgb;
  glClearColor(static_cast<GLfloat>(bg.x()), static_cast<GLfloat>(bg.y()),
               static_cast<GLfloat>(bg.z()), 1.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  internal::LoadCamera(hi, camera.X_WC);
  SetUpLights(camera);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const RenderItem& item : scene.items()) {
    if (item.visible_to_depth) impl_->DrawItem(item);
  }
  // Annotations (action arrows) last, over a cleared depth buffer: on top of the hand and the
  // object (an action's arrow starts inside the palm), still shaded and self-occluding.
  glClear(GL_DEPTH_BUFFER_BIT);
  for (const RenderItem& item : scene.items()) {
    if (!item.visible_to_depth) impl_->DrawItem(item);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  std::vector<unsigned char> rgba;
  internal::ReadRgba(hi.width, hi.height, &rgba);
  return Downsample(rgba, camera.intrinsics.width, camera.intrinsics.height, s);
}

}  // namespace grasp::sim
