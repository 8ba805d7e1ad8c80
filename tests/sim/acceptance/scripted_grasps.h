#pragma once
/// @file
/// A small fixed set of hand poses for one object, built from its TRUE pose and geometry: the
/// acceptance test of the hand and the objects (docs/acceptance.md), not the method.
///
/// Closing axes: the horizontal axes u at yaws 0, 90, 45 and 135 deg from the object's narrow
/// horizontal principal axis (the eigenvector of the largest eigenvalue of the horizontal 2 x 2
/// block of the inertia in W; a long object's narrow axis crosses it). For each axis the grasp
/// centre c lies on the vertical line through the centre of mass, shifted along u to the middle
/// of the object's extent between the fingers; that extent is the *local* width: the collision
/// parts clipped to the band the fingers sweep (|(p - c) . v| <= finger half width + margin, v =
/// y_H), so a hammer's handle counts, not its head. Axes whose local width does not fit the open
/// hand with `margin_m` free on each side are dropped; the rest are sorted narrowest first, and
/// for each one, in that order:
///
///   top   z_H = -z_W, x_H = u; height from sim::TopDownGraspPose (palm face above the object's
///         top, fingertips above the table, by `clearance_m`); the wrist may follow the
///         fingertips' rise while closing by the room left above the object (a pinch of a flat
///         object from the table).
///   side  z_H = d = +-(z_W x u) (two approach directions), x_H = u, at the object's mid height
///         (raised so the hand clears the table); the pads, once closed to the object's width,
///         level with the centre of mass along d (else gravity twists the object about the
///         closing axis), unless the palm would then hit the object's near side.
///
/// At most 4 x 3 poses, ordered from most to least likely to hold.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "grasp_sim/hand/palm_face_frame.h"
#include "grasp_sim/hand/urdf_hand_loader.h"
#include "grasp_sim/objects/builtin_shapes.h"
#include "grasp_sim/objects/object_model.h"
#include "grasp_sim/scene/grasp_executor.h"

