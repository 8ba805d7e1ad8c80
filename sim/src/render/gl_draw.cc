#include "render/gl_draw.h"

#include <cmath>

#include <GL/gl.h>

namespace grasp::sim::internal {

Eigen::Matrix4d GlProjection(const CameraIntrinsics& k) {
  const double w = k.width;
  const double h = k.height;
  const double n = k.near_m;
  const double f = k.far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  // x_ndc = 2 (u + 0.5) / w - 1 and y_ndc = 1 - 2 (v + 0.5) / h with u = fx x/z + cx,
  // v = fy y/z + cy, written in the eye frame (x_E = x_C, y_E = -y_C, z_E = -z_C).
  P(0, 0) = 2.0 * k.fx / w;
  P(0, 2) = 1.0 - (2.0 * k.cx + 1.0) / w;
  P(1, 1) = 2.0 * k.fy / h;
  P(1, 2) = (2.0 * k.cy + 1.0) / h - 1.0;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return P;
}

Eigen::Isometry3d X_EC() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return X;
}

void LoadCamera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC) {
  glViewport(0, 0, intrinsics.width, intrinsics.height);
  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d P = GlProjection(intrinsics);
  glLoadMatrixd(P.data());
  glMatrixMode(GL_MODELVIEW);
  const Eigen::Matrix4d V = (X_EC() * X_WC.inverse()).matrix();
  glLoadMatrixd(V.data());
}

void MultPose(const Eigen::Isometry3d& X_WM) {
  const Eigen::Matrix4d M = X_WM.matrix();
  glMultMatrixd(M.data());
}

void DrawNormalsAndLabels(const RenderScene& scene, const Eigen::Isometry3d& X_WC) {
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glShadeModel(GL_FLAT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  std::vector<unsigned char> colours;
  const Eigen::Matrix3d R_CW = X_WC.linear().transpose();
  for (int index = 0; index < scene.num_items(); ++index) {
    const RenderItem& item = scene.items()[static_cast<std::size_t>(index)];
    if (!item.visible_to_depth || item.geometry->corners_M.cols() == 0) continue;
    const Eigen::Matrix3Xd normals_C = (R_CW * item.X_WM.linear()) * item.geometry->face_normals_M;
    colours.resize(static_cast<std::size_t>(normals_C.cols()) * 12);
    for (Eigen::Index t = 0; t < normals_C.cols(); ++t) {
      for (int corner = 0; corner < 3; ++corner) {
        unsigned char* c = &colours[static_cast<std::size_t>(t * 12 + corner * 4)];
        for (int i = 0; i < 3; ++i) {
          c[i] = static_cast<unsigned char>(std::lround((normals_C(i, t) + 1.0) * 127.5));
        }
        c[3] = static_cast<unsigned char>(index + 1);
      }
    }
    glPushMatrix();
    MultPose(item.X_WM);
    glVertexPointer(3, GL_FLOAT, 0, item.geometry->corners_M.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(item.geometry->corners_M.cols()));
    glPopMatrix();
  }
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void ReadDepth(int width, int height, std::vector<float>* depth_top_down) {
  std::vector<float> bottom_up(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_FLOAT, bottom_up.data());
  depth_top_down->resize(bottom_up.size());
  const auto w = static_cast<std::size_t>(width);
  for (std::size_t row = 0; row < static_cast<std::size_t>(height); ++row) {
    std::copy_n(&bottom_up[row * w], w,
                &(*depth_top_down)[(static_cast<std::size_t>(height) - 1 - row) * w]);
  }
}

void ReadRgba(int width, int height, std::vector<unsigned char>* rgba_top_down) {
  const auto w4 = static_cast<std::size_t>(width) * 4;
  std::vector<unsigned char> bottom_up(w4 * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  rgba_top_down->resize(bottom_up.size());
  for (std::size_t row = 0; row < static_cast<std::size_t>(height); ++row) {
    std::copy_n(&bottom_up[row * w4], w4,
                &(*rgba_top_down)[(static_cast<std::size_t>(height) - 1 - row) * w4]);
  }
}

double LineariseDepth(double d, double near_m, double far_m) {
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * near_m * far_m / (far_m + near_m - z_ndc * (far_m - near_m));
}

}  // namespace grasp::sim::internal
