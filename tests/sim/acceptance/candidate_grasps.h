#pragma once
/// @file
/// A small fixed set of hand poses for one object, built from its TRUE pose and geometry: the
/// acceptance test of the hand and the objects (docs/acceptance.md), not the method.
///
/// Closing directions: the horizontal axes u at yaws 0, 45, 90 and 135 deg from the object's x
/// axis (projected on the table). An axis is kept if the object's width along it, w(u) =
/// h(u) + h(-u) with h the support of the collision parts, fits the open hand with a margin on
/// each side; kept axes are sorted narrowest first. For each kept axis, in that order:
///
///   top   z_H = -z_W, x_H = u, palm centred between the fingers along u (the mid of the
///         object's extent along u) and over the centre of mass along y_H; height from
///         TopDownGraspPose (palm face above the object's top, fingertips above the table).
///   side  z_H = d = +-(z_W x u) (two approach directions), x_H = u, at the object's mid
///         height (raised so the hand clears the table); the pads level with the centre of
///         mass along d unless the palm would then hit the object's near side.
///
/// So an object has at most 4 x 3 poses, ordered from most to least likely to hold: the
/// narrowest grasp first, and top-down before side at each axis.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp_sim/builtin_shapes.h"
#include "grasp_sim/grasp_executor.h"
#include "grasp_sim/object_model.h"
#include "grasp_sim/urdf_hand_loader.h"

namespace grasp::testing {

/// One candidate hand pose at the grasp (the executor backs off along -z_H for the pre-grasp).
struct CandidateGrasp {
  std::string name;  ///< e.g. "top@90", "side@0+" (kind, yaw of x_H from x_O in deg, sign of d)
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  double width_m = 0.0;  ///< object width along the closing axis x_H [m]
};

/// Dimensions of the open hand that the poses need, from its description (all in H).
struct OpenHandGeometry {
  double pad_depth_m = 0.0;   ///< z_H of the pad centres at the open preshape [m]
  double palm_face_m = 0.0;   ///< z_H of the palm's face toward the object [m]
  double opening_m = 0.0;     ///< distance of the pad centres along x_H [m]
  double half_height_m = 0.0; ///< largest extent of any link along +-y_H [m]
};

/// Reads OpenHandGeometry from `hand` at its open actuator position.
inline OpenHandGeometry MeasureOpenHand(const sim::HandDescription& hand) {
  const Eigen::VectorXd q = hand.JointPositionsForActuator(hand.actuator.open_position_rad);
  const std::vector<Eigen::Isometry3d> X_HL = hand.LinkPosesInHand(q);
  const std::vector<Eigen::Isometry3d> X_HP = hand.PadPosesInHand(q);
  OpenHandGeometry g;
  for (size_t l = 0; l < hand.links.size(); ++l) {
    for (const sim::HandBox& box : hand.links[l].boxes) {
      const Eigen::Isometry3d X_HG = X_HL[l] * box.X_LG;
      const Eigen::Matrix3d abs_R = X_HG.linear().cwiseAbs();
      const Eigen::Vector3d reach = abs_R * box.half_extents_m;  // box support along H's axes
      g.half_height_m = std::max(g.half_height_m, std::abs(X_HG.translation().y()) + reach.y());
      if (l == 0) g.palm_face_m = std::max(g.palm_face_m, X_HG.translation().z() + reach.z());
    }
  }
  if (X_HP.size() >= 2) {
    g.pad_depth_m = 0.5 * (X_HP[0].translation().z() + X_HP[1].translation().z());
    g.opening_m = std::abs(X_HP[0].translation().x() - X_HP[1].translation().x());
  }
  return g;
}

/// Support of the object at X_WO along the world direction `u_W` from its centre of mass [m].
inline double SupportAlong(const sim::ObjectModel& model, const Eigen::Isometry3d& X_WO,
                           const Eigen::Vector3d& u_W) {
  return sim::ExtentAlongAxis(model, X_WO.linear().transpose() * u_W);
}

/// A hand frame with approach axis z_W_axis and closing axis x_W_axis (orthonormal) at p_WH.
inline Eigen::Isometry3d HandFrame(const Eigen::Vector3d& x_W_axis, const Eigen::Vector3d& z_W_axis,
                                   const Eigen::Vector3d& p_WH) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x_W_axis, z_W_axis.cross(x_W_axis), z_W_axis;
  X.translation() = p_WH;
  return X;
}

/// The candidate poses of `model` resting at X_WO, most likely first (see the file comment).
/// `margin_m`: free space wanted between each open pad and the object; `clearance_m`: gap kept
/// between the hand and the object's top / near side and between the hand and the table.
inline std::vector<CandidateGrasp> CandidateGrasps(const sim::ObjectModel& model,
                                                   const Eigen::Isometry3d& X_WO,
                                                   const sim::HandDescription& hand,
                                                   double margin_m, double clearance_m) {
  const OpenHandGeometry g = MeasureOpenHand(hand);
  const Eigen::Vector3d z_W = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d p_WO = X_WO.translation();
  const double yaw0 = std::atan2(X_WO.linear()(1, 0), X_WO.linear()(0, 0));
  const double top_z = sim::TopDownGraspPose(model, X_WO, hand, clearance_m).translation().z();
  const double mid_z = 0.5 * (p_WO.z() + SupportAlong(model, X_WO, z_W) + p_WO.z() -
                              SupportAlong(model, X_WO, -z_W));
  const double side_z = std::max(mid_z, g.half_height_m + clearance_m);

  struct Axis { int yaw_deg; Eigen::Vector3d u; double width, centre_offset; };
  std::vector<Axis> axes;
  for (int yaw_deg : {0, 45, 90, 135}) {
    const double yaw = yaw0 + yaw_deg * M_PI / 180.0;
    const Eigen::Vector3d u(std::cos(yaw), std::sin(yaw), 0.0);
    const double hp = SupportAlong(model, X_WO, u), hn = SupportAlong(model, X_WO, -u);
    if (hp + hn <= g.opening_m - 2.0 * margin_m) axes.push_back({yaw_deg, u, hp + hn, 0.5 * (hp - hn)});
  }
  std::stable_sort(axes.begin(), axes.end(), [](const Axis& a, const Axis& b) { return a.width < b.width; });

  std::vector<CandidateGrasp> out;
  for (const Axis& a : axes) {
    const std::string yaw = std::to_string(a.yaw_deg);
    const Eigen::Vector3d centre = p_WO + a.centre_offset * a.u;  // between the fingers along u
    out.push_back({"top@" + yaw, HandFrame(a.u, -z_W, {centre.x(), centre.y(), top_z}), a.width});
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d d = sign * z_W.cross(a.u);  // approach direction
      const double back = std::max(g.pad_depth_m, SupportAlong(model, X_WO, -d) + g.palm_face_m + clearance_m);
      Eigen::Vector3d p = centre - back * d;
      p.z() = side_z;
      out.push_back({"side@" + yaw + (sign > 0 ? "+" : "-"), HandFrame(a.u, d, p), a.width});
    }
  }
  return out;
}

}  // namespace grasp::testing