namespace grasp::testing {

/// One scripted hand pose at the grasp (the executor backs off along -z_H for the pre-grasp).
struct ScriptedGrasp {
  std::string name;  ///< e.g. "top@90", "side@0+" (kind, yaw of x_H in deg, sign of d)
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  double width_m = 0.0;  ///< local width of the object along the closing axis x_H [m]
  /// How far the wrist may follow the fingertips' rise while closing (GraspExecutor::Grasp):
  /// the room between the palm face and the object's top, less the clearance [m].
  double max_wrist_travel_m = 0.0;
  double preshape_rad = 0.0;  ///< actuator position to open to before the approach [rad]
};

/// Dimensions of the open hand that the poses need, from its description (all in H).
struct OpenHandGeometry {
  double pad_depth_m = 0.0;          ///< z_H of the pad centres at the open preshape [m]
  double palm_face_m = 0.0;          ///< z_H of the palm's face toward the object [m]
  double opening_m = 0.0;            ///< distance of the pad centres along x_H [m]
  double half_height_m = 0.0;        ///< largest extent of any link along +-y_H [m]
  double finger_half_width_m = 0.0;  ///< largest extent of a finger link along +-y_H [m]
};

/// Reads OpenHandGeometry from `hand` at its open actuator position.
inline OpenHandGeometry MeasureOpenHand(const sim::HandDescription& hand) {
  const Eigen::VectorXd q = hand.JointPositionsForActuator(hand.actuator.open_position_rad);
  const std::vector<Eigen::Isometry3d> X_HL = hand.LinkPosesInHand(q);
  const std::vector<Eigen::Isometry3d> X_HP = hand.PadPosesInHand(q);
  OpenHandGeometry g;
  g.palm_face_m = sim::PalmFaceFrame(hand).palm_face_m();
  for (size_t l = 0; l < hand.links.size(); ++l) {
    for (const sim::HandBox& box : hand.links[l].boxes) {
      const Eigen::Isometry3d X_HG = X_HL[l] * box.X_LG;
      const Eigen::Vector3d reach =
          X_HG.linear().cwiseAbs() * box.half_extents_m;  // along H's axes
      const double y = std::abs(X_HG.translation().y()) + reach.y();
      g.half_height_m = std::max(g.half_height_m, y);
      if (l != 0) g.finger_half_width_m = std::max(g.finger_half_width_m, y);
    }
  }
  if (X_HP.size() >= 2) {
    g.pad_depth_m = 0.5 * (X_HP[0].translation().z() + X_HP[1].translation().z());
    g.opening_m = std::abs(X_HP[0].translation().x() - X_HP[1].translation().x());
  }
  return g;
}

/// z_H of the pad centres once the hand has closed to a pad distance of `width_m` (bisection on
/// the actuator position; the distal joints swing back toward the palm while closing) [m].
inline double PadDepthAtWidth(const sim::HandDescription& hand, double width_m) {
  const auto pads_at = [&](double actuator_rad) {
    return hand.PadPosesInHand(hand.JointPositionsForActuator(actuator_rad));
  };
  double lo = hand.actuator.open_position_rad, hi = hand.actuator.closed_position_rad;
  for (int i = 0; i < 50; ++i) {  // 2^-50 of the actuator range: far below a micrometre
    const double mid = 0.5 * (lo + hi);
    const auto X_HP = pads_at(mid);
    (std::abs(X_HP[0].translation().x() - X_HP[1].translation().x()) > width_m ? lo : hi) = mid;
  }
  const auto X_HP = pads_at(lo);
  return 0.5 * (X_HP[0].translation().z() + X_HP[1].translation().z());
}

/// Deepest z_H of any finger link at actuator position `actuator_rad` [m].
inline double FingerReach(const sim::HandDescription& hand, double actuator_rad) {
  const std::vector<Eigen::Isometry3d> X_HL =
      hand.LinkPosesInHand(hand.JointPositionsForActuator(actuator_rad));
  double reach = 0.0;
  for (size_t l = 1; l < hand.links.size(); ++l) {
    for (const sim::HandBox& box : hand.links[l].boxes) {
      const Eigen::Isometry3d X_HG = X_HL[l] * box.X_LG;
      reach = std::max(
          reach, X_HG.translation().z() + (X_HG.linear().cwiseAbs() * box.half_extents_m).z());
    }
  }
  return reach;
}

/// The actuator position at which the pads are `width_m` apart (bisection, as PadDepthAtWidth).
inline double ActuatorAtWidth(const sim::HandDescription& hand, double width_m) {
  double lo = hand.actuator.open_position_rad, hi = hand.actuator.closed_position_rad;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    const auto X_HP = hand.PadPosesInHand(hand.JointPositionsForActuator(mid));
    (std::abs(X_HP[0].translation().x() - X_HP[1].translation().x()) > width_m ? lo : hi) = mid;
  }
  return lo;
}

/// Support of the object at X_WO along the world direction `u_W` from its centre of mass [m].
inline double SupportAlong(const sim::ObjectModel& model, const Eigen::Isometry3d& X_WO,
                           const Eigen::Vector3d& u_W) {
  return sim::ExtentAlongAxis(model, X_WO.linear().transpose() * u_W);
}

