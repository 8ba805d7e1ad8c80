#pragma once
// Internal: the OpenGL state and draw calls shared by DepthCamera and Renderer.
// Fixed-function OpenGL 1.x (compatibility profile on OSMesa).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/perception/depth_image.h"
#include "grasp_sim/render/render_scene.h"

namespace grasp::sim::internal {

/// OpenGL projection (column-major when stored in Matrix4d) that maps camera pixel (u, v) of the
/// OpenCV pinhole model to GL window pixel (u + 0.5, height - 0.5 - v), clipping at near/far.
Eigen::Matrix4d GlProjection(const CameraIntrinsics& intrinsics);

/// GL eye frame E (x right, y up, looking along -z) from the OpenCV camera frame C.
Eigen::Isometry3d X_EC();

/// Loads projection and the view X_EW = X_EC X_CW, sets the viewport to the context size.
void LoadCamera(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& X_WC);

/// Multiplies the current model-view matrix by X_WM (call inside glPushMatrix/glPopMatrix).
void MultPose(const Eigen::Isometry3d& X_WM);

/// Draws every depth-visible item with flat colour: RGB = its face normal in C encoded as
/// round((n + 1) * 127.5), A = item index + 1. Lighting and texturing off.
void DrawNormalsAndLabels(const RenderScene& scene, const Eigen::Isometry3d& X_WC);

/// Reads the current framebuffer (bottom-up in GL) into top-down rows: depth in [0, 1]
/// (1 = cleared / far plane) and RGBA8.
void ReadDepth(int width, int height, std::vector<float>* depth_top_down);
void ReadRgba(int width, int height, std::vector<unsigned char>* rgba_top_down);

/// Linear depth z_C [m] from a window depth value d in [0, 1] of GlProjection's range.
double LineariseDepth(double d, double near_m, double far_m);

}  // namespace grasp::sim::internal