/// Points of a part in O whose convex hull is the part: hull points, box corners, or (cylinders
/// and spheres) 32 points per circle, which shrinks their width by at most 1 - cos(pi/32) = 0.5%.
inline Eigen::Matrix3Xd PartPoints_O(const sim::ConvexPart& part) {
  using Kind = sim::ConvexPart::Kind;
  constexpr int kN = 32;
  Eigen::Matrix3Xd p_P;
  if (part.kind == Kind::kHull) {
    p_P = part.points_P;
  } else if (part.kind == Kind::kBox) {
    p_P.resize(3, 8);
    for (int i = 0; i < 8; ++i) {
      p_P.col(i) = Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1)
                       .cwiseProduct(part.half_extents_m);
    }
  } else {  // cylinder: two rims; sphere: three great circles
    const bool sphere = part.kind == Kind::kSphere;
    p_P.resize(3, 2 * kN + (sphere ? kN : 0));
    for (int i = 0; i < kN; ++i) {
      const double a = 2.0 * M_PI * i / kN, r = part.radius_m, c = r * std::cos(a),
                   s = r * std::sin(a);
      p_P.col(i) = sphere ? Eigen::Vector3d(c, s, 0) : Eigen::Vector3d(c, s, part.half_height_m);
      p_P.col(kN + i) =
          sphere ? Eigen::Vector3d(c, 0, s) : Eigen::Vector3d(c, s, -part.half_height_m);
      if (sphere) p_P.col(2 * kN + i) = Eigen::Vector3d(0, c, s);
    }
  }
  return part.X_OP * p_P;
}

/// Extent [min, max] of (p - c) . u over the object's parts clipped to the band |(p - c) . v| <= b
/// (u, v, c in W). Exact for convex parts: every segment between two points of a part lies in it,
/// so the clipped part's extremes are points inside the band or band crossings of such segments.
/// Returns {+inf, -inf} (a width of -inf) when nothing lies in the band.
inline std::pair<double, double> BandExtent(const sim::ObjectModel& model,
                                            const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& c,
                                            const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                                            double b) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const sim::ConvexPart& part : model.parts) {
    const Eigen::Matrix3Xd p_W = (X_WO * PartPoints_O(part)).colwise() - c;
    const Eigen::RowVectorXd a = u.transpose() * p_W, s = v.transpose() * p_W;
    for (Eigen::Index i = 0; i < a.size(); ++i) {
      if (std::abs(s(i)) <= b) lo = std::min(lo, a(i)), hi = std::max(hi, a(i));
      for (Eigen::Index j = i + 1; j < a.size(); ++j) {
        for (double edge : {-b, b}) {
          if ((s(i) - edge) * (s(j) - edge) >= 0.0) continue;  // the segment does not cross it
          const double x = a(i) + (edge - s(i)) / (s(j) - s(i)) * (a(j) - a(i));
          lo = std::min(lo, x), hi = std::max(hi, x);
        }
      }
    }
  }
  return {lo, hi};
}

/// Yaw [rad] of the narrow horizontal principal axis of the object at X_WO.
inline double NarrowAxisYaw(const sim::ObjectModel& model, const Eigen::Isometry3d& X_WO) {
  const Eigen::Matrix3d I_W = X_WO.linear() * model.I_O * X_WO.linear().transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(I_W.topLeftCorner<2, 2>());
  const Eigen::Vector2d n = eig.eigenvectors().col(1);  // largest eigenvalue (ascending order)
  return std::atan2(n.y(), n.x());
}

/// A hand frame with closing axis x_W_axis and approach axis z_W_axis (orthonormal) at p_WH.
inline Eigen::Isometry3d HandFrame(const Eigen::Vector3d& x_W_axis, const Eigen::Vector3d& z_W_axis,
                                   const Eigen::Vector3d& p_WH) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x_W_axis, z_W_axis.cross(x_W_axis), z_W_axis;
  X.translation() = p_WH;
  return X;
}

/// The scripted poses of `model` resting at X_WO, most likely first (see the file comment).
/// `margin_m`: free space wanted between each open pad and the object; `clearance_m`: gap kept
/// between the hand and the object's top / near side and between the hand and the table;
/// `tip_clearance_m`: gap between the open fingertips and the table in a top grasp.
inline std::vector<ScriptedGrasp> ScriptedGrasps(const sim::ObjectModel& model,
                                                 const Eigen::Isometry3d& X_WO,
                                                 const sim::HandDescription& hand, double margin_m,
                                                 double clearance_m, double tip_clearance_m) {
  const OpenHandGeometry g = MeasureOpenHand(hand);
  const Eigen::Vector3d z_W = Eigen::Vector3d::UnitZ(), p_WO = X_WO.translation();
  const double top_z =
      sim::TopDownGraspPose(model, X_WO, hand, clearance_m, tip_clearance_m).translation().z();
  const double mid_z =
      p_WO.z() + 0.5 * (SupportAlong(model, X_WO, z_W) - SupportAlong(model, X_WO, -z_W));
  const Eigen::Vector3d p_side(p_WO.x(), p_WO.y(), std::max(mid_z, g.half_height_m + clearance_m));
  const double band = g.finger_half_width_m + margin_m, max_width = g.opening_m - 2.0 * margin_m;

  struct Axis {
    int yaw_deg;
    Eigen::Vector3d u;
    double top_width, top_mid, side_width, side_mid;
  };
  std::vector<Axis> axes;
  for (int yaw_deg : {0, 90, 45, 135}) {
    const double yaw = NarrowAxisYaw(model, X_WO) + yaw_deg * M_PI / 180.0;
    const Eigen::Vector3d u(std::cos(yaw), std::sin(yaw), 0.0), v = z_W.cross(u);
    const auto [t0, t1] = BandExtent(model, X_WO, p_WO, u, v, band);
    const auto [s0, s1] = BandExtent(model, X_WO, p_side, u, z_W, band);
    axes.push_back({yaw_deg, u, t1 - t0, 0.5 * (t0 + t1), s1 - s0, 0.5 * (s0 + s1)});
  }
  std::stable_sort(axes.begin(), axes.end(),
                   [](const Axis& a, const Axis& b) { return a.top_width < b.top_width; });

  std::vector<ScriptedGrasp> out;
  const double object_top = p_WO.z() + SupportAlong(model, X_WO, z_W);
  const double open = hand.actuator.open_position_rad;
  for (const Axis& a : axes) {
    const std::string yaw = std::to_string(a.yaw_deg);
    if (std::isfinite(a.top_width) && a.top_width <= max_width) {
      const Eigen::Vector3d c = p_WO + a.top_mid * a.u;
      const double room = top_z - g.palm_face_m - object_top;
      out.push_back({"top@" + yaw, HandFrame(a.u, -z_W, {c.x(), c.y(), top_z}), a.top_width,
                     std::max(0.0, room - clearance_m), open});
    } else if (std::isfinite(a.top_width)) {
      // Too wide for the hand: a rim grasp, one finger inside the rim at the +u edge (an open
      // container), the pads kRimOpeningM apart, the fingertips kRimDepthM below the top.
      constexpr double kRimOpeningM = 0.04, kRimDepthM = 0.015, kRimWallM = 0.006;
      const double preshape = ActuatorAtWidth(hand, kRimOpeningM);
      const Eigen::Vector3d c = p_WO + (a.top_mid + 0.5 * a.top_width - 0.5 * kRimWallM) * a.u;
      const double z = object_top - kRimDepthM + FingerReach(hand, preshape);
      const double room = z - g.palm_face_m - object_top;
      out.push_back({"rim@" + yaw, HandFrame(a.u, -z_W, {c.x(), c.y(), z}), kRimWallM,
                     std::max(0.0, room - clearance_m), preshape});
    }
    if (!std::isfinite(a.side_width) || a.side_width > max_width) continue;
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d d = sign * z_W.cross(a.u);  // approach direction
      const double back = std::max(PadDepthAtWidth(hand, a.side_width),
                                   SupportAlong(model, X_WO, -d) + g.palm_face_m + clearance_m);
      out.push_back({"side@" + yaw + (sign > 0 ? "+" : "-"),
                     HandFrame(a.u, d, p_side + a.side_mid * a.u - back * d), a.side_width});
    }
  }
  return out;
}

}  // namespace grasp::testing
